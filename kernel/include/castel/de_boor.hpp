// de Boor's algorithm (de Boor 1972, "On calculating with B-splines"; The NURBS Book §3.2):
// the point of a B-spline by repeated convex combinations of its poles, the B-spline
// counterpart of de Casteljau, in plain double. BSpline::evaluate runs the same triangle in
// double-double arithmetic (compensated_de_boor.hpp); the two agree to this one's rounding.
#pragma once

#include "castel/bspline.hpp"

namespace castel {

/// C(t) by de Boor's triangle on the p + 1 poles of t's span (on (w P, w) when rational).
/// The policy and side act as in BSpline::evaluate.
template <int D>
Vec<D> de_boor(const BSpline<D>& c, double t, Extrapolation policy = Extrapolation::error,
               Side side = Side::right);

}  // namespace castel
