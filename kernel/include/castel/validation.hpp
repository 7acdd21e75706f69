// Checks of user input shared by every construction; each message starts with the name of
// the argument and the index at fault (error.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "castel/vec.hpp"

namespace castel {

/// Throws `what is NaN` (or inf, -inf) unless x is finite.
void check_finite(double x, const std::string& what);

/// Throws `what[j] is NaN` for the first coordinate j that is not finite.
template <int D>
void check_finite(const Vec<D>& p, const std::string& what);

/// Checks user-given parameters: one per point, finite and strictly increasing.
/// `what` names them in messages (`params`).
void check_parameters(const std::vector<double>& params, std::size_t point_count,
                      const char* what = "params");

/// Checks points: at least `min_count`, all coordinates finite. `what` names them.
template <int D>
void check_points(const std::vector<Vec<D>>& points, std::size_t min_count, const char* what);

/// The same for a curve of `degree` that needs min_count points: the message names the
/// degree (`points: degree 3 needs at least 4, got 2`).
template <int D>
void check_points_for_degree(const std::vector<Vec<D>>& points, int degree, std::size_t min_count,
                             const char* what);

/// For the closed families, which take each point once: a last point equal to the first is
/// refused with a message that says to leave the closing point out.
template <int D>
void check_open_polygon(const std::vector<Vec<D>>& points, const char* what);

/// A curve degree must lie in [1, max_degree] (limits.hpp): `degree = 0 must be >= 1`.
void check_degree(int degree);

/// At most max_poles (limits.hpp) poles, named `what` in the message.
void check_pole_count(std::size_t count, const char* what = "poles");

/// Checks weights: none (a polynomial curve), or one per pole, each in [min_weight,
/// max_weight] (limits.hpp).
void check_weights(const std::vector<double>& weights, std::size_t pole_count);

}  // namespace castel
