#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "castel/basis_matrix.hpp"
#include "castel/beta_spline.hpp"
#include "castel/bezier.hpp"
#include "castel/bezier_spline.hpp"
#include "castel/bspline_families.hpp"
#include "castel/natural_cubic.hpp"
#include "castel/parametrization.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

// B-splines from poles (uniform, periodic, open uniform), Barsky's Beta-splines and
// composite cubic Bezier curves. The other interpolating families are in
// test_spline_families_interpolation.cpp.

using namespace castel;
using namespace castel::test;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();

// The curvature vector C'' projected off the tangent, over |C'|^2: kappa N.
template <int D>
Vec<D> curvature_vector(const Vec<D>& d1, const Vec<D>& d2) {
  const Vec<D> t = d1 / norm(d1);
  return (d2 - dot(d2, t) * t) / dot(d1, d1);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(bspline_families)

BOOST_AUTO_TEST_CASE(uniform_bspline_segments_are_the_basis_matrix_cubics) {
  // Hearn & Baker's cubic B-spline segment [u^3 u^2 u 1] M_B [P_i .. P_i+3] on [3 + i, 4 + i].
  std::mt19937 rng(11);
  const auto poles = random_points<3>(rng, 7);
  const BSpline<3> c = uniform_bspline(3, poles);
  BOOST_TEST(c.domain().first == 3.0);
  BOOST_TEST(c.domain().last == 7.0);
  BOOST_TEST(c.knots().size() == 11u);
  for (std::size_t i = 0; i < c.knots().size(); ++i) BOOST_TEST(c.knots()[i] == static_cast<double>(i));
  BOOST_TEST(!c.is_periodic());
  for (std::size_t seg = 0; seg < 4; ++seg)
    for (int s = 0; s <= 32; ++s) {
      const double u = s / 32.0;
      const auto w = cubic_blending(CubicBasis::bspline, u);
      Vec3 expected;
      for (std::size_t j = 0; j < 4; ++j) expected += w[j] * poles[seg + j];
      BOOST_TEST(castel::max_abs(c.evaluate(3.0 + static_cast<double>(seg) + u) - expected) <= 1e-13);
    }
}

BOOST_AUTO_TEST_CASE(periodic_bspline_closes_with_degree_minus_one_derivatives) {
  std::mt19937 rng(12);
  for (int degree = 1; degree <= 5; ++degree) {
    BOOST_TEST_CONTEXT("degree " << degree) {
      const auto poles = random_points<2>(rng, static_cast<std::size_t>(degree) + 3);
      std::vector<double> weights;
      for (std::size_t i = 0; i < poles.size(); ++i) weights.push_back(0.5 + 0.25 * static_cast<double>(i % 3));
      const BSpline<2> c = periodic_bspline(degree, poles, weights);
      BOOST_TEST(c.is_periodic());
      BOOST_TEST(c.pole_count() == static_cast<int>(poles.size()) + degree);
      BOOST_TEST(c.domain().first == static_cast<double>(degree));
      BOOST_TEST(c.domain().last == static_cast<double>(poles.size()) + degree);
      BOOST_TEST(c.weights().size() == poles.size() + static_cast<std::size_t>(degree));
      const auto start = c.derivatives(c.domain().first, degree - 1, Extrapolation::error, Side::right);
      const auto end = c.derivatives(c.domain().last, degree - 1, Extrapolation::error, Side::left);
      for (std::size_t k = 0; k < start.size(); ++k)
        BOOST_TEST(castel::max_abs(start[k] - end[k]) <= 1e-11 * (1.0 + castel::max_abs(start[k])));
    }
  }
  // Unweighted, it is uniform_bspline on the wrapped poles.
  const auto poles = random_points<3>(rng, 5);
  auto wrapped = poles;
  for (std::size_t i = 0; i < 3; ++i) wrapped.push_back(poles[i]);
  BOOST_TEST(max_difference(periodic_bspline(3, poles), uniform_bspline(3, wrapped), 3) == 0.0);
}

BOOST_AUTO_TEST_CASE(open_uniform_bspline_is_clamped_on_unit_interval) {
  std::mt19937 rng(13);
  const auto poles = random_points<3>(rng, 7);
  const BSpline<3> c = open_uniform_bspline(2, poles);
  const std::vector<double> expected{0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1};
  BOOST_TEST(c.knots() == expected, boost::test_tools::per_element());
  BOOST_TEST(castel::max_abs(c.evaluate(0.0) - poles.front()) <= 1e-15);
  BOOST_TEST(castel::max_abs(c.evaluate(1.0) - poles.back()) <= 1e-14);
  // With degree + 1 poles it is their Bezier curve, weights included.
  const auto four = random_points<2>(rng, 4);
  const std::vector<double> w{1, 2, 0.5, 1.5};
  const BSpline<2> b = open_uniform_bspline(3, four, w);
  const Bezier<2> bez(four, w);
  for (int s = 0; s <= 50; ++s) {
    const auto db = b.derivatives(s / 50.0, 2), dz = bez.derivatives(s / 50.0, 2);
    for (std::size_t k = 0; k < 3; ++k) BOOST_TEST(castel::max_abs(db[k] - dz[k]) <= 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
  const std::vector<Vec2> three{{{0, 0}}, {{1, 0}}, {{1, 1}}};
  BOOST_TEST(error_message([&] { uniform_bspline(0, three); }) == "degree = 0 must be >= 1");
  BOOST_TEST(error_message([&] { uniform_bspline(3, three); }) == "poles: at least 4 are needed, got 3");
  BOOST_TEST(error_message([&] { periodic_bspline(3, three); }) ==
             "distinct_poles: at least 4 are needed, got 3");
  BOOST_TEST(error_message([&] { periodic_bspline(2, three, {1, 1}); }) ==
             "weights: 3 are needed, one per pole, got 2");
  BOOST_TEST(error_message([&] { open_uniform_bspline(2, three, {1, 0, 1}); }) ==
             "weights[1] = 0 must be finite and > 0");
  BOOST_TEST(error_message([&] { open_uniform_bspline(2, std::vector<Vec2>{{{0, 0}}, {{not_a_number, 0}}, {{1, 1}}}); }) ==
             "poles[1][0] is NaN");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(beta_splines)

namespace {

// Hearn & Baker's cubic Beta-spline matrix ("Computer Graphics with OpenGL", Beta-splines),
// applied directly: P(u) = [u^3 u^2 u 1] M_beta [P0 P1 P2 P3].
template <int D>
Vec<D> beta_segment(const Vec<D>& p0, const Vec<D>& p1, const Vec<D>& p2, const Vec<D>& p3,
                    double b1, double b2, double u) {
  const double b1s = b1 * b1, b1c = b1s * b1;
  const double delta = b2 + 2 * b1c + 4 * b1s + 4 * b1 + 2;
  const double m[4][4] = {
      {-2 * b1c, 2 * (b2 + b1c + b1s + b1), -2 * (b2 + b1s + b1 + 1), 2},
      {6 * b1c, -3 * (b2 + 2 * b1c + 2 * b1s), 3 * (b2 + 2 * b1s), 0},
      {-6 * b1c, 6 * (b1c - b1), 6 * b1, 0},
      {2 * b1c, b2 + 4 * (b1s + b1), 2, 0}};
  const double powers[4] = {u * u * u, u * u, u, 1};
  const Vec<D>* g[4] = {&p0, &p1, &p2, &p3};
  Vec<D> r;
  for (std::size_t j = 0; j < 4; ++j) {
    double w = 0;
    for (std::size_t k = 0; k < 4; ++k) w += powers[k] * m[k][j];
    r += (w / delta) * *g[j];
  }
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(unit_betas_give_the_uniform_cubic_bspline) {
  std::mt19937 rng(21);
  for (std::size_t n : {4u, 5u, 9u}) {
    const auto poles = random_points<3>(rng, n);
    const BSpline<3> beta = beta_spline(poles);
    const BSpline<3> uniform = uniform_bspline(3, poles);
    BOOST_TEST(beta.domain().first == uniform.domain().first);
    BOOST_TEST(beta.domain().last == uniform.domain().last);
    BOOST_TEST(max_difference(beta, uniform, 0, 1000) <= 1e-13);
    const BSpline<3> closed = beta_spline(poles, 1.0, 0.0, true);
    const BSpline<3> periodic = periodic_bspline(3, poles);
    BOOST_TEST(closed.is_periodic());
    BOOST_TEST(closed.domain().first == periodic.domain().first);
    BOOST_TEST(closed.domain().last == periodic.domain().last);
    BOOST_TEST(max_difference(closed, periodic, 0, 1000) <= 1e-13);
  }
}

BOOST_AUTO_TEST_CASE(segments_are_hearn_and_baker_matrix_cubics) {
  std::mt19937 rng(22);
  const auto poles = random_points<2>(rng, 7);
  for (auto [b1, b2] : {std::pair{1.0, 0.0}, std::pair{2.5, 0.0}, std::pair{0.4, 3.0}, std::pair{1.0, 10.0}}) {
    BOOST_TEST_CONTEXT("beta1 = " << b1 << ", beta2 = " << b2) {
      const BSpline<2> open = beta_spline(poles, b1, b2);
      const BSpline<2> closed = beta_spline(poles, b1, b2, true);
      const std::size_t n = poles.size();
      for (std::size_t seg = 0; seg < n; ++seg)
        for (int s = 0; s <= 16; ++s) {
          const double u = s / 16.0, t = 3.0 + static_cast<double>(seg) + u;
          const Vec2 expected = beta_segment(poles[seg], poles[(seg + 1) % n], poles[(seg + 2) % n],
                                             poles[(seg + 3) % n], b1, b2, u);
          BOOST_TEST(castel::max_abs(closed.evaluate(t) - expected) <= 1e-13);
          if (seg + 3 < n) BOOST_TEST(castel::max_abs(open.evaluate(t) - expected) <= 1e-13);
        }
    }
  }
}

BOOST_AUTO_TEST_CASE(other_betas_are_g2_but_not_c1_at_every_joint) {
  std::mt19937 rng(23);
  const auto poles = random_points<3>(rng, 8);
  for (auto [b1, b2] : {std::pair{2.0, 0.0}, std::pair{0.5, 4.0}, std::pair{1.0, 6.0}}) {
    BOOST_TEST_CONTEXT("beta1 = " << b1 << ", beta2 = " << b2) {
      for (bool closed : {false, true}) {
        const BSpline<3> c = beta_spline(poles, b1, b2, closed);
        const Domain dom = c.domain();
        double c1_gap = 0;
        for (double joint = dom.first + (closed ? 0.0 : 1.0); joint < dom.last; joint += 1.0) {
          // At the seam of the closed curve the left side is the period's end.
          const double left_t = joint == dom.first ? dom.last : joint;
          const auto l = c.derivatives(left_t, 2, Extrapolation::error, Side::left);
          const auto r = c.derivatives(joint, 2, Extrapolation::error, Side::right);
          BOOST_TEST(castel::max_abs(l[0] - r[0]) <= 1e-13);
          BOOST_TEST(castel::max_abs(l[1] / norm(l[1]) - r[1] / norm(r[1])) <= 1e-13);
          const Vec3 kl = curvature_vector(l[1], l[2]), kr = curvature_vector(r[1], r[2]);
          BOOST_TEST(castel::max_abs(kl - kr) <= 1e-12 * (1.0 + norm(kl)));
          // Barsky's joint conditions: P'_r = b1 P'_l, P''_r = b1^2 P''_l + b2 P'_l.
          BOOST_TEST(castel::max_abs(r[1] - b1 * l[1]) <= 1e-12 * (1.0 + norm(r[1])));
          BOOST_TEST(castel::max_abs(r[2] - (b1 * b1 * l[2] + b2 * l[1])) <= 1e-12 * (1.0 + norm(r[2])));
          c1_gap = std::fmax(c1_gap, castel::max_abs(r[1] - l[1]) + castel::max_abs(r[2] - l[2]));
        }
        BOOST_TEST(c1_gap > 0.1);  // not C2, and not C1 where beta1 != 1
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_betas_and_too_few_poles) {
  const std::vector<Vec2> four{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  BOOST_TEST(error_message([&] { beta_spline(four, 0.0); }) == "beta1 = 0 must be > 0");
  BOOST_TEST(error_message([&] { beta_spline(four, -1.5); }) == "beta1 = -1.5 must be > 0");
  BOOST_TEST(error_message([&] { beta_spline(four, not_a_number); }) == "beta1 is NaN");
  BOOST_TEST(error_message([&] { beta_spline(four, 1.0, -0.25); }) == "beta2 = -0.25 must be >= 0");
  BOOST_TEST(error_message([&] { beta_spline(four, 1.0, std::numeric_limits<double>::infinity()); }) ==
             "beta2 is inf");
  const std::vector<Vec2> three(four.begin(), four.begin() + 3);
  BOOST_TEST(error_message([&] { beta_spline(three); }) == "poles: at least 4 are needed, got 3");
  BOOST_TEST(error_message([&] { beta_spline(three, 1.0, 0.0, true); }) ==
             "poles: at least 4 are needed, got 3");
  // A closing pole equal to the first made a double pole; refused as cardinal and
  // kochanek_bartels refuse it.
  std::vector<Vec2> closing = four;
  closing.push_back(four[0]);
  BOOST_TEST(error_message([&] { beta_spline(closing, 1.0, 0.0, true); }) ==
             "poles: a closed curve takes each point once, but poles[4] repeats poles[0]; "
             "leave the closing point out");
  BOOST_TEST(beta_spline(closing).pole_count() > 0);  // open: a repeated pole is allowed
}

// beta1 = 1e200 overflowed beta1^3 ("poles[0][0] is NaN"). The weights
// are rational in beta1 of degree 3 over 3; as beta1 -> inf, segment i's Bezier poles tend
// to P_i, P_i+1, P_i+1, P_i+1 (H&B's B0 .. B3 above), within 2 / beta1 = 2e-200 here.
BOOST_AUTO_TEST_CASE(extreme_betas_stay_finite) {
  std::mt19937 rng(24);
  const auto poles = random_points<2>(rng, 6);
  for (bool closed : {false, true}) {
    const BSpline<2> c = beta_spline(poles, 1e200, 0.0, closed);
    const std::size_t segments = closed ? 6 : 3;
    for (std::size_t i = 0; i < segments; ++i) {
      BOOST_TEST(castel::max_abs(c.poles()[3 * i] - poles[i]) <= 1e-14);
      for (std::size_t j = 1; j <= 2; ++j)
        BOOST_TEST(castel::max_abs(c.poles()[3 * i + j] - poles[(i + 1) % 6]) <= 1e-14);
    }
  }
  // beta2 = 1e308 with beta1 = 1e200: still finite, every Bezier pole a convex combination.
  const BSpline<2> t = beta_spline(poles, 1e200, 1e308);
  for (const auto& q : t.poles()) BOOST_TEST(castel::max_abs(q) <= 10.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(composite_bezier)

BOOST_AUTO_TEST_CASE(joint_continuity_is_as_asked) {
  std::mt19937 rng(61);
  const auto points = random_points<2>(rng, 9);
  const auto chord = parametrize(points, Parametrization::chord);
  const auto uniform = parametrize(points, Parametrization::uniform);
  for (JointContinuity kind : {JointContinuity::c1, JointContinuity::g1, JointContinuity::c2}) {
    BOOST_TEST_CONTEXT(to_string(kind)) {
      BOOST_TEST((parse_joint_continuity(to_string(kind)) == kind));
      const BSpline<2> c = bezier_spline(points, kind);  // chord params
      const BSpline<2> u = bezier_spline(points, kind, uniform);
      check_interpolates(c, points, chord);
      check_interpolates(u, points, uniform);
      for (const auto& [knot, mult] : c.interior_knots()) BOOST_TEST(mult == 3);
      const auto jc = jumps(c, chord, 2), ju = jumps(u, uniform, 2);
      if (kind == JointContinuity::g1) {
        BOOST_TEST(jc[1] <= 1e-13);  // chord params: g1 is C1
        BOOST_TEST(ju[1] > 1e-2);    // uniform: only G1
        for (std::size_t i = 1; i + 1 < points.size(); ++i) {
          const auto l = u.derivatives(uniform[i], 1, Extrapolation::error, Side::left);
          const auto r = u.derivatives(uniform[i], 1, Extrapolation::error, Side::right);
          BOOST_TEST(castel::max_abs(l[1] / norm(l[1]) - r[1] / norm(r[1])) <= 1e-14);
          // Speeds: each side's chord over its parameter step (1).
          BOOST_TEST(std::fabs(norm(l[1]) - distance(points[i], points[i - 1])) <= 1e-13);
          BOOST_TEST(std::fabs(norm(r[1]) - distance(points[i + 1], points[i])) <= 1e-13);
        }
      } else {
        BOOST_TEST(jc[1] <= 1e-12);
        BOOST_TEST(ju[1] <= 1e-12);
      }
      if (kind == JointContinuity::c2) {
        BOOST_TEST(jc[2] <= 1e-11);
        BOOST_TEST(ju[2] <= 1e-11);
        BOOST_TEST(max_difference(u, natural_cubic_spline(points, uniform), 2) <= 1e-12);
      } else {
        BOOST_TEST(jc[2] > 1e-3);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
  const std::vector<Vec2> turn{{{0, 0}}, {{1, 0}}, {{0, 0}}, {{0, 1}}};
  BOOST_TEST(error_message([&] { bezier_spline(turn, JointContinuity::g1, {0, 1, 2, 3}); }) ==
             "points[1]: the tangent direction is undefined there (the c1 tangent is zero: the "
             "polygon turns back), so a g1 joint cannot be built");
  BOOST_TEST(error_message([&] { bezier_spline(std::vector<Vec2>{{{0, 0}}}, JointContinuity::c1); }) ==
             "points: at least 2 are needed, got 1");
  BOOST_TEST(error_message([&] { bezier_spline(turn, JointContinuity::c2, {0, 1, 3, 2}); }) ==
             "params must be strictly increasing: params[3] = 2 <= params[2] = 3");
  const std::vector<Vec2> repeated{{{0, 0}}, {{1, 0}}, {{1, 0}}};
  BOOST_TEST(error_message([&] { bezier_spline(repeated, JointContinuity::c1); }) ==
             "points[2] coincides with points[1]: chord parametrization needs distinct consecutive points");
  BOOST_TEST(error_message([] { parse_joint_continuity("g2"); }) == "continuity 'g2' is not one of c1, g1, c2");
  BOOST_TEST(error_message([&] { cubic_bezier_chain(std::vector<Vec2>(turn.begin(), turn.begin() + 3), {0, 1}); }) ==
             "poles: 4 are needed (3 per segment + 1 for 1 segments), got 3");
  BOOST_TEST(error_message([&] { cubic_bezier_chain(turn, {0, 1}, true); }) ==
             "poles: a closed chain ends where it starts, but poles[3] differs from poles[0]");
}

BOOST_AUTO_TEST_SUITE_END()
