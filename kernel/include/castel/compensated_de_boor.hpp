// Derivatives of one polynomial piece of a B-spline (or a Bézier curve) to nearly correct
// rounding: de Boor's triangle (de Boor 1972) on the derivative poles of Böhm's differences
// (The NURBS Book eq. 3.8 and 3.9), compensated (Graillat, Langlois and Louvet 2009): each
// step's rounding error is computed exactly by TwoSum and TwoProd (double_double.hpp) and
// carried through the triangle beside the value, and each coordinate is rounded once at the
// end. The result is as accurate as in twice the working precision: half an ulp of each
// coordinate plus about p^2 eps^2 times the poles' magnitude (times the condition of the
// cancellation), where plain de Boor errs by p eps times the poles' magnitude, which grows
// with the distance from the origin, the degree and the cancellation in the differences.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "castel/double_double.hpp"
#include "castel/vec.hpp"

namespace castel {

/// A point or vector in double-double: the compensated result before its one rounding.
template <int D>
using DoubleDoubleVec = std::array<DoubleDouble, D>;

/// out[0..k] = d[0..k] at t of the piece of degree p with poles P[0..p] (weights w[0..p], or
/// empty for a polynomial piece) over the span [u[p-1], u[p]] of the 2p knots u[0..2p-1]
/// around it (a B-spline's knots span-p+1 .. span+p). t may lie outside the span (the piece
/// extended). Rational pieces: the quotient rule (The NURBS Book eq. 4.8) in double-double.
/// Out = Vec<D>: each coordinate rounded once; Out = DoubleDoubleVec<D>: not rounded, for
/// callers that go on computing with the values (signs of curvature near its roots).
/// Requires p >= 1, u[p-1] < u[p] and, for a rational piece, weights > 0; the caller
/// validates. No allocation up to degree 25. Poles and weights beyond 2^±500 are scaled by
/// a power of two first (exactly), so that no intermediate overflows.
template <int D, class Out = Vec<D>>
void compensated_derivatives(int p, std::span<const double> u, std::span<const Vec<D>> P,
                             std::span<const double> w, double t, std::span<Out> out);

/// The same for a Bézier curve of degree P.size() - 1 over [0, 1] (knots p zeros, p ones).
template <int D, class Out = Vec<D>>
void compensated_bezier_derivatives(std::span<const Vec<D>> P, std::span<const double> w, double t,
                                    std::span<Out> out);

}  // namespace castel
