#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "castel/basis_matrix.hpp"
#include "castel/error.hpp"
#include "castel/fraction.hpp"
#include "castel/hermite.hpp"

using namespace castel;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();

bool message_contains(const Error& e, const std::string& part) {
  return std::string(e.what()).find(part) != std::string::npos;
}

auto mentions(const std::string& part) {
  return [part](const Error& e) { return message_contains(e, part); };
}

// The k-th derivative of the row [t^3 t^2 t 1], exactly, times M_H: the exact blending
// function derivatives of the lecture's P(t) = [t^3 t^2 t 1] M_H G.
std::array<Fraction, 4> exact_blending_derivatives(const Fraction& t, int order) {
  using Row = std::array<Fraction, 4>;
  const Row powers[] = {Row{t * t * t, t * t, t, 1}, Row{3 * t * t, 2 * t, 1, 0},
                        Row{6 * t, 2, 0, 0}, Row{6, 0, 0, 0}};
  const Row& row = powers[order];
  const Matrix4 m_h = basis_matrix(CubicBasis::hermite);
  Row r;
  for (std::size_t j = 0; j < 4; ++j)
    for (std::size_t k = 0; k < 4; ++k) r[j] += row[k] * m_h[k][j];
  return r;
}

template <int D>
Vec<D> random_vec(std::mt19937& rng, double range = 10.0) {
  std::uniform_real_distribution<double> u(-range, range);
  Vec<D> v;
  for (int j = 0; j < D; ++j) v[static_cast<std::size_t>(j)] = u(rng);
  return v;
}

template <int D>
std::vector<Vec<D>> random_vecs(std::mt19937& rng, std::size_t n) {
  std::vector<Vec<D>> v(n);
  for (auto& p : v) p = random_vec<D>(rng);
  return v;
}

template <int D>
double max_abs(const std::vector<Vec<D>>& v) {
  double m = 0;
  for (const auto& p : v) m = std::fmax(m, castel::max_abs(p));
  return m;
}

// Increasing parameters with uneven steps in [0.1, 3), starting at `start`.
std::vector<double> random_params(std::mt19937& rng, std::size_t n, double start) {
  std::uniform_real_distribution<double> step(0.1, 3.0);
  std::vector<double> t(n, start);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + step(rng);
  return t;
}

// C(params[i]) = points[i] and C'(params[i]) = tangents[i] from every side that exists.
template <int D>
void check_interpolation(const BSpline<D>& c, const std::vector<Vec<D>>& points,
                         const std::vector<Vec<D>>& tangents, const std::vector<double>& params) {
  const double tol = 1e-12 * std::fmax(1.0, std::fmax(max_abs(points), max_abs(tangents)));
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (Side side : {Side::left, Side::right}) {
      if ((side == Side::left && i == 0) || (side == Side::right && i + 1 == n)) continue;
      BOOST_TEST_CONTEXT("i = " << i << (side == Side::left ? ", left" : ", right")) {
        const auto d = c.derivatives(params[i], 1, Extrapolation::error, side);
        BOOST_TEST(castel::max_abs(d[0] - points[i]) <= tol);
        BOOST_TEST(castel::max_abs(d[1] - tangents[i]) <= tol);
      }
    }
  }
}

// The knot vector of a Hermite spline: clamped, interior knots = params of multiplicity 3.
template <int D>
void check_structure(const BSpline<D>& c, const std::vector<double>& params) {
  const std::size_t n = params.size();
  BOOST_TEST(c.degree() == 3);
  BOOST_TEST(c.pole_count() == static_cast<int>(3 * (n - 1) + 1));
  BOOST_TEST(c.domain().first == params.front(), boost::test_tools::tolerance(0.0));
  BOOST_TEST(c.domain().last == params.back(), boost::test_tools::tolerance(0.0));
  const auto interior = c.interior_knots();
  BOOST_TEST(interior.size() == n - 2);
  for (std::size_t i = 0; i < interior.size(); ++i) {
    BOOST_TEST(interior[i].first == params[i + 1], boost::test_tools::tolerance(0.0));
    BOOST_TEST(interior[i].second == 3);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(blending)

BOOST_AUTO_TEST_CASE(only_h1_is_non_zero_at_one) {
  // The lecture: at t = 1 only H1 differs from zero (it carries C0 continuity).
  const auto h = hermite_blending(1.0);
  BOOST_TEST(h[0] == 0.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(h[1] == 1.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(h[2] == 0.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(h[3] == 0.0, boost::test_tools::tolerance(0.0));
  // And symmetrically only H0 at t = 0.
  const auto h0 = hermite_blending(0.0);
  BOOST_TEST(h0[0] == 1.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(h0[1] == 0.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(h0[2] == 0.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(h0[3] == 0.0, boost::test_tools::tolerance(0.0));
}

BOOST_AUTO_TEST_CASE(end_slopes_select_the_tangents) {
  // H2'(0) = 1 and H3'(1) = 1; every other blending slope vanishes at the ends.
  const auto s0 = hermite_blending_derivatives(0.0, 1), s1 = hermite_blending_derivatives(1.0, 1);
  const std::array<double, 4> e2{0, 0, 1, 0}, e3{0, 0, 0, 1};
  for (std::size_t j = 0; j < 4; ++j) {
    BOOST_TEST(s0[j] == e2[j], boost::test_tools::tolerance(0.0));
    BOOST_TEST(s1[j] == e3[j], boost::test_tools::tolerance(0.0));
  }
}

BOOST_AUTO_TEST_CASE(blending_functions_are_the_row_times_m_h) {
  // At dyadic t = k/64 the exact values are compared with the double formulas, and with
  // the generic [t^3 t^2 t 1] M of basis_matrix.
  for (int k = -32; k <= 96; ++k) {
    const double t = k / 64.0;
    BOOST_TEST_CONTEXT("t = " << t) {
      for (int order = 0; order <= 3; ++order) {
        const auto exact = exact_blending_derivatives(Fraction(k, 64), order);
        const auto h = hermite_blending_derivatives(t, order);
        for (std::size_t j = 0; j < 4; ++j)
          BOOST_TEST(std::fabs(h[j] - exact[j].to_double()) <= 1e-14);
      }
      const auto h = hermite_blending(t), generic = cubic_blending(CubicBasis::hermite, t);
      for (std::size_t j = 0; j < 4; ++j) BOOST_TEST(std::fabs(h[j] - generic[j]) <= 1e-14);
    }
  }
}

BOOST_AUTO_TEST_CASE(point_weights_sum_to_one_and_mirror) {
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    const auto h = hermite_blending(t), m = hermite_blending(1.0 - t);
    BOOST_TEST(std::fabs(h[0] + h[1] - 1.0) <= 1e-15);
    BOOST_TEST(std::fabs(h[0] - m[1]) <= 1e-15);  // H0(t) = H1(1 - t)
    BOOST_TEST(std::fabs(h[2] + m[3]) <= 1e-15);  // H2(t) = -H3(1 - t)
  }
}

BOOST_AUTO_TEST_CASE(bad_order_or_parameter_is_an_error) {
  BOOST_CHECK_EXCEPTION(hermite_blending_derivatives(0.5, 4), Error, mentions("order = 4"));
  BOOST_CHECK_EXCEPTION(hermite_blending_derivatives(0.5, -1), Error, mentions("order = -1"));
  BOOST_CHECK_EXCEPTION(hermite_blending(not_a_number), Error, mentions("t is NaN"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(segment)

BOOST_AUTO_TEST_CASE(hermite_to_bezier_is_the_lecture_relation) {
  // P1 = P0 + P'(0)/3, P2 = P3 - P'(1)/3.
  const Vec2 p0{{1, 2}}, p1{{4, -1}}, d0{{3, 6}}, d1{{-9, 3}};
  const Bezier<2> b = hermite_segment(p0, p1, d0, d1);
  const std::vector<Vec2> expected{{{1, 2}}, {{2, 4}}, {{7, -2}}, {{4, -1}}};
  BOOST_TEST(b.degree() == 3);
  for (std::size_t i = 0; i < 4; ++i)
    BOOST_TEST(castel::max_abs(b.poles()[i] - expected[i]) <= 1e-15);
}

BOOST_AUTO_TEST_CASE(reproduces_points_and_tangents_at_both_ends) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p0 = random_vec<3>(rng), p1 = random_vec<3>(rng);
    const auto d0 = random_vec<3>(rng), d1 = random_vec<3>(rng);
    const Bezier<3> b = hermite_segment(p0, p1, d0, d1);
    const double tol = 1e-13 * std::fmax(std::fmax(castel::max_abs(p0), castel::max_abs(p1)),
                                         std::fmax(castel::max_abs(d0), castel::max_abs(d1)));
    const auto at0 = b.derivatives(0.0, 1), at1 = b.derivatives(1.0, 1);
    BOOST_TEST(castel::max_abs(at0[0] - p0) <= tol);
    BOOST_TEST(castel::max_abs(at0[1] - d0) <= tol);
    BOOST_TEST(castel::max_abs(at1[0] - p1) <= tol);
    BOOST_TEST(castel::max_abs(at1[1] - d1) <= tol);
    // Inside, it is the lecture's P(t) = p0 H0 + p1 H1 + d0 H2 + d1 H3.
    for (int k = 1; k < 16; ++k) {
      const double t = k / 16.0;
      const auto h = hermite_blending(t);
      const Vec3 blended = h[0] * p0 + h[1] * p1 + h[2] * d0 + h[3] * d1;
      BOOST_TEST(castel::max_abs(b.evaluate(t) - blended) <= tol);
    }
  }
}

BOOST_AUTO_TEST_CASE(agrees_with_the_matrix_conversion) {
  std::mt19937 rng(43);
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<Vec2, 4> g{random_vec<2>(rng), random_vec<2>(rng), random_vec<2>(rng),
                                random_vec<2>(rng)};
    const Bezier<2> direct = hermite_segment(g[0], g[1], g[2], g[3]);
    const Bezier<2> by_matrix = to_bezier(g, CubicBasis::hermite);
    for (std::size_t i = 0; i < 4; ++i)
      BOOST_TEST(castel::max_abs(direct.poles()[i] - by_matrix.poles()[i]) <= 1e-14);
  }
}

BOOST_AUTO_TEST_CASE(non_finite_input_is_an_error) {
  const Vec2 ok{{0, 0}}, bad{{1, not_a_number}};
  BOOST_CHECK_EXCEPTION(hermite_segment(bad, ok, ok, ok), Error, mentions("p0[1] is NaN"));
  BOOST_CHECK_EXCEPTION(hermite_segment(ok, bad, ok, ok), Error, mentions("p1[1] is NaN"));
  BOOST_CHECK_EXCEPTION(hermite_segment(ok, ok, bad, ok), Error, mentions("d0[1] is NaN"));
  BOOST_CHECK_EXCEPTION(hermite_segment(ok, ok, ok, bad), Error, mentions("d1[1] is NaN"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(spline)

BOOST_AUTO_TEST_CASE(uniform_params_by_default) {
  std::mt19937 rng(1);
  for (std::size_t n : {2, 3, 7}) {
    BOOST_TEST_CONTEXT("n = " << n) {
      const auto points = random_vecs<2>(rng, n), tangents = random_vecs<2>(rng, n);
      const BSpline<2> c = hermite_spline(points, tangents);
      std::vector<double> uniform(n);
      for (std::size_t i = 0; i < n; ++i) uniform[i] = static_cast<double>(i);
      check_structure(c, uniform);
      check_interpolation(c, points, tangents, uniform);
    }
  }
}

BOOST_AUTO_TEST_CASE(given_params) {
  std::mt19937 rng(2);
  for (std::size_t n : {2, 4, 9}) {
    BOOST_TEST_CONTEXT("n = " << n) {
      const auto points = random_vecs<3>(rng, n), tangents = random_vecs<3>(rng, n);
      const auto params = random_params(rng, n, -2.5);
      const BSpline<3> c = hermite_spline(points, tangents, params);
      check_structure(c, params);
      check_interpolation(c, points, tangents, params);
    }
  }
}

BOOST_AUTO_TEST_CASE(each_span_is_the_hermite_segment_in_the_local_parameter) {
  // On [t_i, t_i+1], C(t_i + u h) is the Hermite cubic with end derivatives h D_i, h D_i+1.
  std::mt19937 rng(3);
  const std::size_t n = 6;
  const auto points = random_vecs<2>(rng, n), tangents = random_vecs<2>(rng, n);
  const auto params = random_params(rng, n, 1.0);
  const BSpline<2> c = hermite_spline(points, tangents, params);
  const double tol = 1e-12 * std::fmax(max_abs(points), max_abs(tangents));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = params[i + 1] - params[i];
    const std::array<Vec2, 4> g{points[i], points[i + 1], h * tangents[i], h * tangents[i + 1]};
    for (int k = 0; k <= 16; ++k) {
      const double u = k / 16.0;
      const Side side = k == 16 ? Side::left : Side::right;
      BOOST_TEST(castel::max_abs(c.evaluate(params[i] + u * h, Extrapolation::error, side) -
                                 evaluate_cubic(g, CubicBasis::hermite, u)) <= tol);
    }
  }
}

BOOST_AUTO_TEST_CASE(two_points_on_zero_one_is_the_segment) {
  std::mt19937 rng(4);
  const auto points = random_vecs<3>(rng, 2), tangents = random_vecs<3>(rng, 2);
  const std::vector<double> zero_one{0.0, 1.0};
  const BSpline<3> c = hermite_spline(points, tangents, zero_one);
  const Bezier<3> b = hermite_segment(points[0], points[1], tangents[0], tangents[1]);
  for (std::size_t i = 0; i < 4; ++i)
    BOOST_TEST(castel::max_abs(c.poles()[i] - b.poles()[i]) <= 0.0);
}

BOOST_AUTO_TEST_CASE(parametrization_overload_uses_parametrize) {
  std::mt19937 rng(5);
  const auto points = random_vecs<2>(rng, 5), tangents = random_vecs<2>(rng, 5);
  for (Parametrization p :
       {Parametrization::uniform, Parametrization::chord, Parametrization::centripetal}) {
    BOOST_TEST_CONTEXT(to_string(p)) {
      const auto params = parametrize(points, p);
      const BSpline<2> by_name = hermite_spline(points, tangents, p);
      const BSpline<2> by_values = hermite_spline(points, tangents, params);
      BOOST_TEST(by_name.knots() == by_values.knots(), boost::test_tools::per_element());
      for (std::size_t i = 0; i < by_name.poles().size(); ++i)
        BOOST_TEST(castel::max_abs(by_name.poles()[i] - by_values.poles()[i]) <= 0.0);
      check_interpolation(by_name, points, tangents, params);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_argument) {
  const std::vector<Vec2> three{{{0, 0}}, {{1, 1}}, {{2, 0}}};
  const std::vector<Vec2> two{{{0, 0}}, {{1, 1}}};
  const std::vector<Vec2> one{{{0, 0}}};
  BOOST_CHECK_EXCEPTION(hermite_spline(one, one), Error, mentions("points: at least 2"));
  BOOST_CHECK_EXCEPTION(hermite_spline(three, two), Error, mentions("tangents: 3 are needed"));
  auto bad_point = three;
  bad_point[1][0] = not_a_number;
  BOOST_CHECK_EXCEPTION(hermite_spline(bad_point, three), Error, mentions("points[1][0] is NaN"));
  auto bad_tangent = three;
  bad_tangent[2][1] = std::numeric_limits<double>::infinity();
  BOOST_CHECK_EXCEPTION(hermite_spline(three, bad_tangent), Error,
                        mentions("tangents[2][1] is inf"));
  const std::vector<double> repeated_param{0, 1, 1}, decreasing{0, 2, 1}, too_few{0, 1},
      with_nan{0, not_a_number, 2};
  BOOST_CHECK_EXCEPTION(hermite_spline(three, three, repeated_param), Error,
                        mentions("params must be strictly increasing"));
  BOOST_CHECK_EXCEPTION(hermite_spline(three, three, decreasing), Error,
                        mentions("params[2] = 1 <= params[1] = 2"));
  BOOST_CHECK_EXCEPTION(hermite_spline(three, three, too_few), Error,
                        mentions("params: 3 values are needed"));
  BOOST_CHECK_EXCEPTION(hermite_spline(three, three, with_nan), Error,
                        mentions("params[1] is NaN"));
  const std::vector<Vec2> repeated{{{0, 0}}, {{0, 0}}, {{1, 0}}};
  BOOST_CHECK_EXCEPTION(hermite_spline(repeated, three, Parametrization::chord), Error,
                        mentions("points[1] coincides"));
}

BOOST_AUTO_TEST_SUITE_END()
