#include <boost/test/unit_test.hpp>

// castel::cgal's exact B-spline reference (double poles, weights, knots and t replayed as
// exact rationals, the span's polynomials differentiated exactly, the result rounded once)
// against the exact Bézier reference, against published exact values, and as the yardstick
// for the kernel's BSpline::derivatives.

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/cgal/exact_bezier.hpp"
#include "castel/cgal/exact_bspline.hpp"
#include "castel/error.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

using castel::Bezier;
using castel::BSpline;
using castel::Extrapolation;
using castel::Side;
using castel::Vec;
using castel::cgal::exact_derivatives;
using castel::test::error_message;

namespace {

constexpr int max_degree = 25;
constexpr int max_order = 3;

/// The random curves here: clamped or not, with 1..4 interior knots of every multiplicity up
/// to a break; short dyadic knots above degree 10 (full-mantissa ones make the exact
/// rationals long), and at every degree when periodic (1..3 spans more than the degree),
/// whose knot intervals must repeat exactly for its ends to meet exactly.
castel::test::RandomBSpline random_options(bool rational, bool periodic) {
  using Knots = castel::test::RandomBSpline::Knots;
  castel::test::RandomBSpline o;
  o.rational = rational;
  o.periodic = periodic;
  o.knots = periodic ? Knots::dyadic : Knots::dyadic_above_degree_10;
  o.breaks = true;
  o.min_spans = periodic ? 1 : 2;
  o.max_spans = periodic ? 3 : 5;
  return o;
}

/// The ends of the domain, every interior knot, and random parameters inside.
template <int D>
std::vector<double> test_parameters(const BSpline<D>& c, std::mt19937& rng, int random_count) {
  const castel::Domain dom = c.domain();
  std::vector<double> t{dom.first, dom.last};
  for (const auto& [u, mult] : c.interior_knots()) t.push_back(u);
  std::uniform_real_distribution<double> u(dom.first, dom.last);
  for (int i = 0; i < random_count; ++i) t.push_back(u(rng));
  return t;
}

}  // namespace

// A B-spline with knots 0^(p+1) 1^(p+1) is its Bézier curve; both references are exact and
// round once, so they must agree bit for bit, at orders up to min(p + 1, 4) (p + 1 is zero)
// and on both sides.
template <int D>
void check_bezier_equivalence(bool rational) {
  std::mt19937 rng(rational ? 41u + D : 17u + D);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int compared = 0, differing = 0;
  for (int p = 1; p <= max_degree; ++p)
    for (int c = 0; c < 3; ++c) {
      const Bezier<D> b = castel::test::random_scaled_bezier<D>(rng, p, rational);
      std::vector<double> knots(static_cast<std::size_t>(p) + 1, 0.0);
      knots.resize(2 * static_cast<std::size_t>(p) + 2, 1.0);
      const BSpline<D> s(p, knots, b.poles(), b.weights());
      std::vector<double> ts{0.0, 1.0, 0.5, 1e-9, 1.0 - 1e-9};
      for (int i = 0; i < 5; ++i) ts.push_back(u01(rng));
      const int order = std::min(p + 1, max_order + 1);
      for (double t : ts)
        for (Side side : {Side::left, Side::right}) {
          const auto eb = exact_derivatives(b, t, order);
          const auto es = exact_derivatives(s, t, order, side);
          BOOST_REQUIRE_EQUAL(eb.size(), es.size());
          for (std::size_t j = 0; j < eb.size(); ++j)
            for (int k = 0; k < D; ++k) {
              ++compared;
              if (!(eb[j][k] == es[j][k])) ++differing;
            }
        }
    }
  BOOST_TEST_MESSAGE(D << "D " << (rational ? "rational" : "polynomial") << ": " << compared
                       << " coordinates compared with the exact Bézier, " << differing
                       << " differ");
  BOOST_TEST(compared > 0);
  BOOST_TEST(differing == 0);
}

BOOST_AUTO_TEST_CASE(equals_exact_bezier_polynomial) {
  check_bezier_equivalence<2>(false);
  check_bezier_equivalence<3>(false);
}
BOOST_AUTO_TEST_CASE(equals_exact_bezier_rational) {
  check_bezier_equivalence<2>(true);
  check_bezier_equivalence<3>(true);
}

// The kernel against the exact reference. BSpline::derivatives works in double-double
// arithmetic and rounds once, so each coordinate must be the exact one or its neighbour (a
// value within the double-double error of a midpoint between two doubles may round either
// way). Double-double's own error is about p^2 2^-104 of the terms' size (u = DBL_EPSILON,
// size = max |pole|, ratio = max w / min w, h = the span's length; derivative j's terms
// reach size ratio^(j+1) 2^j p (p-1)...(p-j+1) / h^j): 1e-9 of an ulp of that size is added
// for coordinates that cancel to far below it. Reported: the worst error in ulps of the exact
// coordinate, and how many coordinates are not the exact one.
struct Worst {
  double ulps[max_order + 1] = {0, 0, 0, 0};
  int evaluations = 0, not_exact = 0;
};

template <int D>
void measure_kernel(std::mt19937& rng, bool rational, bool periodic, Worst& worst) {
  for (int p = 1; p <= max_degree; ++p)
    for (int c = 0; c < (p <= 10 ? 3 : 1); ++c) {
      const BSpline<D> s = castel::test::random_bspline<D>(rng, p, random_options(rational, periodic));
      const double ratio = castel::test::weight_ratio(s.weights());
      for (double t : test_parameters(s, rng, 4))
        for (Side side : {Side::left, Side::right}) {
          const auto exact = exact_derivatives(s, t, max_order, side);
          const auto kernel = s.derivatives(t, max_order, Extrapolation::error, side);
          BOOST_REQUIRE_EQUAL(exact.size(), kernel.size());
          const int span = s.find_span(t, side);
          const double h = s.knots()[static_cast<std::size_t>(span) + 1] -
                           s.knots()[static_cast<std::size_t>(span)];
          double unit = castel::test::pole_size(s) * ratio * DBL_EPSILON;
          for (int j = 0; j <= max_order; ++j) {
            if (j > 0) unit *= 2.0 * std::max(p - j + 1, 1) * ratio / h;
            for (int i = 0; i < D; ++i) {
              const double e = exact[static_cast<std::size_t>(j)][i];
              const double k = kernel[static_cast<std::size_t>(j)][i];
              const double ulp = std::max(std::nextafter(std::fabs(e), HUGE_VAL) - std::fabs(e), 1e-9 * unit);
              worst.ulps[j] = std::max(worst.ulps[j], std::fabs(k - e) / ulp);
              if (k != e) ++worst.not_exact;
            }
          }
          ++worst.evaluations;
        }
    }
}

template <int D>
void check_kernel(bool rational) {
  std::mt19937 rng(rational ? 20261213u + D : 20260613u + D);
  Worst w;
  measure_kernel<D>(rng, rational, false, w);
  measure_kernel<D>(rng, rational, true, w);
  std::ostringstream os;
  os.precision(3);
  os << D << "D " << (rational ? "rational" : "polynomial") << ", " << w.evaluations
     << " evaluations, degrees 1.." << max_degree << ": worst d0 " << w.ulps[0] << ", d1 "
     << w.ulps[1] << ", d2 " << w.ulps[2] << ", d3 " << w.ulps[3]
     << " ulps; " << w.not_exact << " coordinates not the exact one";
  BOOST_TEST_MESSAGE(os.str());
  BOOST_TEST(w.evaluations > 0);
  for (double u : w.ulps) BOOST_TEST(u <= 1.0);
}

BOOST_AUTO_TEST_CASE(kernel_within_bound_polynomial) {
  check_kernel<2>(false);
  check_kernel<3>(false);
}
BOOST_AUTO_TEST_CASE(kernel_within_bound_rational) {
  check_kernel<2>(true);
  check_kernel<3>(true);
}

// The NURBS Book, Ex. 2.3 and 2.4 (pp. 68-72), as recomputed in ../shared/notes/peers.md R1:
// p = 2, U = {0,0,0,1,2,3,4,4,5,5,5}, u = 5/2: N_{2..4,2} = [1/8, 3/4, 1/8],
// N' = [-1/2, 0, 1/2], N'' = [1, -2, 1]. Poles e_x, e_y, e_z at 2, 3, 4 read them off.
BOOST_AUTO_TEST_CASE(nurbs_book_example_2_3) {
  std::vector<Vec<3>> poles(8);
  poles[2] = {{1, 0, 0}};
  poles[3] = {{0, 1, 0}};
  poles[4] = {{0, 0, 1}};
  const BSpline<3> c(2, {0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5}, poles);
  const auto d = exact_derivatives(c, 2.5, 3);
  const double expected[3][3] = {{0.125, 0.75, 0.125}, {-0.5, 0, 0.5}, {1, -2, 1}};
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) BOOST_TEST(d[static_cast<std::size_t>(j)][k] == expected[j][k]);
  for (int k = 0; k < 3; ++k) BOOST_TEST(d[3][k] == 0.0);  // a quadratic
}

// ../shared/notes/peers.md R2 (geomdl test_evaluate.py): p = 2, U = {0,0,0,1,1,1},
// P = (1,1,0), (2,1,-1), (2,2,0): C(1/4) = (23/16, 17/16, -3/8), C(3/4) = (31/16, 25/16,
// -3/8); with all weights 1 the same values.
BOOST_AUTO_TEST_CASE(geomdl_quadratic) {
  const std::vector<Vec<3>> p{{{1, 1, 0}}, {{2, 1, -1}}, {{2, 2, 0}}};
  for (const std::vector<double>& w : {std::vector<double>{}, std::vector<double>{1, 1, 1}}) {
    const BSpline<3> c(2, {0, 0, 0, 1, 1, 1}, p, w);
    const Vec<3> a = exact_derivatives(c, 0.25, 0)[0], b = exact_derivatives(c, 0.75, 0)[0];
    BOOST_TEST(a[0] == 23.0 / 16);
    BOOST_TEST(a[1] == 17.0 / 16);
    BOOST_TEST(a[2] == -3.0 / 8);
    BOOST_TEST(b[0] == 31.0 / 16);
    BOOST_TEST(b[1] == 25.0 / 16);
    BOOST_TEST(b[2] == -3.0 / 8);
  }
}

// The quarter circle of radius 2 (The NURBS Book Ex. 7.1 form): poles (2,0), (2,2), (0,2),
// weights 1, sqrt(1/2), 1. At t = 1/2 the exact point is (sqrt 2, sqrt 2) up to the
// rounding of the middle weight (dx/dw = 1/(1+w)^2 ~ 0.34, so < 0.1 ulp of x): x = y
// exactly by symmetry and within one ulp of sqrt 2; |C|^2 = 4 to 2 ulps of 4 and the
// tangent is orthogonal to C to a few ulps.
BOOST_AUTO_TEST_CASE(quarter_circle) {
  const BSpline<2> c(2, {0, 0, 0, 1, 1, 1}, {{{2, 0}}, {{2, 2}}, {{0, 2}}},
                     {1, std::sqrt(0.5), 1});
  const auto d = exact_derivatives(c, 0.5, 1);
  BOOST_TEST(d[0][0] == d[0][1]);
  BOOST_TEST(std::fabs(d[0][0] - std::sqrt(2.0)) <= 2.0 * DBL_EPSILON);
  BOOST_TEST(std::fabs(d[0][0] * d[0][0] + d[0][1] * d[0][1] - 4.0) <= 8.0 * DBL_EPSILON);
  BOOST_TEST(d[1][0] == -d[1][1]);
  BOOST_TEST(std::fabs(d[0][0] * d[1][0] + d[0][1] * d[1][1]) <= 16.0 * DBL_EPSILON);
  BOOST_TEST_MESSAGE("quarter circle at 1/2: x = " << d[0][0] << " (sqrt 2 = " << std::sqrt(2.0)
                                                   << "), x^2 + y^2 - 4 = "
                                                   << d[0][0] * d[0][0] + d[0][1] * d[0][1] - 4);
}

// A uniform cubic (knots 0..8, domain [3, 5]) at its interior knot 4: C = (P1 + 4 P2 + P3)/6,
// C' = (P3 - P1)/2, C'' = P1 - 2 P2 + P3 from both sides (C2); C''' jumps from
// -P0 + 3 P1 - 3 P2 + P3 (left) to -P1 + 3 P2 - 3 P3 + P4 (right). Integer poles make each
// sum exact, and an IEEE division of exact doubles is correctly rounded.
BOOST_AUTO_TEST_CASE(uniform_cubic_at_a_knot) {
  const std::vector<Vec<2>> p{{{0, 0}}, {{1, 3}}, {{4, 5}}, {{7, 2}}, {{9, 8}}};
  const BSpline<2> c(3, {0, 1, 2, 3, 4, 5, 6, 7, 8}, p);
  const auto l = exact_derivatives(c, 4.0, 4, Side::left);
  const auto r = exact_derivatives(c, 4.0, 4, Side::right);
  for (int k = 0; k < 2; ++k) {
    const double point = (p[1][k] + 4 * p[2][k] + p[3][k]) / 6.0;
    BOOST_TEST(l[0][k] == point);
    BOOST_TEST(r[0][k] == point);
    BOOST_TEST(l[1][k] == (p[3][k] - p[1][k]) / 2.0);
    BOOST_TEST(r[1][k] == (p[3][k] - p[1][k]) / 2.0);
    BOOST_TEST(l[2][k] == p[1][k] - 2 * p[2][k] + p[3][k]);
    BOOST_TEST(r[2][k] == p[1][k] - 2 * p[2][k] + p[3][k]);
    BOOST_TEST(l[3][k] == -p[0][k] + 3 * p[1][k] - 3 * p[2][k] + p[3][k]);
    BOOST_TEST(r[3][k] == -p[1][k] + 3 * p[2][k] - 3 * p[3][k] + p[4][k]);
    BOOST_TEST(l[4][k] == 0.0);
    BOOST_TEST(r[4][k] == 0.0);
  }
  BOOST_TEST(!(l[3] == r[3]));
}

// A clamped cubic with a knot of multiplicity 3 (= p) at 1/2 is C0 there: two Bézier pieces
// P0..P3 on [0, 1/2] and P3..P6 on [1/2, 1]. D0 agrees (P3); the one-sided derivatives are
// the pieces' end derivatives, 3 (P3 - P2) / (1/2) and 3 (P4 - P3) / (1/2), and
// 6 (P3 - 2 P2 + P1) / (1/2)^2, 6 (P5 - 2 P4 + P3) / (1/2)^2.
BOOST_AUTO_TEST_CASE(one_sided_limits_at_a_c0_knot) {
  const std::vector<Vec<3>> p{{{0, 0, 0}}, {{1, 2, 0}}, {{2, 3, 1}}, {{4, 3, 1}},
                              {{5, 1, 2}}, {{7, 1, 0}}, {{8, 4, 3}}};
  for (const std::vector<double>& w : {std::vector<double>{}, std::vector<double>(7, 1.0)}) {
    const BSpline<3> c(3, {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}, p, w);
    const auto l = exact_derivatives(c, 0.5, 2, Side::left);
    const auto r = exact_derivatives(c, 0.5, 2, Side::right);
    for (int k = 0; k < 3; ++k) {
      BOOST_TEST(l[0][k] == p[3][k]);
      BOOST_TEST(r[0][k] == p[3][k]);
      BOOST_TEST(l[1][k] == 6 * (p[3][k] - p[2][k]));
      BOOST_TEST(r[1][k] == 6 * (p[4][k] - p[3][k]));
      BOOST_TEST(l[2][k] == 24 * (p[3][k] - 2 * p[2][k] + p[1][k]));
      BOOST_TEST(r[2][k] == 24 * (p[5][k] - 2 * p[4][k] + p[3][k]));
    }
    BOOST_TEST(!(l[1] == r[1]));
  }
}

// A periodic curve is evaluated in its period: at its two ends the curve and its first
// p - 1 derivatives meet exactly (the unwrapped poles and knot gaps repeat exactly).
BOOST_AUTO_TEST_CASE(periodic_ends_meet) {
  std::mt19937 rng(5u);
  for (int p = 1; p <= 6; ++p)
    for (bool rational : {false, true}) {
      const BSpline<2> c = castel::test::random_bspline<2>(rng, p, random_options(rational, true));
      const castel::Domain dom = c.domain();
      const auto a = exact_derivatives(c, dom.first, p - 1, Side::right);
      const auto b = exact_derivatives(c, dom.last, p - 1, Side::left);
      for (int j = 0; j < p; ++j)
        for (int k = 0; k < 2; ++k)
          BOOST_TEST(a[static_cast<std::size_t>(j)][k] == b[static_cast<std::size_t>(j)][k]);
      BOOST_TEST(error_message([&] { exact_derivatives(c, dom.last + 1, 0); })
                     .starts_with("t = "));
    }
}

BOOST_AUTO_TEST_CASE(errors) {
  const BSpline<2> c(2, {0, 0, 0, 1, 1, 1}, {{{0, 0}}, {{1, 1}}, {{2, 0}}});
  const std::string outside = error_message([&] { exact_derivatives(c, 1.5, 1); });
  BOOST_TEST(outside.starts_with("t = 1.5 is outside the domain [0, 1]"), outside);
  const std::string below = error_message([&] { exact_derivatives(c, -0.25, 0, Side::left); });
  BOOST_TEST(below.starts_with("t = -0.25 is outside the domain"), below);
  const std::string order = error_message([&] { exact_derivatives(c, 0.5, -1); });
  BOOST_TEST(order.starts_with("derivative order k = -1 must be >= 0"), order);
  const std::string nan = error_message([&] { exact_derivatives(c, std::nan(""), 0); });
  BOOST_TEST(nan.starts_with("t is "), nan);
}

// Speed is not the point, but the reference must stay usable on OCCT's largest degree: a
// degree-25 rational curve with 30 spans (knots i/8), 100 parameters, derivatives to order
// 3. The time is reported, not asserted; the values are checked against the kernel.
BOOST_AUTO_TEST_CASE(degree_25_with_30_spans) {
  const int p = 25, spans = 30;
  std::vector<double> knots(static_cast<std::size_t>(p), 0.0);
  for (int i = 0; i <= spans; ++i) knots.push_back(i / 8.0);
  knots.resize(knots.size() + static_cast<std::size_t>(p), spans / 8.0);
  std::mt19937 rng(25u);
  const std::size_t n = knots.size() - static_cast<std::size_t>(p) - 1;
  const BSpline<3> c(p, knots, castel::test::random_poles<3>(rng, n), castel::test::random_weights(rng, n));
  const auto start = std::chrono::steady_clock::now();
  double worst = 0;
  for (int i = 0; i < 100; ++i) {
    const double t = c.domain().first + c.domain().length() * i / 99.0;
    const auto e = exact_derivatives(c, t, 3);
    const auto k = c.derivatives(t, 3);
    worst = std::max(worst, castel::max_abs(e[0] - k[0]) /
                                (castel::test::pole_size(c) * castel::test::weight_ratio(c.weights()) * DBL_EPSILON));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BOOST_TEST_MESSAGE("degree 25, 30 spans, rational 3D: 100 exact evaluations to order 3 in "
                     << seconds << " s; kernel point within " << worst << " ulps of the size");
  BOOST_TEST(worst <= 1.0);  // one rounding of each coordinate
}
