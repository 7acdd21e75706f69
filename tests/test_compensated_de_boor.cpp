#include <boost/test/unit_test.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/compensated_de_boor.hpp"
#include "castel/double_double.hpp"

using namespace castel;

// Double-double values whose low part is known exactly.
BOOST_AUTO_TEST_CASE(double_double_arithmetic) {
  const DoubleDouble tiny = DoubleDouble(1.0) + std::ldexp(1.0, -60);
  BOOST_TEST(tiny.hi == 1.0);
  BOOST_TEST(tiny.lo == std::ldexp(1.0, -60));
  BOOST_TEST((tiny - 1.0).hi == std::ldexp(1.0, -60));
  // 1/10 = 0.1 (the double) - 5.5511151231257827e-18...: the double nearest the remainder
  // 1/10 - 3602879701896397/2^55 = -1/(10 2^55) is -5.551115123125783e-18.
  const DoubleDouble tenth = DoubleDouble(1.0) / 10.0;
  BOOST_TEST(tenth.hi == 0.1);
  BOOST_TEST(tenth.lo == -5.551115123125783e-18, boost::test_tools::tolerance(1e-15));
  // (1/3) 3 - 1 is about 2^-106, far below an ulp of 1 (2^-52).
  const DoubleDouble third = DoubleDouble(1.0) / 3.0;
  const DoubleDouble one = third * 3.0 - 1.0;
  BOOST_TEST(std::fabs(one.hi) <= std::ldexp(1.0, -104));
  // TwoSum and TwoProd are exact: 2^53 + 1 and (2^27 + 1)^2 = 2^54 + 2^28 + 1.
  const DoubleDouble s = dd::two_sum(std::ldexp(1.0, 53), 1.0);
  BOOST_TEST(s.hi == std::ldexp(1.0, 53));
  BOOST_TEST(s.lo == 1.0);
  const DoubleDouble p = dd::two_product(std::ldexp(1.0, 27) + 1, std::ldexp(1.0, 27) + 1);
  BOOST_TEST(p.hi == std::ldexp(1.0, 54) + std::ldexp(1.0, 28));
  BOOST_TEST(p.lo == 1.0);
}

// (1 - 2t)^10 in Bernstein form has poles (-1)^i ((1 - 2t) = (1 - t) - t). At t = 9/16 it is
// (-1/8)^10 = 2^-30, its derivatives -20 (-1/8)^9 = 5 2^-25 and 360 (-1/8)^8 = 45 2^-21:
// exact doubles, which a correctly rounded evaluation must return exactly, through 10 levels
// of cancellation from poles of size 1.
BOOST_AUTO_TEST_CASE(cancellation_near_a_multiple_root) {
  const int n = 10;
  std::vector<Vec2> poles;
  for (int i = 0; i <= n; ++i) poles.push_back({{i % 2 == 0 ? 1.0 : -1.0, 0.5}});
  const double t = 9.0 / 16.0;
  const double expected[3] = {std::ldexp(1.0, -30), 5 * std::ldexp(1.0, -25), 45 * std::ldexp(1.0, -21)};
  std::vector<double> knots(n + 1, 0.0);
  knots.resize(2 * (n + 1), 1.0);
  const Bezier<2> bezier(poles);
  const BSpline<2> bspline(n, knots, poles);
  const Bezier<2> rational(poles, std::vector<double>(n + 1, 3.0));  // the same curve
  for (const auto& d : {bezier.derivatives(t, 2), bspline.derivatives(t, 2), rational.derivatives(t, 2)}) {
    for (int k = 0; k < 3; ++k) {
      BOOST_TEST(d[static_cast<std::size_t>(k)][0] == expected[k], "order " << k);
      BOOST_TEST(d[static_cast<std::size_t>(k)][1] == (k == 0 ? 0.5 : 0.0), "order " << k);
    }
  }
  // At t = 0.6 (the double), 1 - 2t is exact (Sterbenz) and (1 - 2t)^10, about 1e-7, is
  // std::pow's value to an ulp (plain de Boor: 4 ulps).
  const double u = 0.6, value = std::pow(1 - 2 * u, n);
  const double ulp = std::nextafter(value, 1.0) - value;
  BOOST_TEST(std::fabs(bezier.evaluate(u)[0] - value) <= ulp);
  BOOST_TEST(std::fabs(bspline.evaluate(u)[0] - value) <= ulp);
}

// Far from the origin: a small cubic moved 1e8 away, its poles multiples of 2^-20 so that the
// move is exact. The point is the unmoved one plus 1e8 to one ulp of 1e8 (1.5e-8); the
// derivatives, the same numbers, are the same doubles.
BOOST_AUTO_TEST_CASE(translation_far_from_the_origin) {
  std::mt19937 rng(20261213u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec3> near, far;
  for (int i = 0; i < 7; ++i) {
    Vec3 p;
    for (int c = 0; c < 3; ++c) p[static_cast<std::size_t>(c)] = std::round(unit(rng) * 0x1p20) / 0x1p20;
    near.push_back(p);
    far.push_back(near.back() + Vec3{{1e8, 1e8, 1e8}});
  }
  const std::vector<double> knots{0, 0, 0, 0, 0.3, 0.5, 0.7, 1, 1, 1, 1};
  const BSpline<3> a(3, knots, near), b(3, knots, far);
  const double ulp = std::nextafter(1e8, 2e8) - 1e8;
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const auto da = a.derivatives(t, 2), db = b.derivatives(t, 2);
    for (int c = 0; c < 3; ++c) {
      BOOST_TEST(std::fabs(db[0][c] - (da[0][c] + 1e8)) <= ulp);
      BOOST_TEST(db[1][c] == da[1][c]);  // derivatives do not depend on the translation
      BOOST_TEST(db[2][c] == da[2][c]);
    }
  }
}

// A span with t outside it (the piece extended) and k above the degree (zero derivatives).
BOOST_AUTO_TEST_CASE(extension_and_orders_above_the_degree) {
  const std::vector<Vec2> poles{{{0, 0}}, {{1, 2}}, {{3, 0}}};
  const std::vector<double> u{0, 0, 1, 1};
  std::vector<Vec2> d(5);
  compensated_derivatives<2>(2, u, poles, {}, 2.0, std::span(d));
  // C(t) = (1-t)^2 P0 + 2 t (1-t) P1 + t^2 P2 at t = 2: (0, -8) + (12, 0) = (8, -8)... by
  // expansion x = 2t(1-t) + 3t^2 = 2t + t^2, y = 4t(1-t).
  BOOST_TEST(d.size() == 5u);
  BOOST_TEST(d[0][0] == 8.0);
  BOOST_TEST(d[0][1] == -8.0);
  BOOST_TEST(d[1][0] == 6.0);   // 2 + 2t
  BOOST_TEST(d[1][1] == -12.0); // 4 - 8t
  BOOST_TEST(d[2][0] == 2.0);
  BOOST_TEST(d[2][1] == -8.0);
  BOOST_TEST(d[3][0] == 0.0);
  BOOST_TEST(d[4][1] == 0.0);
}

// Huge and tiny curves: scaled by 2^1000 or 2^-1000 the results scale exactly, where the
// differences of poles near 1e308 and Dekker's halves would overflow (NaN) unscaled.
BOOST_AUTO_TEST_CASE(huge_and_tiny_coordinates) {
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec2> poles;
  std::vector<double> weights;
  for (int i = 0; i < 8; ++i) {
    poles.push_back({{unit(rng), unit(rng)}});
    weights.push_back(1.5 + unit(rng));
  }
  for (const bool rational : {false, true}) {
    const Bezier<2> unit_curve(poles, rational ? weights : std::vector<double>{});
    for (const int e : {1000, 1020, -1000}) {
      std::vector<Vec2> scaled;
      for (const auto& p : poles) scaled.push_back({{std::ldexp(p[0], e), std::ldexp(p[1], e)}});
      const Bezier<2> c(scaled, rational ? weights : std::vector<double>{});
      for (const double t : {0.0, 0.3, 0.7, 1.0}) {
        const auto a = unit_curve.derivatives(t, 2), b = c.derivatives(t, 2);
        for (std::size_t k = 0; k < 3; ++k)
          for (std::size_t j = 0; j < 2; ++j)
            BOOST_TEST(b[k][j] == std::ldexp(a[k][j], e), "e " << e << " t " << t << " k " << k);
      }
    }
  }
  // Poles (1e308, 0) and (-1e308, 1): their difference overflows a double, not the curve.
  const Bezier<2> wide({Vec2{{1e308, 0}}, Vec2{{-1e308, 1}}});
  BOOST_TEST(wide.evaluate(0.0)[0] == 1e308);
  BOOST_TEST(wide.evaluate(0.5)[0] == 0.0);
  BOOST_TEST(wide.evaluate(0.5)[1] == 0.5);
}
