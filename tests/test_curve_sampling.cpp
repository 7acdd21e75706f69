#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "castel/arc_length.hpp"
#include "castel/bspline.hpp"
#include "castel/curve_sampling.hpp"
#include "castel/nurbs_conics.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

// The arc length between consecutive samples, measured far tighter than the sampling asked.
template <int D>
void check_spacing(const BSpline<D>& c, const ArcLengthSamples<D>& s, double tol) {
  BOOST_TEST_REQUIRE(s.params.size() == s.points.size());
  const Domain d = c.domain();
  BOOST_TEST(s.params.front() == d.first);
  BOOST_TEST(s.params.back() == d.last);
  for (std::size_t i = 0; i + 1 < s.params.size(); ++i) {
    BOOST_TEST_REQUIRE(s.params[i] <= s.params[i + 1]);
    const double piece = arc_length(c, s.params[i], s.params[i + 1], 1e-4 * tol).length;
    BOOST_TEST(std::fabs(piece - s.spacing) <= tol, "spacing " << i << ": " << piece << " against " << s.spacing);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_parameters_include_both_ends) {
  const auto t = uniform_parameters({0, 2}, 5);
  BOOST_TEST(t == (std::vector<double>{0, 0.5, 1, 1.5, 2}), boost::test_tools::per_element());
  const auto u = uniform_parameters({0.1, 0.7}, 7);
  BOOST_TEST(u.size() == 7u);
  BOOST_TEST(u.front() == 0.1);
  BOOST_TEST(u.back() == 0.7);
  for (std::size_t i = 0; i + 1 < u.size(); ++i) BOOST_TEST(u[i + 1] - u[i] == 0.1, boost::test_tools::tolerance(1e-14));
  // -0.1 + (1e-17 - -0.1) rounds to 1.39e-17: the last parameter is set to the domain's end exactly.
  const auto v = uniform_parameters({-0.1, 1e-17}, 3);
  BOOST_TEST(v.back() == 1e-17);
  BOOST_TEST(error_message([] { uniform_parameters({0, 1}, 1); }) == "n = 1 must be >= 2 (both ends are samples)");
  BOOST_TEST(error_message([] { uniform_parameters({0, NAN}, 3); }) == "domain = [0, NaN] must be a finite interval");
}

BOOST_AUTO_TEST_CASE(a_line_of_uniform_speed) {
  // Poles equally spaced on a line: C(t) = (3t, 4t) with |C'| = 5, so uniform parameters are
  // equally spaced along it and arc-length sampling gives the same parameters back.
  const BSpline<2> line(3, {0, 0, 0, 0, 1, 1, 1, 1}, {Vec2{{0, 0}}, Vec2{{1, 4.0 / 3}}, Vec2{{2, 8.0 / 3}}, Vec2{{3, 4}}});
  const auto u = uniform_samples(line, 11);
  BOOST_TEST_REQUIRE(u.points.size() == 11u);
  for (std::size_t i = 0; i + 1 < 11; ++i)
    BOOST_TEST(distance(u.points[i], u.points[i + 1]) == 0.5, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(u.points.back()[0] == 3.0);
  const auto a = arc_length_samples(line, 11, 1e-10);
  BOOST_TEST(a.length == 5.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(a.spacing == 0.5, boost::test_tools::tolerance(1e-12));
  for (std::size_t i = 0; i < 11; ++i) BOOST_TEST(std::fabs(a.params[i] - u.params[i]) <= 1e-10 / 5);
  check_spacing(line, a, 1e-10);
}

BOOST_AUTO_TEST_CASE(a_circle_equally_spaced_in_arc_length) {
  // The rational quadratic circle of radius 2 has a speed that varies by a factor of 2 over
  // each quadrant; arc-length samples lie 2 pi r / 12 apart, 30 degrees between neighbours.
  const BSpline<2> circle = nurbs_circle({{1, -1}}, 2.0);
  const double tol = 1e-9;
  const auto s = arc_length_samples(circle, 13, tol);
  BOOST_TEST(s.length == 4 * std::numbers::pi, boost::test_tools::tolerance(1e-12));
  check_spacing(circle, s, tol);
  for (std::size_t i = 0; i + 1 < 13; ++i) {
    const Vec2 a = s.points[i] - Vec2{{1, -1}}, b = s.points[i + 1] - Vec2{{1, -1}};
    const double angle = std::atan2(a[0] * b[1] - a[1] * b[0], dot(a, b));
    // Arc = r * angle: within tol of the spacing, so the angle within tol / r of 30 degrees.
    BOOST_TEST(std::fabs(angle - std::numbers::pi / 6) <= tol / 2, "angle " << i << " = " << angle);
  }
  // Uniform parameters are not: the first quadrant's samples are unevenly spread.
  const auto u = uniform_samples(circle, 13);
  const double first = distance(u.points[0], u.points[1]), second = distance(u.points[1], u.points[2]);
  BOOST_TEST(std::fabs(first - second) > 1e-3);
}

BOOST_AUTO_TEST_CASE(uneven_speed_corners_and_zero_speed) {
  // Clustered poles (speed from near 0 to large), a corner at a double knot, a zero speed at
  // the start (coincident first poles), in 3D: every spacing within the tolerance.
  const BSpline<3> uneven(3, {0, 0, 0, 0, 0.2, 0.3, 1, 1, 1, 1},
                          {Vec3{{0, 0, 0}}, Vec3{{0, 0, 0}}, Vec3{{0.01, 0.02, 0}}, Vec3{{3, 1, 2}}, Vec3{{4, -2, 1}},
                           Vec3{{10, 0, 0}}});
  for (double tol : {1e-4, 1e-9}) check_spacing(uneven, arc_length_samples(uneven, 40, tol), tol);
  const BSpline<2> corner(2, {0, 0, 0, 1, 1, 2, 2, 2},
                          {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, 0}}, Vec2{{3, 1}}, Vec2{{4, 0}}});
  check_spacing(corner, arc_length_samples(corner, 7, 1e-8), 1e-8);
}

BOOST_AUTO_TEST_CASE(a_curve_of_zero_length) {
  const BSpline<2> point(2, {0, 0, 0, 1, 1, 1}, {Vec2{{1, 2}}, Vec2{{1, 2}}, Vec2{{1, 2}}});
  const auto s = arc_length_samples(point, 5, 1e-9);
  BOOST_TEST(s.length == 0.0);
  BOOST_TEST(s.spacing == 0.0);
  BOOST_TEST_REQUIRE(s.points.size() == 5u);
  for (const auto& p : s.points) BOOST_TEST((p == Vec2{{1, 2}}));
  for (std::size_t i = 0; i + 1 < 5; ++i) BOOST_TEST(s.params[i] <= s.params[i + 1]);
}

BOOST_AUTO_TEST_CASE(bad_counts_and_tolerances) {
  const BSpline<2> c(1, {0, 0, 1, 1}, {Vec2{{0, 0}}, Vec2{{1, 0}}});
  BOOST_TEST(error_message([&] { arc_length_samples(c, 1); }) == "n = 1 must be >= 2 (both ends are samples)");
  BOOST_TEST(error_message([&] { uniform_samples(c, 0); }) == "n = 0 must be >= 2 (both ends are samples)");
  BOOST_TEST(error_message([&] { arc_length_samples(c, 3, 0.0); }) == "tolerance = 0 must be finite and > 0");
  BOOST_TEST(error_message([&] { arc_length_samples(c, 3, -1e-3); }) == "tolerance = -0.001 must be finite and > 0");
  BOOST_TEST(error_message([&] { arc_length_samples(c, 3, NAN); }) == "tolerance = NaN must be finite and > 0");
  BOOST_TEST(error_message([&] { arc_length_samples(c, 3, INFINITY); }) == "tolerance = inf must be finite and > 0");
}
