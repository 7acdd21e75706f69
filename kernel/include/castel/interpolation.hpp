// Global B-spline interpolation of points (The NURBS Book §9.2.1-9.2.2, A9.1), optionally
// with the first derivatives prescribed at the ends.
#pragma once

#include <optional>
#include <vector>

#include "castel/approximation.hpp"
#include "castel/bspline.hpp"
#include "castel/parametrization.hpp"
#include "castel/vec.hpp"

namespace castel {

template <int D>
struct InterpolationOptions {
  int degree = 3;
  Parametrization parametrization = Parametrization::chord;
  std::vector<double> params;  ///< given: used as is (then parametrization is ignored)
  std::optional<Vec<D>> start_tangent, end_tangent;  ///< C'(t_0), C'(t_n): d/dt, not unit
};

/// The clamped knot vector of interpolation by averaging (The NURBS Book eq. 9.8): degree
/// + 1 copies of each end parameter and the means of `degree` consecutive parameters taken
/// from t_1 .. t_{n-1}. Each prescribed end derivative adds a pole and widens the range
/// by one end parameter (eq. 9.22 for both ends: t_0 .. t_n; one end: t_0 .. t_{n-1} or
/// t_1 .. t_n), so the Schoenberg-Whitney condition holds and the system is regular.
std::vector<double> averaging_knots(const std::vector<double>& params, int degree,
                                    bool start_tangent = false, bool end_tangent = false);

/// The B-spline of the given degree through every point, C(t_i) = Q_i, with C'(t_0) and
/// C'(t_n) prescribed when the tangents are given (then degree >= 2). Params are those of
/// interpolation_parameters (not normalised: chord length parameters are polygon arc lengths, and
/// the domain is [t_0, t_n]). Needs degree + 1 - (number of tangents) points, at least 2.
/// The banded collocation system is solved with partial pivoting. Fit.error is measured at
/// the points, not assumed zero: the solve is backward stable, so the error is about eps
/// |Q| times the condition number of the collocation matrix, which is small for low degrees
/// and even parameters but grows fast with the degree (Bernstein collocation at equally
/// spaced points: degree 25 through 26 points (i, sin i) gives 2.0e-8), by fit_error.
template <int D>
Fit<D> interpolate(const std::vector<Vec<D>>& points, const InterpolationOptions<D>& options = {});

}  // namespace castel
