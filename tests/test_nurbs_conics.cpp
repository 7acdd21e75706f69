#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/differential_geometry.hpp"
#include "castel/error.hpp"
#include "castel/nurbs_conics.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

constexpr double pi = std::numbers::pi;

// Dense parameters over the domain plus every knot, each knot from both sides.
template <int D>
std::vector<std::pair<double, Side>> samples(const BSpline<D>& c, int n = 400) {
  std::vector<std::pair<double, Side>> t;
  const Domain dom = c.domain();
  for (int i = 0; i <= n; ++i) t.emplace_back(i == n ? dom.last : dom.first + dom.length() * i / n, Side::right);
  for (double u : c.knots()) {
    t.emplace_back(u, Side::left);
    t.emplace_back(u, Side::right);
  }
  return t;
}

// The circle's two properties on the samples: |C - centre| = r to 1e-14 relative and
// curvature 1/r to 1e-12 relative.
template <int D>
void check_circle(const BSpline<D>& c, const Vec<D>& centre, double r) {
  double worst_radius = 0, worst_curvature = 0;
  for (const auto& [t, side] : samples(c)) {
    const auto d = c.derivatives(t, 3, Extrapolation::error, side);
    worst_radius = std::fmax(worst_radius, std::fabs(distance(d[0], centre) - r) / r);
    worst_curvature = std::fmax(worst_curvature, std::fabs(frenet_frame<D>(d).curvature * r - 1));
  }
  BOOST_TEST(worst_radius <= 1e-14);
  BOOST_TEST(worst_curvature <= 1e-12);
}

}  // namespace

BOOST_AUTO_TEST_CASE(full_circle_is_exact_and_closes_with_c1) {
  const Vec2 centre{{1.5, -2}};
  const double r = 2.5;
  const auto c = nurbs_circle(centre, r);
  BOOST_TEST(c.degree() == 2);
  BOOST_TEST(c.pole_count() == 9);
  BOOST_TEST(c.knots() == (std::vector<double>{0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}));
  check_circle(c, centre, r);
  // The curve is also the circle by curvature from the library's own entry point.
  BOOST_TEST(std::fabs(curvature(c, 0.3) * r - 1) <= 1e-12);
  // Quarter points: the axis points, exactly.
  BOOST_TEST(distance(c.evaluate(0.0), Vec2{{4, -2}}) == 0.0);
  BOOST_TEST(distance(c.evaluate(0.25), Vec2{{1.5, 0.5}}) <= 1e-15);
  BOOST_TEST(distance(c.evaluate(0.5), Vec2{{-1, -2}}) <= 1e-15);
  BOOST_TEST((c.evaluate(1.0) == c.evaluate(0.0)));
  // C1 at the seam and at the joints (equal quadrants meet with equal speed).
  const auto end = c.derivatives(1.0, 1, Extrapolation::error, Side::left);
  const auto start = c.derivatives(0.0, 1);
  BOOST_TEST(norm(end[1] - start[1]) <= 1e-13 * norm(start[1]));
  for (double u : {0.25, 0.5, 0.75}) {
    const auto l = c.derivatives(u, 1, Extrapolation::error, Side::left);
    const auto rr = c.derivatives(u, 1, Extrapolation::error, Side::right);
    BOOST_TEST(norm(l[1] - rr[1]) <= 1e-13 * norm(rr[1]));
  }
  // Counter-clockwise: positive signed curvature.
  BOOST_TEST(frenet_frame(c, 0.6).signed_curvature > 0);
}

BOOST_AUTO_TEST_CASE(circle_in_3d) {
  const double s = 1 / std::sqrt(2.0);
  const Vec3 x{{s, s, 0}}, y{{-s / std::sqrt(3.0), s / std::sqrt(3.0), std::sqrt(2.0 / 3.0)}};
  const Vec3 centre{{1, 2, 3}};
  const auto c = nurbs_circle(centre, x, y, 0.75);
  check_circle(c, centre, 0.75);
  const Vec3 normal = cross(x, y);
  for (const auto& [t, side] : samples(c))
    BOOST_TEST(std::fabs(dot(c.evaluate(t, Extrapolation::error, side) - centre, normal)) <= 1e-15);
  BOOST_TEST(distance(c.evaluate(0.25), centre + 0.75 * y) <= 1e-15);
  const auto a = nurbs_arc(centre, x, y, 0.75, 0.5, 2.0);
  check_circle(a, centre, 0.75);
  BOOST_TEST(distance(a.evaluate(1.0), centre + 0.75 * (std::cos(2.5) * x + std::sin(2.5) * y)) <= 1e-15);
  BOOST_TEST(error_message([&] { nurbs_circle(centre, Vec3{{1, 0, 0}}, Vec3{{0, 2, 0}}, 1.0); }) ==
             "x_axis and y_axis must be orthonormal: |x_axis| = 1, |y_axis| = 2, x_axis . y_axis = 0");
}

BOOST_AUTO_TEST_CASE(arcs_of_30_90_180_270_360_degrees) {
  const Vec2 centre{{-1, 0.5}};
  const double r = 3.0, start = 0.4;
  const int degrees[] = {30, 90, 180, 270, 360};
  const int pieces[] = {1, 1, 2, 3, 4};
  for (int k = 0; k < 5; ++k)
    for (double sign : {1.0, -1.0}) {
      const double sweep = sign * degrees[k] * pi / 180;
      const auto a = nurbs_arc(centre, r, start, sweep);
      BOOST_TEST(a.pole_count() == 2 * pieces[k] + 1);
      check_circle(a, centre, r);
      const Vec2 p0 = centre + r * Vec2{{std::cos(start), std::sin(start)}};
      const Vec2 p1 = centre + r * Vec2{{std::cos(start + sweep), std::sin(start + sweep)}};
      BOOST_TEST(distance(a.evaluate(0.0), p0) <= 1e-15 * r);
      BOOST_TEST(distance(a.evaluate(1.0), p1) <= 1e-14 * r);
      // The middle of the parameter range is the middle of the arc (equal pieces).
      const double mid = start + 0.5 * sweep;
      BOOST_TEST(distance(a.evaluate(0.5), centre + r * Vec2{{std::cos(mid), std::sin(mid)}}) <= 1e-14 * r);
      // Clockwise for negative sweeps.
      BOOST_TEST((frenet_frame(a, 0.3).signed_curvature > 0) == (sign > 0));
      if (degrees[k] == 360) {
        BOOST_TEST((a.poles().back() == a.poles().front()));
        const auto e = a.derivatives(1.0, 1, Extrapolation::error, Side::left);
        const auto s = a.derivatives(0.0, 1);
        BOOST_TEST(norm(e[1] - s[1]) <= 1e-13 * norm(s[1]));
      }
    }
}

BOOST_AUTO_TEST_CASE(ellipse_points_satisfy_the_ellipse_equation) {
  // Conjugate, not perpendicular, semi-diameters: C = c + cos(phi) u + sin(phi) v, so with
  // (a, b) = [u v]^-1 (C - c), a^2 + b^2 = 1.
  const Vec2 centre{{2, 1}}, u{{3, 0.5}}, v{{-0.4, 1.2}};
  const auto e = nurbs_ellipse_arc<2>(centre, u, v, -0.3, 2 * pi);
  const double det = cross(u, v);
  for (const auto& [t, side] : samples(e)) {
    const Vec2 q = e.evaluate(t, Extrapolation::error, side) - centre;
    const double a = cross(q, v) / det, b = cross(u, q) / det;
    BOOST_TEST(std::fabs(a * a + b * b - 1) <= 1e-14);
  }
  BOOST_TEST((e.poles().back() == e.poles().front()));
  // 3D, a partial arc: the points lie in the plane of u and v and satisfy the equation.
  const Vec3 c3{{0, 1, -1}}, u3{{2, 0, 1}}, v3{{0, 1, 0.5}};
  const auto e3 = nurbs_ellipse_arc<3>(c3, u3, v3, 1.0, -4.0);
  const Vec3 n = cross(u3, v3);
  for (const auto& [t, side] : samples(e3)) {
    const Vec3 q = e3.evaluate(t, Extrapolation::error, side) - c3;
    BOOST_TEST(std::fabs(dot(q, n)) <= 1e-14 * norm(n));
    // Least squares in the plane: [u v]^T [u v] (a, b) = [u v]^T q.
    const double uu = dot(u3, u3), uv = dot(u3, v3), vv = dot(v3, v3);
    const double g = uu * vv - uv * uv;
    const double a = (vv * dot(u3, q) - uv * dot(v3, q)) / g, b = (uu * dot(v3, q) - uv * dot(u3, q)) / g;
    BOOST_TEST(std::fabs(a * a + b * b - 1) <= 1e-14);
  }
  BOOST_TEST(distance(e3.evaluate(1.0), c3 + std::cos(-3.0) * u3 + std::sin(-3.0) * v3) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_by_name) {
  const Vec2 c{{0, 0}};
  BOOST_TEST(error_message([&] { nurbs_circle(c, 0.0); }) == "radius = 0 must be finite and > 0");
  BOOST_TEST(error_message([&] { nurbs_circle(c, -1.0); }) == "radius = -1 must be finite and > 0");
  BOOST_TEST(error_message([&] { nurbs_arc(c, std::nan(""), 0, 1); }) == "radius = NaN must be finite and > 0");
  BOOST_TEST(error_message([&] { nurbs_arc(c, 1.0, 0.0, 0.0); }) == "sweep = 0 must satisfy 0 < |sweep| <= 2 pi");
  BOOST_TEST(error_message([&] { nurbs_arc(c, 1.0, 0.0, -7.0); }) == "sweep = -7 must satisfy 0 < |sweep| <= 2 pi");
  BOOST_TEST(error_message([&] { nurbs_arc(c, 1.0, INFINITY, 1.0); }) == "start is inf");
  BOOST_TEST(error_message([&] { nurbs_circle(Vec2{{0, NAN}}, 1.0); }) == "center[1] is NaN");
  BOOST_TEST(error_message([&] { nurbs_ellipse_arc<2>(c, {{1, 1}}, {{2, 2}}, 0.0, 1.0); }) ==
             "v is parallel to u (or one of them is zero): the semi-diameters must span the ellipse's plane");
  BOOST_TEST(error_message([&] { nurbs_ellipse_arc<3>({{0, 0, 0}}, {{1, 0, 0}}, {{0, 0, 0}}, 0.0, 1.0); }) ==
             "v is parallel to u (or one of them is zero): the semi-diameters must span the ellipse's plane");
  BOOST_TEST(error_message([&] { nurbs_arc(Vec3{{0, 0, 0}}, {{1, 0, 0}}, {{1, 0, 0}}, 1.0, 0.0, 1.0); }) ==
             "x_axis and y_axis must be orthonormal: |x_axis| = 1, |y_axis| = 1, x_axis . y_axis = 1");
}
