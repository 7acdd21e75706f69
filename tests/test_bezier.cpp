#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "castel/bezier.hpp"
#include "castel/bezier_degree.hpp"
#include "castel/bezier_reparametrization.hpp"
#include "castel/bezier_subdivision.hpp"
#include "castel/bounding_box.hpp"
#include "castel/error.hpp"
#include "support.hpp"

using namespace castel;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <int D>
Bezier<D> random_bezier(std::mt19937& rng, int degree, bool rational) {
  std::uniform_real_distribution<double> coord(-10, 10), weight(0.2, 5);
  std::vector<Vec<D>> poles(static_cast<std::size_t>(degree) + 1);
  for (auto& p : poles)
    for (int i = 0; i < D; ++i) p[i] = coord(rng);
  std::vector<double> w;
  if (rational)
    for (int i = 0; i <= degree; ++i) w.push_back(weight(rng));
  return Bezier<D>(poles, w);
}

// The size of the control polygon: the largest pole coordinate.
template <int D>
double polygon_size(const Bezier<D>& b) {
  double s = 0;
  for (const auto& p : b.poles()) s = std::max(s, max_abs(p));
  return s;
}

template <int D>
double max_deviation(const Bezier<D>& a, const Bezier<D>& b, int samples = 200) {
  double m = 0;
  for (int i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    m = std::max(m, distance(a.evaluate(t), b.evaluate(t)));
  }
  return m;
}

}  // namespace

// The lecture: the Bézier blending functions (Bernstein polynomials) sum to 1 on [0, 1].
BOOST_AUTO_TEST_CASE(bernstein_polynomials_sum_to_one) {
  for (int n = 1; n <= 25; ++n)
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0;
      const auto b = bernstein_basis(n, t);
      double s = 0;
      for (double v : b) {
        BOOST_TEST(v >= 0.0);
        s += v;
      }
      BOOST_TEST(std::fabs(s - 1.0) <= 4 * n * eps);
    }
}

// The lecture's cubic blending functions: (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3.
BOOST_AUTO_TEST_CASE(cubic_bernstein_matches_the_lecture) {
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0, s = 1 - t;
    const auto b = bernstein_basis(3, t);
    BOOST_TEST(b[0] == s * s * s, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(b[1] == 3 * t * s * s, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(b[2] == 3 * t * t * s, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(b[3] == t * t * t, boost::test_tools::tolerance(1e-15));
  }
}

BOOST_AUTO_TEST_CASE(binomials_are_exact) {
  BOOST_TEST(binomial(25, 12) == 5200300.0);
  BOOST_TEST(binomial(52, 26) == 495918532948104.0);  // exact: below 2^53
  BOOST_TEST(binomial(5, 6) == 0.0);
  BOOST_TEST(binomial(5, -1) == 0.0);
}

// de Casteljau and the Horner-like Bernstein sum, both stable, agree to a few ulps of the
// control polygon's size for every degree up to 20, polynomial and rational, 2D and 3D.
BOOST_AUTO_TEST_CASE(de_casteljau_and_bernstein_agree) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> param(0, 1);
  double worst_ulps = 0;
  for (int degree = 1; degree <= 20; ++degree)
    for (int rational = 0; rational <= 1; ++rational)
      for (int trial = 0; trial < 5; ++trial) {
        const auto b2 = random_bezier<2>(rng, degree, rational);
        const auto b3 = random_bezier<3>(rng, degree, rational);
        for (int k = 0; k < 50; ++k) {
          const double t = k < 3 ? k * 0.5 : param(rng);
          const double u2 = max_abs(b2.evaluate(t) - b2.evaluate_bernstein(t)) / (polygon_size(b2) * eps);
          const double u3 = max_abs(b3.evaluate(t) - b3.evaluate_bernstein(t)) / (polygon_size(b3) * eps);
          worst_ulps = std::max({worst_ulps, u2, u3});
        }
      }
  BOOST_TEST_MESSAGE("de Casteljau vs Bernstein, degrees 1..20: worst " << worst_ulps << " ulps");
  // Rational curves divide by w(t): the ratio can amplify by max w / min w (here <= 25).
  BOOST_TEST(worst_ulps <= 64.0);
}

BOOST_AUTO_TEST_CASE(ends_are_interpolated_exactly) {
  std::mt19937 rng(7);
  for (int degree = 1; degree <= 12; ++degree) {
    const auto b = random_bezier<3>(rng, degree, degree % 2 == 0);
    BOOST_TEST((b.evaluate(0) == b.poles().front()));
    BOOST_TEST((b.evaluate(1) == b.poles().back()));
    BOOST_TEST((b.evaluate_bernstein(0) == b.poles().front()));
    BOOST_TEST((b.evaluate_bernstein(1) == b.poles().back()));
  }
}

// Derivatives against central differences of the next lower order: the error of the
// difference quotient is h^2/6 |f'''| plus rounding of order eps |f| / h.
BOOST_AUTO_TEST_CASE(derivatives_agree_with_finite_differences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> param(0.05, 0.95);
  const double h = 1e-5;
  for (int degree = 1; degree <= 9; ++degree)
    for (int rational = 0; rational <= 1; ++rational) {
      const auto b = random_bezier<3>(rng, degree, rational);
      for (int trial = 0; trial < 10; ++trial) {
        const double t = param(rng);
        const auto d = b.derivatives(t, 4);
        const auto lo = b.derivatives(t - h, 3), hi = b.derivatives(t + h, 3);
        for (int k = 1; k <= 4; ++k) {
          const Vec<3> fd = (hi[k - 1] - lo[k - 1]) / (2 * h);
          const double scale = std::max({1.0, norm(d[k]), norm(hi[k - 1]) / h * 1e-6});
          BOOST_TEST(norm(fd - d[k]) <= 2e-4 * scale,
                     "degree " << degree << " rational " << rational << " k " << k << " t " << t);
        }
        BOOST_TEST(norm(d[0] - b.evaluate(t)) <= 1e-13 * polygon_size(b));
      }
    }
}

BOOST_AUTO_TEST_CASE(derivatives_beyond_the_degree_vanish_and_the_hodograph_matches) {
  std::mt19937 rng(12);
  for (int degree = 1; degree <= 8; ++degree) {
    const auto b = random_bezier<2>(rng, degree, false);
    const auto h = b.hodograph();
    for (double t : {0.0, 0.3, 0.71, 1.0}) {
      const auto d = b.derivatives(t, degree + 2);
      BOOST_TEST(norm(d[static_cast<std::size_t>(degree) + 1]) == 0.0);
      BOOST_TEST(norm(d[static_cast<std::size_t>(degree) + 2]) == 0.0);
      BOOST_TEST(norm(d[1] - h.evaluate(t)) <= 1e-12 * degree * polygon_size(b));
    }
  }
  // A known cubic: B(t) = (t, t^2, t^3) has B'(t) = (1, 2t, 3t^2), B''(t) = (0, 2, 6t).
  const Bezier<3> cubic({{{0, 0, 0}}, {{1.0 / 3, 0, 0}}, {{2.0 / 3, 1.0 / 3, 0}}, {{1, 1, 1}}});
  const auto d = cubic.derivatives(0.5, 3);
  BOOST_TEST(norm(d[0] - Vec3{{0.5, 0.25, 0.125}}) <= 1e-15);
  BOOST_TEST(norm(d[1] - Vec3{{1, 1, 0.75}}) <= 1e-14);
  BOOST_TEST(norm(d[2] - Vec3{{0, 2, 3}}) <= 1e-14);
  BOOST_TEST(norm(d[3] - Vec3{{0, 0, 6}}) <= 1e-13);
  BOOST_CHECK_THROW(Bezier<2>(std::vector<Vec2>{{{0, 0}}, {{1, 1}}}, {1, 2}).hodograph(), Error);
}

BOOST_AUTO_TEST_CASE(subdivision_reproduces_the_curve) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> param(0.01, 0.99);
  for (int degree = 1; degree <= 15; ++degree)
    for (int rational = 0; rational <= 1; ++rational) {
      const auto b = random_bezier<3>(rng, degree, rational);
      const double s = param(rng);
      const auto [left, right] = split(b, s);
      BOOST_TEST((left.evaluate(1) == right.evaluate(0)));
      for (int i = 0; i <= 50; ++i) {
        const double u = i / 50.0;
        const double tol = 1e-13 * polygon_size(b) * degree;
        BOOST_TEST(distance(left.evaluate(u), b.evaluate(s * u)) <= tol);
        BOOST_TEST(distance(right.evaluate(u), b.evaluate(s + (1 - s) * u)) <= tol);
      }
      const double a = 0.2, c = 0.7;
      const auto mid = segment(b, a, c);
      for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0;
        BOOST_TEST(distance(mid.evaluate(u), b.evaluate(a + (c - a) * u)) <= 1e-12 * polygon_size(b) * degree);
      }
    }
  const Bezier<2> line(std::vector<Vec2>{{{0, 0}}, {{1, 1}}});
  BOOST_CHECK_THROW(split(line, 0.0), Error);
  BOOST_CHECK_THROW(split(line, std::nan("")), Error);
  BOOST_CHECK_THROW(segment(line, 0.5, 0.5), Error);
}

BOOST_AUTO_TEST_CASE(degree_elevation_reproduces_the_curve) {
  std::mt19937 rng(14);
  for (int degree = 1; degree <= 12; ++degree)
    for (int rational = 0; rational <= 1; ++rational) {
      const auto b = random_bezier<2>(rng, degree, rational);
      const auto e = elevate_degree(b, 3);
      BOOST_TEST(e.degree() == degree + 3);
      BOOST_TEST(max_deviation(b, e) <= 1e-13 * polygon_size(b) * degree);
    }
}

// Reducing a curve that was elevated gives it back, with an error bound near zero; a
// genuine reduction reports a bound that is never below the sampled error.
BOOST_AUTO_TEST_CASE(degree_reduction_reports_its_error) {
  std::mt19937 rng(15);
  for (int degree = 2; degree <= 8; ++degree) {
    const auto b = random_bezier<3>(rng, degree, false);
    const auto up = elevate_degree(b, 1);
    for (bool keep_ends : {true, false}) {
      const auto r = reduce_degree(up, degree, keep_ends);
      BOOST_TEST(r.error_bound.has_value());
      BOOST_TEST(*r.error_bound <= 1e-10 * polygon_size(b));
      BOOST_TEST(max_deviation(r.curve, b) <= 1e-10 * polygon_size(b));
    }
    const auto r = reduce_degree(b, degree - 1, true);
    BOOST_TEST((r.curve.poles().front() == b.poles().front()));
    BOOST_TEST((r.curve.poles().back() == b.poles().back()));
    BOOST_TEST(*r.error_bound >= r.sampled_error);
    BOOST_TEST(r.sampled_error > 0.0);
    BOOST_TEST(std::fabs(r.sampled_error - max_deviation(b, r.curve, 64 * (degree + 1))) <= 1e-12);
  }
  // The free reduction minimises the L2 error, so it is no worse than the constrained one.
  const auto b = random_bezier<2>(rng, 6, false);
  auto l2 = [&](const Bezier<2>& r) {
    double s = 0;
    for (int i = 0; i <= 2000; ++i) {
      const double d = distance(b.evaluate(i / 2000.0), r.evaluate(i / 2000.0));
      s += d * d;
    }
    return s;
  };
  BOOST_TEST(l2(reduce_degree(b, 4, false).curve) <= l2(reduce_degree(b, 4, true).curve) * (1 + 1e-9));
  // Rational: reduced in homogeneous coordinates, only a sampled error is known.
  const auto rb = elevate_degree(random_bezier<2>(rng, 3, true), 1);
  const auto rr = reduce_degree(rb, 3, true);
  BOOST_TEST(!rr.error_bound.has_value());
  BOOST_TEST(rr.sampled_error <= 1e-9 * polygon_size(rb));
  BOOST_CHECK_THROW(reduce_degree(b, 6), Error);
  BOOST_CHECK_THROW(reduce_degree(b, 0), Error);
  // Weights 1e-5 .. 1e5: the least-squares weights of the reduction go negative.
  const Bezier<2> wild({{{0, 0}}, {{1, 2}}, {{2, -1}}, {{3, 2}}, {{4, 0}}}, {1e-5, 1, 1, 1, 1e5});
  const std::string message = castel::test::error_message([&] { reduce_degree(wild, 3, true); });
  BOOST_TEST(message.rfind("curve: its least-squares reduction to degree 3 has weight -", 0) == 0u, message);
}

BOOST_AUTO_TEST_CASE(reversal_and_rational_reparametrisation_keep_the_shape) {
  std::mt19937 rng(16);
  const auto b = random_bezier<3>(rng, 5, true);
  const auto r = reverse(b);
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    BOOST_TEST(distance(r.evaluate(t), b.evaluate(1 - t)) <= 1e-13 * polygon_size(b));
  }
  // Möbius: C'(t) = C(c t / (1 + (c - 1) t)).
  const double c = 2.5;
  const auto m = reparametrize(b, c);
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    const double s = c * t / (1 + (c - 1) * t);
    BOOST_TEST(distance(m.evaluate(t), b.evaluate(s)) <= 1e-12 * polygon_size(b));
  }
  const auto sf = standard_form(b);
  BOOST_TEST(sf.weight(0) == 1.0);
  BOOST_TEST(sf.weight(5) == 1.0);
  // The same point set, reparametrised by the Möbius map with c^n = w0 / wn.
  const double cs = std::pow(b.weight(0) / b.weight(5), 1.0 / 5);
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    BOOST_TEST(distance(sf.evaluate(t), b.evaluate(cs * t / (1 + (cs - 1) * t))) <= 1e-12 * polygon_size(b));
  }
  BOOST_CHECK_THROW(reparametrize(b, 0.0), Error);
}

BOOST_AUTO_TEST_CASE(bounding_box_contains_the_curve) {
  std::mt19937 rng(17);
  for (int degree = 1; degree <= 10; ++degree) {
    const auto b = random_bezier<3>(rng, degree, degree % 2 == 1);
    const auto box = bounding_box(b);
    for (int i = 0; i <= 200; ++i) BOOST_TEST(box.contains(b.evaluate(i / 200.0), 1e-12));
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
  using castel::test::error_message;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(error_message([] { Bezier<2>(std::vector<Vec2>{{{0, 0}}}); }) == "poles: at least 2 are needed, got 1");
  BOOST_TEST(error_message([&] { Bezier<2>(std::vector<Vec2>{{{0, 0}}, {{1, nan}}}); }) == "poles[1][1] is NaN");
  BOOST_TEST(error_message([] { Bezier<2>({{{0, 0}}, {{1, 1}}}, {1, 0}); }) == "weights[1] = 0 must be finite and > 0");
  BOOST_TEST(error_message([] { Bezier<2>({{{0, 0}}, {{1, 1}}}, {1}); }) ==
             "weights: 2 are needed, one per pole, got 1");
  const Bezier<2> b(std::vector<Vec2>{{{0, 0}}, {{1, 1}}});
  BOOST_TEST(error_message([&] { b.evaluate(nan); }) == "t is NaN");
  BOOST_TEST(error_message([&] { b.evaluate(1.5); }) ==
             "t = 1.5 is outside the domain [0, 1] (extrapolation policy: error)");
  BOOST_TEST((b.evaluate(1.5, Extrapolation::clamp) == Vec2{{1, 1}}));
  BOOST_TEST((b.evaluate(1.5, Extrapolation::extend) == Vec2{{1.5, 1.5}}));
  BOOST_TEST(error_message([&] { b.derivatives(0.5, -1); }) == "derivative order k = -1 must be >= 0");
}
