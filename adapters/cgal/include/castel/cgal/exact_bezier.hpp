// castel::cgal: exact reference evaluation of Bézier curves through CGAL's exact rationals.
//
// Every function replays the curve's double poles and weights and the same double t as
// exact rationals (a double converts to a rational exactly), computes the result exactly
// and rounds each coordinate to the nearest double (ties to even) once, at the end. The
// result is therefore the correctly rounded value of the curve the doubles describe: the
// yardstick against which the kernel's floating-point evaluators are measured.
//
// CGAL is not included here: it is heavy and stays inside the adapter's one source file.
#pragma once

#include <vector>

#include "castel/bezier.hpp"
#include "castel/vec.hpp"

namespace castel::cgal {

/// C(t), C'(t), ..., C^(k)(t) computed exactly and rounded once: d[0] .. d[k], like
/// Bezier::derivatives. Polynomial curves: exact de Casteljau on the forward differences;
/// rational ones: exact derivatives of the homogeneous numerator and of the weight
/// function, then the quotient rule (The NURBS Book eq. 4.8) in exact arithmetic.
/// Throws castel::Error unless 0 <= t <= 1 and k >= 0. D = 2 or 3.
template <int D>
std::vector<Vec<D>> exact_derivatives(const Bezier<D>& curve, double t, int k);

/// C(t) computed exactly and rounded once. Throws castel::Error unless 0 <= t <= 1.
template <int D>
Vec<D> exact_point(const Bezier<D>& curve, double t);

/// C(t) through CGAL's own algorithm, CGAL::Arr_Bezier_curve_traits_2 (CORE rationals),
/// rounded once: an independent check of exact_point. Planar polynomial curves only:
/// throws castel::Error for a rational curve or t outside [0, 1].
Vec<2> cgal_arrangement_point(const Bezier<2>& polynomial_curve, double t);

/// The same at the exact rational parameter t = num / den (den > 0, 0 <= t <= 1), for
/// checking published exact values such as C(1/3), whose parameter no double holds.
template <int D>
std::vector<Vec<D>> exact_derivatives(const Bezier<D>& curve, long num, long den, int k);
template <int D>
Vec<D> exact_point(const Bezier<D>& curve, long num, long den);
Vec<2> cgal_arrangement_point(const Bezier<2>& polynomial_curve, long num, long den);

}  // namespace castel::cgal
