#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <random>
#include <vector>

#include "castel/approximation.hpp"
#include "castel/bezier.hpp"
#include "castel/collocation.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/function_approximation.hpp"
#include "castel/interpolation.hpp"
#include "castel/least_squares.hpp"
#include "support.hpp"

using namespace castel;

using castel::test::error_message;

namespace {

template <int D>
std::vector<Vec<D>> random_walk(std::mt19937& rng, std::size_t count) {
  std::uniform_real_distribution<double> step(0.2, 3.0), unit(-1.0, 1.0);
  std::vector<Vec<D>> q(count);
  for (std::size_t i = 1; i < count; ++i) {
    Vec<D> d;
    for (int k = 0; k < D; ++k) d[k] = unit(rng);
    q[i] = q[i - 1] + step(rng) * d / std::fmax(norm(d), 1e-3);
  }
  return q;
}

template <int D>
double cloud_size(const std::vector<Vec<D>>& q) {
  double s = 0;
  for (const auto& p : q) s = std::fmax(s, max_abs(p));
  return std::fmax(s, 1.0);
}

// The lecture's helix (lecture 14, "Почему именно параметрическое представление кривых?"):
// x = r cos t, y = r sin t, z = b t with r = 10, b = 2, t in [0, 4 pi].
Vec3 helix(double t) { return {{10 * std::cos(t), 10 * std::sin(t), 2 * t}}; }

// The lecture's tennis-ball seam, x = l [a cos s - b cos 3s], y = m [a sin s + b sin 3s],
// z = c sin 2t, s = t + pi/4, l = 1 + d sin 2t, m = 1 - d sin 2t. As printed, y has
// "- b sin 3s", a curve whose distance to the origin varies from 1.01 to 1.76 for the values
// below: not on a ball. With "+ b sin 3s", the projection is the 4-fold hypotrochoid
// a e^{is} - b e^{-3is} and the curve lies exactly on the sphere of radius a + b when
// c = 2 sqrt(ab) and d = 0 (mathcurve.com, "Seam line of a tennis ball": b = a/3 "corresponds
// more or less to the actual curve on a real tennis ball"). So a = 1, b = 1/3, c = 2/sqrt(3),
// d = 0: a ball of radius 4/3, closed over t in [0, 2 pi].
Vec3 tennis_seam(double t) {
  const double a = 1, b = 1.0 / 3, c = 2 / std::sqrt(3.0), d = 0;
  const double s = t + std::numbers::pi / 4;
  const double l = 1 + d * std::sin(2 * t), m = 1 - d * std::sin(2 * t);
  return {{l * (a * std::cos(s) - b * std::cos(3 * s)), m * (a * std::sin(s) + b * std::sin(3 * s)),
           c * std::sin(2 * t)}};
}

// The same formula exactly as the lecture prints it ("- b sin 3s") and with its lambda, mu
// at work (d = 0.1): not a ball's seam, but the curve the lecture writes down, closed over
// [0, 2 pi] too.
Vec3 tennis_seam_as_printed(double t) {
  const double a = 1, b = 1.0 / 3, c = 2 / std::sqrt(3.0), d = 0.1;
  const double s = t + std::numbers::pi / 4;
  const double l = 1 + d * std::sin(2 * t), m = 1 - d * std::sin(2 * t);
  return {{l * (a * std::cos(s) - b * std::cos(3 * s)), m * (a * std::sin(s) - b * std::sin(3 * s)),
           c * std::sin(2 * t)}};
}

// interpolate's stated accuracy of each e_i (interpolation.hpp): (3p + 1) eps sqrt(D)
// max |P_j|, here with the largest coordinate over all the poles.
template <int D>
double interpolation_error_accuracy(const BSpline<D>& c) {
  double largest = 0;
  for (const auto& pole : c.poles())
    for (double v : pole.c) largest = std::max(largest, std::fabs(v));
  return (3 * c.degree() + 1) * std::numeric_limits<double>::epsilon() * std::sqrt(double{D}) * largest;
}

}  // namespace

BOOST_AUTO_TEST_CASE(banded_solver_matches_a_known_solution) {
  // A tridiagonal system with a zero first pivot (pivoting is needed) and x = (1, 2, 3, 4).
  BandedMatrix a(4, 1, 1);
  const double m[4][4] = {{0, 2, 0, 0}, {1, 1, 1, 0}, {0, 3, 1, 2}, {0, 0, 1, 5}};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      if (i <= j + 1 && j <= i + 1) a.at(i, j) = m[i][j];
  std::vector<std::vector<double>> b{{4}, {6}, {17}, {23}};
  const auto x = solve_banded(a, b);
  for (std::size_t i = 0; i < 4; ++i) BOOST_TEST(x[i][0] == static_cast<double>(i + 1), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(error_message([&] { a.at(0, 2) = 1; }) == "BandedMatrix: entry (0, 2) is outside the band");
  BandedMatrix singular(2, 1, 1);
  singular.at(0, 0) = singular.at(0, 1) = singular.at(1, 0) = singular.at(1, 1) = 1;
  BOOST_TEST(error_message([&] { solve_banded(singular, {{1}, {2}}); }) ==
             "solve_banded: the system is singular to working precision (column 1)");
}

// The NURBS Book, Ex. 9.1: Q = (0,0), (3,4), (-1,4), (-4,0), (-4,-3), chord length, p = 3:
// t = 0, 5/17, 9/17, 14/17, 1 and U = {0,0,0,0, 28/51, 1,1,1,1}; castel's parameters are not
// normalised, so they are 17 times those.
// The flat right-hand side (row by row, 2 columns here) gives solve_banded's X bit for bit,
// over a random band with pivoting.
BOOST_AUTO_TEST_CASE(banded_solve_in_place_is_solve_banded) {
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t n = 30, lower = 2, upper = 3, m = 2;
  BandedMatrix a(n, lower, upper);
  std::vector<std::vector<double>> b(n, std::vector<double>(m));
  std::vector<double> flat;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i > lower ? i - lower : 0; j <= std::min(n - 1, i + upper); ++j) a.at(i, j) = u(rng);
    for (std::size_t c = 0; c < m; ++c) flat.push_back(b[i][c] = u(rng));
  }
  const auto x = solve_banded(a, b);
  BandedMatrix factored = a;
  solve_banded_in_place(factored, flat, m);
  double residual = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < m; ++c) {
      BOOST_TEST(flat[i * m + c] == x[i][c]);
      double s = -b[i][c];
      for (std::size_t j = i > lower ? i - lower : 0; j <= std::min(n - 1, i + upper); ++j)
        s += a.at(i, j) * x[j][c];
      residual = std::max(residual, std::fabs(s));
    }
  BOOST_TEST(residual <= 1e-13);
  BOOST_TEST(error_message([&] { solve_banded_in_place(factored, flat, 3); }) ==
             "solve_banded: right-hand side has 60 values, 30 x 3 are needed");
}

// The workspace's single orders equal its every-order rows (which basis_function_derivatives
// returns) bit for bit, up to past the degree, one workspace reused across calls; on a
// Bézier knot vector they are the Bernstein polynomials and their derivatives
// p (B_{r-1,p-1} - B_{r,p-1}), and the orders k >= 1 sum to 0 (partition of unity).
BOOST_AUTO_TEST_CASE(basis_function_workspace_is_a2_3) {
  for (int p = 1; p <= 9; ++p) {
    std::vector<double> bezier_knots(static_cast<std::size_t>(p) + 1, 0.0);
    bezier_knots.insert(bezier_knots.end(), static_cast<std::size_t>(p) + 1, 1.0);
    BasisFunctionDerivatives basis(p, 2);
    const auto W = static_cast<std::size_t>(p) + 1;
    std::vector<double> orders(3 * W);
    for (double t : {0.0, 0.125, 0.3, 0.5, 0.77, 1.0}) {
      basis.all(p, t, 2, bezier_knots, orders);
      const auto b = castel::bernstein_basis(p, t), lower = castel::bernstein_basis(p - 1, t);
      double second_sum = 0;
      for (std::size_t r = 0; r < W; ++r) {
        BOOST_TEST(std::abs(orders[r] - b[r]) <= 1e-15, "p = " << p << " t = " << t << " r = " << r);
        const double left = r == 0 ? 0.0 : lower[r - 1], right = r == W - 1 ? 0.0 : lower[r];
        BOOST_TEST(std::abs(orders[W + r] - p * (left - right)) <= 1e-13 * p, "p = " << p << " t = " << t);
        second_sum += orders[2 * W + r];
      }
      BOOST_TEST(std::abs(second_sum) <= 1e-12 * p * p, "p = " << p << " t = " << t);
    }
  }
  std::mt19937 rng(606);
  std::uniform_real_distribution<double> u(0, 1);
  for (int p = 1; p <= 7; ++p) {
    std::vector<double> knots(static_cast<std::size_t>(p) + 1, 0.0);
    for (int i = 1; i <= 6; ++i) knots.push_back(i * 0.5 + 0.3 * u(rng));
    knots.insert(knots.end(), static_cast<std::size_t>(p) + 1, 4.0);
    const BSpline<2> shape(p, knots, std::vector<Vec2>(knots.size() - static_cast<std::size_t>(p) - 1));
    BasisFunctionDerivatives basis(p, p + 1);
    CollocationRows rows(p, p + 1);
    std::vector<double> out(static_cast<std::size_t>(p) + 1);
    for (int trial = 0; trial < 20; ++trial) {
      const double t = 4.0 * u(rng);
      const int span = shape.find_span(t);
      const auto expected = basis_function_derivatives(span, t, p, p + 1, knots);
      for (int k = 0; k <= p + 1; ++k) {
        basis.evaluate(span, t, k, knots, out);
        for (std::size_t r = 0; r < out.size(); ++r) BOOST_TEST(out[r] == expected[static_cast<std::size_t>(k)][r]);
        rows.add(shape, t, k);
        const auto row = collocation_row(shape, t, k);
        BOOST_TEST(rows.first(rows.size() - 1) == row.first);
        const auto flat = rows.values(rows.size() - 1);
        BOOST_TEST(std::vector<double>(flat.begin(), flat.end()) == row.values, boost::test_tools::per_element());
      }
    }
  }
  BasisFunctionDerivatives cubic(3, 1);
  std::vector<double> four(4), three(3);
  const std::vector<double> knots{0, 0, 0, 0, 1, 1, 1, 1};
  BOOST_TEST(error_message([&] { cubic.evaluate(3, 0.5, 2, knots, four); }) ==
             "BasisFunctionDerivatives: derivative 2 outside 0 .. 1 or 4 values for degree 3");
  BOOST_TEST(error_message([&] { cubic.evaluate(3, 0.5, 0, knots, three); }) ==
             "BasisFunctionDerivatives: derivative 0 outside 0 .. 1 or 3 values for degree 3");
  CollocationRows quadratic(2);
  BOOST_TEST(error_message([&] { quadratic.add(BSpline<2>(3, knots, std::vector<Vec2>(4)), 0.5); }) ==
             "CollocationRows: a degree 3 shape for rows of degree 2");
}

BOOST_AUTO_TEST_CASE(banded_least_squares_matches_known_solutions) {
  // The line x0 + x1 t through (0, 1), (1, 2), (2, 4): normal equations [3 3; 3 5] x = [7; 10],
  // x = (5/6, 3/2). Rows given out of order: the result does not depend on it.
  BandedLeastSquares line(2, 2, 1);
  line.add_row(0, {1, 2}, {4});
  line.add_row(0, {1, 0}, {1});
  line.add_row(0, {1, 1}, {2});
  const auto x = line.solve();
  BOOST_TEST(x[0][0] == 5.0 / 6, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(x[1][0] == 1.5, boost::test_tools::tolerance(1e-15));
  // Columns (1, 1, 1) and (1, 1 + d, 1 - d), d = 2^-30: cond ~ 1e9. Normal equations would
  // round 3 + 2 d^2 to 3 and call the system singular; Givens QR loses only cond * eps.
  const double d = std::ldexp(1.0, -30);
  BandedLeastSquares tight(2, 2, 1);
  tight.add_row(0, {1, 1}, {2});
  tight.add_row(0, {1, 1 + d}, {2 + d});
  tight.add_row(0, {1, 1 - d}, {2 - d});
  const auto y = tight.solve();
  BOOST_TEST(std::fabs(y[0][0] - 1) <= 1e-6);
  BOOST_TEST(std::fabs(y[1][0] - 1) <= 1e-6);
  // A band of width 3 over 5 columns, 40 rows, against the dense normal equations.
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BandedLeastSquares band(5, 3, 2);
  std::vector<std::vector<double>> ata(5, std::vector<double>(5, 0.0)), atb(5, std::vector<double>(2, 0.0));
  for (int r = 0; r < 40; ++r) {
    const std::size_t first = static_cast<std::size_t>(r) * 3 / 40;
    const std::vector<double> v{u(rng), u(rng), u(rng)}, b{u(rng), u(rng)};
    band.add_row(first, v, b);
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) ata[first + i][first + j] += v[i] * v[j];
      for (std::size_t c = 0; c < 2; ++c) atb[first + i][c] += v[i] * b[c];
    }
  }
  const auto z = band.solve();
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t c = 0; c < 2; ++c) {
      double residual = -atb[i][c];
      for (std::size_t j = 0; j < 5; ++j) residual += ata[i][j] * z[j][c];
      BOOST_TEST(std::fabs(residual) <= 1e-13);  // A^T (A z - b) = 0
    }
  BandedLeastSquares dependent(2, 2, 1);
  dependent.add_row(0, {1, 1}, {1});
  dependent.add_row(0, {2, 2}, {1});
  BOOST_TEST(error_message([&] { dependent.solve(); }) ==
             "BandedLeastSquares: the columns are dependent to working precision (column 1)");
  BOOST_TEST(error_message([&] { dependent.add_row(1, {1, 1}, {1}); }) ==
             "BandedLeastSquares: row with columns 1 .. 3 (exclusive) is outside the 2 columns or wider than 2");
}

BOOST_AUTO_TEST_CASE(collocation_rows_are_the_basis_functions) {
  const BSpline<2> shape(3, {0, 0, 0, 0, 1, 2, 3, 3, 3, 3}, std::vector<Vec2>(6));
  const CollocationRow row = collocation_row(shape, 1.5);
  BOOST_TEST(row.first == 1u);  // span [1, 2): N_1 .. N_4
  double sum = 0;
  for (double v : row.values) sum += v;
  BOOST_TEST(sum == 1.0, boost::test_tools::tolerance(1e-15));
  // At a knot from the left: the span [0, 1], so N_0 .. N_3, and N_0(1) = 0.
  const CollocationRow left = collocation_row(shape, 1.0, 0, Side::left);
  BOOST_TEST(left.first == 0u);
  BOOST_TEST(left.values[0] == 0.0);
  // Derivative rows sum to 0 (the derivative of the partition of unity).
  const CollocationRow slope = collocation_row(shape, 2.25, 1);
  BOOST_TEST(slope.values[0] + slope.values[1] + slope.values[2] + slope.values[3] == 0.0,
             boost::test_tools::tolerance(1e-14));
  // Rows at 0 (only N_0), 1.5, 2.25 (slope), 2.5, 2.9, 3 (only N_5): the nonzero entries
  // reach 3 columns right of the diagonal (row 1) and 2 left (row 4, column 2).
  const CollocationRow at0 = collocation_row(shape, 0.0), at3 = collocation_row(shape, 3.0);
  const BandedMatrix m = collocation_matrix(
      {at0, row, slope, collocation_row(shape, 2.5), collocation_row(shape, 2.9), at3}, 6);
  BOOST_TEST(m.lower() == 2u);
  BOOST_TEST(m.upper() == 3u);
  BOOST_TEST(m.at(0, 0) == 1.0);
  BOOST_TEST(m.at(1, 1) == row.values[0]);
  BOOST_TEST(m.at(5, 5) == 1.0);
  BOOST_TEST(error_message([&] { collocation_matrix({row}, 6); }) == "collocation_matrix: 1 rows for 6 unknowns");
  CollocationRows flat(3, 1);
  for (double t : {0.0, 1.5}) flat.add(shape, t);
  flat.add(shape, 2.25, 1);
  for (double t : {2.5, 2.9, 3.0}) flat.add(shape, t);
  const BandedMatrix same = collocation_matrix(flat, 6);
  BOOST_TEST(same.lower() == m.lower());
  BOOST_TEST(same.upper() == m.upper());
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i > m.lower() ? i - m.lower() : 0; j <= std::min<std::size_t>(5, i + m.upper()); ++j)
      BOOST_TEST(same.at(i, j) == m.at(i, j));
}

BOOST_AUTO_TEST_CASE(nurbs_book_example_9_1) {
  const std::vector<Vec2> q{{{0, 0}}, {{3, 4}}, {{-1, 4}}, {{-4, 0}}, {{-4, -3}}};
  const auto fit = interpolate(q);
  const std::vector<double> t{0, 5, 9, 14, 17};
  BOOST_TEST(fit.params == t, boost::test_tools::per_element());
  const std::vector<double> u{0, 0, 0, 0, 28.0 / 3, 17, 17, 17, 17};
  BOOST_TEST(fit.curve.knots() == u, boost::test_tools::tolerance(1e-15) << boost::test_tools::per_element());
  BOOST_TEST(fit.curve.pole_count() == 5);
  for (std::size_t i = 0; i < q.size(); ++i) BOOST_TEST(distance(fit.curve.evaluate(t[i]), q[i]) <= 1e-14);
}

BOOST_AUTO_TEST_CASE(interpolation_passes_through_the_points) {
  std::mt19937 rng(20240611);
  for (int p = 1; p <= 5; ++p)
    for (auto par : {Parametrization::uniform, Parametrization::chord, Parametrization::centripetal})
      for (std::size_t count : {static_cast<std::size_t>(p) + 1, std::size_t{7}, std::size_t{40}}) {
        const auto q3 = random_walk<3>(rng, count);
        const auto q2 = random_walk<2>(rng, count);
        InterpolationOptions<3> o3;
        o3.degree = p;
        o3.parametrization = par;
        InterpolationOptions<2> o2;
        o2.degree = p;
        o2.parametrization = par;
        const auto f3 = interpolate(q3, o3);
        const auto f2 = interpolate(q2, o2);
        BOOST_TEST(f3.curve.degree() == p);
        BOOST_TEST(f3.curve.pole_count() == static_cast<int>(count));
        BOOST_TEST(f3.params == parametrize(q3, par), boost::test_tools::per_element());
        double worst3 = 0, worst2 = 0;
        for (std::size_t i = 0; i < count; ++i) {
          worst3 = std::max(worst3, distance(f3.curve.evaluate(f3.params[i]), q3[i]));
          worst2 = std::max(worst2, distance(f2.curve.evaluate(f2.params[i]), q2[i]));
        }
        BOOST_TEST(worst3 <= 1e-12 * cloud_size(q3));
        BOOST_TEST(worst2 <= 1e-12 * cloud_size(q2));
        // Measured by plain evaluation: within the stated accuracy of the nearly exact one.
        BOOST_TEST(std::fabs(f3.error.max - worst3) <= interpolation_error_accuracy(f3.curve));
        BOOST_TEST(std::fabs(f2.error.max - worst2) <= interpolation_error_accuracy(f2.curve));
      }
}

BOOST_AUTO_TEST_CASE(interpolation_with_given_params_and_end_tangents) {
  std::mt19937 rng(77);
  const auto q = random_walk<3>(rng, 9);
  const Vec3 d0{{1, -2, 0.5}}, d1{{-3, 0.25, 2}};
  for (int p = 2; p <= 5; ++p)
    for (int ends = 1; ends <= 3; ++ends) {
      InterpolationOptions<3> o;
      o.degree = p;
      o.params = {0, 0.5, 1, 2, 2.5, 4, 4.25, 5, 7};
      if (ends & 1) o.start_tangent = d0;
      if (ends & 2) o.end_tangent = d1;
      const auto f = interpolate(q, o);
      BOOST_TEST(f.params == o.params, boost::test_tools::per_element());
      BOOST_TEST(f.curve.domain().first == 0.0);
      BOOST_TEST(f.curve.domain().last == 7.0);
      BOOST_TEST(f.curve.pole_count() == 9 + (ends == 3 ? 2 : 1));
      for (std::size_t i = 0; i < q.size(); ++i)
        BOOST_TEST(distance(f.curve.evaluate(o.params[i]), q[i]) <= 1e-12 * cloud_size(q));
      if (ends & 1) BOOST_TEST(distance(f.curve.derivatives(0.0, 1)[1], d0) <= 1e-12 * norm(d0));
      if (ends & 2) BOOST_TEST(distance(f.curve.derivatives(7.0, 1)[1], d1) <= 1e-12 * norm(d1));
    }
  // Two points and both tangents: the cubic Hermite segment, exactly.
  InterpolationOptions<2> o;
  o.start_tangent = Vec2{{3, 0}};
  o.end_tangent = Vec2{{0, 3}};
  o.parametrization = Parametrization::uniform;
  const auto h = interpolate<2>({{{0, 0}}, {{1, 1}}}, o);
  BOOST_TEST(h.curve.pole_count() == 4);
  BOOST_TEST(distance(h.curve.poles()[1], Vec2{{1, 0}}) <= 1e-15);
  BOOST_TEST(distance(h.curve.poles()[2], Vec2{{1, 0}}) <= 1e-15);
}

BOOST_AUTO_TEST_CASE(interpolation_names_bad_input) {
  const std::vector<Vec2> three{{{0, 0}}, {{1, 1}}, {{2, 0}}};
  BOOST_TEST(error_message([&] { interpolate(three); }) == "points: degree 3 needs at least 4, got 3");
  InterpolationOptions<2> o;
  o.degree = 5;
  o.start_tangent = Vec2{{1, 0}};
  o.end_tangent = Vec2{{1, 0}};
  BOOST_TEST(error_message([&] { interpolate(three, o); }) == "points: degree 5 needs at least 4, got 3");
  InterpolationOptions<2> uneven;
  uneven.params = {0, 1e-300, 2e-300, 1, 2};
  const std::vector<Vec2> five{{{0, 0}}, {{1, 1}}, {{2, 0}}, {{3, 1}}, {{4, 0}}};
  BOOST_TEST(error_message([&] { interpolate(five, uneven); }).rfind(
                 "params: their spacing is too uneven, the interpolation system is singular", 0) == 0u);
  BOOST_TEST(error_message([&] { interpolate<2>({{{0, 0}}, {{1, 1}}, {{1, 1}}, {{2, 0}}}); }) ==
             "points[2] coincides with points[1]: chord parametrization needs distinct consecutive points");
  BOOST_TEST(error_message([&] {
               InterpolationOptions<2> c;
               c.parametrization = Parametrization::centripetal;
               interpolate<2>({{{0, 0}}, {{0, 0}}, {{1, 1}}, {{2, 0}}}, c);
             }) == "points[1] coincides with points[0]: centripetal parametrization needs distinct consecutive points");
  InterpolationOptions<2> lin;
  lin.degree = 1;
  lin.end_tangent = Vec2{{1, 0}};
  BOOST_TEST(error_message([&] { interpolate(three, lin); }) ==
             "end_tangent: degree 1 interpolation cannot prescribe end tangents (degree >= 2 is needed)");
  InterpolationOptions<2> bad;
  bad.degree = 2;
  bad.params = {0, 1, 1};
  BOOST_TEST(error_message([&] { interpolate(three, bad); }) ==
             "params must be strictly increasing: params[2] = 1 <= params[1] = 1");
  bad.params = {0, 1};
  BOOST_TEST(error_message([&] { interpolate(three, bad); }) == "params: 3 values are needed, one per point, got 2");
  InterpolationOptions<2> nan_tangent;
  nan_tangent.degree = 2;
  nan_tangent.start_tangent = Vec2{{0, std::nan("")}};
  BOOST_TEST(error_message([&] { interpolate(three, nan_tangent); }) == "start_tangent[1] is NaN");
  InterpolationOptions<2> zero;
  zero.degree = 0;
  BOOST_TEST(error_message([&] { interpolate(three, zero); }) == "degree = 0 must be >= 1");
}

BOOST_AUTO_TEST_CASE(approximation_reproduces_polynomials) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> gap(0.05, 1.0);
  for (int degree = 1; degree <= 3; ++degree)
    for (int p = degree; p <= 4; ++p) {
      const Bezier<3> poly = castel::test::random_scaled_bezier<3>(rng, degree, false);
      // Non-uniform parameters in [0, 1]: the polynomial's own parameter.
      std::vector<double> t{0};
      for (int i = 1; i < 60; ++i) t.push_back(t.back() + gap(rng));
      for (double& v : t) v /= t.back();
      std::vector<Vec3> q;
      for (double v : t) q.push_back(poly.evaluate(v));
      ApproximationOptions<3> o;
      o.degree = p;
      o.params = t;
      for (int poles : {p + 1, p + 4, 17}) {
        const auto f = approximate(q, poles, o);
        BOOST_TEST(f.curve.pole_count() == poles);
        const double size = cloud_size(q);
        BOOST_TEST(f.error.max <= 1e-12 * size);
        for (int k = 0; k <= 100; ++k)
          BOOST_TEST(distance(f.curve.evaluate(k / 100.0), poly.evaluate(k / 100.0)) <= 1e-12 * size);
      }
    }
}

BOOST_AUTO_TEST_CASE(approximation_with_as_many_poles_as_points_interpolates) {
  std::mt19937 rng(9);
  const auto q = random_walk<2>(rng, 12);
  for (int p = 1; p <= 4; ++p) {
    ApproximationOptions<2> a;
    a.degree = p;
    a.parametrization = Parametrization::centripetal;
    InterpolationOptions<2> i;
    i.degree = p;
    i.parametrization = Parametrization::centripetal;
    const auto fa = approximate(q, 12, a);
    const auto fi = interpolate(q, i);
    BOOST_TEST(fa.curve.knots() == fi.curve.knots(), boost::test_tools::per_element());
    for (std::size_t k = 0; k < q.size(); ++k) BOOST_TEST((fa.curve.poles()[k] == fi.curve.poles()[k]));
    BOOST_TEST(fa.error.max <= 1e-12 * cloud_size(q));
  }
  const std::vector<Vec2> five(q.begin(), q.begin() + 5);
  BOOST_TEST(error_message([&] { approximate(five, 6); }) == "pole_count = 6 must be <= the number of points, 5");
  BOOST_TEST(error_message([&] { approximate(five, 3); }) == "pole_count = 3 must be >= degree + 1 = 4");
  BOOST_TEST(error_message([&] { approximate(std::vector<Vec2>(five.begin(), five.begin() + 3), 3); }) ==
             "points: degree 3 needs at least 4, got 3");
}

// The lecture's definition (lecture 14): E = sum e_i, e_i = |F(x_i) - f(x_i)|, recomputed here.
BOOST_AUTO_TEST_CASE(fit_error_is_the_lectures_definition) {
  std::mt19937 rng(1234);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<Vec2> q;
  for (int i = 0; i <= 40; ++i) {
    const double x = i / 8.0;
    q.push_back({{x + noise(rng), std::sin(x) + noise(rng)}});
  }
  const auto f = approximate(q, 7);
  double total = 0, worst = -1;
  std::size_t where = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec2 c = f.curve.evaluate(f.params[i]);
    const double e = std::hypot(c[0] - q[i][0], c[1] - q[i][1]);
    total += e;
    if (e > worst) worst = e, where = i;
  }
  BOOST_TEST(f.error.total == total, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(f.error.max == worst, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(f.error.max_index == where);
  BOOST_TEST(f.error.max > 0.01);  // noisy points: not interpolated
  BOOST_TEST(f.error.total > f.error.max);
  const auto again = fit_error(f.curve, q, f.params);
  BOOST_TEST(again.total == f.error.total);
  auto shifted = f.params;
  shifted.back() += 1;
  BOOST_TEST(error_message([&] { fit_error(f.curve, q, shifted); }) ==
             "params[40] = " + fmt_number(shifted.back()) + " is outside the curve's domain [0, " +
                 fmt_number(f.params.back()) + "]");
}

BOOST_AUTO_TEST_CASE(approximation_to_tolerance_meets_it_with_fewer_poles_when_looser) {
  std::vector<Vec2> q;
  for (int i = 0; i <= 400; ++i) {
    const double x = i / 40.0;
    q.push_back({{x, std::sin(x) * std::exp(-0.1 * x) + 0.3 * std::cos(3 * x)}});
  }
  int previous = 0;
  for (double tol : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1}) {
    const auto f = approximate_to_tolerance(q, tol);
    double worst = 0;
    for (std::size_t i = 0; i < q.size(); ++i)
      worst = std::max(worst, distance(f.curve.evaluate(f.params[i]), q[i]));
    BOOST_TEST_MESSAGE("tolerance " << tol << ": " << f.curve.pole_count() << " poles, max e_i " << worst);
    BOOST_TEST(worst <= tol);
    BOOST_TEST(f.error.max == worst);
    BOOST_TEST(f.curve.pole_count() < static_cast<int>(q.size()));
    if (previous) BOOST_TEST(f.curve.pole_count() < previous);
    previous = f.curve.pole_count();
  }
  BOOST_TEST(error_message([&] { approximate_to_tolerance(q, -1.0); }) == "tolerance = -1 must be > 0");
  BOOST_TEST(error_message([&] { approximate_to_tolerance(q, std::nan("")); }) == "tolerance is NaN");
}

BOOST_AUTO_TEST_CASE(approximation_to_tolerance_falls_back_to_interpolation) {
  std::mt19937 rng(5);
  const auto q = random_walk<3>(rng, 30);
  const auto f = approximate_to_tolerance(q, 1e-13 * cloud_size(q));
  BOOST_TEST(f.curve.pole_count() == 30);
  BOOST_TEST(f.error.max <= 1e-12 * cloud_size(q));
  // A straight line is met by one Bézier piece.
  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.push_back({{1.0 * i, 2.0 * i, -0.5 * i}});
  const auto l = approximate_to_tolerance(line, 1e-9);
  BOOST_TEST(l.curve.pole_count() == 4);
  BOOST_TEST(l.error.max <= 1e-12);
}

template <class F>
void check_function_fit(const char* name, F f, double first, double last) {
  std::mt19937 rng(31337);
  std::uniform_real_distribution<double> where(first, last);
  int previous = 0;
  for (double tol : {1e-2, 1e-3, 1e-4}) {
    const auto fit = approximate_function<3>(f, first, last, tol);
    BOOST_TEST(fit.curve.domain().first == first);
    BOOST_TEST(fit.curve.domain().last == last);
    BOOST_TEST(fit.max_error <= tol);
    // An independent check: 20000 random parameters and both ends.
    double worst = std::max(distance(fit.curve.evaluate(first), f(first)),
                            distance(fit.curve.evaluate(last), f(last)));
    for (int k = 0; k < 20000; ++k) {
      const double t = where(rng);
      worst = std::max(worst, distance(fit.curve.evaluate(t), f(t)));
    }
    BOOST_TEST_MESSAGE(name << " tolerance " << tol << ": " << fit.curve.pole_count() << " poles from "
                            << fit.fit_samples << " samples, check max " << fit.max_error << " over "
                            << fit.check_samples << ", independent max " << worst);
    BOOST_TEST(worst <= tol);
    if (previous) BOOST_TEST(fit.curve.pole_count() > previous);
    previous = fit.curve.pole_count();
  }
}

BOOST_AUTO_TEST_CASE(lecture_helix) { check_function_fit("helix", helix, 0.0, 4 * std::numbers::pi); }

BOOST_AUTO_TEST_CASE(lecture_tennis_ball_seam) {
  // It is a seam: on the ball of radius 4/3 and closed over [0, 2 pi].
  for (int k = 0; k <= 64; ++k) BOOST_TEST(std::fabs(norm(tennis_seam(k * std::numbers::pi / 32)) - 4.0 / 3) <= 1e-15);
  BOOST_TEST(distance(tennis_seam(0), tennis_seam(2 * std::numbers::pi)) <= 1e-15);
  check_function_fit("seam", tennis_seam, 0.0, 2 * std::numbers::pi);
  BOOST_TEST(distance(tennis_seam_as_printed(0), tennis_seam_as_printed(2 * std::numbers::pi)) <= 1e-15);
  check_function_fit("seam as printed", tennis_seam_as_printed, 0.0, 2 * std::numbers::pi);
}

BOOST_AUTO_TEST_CASE(function_approximation_names_bad_input) {
  const std::function<Vec2(double)> f = [](double t) { return Vec2{{t, t * t}}; };
  BOOST_TEST(error_message([&] { approximate_function(f, 1.0, 1.0, 1e-3); }) == "last = 1 must be > first = 1");
  BOOST_TEST(error_message([&] { approximate_function(f, 0.0, 1.0, 0.0); }) == "tolerance = 0 must be > 0");
  BOOST_TEST(error_message([&] { approximate_function(f, std::nan(""), 1.0, 1e-3); }) == "first is NaN");
  const std::function<Vec2(double)> g = [](double t) { return Vec2{{t, std::log(t - 0.5)}}; };
  BOOST_TEST(error_message([&] { approximate_function(g, 0.0, 1.0, 1e-3); }) == "f(0)[1] is NaN");
  // A parabola is met by one quadratic piece: the error is rounding.
  const auto p = approximate_function(f, 0.0, 1.0, 1e-9, 2);
  BOOST_TEST(p.curve.pole_count() == 3);
  BOOST_TEST(p.max_error <= 1e-14);
}

// Review finding: 2049 samples of (s, sin 50 s) on uniform parameters. The normal equations
// called regular systems singular (e.g. at 2006 poles, and approximate_to_tolerance at
// 0.8e-9); the collocation matrix reduced by Givens rotations does not square the condition.
// Near as many poles as points, eq. 9.68-9.69 do give systems singular to working precision
// for this data (measured: from 1955 poles on the poles would exceed 1e15): those throw, and
// name pole_count.
BOOST_AUTO_TEST_CASE(approximation_with_pole_counts_up_to_the_point_count) {
  std::vector<Vec2> q;
  std::vector<double> t;
  for (std::size_t k = 0; k <= 2048; ++k) {
    const double s = k == 2048 ? 1.0 : static_cast<double>(k) / 2048;
    t.push_back(s);
    q.push_back({{s, std::sin(50 * s)}});
  }
  ApproximationOptions<2> o;
  o.params = t;
  auto check = [&](int poles) {
    const auto f = approximate(q, poles, o);
    BOOST_TEST(f.curve.pole_count() == poles);
    const double exact = fit_error(f.curve, q, t).max;
    if (static_cast<std::size_t>(poles) < q.size())
      BOOST_TEST(f.error.max == exact);
    else  // interpolate's measure
      BOOST_TEST(std::fabs(f.error.max - exact) <= interpolation_error_accuracy(f.curve));
    return f.error.max;
  };
  double worst = 0;
  for (int poles = 400; poles <= 1900; poles += 7) worst = std::max(worst, check(poles));
  BOOST_TEST(worst <= 1e-6);  // measured 3.5e-7 (at 400 .. 1000 poles)
  int singular = 0;
  for (int poles = 1901; poles < 2049; ++poles) {
    try {
      BOOST_TEST(check(poles) <= 1e-3);  // measured up to 1.1e-4 at 1954
    } catch (const Error& e) {
      ++singular;
      const std::string prefix = "pole_count = " + std::to_string(poles) +
                                 ": knots: the least-squares system is singular";
      BOOST_TEST(std::string(e.what()).rfind(prefix, 0) == 0u, e.what());
    }
  }
  BOOST_TEST(singular < 148);  // some counts above 1900 are solved
  BOOST_TEST(check(2049) <= 1e-13);  // the interpolant
  BOOST_TEST(error_message([&] { approximate(q, 2006, o); }).rfind("pole_count = 2006: ", 0) == 0u);
  const auto tight = approximate_to_tolerance(q, 0.8e-9, o);
  BOOST_TEST(tight.error.max <= 0.8e-9);
  // Cubic error ~ 5/384 h^4 50^4 needs ~3000 spans at 1e-9, more than 2049 samples carry:
  // the fallback is the interpolant. At 1e-8 a real least-squares fit (933 poles) exists.
  BOOST_TEST(tight.curve.pole_count() == 2049);
  BOOST_TEST(approximate_to_tolerance(q, 1e-8, o).curve.pole_count() < 1200);
  const std::function<Vec2(double)> f = [](double s) { return Vec2{{s, std::sin(50 * s)}}; };
  const auto fit = approximate_function(f, 0.0, 1.0, 1e-9);
  BOOST_TEST(fit.max_error <= 1e-9);
}

// 100000 noisy points: the old knot removal refitted globally once per interior knot (> 100 s
// here); now each knot is tried by a local refit, the whole in seconds (not asserted).
BOOST_AUTO_TEST_CASE(approximation_to_tolerance_of_100000_points) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Vec2> q;
  for (int i = 0; i < 100000; ++i) {
    const double s = i * 10.0 / 100000;
    q.push_back({{s, std::sin(s) + noise(rng)}});
  }
  const auto f = approximate_to_tolerance(q, 0.02);
  BOOST_TEST(f.error.max <= 0.02);
  BOOST_TEST(f.error.max == fit_error(f.curve, q, f.params).max);
  BOOST_TEST_MESSAGE("100000 noisy points at 0.02: " << f.curve.pole_count() << " poles");
  BOOST_TEST(f.curve.pole_count() <= 12000);  // measured 11468; the noise is half the tolerance
  BOOST_TEST(f.curve.pole_count() >= 1000);
  // A smooth helix-like curve in 3D: few poles, however many points.
  std::vector<Vec3> h;
  for (int i = 0; i < 100000; ++i) {
    const double s = i * 4 * std::numbers::pi / 99999;
    h.push_back({{10 * std::cos(s), 10 * std::sin(s), 2 * s + 0.3 * std::sin(7 * s)}});
  }
  const auto g = approximate_to_tolerance(h, 1e-4);
  BOOST_TEST(g.error.max <= 1e-4);
  BOOST_TEST_MESSAGE("100000 helix points at 1e-4: " << g.curve.pole_count() << " poles");
  BOOST_TEST(g.curve.pole_count() <= 200);
}

// Review finding: interpolation's error is measured, not zero by construction. Degree 25
// through 26 points is one Bézier piece collocated at equally spaced parameters, a badly
// conditioned system.
BOOST_AUTO_TEST_CASE(interpolation_error_is_measured) {
  std::vector<Vec2> q;
  for (int i = 0; i < 26; ++i) q.push_back({{1.0 * i, std::sin(1.0 * i)}});
  InterpolationOptions<2> o;
  o.degree = 25;
  const auto f = interpolate(q, o);
  double worst = 0;
  for (std::size_t i = 0; i < q.size(); ++i) worst = std::max(worst, distance(f.curve.evaluate(f.params[i]), q[i]));
  BOOST_TEST(std::fabs(f.error.max - worst) <= interpolation_error_accuracy(f.curve));
  BOOST_TEST(f.error.max >= 1e-9);  // the ill-conditioning shows in the report too
  BOOST_TEST(worst <= 1e-6);  // measured 2.0e-8 (reported 1.5e-8), far above eps |Q| = 5e-15
}
