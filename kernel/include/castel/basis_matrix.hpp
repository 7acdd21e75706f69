// The basis matrices of cubic curve segments, exact, and conversion between bases.
//
// Convention (the lecture's, and Foley, van Dam, Feiner, Hughes, "Computer Graphics:
// Principles and Practice", 2nd ed., §11.2): a cubic segment on t in [0, 1] is
//     P(t) = [t^3 t^2 t 1] M G,
// where G is the basis's geometry vector (four points or vectors) and M its 4x4 basis
// matrix. Two bases describe the same cubic when M_from G_from = M_to G_to, so
//     G_to = M_to^-1 M_from G_from.
// The Hermite, Bézier and uniform cubic B-spline matrices are those of Foley et al. §11.2
// and of Hearn & Baker, "Computer Graphics with OpenGL" (Hermite interpolation, cubic
// Bézier curves, cubic periodic B-splines); Catmull–Rom is Catmull & Rom 1974, "A class
// of local interpolating splines", as the cardinal spline of tension 1/2.
#pragma once

#include <array>
#include <string>

#include "castel/bezier.hpp"
#include "castel/extrapolation.hpp"
#include "castel/fraction.hpp"
#include "castel/vec.hpp"

namespace castel {

enum class CubicBasis {
  power,        ///< G = [a b c d]: P(t) = a t^3 + b t^2 + c t + d, M = identity
  bezier,       ///< G = [P0 P1 P2 P3]
  hermite,      ///< G = [P(0) P(1) P'(0) P'(1)]
  bspline,      ///< G = four consecutive poles of a uniform cubic B-spline
  catmull_rom,  ///< G = [P_{k-1} P_k P_{k+1} P_{k+2}]; the segment runs from P_k to P_{k+1}
};

const char* to_string(CubicBasis basis);
/// "power", "bezier", "hermite", "bspline", "catmull_rom".
CubicBasis parse_cubic_basis(const std::string& name);

using Matrix4 = std::array<std::array<Fraction, 4>, 4>;
using Matrix4d = std::array<std::array<double, 4>, 4>;

Matrix4 identity();
Matrix4 multiply(const Matrix4& a, const Matrix4& b);
/// Gauss–Jordan elimination in exact arithmetic; a singular matrix is an Error.
Matrix4 inverse(const Matrix4& m);
/// Each entry rounded once to the nearest double.
Matrix4d to_double(const Matrix4& m);

/// M of `basis`, exact.
Matrix4 basis_matrix(CubicBasis basis);

/// The lecture's constraint matrix: [P(0) P(1) P'(0) P'(1)] = C [a b c d], from
/// P(0) = d, P(1) = a + b + c + d, P'(0) = c, P'(1) = 3a + 2b + c. Its inverse is M_H.
Matrix4 hermite_constraint_matrix();

/// M_to^-1 M_from, exact: G_to = conversion_matrix(from, to) G_from.
Matrix4 conversion_matrix(CubicBasis from, CubicBasis to);

/// The blending functions of `basis` at t: the row [t^3 t^2 t 1] M, so that
/// P(t) = sum_j blending[j] G[j].
std::array<double, 4> cubic_blending(CubicBasis basis, double t);

/// The geometry of the same cubic in basis `to`. The exact conversion matrix is rounded once
/// per entry to double and applied; geometry must be finite.
template <int D>
std::array<Vec<D>, 4> convert_cubic(const std::array<Vec<D>, 4>& geometry, CubicBasis from,
                                    CubicBasis to);

/// P(t) = [t^3 t^2 t 1] M G on the domain [0, 1] (outside it, `policy` applies).
template <int D>
Vec<D> evaluate_cubic(const std::array<Vec<D>, 4>& geometry, CubicBasis basis, double t,
                      Extrapolation policy = Extrapolation::error);

/// The same cubic as a Bézier curve of degree 3 on [0, 1].
template <int D>
Bezier<D> to_bezier(const std::array<Vec<D>, 4>& geometry, CubicBasis basis);

}  // namespace castel
