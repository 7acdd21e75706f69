// Derivatives of one polynomial piece of a B-spline (or a Bézier curve) to nearly correct
// rounding: de Boor's triangle (de Boor 1972) on the derivative poles of Böhm's differences
// (The NURBS Book eq. 3.8 and 3.9), every step in double-double arithmetic
// (double_double.hpp), each coordinate rounded once at the end. The error is then half an ulp
// of each coordinate plus about p^2 2^-104 times the poles' magnitude, instead of plain
// de Boor's growth of p eps times the poles' magnitude, which grows with the distance from
// the origin, the degree and the cancellation in the differences.
#pragma once

#include <span>
#include <vector>

#include "castel/vec.hpp"

namespace castel {

/// d[0..k] at t of the piece of degree p with poles P[0..p] (weights w[0..p], or empty for a
/// polynomial piece) over the span [u[p-1], u[p]] of the 2p knots u[0..2p-1] around it (a
/// B-spline's knots span-p+1 .. span+p; a Bézier curve's are p zeros and p ones). t may lie
/// outside the span (the piece extended). Rational pieces: the quotient rule (The NURBS Book
/// eq. 4.8) in double-double too. Requires p >= 1, k >= 0, u[p-1] < u[p] and, for a rational
/// piece, weights > 0; the caller validates.
template <int D>
std::vector<Vec<D>> compensated_derivatives(int p, std::span<const double> u,
                                            std::span<const Vec<D>> P,
                                            std::span<const double> w, double t, int k);

}  // namespace castel
