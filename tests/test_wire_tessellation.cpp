#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/bspline_reparametrization.hpp"
#include "castel/bspline_split_join.hpp"
#include "castel/nurbs_conics.hpp"
#include "castel/wire_tessellation.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

template <int D>
bool same_bits(const Vec<D>& a, const Vec<D>& b) {
  return std::memcmp(a.c.data(), b.c.data(), sizeof(double) * D) == 0;
}

// The true largest distance from the curve over one segment's parameter range to the chord
// between the (possibly moved) polyline vertices, by dense sampling.
template <int D>
double sampled_deviation(const BSpline<D>& c, double t0, double t1, const Vec<D>& a, const Vec<D>& b) {
  double worst = 0;
  for (int k = 0; k <= 400; ++k) worst = std::max(worst, test::distance_to_segment(c.evaluate(t0 + (t1 - t0) * (k / 400.0)), a, b));
  return worst;
}

// Every segment of every link within its reported bound, measured on the curve itself.
template <int D>
void check_bounds(const std::vector<ChainLink<D>>& links, const WireTessellation<D>& w) {
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto& t = w.curves[i];
    BOOST_TEST_REQUIRE(t.deviation_bounds.size() + 1 == t.points.size());
    for (std::size_t s = 0; s + 1 < t.points.size(); ++s) {
      const double lo = std::min(t.params[s], t.params[s + 1]), hi = std::max(t.params[s], t.params[s + 1]);
      BOOST_TEST(sampled_deviation(*links[i].curve, lo, hi, t.points[s], t.points[s + 1]) <= t.deviation_bounds[s],
                 "link " << i << " segment " << s);
    }
  }
}

// A quarter arc of radius 1 from (1, 0) to (0, 1), and a cubic from (0, 1 + dy) onwards.
BSpline<2> arc() { return nurbs_arc({{0, 0}}, 1.0, 0.0, std::numbers::pi / 2); }
BSpline<2> tail(double dy) {
  return BSpline<2>(3, {0, 0, 0, 0, 1, 1, 1, 1},
                    {Vec2{{0, 1 + dy}}, Vec2{{-0.5, 1 + dy}}, Vec2{{-1, 0.5}}, Vec2{{-1.5, 0.8}}});
}

}  // namespace

BOOST_AUTO_TEST_CASE(curves_that_meet_share_their_joint_unchanged) {
  const BSpline<2> a = arc(), b = tail(0);
  const TessellationOptions o = TessellationOptions(1e-3);
  const std::vector<ChainLink<2>> links{{&a, false}, {&b, false}};
  const auto w = tessellate_wire(links, false, o);
  const auto ta = tessellate(a, o), tb = tessellate(b, o);
  BOOST_TEST_REQUIRE(w.joints.size() == 1u);
  BOOST_TEST(w.joints[0].shared);
  BOOST_TEST(w.joints[0].gap <= 1e-15);  // the arc ends at (0, 1) to rounding
  BOOST_TEST(same_bits(w.curves[0].points.back(), w.curves[1].points.front()));
  BOOST_TEST(w.watertight);
  BOOST_TEST(!w.closed);
  // The polylines are the curves' own, the joint's vertex once in the wire.
  BOOST_TEST(w.curves[0].params == ta.params, boost::test_tools::per_element());
  BOOST_TEST(w.curves[1].params == tb.params, boost::test_tools::per_element());
  BOOST_TEST(w.points.size() == ta.points.size() + tb.points.size() - 1);
  BOOST_TEST(w.link_starts == (std::vector<std::size_t>{0, ta.points.size() - 1}), boost::test_tools::per_element());
  BOOST_TEST(same_bits(w.points[w.link_starts[1]], w.curves[1].points.front()));
  BOOST_TEST(w.max_deviation <= 1e-3 + 1e-15);
  check_bounds(links, w);
}

BOOST_AUTO_TEST_CASE(a_gap_below_the_tolerance_is_closed_at_its_midpoint) {
  const double tol = 1e-3, gap = 6e-4;
  const BSpline<2> a = arc(), b = tail(gap);
  const TessellationOptions o = TessellationOptions(tol);
  const std::vector<ChainLink<2>> links{{&a, false}, {&b, false}};
  const auto w = tessellate_wire(links, false, o);
  const auto ta = tessellate(a, o), tb = tessellate(b, o);
  BOOST_TEST_REQUIRE(w.joints.size() == 1u);
  BOOST_TEST(w.joints[0].gap == gap, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(w.joints[0].shared);
  BOOST_TEST(w.watertight);
  const Vec2 mid = 0.5 * (ta.points.back() + tb.points.front());
  BOOST_TEST(same_bits(w.joints[0].point, mid));
  BOOST_TEST(same_bits(w.curves[0].points.back(), mid));
  BOOST_TEST(same_bits(w.curves[1].points.front(), mid));
  // Each end moved by gap / 2 off its curve; the segments it ends are certified again
  // against it and halved where that is over the tolerance: every bound keeps the tolerance,
  // the other segments are untouched, and a moved end at most adds vertices.
  for (const auto& c : w.curves)
    for (double e : c.deviation_bounds) BOOST_TEST(e <= tol);
  BOOST_TEST(w.curves[0].deviation_bounds.back() >= distance(ta.points.back(), mid));
  BOOST_TEST(w.curves[1].deviation_bounds.front() >= distance(tb.points.front(), mid));
  BOOST_TEST(w.curves[0].deviation_bounds.front() == ta.deviation_bounds.front());
  BOOST_TEST(w.curves[1].deviation_bounds.back() == tb.deviation_bounds.back());
  BOOST_TEST(w.max_deviation <= tol);
  BOOST_TEST(w.points.size() >= ta.points.size() + tb.points.size() - 1);
  BOOST_TEST(w.points.size() <= ta.points.size() + tb.points.size() + 3);
  check_bounds(links, w);
}

BOOST_AUTO_TEST_CASE(a_gap_above_the_tolerance_is_reported_and_kept) {
  const double tol = 1e-3, gap = 2.5e-3;
  const BSpline<2> a = arc(), b = tail(gap);
  const TessellationOptions o = TessellationOptions(tol);
  const std::vector<ChainLink<2>> links{{&a, false}, {&b, false}};
  const auto w = tessellate_wire(links, false, o);
  const auto ta = tessellate(a, o), tb = tessellate(b, o);
  BOOST_TEST(!w.joints[0].shared);
  BOOST_TEST(w.joints[0].gap == gap, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(!w.watertight);
  BOOST_TEST(same_bits(w.curves[0].points.back(), ta.points.back()));
  BOOST_TEST(same_bits(w.curves[1].points.front(), tb.points.front()));
  BOOST_TEST(w.curves[0].deviation_bounds == ta.deviation_bounds, boost::test_tools::per_element());
  // Both ends in the wire's polyline: the gap is a segment of it.
  BOOST_TEST(w.points.size() == ta.points.size() + tb.points.size());
  BOOST_TEST(w.link_starts[1] == ta.points.size());
  BOOST_TEST(w.max_deviation <= tol);
}

BOOST_AUTO_TEST_CASE(a_reversed_link_runs_from_its_end) {
  // The tail run backwards, then the arc backwards: the wire goes from (-1.5, 0.8) to (1, 0).
  const BSpline<2> a = arc(), b = tail(0);
  const TessellationOptions o = TessellationOptions(1e-4);
  const std::vector<ChainLink<2>> links{{&b, true}, {&a, true}};
  const auto w = tessellate_wire(links, false, o);
  const auto tb = tessellate(b, o);
  const auto& rb = w.curves[0];
  BOOST_TEST_REQUIRE(rb.params.size() == tb.params.size());
  const std::size_t n = tb.params.size();
  for (std::size_t i = 0; i < n; ++i) BOOST_TEST(rb.params[i] == tb.params[n - 1 - i]);
  BOOST_TEST(rb.params.front() == 1.0);
  BOOST_TEST(rb.points.front()[0] == -1.5);
  for (std::size_t s = 0; s + 2 < n; ++s) BOOST_TEST(rb.deviation_bounds[s] == tb.deviation_bounds[n - 2 - s]);
  // Its last segment ends at the joint with the arc, whose ends differ by rounding: it may grow by that.
  BOOST_TEST(rb.deviation_bounds[n - 2] >= tb.deviation_bounds[0]);
  BOOST_TEST(rb.deviation_bounds[n - 2] <= tb.deviation_bounds[0] + w.joints[0].gap / 2 + 1e-18);
  // forced: the reversed indices, increasing.
  BOOST_TEST_REQUIRE(rb.forced.size() == tb.forced.size());
  for (std::size_t f = 0; f < rb.forced.size(); ++f) BOOST_TEST(rb.forced[f] == n - 1 - tb.forced[tb.forced.size() - 1 - f]);
  BOOST_TEST(rb.forced.front() == 0u);
  BOOST_TEST(w.joints[0].shared);
  BOOST_TEST(same_bits(w.curves[0].points.back(), w.curves[1].points.front()));
  BOOST_TEST(w.points.back()[0] == 1.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(w.points.back()[1] == 0.0);
  check_bounds(links, w);
}

BOOST_AUTO_TEST_CASE(closed_wires_end_at_their_first_point) {
  // A circle cut in three, the middle piece reversed (and its link too), in 3D: the three
  // joints shared bit for bit, the wire's last point its first.
  const BSpline<3> circle = nurbs_circle({{0, 0, 1}}, {{1, 0, 0}}, {{0, 1, 0}}, 5.0);
  const Domain d = circle.domain();
  auto [first, rest] = split(circle, d.first + d.length() / 3);
  auto [second, third] = split(rest, d.first + 2 * d.length() / 3);
  const BSpline<3> second_reversed = reverse(second);
  const TessellationOptions o = TessellationOptions(1e-3);
  const std::vector<ChainLink<3>> links{{&first, false}, {&second_reversed, true}, {&third, false}};
  const auto w = tessellate_wire(links, true, o);
  BOOST_TEST(w.closed);
  BOOST_TEST_REQUIRE(w.joints.size() == 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    BOOST_TEST(w.joints[j].shared);
    BOOST_TEST(w.joints[j].gap <= 1e-12);
    BOOST_TEST(same_bits(w.curves[j].points.back(), w.curves[(j + 1) % 3].points.front()), "joint " << j);
  }
  BOOST_TEST(w.watertight);
  BOOST_TEST(same_bits(w.points.front(), w.points.back()));
  std::size_t total = 0;
  for (const auto& t : w.curves) total += t.points.size();
  BOOST_TEST(w.points.size() == total - 2);  // two inner joints once each; the closing one is the first point again
  BOOST_TEST(w.max_deviation <= 1e-3 + 1e-12);
  check_bounds(links, w);

  // One closed curve alone: its seam is the joint, its first and last vertex the same bits.
  const std::vector<ChainLink<3>> alone{{&circle, false}};
  const auto c = tessellate_wire(alone, true, o);
  BOOST_TEST_REQUIRE(c.joints.size() == 1u);
  BOOST_TEST(c.joints[0].shared);
  BOOST_TEST(same_bits(c.curves[0].points.front(), c.curves[0].points.back()));
  BOOST_TEST(c.points.size() == c.curves[0].points.size());
  BOOST_TEST(same_bits(c.points.front(), c.points.back()));

  // Open at the seam by more than the tolerance: the gap is reported and drawn as a segment.
  const BSpline<3> open_arc = nurbs_arc({{0, 0, 1}}, {{1, 0, 0}}, {{0, 1, 0}}, 5.0, 0.0, 1.99 * std::numbers::pi);
  const std::vector<ChainLink<3>> one{{&open_arc, false}};
  const auto g = tessellate_wire(one, true, o);
  BOOST_TEST(!g.joints[0].shared);
  BOOST_TEST(g.joints[0].gap == 2 * 5.0 * std::sin(0.005 * std::numbers::pi), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(!g.watertight);
  BOOST_TEST(g.points.size() == g.curves[0].points.size() + 1);
  BOOST_TEST(same_bits(g.points.front(), g.points.back()));
}

BOOST_AUTO_TEST_CASE(bad_input) {
  const BSpline<2> a = arc();
  const TessellationOptions o = TessellationOptions(1e-3);
  BOOST_TEST(error_message([&] { tessellate_wire<2>({}, false, o); }) == "links must hold at least one curve");
  BOOST_TEST(error_message([&] { tessellate_wire<2>({{&a, false}, {nullptr, false}}, false, o); }) ==
             "links[1].curve is null");
  BOOST_TEST(error_message([&] { tessellate_wire<2>({{&a, false}}, false, TessellationOptions(0)); })
                 .rfind("links[0]: tolerance = 0 must be finite and > 0", 0) == 0u);
  BOOST_TEST(error_message([&] { join_tessellations<2>({{&a, false}}, {}, false, 1e-3); }) ==
             "forward holds 0 tessellations for 1 links");
  BOOST_TEST(error_message([&] { join_tessellations<2>({{&a, false}}, {tessellate(a, o)}, false, NAN); }) ==
             "tolerance = NaN must be finite and > 0");
}
