// Piecewise linear interpolation: the degree-1 B-spline through the points, its knots
// the parameters.
#pragma once

#include <vector>

#include "castel/bspline.hpp"
#include "castel/parametrization.hpp"

namespace castel {

/// Through points[i] at params[i] (strictly increasing, one per point).
template <int D>
BSpline<D> polyline(const std::vector<Vec<D>>& points, const std::vector<double>& params);

/// Parameters chosen by `p` (default chord length: the polygon's own arc length).
template <int D>
BSpline<D> polyline(const std::vector<Vec<D>>& points,
                    Parametrization p = Parametrization::chord);

}  // namespace castel
