#include "castel/curvature_comb.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "castel/differential_geometry.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

template <int D>
CurvatureComb<D> curvature_comb(const BSpline<D>& curve, int teeth_per_span) {
  if (teeth_per_span < 1)
    throw Error("teeth_per_span = " + std::to_string(teeth_per_span) + " must be at least 1");
  std::vector<double> breaks{curve.domain().first};
  for (const auto& knot : curve.interior_knots()) breaks.push_back(knot.first);
  breaks.push_back(curve.domain().last);
  const std::size_t n = static_cast<std::size_t>(teeth_per_span);
  const std::size_t spans = breaks.size() - 1;
  if (spans > max_comb_teeth / (n + 1))
    throw Error("teeth_per_span = " + std::to_string(teeth_per_span) + " over " + std::to_string(spans) +
                " knot spans would make " + fmt_number(static_cast<double>(spans) * static_cast<double>(n + 1)) +
                " teeth; the limit is " + std::to_string(max_comb_teeth));
  CurvatureComb<D> comb;
  comb.teeth.reserve(spans * (n + 1));
  for (std::size_t s = 0; s < spans; ++s) {
    const double a = breaks[s], b = breaks[s + 1];
    for (std::size_t i = 0; i <= n; ++i) {
      const double t = i == n ? b : a + (b - a) * static_cast<double>(i) / static_cast<double>(n);
      const Side side = i == n ? Side::left : Side::right;
      const FrenetFrame<D> f = frenet_frame<D>(curve.derivatives(t, 3, Extrapolation::error, side), b - a);
      CombTooth<D> tooth{t, side, f.point, {}, D == 2 ? f.signed_curvature : f.curvature};
      if (f.normal_defined) tooth.curvature_vector = f.curvature * f.normal;
      if (std::isfinite(tooth.curvature))
        comb.largest_curvature = std::max(comb.largest_curvature, std::abs(tooth.curvature));
      comb.teeth.push_back(tooth);
    }
  }
  return comb;
}

template <int D>
double comb_scale(const std::vector<CurvatureComb<D>>& combs, double length) {
  if (!(std::isfinite(length) && length > 0)) throw Error("length = " + fmt_number(length) + " must be finite and > 0");
  std::vector<double> k;
  for (const auto& comb : combs)
    for (const auto& tooth : comb.teeth)
      if (std::isfinite(tooth.curvature) && tooth.curvature != 0) k.push_back(std::abs(tooth.curvature));
  if (k.empty()) return 0;
  // The nearest-rank 95th percentile.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(k.size()))) - 1;
  std::nth_element(k.begin(), k.begin() + static_cast<std::ptrdiff_t>(rank), k.end());
  return length / k[rank];
}

template CurvatureComb<2> curvature_comb<2>(const BSpline<2>&, int);
template CurvatureComb<3> curvature_comb<3>(const BSpline<3>&, int);
template double comb_scale<2>(const std::vector<CurvatureComb<2>>&, double);
template double comb_scale<3>(const std::vector<CurvatureComb<3>>&, double);

}  // namespace castel
