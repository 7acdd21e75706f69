#include "castel/bezier_subdivision.hpp"

#include <cmath>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

namespace {

void check_split_parameter(double t, const char* what) {
  if (!std::isfinite(t) || !(t > 0.0) || !(t < 1.0))
    throw Error(std::string(what) + " = " + fmt_number(t) + " must lie strictly inside (0, 1)");
}

}  // namespace

template <int D>
std::pair<Bezier<D>, Bezier<D>> split(const Bezier<D>& curve, double t) {
  check_split_parameter(t, "t");
  if (!curve.is_rational()) {
    auto [l, r] = detail::de_casteljau_split(curve.poles(), t);
    return {Bezier<D>(std::move(l)), Bezier<D>(std::move(r))};
  }
  auto [l, r] = detail::de_casteljau_split(curve.homogeneous(), t);
  return {Bezier<D>::from_homogeneous(l), Bezier<D>::from_homogeneous(r)};
}

template <int D>
Bezier<D> segment(const Bezier<D>& curve, double t0, double t1) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 >= 0.0) || !(t1 <= 1.0) || !(t0 < t1))
    throw Error("segment [t0, t1] = [" + fmt_number(t0) + ", " + fmt_number(t1) +
                "] must satisfy 0 <= t0 < t1 <= 1");
  if (t0 == 0.0 && t1 == 1.0) return curve;
  if (t0 == 0.0) return split(curve, t1).first;
  auto right = split(curve, t0).second;
  if (t1 == 1.0) return right;
  return split(right, (t1 - t0) / (1.0 - t0)).first;
}

template std::pair<Bezier<2>, Bezier<2>> split(const Bezier<2>&, double);
template std::pair<Bezier<3>, Bezier<3>> split(const Bezier<3>&, double);
template Bezier<2> segment(const Bezier<2>&, double, double);
template Bezier<3> segment(const Bezier<3>&, double, double);

}  // namespace castel
