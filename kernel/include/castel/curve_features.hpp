// Inflections and curvature extrema of planar curves, polynomial or rational, found on the exact
// Bernstein form of the polynomials whose sign they are about (Farouki and Rajan 1988,
// "Algorithms for polynomials in Bernstein form": products, derivatives, subdivision).
//
// Roots are isolated by de Casteljau subdivision with the variation-diminishing sign test
// (Lane and Riesenfeld 1981: no sign change among the coefficients, no root; one, exactly one
// simple root) and refined by bisection; a root where the polynomial keeps its sign (even
// multiplicity) is not a feature and is not reported.
//
// Rounding: the coefficients are formed in double-double from the exact pole differences,
// each with a running bound of the magnitudes it was summed from (Higham, "Accuracy and
// Stability of Numerical Algorithms", §3.3). A piece whose every coefficient is below
// 8 (degree + 8) eps times its bound is straight (or of constant curvature) to rounding and
// carries no sign, so such a curve has no inflection; in other pieces only coefficients below
// that bound times eps are taken as 0. Each root is then refined on the sign of its function
// computed from the curve's own derivatives in double-double (compensated de Boor): a bracket
// grown around the root until that sign changes, then bisection. Roots closer than the
// tolerance count by parity; roots within it of a knot belong to the knot. Near a root of
// multiplicity m the signs are reliable to about eps^(2/m) of the parameter range; the
// tolerance is met wherever they are (checked against CGAL's exact roots,
// tests/test_cgal_features.cpp; with weights as far apart as 1e-5 and 1e5, one random
// rational curve in 40 had an extremum beyond it, none from 1e-3 to 1e3).
#pragma once

#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"

namespace castel {

/// The finders' default tolerance (tolerance = -1): 1e-14 of the domain's length, or 2 ulps
/// of its far end when that is larger.
double default_feature_tolerance(const Domain& domain);

/// Parameters inside the domain where the signed curvature of a planar curve
/// changes sign (x'y'' - y'x'' has a root of odd multiplicity), in increasing order, each
/// within `tolerance` in t (-1: 1e-14 of the domain length, or 2 ulps of the domain's far
/// end when that is larger; otherwise finite and > 0).
/// x'y'' - y'x'' is formed exactly (up to rounding) in Bernstein form, degree 2p - 3.
/// Throws castel::Error naming `tolerance` when it is neither -1 nor finite and > 0.
/// Sign changes closer together than `tolerance` count by parity: an odd cluster gives one
/// parameter, an even one none.
/// - A straight line (x'y'' - y'x'' identically 0) and a zero-length curve have none.
/// - An ordinary cusp (C' = 0, C'' x C''' != 0) is not an inflection: x'y'' - y'x'' has a
///   double root there.
/// - A Bézier curve's end points (t = 0, 1) are never reported: there is no other side.
/// - B-spline: per Bézier piece (decompose_to_bezier); a knot where the sign differs on its
///   two sides is reported too (a C1 joint may change the sign without a root). Pieces that
///   are straight carry no sign: a change of sign across them is reported at the start of
///   the straight part. A periodic curve's seam counts as a knot (reported as its domain's
///   first parameter).
/// Rational curves: the sign of det(H, H', H'') of the homogeneous curve H = (w x, w y, w),
/// degree 3p - 3, since C' x C'' = det / w^3 with w > 0.
std::vector<double> inflections(const Bezier<2>& curve, double tolerance = -1);
std::vector<double> inflections(const BSpline<2>& curve, double tolerance = -1);

/// Parameters of the local extrema of the signed curvature kappa, where kappa' changes sign,
/// with the same rules. kappa' = N / |C'|^5 with N = (x'y''' - y'x''')(x'^2 + y'^2)
/// - 3 (x'y'' - y'x'')(x'x'' + y'y''), of degree 4p - 6, formed in Bernstein form.
/// - A line (N identically 0) and a zero-length curve have none; so do curves of degree 1.
/// - An ordinary cusp is reported: N changes sign there (a triple root) and |kappa| -> inf.
/// - At an inflection |kappa| has a minimum 0 but kappa need not have an extremum: it is
///   reported only when kappa' changes sign.
/// - B-spline: a knot is reported when kappa' changes sign across it; a jump of kappa at a
///   knot (a C1 joint) with kappa' keeping its sign is not.
/// Rational curves: kappa' = w^2 ((det' w + 3 det w') |G|^2 - 3 det w (G . G')) / |G|^5 with
/// G = w H' - w' H (its (x, y) part) and det as for inflections; the bracket has degree
/// 8p - 6. A circular arc (kappa constant, the bracket 0 to rounding) has no extremum.
std::vector<double> curvature_extrema(const Bezier<2>& curve, double tolerance = -1);
std::vector<double> curvature_extrema(const BSpline<2>& curve, double tolerance = -1);

}  // namespace castel
