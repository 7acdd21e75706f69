#include "castel/conics.hpp"

#include <cmath>
#include <numbers>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

namespace {

void check_sweep(double start, double sweep) {
  if (!std::isfinite(start)) throw Error("start = " + fmt_number(start) + " must be finite");
  if (!std::isfinite(sweep) || sweep == 0.0 || !(std::fabs(sweep) < std::numbers::pi))
    throw Error("sweep = " + fmt_number(sweep) +
                " must satisfy 0 < |sweep| < pi: one rational quadratic spans less than half "
                "a turn; split larger arcs");
}

}  // namespace

template <int D>
Bezier<D> ellipse_arc(const Vec<D>& center, const Vec<D>& u, const Vec<D>& v, double start,
                      double sweep) {
  check_sweep(start, sweep);
  if (!is_finite(center) || !is_finite(u) || !is_finite(v))
    throw Error("ellipse_arc: centre and axes must be finite");
  if (!(cross_norm(u, v) > 0)) throw Error("ellipse_arc: the axes u and v are parallel or zero");
  const double half = 0.5 * sweep, mid = start + half;
  const double w = std::cos(half);
  auto at = [&](double phi, double scale) {
    return center + (scale * std::cos(phi)) * u + (scale * std::sin(phi)) * v;
  };
  // The tangents at both ends meet at the point of angle `mid` at distance 1/cos(half).
  return Bezier<D>({at(start, 1.0), at(mid, 1.0 / w), at(start + sweep, 1.0)}, {1.0, w, 1.0});
}

Bezier<2> circular_arc(const Vec<2>& center, double radius, double start, double sweep) {
  if (!std::isfinite(radius) || !(radius > 0))
    throw Error("radius = " + fmt_number(radius) + " must be finite and > 0");
  return ellipse_arc<2>(center, {{radius, 0}}, {{0, radius}}, start, sweep);
}

Bezier<3> circular_arc(const Vec<3>& center, const Vec<3>& x_axis, const Vec<3>& y_axis,
                       double radius, double start, double sweep) {
  if (!std::isfinite(radius) || !(radius > 0))
    throw Error("radius = " + fmt_number(radius) + " must be finite and > 0");
  const double nx = norm(x_axis), ny = norm(y_axis);
  if (!(std::fabs(nx - 1) < 1e-12 && std::fabs(ny - 1) < 1e-12 &&
        std::fabs(dot(x_axis, y_axis)) < 1e-12))
    throw Error("circular_arc: x_axis and y_axis must be orthonormal");
  return ellipse_arc<3>(center, radius * x_axis, radius * y_axis, start, sweep);
}

template Bezier<2> ellipse_arc(const Vec<2>&, const Vec<2>&, const Vec<2>&, double, double);
template Bezier<3> ellipse_arc(const Vec<3>&, const Vec<3>&, const Vec<3>&, double, double);

}  // namespace castel
