#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "castel/curvature_comb.hpp"
#include "castel/nurbs_conics.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

BOOST_AUTO_TEST_CASE(a_circle_has_teeth_of_one_length_pointing_out) {
  // Radius 2 about (1, -1), counter-clockwise: k = 1/2 everywhere, K towards the centre, and
  // at scale s every tip is at distance 2 + s/2 from the centre.
  const Vec2 centre{{1, -1}};
  const auto comb = curvature_comb(nurbs_circle(centre, 2.0), 8);
  BOOST_TEST(comb.teeth.size() == 4u * 9u);  // 4 quadrant spans, 9 teeth each
  BOOST_TEST(comb.largest_curvature == 0.5, boost::test_tools::tolerance(1e-14));
  for (std::size_t i = 0; i < comb.teeth.size(); ++i) {
    const auto& tooth = comb.teeth[i];
    BOOST_TEST(tooth.curvature == 0.5, boost::test_tools::tolerance(1e-14));  // positive: turning left
    BOOST_TEST(distance(tooth.point + 4.0 * tooth.curvature_vector, centre) <= 1e-13);
    BOOST_TEST(distance(comb.tip(i, 3.0), centre) == 3.5, boost::test_tools::tolerance(1e-14));
  }
  // Each knot has a tooth from either side, at the same point.
  BOOST_TEST(comb.teeth[8].t == comb.teeth[9].t);
  BOOST_TEST((comb.teeth[8].side == Side::left && comb.teeth[9].side == Side::right));
  BOOST_TEST(distance(comb.teeth[8].point, comb.teeth[9].point) <= 1e-15);
}

BOOST_AUTO_TEST_CASE(a_3d_circle_points_its_teeth_away_from_its_centre) {
  const Vec3 centre{{0, 1, 2}};
  const auto c = nurbs_circle(centre, Vec3{{0, 0, 1}}, Vec3{{1, 0, 0}}, 0.25);
  const auto comb = curvature_comb(c, 4);
  for (std::size_t i = 0; i < comb.teeth.size(); ++i) {
    BOOST_TEST(comb.teeth[i].curvature == 4.0, boost::test_tools::tolerance(1e-13));
    BOOST_TEST(distance(comb.tip(i, 0.0625), centre) == 0.5, boost::test_tools::tolerance(1e-13));
  }
}

BOOST_AUTO_TEST_CASE(the_parabola_has_its_closed_form_curvature) {
  // y = x^2 for x in [-1, 1] as a quadratic Bézier piece: k(x) = 2 / (1 + 4x^2)^(3/2).
  const BSpline<2> parabola(2, {-1, -1, -1, 1, 1, 1}, {Vec2{{-1, 1}}, Vec2{{0, -1}}, Vec2{{1, 1}}});
  const auto comb = curvature_comb(parabola, 10);
  BOOST_TEST_REQUIRE(comb.teeth.size() == 11u);
  for (const auto& tooth : comb.teeth) {
    const double x = tooth.point[0];
    BOOST_TEST(x == tooth.t, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(tooth.curvature == 2 / std::pow(1 + 4 * x * x, 1.5), boost::test_tools::tolerance(1e-14));
  }
  BOOST_TEST(comb.largest_curvature == 2.0, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(teeth_change_sides_at_an_inflection_and_step_at_a_curvature_jump) {
  // y = x^3 - x as a cubic Bézier on [-1, 1] (poles by blossoming): the signed curvature is
  // 6x / (1 + (3x^2 - 1)^2)^(3/2), negative left of 0 and positive right of it.
  const BSpline<2> s(3, {-1, -1, -1, -1, 1, 1, 1, 1},
                     {Vec2{{-1, 0}}, Vec2{{-1.0 / 3, 4.0 / 3}}, Vec2{{1.0 / 3, -4.0 / 3}}, Vec2{{1, 0}}});
  const auto comb = curvature_comb(s, 4);
  for (const auto& tooth : comb.teeth) {
    const double x = tooth.t, y1 = 3 * x * x - 1;
    BOOST_TEST(tooth.curvature == 6 * x / std::pow(1 + y1 * y1, 1.5), boost::test_tools::tolerance(1e-13));
  }
  BOOST_TEST(comb.teeth[1].curvature < 0);
  BOOST_TEST(comb.teeth[2].curvature == 0.0);  // the inflection: no normal, a tooth of length 0
  BOOST_TEST(norm(comb.teeth[2].curvature_vector) == 0.0);
  BOOST_TEST(comb.teeth[3].curvature > 0);
  // A quadratic that is straight on [0, 1] and bends on [1, 2]: at the knot the left tooth
  // has k = 0 and the right one k = |x' y'' - y' x''| / |C'|^3 = 2 (C' = (1, 0) and
  // C'' = (1, 2) from the right, by the derivative poles of The NURBS Book eq. 3.8).
  const BSpline<2> line_then_bend(2, {0, 0, 0, 1, 2, 2, 2}, {Vec2{{0, 0}}, Vec2{{1, 0}}, Vec2{{2, 0}}, Vec2{{3, 1}}});
  const auto jump = curvature_comb(line_then_bend, 2);
  BOOST_TEST_REQUIRE(jump.teeth.size() == 6u);
  BOOST_TEST(jump.teeth[2].curvature == 0.0);
  BOOST_TEST(jump.teeth[3].curvature == 2.0, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(a_cusp_has_an_infinite_curvature_and_no_length) {
  // C'(1/2) = 0 for the poles (0,0), (1,1), (0,1), (1,0): a cusp in the middle.
  const BSpline<2> cusp(3, {0, 0, 0, 0, 1, 1, 1, 1}, {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{0, 1}}, Vec2{{1, 0}}});
  const auto comb = curvature_comb(cusp, 2);
  BOOST_TEST(std::isinf(comb.teeth[1].curvature));
  BOOST_TEST(distance(comb.tip(1, 10.0), comb.teeth[1].point) == 0.0);
  BOOST_TEST(std::isfinite(comb.largest_curvature));
  BOOST_TEST(comb.largest_curvature > 0);
}

BOOST_AUTO_TEST_CASE(one_scale_for_combs_drawn_together) {
  // Radii 1 and 2, 36 teeth each: the 95th percentile of the 72 curvatures is 1 (the
  // nearest rank, 69th of 72).
  const std::vector<CurvatureComb<2>> combs{curvature_comb(nurbs_circle(Vec2{{0, 0}}, 1.0), 8),
                                            curvature_comb(nurbs_circle(Vec2{{5, 0}}, 2.0), 8)};
  BOOST_TEST(comb_scale(combs, 0.3) == 0.3, boost::test_tools::tolerance(1e-14));
  // One circle of radius 1 among 19 of radius 2: 95% of the teeth have k = 1/2, which sets
  // the scale, and radius 1's teeth come out twice as long.
  std::vector<CurvatureComb<2>> mostly_r2(19, combs[1]);
  mostly_r2.push_back(combs[0]);
  BOOST_TEST(comb_scale(mostly_r2, 0.3) == 0.6, boost::test_tools::tolerance(1e-14));
  const BSpline<2> line(1, {0, 0, 1, 1}, {Vec2{{0, 0}}, Vec2{{1, 1}}});
  BOOST_TEST(comb_scale(std::vector<CurvatureComb<2>>{curvature_comb(line)}, 1.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_arguments_say_what_is_wrong) {
  const auto circle = nurbs_circle(Vec2{{0, 0}}, 1.0);
  BOOST_TEST(error_message([&] { curvature_comb(circle, 0); }) == "teeth_per_span = 0 must be at least 1");
  BOOST_TEST(error_message([&] { curvature_comb(circle, 3'000'000); }) ==
             "teeth_per_span = 3000000 over 4 knot spans would make 12000004 teeth; the limit is 10000000");
  const std::vector<CurvatureComb<2>> combs{curvature_comb(circle)};
  BOOST_TEST(error_message([&] { comb_scale(combs, 0.0); }) == "length = 0 must be finite and > 0");
  BOOST_TEST(error_message([&] { comb_scale(combs, std::nan("")); }) == "length = NaN must be finite and > 0");
}
