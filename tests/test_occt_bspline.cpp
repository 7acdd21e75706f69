#include <boost/test/unit_test.hpp>

#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <cmath>
#include <random>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/bspline_families.hpp"
#include "castel/de_boor.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/occt_evaluation.hpp"
#include "support.hpp"
#include "support_occt.hpp"

// B-splines to and from Geom_BSplineCurve: a bit-for-bit round trip, and D0..D3 equal to
// OCCT's on both sides of every knot.

using namespace castel;
using castel::test::error_message;

namespace {

// A random clamped (or unclamped) curve: poles in [-10, 10]^D, knot steps in [0.1, 2],
// interior multiplicities 1 .. degree, weights in [0.2, 5] when rational.
template <int D>
BSpline<D> random_curve(std::mt19937& rng, int degree, bool rational, bool clamped) {
  std::uniform_real_distribution<double> unit(-10, 10), step(0.1, 2), weight(0.2, 5);
  std::uniform_int_distribution<int> extra(0, 6), mult(1, degree);
  const std::size_t p1 = static_cast<std::size_t>(degree) + 1;
  std::vector<double> interior;
  for (int k = extra(rng), i = 0; i < k; ++i) {
    const double u = (interior.empty() ? 0.0 : interior.back()) + step(rng);
    interior.insert(interior.end(), static_cast<std::size_t>(mult(rng)), u);
  }
  std::vector<double> knots;
  const double end = (interior.empty() ? 0.0 : interior.back()) + step(rng);
  if (clamped) {
    knots.assign(p1, 0.0);
    knots.insert(knots.end(), interior.begin(), interior.end());
    knots.insert(knots.end(), p1, end);
  } else {
    knots.assign(p1, 0.0);  // 0 at index p, then steps down to the left
    for (std::size_t i = p1 - 1; i-- > 0;) knots[i] = knots[i + 1] - step(rng);
    knots.insert(knots.end(), interior.begin(), interior.end());
    knots.push_back(end);
    for (std::size_t i = 1; i < p1; ++i) knots.push_back(knots.back() + step(rng));
  }
  const std::size_t n = knots.size() - p1;
  std::vector<Vec<D>> poles(n);
  for (auto& v : poles)
    for (int j = 0; j < D; ++j) v[j] = unit(rng);
  std::vector<double> w;
  if (rational)
    for (std::size_t i = 0; i < n; ++i) w.push_back(weight(rng));
  return BSpline<D>(degree, knots, poles, w);
}

// castel's d[0..3] against OCCT's LocalD3 on the span `side` picks at t.
void check_derivatives(const BSpline<3>& c, const Handle(Geom_BSplineCurve)& g, double t, Side side,
                       double size, double tolerance) {
  const auto d = c.derivatives(t, 3, Extrapolation::error, side);
  Standard_Integer i1 = 0, i2 = 0;
  g->LocateU(t, 0.0, i1, i2);
  // LocateU gives the knot indices around t; at a knot i1 == i2. Use the span on `side`.
  Standard_Integer from = i1, to = i2;
  if (i1 == i2) {
    from = side == Side::left ? i1 - 1 : i1;
    to = from + 1;
    if (from < g->FirstUKnotIndex()) from = g->FirstUKnotIndex(), to = from + 1;
    if (to > g->LastUKnotIndex()) to = g->LastUKnotIndex(), from = to - 1;
  }
  gp_Pnt p;
  gp_Vec v1, v2, v3;
  g->LocalD3(t, from, to, p, v1, v2, v3);
  const gp_XYZ o[4] = {p.XYZ(), v1.XYZ(), v2.XYZ(), v3.XYZ()};
  for (int k = 0; k <= 3; ++k) {
    const double dk = std::max(size, std::max({std::fabs(d[static_cast<std::size_t>(k)][0]), std::fabs(d[static_cast<std::size_t>(k)][1]), std::fabs(d[static_cast<std::size_t>(k)][2])}));
    for (int j = 0; j < 3; ++j)
      BOOST_TEST(std::fabs(d[static_cast<std::size_t>(k)][j] - o[k].Coord(j + 1)) <= tolerance * dk * (c.degree() <= 6 ? 1.0 : std::pow(10.0, k)),
                 "k " << k << " t " << t << " degree " << c.degree());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(round_trip_is_bit_for_bit) {
  std::mt19937 rng(71);
  for (int degree = 1; degree <= 25; ++degree)
    for (int variant = 0; variant < 4; ++variant) {
      const bool rational = variant & 1, clamped = (variant & 2) == 0;
      const auto c3 = random_curve<3>(rng, degree, rational, clamped);
      BOOST_TEST(test::bit_difference(c3, occt::from_occt(occt::to_occt(c3))) == "");
      const auto c2 = random_curve<2>(rng, degree, rational, clamped);
      BOOST_TEST(test::bit_difference(c2, occt::from_occt(occt::to_occt(c2))) == "");
    }
  // All weights equal: a 3D curve stays rational (CheckRational off).
  const BSpline<3> equal(2, {0, 0, 0, 1, 1, 1}, {{{0, 0, 0}}, {{1, 1, 0}}, {{2, 0, 0}}}, {2, 2, 2});
  BOOST_TEST(occt::to_occt(equal)->IsRational());
  BOOST_TEST(test::bit_difference(equal, occt::from_occt(occt::to_occt(equal))) == "");
}

// To 1e-12 of the curve's size up to degree 6. Above, OCCT's evaluation drifts from
// castel's with the degree (measured on these curves, relative: 1e-11 at degree 10, 1e-8 at
// 16, 3e-5 at 25), as its Bezier evaluation does (issue 2's note); castel's basis-function sum
// and its de Boor triangle agree with each other to 1e-12 there (test_bspline), so the test
// states OCCT's drift as its tolerance until the exact CGAL reference (issue 5) settles it.
BOOST_AUTO_TEST_CASE(derivatives_agree_with_geom_bspline_curve) {
  std::mt19937 rng(72);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int degree = 1; degree <= 25; ++degree)
    for (int variant = 0; variant < 4; ++variant) {
      const auto c = random_curve<3>(rng, degree, variant & 1, (variant & 2) == 0);
      const auto g = occt::to_occt(c);
      const Domain dom = c.domain();
      BOOST_TEST(g->FirstParameter() == dom.first);
      BOOST_TEST(g->LastParameter() == dom.last);
      const double size = 10;
      // 1e-12 up to degree 6; above, 10 times the drift measured here (10^((degree - 6) / 2.5)),
      // and 10 times more per derivative order.
      const double tolerance = degree <= 6 ? 1e-12 : 1e-11 * std::pow(10.0, (degree - 6) / 2.5);
      for (const auto& [u, m] : c.interior_knots()) {
        check_derivatives(c, g, u, Side::left, size, tolerance);
        check_derivatives(c, g, u, Side::right, size, tolerance);
      }
      for (int k = 0; k < 20; ++k)
        check_derivatives(c, g, dom.first + dom.length() * unit(rng), Side::right, size, tolerance);
    }
}

// castel checks itself where OCCT drifts: its basis-function sum against de Boor's triangle.
BOOST_AUTO_TEST_CASE(high_degrees_agree_with_de_boor) {
  std::mt19937 rng(73);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int degree = 10; degree <= 25; ++degree) {
    const auto c = random_curve<3>(rng, degree, degree % 2 == 1, true);
    for (int k = 0; k < 50; ++k) {
      const double t = c.domain().first + c.domain().length() * unit(rng);
      BOOST_TEST(norm(c.evaluate(t) - de_boor(c, t)) <= 1e-12 * 10, "degree " << degree);
    }
  }
}

BOOST_AUTO_TEST_CASE(what_occt_cannot_hold_is_refused) {
  // A degree above OCCT's 25 is castel's limit too (limits.hpp): no such curve is built.
  const BSpline<2> broken(2, {0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, std::vector<Vec2>(6));
  BOOST_TEST(error_message([&] { occt::to_occt(broken); }) ==
             "curve: knot 0.5 has multiplicity 3 = degree + 1 (a break), which one OCCT B-spline "
             "cannot hold; split the curve there first");
  BOOST_TEST(error_message([&] { occt::from_occt(Handle(Geom_BSplineCurve)()); }) ==
             "from_occt: the Geom_BSplineCurve handle is null");
}

// Periodic curves both ways: OCCT keeps the distinct poles and one period of knots.
BOOST_AUTO_TEST_CASE(periodic_curves_both_ways) {
  std::mt19937 rng(74);
  std::uniform_real_distribution<double> unit(-10, 10), weight(0.2, 5);
  for (int degree = 1; degree <= 5; ++degree)
    for (bool rational : {false, true}) {
      const std::size_t m = static_cast<std::size_t>(degree) + 4;
      std::vector<Vec3> distinct(m);
      for (auto& v : distinct) v = {{unit(rng), unit(rng), unit(rng)}};
      std::vector<double> w;
      if (rational)
        for (std::size_t i = 0; i < m; ++i) w.push_back(weight(rng));
      const BSpline<3> c = periodic_bspline(degree, distinct, w);
      const auto g = occt::to_occt(c);
      BOOST_TEST(g->IsPeriodic());
      BOOST_TEST(g->NbPoles() == static_cast<int>(m));
      BOOST_TEST(g->FirstParameter() == c.domain().first);
      BOOST_TEST(g->LastParameter() == c.domain().last);
      for (int k = 0; k <= 20; ++k) {
        const double t = c.domain().first + c.domain().length() * k / 20.0;
        const gp_Pnt p = g->Value(t);
        const Vec3 q = c.evaluate(std::min(t, c.domain().last));
        BOOST_TEST(std::fabs(p.X() - q[0]) + std::fabs(p.Y() - q[1]) + std::fabs(p.Z() - q[2]) <= 1e-12 * 10,
                   "degree " << degree << " t " << t);
      }
      const BSpline<3> back = occt::from_occt(g);
      BOOST_TEST(back.is_periodic());
      BOOST_TEST(test::bit_difference(c, back) == "");  // integer knots: OCCT's wrapped knots are exact too
    }
}

// OcctEvaluator, the peer castel verify measures against: OCCT's values on the span castel's
// Side picks, so that one-sided limits at a C0 knot compare like with like.
BOOST_AUTO_TEST_CASE(occt_evaluator_takes_the_side_at_a_knot) {
  // A cubic with a corner at 0.5 (knot of multiplicity 3).
  const BSpline<3> c(3, {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1},
                     {{{0, 0, 0}}, {{1, 2, 0}}, {{2, 2, 1}}, {{3, 0, 0}}, {{4, 3, 0}}, {{5, 1, 2}}, {{6, 0, 0}}});
  const occt::OcctEvaluator<3> peer(c);
  for (const Side side : {Side::left, Side::right}) {
    const auto d = c.derivatives(0.5, 3, Extrapolation::error, side);
    const auto o = peer.derivatives(0.5, 3, side);
    for (std::size_t k = 0; k < 4; ++k) BOOST_TEST(norm(d[k] - o[k]) <= 1e-12 * (1 + norm(d[k])), "k " << k);
  }
  BOOST_TEST(norm(peer.derivatives(0.5, 1, Side::left)[1] - peer.derivatives(0.5, 1, Side::right)[1]) > 1.0);
  const occt::OcctEvaluator<2> bezier(Bezier<2>({{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 0}}}));
  BOOST_TEST(norm(bezier.derivatives(1.0 / 3, 0)[0] - Vec2{{34.0 / 27, 14.0 / 9}}) <= 1e-15);  // occt-cgal.md §2.2
  BOOST_TEST(error_message([&] { (void)peer.derivatives(0.5, 4); }) == "OCCT's evaluation: derivative order k = 4 must be 0 to 3");
}
