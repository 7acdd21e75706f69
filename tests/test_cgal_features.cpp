#include <boost/test/unit_test.hpp>

// castel::cgal's exact inflections and curvature extrema (exact polynomials, exact real roots
// by CGAL's Algebraic_kernel_d_1, each root rounded once) on closed-form cases, and as the
// yardstick for the kernel's finders (castel/curve_features.hpp) on random curves.

#include <algorithm>
#include <array>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <random>
#include <utility>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/cgal/exact_features.hpp"
#include "castel/curve_features.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

using castel::Bezier;
using castel::BSpline;
using castel::Vec2;
using castel::cgal::exact_curvature_extrema;
using castel::cgal::exact_inflections;

namespace {

using Params = std::vector<double>;

/// A random planar B-spline of degree p (test::random_bspline): 1..4 non-empty spans,
/// interior knots of multiplicity 1..p (C0 at p) or now and then p + 1 (a break), clamped or
/// not; short dyadic knots above degree 10, to keep the exact coefficients short.
BSpline<2> random_bspline(std::mt19937& rng, int p, bool rational) {
  castel::test::RandomBSpline o;
  o.rational = rational;
  o.knots = castel::test::RandomBSpline::Knots::dyadic_above_degree_10;
  o.breaks = true;
  return castel::test::random_bspline<2>(rng, p, o);
}

/// The largest distance between kernel and exact in units in the last place of the exact
/// value; -1 when the counts differ.
double ulps_apart(const Params& kernel, const Params& exact) {
  if (kernel.size() != exact.size()) return -1;
  double worst = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double ulp = std::nextafter(std::fabs(exact[i]), INFINITY) - std::fabs(exact[i]);
    worst = std::max(worst, std::fabs(kernel[i] - exact[i]) / ulp);
  }
  return worst;
}

/// Same count, each within `tolerance` (the kernel's default: 1e-14 of the domain length).
void check_agree(const Params& kernel, const Params& exact, double tolerance) {
  BOOST_TEST_REQUIRE(kernel.size() == exact.size());
  for (std::size_t i = 0; i < exact.size(); ++i)
    BOOST_TEST(std::fabs(kernel[i] - exact[i]) <= tolerance,
               std::setprecision(17) << "root " << i << " of " << exact.size() << ": kernel "
               << kernel[i] << ", exact " << exact[i] << ", apart " << std::fabs(kernel[i] - exact[i]) / tolerance << " tolerances");
}

}  // namespace

// The symmetric S (0,0) (1,1) (2,-1) (3,0): C(1 - u) = (3, 0) - C(u) rotated by pi, so
// x'y'' - y'x'' is odd about u = 1/2: one inflection there, exactly.
BOOST_AUTO_TEST_CASE(symmetric_s_inflection) {
  const Bezier<2> s({Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, -1}}, Vec2{{3, 0}}});
  BOOST_TEST(exact_inflections(s) == Params{0.5}, boost::test_tools::per_element());
  BOOST_TEST(castel::inflections(s) == Params{0.5}, boost::test_tools::per_element());
}

// The parabola y = x^2 over x in [-1, 1]: poles (-1, 1) (0, -1) (1, 1). kappa is largest at
// the vertex, u = 1/2, and monotone on each side; no inflection.
BOOST_AUTO_TEST_CASE(parabola_vertex) {
  const Bezier<2> parabola({Vec2{{-1, 1}}, Vec2{{0, -1}}, Vec2{{1, 1}}});
  BOOST_TEST(exact_curvature_extrema(parabola) == Params{0.5}, boost::test_tools::per_element());
  BOOST_TEST(exact_inflections(parabola).empty());
}

// (0,0) (1,2) (2,-1) (4,1): x'y'' - y'x'' = 18 (5u^2 + 8u - 5) (by hand or sympy), whose root
// in (0, 1) is u = (sqrt(41) - 4) / 5 = 0.480624847486569737...: irrational, so the exact
// answer is its nearest double, here the long double closed form rounded once (64-bit
// significand: far from a rounding tie at 53 bits unless the root is within 2^-64 of one).
BOOST_AUTO_TEST_CASE(irrational_inflection) {
  const Bezier<2> c({Vec2{{0, 0}}, Vec2{{1, 2}}, Vec2{{2, -1}}, Vec2{{4, 1}}});
  const long double root = (std::sqrt(41.0L) - 4.0L) / 5.0L;
  const auto r = exact_inflections(c);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(r[0] == static_cast<double>(root));
  BOOST_TEST(std::fabs(r[0] - 0.48062484748656973730) <= 1e-16);
  check_agree(castel::inflections(c), r, 1e-14);
}

// The ordinary cusp (3t^2, t^3), t = 2u - 1 in [-1, 1]: poles (3,-1) (-1,1) (-1,-1) (3,1)
// (blossoms of 3t^2 and t^3). x'y'' - y'x'' = 18t^2 keeps its sign: no inflection.
// N = -648 t^3 (1 + t^2) changes sign at t = 0 (|kappa| -> inf): one extremum at u = 1/2.
BOOST_AUTO_TEST_CASE(ordinary_cusp) {
  const Bezier<2> cusp({Vec2{{3, -1}}, Vec2{{-1, 1}}, Vec2{{-1, -1}}, Vec2{{3, 1}}});
  BOOST_TEST(exact_inflections(cusp).empty());
  BOOST_TEST(exact_curvature_extrema(cusp) == Params{0.5}, boost::test_tools::per_element());
  // The kernel: a triple root, its accurate sign reliable to about eps^(2/3) (curve_features.hpp;
  // seen: 1.2e-15 off).
  const auto r = castel::curvature_extrema(cusp);
  BOOST_TEST_REQUIRE(r.size() == 1u);
  BOOST_TEST(std::fabs(r[0] - 0.5) <= std::cbrt(DBL_EPSILON * DBL_EPSILON));
}

// A line with uneven pole spacing (speed not constant, kappa 0) and an exact circular arc:
// poles (-1, 0) (0, 3/4) (1, 0) with weights 5 4 5, an isosceles control triangle with base
// angle a, tan a = 3/4, and w1 / sqrt(w0 w2) = 4/5 = cos a (Farin, "Curves and Surfaces for
// CAGD", the rational quadratic circle). Both polynomials vanish identically: no feature.
BOOST_AUTO_TEST_CASE(line_and_circular_arc) {
  const Bezier<2> line({Vec2{{0, 0}}, Vec2{{1, 2}}, Vec2{{1.5, 3}}, Vec2{{4, 8}}});
  BOOST_TEST(exact_inflections(line).empty());
  BOOST_TEST(exact_curvature_extrema(line).empty());
  const Bezier<2> arc({Vec2{{-1, 0}}, Vec2{{0, 0.75}}, Vec2{{1, 0}}}, {5, 4, 5});
  BOOST_TEST(exact_inflections(arc).empty());
  BOOST_TEST(exact_curvature_extrema(arc).empty());
  BOOST_TEST(castel::inflections(arc).empty());
  BOOST_TEST(castel::curvature_extrema(arc).empty());
  // A Bézier curve's ends are never reported, though the parabola's sign differs there
  // from nothing: over x in [0, 1] its vertex is the start.
  const Bezier<2> half({Vec2{{0, 0}}, Vec2{{0.5, 0}}, Vec2{{1, 1}}});
  BOOST_TEST(exact_curvature_extrema(half).empty());
}

// A C1 quadratic B-spline turning right then left (curve_features' test): x'y'' - y'x'' is
// -1 on [0, 1] and +1 on [1, 2], so the sign changes at the C1 knot 1 without a root. With a
// straight piece in between, the change is reported where the straight part starts.
BOOST_AUTO_TEST_CASE(sign_change_at_a_c1_knot) {
  const BSpline<2> c1(2, {0, 0, 0, 1, 2, 2, 2},
                      {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, 0}}, Vec2{{3, 1}}});
  BOOST_TEST(exact_inflections(c1) == Params{1.0}, boost::test_tools::per_element());
  BOOST_TEST(castel::inflections(c1) == Params{1.0}, boost::test_tools::per_element());
  for (double end_y : {-1.0, 1.0}) {
    const std::vector<castel::BezierPiece<2>> pieces{
        {Bezier<2>({Vec2{{-1, 1}}, Vec2{{-0.5, 0}}, Vec2{{0, 0}}}), 0, 1},
        {Bezier<2>({Vec2{{0, 0}}, Vec2{{0.5, 0}}, Vec2{{1, 0}}}), 1, 2},
        {Bezier<2>({Vec2{{1, 0}}, Vec2{{1.5, 0}}, Vec2{{2, end_y}}}), 2, 3}};
    const auto r = exact_inflections(castel::from_bezier_pieces(pieces));
    BOOST_TEST(r == (end_y < 0 ? Params{1.0} : Params{}), boost::test_tools::per_element());
  }
}

// Degree 1 and zero-length curves have none; a periodic curve's seam counts as a knot
// (curve_features' periodic test: the reflex vertex of the polygon at Q[1] puts the changes
// at the seam 0 and at 1; rotated to Q[0], at 3 and at the seam 4, reported as 0).
BOOST_AUTO_TEST_CASE(degenerate_and_periodic) {
  const Bezier<2> segment({Vec2{{0, 0}}, Vec2{{1, 1}}});
  BOOST_TEST(exact_inflections(segment).empty());
  BOOST_TEST(exact_curvature_extrema(segment).empty());
  const std::vector<Vec2> q{{{-1, -1}}, {{0.2, 0.6}}, {{1, 1}}, {{-1, 1}}};
  const BSpline<2> polyline(1, {0, 0, 1, 2, 2}, {q[0], q[1], q[2]});
  BOOST_TEST(exact_inflections(polyline).empty());
  BOOST_TEST(exact_curvature_extrema(polyline).empty());
  for (bool rational : {false, true}) {
    const std::vector<double> w = rational ? std::vector<double>{1, 2, 3, 4} : std::vector<double>{};
    const Bezier<2> point(std::vector<Vec2>(4, Vec2{{1.5, -2}}), w);
    BOOST_TEST(exact_inflections(point).empty());
    BOOST_TEST(exact_curvature_extrema(point).empty());
    const BSpline<2> still(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, std::vector<Vec2>(5, Vec2{{7, 7}}));
    BOOST_TEST(exact_inflections(still).empty());
    BOOST_TEST(exact_curvature_extrema(still).empty());
  }
  const std::vector<double> knots{-2, -1, 0, 1, 2, 3, 4, 5, 6};
  for (int shift : {0, 1}) {
    std::vector<Vec2> poles;
    for (int i = 0; i < 6; ++i) poles.push_back(q[static_cast<std::size_t>((i + shift) % 4)]);
    const BSpline<2> c(2, knots, poles, {}, true);
    const Params expected{0.0, shift == 0 ? 1.0 : 3.0};
    BOOST_TEST(exact_inflections(c) == expected, boost::test_tools::per_element());
    check_agree(castel::inflections(c), exact_inflections(c), 0.0);
    check_agree(castel::curvature_extrema(c), exact_curvature_extrema(c), 4e-14);
  }
}

// The kernel's finders against the exact ones on random curves (fixed seed), degrees 2..25,
// polynomial and rational, Bézier and B-spline with multiple knots, computed once for the two
// cases below.
struct Comparison {
  struct Pair {
    Params kernel, exact;
    double tolerance;  // the kernel's default, 1e-14 of the domain length
    int degree;
    const char* what;
  };
  std::vector<Pair> pairs;
  // Seconds, by degree, for polynomial [0] and rational [1] curves.
  std::array<std::vector<double>, 2> slowest_inflection, slowest_extremum;
};

const Comparison& random_comparison() {
  static const Comparison c = [] {
    Comparison r;
    for (int k : {0, 1}) {
      r.slowest_inflection[static_cast<std::size_t>(k)].assign(26, 0.0);
      r.slowest_extremum[static_cast<std::size_t>(k)].assign(26, 0.0);
    }
    std::mt19937 rng(20260510);
    const auto seconds = [](auto start) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    for (int degree = 2; degree <= 25; ++degree) {
      const auto D = static_cast<std::size_t>(degree);
      for (int trial = 0; trial < 4; ++trial) {
        const bool rational = trial % 2 == 1;
        auto& slowest_inflection = r.slowest_inflection[rational ? 1 : 0];
        auto& slowest_extremum = r.slowest_extremum[rational ? 1 : 0];
        const auto compare = [&](const auto& curve, double length, const char* kind) {
          auto start = std::chrono::steady_clock::now();
          Params inflections = exact_inflections(curve);
          slowest_inflection[D] = std::max(slowest_inflection[D], seconds(start));
          start = std::chrono::steady_clock::now();
          Params extrema = exact_curvature_extrema(curve);
          slowest_extremum[D] = std::max(slowest_extremum[D], seconds(start));
          r.pairs.push_back({castel::inflections(curve), std::move(inflections), 1e-14 * length,
                             degree, kind});
          r.pairs.push_back({castel::curvature_extrema(curve), std::move(extrema),
                             1e-14 * length, degree, kind});
        };
        compare(castel::test::random_scaled_bezier<2>(rng, degree, rational), 1.0,
                rational ? "rational Bezier" : "Bezier");
        const BSpline<2> b = random_bspline(rng, degree, rational);
        compare(b, b.domain().length(), rational ? "rational B-spline" : "B-spline");
      }
    }
    return r;
  }();
  return c;
}

// Same count on every curve. The worst distance (in ulps and in tolerances) and the slowest
// exact computation by degree are reported, not asserted. This found a miss (curve pair 319,
// near_cusp_extremum_of_a_rational_piece below), mended by forming the Bernstein
// coefficients in double-double.
BOOST_AUTO_TEST_CASE(kernel_counts_match_exact) {
  const Comparison& c = random_comparison();
  int roots = 0;
  std::vector<double> worst(26, 0.0);  // in tolerances, by degree
  double worst_ulps = 0;
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    const auto& p = c.pairs[k];
    BOOST_TEST(p.kernel.size() == p.exact.size(),
               "curve pair " << k << ", degree " << p.degree << " " << p.what);
    roots += static_cast<int>(p.exact.size());
    worst_ulps = std::max(worst_ulps, ulps_apart(p.kernel, p.exact));
    if (p.kernel.size() == p.exact.size())
      for (std::size_t i = 0; i < p.exact.size(); ++i)
        worst[static_cast<std::size_t>(p.degree)] =
            std::max(worst[static_cast<std::size_t>(p.degree)],
                     std::fabs(p.kernel[i] - p.exact[i]) / p.tolerance);
  }
  for (std::size_t d = 2; d <= 25; ++d)
    BOOST_TEST_MESSAGE("degree " << d << ": kernel within " << worst[d]
                       << " tolerances; slowest exact (polynomial, rational): inflections "
                       << c.slowest_inflection[0][d] << ", " << c.slowest_inflection[1][d]
                       << " s; curvature extrema " << c.slowest_extremum[0][d] << ", "
                       << c.slowest_extremum[1][d] << " s");
  BOOST_TEST_MESSAGE(c.pairs.size() / 2 << " curves, " << roots << " exact roots; kernel within "
                     << worst_ulps << " ulps");
  BOOST_TEST(roots > 1000);  // the comparison sees real roots
}

// Each kernel parameter within the kernel's documented default tolerance, 1e-14 of the
// domain length, of the exact one. This found 123 of the 2570 roots of this seed (with the
// suite's earlier B-spline generator) beyond it
// (121 curvature extrema, 2 inflections, from degree 6; rational B-splines of degree 15 to 22
// by up to 1e-2 in t) while the kernel bisected on Bernstein coefficients formed in doubles;
// it now refines each root on the signs of its function computed from the curve's
// double-double derivatives, and all are within the tolerance.
BOOST_AUTO_TEST_CASE(kernel_within_its_tolerance) {
  const Comparison& c = random_comparison();
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    const auto& p = c.pairs[k];
    if (p.kernel.size() != p.exact.size()) continue;  // kernel_counts_match_exact says so
    BOOST_TEST_CONTEXT("curve pair " << k << ", degree " << p.degree << " " << p.what)
    check_agree(p.kernel, p.exact, p.tolerance);
  }
}

// The first miss of kernel_within_its_tolerance (seed 20260510 with the suite's earlier
// B-spline generator, degree 9, trial 0): a
// polynomial Bézier curve of degree 9 whose N (degree 30) has six simple roots in (0, 1).
// The exact ones were checked independently: sympy 1.14, Poly(N).intervals(eps=2^-70) on
// the exact rationals of these doubles, gives the same six doubles. The kernel's third was
// 5.5e-12 (553 tolerances) away before it refined on accurate signs.
BOOST_AUTO_TEST_CASE(bezier_degree_9_reproducer) {
  const Bezier<2> c({
      Vec2{{-0x1.b3b1e431e8136p+0, -0x1.2ef6c049c93fcp+1}},
      Vec2{{-0x1.b4b27434aeca6p+0, -0x1.3c3495833aebp+0}},
      Vec2{{-0x1.13bd39b68970ap+1, -0x1.52f6aa3e5cae4p+0}},
      Vec2{{-0x1.33fd2710de68fp+0, -0x1.2f7cb34fee2aep+1}},
      Vec2{{-0x1.39cec85f68ddep+1, -0x1.493313aa2372bp-1}},
      Vec2{{-0x1.83751ac4b158bp+0, -0x1.eb9262652f07cp+0}},
      Vec2{{-0x1.b85b8756cddb2p+0, -0x1.9a25adb2091fep+0}},
      Vec2{{-0x1.fed9d9662b50ap+0, -0x1.cdc5f7aa9811cp+0}},
      Vec2{{-0x1.4ae21b93c1e4ep+1, -0x1.148be422c92bp+1}},
      Vec2{{-0x1.200f56633379ep+1, -0x1.31c8b5adacb22p+1}}});
  const Params sympy{0.04131423638983943, 0.2600524945073524, 0.31301936262370167,
                     0.4180081626272196,  0.5790228359848762, 0.9572724805500618};
  const Params exact = exact_curvature_extrema(c);
  BOOST_TEST(exact == sympy, boost::test_tools::per_element());
  const Params kernel = castel::curvature_extrema(c);
  BOOST_TEST_REQUIRE(kernel.size() == 6u);
  for (std::size_t i = 0; i < 6; ++i) BOOST_TEST(std::fabs(kernel[i] - exact[i]) <= 1e-14);  // its tolerance
}

// The miss of kernel_counts_match_exact: the last Bézier piece, over [3.8515625, 3.953125],
// of its rational B-spline of degree 21 (weights 0.77 .. 1.28 on the piece, so not the weight
// ratio that curve_features.hpp states as its known limit). Near t = 0.86 the curve almost
// has a cusp (|C'| = 0.025 there, 11 at t = 0) and |kappa| peaks at about 720: a simple,
// well separated extremum, and N, of degree 8p - 6 = 162 in the rational bracket, is tiny
// there beside its coefficients' magnitudes. CGAL finds 5 extrema; the kernel found the first
// 4 while it formed the Bernstein coefficients in doubles, and all 5 since double-double.
BOOST_AUTO_TEST_CASE(near_cusp_extremum_of_a_rational_piece) {
  const std::vector<std::pair<Vec2, double>> pw{
      {Vec2{{0x1.4b5995be71bcp-2, 0x1.d1aefbac6aa7ap-2}}, 0x1.8806c55cdb1f8p-1},
      {Vec2{{0x1.c78588792b498p-3, 0x1.d4c9d9dc01b6ap-1}}, 0x1.bb8c365195e79p-1},
      {Vec2{{0x1.21496ed62ae37p-2, 0x1.beb622531a1d5p-1}}, 0x1.cb6f2878174ap-1},
      {Vec2{{0x1.471baf828ae64p-2, 0x1.ae67b704c3963p-1}}, 0x1.c33cca4df2e3ap-1},
      {Vec2{{0x1.5ca28fd9f755ap-2, 0x1.a2ac1edbf767dp-1}}, 0x1.b6c361cd13d03p-1},
      {Vec2{{0x1.647873e6d33b9p-2, 0x1.9ba3c62938a79p-1}}, 0x1.af8aa221c4facp-1},
      {Vec2{{0x1.61620cb8a340cp-2, 0x1.992572cdcef46p-1}}, 0x1.b11155f0ca7aep-1},
      {Vec2{{0x1.5715061f9acbp-2, 0x1.9a56e61936f29p-1}}, 0x1.bb7ed5c19edecp-1},
      {Vec2{{0x1.496016b5a545fp-2, 0x1.9df25103afb8fp-1}}, 0x1.cd4f1489e8773p-1},
      {Vec2{{0x1.3b3bf9e166327p-2, 0x1.a2ba6f7e95d18p-1}}, 0x1.e4541073d6a04p-1},
      {Vec2{{0x1.2e7779aa78388p-2, 0x1.a7c1f73e972afp-1}}, 0x1.fe4978a7150fep-1},
      {Vec2{{0x1.23e55a72eeebap-2, 0x1.ac780bf7acdf7p-1}}, 0x1.0c917bdbfc45cp+0},
      {Vec2{{0x1.1bb5729514d7dp-2, 0x1.b0949ec0a1a25p-1}}, 0x1.1997e3adefc63p+0},
      {Vec2{{0x1.15c1e8402b4acp-2, 0x1.b3fe4e3b86973p-1}}, 0x1.259273f33fe99p+0},
      {Vec2{{0x1.11c1703473e9dp-2, 0x1.b6b579d02c086p-1}}, 0x1.300c8f0ad52b6p+0},
      {Vec2{{0x1.0f62acd0b301p-2, 0x1.b8c6a9c5d46c7p-1}}, 0x1.38bcdbf3958e4p+0},
      {Vec2{{0x1.0e58e778a7acap-2, 0x1.ba42c72ff9e18p-1}}, 0x1.3f7e3079dbcbcp+0},
      {Vec2{{0x1.0e60bd925ccdep-2, 0x1.bb3b1620cdc4fp-1}}, 0x1.444844ff4ad76p+0},
      {Vec2{{0x1.0f40de7a70adap-2, 0x1.bbbf5d8d91c9fp-1}}, 0x1.4728e2c76ce04p+0},
      {Vec2{{0x1.10c91b384fc48p-2, 0x1.bbdd3b119f33ap-1}}, 0x1.483de2e2020ep+0},
      {Vec2{{0x1.12d0e8785f6d2p-2, 0x1.bba00d7bafe11p-1}}, 0x1.47b01c9183368p+0},
      {Vec2{{0x1.1535d714f1d0fp-2, 0x1.bb11252d20f7bp-1}}, 0x1.45af41f0b77cbp+0}};
  std::vector<Vec2> poles;
  std::vector<double> weights;
  for (const auto& [p, w] : pw) {
    poles.push_back(p);
    weights.push_back(w);
  }
  const Bezier<2> piece(poles, weights);
  const Params exact = exact_curvature_extrema(piece);
  BOOST_TEST_REQUIRE(exact.size() == 5u);
  BOOST_TEST(std::fabs(exact[4] - 0.86) <= 0.01);  // the near cusp
  const Params kernel = castel::curvature_extrema(piece);
  BOOST_TEST(kernel.size() == exact.size());  // not REQUIRE: an abort is no expected failure
  if (kernel.size() == exact.size()) check_agree(kernel, exact, 1e-14);
}
