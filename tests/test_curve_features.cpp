#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bezier_degree.hpp"
#include "castel/bspline.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/conics.hpp"
#include "castel/curve_features.hpp"
#include "castel/error.hpp"
#include "castel/knot_insertion.hpp"
#include "castel/nurbs_conics.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;
using std::numbers::pi;

namespace {

// The Bézier of degree n of the polynomial curve (sum x[k] t^k, sum y[k] t^k) over
// t in [a, b], by blossoming (Ramshaw 1987): pole i is the blossom at (a^(n-i), b^i), and
// the blossom of t^k is the elementary symmetric e_k of the arguments over C(n, k).
Bezier<2> power_to_bezier(const std::vector<double>& x, const std::vector<double>& y, int n,
                          double a, double b) {
  std::vector<Vec2> poles;
  for (int i = 0; i <= n; ++i) {
    std::vector<double> e(static_cast<std::size_t>(n) + 1, 0.0);
    e[0] = 1;
    for (int arg = 0; arg < n; ++arg) {
      const double u = arg < n - i ? a : b;
      for (int k = arg + 1; k >= 1; --k) e[static_cast<std::size_t>(k)] += u * e[static_cast<std::size_t>(k - 1)];
    }
    Vec2 p{{0, 0}};
    for (std::size_t k = 0; k < x.size(); ++k) p[0] += x[k] * e[k] / binomial(n, static_cast<int>(k));
    for (std::size_t k = 0; k < y.size(); ++k) p[1] += y[k] * e[k] / binomial(n, static_cast<int>(k));
    poles.push_back(p);
  }
  return Bezier<2>(poles);
}

// x'y'' - y'x'' and the numerator of kappa' from the curve's own derivatives (de Casteljau),
// not from the Bernstein products the finders use.
template <class C>
double signed_area(const C& c, double t, Side side = Side::right) {
  std::vector<Vec2> d;
  if constexpr (std::is_same_v<C, BSpline<2>>)
    d = c.derivatives(t, 2, Extrapolation::error, side);
  else
    d = c.derivatives(t, 2);
  return cross(d[1], d[2]);
}

template <class C>
double curvature_numerator(const C& c, double t) {
  const auto d = c.derivatives(t, 3, Extrapolation::error);
  return cross(d[1], d[3]) * dot(d[1], d[1]) - 3 * cross(d[1], d[2]) * dot(d[1], d[2]);
}

// Checks the roots of f on [a, b] reported by `roots`: increasing, inside; f has opposite
// signs just outside each (at 1e-6 of the range, or half-way to a neighbour) where |f| is
// above `noise`; and every sign change between two samples of a dense sample, both above
// `noise`, has a reported root between them.
template <class F>
void check_sign_changes(F f, const std::vector<double>& roots, double noise, double a = 0,
                        double b = 1) {
  for (std::size_t i = 0; i < roots.size(); ++i) {
    BOOST_TEST_REQUIRE((roots[i] > a && roots[i] < b));
    if (i > 0) BOOST_TEST_REQUIRE(roots[i] > roots[i - 1]);
    const double lo = i > 0 ? roots[i - 1] : a, hi = i + 1 < roots.size() ? roots[i + 1] : b;
    const double delta = std::min({1e-6 * (b - a), (roots[i] - lo) / 2, (hi - roots[i]) / 2});
    const double before = f(roots[i] - delta), after = f(roots[i] + delta);
    if (std::fabs(before) > noise && std::fabs(after) > noise)
      BOOST_TEST((before > 0) != (after > 0), "no sign change at " << roots[i]);
  }
  const int samples = 4000;
  double previous = f(a);
  for (int k = 1; k <= samples; ++k) {
    const double t0 = a + (b - a) * (k - 1.0) / samples, t1 = a + (b - a) * k / samples;
    const double v = f(t1);
    if (std::fabs(previous) > noise && std::fabs(v) > noise && (previous > 0) != (v > 0)) {
      const bool found = std::any_of(roots.begin(), roots.end(),
                                     [&](double r) { return r >= t0 && r <= t1; });
      BOOST_TEST(found, "sign change in [" << t0 << ", " << t1 << "] missed");
    }
    previous = v;
  }
}

}  // namespace

// (t, t^3 - t) on [-1, 1]: x' = 1, x'' = 0, y'' = 6t, so x'y'' - y'x'' = 6t: one inflection,
// t = 0, which is u = (t + 1) / 2 = 1/2.
// (t, t^3 - t^2) on [0, 1]: x'y'' - y'x'' = 6t - 2: t = 1/3.
// (t^2 + t, t^3) on [-2, 1]: (2t + 1) 6t - 3t^2 2 = 6t (t + 1): t = -1 and 0, which are
// u = (t + 2) / 3 = 1/3 and 2/3. No cusp: x' = 0 at -1/2 only, y' = 0 at 0 only.
BOOST_AUTO_TEST_CASE(cubic_closed_forms) {
  const auto a = power_to_bezier({0, 1}, {0, -1, 0, 1}, 3, -1, 1);
  auto r = inflections(a);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 0.5) <= 1e-14);

  const auto b = power_to_bezier({0, 1}, {0, 0, -1, 1}, 3, 0, 1);
  r = inflections(b);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 1.0 / 3) <= 1e-14);

  const auto c = power_to_bezier({0, 1, 1}, {0, 0, 0, 1}, 3, -2, 1);
  r = inflections(c);
  BOOST_TEST_REQUIRE(r.size() == 2u);
  BOOST_TEST(std::fabs(r[0] - 1.0 / 3) <= 1e-14);
  BOOST_TEST(std::fabs(r[1] - 2.0 / 3) <= 1e-14);
}

// The parabola (t, t^2): kappa = 2 / (1 + 4t^2)^(3/2), largest at the vertex t = 0 and
// monotone on each side. Over [-1, 1] that is u = 1/2, over [-1, 2] u = 1/3. No inflection.
// The cubic (t, t^3): kappa = 6t / (1 + 9t^4)^(3/2), kappa' = (1 + 9t^4)^(-5/2)
// (6 (1 + 9t^4) - 6t (3/2) 36t^3) = (6 - 270 t^4) / (1 + 9t^4)^(5/2): extrema (a maximum
// and a minimum) at t = +-(1/45)^(1/4).
BOOST_AUTO_TEST_CASE(curvature_extremum_at_the_vertex) {
  const auto p = power_to_bezier({0, 1}, {0, 0, 1}, 2, -1, 1);
  auto r = curvature_extrema(p);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 0.5) <= 1e-14);
  BOOST_TEST(inflections(p).empty());

  const auto q = power_to_bezier({0, 1}, {0, 0, 1}, 2, -1, 2);
  r = curvature_extrema(q);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 1.0 / 3) <= 1e-14);

  // (t, t^3) over [-1, 1]: u = (1 +- 45^(-1/4)) / 2.
  const auto s = power_to_bezier({0, 1}, {0, 0, 0, 1}, 3, -1, 1);
  r = curvature_extrema(s);
  BOOST_TEST_REQUIRE(r.size() == 2u);
  const double t0 = std::pow(45.0, -0.25);
  BOOST_TEST(std::fabs(r[0] - (1 - t0) / 2) <= 1e-14);
  BOOST_TEST(std::fabs(r[1] - (1 + t0) / 2) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(degenerate_curves) {
  // A straight line whose poles are collinear only to rounding: no inflection, no extremum.
  std::vector<Vec2> line;
  for (int i = 0; i <= 5; ++i) line.push_back(Vec2{{0.1 * i * i, 0.3 * i * i}});
  BOOST_TEST(inflections(Bezier<2>(line)).empty());
  BOOST_TEST(curvature_extrema(Bezier<2>(line)).empty());
  // A zero-length curve and a segment.
  const Bezier<2> point(std::vector<Vec2>(4, Vec2{{1.5, -2}}));
  BOOST_TEST(inflections(point).empty());
  BOOST_TEST(curvature_extrema(point).empty());
  const Bezier<2> origin(std::vector<Vec2>(6, Vec2{{0, 0}}));
  BOOST_TEST(inflections(origin).empty());
  BOOST_TEST(curvature_extrema(origin).empty());
  const Bezier<2> segment({Vec2{{0, 0}}, Vec2{{1, 1}}});
  BOOST_TEST(inflections(segment).empty());
  BOOST_TEST(curvature_extrema(segment).empty());
  // The cusp (t^2, t^3) at t = 0: x'y'' - y'x'' = 6t^2 keeps its sign (no inflection);
  // kappa = 6 / (|t| (4 + 9t^2)^(3/2)) falls on both sides: an extremum (infinite) at u = 1/2.
  const auto cusp = power_to_bezier({0, 0, 1}, {0, 0, 0, 1}, 3, -1, 1);
  BOOST_TEST(inflections(cusp).empty());
  const auto r = curvature_extrema(cusp);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 0.5) <= 1e-14);
  // Huge and tiny coordinates neither overflow nor underflow.
  std::vector<Vec2> big, tiny;
  const auto unit = power_to_bezier({0, 1}, {0, 0, -1, 1}, 3, 0, 1);
  for (const auto& p : unit.poles()) {
    big.push_back(1e300 * p);
    tiny.push_back(1e-300 * p);
  }
  for (const auto& poles : {big, tiny}) {
    const auto f = inflections(Bezier<2>(poles));
    BOOST_TEST_REQUIRE(f.size() == 1u);
    BOOST_TEST(std::fabs(f[0] - 1.0 / 3) <= 1e-14);
  }
}

BOOST_AUTO_TEST_CASE(bad_input) {
  const auto b = power_to_bezier({0, 1}, {0, 0, -1, 1}, 3, 0, 1);
  BOOST_TEST(error_message([&] { inflections(b, 0.0); }) ==
             "tolerance = 0 must be > 0 (or -1 for 1e-14 of the domain length)");
  BOOST_TEST(error_message([&] { curvature_extrema(b, -2.0); }) ==
             "tolerance = -2 must be > 0 (or -1 for 1e-14 of the domain length)");
  BOOST_TEST(error_message([&] { inflections(b, std::nan("")); }) == "tolerance is NaN");
}

// B-splines of two pieces. (t, t^3) on [-1, 1] with a knot at 0: x'y'' - y'x'' = 6t has its
// root on the knot, where both pieces see a zero at their end. (t, (t - d)^3) with the knot
// at 0 has its inflection at t = d, near the knot in the piece that holds it.
BOOST_AUTO_TEST_CASE(bspline_inflection_at_and_near_a_knot) {
  const auto at = insert_knot(to_bspline(power_to_bezier({0, 1}, {0, 0, 0, 1}, 3, -1, 1), -1, 1), 0.0);
  auto r = inflections(at);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0]) <= 2e-14);
  for (double d : {1e-3, -1e-3, 1e-9, -1e-9}) {
    // (t - d)^3 = t^3 - 3d t^2 + 3d^2 t - d^3
    const auto near = insert_knot(
        to_bspline(power_to_bezier({0, 1}, {-d * d * d, 3 * d * d, -3 * d, 1}, 3, -1, 1), -1, 1), 0.0);
    r = inflections(near);
    BOOST_TEST_REQUIRE(r.size() == 1u);
    BOOST_TEST(std::fabs(r[0] - d) <= 2e-14);
  }
  // The parabola (t, t^2) with a knot at its vertex: the curvature extremum is the knot.
  const auto vertex = insert_knot(to_bspline(power_to_bezier({0, 1}, {0, 0, 1}, 2, -1, 1), -1, 1), 0.0);
  r = curvature_extrema(vertex);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0]) <= 2e-14);
  // A C1 quadratic B-spline whose pieces turn right then left: x'y'' - y'x'' is -1 on the
  // first piece and +1 on the second (its poles (0,0) (1,1) (1.5,0.5) and (1.5,0.5) (2,0)
  // (3,1) after decomposition): it changes sign at the knot without a root.
  const BSpline<2> c1(2, {0, 0, 0, 1, 2, 2, 2},
                      {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, 0}}, Vec2{{3, 1}}});
  r = inflections(c1);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(r[0] == 1.0);
  // A straight piece between a left and a right turn: the change is reported where the
  // straight part starts; with a left turn after it, there is none.
  const std::vector<Vec2> turn_left{{{-1, 1}}, {{-0.5, 0}}, {{0, 0}}};
  const std::vector<Vec2> straight{{{0, 0}}, {{0.5, 0}}, {{1, 0}}};
  for (double end_y : {-1.0, 1.0}) {
    const std::vector<BezierPiece<2>> pieces{
        {Bezier<2>(turn_left), 0, 1},
        {Bezier<2>(straight), 1, 2},
        {Bezier<2>({Vec2{{1, 0}}, Vec2{{1.5, 0}}, Vec2{{2, end_y}}}), 2, 3}};
    r = inflections(from_bezier_pieces(pieces));
    if (end_y < 0) {
      BOOST_TEST_REQUIRE(r.size() == 1u);
      BOOST_TEST(r[0] == 1.0);
    } else {
      BOOST_TEST(r.empty());
    }
  }
}

// A periodic C1 quadratic B-spline over a non-convex polygon Q: the piece over [k, k + 1]
// turns as the polygon does at Q[k + 1], so with the one reflex vertex at Q[1] the sign
// changes at the knots 0 (the seam) and 1; with the polygon rotated to put the reflex vertex
// at Q[0], at 3 and at the seam 4, which is reported as the domain's first parameter 0.
BOOST_AUTO_TEST_CASE(periodic_bspline_seam) {
  const std::vector<Vec2> q{{{-1, -1}}, {{0.2, 0.6}}, {{1, 1}}, {{-1, 1}}};
  const std::vector<double> knots{-2, -1, 0, 1, 2, 3, 4, 5, 6};
  for (int shift : {0, 1}) {
    std::vector<Vec2> poles;
    for (int i = 0; i < 6; ++i) poles.push_back(q[static_cast<std::size_t>((i + shift) % 4)]);
    const BSpline<2> c(2, knots, poles, {}, true);
    const auto r = inflections(c);
    BOOST_TEST_REQUIRE(r.size() == 2u);
    BOOST_TEST(r[0] == 0.0);
    BOOST_TEST(r[1] == (shift == 0 ? 1.0 : 3.0));
  }
  // Degree 1: straight pieces, no inflection (the corners carry no sign).
  const BSpline<2> polyline(1, {0, 0, 1, 2, 2}, {q[0], q[1], q[2]});
  BOOST_TEST(inflections(polyline).empty());
  BOOST_TEST(curvature_extrema(polyline).empty());
}

// Rational curves. Weights rho^i reparametrise a Bézier curve by s = rho u / (1 - u + rho u)
// (B_i(s) = rho^i B_i(u) / (1 - u + rho u)^n): (t, t^3 - t^2) has its inflection at s = 1/3,
// so at u = 1 / (2 rho + 1). A circle has constant curvature: no inflection, no extremum.
// The ellipse (3 cos phi, sin phi) has its curvature extrema at its vertices.
BOOST_AUTO_TEST_CASE(rational_curves) {
  const auto cubic = power_to_bezier({0, 1}, {0, 0, -1, 1}, 3, 0, 1);
  for (double rho : {2.0, 0.25, 3.0}) {
    const Bezier<2> c(cubic.poles(), {1, rho, rho * rho, rho * rho * rho});
    const auto r = inflections(c);
    BOOST_TEST_REQUIRE(r.size() == 1u);
    BOOST_TEST(std::fabs(r[0] - 1 / (2 * rho + 1)) <= 1e-14);
    const auto all_two = inflections(Bezier<2>(cubic.poles(), {2, 2, 2, 2}));
    BOOST_TEST_REQUIRE(all_two.size() == 1u);
    BOOST_TEST(std::fabs(all_two[0] - 1.0 / 3) <= 1e-14);
  }
  for (double sweep : {0.5, 2.0, 3.0, -3.0}) {
    const auto arc = circular_arc({{1e3, -2e3}}, 0.75, 0.3, sweep);
    BOOST_TEST(inflections(arc).empty());
    BOOST_TEST(curvature_extrema(arc).empty());
    for (int times : {1, 4, 10}) {  // the same arc, the bracket of degree up to 90
      BOOST_TEST(inflections(elevate_degree(arc, times)).empty());
      BOOST_TEST(curvature_extrema(elevate_degree(arc, times)).empty());
    }
  }
  const auto circle = nurbs_circle({{5, 5}}, 2.0);
  BOOST_TEST(inflections(circle).empty());
  BOOST_TEST(curvature_extrema(circle).empty());
  // The arc phi in [-1, 1] is symmetric about its middle, the vertex (3, 0): u = 1/2.
  const auto arc = ellipse_arc<2>({{0, 0}}, {{3, 0}}, {{0, 1}}, -1.0, 2.0);
  auto r = curvature_extrema(arc);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 0.5) <= 1e-14);
  BOOST_TEST(inflections(arc).empty());
  // The full ellipse from phi = 0 in four quarter pieces: the other three vertices are its
  // interior knots (the one at phi = 0 is the domain's end).
  const auto ellipse = nurbs_ellipse_arc<2>({{0, 0}}, {{3, 0}}, {{0, 1}}, 0.0, 2 * pi);
  r = curvature_extrema(ellipse);
  const auto knots = ellipse.interior_knots();
  BOOST_TEST_REQUIRE(knots.size() == 3u);
  BOOST_TEST_REQUIRE(r.size() == 3u);
  for (std::size_t i = 0; i < 3; ++i) BOOST_TEST(std::fabs(r[i] - knots[i].first) <= 1e-14);
  // Random rational curves against the curve's own rational derivatives (A4.2).
  std::mt19937 rng(99);
  int count = 0, extremum_count = 0;
  for (int degree : {2, 3, 3, 5, 8}) {
    for (int trial = 0; trial < 30; ++trial) {
      const auto c = castel::test::random_scaled_bezier<2>(rng, degree, true);
      double size = 0;
      for (const auto& p : c.poles()) size = std::max(size, max_abs(p - c.poles()[0]));
      // Weights within [1/4, 4]: derivatives up to 16^k times the polynomial bound.
      const double d1 = 16 * degree * 2 * size, d2 = 256 * degree * degree * 4 * size;
      const auto roots = inflections(c);
      count += static_cast<int>(roots.size());
      check_sign_changes([&](double t) { return signed_area(c, t); }, roots, 1e-12 * d1 * d2);
      const auto extrema = curvature_extrema(c);
      extremum_count += static_cast<int>(extrema.size());
      check_sign_changes([&](double t) { return curvature_numerator(c, t); }, extrema,
                         1e-11 * d1 * d1 * d1 * d2 * 16 * degree);
    }
  }
  BOOST_TEST_MESSAGE(count << " rational inflections, " << extremum_count << " extrema");
  BOOST_TEST(count > 50);
  BOOST_TEST(extremum_count > 100);
}

// Random cubics and random curves up to degree 15 (fixed seed): each reported root is a sign
// change of the polynomial evaluated from the curve's derivatives, and a dense sample finds
// no sign change that was not reported. "Noise" is the rounding level of the samples.
BOOST_AUTO_TEST_CASE(random_curves_against_sampling) {
  std::mt19937 rng(20261213);
  int inflection_count = 0, extremum_count = 0;
  for (int degree : {3, 3, 3, 4, 5, 7, 10, 15}) {
    for (int trial = 0; trial < 40; ++trial) {
      const auto c = castel::test::random_scaled_bezier<2>(rng, degree, false);
      double size = 0;
      for (const auto& p : c.poles()) size = std::max(size, max_abs(p - c.poles()[0]));
      const double d1 = degree * 2 * size, d2 = degree * degree * 4 * size;
      const auto roots = inflections(c);
      inflection_count += static_cast<int>(roots.size());
      check_sign_changes([&](double t) { return signed_area(c, t); }, roots,
                         1e-12 * d1 * d2);
      const auto extrema = curvature_extrema(c);
      extremum_count += static_cast<int>(extrema.size());
      check_sign_changes([&](double t) { return curvature_numerator(c, t); }, extrema,
                         1e-11 * d1 * d1 * d1 * d2 * degree);
    }
  }
  BOOST_TEST_MESSAGE(inflection_count << " inflections, " << extremum_count << " extrema");
  // The test sees real roots (a cubic has up to 2 inflections, degree 15 up to 27).
  BOOST_TEST(inflection_count > 100);
  BOOST_TEST(extremum_count > 200);
}

// Random cubic B-splines over random knots, some double (C1 joints, where x'y'' - y'x''
// jumps): the same checks on the B-spline's own derivatives, knots included.
BOOST_AUTO_TEST_CASE(random_bsplines_against_sampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int count = 0, at_knots = 0, extremum_count = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<double> knots(4, 0.0);
    for (int k = 0; k < 5; ++k) {
      const double u = 1 + k + 0.8 * unit(rng);
      knots.push_back(u);
      if (unit(rng) < 0.4) knots.push_back(u);
    }
    knots.insert(knots.end(), 4, 7.0);
    const auto bez = castel::test::random_scaled_bezier<2>(rng, static_cast<int>(knots.size()) - 5, false);
    const BSpline<2> c(3, knots, bez.poles());
    double size = 0;
    for (const auto& p : c.poles()) size = std::max(size, max_abs(p - c.poles()[0]));
    const auto roots = inflections(c);
    count += static_cast<int>(roots.size());
    for (double r : roots) at_knots += std::count(knots.begin(), knots.end(), r) > 0;
    // Knot spans are >= 0.2 long: derivatives up to 3 (2 / 0.2) and 9 (2 / 0.2)^2 times the size.
    check_sign_changes([&](double t) { return signed_area(c, t); }, roots,
                       1e-12 * 30 * 900 * size * size, 0, 7);
    const auto extrema = curvature_extrema(c);
    extremum_count += static_cast<int>(extrema.size());
    check_sign_changes([&](double t) { return curvature_numerator(c, t); }, extrema,
                       1e-11 * 30 * 30 * 30 * 900 * std::pow(size, 4), 0, 7);
  }
  BOOST_TEST_MESSAGE(extremum_count << " curvature extrema");
  BOOST_TEST(extremum_count > 200);
  BOOST_TEST_MESSAGE(count << " inflections, " << at_knots << " on knots");
  BOOST_TEST(count > 100);
  BOOST_TEST(at_knots > 10);  // sign changes at C1 joints without a root
}

// High degree representations of low-degree curves: the cubic with its inflection at 1/3
// and the parabola with its vertex at 1/2, elevated to degree 15 (x'y'' - y'x'' of degree 27,
// the numerator of kappa' of degree 54). Elevation rounds the poles by a few ulps; a simple
// root moves by about that over the slope, far below 1e-13.
BOOST_AUTO_TEST_CASE(high_degree_robustness) {
  const auto cubic = power_to_bezier({0, 1}, {0, 0, -1, 1}, 3, 0, 1);
  const auto parabola = power_to_bezier({0, 1}, {0, 0, 1}, 2, -1, 1);
  for (int degree = 4; degree <= 15; ++degree) {
    const auto r = inflections(elevate_degree(cubic, degree - 3));
    BOOST_TEST_REQUIRE(r.size() == 1u);
    BOOST_TEST(std::fabs(r[0] - 1.0 / 3) <= 1e-13);
    const auto e = curvature_extrema(elevate_degree(parabola, degree - 2));
    BOOST_TEST_REQUIRE(e.size() == 1u);
    BOOST_TEST(std::fabs(e[0] - 0.5) <= 1e-13);
  }
  // (n u, (2u - 1)^n), n odd, has exact poles and x'y'' - y'x'' = 4 n^2 (n - 1) (2u - 1)^(n-2):
  // one inflection at 1/2 of multiplicity n - 2. Its sign is reliable only to about
  // eps^(1/(n-2)) of 1/2, yet the count of sign changes must stay odd and near 1/2.
  for (int n = 3; n <= 15; n += 2) {
    std::vector<Vec2> poles;
    for (int i = 0; i <= n; ++i) poles.push_back(Vec2{{static_cast<double>(i), (n - i) % 2 ? -1.0 : 1.0}});
    const auto r = inflections(Bezier<2>(poles));
    BOOST_TEST_REQUIRE(r.size() % 2 == 1u);
    for (double t : r) BOOST_TEST(std::fabs(t - 0.5) <= 4 * std::pow(1e-15, 1.0 / (n - 2)));
  }
}

// The answer is within the tolerance asked for, in the curve's own parameter.
BOOST_AUTO_TEST_CASE(tolerance_honoured) {
  const auto b = power_to_bezier({0, 1}, {0, 0, -1, 1}, 3, 0, 1);
  for (double tol : {1e-2, 1e-5, 1e-9, 1e-13}) {
    const auto r = inflections(b, tol);
    BOOST_TEST_REQUIRE(r.size() == 1u);
    BOOST_TEST(std::fabs(r[0] - 1.0 / 3) <= tol);
  }
  // Over [0, 10] the default is 1e-13 in t: (t, t^3 - 10 t^2) has its inflection at 10/3.
  const auto wide = to_bspline(power_to_bezier({0, 1}, {0, 0, -10, 1}, 3, 0, 10), 0, 10);
  const auto r = inflections(wide);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 10.0 / 3) <= 1e-13);
  const auto coarse = inflections(wide, 0.5);
  BOOST_TEST_REQUIRE(coarse.size() == 1u);
  BOOST_TEST(std::fabs(coarse[0] - 10.0 / 3) <= 0.5);

  // Roots closer than the tolerance count by parity: (t, y) with y'' = (t - r1)(t - r2)
  // [(t - r3)], the r 1e-4 apart inside one dyadic interval of width 2^-10 < 1e-3.
  const double r1 = 0.3001, r2 = 0.3002, r3 = 0.3003;
  const auto two = power_to_bezier({0, 1}, {0, 0, r1 * r2 / 2, -(r1 + r2) / 6, 1.0 / 12}, 4, 0, 1);
  BOOST_TEST(inflections(two, 1e-3).empty());
  const auto apart = inflections(two);
  BOOST_TEST_REQUIRE(apart.size() == 2u);
  // y'' has slope 1e-4 at its roots and coefficients rounded to 1e-16: they move by ~1e-12.
  BOOST_TEST(std::fabs(apart[0] - r1) <= 1e-10);
  BOOST_TEST(std::fabs(apart[1] - r2) <= 1e-10);
  const double e1 = r1 + r2 + r3, e2 = r1 * r2 + r1 * r3 + r2 * r3, e3 = r1 * r2 * r3;
  const auto three =
      power_to_bezier({0, 1}, {0, 0, -e3 / 2, e2 / 6, -e1 / 12, 1.0 / 20}, 5, 0, 1);
  const auto merged = inflections(three, 1e-3);
  BOOST_TEST_REQUIRE(merged.size() == 1u);
  BOOST_TEST(std::fabs(merged[0] - r2) <= 1e-3);
  BOOST_TEST(inflections(three).size() == 3u);
}

// The refinement's signs are formed from derivatives scaled to about 1, so a curve scaled by
// a power of two, however large or small, has the same features bit for bit.
BOOST_AUTO_TEST_CASE(features_do_not_depend_on_scale) {
  std::mt19937 rng(20261213u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec2> poles;
  for (int i = 0; i <= 10; ++i) poles.push_back({{i + 0.5 * unit(rng), unit(rng)}});
  const Bezier<2> c(poles);
  const auto inflections_1 = inflections(c), extrema_1 = curvature_extrema(c);
  BOOST_TEST(extrema_1.size() >= 2u);
  for (const int e : {-280, -600, 280, 600}) {
    std::vector<Vec2> scaled;
    for (const auto& p : poles) scaled.push_back({{std::ldexp(p[0], e), std::ldexp(p[1], e)}});
    const Bezier<2> s(scaled);
    BOOST_TEST(inflections(s) == inflections_1, boost::test_tools::per_element());
    BOOST_TEST(curvature_extrema(s) == extrema_1, boost::test_tools::per_element());
  }
}
