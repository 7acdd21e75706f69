#include <algorithm>
#include <array>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/lagrange.hpp"
#include "castel/limits.hpp"
#include "castel/validation.hpp"
#include "castel/tessellation.hpp"
#include "support.hpp"

// The kernel at the edges of double precision: huge and tiny coordinates, nearly coincident
// knots, parameters a few ulps from knots, extreme weights, high degree, very many poles and
// curves of zero length. Every value is finite and within a stated bound of a reference
// computed another way.
using namespace castel;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

template <int D>
bool finite(const Vec<D>& v) {
  for (int k = 0; k < D; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

// De Boor's algorithm (The NURBS Book A3.1 on homogeneous points, span by linear search) in
// long double: a reference independent of the kernel's compensated evaluation.
template <int D>
Vec<D> de_boor_reference(const BSpline<D>& c, double t) {
  const int p = c.degree();
  const auto& U = c.knots();
  const int n = c.pole_count();
  int span = p;
  while (span + 1 < n && U[static_cast<std::size_t>(span + 1)] <= t) ++span;
  std::vector<std::array<long double, D + 1>> h(static_cast<std::size_t>(p) + 1);
  for (int j = 0; j <= p; ++j) {
    const int i = span - p + j;
    const long double w = c.weight(i);
    for (int k = 0; k < D; ++k) h[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] = w * c.poles()[static_cast<std::size_t>(i)][k];
    h[static_cast<std::size_t>(j)][D] = w;
  }
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const int i = span - p + j;
      const long double lo = U[static_cast<std::size_t>(i)], hi = U[static_cast<std::size_t>(i + p - r + 1)];
      const long double a = (static_cast<long double>(t) - lo) / (hi - lo);
      for (int k = 0; k <= D; ++k)
        h[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)] =
            (1 - a) * h[static_cast<std::size_t>(j - 1)][static_cast<std::size_t>(k)] + a * h[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
    }
  Vec<D> out;
  for (int k = 0; k < D; ++k)
    out[k] = static_cast<double>(h[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)] / h[static_cast<std::size_t>(p)][D]);
  return out;
}

// The clamped Bézier knot vector of degree p: p + 1 zeros and p + 1 ones.
std::vector<double> bezier_knots(int p) {
  std::vector<double> u(static_cast<std::size_t>(p) + 1, 0.0);
  u.resize(2 * (static_cast<std::size_t>(p) + 1), 1.0);
  return u;
}

// A clamped cubic with `count` poles on uniform knots 0 .. count - 3.
std::vector<double> uniform_cubic_knots(int count) {
  std::vector<double> u{0, 0, 0};
  for (int i = 0; i <= count - 3; ++i) u.push_back(i);
  u.push_back(count - 3);
  u.push_back(count - 3);
  u.push_back(count - 3);
  return u;
}

const std::vector<Vec<2>> base_poles{{0, 0}, {1, 2}, {2.5, 2}, {3, -1}, {4.5, 0.5}, {6, 0}};

template <int D>
void check_certified(const Tessellation<D>& t, double tol) {
  BOOST_TEST(t.points.size() >= 2u);
  for (const auto& p : t.points) BOOST_TEST(finite(p));
  for (double b : t.deviation_bounds) BOOST_TEST((std::isfinite(b) && b <= tol), b);
  BOOST_TEST(t.max_deviation <= tol);
}

}  // namespace

// Poles scaled by 1e8 and 1e-8, and a unit-size curve sitting at 1e8 from the origin: the
// point and derivatives are the base curve's scaled (to 8 eps of its size: scaling by a power
// of ten rounds once per coordinate and again in the evaluation), and the tessellation at a
// tolerance scaled alike is certified and has as many points, within 2, as the base curve's.
BOOST_AUTO_TEST_CASE(huge_and_tiny_coordinates) {
  const BSpline<2> base(3, uniform_cubic_knots(6), base_poles);
  const auto base_tess = tessellate(base, TessellationOptions(1e-3));
  for (double s : {1e8, 1e-8}) {
    BOOST_TEST_CONTEXT("scale " << s) {
      std::vector<Vec<2>> poles;
      for (const auto& p : base_poles) poles.push_back(s * p);
      const BSpline<2> c(3, uniform_cubic_knots(6), poles);
      for (int i = 0; i <= 30; ++i) {
        const double t = 3.0 * i / 30;
        const auto d = c.derivatives(t, 3);
        const auto e = base.derivatives(t, 3);
        for (int k = 0; k <= 3; ++k) {
          BOOST_TEST(finite(d[static_cast<std::size_t>(k)]));
          const double size = std::max(1.0, max_abs(e[static_cast<std::size_t>(k)]));
          BOOST_TEST(max_abs(d[static_cast<std::size_t>(k)] - s * e[static_cast<std::size_t>(k)]) <= 8 * eps * s * size);
        }
      }
      const auto tess = tessellate(c, TessellationOptions(s * 1e-3));
      check_certified(tess, s * 1e-3);
      BOOST_TEST(std::abs(static_cast<double>(tess.points.size()) - static_cast<double>(base_tess.points.size())) <= 2.0);
    }
  }
  // Offset to (1e8, -1e8): the evaluation keeps the position to 8 ulps of 1e8 (1.5e-8 each).
  std::vector<Vec<2>> far;
  for (const auto& p : base_poles) far.push_back(p + Vec<2>{1e8, -1e8});
  const BSpline<2> c(3, uniform_cubic_knots(6), far);
  for (int i = 0; i <= 30; ++i) {
    const double t = 3.0 * i / 30;
    BOOST_TEST(max_abs(c.evaluate(t) - (base.evaluate(t) + Vec<2>{1e8, -1e8})) <= 8 * eps * 1e8);
  }
  const auto tess = tessellate(c, TessellationOptions(1e-3));
  check_certified(tess, 1e-3);
}

// Knots 1e-13 apart and one ulp apart: the curve is evaluated on both sides of and inside the
// tiny span, finite, within 4 eps of its size of the long-double de Boor, and continuous
// across it (the curve moves at most |C'| times the gap, plus rounding).
BOOST_AUTO_TEST_CASE(knots_closer_than_1e_12) {
  for (double gap : {1e-13, std::nextafter(0.5, 1.0) - 0.5}) {
    BOOST_TEST_CONTEXT("gap " << gap) {
      const double a = 0.5, b = 0.5 + gap;
      const BSpline<2> c(3, {0, 0, 0, 0, a, b, 1, 1, 1, 1}, base_poles);
      const double size = test::pole_size(c);
      const Vec<2> at_a = c.evaluate(a, Extrapolation::error, Side::left);
      for (double t : {std::nextafter(a, 0.0), a, a + gap / 2, b, std::nextafter(b, 1.0)})
        for (Side side : {Side::left, Side::right}) {
          const auto d = c.derivatives(t, 1, Extrapolation::error, side);
          BOOST_TEST((finite(d[0]) && finite(d[1])));
          BOOST_TEST(max_abs(d[0] - de_boor_reference(c, t)) <= 4 * eps * size);
          BOOST_TEST(max_abs(d[0] - at_a) <= 8 * eps * size + max_abs(d[1]) * (gap + 1e-16));
        }
    }
  }
}

// At each interior knot (simple, so C2; and triple, so C0) and 1 to 4 ulps either side, with
// both sides: the value stays within 8 eps of the curve's size plus |C'| |t - u| of C(u).
BOOST_AUTO_TEST_CASE(parameters_at_and_ulps_from_knots) {
  const BSpline<2> smooth(3, {0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1}, base_poles);
  const BSpline<2> corner(3, {0, 0, 0, 0, 0.4, 0.4, 0.4, 1, 1, 1, 1},
                          {{0, 0}, {1, 2}, {2.5, 2}, {3, -1}, {4.5, 0.5}, {6, 0}, {7, 1}});
  for (const BSpline<2>* c : {&smooth, &corner}) {
    const double size = test::pole_size(*c);
    for (const auto& [u, multiplicity] : c->interior_knots()) {
      BOOST_TEST_CONTEXT("knot " << u << " of multiplicity " << multiplicity) {
        const Vec<2> left = c->evaluate(u, Extrapolation::error, Side::left);
        const Vec<2> right = c->evaluate(u, Extrapolation::error, Side::right);
        BOOST_TEST(max_abs(left - right) <= 8 * eps * size);
        double t_below = u, t_above = u;
        for (int ulps = 1; ulps <= 4; ++ulps) {
          t_below = std::nextafter(t_below, 0.0);
          t_above = std::nextafter(t_above, 1.0);
          for (double t : {t_below, t_above})
            for (Side side : {Side::left, Side::right}) {
              const auto d = c->derivatives(t, 1, Extrapolation::error, side);
              BOOST_TEST((finite(d[0]) && finite(d[1])));
              BOOST_TEST(max_abs(d[0] - right) <= 8 * eps * size + max_abs(d[1]) * std::abs(t - u));
            }
        }
      }
    }
  }
}

// Weights log-uniform in [1e-6, 1e6] (seed 1101): Bézier and B-spline points are finite and
// within 16 eps of the largest pole coordinate of homogeneous de Casteljau / de Boor in long
// double (the point is a convex combination of the poles, so the numerator's rounding is
// relative to max |P| whatever the weights).
BOOST_AUTO_TEST_CASE(weights_from_1e_minus_6_to_1e6) {
  std::mt19937 rng(1101);
  std::uniform_real_distribution<double> log_w(std::log(1e-6), std::log(1e6));
  std::uniform_real_distribution<double> unit(-1.0, 1.0), param(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int p = 2 + trial % 6;
    std::vector<Vec<3>> poles(static_cast<std::size_t>(p) + 1);
    std::vector<double> w(poles.size());
    for (std::size_t i = 0; i < poles.size(); ++i) {
      poles[i] = {10 * unit(rng), 10 * unit(rng), 10 * unit(rng)};
      w[i] = std::exp(log_w(rng));
    }
    w.front() = 1e-6;
    w.back() = 1e6;
    const Bezier<3> bz(poles, w);
    const BSpline<3> bs(p, bezier_knots(p), poles, w);
    const double size = test::pole_size(bs);
    for (int s = 0; s < 20; ++s) {
      const double t = param(rng);
      const Vec<3> ref = de_boor_reference(bs, t);  // on Bézier knots, de Boor is de Casteljau
      BOOST_TEST(finite(bz.evaluate(t)));
      BOOST_TEST(max_abs(bz.evaluate(t) - ref) <= 16 * eps * size);
      BOOST_TEST(max_abs(bs.evaluate(t) - ref) <= 16 * eps * size);
    }
  }
  // Several spans, weights spread over the whole range.
  std::vector<Vec<2>> poles;
  std::vector<double> w;
  for (int i = 0; i < 40; ++i) {
    poles.push_back({unit(rng), unit(rng)});
    w.push_back(std::exp(log_w(rng)));
  }
  const BSpline<2> c(3, uniform_cubic_knots(40), poles, w);
  for (int s = 0; s < 400; ++s) {
    const double t = 37.0 * param(rng);
    BOOST_TEST(max_abs(c.evaluate(t) - de_boor_reference(c, t)) <= 16 * eps * test::pole_size(c));
  }
  const auto tess = tessellate(c, TessellationOptions(1e-3));
  check_certified(tess, 1e-3);
}

// Degree 25 (poles in [-1, 1]^2, seed 2525): the B-spline on Bézier knots, the Bézier curve's
// de Casteljau and the long-double reference agree within 8 eps.
BOOST_AUTO_TEST_CASE(degree_25) {
  std::mt19937 rng(2525);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec<2>> poles(26);
  for (auto& p : poles) p = {unit(rng), unit(rng)};
  const Bezier<2> bz(poles);
  const BSpline<2> bs(25, bezier_knots(25), poles);
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const Vec<2> ref = de_boor_reference(bs, t);
    BOOST_TEST(max_abs(bs.evaluate(t) - bz.evaluate(t)) <= 8 * eps);
    BOOST_TEST(max_abs(bs.evaluate(t) - ref) <= 8 * eps);
  }
}

// 10^6 poles, degree 3, on a slow sine with noise (seed 1000000): 1000 random parameters match
// the long-double de Boor within 8 eps of the local poles' size, and the tessellation at
// tolerance 0.1 finishes, certified.
BOOST_AUTO_TEST_CASE(a_million_poles) {
  constexpr int n = 1'000'000;
  std::mt19937 rng(1000000);
  std::uniform_real_distribution<double> noise(-1e-4, 1e-4);
  std::vector<Vec<2>> poles(n);
  for (int i = 0; i < n; ++i) {
    const double x = i * 1e-3;
    poles[static_cast<std::size_t>(i)] = {x, std::sin(x) + noise(rng)};
  }
  const BSpline<2> c(3, uniform_cubic_knots(n), poles);
  const double end = n - 3;
  std::uniform_real_distribution<double> param(0.0, end);
  for (int s = 0; s < 1000; ++s) {
    const double t = param(rng);
    // De Boor's span search in the reference is linear; start it near t by a local copy.
    const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(t) - 3));
    const std::size_t count = std::min<std::size_t>(8, n - first);
    std::vector<Vec<2>> local(poles.begin() + static_cast<std::ptrdiff_t>(first),
                              poles.begin() + static_cast<std::ptrdiff_t>(first + count));
    std::vector<double> u(c.knots().begin() + static_cast<std::ptrdiff_t>(first),
                          c.knots().begin() + static_cast<std::ptrdiff_t>(first + count + 4));
    const BSpline<2> piece(3, u, local);  // unclamped, same spans: de_boor_reference needs span >= 3
    const Vec<2> ref = de_boor_reference(piece, t);
    const Vec<2> got = c.evaluate(t);
    double size = 0;
    for (const auto& p : local) size = std::max(size, max_abs(p));
    BOOST_TEST(max_abs(got - ref) <= 8 * eps * size, "t = " << t);
  }
  const auto tess = tessellate(c, TessellationOptions(0.1));
  check_certified(tess, 0.1);
  BOOST_TEST(tess.params.front() == 0.0);
  BOOST_TEST(tess.params.back() == end);
}

// All poles equal: every point is the pole (to 1 ulp), the derivatives are 0, and the
// tessellation is the two ends. Its certified bound is not 0 but chord_deviation's rounding
// allowance, 30 to 40 eps of the coordinates here: asserted within 64 eps.
BOOST_AUTO_TEST_CASE(zero_length_curves) {
  const Vec<2> q{3.25, -2.5};
  const BSpline<2> c(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, std::vector<Vec<2>>(5, q));
  for (int i = 0; i <= 20; ++i) {
    const auto d = c.derivatives(i / 20.0, 2);
    BOOST_TEST(max_abs(d[0] - q) <= eps * max_abs(q));
    BOOST_TEST(max_abs(d[1]) <= 16 * eps * max_abs(q));
    BOOST_TEST(max_abs(d[2]) <= 64 * eps * max_abs(q));
  }
  const auto tess = tessellate(c, TessellationOptions(1e-3));
  BOOST_TEST(tess.points.size() == 2u);
  for (const auto& p : tess.points) BOOST_TEST(max_abs(p - q) <= eps * max_abs(q));
  BOOST_TEST(tess.max_deviation <= 64 * eps * max_abs(q));
  const BSpline<3> rational(2, bezier_knots(2), std::vector<Vec<3>>(3, Vec<3>{1, 2, 3}), {1, 5, 1});
  const auto t3 = tessellate(rational, TessellationOptions(1e-3));
  BOOST_TEST(t3.points.size() == 2u);
  BOOST_TEST(t3.max_deviation <= 64 * eps * 3);
}

// castel's size limits (limits.hpp) are errors that name them, before any memory is taken.
BOOST_AUTO_TEST_CASE(limits_are_enforced_with_clear_errors) {
  using castel::test::error_message;
  std::vector<double> knots(27, 0.0);
  knots.resize(54, 1.0);
  const std::vector<Vec<2>> poles26(26, Vec<2>{1, 2}), poles27(27, Vec<2>{1, 2});
  BOOST_TEST(error_message([&] { BSpline<2>(25, std::vector<double>(knots.begin() + 1, knots.end() - 1), poles26); }) ==
             "no castel::Error");  // degree 25 is allowed
  BOOST_TEST(error_message([&] { BSpline<2>(26, knots, poles27); }) ==
             "degree = 26 exceeds castel's largest degree, 25 (OCCT's too)");
  BOOST_TEST(error_message([&] { Bezier<2>{poles27}; }) == "degree = 26 exceeds castel's largest degree, 25 (OCCT's too)");
  BOOST_TEST(error_message([&] { Bezier<2>{poles26}; }) == "no castel::Error");
  BOOST_TEST(error_message([] { check_pole_count(max_poles + 1); }) == "poles: 10000001 exceed castel's limit of 10000000 per curve");
  BOOST_TEST(error_message([] { check_pole_count(max_poles); }) == "no castel::Error");
  std::vector<double> nodes(max_lagrange_nodes + 1);
  for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i] = static_cast<double>(i);
  BOOST_TEST(error_message([&] { Lagrange<2>(nodes, std::vector<Vec<2>>(nodes.size(), Vec<2>{0, 0})); }) ==
             "nodes: 10001 exceed castel's limit of 10000 for a Lagrange interpolant (its weights cost O(n^2)); "
             "interpolate with a spline instead");
}

// Found by fuzz_kernel_constructors (fuzz/crashers/kernel_constructors/).
BOOST_AUTO_TEST_CASE(fuzzer_findings_stay_fixed) {
  using castel::test::error_message;
  // A huge x must not cost z its digits: each coordinate is scaled on its own.
  const BSpline<3> wide(1, {0, 0, 1, 1}, {Vec<3>{1e300, 0, -1e-20}, Vec<3>{-1e-20, 0, -1e-20}});
  BOOST_TEST(wide.evaluate(0.5)[2] == -1e-20);
  const BSpline<3> wider(1, {0, 0, 1, 1}, {Vec<3>{1e200, 0, -9.1e-132}, Vec<3>{0, 0, -9.1e-132}});
  BOOST_TEST(wider.evaluate(0.25)[2] == -9.1e-132);
  // Weights outside [1e-100, 1e100] are refused; 1e-100 and 1e100 together evaluate finitely
  // (points everywhere; derivatives where they are finite: at the ends the k-th is of the
  // order of the weight ratio 1e200 to the k, beyond the doubles).
  const std::vector<Vec<2>> arc{{1, 0}, {1, 1}, {0, 1}};
  BOOST_TEST(error_message([&] { Bezier<2>(arc, {1, 1.0081827516217393e-308, 1e-309}); }) ==
             "weights[1] = 1.0081827516217393e-308 is outside castel's range [1e-100, 1e100]; scale every weight "
             "by one factor, which leaves the curve unchanged");
  const Bezier<2> extreme(arc, {1e-100, 1e100, 1e-100});
  for (double t : {0.0, 1e-3, 0.5, 1.0})
    for (int c = 0; c < 2; ++c) BOOST_TEST(std::isfinite(extreme.evaluate(t)[c]), "t = " << t);
  for (const auto& d : extreme.derivatives(0.5, 2))
    for (int c = 0; c < 2; ++c) BOOST_TEST(std::isfinite(d[c]));
  // Nodes clustered in [-26, 58] and one at 4080.25: inside the domain the second
  // barycentric formula cancelled to noise and reported an overflow. The exact value
  // (rational arithmetic, y0 L0(t)) is 337071215243538.56.
  std::vector<Vec<3>> values(9, Vec<3>{0, 0, 0});
  values[0] = {0.16796875, 0, 0};
  const Lagrange<3> spread({6, 48, 58, 1, 8, 37, -26, 4080.25, 0.35546875}, values);
  BOOST_TEST(spread.evaluate(2540.40625)[0] == 337071215243538.56, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(spread.derivatives(2540.40625, 1)[1][0] == 716650442911.8035, boost::test_tools::tolerance(1e-2));
  // A middle weight 1e40 times the others: the end point lost y (it was (2, 0)), as the
  // compensated step's error term cancelled against the heavy pole's. Exact values by
  // rational arithmetic on the same doubles: (3, 0.4) at t = 5e-41, where the middle and
  // the first pole weigh the same, and (7/3, 11/30) at 1e-40.
  const Bezier<2> heavy({Vec<2>{5, 0.5}, Vec<2>{1, 0.3}, Vec<2>{2, 0.5}}, {1, 1e40, 1});
  BOOST_TEST((heavy.evaluate(1.0) == Vec<2>{2, 0.5}));
  BOOST_TEST((heavy.derivatives(1.0, 2)[0] == Vec<2>{2, 0.5}));
  BOOST_TEST((heavy.evaluate(0.0) == Vec<2>{5, 0.5}));
  BOOST_TEST((heavy.evaluate(5e-41) == Vec<2>{3, 0.40000000000000002}));
  BOOST_TEST((heavy.evaluate(1e-40) == Vec<2>{2.3333333333333335, 0.36666666666666664}));
}
