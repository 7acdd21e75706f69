#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "castel/bspline_decomposition.hpp"
#include "castel/nurbs_conics.hpp"
#include "castel/tessellation.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

// The largest sampled distance from the curve to its polyline, segment by segment (200
// samples each): a check of the certificate from outside it.
template <int D>
double sampled_deviation(const BSpline<D>& c, const Tessellation<D>& t, std::size_t i) {
  double worst = 0;
  for (int k = 0; k <= 200; ++k) {
    const double u = t.params[i] + (t.params[i + 1] - t.params[i]) * k / 200.0;
    worst = std::max(worst, test::distance_to_segment(c.evaluate(u, Extrapolation::clamp), t.points[i], t.points[i + 1]));
  }
  return worst;
}

template <int D>
void check_certified(const BSpline<D>& c, const Tessellation<D>& t, double tol) {
  BOOST_TEST_REQUIRE(t.params.size() == t.points.size());
  BOOST_TEST_REQUIRE(t.deviation_bounds.size() + 1 == t.params.size());
  BOOST_TEST(t.params.front() == c.domain().first);
  BOOST_TEST(t.params.back() == c.domain().last);
  for (std::size_t i = 0; i + 1 < t.params.size(); ++i) {
    BOOST_TEST(t.params[i] < t.params[i + 1]);
    BOOST_TEST(t.deviation_bounds[i] <= tol);
    BOOST_TEST(sampled_deviation(c, t, i) <= t.deviation_bounds[i] * (1 + 1e-9));
  }
  BOOST_TEST(t.max_deviation == *std::max_element(t.deviation_bounds.begin(), t.deviation_bounds.end()));
}

// The vertices are the curve's points: at the forced vertices the kernel's own (evaluate,
// bit for bit), elsewhere de Casteljau on the Bézier pieces, which may differ from evaluate
// by rounding. The header's "a few ulps of the largest coordinate" is checked as 4 (degree + 2)
// ulps (3.4 at most measured on these curves).
template <int D>
double check_on_curve(const BSpline<D>& c, const Tessellation<D>& t) {
  double coordinate = 0;
  for (const auto& p : c.poles())
    for (double x : p.c) coordinate = std::max(coordinate, std::abs(x));
  const double ulp = std::numeric_limits<double>::epsilon() * coordinate;
  double worst = 0;
  for (std::size_t i = 0; i < t.params.size(); ++i) {
    const Vec<D> p = c.evaluate(t.params[i], Extrapolation::error, i + 1 == t.params.size() ? Side::left : Side::right);
    if (std::binary_search(t.forced.begin(), t.forced.end(), i)) BOOST_TEST((t.points[i] == p), "forced vertex " << i);
    worst = std::max(worst, distance(t.points[i], p) / ulp);
  }
  BOOST_TEST(worst <= 4.0 * (c.degree() + 2));
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_curves_are_certified_with_close_to_the_fewest_points) {
  // 120 random B-splines, degrees 1 to 9, rational or not, clamped or unclamped, 2D, at
  // 1e-3 of their size: every chord within its bound (sampled), every bound within the
  // tolerance, the points the kernel's, and the count near N* (ceil(N*) per run between
  // forced vertices is the floor).
  std::mt19937 rng(613);
  std::vector<double> ratios;
  double worst_ulps = 0;
  for (int trial = 0; trial < 120; ++trial) {
    test::RandomBSpline o;
    o.rational = trial % 3 == 0;
    o.max_spans = 5;
    const auto c = test::random_bspline<2>(rng, 1 + trial % 9, o);
    double size = 0;
    for (const auto& p : c.poles()) size = std::max(size, distance(p, c.poles()[0]));
    const double tol = 1e-3 * size;
    const auto t = tessellate(c, {tol});
    check_certified(c, t, tol);
    worst_ulps = std::max(worst_ulps, check_on_curve(c, t));
    const double star = optimal_segment_count(c, tol);
    const auto n = static_cast<double>(t.params.size() - 1);
    BOOST_TEST(n <= 1.5 * star + static_cast<double>(t.forced.size()) + 1);
    if (star >= 4 && t.forced.size() == 2) ratios.push_back(n / star);
  }
  std::sort(ratios.begin(), ratios.end());
  BOOST_TEST_REQUIRE(ratios.size() >= 20u);
  BOOST_TEST_MESSAGE("N / N* without forced vertices inside, over " << ratios.size() << " curves: median "
                                                                    << ratios[ratios.size() / 2] << ", worst "
                                                                    << ratios.back() << "; vertices off evaluate by at most " << worst_ulps << " ulps");
  BOOST_TEST(ratios[ratios.size() / 2] <= 1.05);  // 1.028 measured
}

BOOST_AUTO_TEST_CASE(corners_knots_and_cusps_are_vertices) {
  // A quadratic with a double knot at 1 (a corner there) and a cubic piece with a cusp at
  // its middle (C'(1/2) = 0 for the poles (0,0), (1,1), (0,1), (1,0)).
  const BSpline<2> corner(2, {0, 0, 0, 1, 1, 2, 2, 2},
                          {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, 0}}, Vec2{{3, 1}}, Vec2{{4, 0}}});
  const auto t = tessellate(corner, {1e-3});
  check_certified(corner, t, 1e-3);
  BOOST_TEST(std::count(t.params.begin(), t.params.end(), 1.0) == 1);
  BOOST_TEST(t.forced.size() == 3u);
  BOOST_TEST(t.params[t.forced[1]] == 1.0);
  const BSpline<2> cusp = to_bspline(Bezier<2>({Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{0, 1}}, Vec2{{1, 0}}}));
  const auto u = tessellate(cusp, {1e-4});
  check_certified(cusp, u, 1e-4);
  BOOST_TEST_REQUIRE(u.forced.size() == 3u);
  BOOST_TEST(u.params[u.forced[1]] == 0.5, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(closed_and_periodic_curves) {
  // A periodic cubic (one period, its ends the same point) and a circle: the last point the
  // first, and more than one chord.
  const BSpline<2> periodic(3, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10},
                            {Vec2{{0, 0}}, Vec2{{2, 0}}, Vec2{{3, 2}}, Vec2{{1, 3}}, Vec2{{0, 0}}, Vec2{{2, 0}},
                             Vec2{{3, 2}}},
                            {}, true);
  for (double tol : {1e-1, 1e-3}) {
    const auto t = tessellate(periodic, {tol});
    check_certified(periodic, t, tol);
    BOOST_TEST(distance(t.points.front(), t.points.back()) <= 1e-15);
    BOOST_TEST(t.params.size() >= 3u);
  }
  // A full circle: its quadrant knots are double (C0 by multiplicity), so four runs of
  // ceil of a quarter of N*, each within one of the exact minimum 2 pi / (2 acos(1 - tol / r)) / 4.
  const auto circle = nurbs_circle(Vec2{{0, 0}}, 100.0);
  const auto c = tessellate(circle, {0.25});
  check_certified(circle, c, 0.25);
  const double quarter = std::numbers::pi / 2 / (2 * std::acos(1 - 0.25 / 100));
  BOOST_TEST(c.params.size() - 1 == 4 * static_cast<std::size_t>(std::ceil(quarter)));
}

BOOST_AUTO_TEST_CASE(a_run_just_short_of_fewer_chords_gets_them) {
  // Arcs of k times the longest chord's angle 2 acos(1 - tol / r), less 1e-4 of it: k chords
  // (the bound is exact on an arc). The 0.99 window alone leaves up to 0.25% of each chord
  // and so a k + 1st; the narrow-window retry, its first trials from the run's own chords,
  // must take it back.
  const double r = 100, tol = 0.25, longest = 2 * std::acos(1 - tol / r);
  for (int k = 3; k <= 10; ++k) {
    const auto arc = nurbs_arc(Vec2{{0, 0}}, r, 0.3, k * longest * (1 - 1e-4));
    const auto t = tessellate(arc, {tol});
    check_certified(arc, t, tol);
    BOOST_TEST(t.params.size() - 1 == static_cast<std::size_t>(k), "k = " << k);
  }
}

BOOST_AUTO_TEST_CASE(limits_on_angle_length_and_count) {
  const BSpline<2> s = to_bspline(Bezier<2>({Vec2{{0, 0}}, Vec2{{0, 100}}, Vec2{{100, 100}}, Vec2{{100, 0}}}));
  const auto plain = tessellate(s, {0.25});
  // The reference of peers.md §4: N* = 10 sqrt 3 = 17.32 at 0.25; kurbo's flattening takes 19.
  BOOST_TEST(optimal_segment_count(s, 0.25) == 10 * std::sqrt(3.0), boost::test_tools::tolerance(1e-6));
  BOOST_TEST(plain.params.size() - 1 == 18u);
  TessellationOptions o{0.25};
  o.max_angle_deg = 2.0;
  const auto a = tessellate(s, o);
  check_certified(s, a, 0.25);
  for (std::size_t i = 1; i + 1 < a.points.size(); ++i) {
    const Vec2 u = a.points[i] - a.points[i - 1], v = a.points[i + 1] - a.points[i];
    BOOST_TEST(std::atan2(std::abs(cross(u, v)), dot(u, v)) * 180 / std::numbers::pi <= 2.0 + 1e-9);
  }
  o = {0.25};
  o.max_length = 3.0;
  const auto l = tessellate(s, o);
  check_certified(s, l, 0.25);
  for (std::size_t i = 0; i + 1 < l.points.size(); ++i) BOOST_TEST(distance(l.points[i], l.points[i + 1]) <= 3.0);
  o = {10.0};
  o.min_points = 40;
  const auto m = tessellate(s, o);
  check_certified(s, m, 10.0);
  BOOST_TEST(m.params.size() == 40u);
}

BOOST_AUTO_TEST_CASE(tiny_straight_and_zero_length_curves) {
  const BSpline<3> tiny(3, {0, 0, 0, 0, 1, 1, 1, 1},
                        {Vec3{{0, 0, 0}}, Vec3{{1e-7, 2e-7, 0}}, Vec3{{3e-7, 1e-7, 1e-7}}, Vec3{{4e-7, 0, 0}}});
  const auto t = tessellate(tiny, {1e-4});
  BOOST_TEST(t.params.size() == 2u);
  check_certified(tiny, t, 1e-4);
  const BSpline<2> line(1, {0, 0, 1, 1}, {Vec2{{0, 0}}, Vec2{{5, 5}}});
  BOOST_TEST(tessellate(line, {1e-9}).params.size() == 2u);
  const BSpline<2> point(2, {0, 0, 0, 1, 1, 1}, {Vec2{{1, 1}}, Vec2{{1, 1}}, Vec2{{1, 1}}});
  const auto z = tessellate(point, {1e-3});
  BOOST_TEST(z.max_deviation <= 1e-3);
}

BOOST_AUTO_TEST_CASE(bad_input_says_what_is_wrong) {
  const auto circle = nurbs_circle(Vec2{{0, 0}}, 1.0);
  BOOST_TEST(error_message([&] { tessellate(circle, {0.0}); }) == "tolerance = 0 must be finite and > 0");
  BOOST_TEST(error_message([&] { tessellate(circle, {std::nan("")}); }) == "tolerance = NaN must be finite and > 0");
  TessellationOptions o{1e-3};
  o.max_angle_deg = -1.0;
  BOOST_TEST(error_message([&] { tessellate(circle, o); }) == "max_angle_deg = -1 must be finite and > 0");
  o = {1e-3};
  o.min_points = 10;
  o.max_points = 5;
  BOOST_TEST(error_message([&] { tessellate(circle, o); }) == "min_points = 10 is above max_points = 5");
  // A tolerance that would need more points than allowed says how many (N* = 2 pi / sqrt(8e-10)).
  o = {1e-10};
  o.max_points = 1000;
  const std::string many = error_message([&] { tessellate(circle, o); });
  BOOST_TEST(many.starts_with("tolerance = 1e-10 needs about 2221"), many);  // N* = 222143, and the quadrants
  BOOST_TEST(many.ends_with(" points, above max_points = 1000"), many);
  // Below the rounding of the coordinates nothing can be certified.
  const BSpline<2> far(1, {0, 0, 1, 1}, {Vec2{{1e8, 0}}, Vec2{{1e8, 1}}});
  BOOST_TEST(error_message([&] { tessellate(far, {1e-9}); }).starts_with("tolerance = 1e-09 is below what doubles resolve"));
}
