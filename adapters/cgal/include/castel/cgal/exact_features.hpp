// castel::cgal: exact inflections and curvature extrema of planar curves, the yardstick for
// the kernel's finders (castel/curve_features.hpp), whose rules they follow exactly.
//
// Per knot span (a Bézier curve is one span on [0, 1]) the polynomial whose sign the feature
// is about is built exactly from the span's coordinate functions (CGAL::Polynomial over the
// exact rationals, the curve's doubles replayed exactly); its real roots are isolated
// exactly by CGAL's Algebraic_kernel_d_1 (CORE integers, Descartes' rule of signs), with
// their multiplicities. A root of odd multiplicity strictly inside the span is a feature; at
// a knot the sign on each side is the sign of the first non-zero Taylor coefficient there
// ((-1)^j times it on the left for the j-th). Each reported parameter is the exact root
// rounded to the nearest double, ties to even: the root is refined on its isolating interval
// until both ends round to the same double, or compared exactly with the midpoint of two.
//
// CGAL is not included here: it stays inside the adapter's sources.
#pragma once

#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"

namespace castel::cgal {

/// The exact counterpart of castel::inflections: the parameters where x'y'' - y'x'' changes
/// sign, by the same rules (curve_features.hpp), each exact root rounded to the nearest double
/// (ties to even; the root refined on its isolating interval until the rounding is decided).
/// Polynomial and rational curves (for a rational curve the sign of det(H, H', H''), H the
/// homogeneous curve, as the kernel documents).
std::vector<double> exact_inflections(const Bezier<2>& curve);
std::vector<double> exact_inflections(const BSpline<2>& curve);

/// The same for castel::curvature_extrema (the numerator N of kappa', or the rational bracket
/// documented in curve_features.hpp).
std::vector<double> exact_curvature_extrema(const Bezier<2>& curve);
std::vector<double> exact_curvature_extrema(const BSpline<2>& curve);

}  // namespace castel::cgal
