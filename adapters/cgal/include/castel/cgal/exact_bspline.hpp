// castel::cgal: exact reference evaluation of B-spline and NURBS curves through CGAL's exact
// rationals, the yardstick for BSpline::derivatives.
//
// The curve's double poles, weights and knots and the same double t are replayed as exact
// rationals; the span's homogeneous coordinate functions are built as exact polynomials
// (CGAL::Polynomial, their Taylor polynomials at t to degree k) by de Boor's algorithm,
// differentiated exactly, evaluated at t, divided by the weight function exactly (the
// quotient rule, The NURBS Book eq. 4.8) and each coordinate is rounded once to the nearest
// double (ties to even).
//
// CGAL is not included here: it stays inside the adapter's sources.
#pragma once

#include <vector>

#include "castel/bspline.hpp"
#include "castel/vec.hpp"

namespace castel::cgal {

/// d[0..k] of the B-spline at t, computed exactly and each coordinate rounded once to the
/// nearest double. At an interior knot `side` picks the one-sided limit as
/// BSpline::derivatives does (Side::right: the span starting at t). Rational curves too.
/// Periodic curves: t in the period (as BSpline with Extrapolation::error). Throws
/// castel::Error for t outside the domain or k < 0. D = 2 or 3.
template <int D>
std::vector<Vec<D>> exact_derivatives(const BSpline<D>& curve, double t, int k,
                                      Side side = Side::right);

}  // namespace castel::cgal
