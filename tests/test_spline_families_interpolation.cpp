#include <boost/test/unit_test.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "castel/basis_matrix.hpp"
#include "castel/cardinal.hpp"
#include "castel/dense_solve.hpp"
#include "castel/kochanek_bartels.hpp"
#include "castel/lagrange.hpp"
#include "castel/natural_cubic.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

// The interpolating spline families: natural cubic (all end conditions), cardinal and
// Catmull-Rom, Kochanek-Bartels. Composite cubic Bezier is in test_spline_families.cpp.

using namespace castel;
using namespace castel::test;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();

std::vector<double> random_params(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> step(0.2, 3.0);
  std::vector<double> t(n, -1.0);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + step(rng);
  return t;
}

// Barry and Goldman 1988, the pyramid for the segment [t1, t2] of P0 .. P3 on knots t0 .. t3.
template <int D>
Vec<D> barry_goldman(const Vec<D>* p, const double* t, double s) {
  auto lerp2 = [s](const Vec<D>& a, const Vec<D>& b, double ta, double tb) {
    return ((tb - s) * a + (s - ta) * b) / (tb - ta);
  };
  const Vec<D> a1 = lerp2(p[0], p[1], t[0], t[1]), a2 = lerp2(p[1], p[2], t[1], t[2]),
               a3 = lerp2(p[2], p[3], t[2], t[3]);
  const Vec<D> b1 = lerp2(a1, a2, t[0], t[2]), b2 = lerp2(a2, a3, t[1], t[3]);
  return lerp2(b1, b2, t[1], t[2]);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(natural_cubic)

BOOST_AUTO_TEST_CASE(natural_ends_have_zero_second_derivative_and_c2_simple_knots) {
  std::mt19937 rng(31);
  for (std::size_t n : {2u, 3u, 6u, 15u}) {
    BOOST_TEST_CONTEXT("n = " << n) {
      const auto points = random_points<3>(rng, n);
      const auto params = random_params(rng, n);
      const BSpline<3> c = natural_cubic_spline(points, params);
      BOOST_TEST(c.degree() == 3);
      check_interpolates(c, points, params);
      BOOST_TEST(castel::max_abs(c.derivatives(params.front(), 2)[2]) <= 1e-12);
      BOOST_TEST(castel::max_abs(c.derivatives(params.back(), 2)[2]) <= 1e-12);
      const auto interior = c.interior_knots();
      BOOST_TEST(interior.size() == n - 2);
      for (std::size_t i = 0; i < interior.size(); ++i) {
        BOOST_TEST(interior[i].first == params[i + 1]);
        BOOST_TEST(interior[i].second == 1);
      }
      const auto jump = jumps(c, params, 3);
      BOOST_TEST(jump[1] <= 1e-12);
      BOOST_TEST(jump[2] <= 1e-12);
      if (n > 2) BOOST_TEST(jump[3] > 1e-3);  // a cubic spline, not one cubic
    }
  }
}

BOOST_AUTO_TEST_CASE(tinyspline_natural_cubic_r10) {
  // ../shared/notes/peers.md R10 (tinyspline interpolation.c, interpolation_cubic_natural,
  // uniform parameters): the four Bezier pieces, exact.
  const std::vector<Vec2> points{{{1, -1}}, {{-1, 2}}, {{1, 4}}, {{4, 3}}, {{7, 5}}};
  const std::vector<std::vector<Vec2>> pieces{{{{1, -1}}, {{0, 0}}, {{-1, 1}}, {{-1, 2}}},
                                              {{{-1, 2}}, {{-1, 3}}, {{0, 4}}, {{1, 4}}},
                                              {{{1, 4}}, {{2, 4}}, {{3, 3}}, {{4, 3}}},
                                              {{{4, 3}}, {{5, 3}}, {{6, 4}}, {{7, 5}}}};
  const BSpline<2> c = natural_cubic_spline(points, Parametrization::uniform);
  for (std::size_t i = 0; i < 4; ++i) {
    BOOST_TEST_CONTEXT("piece " << i) {
      const double a = static_cast<double>(i), b = a + 1;
      const auto da = c.derivatives(a, 1, Extrapolation::error, Side::right);
      const auto db = c.derivatives(b, 1, Extrapolation::error, Side::left);
      const Vec2 bez[4] = {da[0], da[0] + da[1] / 3.0, db[0] - db[1] / 3.0, db[0]};
      for (std::size_t j = 0; j < 4; ++j) BOOST_TEST(castel::max_abs(bez[j] - pieces[i][j]) <= 1e-14);
    }
  }
}

BOOST_AUTO_TEST_CASE(clamped_honours_the_tangents) {
  std::mt19937 rng(32);
  for (std::size_t n : {2u, 5u, 11u}) {
    const auto points = random_points<2>(rng, n);
    const auto params = random_params(rng, n);
    NaturalCubicOptions<2> options;
    options.end = EndCondition::clamped;
    options.start_tangent = Vec2{{3, -4}};
    options.end_tangent = Vec2{{-1, 0.5}};
    const BSpline<2> c = natural_cubic_spline(points, params, options);
    check_interpolates(c, points, params);
    BOOST_TEST(castel::max_abs(c.derivatives(params.front(), 1)[1] - *options.start_tangent) <= 1e-12);
    BOOST_TEST(castel::max_abs(c.derivatives(params.back(), 1)[1] - *options.end_tangent) <= 1e-12);
    const auto jump = jumps(c, params, 2);
    BOOST_TEST(jump[1] <= 1e-12);
    BOOST_TEST(jump[2] <= 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(not_a_knot_has_a_continuous_third_derivative_at_the_second_knots) {
  std::mt19937 rng(33);
  for (std::size_t n : {5u, 6u, 12u}) {
    BOOST_TEST_CONTEXT("n = " << n) {
      const auto points = random_points<3>(rng, n);
      const auto params = random_params(rng, n);
      NaturalCubicOptions<3> options;
      options.end = EndCondition::not_a_knot;
      const BSpline<3> c = natural_cubic_spline(points, params, options);
      check_interpolates(c, points, params);
      for (std::size_t i : {std::size_t{1}, n - 2}) {
        const auto l = c.derivatives(params[i], 3, Extrapolation::error, Side::left);
        const auto r = c.derivatives(params[i], 3, Extrapolation::error, Side::right);
        BOOST_TEST(castel::max_abs(l[3] - r[3]) <= 1e-10 * (1.0 + castel::max_abs(l[3])));
      }
      // params[1] and params[n-2] are not knots; the others are, simple.
      const auto interior = c.interior_knots();
      BOOST_TEST(interior.size() == n - 4);
      for (std::size_t i = 0; i < interior.size(); ++i) BOOST_TEST(interior[i].first == params[i + 2]);
      const auto jump = jumps(c, params, 3);
      BOOST_TEST(jump[2] <= 1e-12);
      BOOST_TEST(jump[3] > 1e-3);  // at the real knots the third derivative jumps
    }
  }
  // Four points: the one cubic through them, the Lagrange interpolant.
  const auto points = random_points<2>(rng, 4);
  const std::vector<double> params{0, 0.7, 1.5, 3};
  NaturalCubicOptions<2> options;
  options.end = EndCondition::not_a_knot;
  const BSpline<2> c = natural_cubic_spline(points, params, options);
  const Lagrange<2> cubic(params, points);
  for (int s = 0; s <= 60; ++s)
    BOOST_TEST(castel::max_abs(c.evaluate(3.0 * s / 60) - cubic.evaluate(3.0 * s / 60)) <= 1e-12);
}

BOOST_AUTO_TEST_CASE(periodic_closes_c2) {
  std::mt19937 rng(34);
  for (std::size_t distinct : {3u, 4u, 9u}) {
    BOOST_TEST_CONTEXT("distinct = " << distinct) {
      auto points = random_points<3>(rng, distinct);
      points.push_back(points.front());
      NaturalCubicOptions<3> options;
      options.end = EndCondition::periodic;
      const BSpline<3> c = natural_cubic_spline(points, Parametrization::centripetal, options);
      const auto params = parametrize(points, Parametrization::centripetal);
      BOOST_TEST(c.is_periodic());
      BOOST_TEST(c.domain().first == params.front());
      BOOST_TEST(c.domain().last == params.back());
      check_interpolates(c, points, params);
      const auto start = c.derivatives(params.front(), 3, Extrapolation::error, Side::right);
      const auto end = c.derivatives(params.back(), 3, Extrapolation::error, Side::left);
      for (std::size_t k = 0; k <= 2; ++k)
        BOOST_TEST(castel::max_abs(start[k] - end[k]) <= 1e-11 * (1.0 + castel::max_abs(start[k])));
      const auto jump = jumps(c, params, 2);
      BOOST_TEST(jump[1] <= 1e-12);
      BOOST_TEST(jump[2] <= 1e-12);
      // Past the seam, extend wraps around the period.
      const double period = params.back() - params.front();
      BOOST_TEST(castel::max_abs(c.evaluate(params[1] + period, Extrapolation::extend) - points[1]) <= 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(end_condition_names_round_trip) {
  for (auto e : {EndCondition::natural, EndCondition::clamped, EndCondition::not_a_knot, EndCondition::periodic})
    BOOST_TEST((parse_end_condition(to_string(e)) == e));
  BOOST_TEST(error_message([] { parse_end_condition("free"); }) ==
             "end condition 'free' is not one of natural, clamped, not_a_knot, periodic");
}

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
  const std::vector<Vec2> one{{{0, 0}}};
  const std::vector<Vec2> three{{{0, 0}}, {{1, 0}}, {{1, 1}}};
  const std::vector<Vec2> open4{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 2}}};
  NaturalCubicOptions<2> clamped, not_a_knot, periodic, natural_with_tangent;
  clamped.end = EndCondition::clamped;
  not_a_knot.end = EndCondition::not_a_knot;
  periodic.end = EndCondition::periodic;
  natural_with_tangent.end_tangent = Vec2{{1, 0}};
  BOOST_TEST(error_message([&] { natural_cubic_spline(one, std::vector<double>{0}); }) ==
             "points: at least 2 are needed for natural end conditions, got 1");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 2}, not_a_knot); }) ==
             "points: at least 4 are needed for not_a_knot end conditions, got 3");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 2}, periodic); }) ==
             "points: at least 4 are needed for periodic end conditions (3 distinct, the first "
             "repeated at the end), got 3");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, Parametrization::chord, not_a_knot); }) ==
             "points: at least 4 are needed for not_a_knot end conditions, got 3");
  BOOST_TEST(error_message([&] { natural_cubic_spline(open4, Parametrization::chord, periodic); }) ==
             "points: periodic end conditions need a closed polygon, but points[3] (the last) "
             "differs from points[0]; repeat the first point at the end");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 2}, clamped); }) ==
             "start_tangent: clamped end conditions need it, none given");
  clamped.start_tangent = Vec2{{1, 0}};
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 2}, clamped); }) ==
             "end_tangent: clamped end conditions need it, none given");
  clamped.end_tangent = Vec2{{not_a_number, 0}};
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 2}, clamped); }) ==
             "end_tangent[0] is NaN");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 2}, natural_with_tangent); }) ==
             "end_tangent: only clamped end conditions take tangents, end is natural");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1, 1}); }) ==
             "params must be strictly increasing: params[2] = 1 <= params[1] = 1");
  BOOST_TEST(error_message([&] { natural_cubic_spline(three, std::vector<double>{0, 1}); }) ==
             "params: 3 values are needed, one per point, got 2");
  const std::vector<Vec2> repeated{{{0, 0}}, {{1, 0}}, {{1, 0}}, {{0, 2}}};
  BOOST_TEST(error_message([&] { natural_cubic_spline(repeated, Parametrization::chord); }) ==
             "points[2] coincides with points[1]: chord parametrization needs distinct consecutive points");
  BOOST_TEST(error_message([&] { natural_cubic_spline(repeated, Parametrization::centripetal); }) ==
             "points[2] coincides with points[1]: centripetal parametrization needs distinct consecutive points");
}

BOOST_AUTO_TEST_CASE(very_uneven_params_solve_or_fail_by_name) {
  // A gap of 1e-10 among gaps of 1: derivative rows of size 1e20 next to interpolation rows
  // of size 1; the row scaling keeps the solve from calling that singular.
  const std::vector<Vec2> points{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}, {{0, 0}}};
  for (EndCondition end : {EndCondition::natural, EndCondition::clamped}) {
    BOOST_TEST_CONTEXT("end = " << to_string(end)) {
      NaturalCubicOptions<2> options;
      options.end = end;
      if (end == EndCondition::clamped) options.start_tangent = options.end_tangent = Vec2{{1, 0}};
      const std::vector<double> params{0, 1e-10, 1, 2, 3};
      const BSpline<2> c = natural_cubic_spline(points, params, options);
      double size = 0;
      for (const auto& p : c.poles()) size = std::fmax(size, castel::max_abs(p));
      BOOST_TEST(size > 1e8);  // the steep start the gap forces
      check_interpolates(c, points, params, 1e-14 * size);  // rounding of poles that large
      if (end == EndCondition::natural) {
        // C'' = 0 to the rounding of the three poles it depends on: an ulp of them over the
        // span's length squared (1e-20 at the start) is what rounding can leave.
        const auto end_second_derivative = [&](std::size_t first, double h) {
          double local = 0;
          for (std::size_t i = first; i < first + 3; ++i) local = std::fmax(local, castel::max_abs(c.poles()[i]));
          return 4 * DBL_EPSILON * local / (h * h);
        };
        BOOST_TEST(castel::max_abs(c.derivatives(params.front(), 2)[2]) <= end_second_derivative(0, 1e-10));
        BOOST_TEST(castel::max_abs(c.derivatives(params.back(), 2)[2]) <= end_second_derivative(c.poles().size() - 3, 1.0));
      }
    }
  }
  // A gap of 1e-100: singular to working precision, a params error, never a wrong curve.
  for (EndCondition end : {EndCondition::natural, EndCondition::not_a_knot, EndCondition::periodic}) {
    NaturalCubicOptions<2> options;
    options.end = end;
    const std::string message = error_message(
        [&] { natural_cubic_spline(points, std::vector<double>{0, 1e-100, 1, 2, 3}, options); });
    BOOST_TEST(message.rfind("params: their spacing is too uneven, the interpolation system is "
                             "singular to working precision",
                             0) == 0,
               message);
  }
}

// A fixed-seed random walk of n points in 3D with steps in [-1, 1]^3.
std::vector<Vec3> random_walk(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::vector<Vec3> p(n);
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = 0; j < 3; ++j) p[i][j] = p[i - 1][j] + step(rng);
  return p;
}

BOOST_AUTO_TEST_CASE(twenty_thousand_points_for_every_end_condition) {
  // Hours with a dense O(n^3) solve; the banded one makes it immediate (time not asserted).
  std::mt19937 rng(35);
  const std::size_t n = 20000;
  const auto walk = random_walk(rng, n);
  for (EndCondition end : {EndCondition::natural, EndCondition::clamped, EndCondition::not_a_knot,
                           EndCondition::periodic}) {
    BOOST_TEST_CONTEXT("end = " << to_string(end)) {
      auto points = walk;
      if (end == EndCondition::periodic) points.push_back(points.front());
      const auto params = parametrize(points, Parametrization::chord);
      NaturalCubicOptions<3> options;
      options.end = end;
      if (end == EndCondition::clamped) {
        options.start_tangent = Vec3{{0.6, -0.8, 0}};
        options.end_tangent = Vec3{{0, 0.28, 0.96}};
      }
      const BSpline<3> c = natural_cubic_spline(points, params, options);
      BOOST_TEST(c.is_periodic() == (end == EndCondition::periodic));
      // Relative to the extent of the walk.
      double extent = 0;
      for (const auto& p : points) extent = std::fmax(extent, castel::max_abs(p));
      BOOST_TEST(extent > 10.0);
      double worst = 0, second = 0;
      for (std::size_t i = 0; i < points.size(); ++i)
        for (Side side : {Side::left, Side::right}) {
          const auto d = c.derivatives(params[i], 2, Extrapolation::error, side);
          worst = std::fmax(worst, castel::max_abs(d[0] - points[i]));
          second = std::fmax(second, castel::max_abs(d[2]));
        }
      BOOST_TEST(worst <= 1e-12 * extent);
      BOOST_TEST(second > 0.1);  // the largest |C''| at the params, the scale for the ends
      if (end == EndCondition::natural) {
        BOOST_TEST(castel::max_abs(c.derivatives(params.front(), 2)[2]) <= 1e-9 * second);
        BOOST_TEST(castel::max_abs(c.derivatives(params.back(), 2)[2]) <= 1e-9 * second);
      }
      if (end == EndCondition::clamped) {
        BOOST_TEST(castel::max_abs(c.derivatives(params.front(), 1)[1] - *options.start_tangent) <= 1e-9);
        BOOST_TEST(castel::max_abs(c.derivatives(params.back(), 1)[1] - *options.end_tangent) <= 1e-9);
      }
      if (end == EndCondition::periodic) {
        const auto start = c.derivatives(params.front(), 2, Extrapolation::error, Side::right);
        const auto last = c.derivatives(params.back(), 2, Extrapolation::error, Side::left);
        BOOST_TEST(castel::max_abs(start[1] - last[1]) <= 1e-9 * (1.0 + castel::max_abs(start[1])));
        BOOST_TEST(castel::max_abs(start[2] - last[2]) <= 1e-9 * second);
      }
    }
  }
}

// The collocation system written out densely from the result's own knots, in the kernel's
// row order, and solved by solve_dense: the poles the O(n) solve must reproduce.
template <int D>
std::vector<std::vector<double>> dense_poles(const BSpline<D>& c, const std::vector<Vec<D>>& points,
                                             const std::vector<double>& params,
                                             const NaturalCubicOptions<D>& options) {
  const bool periodic = options.end == EndCondition::periodic;
  const std::size_t unknowns = c.poles().size() - (periodic ? 3 : 0);
  std::vector<std::vector<double>> a, b;
  auto add = [&](double t, int k, Side side, const Vec<D>& value) {
    const int span = c.find_span(t, side);
    const auto basis = basis_function_derivatives(span, t, 3, k, c.knots());
    std::vector<double> row(unknowns, 0.0);
    for (std::size_t r = 0; r < 4; ++r)
      row[(static_cast<std::size_t>(span) - 3 + r) % unknowns] += basis[static_cast<std::size_t>(k)][r];
    a.push_back(row);
    b.emplace_back(value.c.begin(), value.c.end());
  };
  const std::size_t last = points.size() - 1;
  const int k = options.end == EndCondition::natural ? 2 : 1;
  add(params.front(), 0, Side::right, points.front());
  if (options.end == EndCondition::natural) add(params.front(), k, Side::right, Vec<D>{});
  if (options.end == EndCondition::clamped) add(params.front(), k, Side::right, *options.start_tangent);
  for (std::size_t i = 1; i < last; ++i) add(params[i], 0, Side::right, points[i]);
  if (options.end == EndCondition::natural) add(params.back(), k, Side::left, Vec<D>{});
  if (options.end == EndCondition::clamped) add(params.back(), k, Side::left, *options.end_tangent);
  if (!periodic) add(params.back(), 0, Side::left, points.back());
  return solve_dense(a, b);
}

BOOST_AUTO_TEST_CASE(banded_solve_gives_the_dense_solve_poles) {
  std::mt19937 rng(36);
  for (EndCondition end : {EndCondition::natural, EndCondition::clamped, EndCondition::not_a_knot,
                           EndCondition::periodic}) {
    for (std::size_t n : {4u, 5u, 8u, 13u, 30u}) {
      BOOST_TEST_CONTEXT("end = " << to_string(end) << ", n = " << n) {
        auto points = random_points<2>(rng, n);
        if (end == EndCondition::periodic) points.back() = points.front();
        const auto params = random_params(rng, n);
        NaturalCubicOptions<2> options;
        options.end = end;
        if (end == EndCondition::clamped) {
          options.start_tangent = random_points<2>(rng, 1)[0];
          options.end_tangent = random_points<2>(rng, 1)[0];
        }
        const BSpline<2> c = natural_cubic_spline(points, params, options);
        const auto expected = dense_poles(c, points, params, options);
        double size = 0, worst = 0;
        for (std::size_t j = 0; j < c.poles().size(); ++j) {
          const auto& e = expected[j % expected.size()];
          size = std::fmax(size, castel::max_abs(c.poles()[j]));
          for (std::size_t d = 0; d < 2; ++d) worst = std::fmax(worst, std::fabs(c.poles()[j][d] - e[d]));
        }
        BOOST_TEST(c.poles().size() == expected.size() + (end == EndCondition::periodic ? 3 : 0));
        BOOST_TEST(size > 1.0);
        BOOST_TEST(worst <= 1e-12 * size);
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(cardinal_and_catmull_rom)

BOOST_AUTO_TEST_CASE(uniform_catmull_rom_is_the_basis_matrix_curve) {
  // Interior segments: [u^3 u^2 u 1] M_CR [P_k-1 .. P_k+2] (Catmull and Rom 1974), and so
  // the cardinal spline of tension 0.
  std::mt19937 rng(41);
  const auto points = random_points<3>(rng, 8);
  const BSpline<3> c = catmull_rom(points);
  const BSpline<3> cardinal = cardinal_spline(points, CardinalOptions<3>{});
  BOOST_TEST(max_difference(c, cardinal, 2) == 0.0);
  BOOST_TEST(c.domain().first == 0.0);
  BOOST_TEST(c.domain().last == 7.0);
  for (std::size_t k = 1; k + 2 < points.size(); ++k)
    for (int s = 0; s <= 20; ++s) {
      const double u = s / 20.0;
      const auto w = cubic_blending(CubicBasis::catmull_rom, u);
      Vec3 expected;
      for (std::size_t j = 0; j < 4; ++j) expected += w[j] * points[k - 1 + j];
      BOOST_TEST(castel::max_abs(c.evaluate(static_cast<double>(k) + u) - expected) <= 1e-13);
    }
  check_interpolates(c, points, catmull_rom_knots(points, 0.0));
  BOOST_TEST(jumps(c, catmull_rom_knots(points, 0.0), 1)[1] <= 1e-13);
  // Open ends: the first and last chord as end tangents.
  BOOST_TEST(castel::max_abs(c.derivatives(0.0, 1)[1] - (points[1] - points[0])) <= 1e-13);
  BOOST_TEST(castel::max_abs(c.derivatives(7.0, 1)[1] - (points[7] - points[6])) <= 1e-13);
}

BOOST_AUTO_TEST_CASE(centripetal_and_chordal_equal_the_barry_goldman_pyramid) {
  std::mt19937 rng(42);
  for (double alpha : {0.5, 1.0, 0.3}) {
    for (bool closed : {false, true}) {
      BOOST_TEST_CONTEXT("alpha = " << alpha << (closed ? ", closed" : ", open")) {
        const auto points = random_points<2>(rng, 7);
        const std::size_t n = points.size();
        const BSpline<2> c = catmull_rom(points, alpha, closed);
        const auto t = catmull_rom_knots(points, alpha, closed);
        BOOST_TEST(c.is_periodic() == closed);
        // The pyramid's four points and knots for segment i; open ends take the reflected
        // phantom point one knot step further out.
        const std::size_t segments = closed ? n : n - 1;
        const double period = closed ? t[n] - t[0] : 0.0;
        for (std::size_t i = 0; i < segments; ++i) {
          Vec2 p[4];
          double k[4];
          for (int j = -1; j <= 2; ++j) {
            const long idx = static_cast<long>(i) + j;
            const auto slot = static_cast<std::size_t>(j + 1);
            if (closed) {
              const long m = static_cast<long>(n);
              const long w = ((idx % m) + m) % m;
              p[slot] = points[static_cast<std::size_t>(w)];
              k[slot] = t[static_cast<std::size_t>(w)] + period * static_cast<double>((idx - w) / m);
              if (idx == m) k[slot] = t[n];
            } else if (idx < 0) {
              p[slot] = 2.0 * points[0] - points[1];
              k[slot] = t[0] - (t[1] - t[0]);
            } else if (idx >= static_cast<long>(n)) {
              p[slot] = 2.0 * points[n - 1] - points[n - 2];
              k[slot] = t[n - 1] + (t[n - 1] - t[n - 2]);
            } else {
              p[slot] = points[static_cast<std::size_t>(idx)];
              k[slot] = t[static_cast<std::size_t>(idx)];
            }
          }
          for (int s = 0; s <= 32; ++s) {
            const double u = k[1] + (k[2] - k[1]) * s / 32.0;
            BOOST_TEST(castel::max_abs(c.evaluate(u) - barry_goldman(p, k, u)) <= 1e-12);
          }
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(tension_scales_the_tangents) {
  // Hearn & Baker: P'(0) = (1 - t)/2 (P_k+1 - P_k-1) on uniform knots.
  std::mt19937 rng(43);
  const auto points = random_points<3>(rng, 6);
  CardinalOptions<3> options;
  options.tension = 0.4;
  const BSpline<3> c = cardinal_spline(points, options);
  for (std::size_t k = 1; k + 1 < points.size(); ++k)
    for (Side side : {Side::left, Side::right}) {
      const auto d = c.derivatives(static_cast<double>(k), 1, Extrapolation::error, side);
      BOOST_TEST(castel::max_abs(d[1] - 0.3 * (points[k + 1] - points[k - 1])) <= 1e-13);
    }
  // Tension 1 leaves only the points: every tangent is zero.
  options.tension = 1.0;
  const BSpline<3> flat = cardinal_spline(points, options);
  BOOST_TEST(castel::max_abs(flat.derivatives(2.0, 1)[1]) == 0.0);
}

BOOST_AUTO_TEST_CASE(closed_curves_are_periodic_and_c1_across_the_seam) {
  std::mt19937 rng(44);
  const auto points = random_points<3>(rng, 5);
  CardinalOptions<3> options;
  options.closed = true;
  options.alpha = 0.5;
  options.tension = -0.2;
  const BSpline<3> c = cardinal_spline(points, options);
  const auto t = catmull_rom_knots(points, 0.5, true);
  BOOST_TEST(c.is_periodic());
  BOOST_TEST(c.domain().last == t.back());
  auto closed_points = points;
  closed_points.push_back(points.front());
  check_interpolates(c, closed_points, t);
  BOOST_TEST(jumps(c, t, 1)[1] <= 1e-13);
  const auto start = c.derivatives(t.front(), 1, Extrapolation::error, Side::right);
  const auto end = c.derivatives(t.back(), 1, Extrapolation::error, Side::left);
  BOOST_TEST(castel::max_abs(start[0] - end[0]) <= 1e-13);
  BOOST_TEST(castel::max_abs(start[1] - end[1]) <= 1e-13);
}

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
  const std::vector<Vec2> one{{{0, 0}}};
  const std::vector<Vec2> two{{{0, 0}}, {{1, 0}}};
  const std::vector<Vec2> repeated{{{0, 0}}, {{1, 0}}, {{1, 0}}, {{0, 2}}};
  const std::vector<Vec2> closing{{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 0}}};
  BOOST_TEST(error_message([&] { catmull_rom(one); }) == "points: at least 2 are needed, got 1");
  BOOST_TEST(error_message([&] { catmull_rom(two, 0.0, true); }) == "points: at least 3 are needed, got 2");
  BOOST_TEST(error_message([&] { catmull_rom(closing, 0.0, true); }) ==
             "points: a closed curve takes each point once, but points[3] repeats points[0]; "
             "leave the closing point out");
  BOOST_TEST(error_message([&] { catmull_rom(repeated, 0.5); }) ==
             "points[2] coincides with points[1]: centripetal parametrization needs distinct consecutive points");
  BOOST_TEST(error_message([&] { catmull_rom(repeated, 0.25); }) ==
             "points[2] coincides with points[1]: knot spacing |P_i+1 - P_i|^alpha with alpha = "
             "0.25 needs distinct consecutive points");
  BOOST_TEST(error_message([&] { catmull_rom(two, -1.0); }) == "alpha = -1 must be >= 0");
  BOOST_TEST(error_message([&] { catmull_rom(two, not_a_number); }) == "alpha is NaN");
  CardinalOptions<2> options;
  options.tension = not_a_number;
  BOOST_TEST(error_message([&] { cardinal_spline(two, options); }) == "tension is NaN");
  BOOST_TEST(error_message([&] { catmull_rom_tangents(two, std::vector<double>{0, 1}, true); }) ==
             "t: 3 knots are needed (one per point and the closing one), got 2");
  // Uniform knots do not need distinct points.
  BOOST_TEST(catmull_rom(repeated).pole_count() == 10);
}

// Review 2 finding 7: |chord|^alpha overflowed ("t[1] is inf") or underflowed ("t must be
// strictly increasing: t[1] = 0"); the knots are then (|chord| / longest)^alpha sums.
BOOST_AUTO_TEST_CASE(extreme_alpha_keeps_the_curve) {
  const std::vector<Vec2> square{{{0, 0}}, {{10, 0}}, {{10, 10}}, {{0, 10}}};
  // 10^400 overflows; equal chords give unit steps, and the uniform curve.
  BOOST_TEST(catmull_rom_knots(square, 400.0, false) == (std::vector<double>{0, 1, 2, 3}));
  BOOST_TEST(catmull_rom_knots(square, 400.0, true) == (std::vector<double>{0, 1, 2, 3, 4}));
  BOOST_TEST((catmull_rom(square, 400.0).poles() == catmull_rom(square, 0.0).poles()));
  // 1.4e-5^100 underflows: steps (1 / sqrt 2)^100 = 2^-50 and 1.
  const std::vector<Vec2> small{{{0, 0}}, {{1e-5, 0}}, {{2e-5, 1e-5}}};
  const auto t = catmull_rom_knots(small, 100.0, false);
  BOOST_TEST(t.size() == 3u);
  BOOST_TEST(std::fabs(t[1] - std::ldexp(1.0, -50)) <= 1e-13 * std::ldexp(1.0, -50));
  BOOST_TEST(t[2] == 1 + t[1]);
  const BSpline<2> c = catmull_rom(small, 100.0);
  check_interpolates(c, small, t);
  // Moderate alpha keeps the documented |chord|^alpha steps.
  const auto moderate = catmull_rom_knots(square, 0.7, false);
  BOOST_TEST(std::fabs(moderate[3] - 3 * std::pow(10.0, 0.7)) <= 1e-14 * moderate[3]);
  // Chords 1 and 1e-5 at alpha = 4: a step of 1e-20 beside 1 is lost to rounding.
  const std::vector<Vec2> uneven{{{0, 0}}, {{1, 0}}, {{1, 1e-5}}};
  BOOST_TEST(error_message([&] { catmull_rom(uneven, 4.0); }) ==
             "alpha = 4: the knot step |points[2] - points[1]|^alpha vanishes under rounding beside "
             "t[1] = 1 (the chords are too unequal for this alpha)");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(kochanek_bartels_splines)

BOOST_AUTO_TEST_CASE(zero_tcb_is_catmull_rom) {
  std::mt19937 rng(51);
  for (bool closed : {false, true}) {
    const auto points = random_points<3>(rng, 7);
    KochanekBartelsOptions<3> options;
    options.closed = closed;
    const BSpline<3> kb = kochanek_bartels(points, options);
    const BSpline<3> cr = catmull_rom(points, 0.0, closed);
    BOOST_TEST(kb.is_periodic() == closed);
    BOOST_TEST(kb.domain().last == cr.domain().last);
    BOOST_TEST(max_difference(kb, cr, 3) <= 1e-13);
    // Tension alone is the cardinal spline of the same tension.
    options.tension = {0.35};
    CardinalOptions<3> cardinal;
    cardinal.tension = 0.35;
    cardinal.closed = closed;
    BOOST_TEST(max_difference(kochanek_bartels(points, options), cardinal_spline(points, cardinal), 3) <= 1e-13);
  }
}

BOOST_AUTO_TEST_CASE(one_hand_computed_tangent_pair) {
  // Kochanek and Bartels 1984 at P_1 = (1, 2) with T = 0.5, C = 0.25, B = -0.5,
  // a = P_1 - P_0 = (1, 2), b = P_2 - P_1 = (2, 1):
  //   out = DD = 0.25 [0.5 * 1.25 a + 1.5 * 0.75 b] = (0.71875, 0.59375)   (leaving P_1)
  //   in  = DS = 0.25 [0.5 * 0.75 a + 1.5 * 1.25 b] = (1.03125, 0.65625)   (arriving at P_1)
  const std::vector<Vec2> points{{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 1}}};
  KochanekBartelsOptions<2> options;
  options.tension = {0, 0.5, 0, 0};
  options.continuity = {0, 0.25, 0, 0};
  options.bias = {0, -0.5, 0, 0};
  const BSpline<2> c = kochanek_bartels(points, options);
  const auto out = c.derivatives(1.0, 1, Extrapolation::error, Side::right);
  const auto in = c.derivatives(1.0, 1, Extrapolation::error, Side::left);
  BOOST_TEST(castel::max_abs(out[1] - Vec2{{0.71875, 0.59375}}) <= 1e-15);
  BOOST_TEST(castel::max_abs(in[1] - Vec2{{1.03125, 0.65625}}) <= 1e-15);
  BOOST_TEST(castel::max_abs(out[0] - points[1]) <= 1e-15);
  // The other points keep the Catmull-Rom tangent (P_3 - P_1) / 2 at P_2.
  const auto at2 = c.derivatives(2.0, 1, Extrapolation::error, Side::left);
  BOOST_TEST(castel::max_abs(at2[1] - Vec2{{1.5, -0.5}}) <= 1e-15);
  // Open ends: out_0 = (1 - T)(1 + B C) and in_3 = (1 - T)(1 - B C) times the end chords.
  options.tension = {0.2};
  options.continuity = {0.5};
  options.bias = {0.5};
  const BSpline<2> e = kochanek_bartels(points, options);
  BOOST_TEST(castel::max_abs(e.derivatives(0.0, 1)[1] - 0.8 * 1.25 * (points[1] - points[0])) <= 4e-15);
  BOOST_TEST(castel::max_abs(e.derivatives(3.0, 1)[1] - 0.8 * 0.75 * (points[3] - points[2])) <= 4e-15);
}

// Kochanek and Bartels 1984, fig. on continuity: C = -1 gives "box corners", each segment
// the straight chord (both its tangents are the chord); C = +1 leaves each point along the
// previous chord and arrives along the next one ("inverted corners").
BOOST_AUTO_TEST_CASE(continuity_minus_one_is_the_polygon) {
  const std::vector<Vec2> points{{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 1}}, {{6, 2}}};
  KochanekBartelsOptions<2> options;
  options.continuity = {-1};
  const BSpline<2> box = kochanek_bartels(points, options);
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const auto d = box.derivatives(static_cast<double>(i) + f, 1, Extrapolation::error,
                                     f == 1.0 ? Side::left : Side::right);
      const Vec2 chord = points[i + 1] - points[i];
      BOOST_TEST(castel::max_abs(d[0] - (points[i] + f * chord)) <= 1e-14);
      BOOST_TEST(castel::max_abs(d[1] - chord) <= 1e-14);
    }
  options.continuity = {1};
  const BSpline<2> inverted = kochanek_bartels(points, options);
  const auto leave = inverted.derivatives(2.0, 1, Extrapolation::error, Side::right)[1];
  const auto arrive = inverted.derivatives(2.0, 1, Extrapolation::error, Side::left)[1];
  BOOST_TEST(castel::max_abs(leave - (points[2] - points[1])) <= 1e-14);
  BOOST_TEST(castel::max_abs(arrive - (points[3] - points[2])) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(continuity_makes_a_kink_bias_and_tension_do_not) {
  std::mt19937 rng(52);
  const auto points = random_points<3>(rng, 6);
  const std::vector<double> params{0, 1, 2, 3, 4, 5};
  KochanekBartelsOptions<3> options;
  options.tension = {0.3, -0.2, 0.1, 0.5, 0, 0.2};
  options.bias = {0.7};
  BOOST_TEST(jumps(kochanek_bartels(points, options), params, 1)[1] <= 1e-13);
  options.continuity = {-0.6};
  BOOST_TEST(jumps(kochanek_bartels(points, options), params, 1)[1] > 1e-2);
}

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
  const std::vector<Vec2> three{{{0, 0}}, {{1, 0}}, {{1, 1}}};
  KochanekBartelsOptions<2> options;
  options.bias = {0.1, 0.2};
  BOOST_TEST(error_message([&] { kochanek_bartels(three, options); }) ==
             "bias: 1 value or one per point (3) is needed, got 2");
  options.bias = {};
  options.continuity = {0, not_a_number, 0};
  BOOST_TEST(error_message([&] { kochanek_bartels(three, options); }) == "continuity[1] is NaN");
  options.continuity = {};
  options.tension = {1, 2, 3, 4};
  BOOST_TEST(error_message([&] { kochanek_bartels(three, options); }) ==
             "tension: 1 value or one per point (3) is needed, got 4");
  BOOST_TEST(error_message([&] { kochanek_bartels(std::vector<Vec2>{{{0, 0}}}); }) ==
             "points: at least 2 are needed, got 1");
  KochanekBartelsOptions<2> closed;
  closed.closed = true;
  BOOST_TEST(error_message([&] { kochanek_bartels(std::vector<Vec2>(three.begin(), three.begin() + 2), closed); }) ==
             "points: at least 3 are needed, got 2");
}

// An overflowing tangent was reported as "poles[2][1] is -inf".
BOOST_AUTO_TEST_CASE(overflowing_tangents_name_the_parameter) {
  const std::vector<Vec2> square{{{0, 0}}, {{10, 0}}, {{10, 10}}, {{0, 10}}};
  KochanekBartelsOptions<2> options;
  options.tension = {1e308};
  BOOST_TEST(error_message([&] { kochanek_bartels(square, options); }) ==
             "tension = 1e+308 makes the tangent at points[0] overflow");
  options.tension = {};
  options.continuity = {0, 0, 1e308, 0};
  BOOST_TEST(error_message([&] { kochanek_bartels(square, options); }) ==
             "continuity[2] = 1e+308 makes the tangent at points[2] overflow");
  options.continuity = {};
  options.bias = {0, 1e308, 0, 0};
  BOOST_TEST(error_message([&] { kochanek_bartels(square, options); }) ==
             "bias[1] = 1e+308 makes the tangent at points[1] overflow");
  const std::vector<Vec2> huge{{{-1.5e308, 0}}, {{1.5e308, 0}}};
  BOOST_TEST(error_message([&] { kochanek_bartels(huge); }) ==
             "points[0]: the tangent there overflows");
  // Large but finite: still a curve.
  options.bias = {};
  options.continuity = {1e300};
  BOOST_TEST(kochanek_bartels(square, options).pole_count() == 10);
}

BOOST_AUTO_TEST_SUITE_END()
