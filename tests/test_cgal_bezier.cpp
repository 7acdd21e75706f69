#include <boost/test/unit_test.hpp>

// The kernel's Bézier evaluators against castel::cgal's exact reference (the double poles,
// weights and t replayed as exact rationals, the result rounded once), and the reference
// against CGAL's own Arr_Bezier_curve_traits_2.

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/cgal/exact_bezier.hpp"
#include "castel/error.hpp"
#include "support.hpp"

using castel::Bezier;
using castel::Vec;

namespace {

constexpr int max_degree = 20;
constexpr int curves_per_degree = 8;
constexpr int params_per_curve = 24;
constexpr int max_order = 3;

template <int D>
double max_abs_diff(const Vec<D>& a, const Vec<D>& b) {
  return castel::max_abs(a - b);
}

std::vector<double> random_parameters(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> t = {0.0, 1.0, 0.5, 1e-9, 1.0 - 1e-9};
  while (static_cast<int>(t.size()) < params_per_curve) t.push_back(u(rng));
  return t;
}

/// Worst errors, in ulps (DBL_EPSILON units) of the scale each is measured against, and
/// the worst point error as a fraction of its degree-dependent bound (see point_bound).
struct Worst {
  double evaluate = 0, bernstein = 0, deriv_point = 0;
  double deriv[max_order + 1] = {0, 0, 0, 0};
  double point_vs_bound = 0;
};

std::string report(const std::string& what, const Worst& w) {
  std::ostringstream os;
  os.precision(3);
  os << what << ": evaluate " << w.evaluate << ", evaluate_bernstein " << w.bernstein
     << ", derivatives d0 " << w.deriv_point << ", d1 " << w.deriv[1] << ", d2 " << w.deriv[2]
     << ", d3 " << w.deriv[3] << " ulps; worst point error = " << w.point_vs_bound
     << " of its bound";
  return os.str();
}

// Tolerances (u = DBL_EPSILON / 2, "ulp" below = DBL_EPSILON * size, size = max |pole|).
// Points, polynomial: one de Casteljau level computes fl(fl(s a) + fl(t b)) with
// s = fl(1 - t) = (1 - t)(1 + d0); against (1 - t) a + t b that is at most 3u * size, and
// the levels are convex combinations, so n levels give 3 n u size = 1.5 n ulps; the exact
// reference adds its own 1/2 ulp rounding: bound 1.5 n + 1 ulps (31 at degree 20; the
// worst seen is about 13, at high degree, because fl(1 - t) makes each level slightly
// non-affine on polygons away from the origin). The Bernstein form is held to the same
// bound (seen: under 5). Rational: the homogeneous components are bounded by max w * size
// and max w, and the quotient by w(t) >= min w, so the bound doubles and scales with the
// weight ratio max w / min w. Derivatives come from forward differences and, for rational
// curves, the quotient rule (one more ratio per order); they are measured against the size
// the derivative can reach, size * ratio^(j+1) * 2^j n (n-1) ... (n-j+1), and held to
// 32 ulps of that (seen: about 6 for polynomial curves, 3 for rational ones).
// point_bound is in ulps of size * ratio (the unit of measure), so the ratio is not in it.
double point_bound(int degree, bool rational) {
  const double polynomial = 1.5 * degree + 1.0;
  return rational ? 2.0 * polynomial : polynomial;
}
constexpr double derivative_ulps = 32;

/// Runs every method on random curves of degrees 1..20 against the exact reference.
/// Points are measured in ulps of size * ratio (ratio = max w / min w, 1 when polynomial),
/// and as a fraction of point_bound;
/// derivative j in ulps of size * ratio^(j+1) * n (n-1) ... (n-j+1) * 2^j, a bound of the
/// size the derivative itself can reach.
template <int D>
Worst measure(std::mt19937& rng, bool rational) {
  Worst worst;
  for (int n = 1; n <= max_degree; ++n)
    for (int c = 0; c < curves_per_degree; ++c) {
      const Bezier<D> b = castel::test::random_scaled_bezier<D>(rng, n, rational);
      const double ratio = castel::test::weight_ratio(b.weights());
      const double unit = castel::test::pole_size(b) * ratio * DBL_EPSILON;
      for (double t : random_parameters(rng)) {
        const std::vector<Vec<D>> exact = castel::cgal::exact_derivatives(b, t, max_order);
        BOOST_REQUIRE(bool(castel::cgal::exact_point(b, t) == exact[0]));
        const double e_eval = max_abs_diff(b.evaluate(t), exact[0]) / unit;
        const double e_bern = max_abs_diff(b.evaluate_bernstein(t), exact[0]) / unit;
        const std::vector<Vec<D>> d = b.derivatives(t, max_order);
        BOOST_REQUIRE_EQUAL(d.size(), exact.size());
        const double e_d0 = max_abs_diff(d[0], exact[0]) / unit;
        worst.evaluate = std::max(worst.evaluate, e_eval);
        worst.bernstein = std::max(worst.bernstein, e_bern);
        worst.deriv_point = std::max(worst.deriv_point, e_d0);
        worst.point_vs_bound = std::max(worst.point_vs_bound,
                                        std::max({e_eval, e_bern, e_d0}) /
                                            point_bound(n, rational));
        double scale = unit;
        for (int j = 1; j <= max_order; ++j) {
          scale *= 2.0 * std::max(n - j + 1, 1) * ratio;
          worst.deriv[j] = std::max(worst.deriv[j], max_abs_diff(d[j], exact[j]) / scale);
        }
      }
    }
  return worst;
}

template <int D>
void check(bool rational) {
  std::mt19937 rng(rational ? 20260613u + D : 20261213u + D);
  const Worst w = measure<D>(rng, rational);
  BOOST_TEST_MESSAGE(report(std::to_string(D) + "D " + (rational ? "rational" : "polynomial"),
                            w));
  BOOST_TEST(w.point_vs_bound <= 1.0);
  for (int j = 1; j <= max_order; ++j) BOOST_TEST(w.deriv[j] <= derivative_ulps);
}

}  // namespace

BOOST_AUTO_TEST_CASE(polynomial_2d) { check<2>(false); }
BOOST_AUTO_TEST_CASE(polynomial_3d) { check<3>(false); }
BOOST_AUTO_TEST_CASE(rational_2d) { check<2>(true); }
BOOST_AUTO_TEST_CASE(rational_3d) { check<3>(true); }

// The reference and CGAL's arrangement traits (de Casteljau and its own polynomial form over
// CORE rationals) are both exact, so after the one rounding they must be bit-equal.
BOOST_AUTO_TEST_CASE(reference_matches_arrangement_traits) {
  std::mt19937 rng(7u);
  int compared = 0;
  for (int n = 1; n <= max_degree; ++n)
    for (int c = 0; c < 2; ++c) {
      const Bezier<2> b = castel::test::random_scaled_bezier<2>(rng, n, false);
      std::vector<double> ts = random_parameters(rng);
      ts.resize(8);
      for (double t : ts) {
        const Vec<2> ref = castel::cgal::exact_point(b, t);
        const Vec<2> arr = castel::cgal::cgal_arrangement_point(b, t);
        BOOST_TEST(ref[0] == arr[0]);
        BOOST_TEST(ref[1] == arr[1]);
        ++compared;
      }
    }
  BOOST_TEST_MESSAGE("exact reference == Arr_Bezier_curve_traits_2 on " << compared
                                                                         << " points");
}

// Notes §2.2: (0,0), (1,2), (3,3), (4,0) at t = 1/3 is exactly (34/27, 14/9). A quotient of
// two doubles is correctly rounded by IEEE 754, so 34.0 / 27.0 is the double nearest 34/27.
BOOST_AUTO_TEST_CASE(published_exact_value) {
  const Bezier<2> b({{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 0}}});
  const Vec<2> expected{{34.0 / 27.0, 14.0 / 9.0}};
  const Vec<2> ref = castel::cgal::exact_point(b, 1, 3);
  const Vec<2> arr = castel::cgal::cgal_arrangement_point(b, 1, 3);
  BOOST_TEST(ref[0] == expected[0]);
  BOOST_TEST(ref[1] == expected[1]);
  BOOST_TEST(arr[0] == expected[0]);
  BOOST_TEST(arr[1] == expected[1]);
  // The double t = 1/3 is not 1/3 (it is 1/3 - 2^-54/3); at that t both paths still agree.
  const Vec<2> ref_t = castel::cgal::exact_point(b, 1.0 / 3.0);
  const Vec<2> arr_t = castel::cgal::cgal_arrangement_point(b, 1.0 / 3.0);
  BOOST_TEST(ref_t[0] == arr_t[0]);
  BOOST_TEST(ref_t[1] == arr_t[1]);
  // Derivatives of this cubic at 1/3, exactly: X' = -6t^2 + 6t + 3 = 13/3, X'' = -12t + 6 = 2,
  // X''' = -12; Y = 6t - 3t^2 - 3t^3 (Y' = 6 - 6t - 9t^2 = 3, Y'' = -6 - 18t = -12, Y''' = -18).
  const std::vector<Vec<2>> d = castel::cgal::exact_derivatives(b, 1, 3, 4);
  BOOST_TEST(d[1][0] == 13.0 / 3.0);
  BOOST_TEST(d[1][1] == 3.0);
  BOOST_TEST(d[2][0] == 2.0);
  BOOST_TEST(d[2][1] == -12.0);
  BOOST_TEST(d[3][0] == -12.0);
  BOOST_TEST(d[3][1] == -18.0);
  BOOST_TEST(d[4][0] == 0.0);
  BOOST_TEST(d[4][1] == 0.0);
}

// A rational check with a known exact value: the quarter circle (1,0), (1,1), (0,1) with
// weights 1, 1/sqrt2 ... is not exact in doubles, so use weights 1, 1, 2 whose value at
// t = 1/2 is ((1 + 2 + 0) / (1 + 2 + 2), (0 + 2 + 2) / 5) = (3/5, 4/5).
BOOST_AUTO_TEST_CASE(rational_exact_value) {
  const Bezier<2> b({{{1, 0}}, {{1, 1}}, {{0, 1}}}, {1, 1, 2});
  const Vec<2> p = castel::cgal::exact_point(b, 0.5);
  BOOST_TEST(p[0] == 3.0 / 5.0);
  BOOST_TEST(p[1] == 4.0 / 5.0);
}

BOOST_AUTO_TEST_CASE(rejects_bad_input) {
  const Bezier<2> poly({{{0, 0}}, {{1, 2}}, {{3, 3}}});
  const Bezier<2> rat({{{0, 0}}, {{1, 2}}, {{3, 3}}}, {1, 2, 1});
  BOOST_CHECK_THROW(castel::cgal::cgal_arrangement_point(rat, 0.5), castel::Error);
  BOOST_CHECK_THROW(castel::cgal::exact_point(poly, 1.5), castel::Error);
  BOOST_CHECK_THROW(castel::cgal::exact_point(poly, -0.0 - 1e-300), castel::Error);
  BOOST_CHECK_THROW(castel::cgal::exact_point(poly, std::nan("")), castel::Error);
  BOOST_CHECK_THROW(castel::cgal::cgal_arrangement_point(poly, 2.0), castel::Error);
  BOOST_CHECK_THROW(castel::cgal::exact_derivatives(poly, 0.5, -1), castel::Error);
  BOOST_CHECK_THROW(castel::cgal::exact_point(poly, 4, 3), castel::Error);
}
