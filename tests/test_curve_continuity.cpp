#include <boost/test/unit_test.hpp>
#include <numbers>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/curve_continuity.hpp"
#include "castel/knot_insertion.hpp"
#include "castel/nurbs_conics.hpp"

using namespace castel;

BOOST_AUTO_TEST_CASE(interior_knots_whatever_their_multiplicity) {
  // A cubic with a simple knot (C2 by construction), then the same knot tripled (still the
  // same curve: C2, G2), then a double knot at a pole that makes a corner (G0).
  const BSpline<2> smooth(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1},
                          {Vec2{{0, 0}}, Vec2{{1, 2}}, Vec2{{2, 2}}, Vec2{{3, 0}}, Vec2{{4, 1}}});
  const auto simple = knot_continuity(smooth);
  BOOST_TEST_REQUIRE(simple.size() == 1u);
  BOOST_TEST(simple[0].t == 0.5);
  BOOST_TEST(simple[0].multiplicity == 1);
  BOOST_TEST(simple[0].joint.C == 2);
  BOOST_TEST(simple[0].joint.G >= 2);
  const auto tripled = knot_continuity(insert_knot(smooth, 0.5, 2));
  BOOST_TEST_REQUIRE(tripled.size() == 1u);
  BOOST_TEST(tripled[0].multiplicity == 3);
  BOOST_TEST(tripled[0].joint.C == 2);
  BOOST_TEST(tripled[0].joint.G == simple[0].joint.G);
  const BSpline<2> corner(2, {0, 0, 0, 1, 1, 2, 2, 2},
                          {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, 0}}, Vec2{{3, 1}}, Vec2{{4, 0}}});
  const auto c = knot_continuity(corner);
  BOOST_TEST_REQUIRE(c.size() == 1u);
  BOOST_TEST(c[0].joint.G == 0);
  BOOST_TEST(c[0].joint.angle_deg == 90.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(seams) {
  // A uniform periodic cubic: C2 across its seam.
  const BSpline<2> periodic(3, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10},
                            {Vec2{{0, 0}}, Vec2{{2, 0}}, Vec2{{3, 2}}, Vec2{{1, 3}}, Vec2{{0, 0}},
                             Vec2{{2, 0}}, Vec2{{3, 2}}},
                            {}, true);
  const auto s = seam_continuity(periodic);
  BOOST_TEST_REQUIRE(s.has_value());
  BOOST_TEST(s->C == 2);
  BOOST_TEST(s->G >= 2);
  // A closed clamped triangle-like quadratic: its seam is a corner; an open curve has none.
  const BSpline<2> closed(2, {0, 0, 0, 1, 2, 2, 2}, {Vec2{{0, 0}}, Vec2{{2, 0}}, Vec2{{1, 2}}, Vec2{{0, 0}}});
  BOOST_TEST(seam_continuity(closed)->G == 0);
  const BSpline<2> open(2, {0, 0, 0, 1, 1, 1}, {Vec2{{0, 0}}, Vec2{{2, 0}}, Vec2{{1, 2}}});
  BOOST_TEST(!seam_continuity(open).has_value());
  // A periodic quadratic with a double knot at its seam (period 3, the intervals repeat): it
  // passes through its pole (0, 1), arriving from the pole (1, 2) along (-1, -1) and leaving
  // towards (0, 0) along (0, -1): a 45 degree corner at the seam, C1 at its simple knots.
  const BSpline<2> seam_corner(2, {-1, 0, 0, 1, 2, 3, 3, 4, 5},
                               {Vec2{{0, 1}}, Vec2{{0, 0}}, Vec2{{2, 0}}, Vec2{{1, 2}}, Vec2{{0, 1}}, Vec2{{0, 0}}},
                               {}, true);
  const auto corner = seam_continuity(seam_corner);
  BOOST_TEST_REQUIRE(corner.has_value());
  BOOST_TEST(corner->G == 0);
  BOOST_TEST(corner->C == 0);
  BOOST_TEST(corner->gap == 0.0);
  BOOST_TEST(corner->angle_deg == 45.0, boost::test_tools::tolerance(1e-13));
  for (const auto& k : knot_continuity(seam_corner)) {
    BOOST_TEST(k.multiplicity == 1);
    BOOST_TEST(k.joint.C == 1);
    BOOST_TEST(k.joint.G >= 1);
  }
}

BOOST_AUTO_TEST_CASE(coincident_poles_and_zero_length_curves) {
  // A cubic whose first two poles coincide: C'(0) = 3 (P1 - P0) = 0, the tangent from
  // C''(0) = 6 (P2 - 2 P1 + P0), along +x: the line before it joins it G1, with the reason.
  const BSpline<2> line(1, {0, 0, 1, 1}, {Vec2{{-1, 0}}, Vec2{{0, 0}}});
  const BSpline<2> doubled(3, {0, 0, 0, 0, 1, 1, 1, 1}, {Vec2{{0, 0}}, Vec2{{0, 0}}, Vec2{{1, 0}}, Vec2{{2, 1}}});
  const auto j = chain_continuity<2>({{&line, false}, {&doubled, false}}, false);
  BOOST_TEST(j[0].G == 1);
  BOOST_TEST(j[0].angle_deg == 0.0);
  BOOST_TEST(!j[0].speed_ratio.has_value());
  BOOST_TEST(j[0].reason.starts_with("first derivative vanishes"));
  // The same wire run backwards: the cubic arrives at its doubled pole travelling along -x
  // (C' = 0 there, the direction of travel -C'' coming in), the line leaves along -x: G1.
  const auto back = chain_continuity<2>({{&doubled, true}, {&line, true}}, false);
  BOOST_TEST(back[0].G == 1);
  BOOST_TEST(back[0].angle_deg == 0.0);
  // A cubic with a doubled pole at an interior double knot: C' = 0 on both sides, the curve
  // passes smoothly (G1), not a cusp.
  const BSpline<2> through(3, {0, 0, 0, 0, 1, 1, 2, 2, 2, 2},
                           {Vec2{{-2, 1}}, Vec2{{-1, 0}}, Vec2{{0, 0}}, Vec2{{0, 0}}, Vec2{{1, 0}}, Vec2{{2, 1}}});
  const auto k = knot_continuity(through);
  BOOST_TEST_REQUIRE(k.size() == 1u);
  BOOST_TEST(k[0].joint.G == 1);
  BOOST_TEST(k[0].joint.angle_deg == 0.0);
  // A curve of zero length (all its poles at one point) inside a wire: G0 on both sides.
  const BSpline<2> point(2, {0, 0, 0, 1, 1, 1}, {Vec2{{0, 0}}, Vec2{{0, 0}}, Vec2{{0, 0}}});
  const auto z = chain_continuity<2>({{&line, false}, {&point, false}, {&doubled, false}}, false);
  BOOST_TEST_REQUIRE(z.size() == 2u);
  BOOST_TEST(z[0].G == 0);
  BOOST_TEST(z[0].reason == "zero-length curve going out");
  BOOST_TEST(z[1].G == 0);
  BOOST_TEST(z[1].reason == "zero-length curve coming in");
  BOOST_TEST_REQUIRE(seam_continuity(point).has_value());  // its ends meet: a seam, G0 at best
  BOOST_TEST(seam_continuity(point)->G == 0);
}

BOOST_AUTO_TEST_CASE(a_line_meets_an_arc_tangentially) {
  // The line (-2, 0) -> (0, 0), then the exact quarter circle of radius 1/2 about (0, 1/2)
  // from (0, 0), counter-clockwise: the same tangent (+x), curvature 0 against 2: G1, not G2.
  const BSpline<2> line(1, {0, 0, 1, 1}, {Vec2{{-2, 0}}, Vec2{{0, 0}}});
  const BSpline<2> arc = nurbs_arc(Vec2{{0, 0.5}}, 0.5, -std::numbers::pi / 2, std::numbers::pi / 2);
  const auto j = chain_continuity<2>({{&line, false}, {&arc, false}}, false);
  BOOST_TEST_REQUIRE(j.size() == 1u);
  BOOST_TEST(j[0].gap <= 1e-16);
  BOOST_TEST(j[0].angle_deg <= 1e-12);
  BOOST_TEST(j[0].G == 1);
  BOOST_TEST(j[0].curvature_in == 0.0);
  BOOST_TEST(j[0].curvature_out == 2.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(j[0].curvature_rel == 1.0);
  BOOST_TEST(j[0].reason == "straight on one side, curved on the other");
}

BOOST_AUTO_TEST_CASE(chains_respect_orientation) {
  // (0,0) -> (1,0), then a line stored from (2,0) to (1,0) and run reversed: one straight
  // line, G3; run as stored, its start (2,0) is 1 away: a gap.
  const BSpline<2> first(1, {0, 0, 1, 1}, {Vec2{{0, 0}}, Vec2{{1, 0}}});
  const BSpline<2> second(1, {0, 0, 1, 1}, {Vec2{{2, 0}}, Vec2{{1, 0}}});
  const auto joined = chain_continuity<2>({{&first, false}, {&second, true}}, false);
  BOOST_TEST_REQUIRE(joined.size() == 1u);
  BOOST_TEST(joined[0].G == 3);
  BOOST_TEST(joined[0].C == 3);  // the same speed, no higher derivatives
  const auto gap = chain_continuity<2>({{&first, false}, {&second, false}}, false);
  BOOST_TEST(gap[0].G == -1);
  BOOST_TEST(gap[0].gap == 1.0);
  // Closed: the second's end (reversed: (2,0)) back to the first's start (0,0): a gap of 2.
  const auto loop = chain_continuity<2>({{&first, false}, {&second, true}}, true);
  BOOST_TEST_REQUIRE(loop.size() == 2u);
  BOOST_TEST(loop[1].gap == 2.0);
  BOOST_TEST(!chain_ends_meet<2>({{&first, false}, {&second, true}}, 1.0));
  BOOST_TEST(chain_ends_meet<2>({{&first, false}, {&second, true}}, 2.0));
  BOOST_TEST(chain_ends_meet<2>({{&first, false}, {&first, true}}, 0.0));  // out and back
  // Into itself reversed: a cusp, 180 degrees.
  const auto back = chain_continuity<2>({{&first, false}, {&first, true}}, false);
  BOOST_TEST(back[0].angle_deg == 180.0);
  BOOST_TEST(back[0].G == 0);
}
