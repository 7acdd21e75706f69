// Inflections and curvature extrema of planar curves, polynomial or rational, found on the exact
// Bernstein form of the polynomials whose sign they are about (Farouki and Rajan 1988,
// "Algorithms for polynomials in Bernstein form": products, derivatives, subdivision).
//
// Roots are isolated by de Casteljau subdivision with the variation-diminishing sign test
// (Lane and Riesenfeld 1981: no sign change among the coefficients, no root; one, exactly one
// simple root) and refined by bisection; a root where the polynomial keeps its sign (even
// multiplicity) is not a feature and is not reported.
//
// Rounding: every coefficient carries a running bound of the magnitudes it was summed from
// (Higham, "Accuracy and Stability of Numerical Algorithms", §3.3); a coefficient below
// 8 (degree + 8) eps times that bound is taken as 0, so a curve straight to rounding has no
// inflection. The coefficients, formed in doubles, place an ill-conditioned root of a
// high-degree polynomial too roughly, so each root is then refined on the sign of its
// function computed from the curve's own derivatives in double-double (compensated de Boor):
// a bracket grown around the root until that sign changes, then bisection. Near a root of
// multiplicity m that sign is reliable to about eps^(2/m) of the parameter range; the
// tolerance is met wherever it is reliable (checked against CGAL's exact roots,
// tests/test_cgal_features.cpp). Known limit: the refinement moves roots but cannot add or
// remove them, and for rational curves whose weights differ by more than about 1e3 the
// coefficients of the rational bracket (degree 8p - 6) lose their signs to rounding, so a
// curvature extremum can be missed or put at a knot (seen on 5 of 40 random curves with
// weights from 1e-3 to 1e3; none with weights from 1/4 to 4).
#pragma once

#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"

namespace castel {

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
