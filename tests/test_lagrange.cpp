#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <functional>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "support.hpp"
#include "castel/error.hpp"
#include "castel/lagrange.hpp"

namespace castel {
template <int D>
std::ostream& operator<<(std::ostream& os, const Vec<D>& v) {
  os << "(";
  for (int i = 0; i < D; ++i) os << (i ? ", " : "") << v[i];
  return os << ")";
}
}  // namespace castel

using castel::ChebyshevKind;
using castel::Extrapolation;
using castel::Lagrange;
using castel::Vec;

namespace {

double unit_random(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// `count` nodes on [a, b], each jittered by up to 0.3 of the spacing (so no gap is below
/// 0.4 of it), then shuffled: the interpolants must not depend on sorted nodes.
std::vector<double> jittered_nodes(std::mt19937& rng, int count, double a, double b) {
  const double h = (b - a) / (count - 1);
  std::vector<double> x(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) {
    const double jitter = (j == 0 || j == count - 1) ? 0.0 : unit_random(rng, -0.3, 0.3);
    x[static_cast<std::size_t>(j)] = a + (j + jitter) * h;
  }
  std::shuffle(x.begin(), x.end(), rng);
  return x;
}

template <int D>
std::vector<Vec<D>> random_points(std::mt19937& rng, std::size_t count, double lo, double hi) {
  std::vector<Vec<D>> p(count);
  for (auto& v : p)
    for (int c = 0; c < D; ++c) v[c] = unit_random(rng, lo, hi);
  return p;
}

template <int D>
std::vector<Vec<D>> sample(const std::function<Vec<D>(double)>& f, const std::vector<double>& t) {
  std::vector<Vec<D>> p;
  for (double x : t) p.push_back(f(x));
  return p;
}

std::vector<double> equispaced(int count, double a, double b) {
  std::vector<double> x(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) x[static_cast<std::size_t>(j)] = a + (b - a) * j / (count - 1);
  x.back() = b;
  return x;
}

/// A cubic space curve C(t) = sum_k A_k t^k and its derivatives, analytically.
struct Cubic {
  std::array<Vec<3>, 4> a;
  Vec<3> derivative(double t, int m) const {
    Vec<3> r{};
    for (int k = m; k <= 3; ++k) {
      double falling = 1;  // k (k-1) ... (k-m+1)
      for (int f = 0; f < m; ++f) falling *= k - f;
      r += falling * std::pow(t, k - m) * a[static_cast<std::size_t>(k)];
    }
    return r;
  }
  /// A bound on |C^(m)| over |t| <= r: the sum of the terms' magnitudes.
  double scale(double r, int m) const {
    double s = 0;
    for (int k = m; k <= 3; ++k) {
      double falling = 1;
      for (int f = 0; f < m; ++f) falling *= k - f;
      s += falling * std::pow(r, k - m) * castel::norm(a[static_cast<std::size_t>(k)]);
    }
    return s;
  }
};

Cubic random_cubic(std::mt19937& rng) {
  Cubic c;
  for (auto& v : c.a)
    for (int i = 0; i < 3; ++i) v[i] = unit_random(rng, -2, 2);
  return c;
}

template <class F>
void check_error(F&& f, const std::string& expected) {
  const std::string what = castel::test::error_message(std::forward<F>(f));
  BOOST_TEST(what.find(expected) != std::string::npos,
             "message '" << what << "' should contain '" << expected << "'");
}

/// Parameters inside [a, b]: an even grid, every node, and points 1e-9 (b - a) either side
/// of every interior node.
std::vector<double> test_parameters(const std::vector<double>& nodes, double a, double b) {
  std::vector<double> t = equispaced(101, a, b);
  for (double x : nodes) {
    t.push_back(x);
    if (x > a) t.push_back(x - 1e-9 * (b - a));
    if (x < b) t.push_back(x + 1e-9 * (b - a));
  }
  return t;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(barycentric)

BOOST_AUTO_TEST_CASE(reproduces_the_nodes_exactly) {
  std::mt19937 rng(20240501);
  for (int trial = 0; trial < 40; ++trial) {
    const int count = 2 + trial % 15;
    std::vector<double> x(static_cast<std::size_t>(count));
    for (auto& v : x) v = unit_random(rng, -10, 10);  // random order, random gaps
    const auto y2 = random_points<2>(rng, x.size(), -100, 100);
    const auto y3 = random_points<3>(rng, x.size(), -100, 100);
    const Lagrange<2> p2(x, y2);
    const Lagrange<3> p3(x, y3);
    for (std::size_t j = 0; j < x.size(); ++j) {
      BOOST_TEST(p2.evaluate(x[j]) == y2[j]);
      BOOST_TEST(p3.evaluate(x[j]) == y3[j]);
      BOOST_TEST(p3.derivatives(x[j], 3)[0] == y3[j]);
    }
    BOOST_TEST(p2.degree() == count - 1);
    BOOST_TEST(p2.domain().first == *std::min_element(x.begin(), x.end()));
    BOOST_TEST(p2.domain().last == *std::max_element(x.begin(), x.end()));
  }
}

BOOST_AUTO_TEST_CASE(weights_are_the_capacity_scaled_products) {
  // Nodes 0, 1, 3 on [0, 3]: w_j = 1 / prod (x_j - x_k), times ((3 - 0) / 4)^2.
  const Lagrange<2> p({1, 0, 3}, {Vec<2>{{0, 0}}, Vec<2>{{1, 0}}, Vec<2>{{0, 1}}});
  const double capacity_squared = 0.75 * 0.75;
  const std::vector<double> exact = {1.0 / ((1 - 0) * (1 - 3)), 1.0 / ((0 - 1) * (0 - 3)),
                                     1.0 / ((3 - 1) * (3 - 0))};
  for (std::size_t j = 0; j < 3; ++j)
    BOOST_TEST(p.weights()[j] == exact[j] * capacity_squared, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(reproduces_a_cubic_and_its_derivatives) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const Cubic cubic = random_cubic(rng);
    const int count = 5 + trial % 8;  // 5 .. 12 nodes, degree 4 .. 11
    const double a = -1.0, b = 2.0;
    const std::vector<double> x =
        trial % 2 ? jittered_nodes(rng, count, a, b) : castel::chebyshev_nodes(count, a, b);
    const Lagrange<3> p(x, sample<3>([&](double t) { return cubic.derivative(t, 0); }, x));
    const double lo = p.domain().first, hi = p.domain().last;
    for (double t : test_parameters(x, lo, hi)) {
      const auto d = p.derivatives(t, count + 2);
      BOOST_TEST(castel::distance(p.evaluate(t), cubic.derivative(t, 0)) <=
                 1e-13 * cubic.scale(2, 0));
      // Values to 1e-13 relative. Derivatives lose what their conditioning
      // eps sum_j |l_j^(m)(t) y_j| costs, largest at the end nodes of the 12 jittered nodes
      // (checked in exact rational arithmetic); measured there: 1.4e-13, 4e-12, 1.4e-10 for
      // orders 1, 2, 3, relative to the derivative's scale; tolerances about 10 times that.
      const double tolerance[4] = {1e-13, 2e-12, 5e-11, 2e-9};
      for (int m = 0; m <= 3; ++m)
        BOOST_TEST(castel::distance(d[static_cast<std::size_t>(m)], cubic.derivative(t, m)) <=
                       tolerance[m] * cubic.scale(2, m),
                   "trial " << trial << " t = " << t << " order " << m);
      // A cubic has no 4th derivative: orders 4 .. count - 1 are rounding noise, which
      // grows about 8 times per order (measured 1.6e-9 of the 3rd derivative's scale at
      // order 4); above the degree bound count - 1 they are exactly zero.
      for (int m = 4; m < count; ++m)
        BOOST_TEST(castel::norm(d[static_cast<std::size_t>(m)]) <=
                       1e-8 * std::pow(10.0, m - 4) * cubic.scale(2, 3),
                   "trial " << trial << " t = " << t << " order " << m);
      for (int m = count; m <= count + 2; ++m)
        BOOST_TEST(d[static_cast<std::size_t>(m)] == Vec<3>{});
    }
  }
}

BOOST_AUTO_TEST_CASE(derivatives_next_to_a_node_keep_their_accuracy) {
  // Dividing by t - x_i for t 1e-12 away from x_i would lose 12 digits per order; the
  // weights' identity keeps them (the cubic test above does the same at 1e-9).
  std::mt19937 rng(11);
  const Cubic cubic = random_cubic(rng);
  const std::vector<double> x = castel::chebyshev_nodes(9, 0, 1);
  const Lagrange<3> p(x, sample<3>([&](double t) { return cubic.derivative(t, 0); }, x));
  for (double xi : x)
    for (double offset : {-1e-12, 1e-12, -1e-15, 1e-15}) {
      const double t = xi + offset;
      if (p.extrapolates(t)) continue;
      const auto d = p.derivatives(t, 3);
      for (int m = 1; m <= 3; ++m)
        BOOST_TEST(castel::distance(d[static_cast<std::size_t>(m)], cubic.derivative(t, m)) <=
                       1e-11 * cubic.scale(1, m),
                   "t = x_i + " << offset << " order " << m);
    }
}

BOOST_AUTO_TEST_CASE(derivatives_agree_with_central_differences) {
  // A smooth 2D curve sampled at 11 Chebyshev points on [0, 2]; d_m(t) against
  // (d_{m-1}(t + h) - d_{m-1}(t - h)) / (2 h) with h = 1e-5: truncation h^2/6 |d_{m+2}|
  // ~ 1e-9, rounding eps |d_{m-1}| / h ~ 1e-10. Tolerance 1e-7 of the derivative's scale.
  const std::vector<double> x = castel::chebyshev_nodes(11, 0, 2);
  auto f = [](double t) { return Vec<2>{{std::cos(2 * t) + t, std::sin(3 * t)}}; };
  const Lagrange<2> p(x, sample<2>(f, x));
  const double h = 1e-5;
  for (double t : equispaced(41, 0.02, 1.98)) {
    const auto d = p.derivatives(t, 4);
    const auto plus = p.derivatives(t + h, 3), minus = p.derivatives(t - h, 3);
    for (int m = 1; m <= 4; ++m) {
      const auto i = static_cast<std::size_t>(m);
      const Vec<2> central = (plus[i - 1] - minus[i - 1]) / (2 * h);
      const double scale = std::pow(3.0, m) + 1;  // |f^(m)| <= 2^m + 3^m
      BOOST_TEST(castel::distance(d[i], central) <= 1e-7 * scale, "t = " << t << " order " << m);
    }
  }
  // And at the nodes themselves.
  for (double t : x) {
    if (p.extrapolates(t - h) || p.extrapolates(t + h)) continue;
    const Vec<2> central = (p.evaluate(t + h) - p.evaluate(t - h)) / (2 * h);
    BOOST_TEST(castel::distance(p.derivatives(t, 1)[1], central) <= 1e-7 * 4);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(other_forms)

BOOST_AUTO_TEST_CASE(barycentric_newton_and_neville_agree) {
  // Random values in [-1, 1]^3 at jittered nodes on [0, 1]; the three algorithms compute the
  // same polynomial. Tolerance 1e-12 absolute (the values are O(1) and up to 12 nodes).
  std::mt19937 rng(99);
  for (int trial = 0; trial < 30; ++trial) {
    const int count = 2 + trial % 11;
    const auto x = jittered_nodes(rng, count, 0, 1);
    const auto y = random_points<3>(rng, x.size(), -1, 1);
    const Lagrange<3> p(x, y);
    const auto newton = castel::newton_form(x, y);
    BOOST_TEST(newton.coefficients.size() == x.size());
    for (int s = 0; s < 50; ++s) {
      const double t = unit_random(rng, 0, 1);
      const Vec<3> bary = p.evaluate(t);
      BOOST_TEST(castel::distance(bary, newton.evaluate(t)) <= 1e-12,
                 "trial " << trial << " t = " << t);
      BOOST_TEST(castel::distance(bary, castel::neville(x, y, t)) <= 1e-12,
                 "trial " << trial << " t = " << t);
    }
    for (std::size_t j = 0; j < x.size(); ++j) {
      BOOST_TEST(castel::distance(newton.evaluate(x[j]), y[j]) <= 1e-12);
      BOOST_TEST(castel::distance(castel::neville(x, y, x[j]), y[j]) <= 1e-12);
    }
  }
}

BOOST_AUTO_TEST_CASE(newton_coefficients_are_divided_differences) {
  // y = t^2 at 0, 1, 3: y[0] = 0, y[0,1] = 1, y[0,1,3] = 1 (the leading coefficient).
  const auto newton =
      castel::newton_form<2>({0, 1, 3}, {Vec<2>{{0, 0}}, Vec<2>{{1, 0}}, Vec<2>{{9, 0}}});
  BOOST_TEST(newton.coefficients[0][0] == 0.0);
  BOOST_TEST(newton.coefficients[1][0] == 1.0);
  BOOST_TEST(newton.coefficients[2][0] == 1.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(runge)

// Runge 1901, "Uber empirische Funktionen und die Interpolation zwischen aquidistanten
// Ordinaten": f(x) = 1 / (1 + 25 x^2) on [-1, 1].
double runge_max_error(const std::vector<double>& x) {
  auto f = [](double t) { return Vec<2>{{t, 1.0 / (1.0 + 25.0 * t * t)}}; };
  const Lagrange<2> p(x, sample<2>(f, x));
  double error = 0;
  // First-kind Chebyshev nodes do not reach +-1: there, [-1, 1] extends the domain.
  for (double t : equispaced(4001, -1, 1))
    error = std::fmax(error, castel::distance(p.evaluate(t, Extrapolation::extend), f(t)));
  return error;
}

BOOST_AUTO_TEST_CASE(equispaced_nodes_diverge_chebyshev_nodes_converge) {
  // 21 equispaced nodes: the error near +-0.97 is about 60 (it grows like 2^n).
  const double equispaced_error = runge_max_error(equispaced(21, -1, 1));
  BOOST_TEST(equispaced_error > 10.0);
  BOOST_TEST(equispaced_error > 55.0);
  BOOST_TEST(equispaced_error < 65.0);

  // Chebyshev nodes: the error decreases like rho^-n, rho = 0.2 + sqrt(1.04) ~ 1.22 (the
  // poles of f at +-0.2i lie on the Bernstein ellipse of that rho); rho^-20 ~ 0.019.
  const double rho = 0.2 + std::sqrt(1.04);
  const double chebyshev_21 = runge_max_error(castel::chebyshev_nodes(21, -1, 1));
  BOOST_TEST(chebyshev_21 < 0.02);
  BOOST_TEST(chebyshev_21 > 0.002);  // the rate is right: it is not much smaller either
  const double chebyshev_41 = runge_max_error(castel::chebyshev_nodes(41, -1, 1));
  BOOST_TEST_MESSAGE("Runge: equispaced 21 " << equispaced_error << ", Chebyshev 21 "
                                             << chebyshev_21 << ", Chebyshev 41 " << chebyshev_41);
  // 20 more nodes divide the error by about rho^20 ~ 53 (between 25 and 110).
  BOOST_TEST(chebyshev_21 / chebyshev_41 > 0.5 * std::pow(rho, 20));
  BOOST_TEST(chebyshev_21 / chebyshev_41 < 2.0 * std::pow(rho, 20));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(chebyshev)

BOOST_AUTO_TEST_CASE(nodes_match_the_cosine_formulas) {
  const double pi = std::numbers::pi;
  for (int count : {1, 2, 3, 8, 21}) {
    const auto x = castel::chebyshev_nodes(count, -1, 1, ChebyshevKind::first);
    BOOST_TEST(x.size() == static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)  // roots of T_count, increasing
      BOOST_TEST(std::fabs(x[static_cast<std::size_t>(k)] +
                           std::cos((2 * k + 1) * pi / (2 * count))) <= 1e-15);
  }
  for (int count : {2, 3, 8, 21}) {
    const auto x = castel::chebyshev_nodes(count, -1, 1, ChebyshevKind::second);
    for (int k = 0; k < count; ++k)  // extrema of T_{count-1}
      BOOST_TEST(std::fabs(x[static_cast<std::size_t>(k)] + std::cos(k * pi / (count - 1))) <=
                 1e-15);
  }
  // On [2, 7]: the same points, mapped, increasing; second kind ends exact.
  const auto first = castel::chebyshev_nodes(9, 2, 7, ChebyshevKind::first);
  const auto second = castel::chebyshev_nodes(9, 2, 7, ChebyshevKind::second);
  for (int k = 0; k < 9; ++k) {
    const auto i = static_cast<std::size_t>(k);
    BOOST_TEST(std::fabs(first[i] - (4.5 - 2.5 * std::cos((2 * k + 1) * pi / 18))) <= 1e-14);
    BOOST_TEST(std::fabs(second[i] - (4.5 - 2.5 * std::cos(k * pi / 8))) <= 1e-14);
    if (k > 0) {
      BOOST_TEST(first[i] > first[i - 1]);
      BOOST_TEST(second[i] > second[i - 1]);
    }
  }
  BOOST_TEST(first.front() > 2.0);
  BOOST_TEST(first.back() < 7.0);
  BOOST_TEST(second.front() == 2.0);
  BOOST_TEST(second.back() == 7.0);
  const auto odd = castel::chebyshev_nodes(0 + 7, 0.1, 0.3, ChebyshevKind::second);
  BOOST_TEST(odd.front() == 0.1);
  BOOST_TEST(odd.back() == 0.3);
  // Symmetric about the centre exactly on [-1, 1].
  const auto sym = castel::chebyshev_nodes(12, -1, 1);
  for (std::size_t k = 0; k < 12; ++k) BOOST_TEST(sym[k] == -sym[11 - k]);
}

BOOST_AUTO_TEST_CASE(bad_arguments) {
  check_error([] { castel::chebyshev_nodes(0, 0, 1); }, "count = 0 must be >= 1");
  check_error([] { castel::chebyshev_nodes(1, 0, 1, ChebyshevKind::second); }, "must be >= 2");
  check_error([] { castel::chebyshev_nodes(5, 1, 1); }, "a < b");
  check_error([] { castel::chebyshev_nodes(5, 0, NAN); }, "NaN");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(conversion_to_bezier)

BOOST_AUTO_TEST_CASE(low_degree_is_exact_up_to_rounding) {
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 10; ++trial) {
    const auto x = jittered_nodes(rng, 5, -3, 5);
    const auto y = random_points<2>(rng, x.size(), -10, 10);
    const Lagrange<2> p(x, y);
    const auto converted = castel::to_bezier(p);
    BOOST_TEST(converted.curve.degree() == 4);
    BOOST_TEST(converted.domain_first == -3.0);
    BOOST_TEST(converted.domain_last == 5.0);
    BOOST_TEST(!converted.ill_conditioned);
    BOOST_TEST(converted.warning.empty());
    BOOST_TEST(converted.relative_error <= 1e-12);
    // Independently, on a grid the conversion did not use.
    double diagonal_lo[2] = {1e300, 1e300}, diagonal_hi[2] = {-1e300, -1e300};
    for (const auto& v : y)
      for (int c = 0; c < 2; ++c) {
        diagonal_lo[c] = std::fmin(diagonal_lo[c], v[c]);
        diagonal_hi[c] = std::fmax(diagonal_hi[c], v[c]);
      }
    const double size =
        std::hypot(diagonal_hi[0] - diagonal_lo[0], diagonal_hi[1] - diagonal_lo[1]);
    for (int s = 0; s <= 333; ++s) {
      const double u = s / 333.0;
      BOOST_TEST(castel::distance(converted.curve.evaluate(u),
                                  p.evaluate(std::fmin(-3 + 8 * u, 5.0))) <= 1e-12 * size);
    }
  }
}

BOOST_AUTO_TEST_CASE(recovers_known_bezier_poles) {
  // Data sampled from a cubic Bezier on [a, b] (nodes including a and b): the conversion of
  // its 4-node interpolant gives back those poles, to 1e-13 of their size.
  const std::vector<Vec<3>> poles = {Vec<3>{{0, 0, 0}}, Vec<3>{{1, 2, -1}}, Vec<3>{{3, 2, 4}},
                                     Vec<3>{{4, 0, 1}}};
  const castel::Bezier<3> known(poles);
  const double a = 1.5, b = 4.0;
  const std::vector<double> x = {4.0, 2.1, 1.5, 3.3};
  std::vector<Vec<3>> y;
  for (double t : x) y.push_back(known.evaluate((t - a) / (b - a)));
  const auto converted = castel::to_bezier(Lagrange<3>(x, y));
  BOOST_TEST(converted.curve.degree() == 3);
  for (std::size_t i = 0; i < 4; ++i)
    BOOST_TEST(castel::distance(converted.curve.poles()[i], poles[i]) <= 1e-13 * 5);
}

BOOST_AUTO_TEST_CASE(degree_20_at_chebyshev_nodes_converts_well) {
  // 21 Chebyshev points: a well-conditioned interpolant whose Bernstein poles are ~4e4 for
  // values in [-1, 1]. In Leja order the conversion keeps 1e-12 (measured 3e-12 absolute);
  // the Newton form in increasing order would lose four more digits (measured 2e-8).
  std::mt19937 rng(31337);
  const auto x = castel::chebyshev_nodes(21, 0, 1, ChebyshevKind::second);
  const Lagrange<2> p(x, random_points<2>(rng, x.size(), -1, 1));
  const auto converted = castel::to_bezier(p);
  BOOST_TEST_MESSAGE("21 Chebyshev nodes: relative error " << converted.relative_error);
  BOOST_TEST(converted.relative_error <= 1e-11);
  BOOST_TEST(!converted.ill_conditioned);
  double measured = 0;
  for (int s = 0; s <= 2000; ++s)
    measured = std::fmax(
        measured, castel::distance(converted.curve.evaluate(s / 2000.0), p.evaluate(s / 2000.0)));
  BOOST_TEST(measured <= 1e-11);
}

BOOST_AUTO_TEST_CASE(high_degree_reports_its_error_honestly) {
  // 26 equispaced nodes (degree 25, castel's largest) and random values: the Bernstein
  // coefficients of such an interpolant are huge and cancel, so the conversion loses
  // digits; it must say how many.
  std::mt19937 rng(31337);
  const auto x = equispaced(26, 0, 1);
  const auto y = random_points<2>(rng, x.size(), -1, 1);
  const Lagrange<2> p(x, y);
  const auto converted = castel::to_bezier(p);
  BOOST_TEST(converted.curve.degree() == 25);

  // An independent measure on a finer grid (which contains the conversion's 801 points:
  // s / 800 == 5 s / 4000 in floating point) and at the nodes.
  double measured = 0, at_nodes = 0;
  for (int s = 0; s <= 4000; ++s) {
    const double u = s / 4000.0;
    measured = std::fmax(measured, castel::distance(converted.curve.evaluate(u), p.evaluate(u)));
  }
  for (std::size_t j = 0; j < x.size(); ++j)
    at_nodes = std::fmax(at_nodes, castel::distance(converted.curve.evaluate(x[j]), y[j]));
  measured = std::fmax(measured, at_nodes);
  BOOST_TEST_MESSAGE("26 equispaced nodes: reported " << converted.max_sampled_error
                                                      << ", measured " << measured << ", relative "
                                                      << converted.relative_error);
  BOOST_TEST(converted.max_node_error == at_nodes, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(converted.max_sampled_error <= measured * (1 + 1e-12));
  BOOST_TEST(converted.max_sampled_error >= measured / 4);
  BOOST_TEST(converted.ill_conditioned == (converted.relative_error > 1e-10));
  BOOST_TEST(converted.warning.empty() == !converted.ill_conditioned);
  BOOST_TEST(converted.ill_conditioned);  // measured: relative error ~1e2
  BOOST_TEST_MESSAGE(converted.warning);
  if (converted.ill_conditioned) {
    BOOST_TEST(
        converted.warning.find("degree-25 Lagrange interpolant to Bezier is ill-conditioned") !=
            std::string::npos,
        converted.warning);
    BOOST_TEST(converted.warning.find("relative to the curve size") != std::string::npos);
  }
  // Beyond degree 25 there is no Bézier to convert to.
  const auto x41 = equispaced(41, 0, 1);
  BOOST_TEST(castel::test::error_message([&] { castel::to_bezier(Lagrange<2>(x41, random_points<2>(rng, 41, -1, 1))); }) ==
             "to_bezier: the interpolant of 41 nodes has degree 40, more than castel's largest degree, 25");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(extrapolation)

BOOST_AUTO_TEST_CASE(policies_outside_the_domain) {
  std::mt19937 rng(5);
  const auto x = jittered_nodes(rng, 7, 1, 3);
  const auto y = random_points<3>(rng, x.size(), -1, 1);
  const Lagrange<3> p(x, y);
  const auto newton = castel::newton_form(x, y);
  const std::size_t last =
      static_cast<std::size_t>(std::max_element(x.begin(), x.end()) - x.begin());
  const std::size_t first =
      static_cast<std::size_t>(std::min_element(x.begin(), x.end()) - x.begin());

  for (double t : {0.99, 3.01, -5.0, 10.0}) {
    BOOST_TEST(p.extrapolates(t));
    check_error([&] { p.evaluate(t); }, "outside the domain [1, 3]");
    check_error([&] { p.derivatives(t, 2); }, "outside the domain [1, 3]");
  }
  for (double t : {1.0, 2.0, 3.0}) BOOST_TEST(!p.extrapolates(t));
  BOOST_TEST(p.extrapolates(NAN));

  // extend: the polynomial itself; against the Newton form to 1e-12 of its size there.
  for (double t : {0.4, 0.9, 3.1, 3.6}) {
    const Vec<3> extended = p.evaluate(t, Extrapolation::extend);
    const Vec<3> reference = newton.evaluate(t);
    BOOST_TEST(
        castel::distance(extended, reference) <= 1e-12 * std::fmax(1.0, castel::norm(reference)),
        "t = " << t);
    BOOST_TEST(castel::distance(p.derivatives(t, 0, Extrapolation::extend)[0], extended) <=
               1e-12 * std::fmax(1.0, castel::norm(reference)));
  }
  // clamp: exactly the end values, derivatives those at the ends.
  BOOST_TEST(p.evaluate(0.5, Extrapolation::clamp) == y[first]);
  BOOST_TEST(p.evaluate(7.0, Extrapolation::clamp) == y[last]);
  BOOST_TEST(p.derivatives(7.0, 2, Extrapolation::clamp)[1] == p.derivatives(3.0, 2)[1]);
}

BOOST_AUTO_TEST_CASE(extended_derivatives_of_a_cubic) {
  // Outside the domain the derivatives continue the polynomial: a cubic's, analytically.
  std::mt19937 rng(17);
  const Cubic cubic = random_cubic(rng);
  const auto x = castel::chebyshev_nodes(6, 0, 1);
  const Lagrange<3> p(x, sample<3>([&](double t) { return cubic.derivative(t, 0); }, x));
  for (double t : {-0.5, -0.1, 1.2, 1.5}) {
    const auto d = p.derivatives(t, 4, Extrapolation::extend);
    for (int m = 0; m <= 3; ++m)
      BOOST_TEST(castel::distance(d[static_cast<std::size_t>(m)], cubic.derivative(t, m)) <=
                     1e-11 * cubic.scale(1.5, m),
                 "t = " << t << " order " << m);
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(bad_input)

BOOST_AUTO_TEST_CASE(each_mistake_is_named) {
  using V = Vec<2>;
  const std::vector<V> three = {V{{0, 0}}, V{{1, 1}}, V{{2, 0}}};
  check_error([&] { Lagrange<2>({0.0}, {V{{0, 0}}}); }, "nodes: at least 2 are needed, got 1");
  check_error([&] { Lagrange<2>({0.0, 1.0}, three); }, "values: 2 are needed, one per node, got 3");
  check_error(
      [&] {
        Lagrange<2>({0.0, 0.5, 1.0, 0.5}, {V{}, V{}, V{}, V{}});
      },
      "nodes[3] = 0.5 duplicates nodes[1]");
  check_error([&] { Lagrange<2>({0.0, 0.0}, {V{}, V{}}); }, "nodes[1] = 0 duplicates nodes[0]");
  check_error([&] { Lagrange<2>({0.0, 1.0, NAN}, three); }, "nodes[2] is NaN");
  check_error([&] { Lagrange<2>({0.0, INFINITY, 1.0}, three); }, "nodes[1] is inf");
  check_error(
      [&] {
        Lagrange<2>({0.0, 1.0, 2.0}, {V{}, V{}, V{{0, NAN}}});
      },
      "values[2][1] is NaN");

  const Lagrange<2> p({0.0, 1.0, 2.0}, three);
  check_error([&] { p.evaluate(NAN); }, "t is NaN");
  check_error([&] { p.evaluate(NAN, Extrapolation::extend); }, "t is NaN");
  check_error([&] { p.derivatives(NAN, 1, Extrapolation::clamp); }, "t is NaN");
  check_error([&] { p.derivatives(0.5, -1); }, "k = -1 must be >= 0");

  // The Newton form and Neville's scheme validate the same way.
  check_error(
      [&] {
        castel::newton_form<2>({0.0, 0.5, 0.5}, three);
      },
      "nodes[2] = 0.5 duplicates nodes[1]");
  check_error([&] { castel::neville<2>({0.0, 1.0}, three, 0.5); }, "values: 2 are needed");
  check_error([&] { castel::neville<2>({0.0, 1.0, 2.0}, three, NAN); }, "t is NaN");
  const auto newton = castel::newton_form<2>({0.0, 1.0, 2.0}, three);
  check_error([&] { newton.evaluate(NAN); }, "t is NaN");
}

BOOST_AUTO_TEST_SUITE_END()
