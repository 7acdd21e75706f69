#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/de_boor.hpp"
#include "castel/error.hpp"
#include "castel/polyline.hpp"
#include "support.hpp"

using namespace castel;

using castel::test::error_message;

// The NURBS Book, Ex. 2.3 (pp. 68-72), as recomputed in ../shared/notes/peers.md R1:
// p = 2, U = {0,0,0,1,2,3,4,4,5,5,5}, u = 5/2: span 4, N = [1/8, 3/4, 1/8],
// N' = [-1/2, 0, 1/2], N'' = [1, -2, 1].
BOOST_AUTO_TEST_CASE(nurbs_book_example_2_3) {
  const std::vector<double> u{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
  std::vector<Vec2> poles(8);
  const BSpline<2> c(2, u, poles);
  BOOST_TEST(c.find_span(2.5) == 4);
  const auto n = basis_function_derivatives(4, 2.5, 2, 2, u);
  const double expected[3][3] = {{0.125, 0.75, 0.125}, {-0.5, 0, 0.5}, {1, -2, 1}};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) BOOST_TEST(n[k][j] == expected[k][j], boost::test_tools::tolerance(1e-15));
  const auto knots = c.interior_knots();
  BOOST_TEST(knots.size() == 4u);
  BOOST_TEST(knots[3].first == 4.0);
  BOOST_TEST(knots[3].second == 2);
}

// ../shared/notes/peers.md R2 (geomdl test_evaluate.py): p = 2, U = {0,0,0,1,1,1},
// P = (1,1,0), (2,1,-1), (2,2,0): C(1/4) = (23/16, 17/16, -3/8), C(1/2) = (7/4, 5/4, -1/2).
BOOST_AUTO_TEST_CASE(quadratic_bezier_as_bspline) {
  const std::vector<Vec3> p{{{1, 1, 0}}, {{2, 1, -1}}, {{2, 2, 0}}};
  const BSpline<3> c(2, {0, 0, 0, 1, 1, 1}, p);
  const Bezier<3> b(p);
  BOOST_TEST(norm(c.evaluate(0.25) - Vec3{{23.0 / 16, 17.0 / 16, -3.0 / 8}}) <= 1e-15);
  BOOST_TEST(norm(c.evaluate(0.5) - Vec3{{7.0 / 4, 5.0 / 4, -0.5}}) <= 1e-15);
  BOOST_TEST(norm(c.evaluate(0.75) - Vec3{{31.0 / 16, 25.0 / 16, -3.0 / 8}}) <= 1e-15);
  BOOST_TEST(norm(c.evaluate(1.0) - Vec3{{2, 2, 0}}) == 0.0);
  // Weights all 1: the same curve.
  const BSpline<3> w(2, {0, 0, 0, 1, 1, 1}, p, {1, 1, 1});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t01(0, 1);
  for (int i = 0; i < 50; ++i) {
    const double t = t01(rng);
    const auto dc = c.derivatives(t, 3), dw = w.derivatives(t, 3), db = b.derivatives(t, 3);
    for (int k = 0; k <= 3; ++k) {
      BOOST_TEST(norm(dc[k] - db[k]) <= 1e-13);
      BOOST_TEST(norm(dw[k] - db[k]) <= 1e-13);
    }
  }
}

// One-sided limits at a knot of a polyline: the left and right derivatives are the
// slopes of the two segments.
BOOST_AUTO_TEST_CASE(one_sided_derivatives_at_a_knot) {
  const auto p = polyline<2>({{{0, 0}}, {{1, 1}}, {{3, 1}}}, std::vector<double>{0, 1, 2});
  const auto left = p.derivatives(1.0, 1, Extrapolation::error, Side::left);
  const auto right = p.derivatives(1.0, 1, Extrapolation::error, Side::right);
  BOOST_TEST(norm(left[0] - Vec2{{1, 1}}) == 0.0);
  BOOST_TEST(norm(right[0] - Vec2{{1, 1}}) == 0.0);
  BOOST_TEST(norm(left[1] - Vec2{{1, 1}}) <= 1e-15);
  BOOST_TEST(norm(right[1] - Vec2{{2, 0}}) <= 1e-15);
  // Ends: the one non-empty span is used from either side.
  BOOST_TEST(norm(p.derivatives(0.0, 1, Extrapolation::error, Side::left)[1] - Vec2{{1, 1}}) <= 1e-15);
  BOOST_TEST(norm(p.derivatives(2.0, 1, Extrapolation::error, Side::right)[1] - Vec2{{2, 0}}) <= 1e-15);
}

BOOST_AUTO_TEST_CASE(polyline_interpolates_with_chord_length) {
  const std::vector<Vec3> pts{{{0, 0, 0}}, {{3, 4, 0}}, {{3, 4, 12}}};
  const auto p = polyline(pts);
  BOOST_TEST(p.degree() == 1);
  BOOST_TEST(p.domain().first == 0.0);
  BOOST_TEST(p.domain().last == 17.0);  // 5 + 12
  BOOST_TEST(norm(p.evaluate(5.0) - pts[1]) == 0.0);
  BOOST_TEST(norm(p.evaluate(17.0) - pts[2]) == 0.0);
  BOOST_TEST(norm(p.evaluate(2.5) - Vec3{{1.5, 2, 0}}) <= 1e-15);
  // Chord length makes the speed 1 everywhere.
  for (double t : {0.5, 4.0, 7.0, 16.0}) BOOST_TEST(std::fabs(norm(p.derivatives(t, 1)[1]) - 1.0) <= 1e-15);
  const auto u = polyline(pts, Parametrization::uniform);
  BOOST_TEST(u.domain().last == 2.0);
  BOOST_TEST(error_message([] { polyline<2>({{{0, 0}}, {{0, 0}}, {{1, 1}}}); }) ==
             "points[1] coincides with points[0]: chord parametrization needs distinct consecutive points");
}

BOOST_AUTO_TEST_CASE(periodic_curves_wrap) {
  // A uniform periodic quadratic over 4 distinct poles, stored unwrapped (6 poles).
  const std::vector<Vec2> d{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  std::vector<Vec2> p(d.begin(), d.end());
  p.push_back(d[0]);
  p.push_back(d[1]);
  std::vector<double> u;
  for (int i = 0; i <= 8; ++i) u.push_back(i);
  const BSpline<2> c(2, u, p, {}, true);
  const Domain dom = c.domain();
  BOOST_TEST(dom.first == 2.0);
  BOOST_TEST(dom.last == 6.0);
  BOOST_TEST(norm(c.evaluate(dom.first) - c.evaluate(dom.last)) <= 1e-15);
  const auto wrap = Extrapolation::extend;
  BOOST_TEST(norm(c.evaluate(2.3) - c.evaluate(6.3, wrap)) <= 1e-15);
  BOOST_TEST(norm(c.evaluate(2.3) - c.evaluate(-1.7, wrap)) <= 1e-14);
  BOOST_TEST(norm(c.evaluate(6.0) - c.evaluate(7.5, Extrapolation::clamp)) == 0.0);
  BOOST_TEST(norm(de_boor(c, 7.1, wrap) - c.evaluate(7.1, wrap)) <= 1e-15);
  BOOST_TEST(error_message([&] { c.evaluate(6.3); }) ==
             "t = 6.3 is outside the period [2, 6] of a periodic curve (extrapolation policy: error; extend wraps it)");
  // C1 across the seam of a periodic quadratic.
  const auto l = c.derivatives(6.0, 1, Extrapolation::error, Side::left);
  const auto r = c.derivatives(2.0, 1, Extrapolation::error, Side::right);
  BOOST_TEST(norm(l[1] - r[1]) <= 1e-14);
  auto bad = p;
  bad[5] = {{9, 9}};
  BOOST_TEST(error_message([&] { BSpline<2>(2, u, bad, {}, true); }) ==
             "poles: a periodic curve repeats its first degree poles at its end: poles[5] differs from poles[1]");
}

BOOST_AUTO_TEST_CASE(validation_names_the_fault) {
  const std::vector<Vec2> p5(5);
  BOOST_TEST(error_message([&] { BSpline<2>(3, {0, 0, 0, 0, 0.4, 0.3, 1, 1, 1}, p5); }) ==
             "knots must be non-decreasing: knots[5] = 0.3 < knots[4] = 0.4");
  BOOST_TEST(error_message([&] { BSpline<2>(3, {0, 0, 0, 0, 1, 1, 1, 1}, p5); }) ==
             "knots: 9 are needed (poles 5 + degree 3 + 1), got 8");
  BOOST_TEST(error_message([&] { BSpline<2>(0, {0, 1}, std::vector<Vec2>(1)); }) == "degree = 0 must be >= 1");
  BOOST_TEST(error_message([&] { BSpline<2>(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, p5, {1, 1, -1, 1, 1}); }) ==
             "weights[2] = -1 must be finite and > 0");
  BOOST_TEST(error_message([&] { BSpline<2>(2, {0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1}, std::vector<Vec2>(7)); }) ==
             "knots[3] = 0.5 has multiplicity 4, more than degree + 1 = 3 inside the domain");
  BOOST_TEST(error_message([&] { BSpline<2>(3, {0, 0, 0, 0, std::nan(""), 1, 1, 1, 1}, p5); }) == "knots[4] is NaN");
  const BSpline<2> ok(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, p5);
  BOOST_TEST(error_message([&] { ok.evaluate(1.5); }) ==
             "t = 1.5 is outside the domain [0, 1] (extrapolation policy: error)");
  BOOST_TEST(error_message([&] { ok.evaluate(std::nan("")); }) == "t is NaN");
}

// A periodic knot vector far from 0 (as a document stores it, knots
// 1048575.5 + k/6 rounded) was refused: the period check allowed 1e-12, rounding gives 1e-10.
BOOST_AUTO_TEST_CASE(periodic_knots_far_from_zero_are_accepted) {
  const std::vector<Vec2> d{{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 0}}, {{6, 1}}, {{7, 3}}};
  std::vector<Vec2> p(d.begin(), d.end());
  p.insert(p.end(), d.begin(), d.begin() + 3);
  std::vector<double> u;
  for (int k = 0; k <= 12; ++k) u.push_back(1048575.5 + k / 6.0);
  const BSpline<2> c(3, u, p, {}, true);
  BOOST_TEST(c.is_periodic());
  // Closed up to the knots' own rounding (2.3e-10 of a period 1, poles of size 7).
  BOOST_TEST(norm(c.evaluate(c.domain().first) - c.evaluate(c.domain().last)) <= 1e-8);
  // A real defect in the period is still refused: 1e-6 is thousands of ulps of 2^20.
  u[12] += 1e-6;
  BOOST_TEST(error_message([&] { BSpline<2>(3, u, p, {}, true); }) ==
             "knots: a periodic curve repeats its knot intervals with period 1, but knots[12] - "
             "knots[6] = 1.0000010000076145");
}

// de Boor's triangle against the basis-function sum: geomdl's R2 values (peers.md) exactly,
// then random rational and broken curves to rounding, both sides of every knot (periodic
// ones in periodic_curves_wrap).
BOOST_AUTO_TEST_CASE(de_boor_agrees_with_the_basis_functions) {
  const std::vector<Vec3> p{{{1, 1, 0}}, {{2, 1, -1}}, {{2, 2, 0}}};
  const BSpline<3> q(2, {0, 0, 0, 1, 1, 1}, p);
  BOOST_TEST(norm(de_boor(q, 0.25) - Vec3{{23.0 / 16, 17.0 / 16, -3.0 / 8}}) == 0.0);
  BOOST_TEST(norm(de_boor(q, 0.75) - Vec3{{31.0 / 16, 25.0 / 16, -3.0 / 8}}) == 0.0);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(-1, 1), weight(0.2, 5), step(0.1, 2);
  for (int trial = 0; trial < 60; ++trial) {
    const int degree = 1 + trial % 5;
    const std::size_t n = static_cast<std::size_t>(degree) + 2 + static_cast<std::size_t>(trial % 7);
    std::vector<Vec2> poles(n);
    for (auto& v : poles) v = {{10 * unit(rng), 10 * unit(rng)}};
    std::vector<double> w;
    if (trial % 2)
      for (std::size_t i = 0; i < n; ++i) w.push_back(weight(rng));
    const std::size_t p1 = static_cast<std::size_t>(degree) + 1, m = n - p1;  // interior knots
    std::vector<double> interior(m);
    for (std::size_t i = 0; i < m; ++i) interior[i] = (i ? interior[i - 1] : 0.0) + step(rng);
    if (trial % 3 == 0 && m >= p1)
      for (std::size_t i = 1; i < p1; ++i) interior[i] = interior[0];  // a break: multiplicity p + 1
    std::vector<double> knots(p1, 0.0);
    knots.insert(knots.end(), interior.begin(), interior.end());
    knots.insert(knots.end(), p1, (m ? interior.back() : 0.0) + step(rng));
    const BSpline<2> c(degree, knots, poles, w);
    const double size = trial % 2 ? 10 * 5 / 0.2 : 10;  // the poles' box, times max w / min w
    for (const auto& [u, multiplicity] : c.interior_knots())
      for (Side side : {Side::left, Side::right})
        BOOST_TEST(norm(de_boor(c, u, Extrapolation::error, side) - c.evaluate(u, Extrapolation::error, side)) <=
                   1e-13 * size);
    const Domain dom = c.domain();
    for (int k = 0; k <= 40; ++k) {
      const double t = k == 40 ? dom.last : dom.first + dom.length() * k / 40.0;
      BOOST_TEST(norm(de_boor(c, t) - c.evaluate(t)) <= 1e-13 * size, "trial " << trial << " t " << t);
    }
    // Extended past the end the values grow; compare relative to them.
    const Vec2 far = c.evaluate(dom.last + 1, Extrapolation::extend);
    BOOST_TEST(norm(de_boor(c, dom.last + 1, Extrapolation::extend) - far) <= 1e-13 * (size + norm(far)));
  }
}
