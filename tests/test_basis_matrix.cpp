#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "castel/basis_matrix.hpp"
#include "castel/error.hpp"
#include "castel/fraction.hpp"

using namespace castel;

namespace {

constexpr CubicBasis all_bases[] = {CubicBasis::power, CubicBasis::bezier, CubicBasis::hermite,
                                    CubicBasis::bspline, CubicBasis::catmull_rom};

bool message_contains(const Error& e, const std::string& part) {
  return std::string(e.what()).find(part) != std::string::npos;
}

Matrix4 from_integers(const std::array<std::array<int, 4>, 4>& m, int divisor = 1) {
  Matrix4 r;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) r[i][j] = Fraction(m[i][j], divisor);
  return r;
}

// The row vector v times m, exactly.
std::array<Fraction, 4> row_times(const std::array<Fraction, 4>& v, const Matrix4& m) {
  std::array<Fraction, 4> r;
  for (std::size_t j = 0; j < 4; ++j)
    for (std::size_t k = 0; k < 4; ++k) r[j] += v[k] * m[k][j];
  return r;
}

template <int D>
std::array<Vec<D>, 4> random_geometry(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::array<Vec<D>, 4> g{};
  for (auto& p : g)
    for (int j = 0; j < D; ++j) p[static_cast<std::size_t>(j)] = u(rng);
  return g;
}

template <int D>
double max_abs(const std::array<Vec<D>, 4>& g) {
  double m = 0;
  for (const auto& p : g) m = std::fmax(m, castel::max_abs(p));
  return m;
}

template <int D>
double max_difference(const std::array<Vec<D>, 4>& a, const std::array<Vec<D>, 4>& b) {
  double m = 0;
  for (std::size_t i = 0; i < 4; ++i) m = std::fmax(m, castel::max_abs(a[i] - b[i]));
  return m;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fraction)

BOOST_AUTO_TEST_CASE(is_kept_reduced_with_positive_denominator) {
  const Fraction f(6, -4);
  BOOST_TEST(f.numerator() == -3);
  BOOST_TEST(f.denominator() == 2);
  BOOST_TEST(Fraction(0, -7).numerator() == 0);
  BOOST_TEST(Fraction(0, -7).denominator() == 1);
  BOOST_TEST((Fraction(-2, -6) == Fraction(1, 3)));
  BOOST_TEST(Fraction(-3, 2).to_string() == "-3/2");
  BOOST_TEST(Fraction(8, 4).to_string() == "2");
  // INT64_MIN cannot be negated, but INT64_MIN / -2 = 2^62 is representable once reduced.
  const std::int64_t min = std::numeric_limits<std::int64_t>::min();
  BOOST_TEST(Fraction(min, -2).numerator() == (std::int64_t{1} << 62));
}

BOOST_AUTO_TEST_CASE(arithmetic_is_exact) {
  BOOST_TEST((Fraction(1, 3) + Fraction(1, 6) == Fraction(1, 2)));
  BOOST_TEST((Fraction(1, 3) - Fraction(1, 2) == Fraction(-1, 6)));
  BOOST_TEST((Fraction(2, 3) * Fraction(9, 4) == Fraction(3, 2)));
  BOOST_TEST((Fraction(2, 3) / Fraction(-4, 9) == Fraction(-3, 2)));
  BOOST_TEST((-Fraction(5, 7) == Fraction(-5, 7)));
  // 1/10 is not a double, but ten of them add up to exactly 1.
  Fraction sum;
  for (int i = 0; i < 10; ++i) sum += Fraction(1, 10);
  BOOST_TEST((sum == Fraction(1)));
}

BOOST_AUTO_TEST_CASE(to_double_rounds_once) {
  BOOST_TEST(Fraction(1, 3).to_double() == 1.0 / 3.0, boost::test_tools::tolerance(0.0));
  BOOST_TEST(Fraction(-7, 2).to_double() == -3.5, boost::test_tools::tolerance(0.0));
}

BOOST_AUTO_TEST_CASE(comparison_is_exact_near_the_limits) {
  const std::int64_t big = std::numeric_limits<std::int64_t>::max();
  // (n+1)/n < n/(n-1): cross products would overflow, the continued fraction does not.
  BOOST_TEST((Fraction(big, big - 1) < Fraction(big - 1, big - 2)));
  BOOST_TEST((Fraction(-big, big - 1) > Fraction(-(big - 1), big - 2)));
  BOOST_TEST((Fraction(1, 3) < Fraction(1, 2)));
  BOOST_TEST((Fraction(-1, 2) < Fraction(-1, 3)));
  BOOST_TEST((Fraction(2, 4) <= Fraction(1, 2)));
  BOOST_TEST((Fraction(5) > Fraction(9, 2)));
}

BOOST_AUTO_TEST_CASE(overflow_and_zero_division_are_errors) {
  const std::int64_t big = std::numeric_limits<std::int64_t>::max();
  BOOST_CHECK_EXCEPTION(Fraction(big) * Fraction(2), Error,
                        [](const Error& e) { return message_contains(e, "overflow"); });
  BOOST_CHECK_EXCEPTION(Fraction(big) + Fraction(1), Error,
                        [](const Error& e) { return message_contains(e, "overflow"); });
  BOOST_CHECK_EXCEPTION(Fraction(1, big) + Fraction(1, big - 1), Error,
                        [](const Error& e) { return message_contains(e, "overflow"); });
  BOOST_CHECK_EXCEPTION(Fraction(1, 0), Error,
                        [](const Error& e) { return message_contains(e, "denominator is 0"); });
  BOOST_CHECK_EXCEPTION(Fraction(1) / Fraction(0), Error,
                        [](const Error& e) { return message_contains(e, "division by zero"); });
  BOOST_CHECK_EXCEPTION(Fraction(std::numeric_limits<std::int64_t>::min()), Error,
                        [](const Error& e) { return message_contains(e, "outside"); });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(matrices)

BOOST_AUTO_TEST_CASE(hermite_matrix_is_the_inverse_of_the_constraint_matrix) {
  // The lecture: [p_k p_k+1 Dp_k Dp_k+1] = C [a b c d], so [a b c d] = C^-1 [...] = M_H [...].
  const Matrix4 c = hermite_constraint_matrix();
  const Matrix4 m_h = basis_matrix(CubicBasis::hermite);
  BOOST_TEST(
      (m_h == from_integers({{{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}}})));
  BOOST_TEST((inverse(c) == m_h));
  BOOST_TEST((inverse(m_h) == c));
  BOOST_TEST((multiply(c, m_h) == identity()));
  BOOST_TEST((multiply(m_h, c) == identity()));
}

BOOST_AUTO_TEST_CASE(the_constraint_matrix_is_the_value_and_slope_at_both_ends) {
  // Rows of C are [t^3 t^2 t 1] and [3t^2 2t 1 0] at t = 0 and t = 1.
  const Matrix4 c = hermite_constraint_matrix();
  BOOST_TEST((c[0] == std::array<Fraction, 4>{0, 0, 0, 1}));
  BOOST_TEST((c[1] == std::array<Fraction, 4>{1, 1, 1, 1}));
  BOOST_TEST((c[2] == std::array<Fraction, 4>{0, 0, 1, 0}));
  BOOST_TEST((c[3] == std::array<Fraction, 4>{3, 2, 1, 0}));
}

BOOST_AUTO_TEST_CASE(every_basis_matrix_is_invertible_exactly) {
  for (CubicBasis b : all_bases) {
    BOOST_TEST_CONTEXT(to_string(b)) {
      const Matrix4 m = basis_matrix(b);
      BOOST_TEST((multiply(m, inverse(m)) == identity()));
      BOOST_TEST((multiply(inverse(m), m) == identity()));
    }
  }
}

BOOST_AUTO_TEST_CASE(singular_matrix_is_an_error) {
  Matrix4 m = basis_matrix(CubicBasis::bspline);
  m[3] = m[1];  // two equal rows
  m[1] = m[0];
  BOOST_CHECK_EXCEPTION(inverse(m), Error,
                        [](const Error& e) { return message_contains(e, "singular"); });
}

BOOST_AUTO_TEST_CASE(the_matrices_are_the_published_ones) {
  BOOST_TEST((basis_matrix(CubicBasis::power) == identity()));
  BOOST_TEST((basis_matrix(CubicBasis::bezier) ==
              from_integers({{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}})));
  BOOST_TEST((basis_matrix(CubicBasis::bspline) ==
              from_integers({{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}}}, 6)));
  BOOST_TEST((basis_matrix(CubicBasis::catmull_rom) ==
              from_integers({{{-1, 3, -3, 1}, {2, -5, 4, -1}, {-1, 0, 1, 0}, {0, 2, 0, 0}}}, 2)));
}

BOOST_AUTO_TEST_CASE(bezier_bspline_and_catmull_rom_blending_functions_sum_to_one) {
  // sum_j ([t^3 t^2 t 1] M)_j = [t^3 t^2 t 1] (M 1): it is 1 for every t iff the row sums of M
  // are 0, 0, 0, 1. Exactly, then in double at many t.
  const std::array<Fraction, 4> e_constant{0, 0, 0, 1};
  for (CubicBasis b : {CubicBasis::bezier, CubicBasis::bspline, CubicBasis::catmull_rom}) {
    BOOST_TEST_CONTEXT(to_string(b)) {
      const Matrix4 m = basis_matrix(b);
      for (std::size_t i = 0; i < 4; ++i)
        BOOST_TEST((m[i][0] + m[i][1] + m[i][2] + m[i][3] == e_constant[i]));
      for (int k = 0; k <= 100; ++k) {
        const std::array<double, 4> w = cubic_blending(b, k / 100.0);
        BOOST_TEST(std::fabs(w[0] + w[1] + w[2] + w[3] - 1.0) <= 1e-15);
      }
    }
  }
  // Hermite: only the two point weights H0 + H1 make up the partition of unity.
  const Matrix4 m_h = basis_matrix(CubicBasis::hermite);
  for (std::size_t i = 0; i < 4; ++i) BOOST_TEST((m_h[i][0] + m_h[i][1] == e_constant[i]));
}

BOOST_AUTO_TEST_CASE(bezier_and_bspline_blending_functions_are_non_negative) {
  for (CubicBasis b : {CubicBasis::bezier, CubicBasis::bspline})
    for (int k = 0; k <= 100; ++k)
      for (double w : cubic_blending(b, k / 100.0)) BOOST_TEST(w >= -1e-16);
}

BOOST_AUTO_TEST_CASE(catmull_rom_interpolates_its_middle_points) {
  // [0 0 0 1] M_CR picks P_k at t = 0, [1 1 1 1] M_CR picks P_k+1 at t = 1, and the slopes
  // [0 0 1 0] M_CR, [3 2 1 0] M_CR are the central differences (P_k+1 - P_k-1) / 2 ...
  const Matrix4 m = basis_matrix(CubicBasis::catmull_rom);
  using Row = std::array<Fraction, 4>;
  BOOST_TEST((row_times(Row{0, 0, 0, 1}, m) == Row{0, 1, 0, 0}));
  BOOST_TEST((row_times(Row{1, 1, 1, 1}, m) == Row{0, 0, 1, 0}));
  BOOST_TEST((row_times(Row{0, 0, 1, 0}, m) == Row{Fraction(-1, 2), 0, Fraction(1, 2), 0}));
  BOOST_TEST((row_times(Row{3, 2, 1, 0}, m) == Row{0, Fraction(-1, 2), 0, Fraction(1, 2)}));
  // ... that is, M_CR = M_H times the Catmull-Rom-to-Hermite matrix.
  const Matrix4 cr_to_hermite = from_integers(
      {{{0, 2, 0, 0}, {0, 0, 2, 0}, {-1, 0, 1, 0}, {0, -1, 0, 1}}}, 2);
  BOOST_TEST((multiply(basis_matrix(CubicBasis::hermite), cr_to_hermite) == m));
  BOOST_TEST((conversion_matrix(CubicBasis::catmull_rom, CubicBasis::hermite) == cr_to_hermite));
}

BOOST_AUTO_TEST_CASE(uniform_bspline_span_starts_at_the_average_of_its_poles) {
  // At t = 0 the span is at (P0 + 4 P1 + P2) / 6, at t = 1 at (P1 + 4 P2 + P3) / 6.
  const Matrix4 m = basis_matrix(CubicBasis::bspline);
  using Row = std::array<Fraction, 4>;
  const Fraction sixth(1, 6), two_thirds(2, 3);
  BOOST_TEST((row_times(Row{0, 0, 0, 1}, m) == Row{sixth, two_thirds, sixth, 0}));
  BOOST_TEST((row_times(Row{1, 1, 1, 1}, m) == Row{0, sixth, two_thirds, sixth}));
}

BOOST_AUTO_TEST_CASE(known_conversions_to_bezier) {
  // Hermite to Bézier (the lecture): P1 = P0 + P'(0)/3, P2 = P3 - P'(1)/3.
  BOOST_TEST((conversion_matrix(CubicBasis::hermite, CubicBasis::bezier) ==
              from_integers({{{3, 0, 0, 0}, {3, 0, 1, 0}, {0, 3, 0, -1}, {0, 3, 0, 0}}}, 3)));
  // Uniform B-spline to Bézier (Boehm): thirds of the legs, then midpoints.
  BOOST_TEST((conversion_matrix(CubicBasis::bspline, CubicBasis::bezier) ==
              from_integers({{{1, 4, 1, 0}, {0, 4, 2, 0}, {0, 2, 4, 0}, {0, 1, 4, 1}}}, 6)));
  // Catmull-Rom to Bézier: P_k +- (P_k+1 - P_k-1)/6.
  BOOST_TEST((conversion_matrix(CubicBasis::catmull_rom, CubicBasis::bezier) ==
              from_integers({{{0, 6, 0, 0}, {-1, 6, 1, 0}, {0, 1, 6, -1}, {0, 0, 6, 0}}}, 6)));
  // Power coefficients of a Bézier cubic are M_B G.
  BOOST_TEST((conversion_matrix(CubicBasis::bezier, CubicBasis::power) ==
              basis_matrix(CubicBasis::bezier)));
}

BOOST_AUTO_TEST_CASE(conversion_matrices_compose_exactly) {
  for (CubicBasis a : all_bases)
    for (CubicBasis b : all_bases)
      for (CubicBasis c : all_bases) {
        BOOST_TEST_CONTEXT(to_string(a) << " -> " << to_string(b) << " -> " << to_string(c)) {
          BOOST_TEST((multiply(conversion_matrix(b, c), conversion_matrix(a, b)) ==
                      conversion_matrix(a, c)));
        }
      }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(conversion)

BOOST_AUTO_TEST_CASE(hermite_to_bezier_in_double) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 100; ++trial) {
    const auto g = random_geometry<3>(rng);  // P(0), P(1), P'(0), P'(1)
    const auto bez = convert_cubic(g, CubicBasis::hermite, CubicBasis::bezier);
    const double tol = 1e-15 * max_abs(g);
    BOOST_TEST(castel::max_abs(bez[0] - g[0]) <= tol);
    BOOST_TEST(castel::max_abs(bez[1] - (g[0] + g[2] / 3.0)) <= tol);
    BOOST_TEST(castel::max_abs(bez[2] - (g[1] - g[3] / 3.0)) <= tol);
    BOOST_TEST(castel::max_abs(bez[3] - g[1]) <= tol);
  }
}

BOOST_AUTO_TEST_CASE(every_pair_round_trips) {
  std::mt19937 rng(7);
  for (CubicBasis a : all_bases)
    for (CubicBasis b : all_bases) {
      BOOST_TEST_CONTEXT(to_string(a) << " -> " << to_string(b) << " -> " << to_string(a)) {
        double worst = 0;
        for (int trial = 0; trial < 200; ++trial) {
          const auto g = random_geometry<3>(rng);
          const auto back = convert_cubic(convert_cubic(g, a, b), b, a);
          worst = std::fmax(worst, max_difference(back, g) / max_abs(g));
        }
        BOOST_TEST(worst <= 1e-14);
      }
    }
}

BOOST_AUTO_TEST_CASE(evaluation_agrees_across_bases) {
  std::mt19937 rng(11);
  for (CubicBasis a : all_bases)
    for (CubicBasis b : all_bases) {
      BOOST_TEST_CONTEXT(to_string(a) << " vs " << to_string(b)) {
        double worst = 0;
        for (int trial = 0; trial < 50; ++trial) {
          const auto ga = random_geometry<2>(rng);
          const auto gb = convert_cubic(ga, a, b);
          const double scale = std::fmax(max_abs(ga), max_abs(gb));
          for (int k = 0; k <= 64; ++k) {
            const double t = k / 64.0;
            const Vec2 pa = evaluate_cubic(ga, a, t), pb = evaluate_cubic(gb, b, t);
            worst = std::fmax(worst, castel::max_abs(pa - pb) / scale);
          }
        }
        BOOST_TEST(worst <= 1e-14);
      }
    }
}

BOOST_AUTO_TEST_CASE(to_bezier_is_the_same_curve) {
  std::mt19937 rng(3);
  for (CubicBasis b : all_bases) {
    BOOST_TEST_CONTEXT(to_string(b)) {
      const auto g = random_geometry<3>(rng);
      const Bezier<3> bez = to_bezier(g, b);
      BOOST_TEST(bez.degree() == 3);
      BOOST_TEST(!bez.is_rational());
      const double tol = 1e-14 * max_abs(g);
      for (int k = 0; k <= 32; ++k) {
        const double t = k / 32.0;
        BOOST_TEST(castel::max_abs(bez.evaluate(t) - evaluate_cubic(g, b, t)) <= tol);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(evaluation_honours_the_extrapolation_policy) {
  std::mt19937 rng(5);
  const auto g = random_geometry<2>(rng);
  BOOST_CHECK_EXCEPTION(evaluate_cubic(g, CubicBasis::hermite, 1.5), Error,
                        [](const Error& e) { return message_contains(e, "outside the domain"); });
  // extend continues the cubic: compare with its power form a t^3 + b t^2 + c t + d.
  const auto p = convert_cubic(g, CubicBasis::hermite, CubicBasis::power);
  const double t = 1.5;
  const Vec2 expected = ((p[0] * t + p[1]) * t + p[2]) * t + p[3];
  BOOST_TEST(castel::max_abs(evaluate_cubic(g, CubicBasis::hermite, t, Extrapolation::extend) -
                             expected) <= 1e-13 * max_abs(p));
  BOOST_TEST(castel::max_abs(evaluate_cubic(g, CubicBasis::hermite, t, Extrapolation::clamp) -
                             g[1]) <= 1e-14 * max_abs(g));
}

BOOST_AUTO_TEST_CASE(non_finite_geometry_is_an_error) {
  std::array<Vec2, 4> g{};
  g[2][1] = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_EXCEPTION(
      convert_cubic(g, CubicBasis::bezier, CubicBasis::power), Error,
      [](const Error& e) { return message_contains(e, "geometry[2][1] is NaN"); });
  BOOST_CHECK_EXCEPTION(evaluate_cubic(g, CubicBasis::bezier, 0.5), Error,
                        [](const Error& e) { return message_contains(e, "geometry[2][1]"); });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(names_round_trip) {
  for (CubicBasis b : all_bases) BOOST_TEST((parse_cubic_basis(to_string(b)) == b));
  BOOST_TEST(std::string(to_string(CubicBasis::catmull_rom)) == "catmull_rom");
  BOOST_CHECK_EXCEPTION(parse_cubic_basis("cardinal"), Error,
                        [](const Error& e) { return message_contains(e, "'cardinal'"); });
}
