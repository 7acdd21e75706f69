#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "castel/arc_length.hpp"
#include "castel/bezier.hpp"
#include "castel/conics.hpp"
#include "castel/differential_geometry.hpp"
#include "castel/error.hpp"

using namespace castel;
using std::numbers::pi;

// A circular arc of radius r as a rational quadratic has curvature 1/r everywhere and
// lies on the circle (Farin, "Curves and Surfaces for CAGD", §13.6).
BOOST_AUTO_TEST_CASE(rational_quarter_circle_has_curvature_one) {
  const auto q = circular_arc({{0, 0}}, 1.0, 0.0, pi / 2);
  BOOST_TEST(q.weight(1) == std::cos(pi / 4));
  for (int i = 0; i <= 1000; ++i) {
    const double t = i / 1000.0;
    const auto f = frenet_frame(q, t);
    BOOST_TEST(std::fabs(f.curvature - 1.0) <= 1e-14);
    BOOST_TEST(std::fabs(f.signed_curvature - 1.0) <= 1e-14);  // counter-clockwise
    BOOST_TEST(std::fabs(norm(f.point) - 1.0) <= 1e-15);
    BOOST_TEST(norm(f.normal + f.point) <= 1e-14);  // the normal points to the centre
  }
  // Clockwise: negative signed curvature.
  const auto cw = circular_arc({{0, 0}}, 2.0, 0.0, -pi / 3);
  BOOST_TEST(std::fabs(frenet_frame(cw, 0.4).signed_curvature + 0.5) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(circle_arcs_of_any_sweep_below_half_a_turn) {
  for (double sweep : {0.01, 0.5, 1.5, 2.5, 3.1}) {
    const Vec3 c{{1, 2, 3}};
    const double r = 7.5;
    const Vec3 x{{0, 0, 1}}, y{{1, 0, 0}};
    const auto a = circular_arc(c, x, y, r, 0.3, sweep);
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const auto f = frenet_frame(a, t);
      BOOST_TEST(std::fabs(distance(f.point, c) - r) <= 1e-13 * r);
      // C'' of a short arc is a difference of terms of size r that cancel to r sweep^2:
      // rounding grows as eps / sweep^2. Near half a turn the middle pole lies at
      // r / cos(sweep / 2), and rounding grows with that too.
      BOOST_TEST(std::fabs(f.curvature * r - 1.0) <= (1e-15 / (sweep * sweep) + 1e-13) / std::cos(sweep / 2));
      BOOST_TEST(std::fabs(f.torsion) <= 1e-12);  // planar
    }
    // The end point is at angle start + sweep.
    const Vec3 end = c + r * std::cos(0.3 + sweep) * x + r * std::sin(0.3 + sweep) * y;
    BOOST_TEST(distance(a.evaluate(1), end) <= 1e-14 * r);
    // Arc length r * sweep.
    BOOST_TEST(std::fabs(arc_length(a, 1e-12).length - r * sweep) <= 1e-11);
  }
  BOOST_CHECK_THROW(circular_arc({{0, 0}}, 1.0, 0.0, pi), Error);
  BOOST_CHECK_THROW(circular_arc({{0, 0}}, 1.0, 0.0, 0.0), Error);
  BOOST_CHECK_THROW(circular_arc({{0, 0}}, -1.0, 0.0, 1.0), Error);
}

// Ellipse x^2/a^2 + y^2/b^2 = 1: curvature a/b^2 at (+-a, 0) and b/a^2 at (0, +-b).
BOOST_AUTO_TEST_CASE(ellipse_arc_is_exact) {
  const double a = 3, b = 1.5;
  const auto e = ellipse_arc<2>({{0, 0}}, {{a, 0}}, {{0, b}}, -pi / 4, pi / 2);
  for (int i = 0; i <= 100; ++i) {
    const auto p = e.evaluate(i / 100.0);
    BOOST_TEST(std::fabs(p[0] * p[0] / (a * a) + p[1] * p[1] / (b * b) - 1) <= 1e-14);
  }
  BOOST_TEST(std::fabs(curvature(e, 0.5) - a / (b * b)) <= 1e-14);  // at (a, 0)
  const auto top = ellipse_arc<2>({{0, 0}}, {{a, 0}}, {{0, b}}, pi / 4, pi / 2);
  BOOST_TEST(std::fabs(curvature(top, 0.5) - b / (a * a)) <= 1e-14);  // at (0, b)
}

// The twisted cubic (t, t^2, t^3): kappa = |r' x r''| / |r'|^3 with r' x r'' = (6t^2, -6t, 2),
// tau = 12 / |r' x r''|^2 = 3 / (9t^4 + 9t^2 + 1).
BOOST_AUTO_TEST_CASE(twisted_cubic_curvature_and_torsion) {
  const Bezier<3> c({{{0, 0, 0}}, {{1.0 / 3, 0, 0}}, {{2.0 / 3, 1.0 / 3, 0}}, {{1, 1, 1}}});
  for (int i = 0; i <= 50; ++i) {
    const double t = i / 50.0;
    const double cx = std::sqrt(36 * t * t * t * t + 36 * t * t + 4);
    const double speed = std::sqrt(1 + 4 * t * t + 9 * t * t * t * t);
    const auto f = frenet_frame(c, t);
    BOOST_TEST(std::fabs(f.curvature - cx / (speed * speed * speed)) <= 1e-13);
    BOOST_TEST(std::fabs(f.torsion - 3 / (9 * t * t * t * t + 9 * t * t + 1)) <= 1e-13);
    BOOST_TEST(std::fabs(dot(f.tangent, f.normal)) <= 1e-14);
    BOOST_TEST(std::fabs(norm(f.binormal) - 1) <= 1e-14);
  }
}

// Singular points: a cusp has infinite curvature, a line with a double pole is straight.
BOOST_AUTO_TEST_CASE(singular_points_are_named_not_nan) {
  // (t^2, t^3)-like cusp at t = 0: poles with P1 = P0.
  const Bezier<2> cusp({{{0, 0}}, {{0, 0}}, {{1, 0}}, {{1, 1}}});
  const auto f = frenet_frame(cusp, 0.0);
  BOOST_TEST(!f.regular);
  BOOST_TEST(std::isinf(f.curvature));
  BOOST_TEST(norm(f.tangent - Vec2{{1, 0}}) <= 1e-15);  // the direction of P2 - P1
  const Bezier<2> line({{{0, 0}}, {{0, 0}}, {{1, 1}}});
  const auto g = frenet_frame(line, 0.0);
  BOOST_TEST(!g.regular);
  BOOST_TEST(g.curvature == 0.0);
  BOOST_TEST(!g.normal_defined);
  const Bezier<2> point(std::vector<Vec2>{{{1, 1}}, {{1, 1}}});
  BOOST_TEST(!frenet_frame(point, 0.5).regular);
  BOOST_TEST(frenet_frame(point, 0.5).curvature == 0.0);
}

// Arc length of the parabola (t, t^2) on [0, 1]: (2 sqrt 5 + asinh 2) / 4.
BOOST_AUTO_TEST_CASE(arc_length_and_its_inverse) {
  const Bezier<2> parabola({{{0, 0}}, {{0.5, 0}}, {{1, 1}}});
  const double exact = (2 * std::sqrt(5.0) + std::asinh(2.0)) / 4;
  for (double tol : {1e-4, 1e-8, 1e-12}) {
    const auto l = arc_length(parabola, tol);
    BOOST_TEST(std::fabs(l.length - exact) <= tol);
    BOOST_TEST(l.error_estimate <= tol);
  }
  // The inverse: the length from 0 to parameter_at_length(s) is s.
  for (double frac : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    const double s = frac * exact;
    const double t = parameter_at_length(parabola, s, 1e-12);
    BOOST_TEST(std::fabs(arc_length(parabola, 0.0, t, 1e-13).length - s) <= 1e-11);
  }
  BOOST_CHECK_THROW(parameter_at_length(parabola, 2 * exact), Error);
  BOOST_CHECK_THROW(arc_length(parabola, 0.5, 0.2), Error);
}
