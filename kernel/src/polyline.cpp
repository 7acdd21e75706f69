#include "castel/polyline.hpp"

namespace castel {

template <int D>
BSpline<D> polyline(const std::vector<Vec<D>>& points, const std::vector<double>& params) {
  check_points(points, 2, "points");
  check_parameters(params, points.size(), "params");
  std::vector<double> knots;
  knots.reserve(params.size() + 2);
  knots.push_back(params.front());
  knots.insert(knots.end(), params.begin(), params.end());
  knots.push_back(params.back());
  return BSpline<D>(1, std::move(knots), points);
}

template <int D>
BSpline<D> polyline(const std::vector<Vec<D>>& points, Parametrization p) {
  check_points(points, 2, "points");
  return polyline(points, parametrize(points, p));
}

template BSpline<2> polyline(const std::vector<Vec<2>>&, const std::vector<double>&);
template BSpline<3> polyline(const std::vector<Vec<3>>&, const std::vector<double>&);
template BSpline<2> polyline(const std::vector<Vec<2>>&, Parametrization);
template BSpline<3> polyline(const std::vector<Vec<3>>&, Parametrization);

}  // namespace castel
