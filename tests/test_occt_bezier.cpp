#include <boost/test/unit_test.hpp>

#include <Geom2d_BezierCurve.hxx>
#include <Standard_ConstructionError.hxx>
#include <Geom_BezierCurve.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec.hxx>
#include <gp_Vec2d.hxx>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/error.hpp"
#include "castel/occt/bezier_conversion.hpp"
#include "support.hpp"
#include "../adapters/occt/src/occt_guard.hpp"  // detail::guarded: the adapter's own, not public

using castel::Bezier;
using castel::Vec;
namespace occt = castel::occt;

namespace {

// Fixed; CASTEL_TEST_SEED=<n> in the environment overrides it (to re-measure the bounds).
const unsigned seed = [] {
  const char* s = std::getenv("CASTEL_TEST_SEED");
  return s != nullptr ? static_cast<unsigned>(std::strtoul(s, nullptr, 10)) : 20261213u;
}();
constexpr int curves_per_case = 6;  // per degree, per rational/polynomial, per dimension
constexpr int samples = 129;        // parameters per curve, t = 0 and t = 1 included

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <int D>
bool same_bits(const Bezier<D>& a, const Bezier<D>& b) {
  if (a.poles().size() != b.poles().size() || a.weights().size() != b.weights().size())
    return false;
  for (std::size_t i = 0; i < a.poles().size(); ++i)
    for (int k = 0; k < D; ++k)
      if (!same_bits(a.poles()[i][k], b.poles()[i][k])) return false;
  for (std::size_t i = 0; i < a.weights().size(); ++i)
    if (!same_bits(a.weights()[i], b.weights()[i])) return false;
  return true;
}

// The size of the control polygon: the diagonal of its bounding box, or its largest
// coordinate if that is larger (rounding errors scale with the coordinates).
template <int D>
double polygon_size(const Bezier<D>& c) {
  Vec<D> lo = c.poles().front(), hi = lo;
  double coord = 0;
  for (const auto& p : c.poles())
    for (int k = 0; k < D; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
      coord = std::max(coord, std::fabs(p[k]));
    }
  return std::max(castel::distance(lo, hi), coord);
}

Vec<3> vec(const gp_Pnt& p) { return {{p.X(), p.Y(), p.Z()}}; }
Vec<3> vec(const gp_Vec& v) { return {{v.X(), v.Y(), v.Z()}}; }
Vec<2> vec(const gp_Pnt2d& p) { return {{p.X(), p.Y()}}; }
Vec<2> vec(const gp_Vec2d& v) { return {{v.X(), v.Y()}}; }

// Reference values in long double (64-bit mantissa on x86-64): de Casteljau on the
// homogeneous poles and on their first two hodographs, then the quotient rule. It tells
// which side of a kernel/OCCT disagreement is off.
template <int D>
std::array<Vec<D>, 3> reference(const Bezier<D>& c, double t) {
  using L = long double;
  const int n = c.degree();
  std::vector<std::array<L, D + 1>> h(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const L w = c.weight(i);
    for (int k = 0; k < D; ++k) h[i][k] = w * static_cast<L>(c.poles()[i][k]);
    h[i][D] = w;
  }
  auto casteljau = [&](std::vector<std::array<L, D + 1>> q) {
    const L tt = t, s = 1.0L - tt;
    for (std::size_t m = q.size(); m > 1; --m)
      for (std::size_t i = 0; i + 1 < m; ++i)
        for (int k = 0; k <= D; ++k) q[i][k] = s * q[i][k] + tt * q[i + 1][k];
    return q[0];
  };
  auto hodograph = [](const std::vector<std::array<L, D + 1>>& q) {
    std::vector<std::array<L, D + 1>> r(q.size() - 1);
    const L m = static_cast<L>(r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (int k = 0; k <= D; ++k) r[i][k] = m * (q[i + 1][k] - q[i][k]);
    return r;
  };
  std::array<std::array<L, D + 1>, 3> a{};
  a[0] = casteljau(h);
  auto h1 = hodograph(h);
  a[1] = casteljau(h1);
  if (n >= 2) a[2] = casteljau(hodograph(h1));
  std::array<std::array<L, D>, 3> r{};
  const L w = a[0][D], w1 = a[1][D], w2 = a[2][D];
  for (int k = 0; k < D; ++k) {
    r[0][k] = a[0][k] / w;
    r[1][k] = (a[1][k] - w1 * r[0][k]) / w;
    r[2][k] = (a[2][k] - 2 * w1 * r[1][k] - w2 * r[0][k]) / w;
  }
  std::array<Vec<D>, 3> out;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < D; ++k) out[j][k] = static_cast<double>(r[j][k]);
  return out;
}

// Worst relative errors per degree, for the point and the first two derivatives, of three
// comparisons: kernel vs OCCT (asserted), kernel vs reference, OCCT vs reference. The
// derivative of order k is measured against size * n^k (the size of the k-th hodograph's
// polygon, up to the weight ratios).
enum Pair { kernel_occt, kernel_ref, occt_ref };
constexpr const char* pair_name[3] = {"kernel-OCCT", "kernel-ref", "OCCT-ref"};
using Table = std::array<std::array<std::array<double, 3>, 3>, occt::max_bezier_degree + 1>;

template <int D>
void record(Table& worst, int n, Pair pair, int order, const Vec<D>& a, const Vec<D>& b,
            double scale) {
  auto& e = worst[static_cast<std::size_t>(n)][pair][static_cast<std::size_t>(order)];
  e = std::max(e, castel::distance(a, b) / scale);
}

template <int D, class OcctHandle>
void compare_evaluation(const Bezier<D>& c, const OcctHandle& h, Table& worst) {
  const int n = c.degree();
  const double size = polygon_size(c);
  const double scale[3] = {size, size * n, size * n * n};
  for (int s = 0; s < samples; ++s) {
    const double t = static_cast<double>(s) / (samples - 1);
    const auto d = c.derivatives(t, 2);
    const auto r = reference(c, t);
    using P = std::conditional_t<D == 3, gp_Pnt, gp_Pnt2d>;
    using V = std::conditional_t<D == 3, gp_Vec, gp_Vec2d>;
    P p0, p1, p2;
    V v1, w1, w2;
    h->D0(t, p0);
    h->D1(t, p1, v1);
    h->D2(t, p2, w1, w2);
    const Vec<D> o[3] = {vec(p2), vec(w1), vec(w2)};
    // D0, D1 and D2 must agree with each other on what they share.
    record(worst, n, kernel_occt, 0, d[0], vec(p0), scale[0]);
    record(worst, n, kernel_occt, 0, d[0], vec(p1), scale[0]);
    record(worst, n, kernel_occt, 0, c.evaluate(t), vec(p0), scale[0]);
    record(worst, n, kernel_occt, 1, d[1], vec(v1), scale[1]);
    if (n == 1 && !c.is_rational()) {  // a straight segment at constant speed
      BOOST_TEST(castel::norm(d[2]) == 0.0);
      BOOST_TEST(castel::norm(o[2]) == 0.0);
    }
    for (int k = 0; k < 3; ++k) {
      record(worst, n, kernel_occt, k, d[static_cast<std::size_t>(k)], o[k], scale[k]);
      record(worst, n, kernel_ref, k, d[static_cast<std::size_t>(k)], r[static_cast<std::size_t>(k)], scale[k]);
      record(worst, n, occt_ref, k, o[k], r[static_cast<std::size_t>(k)], scale[k]);
    }
  }
}

// The asserted bounds, relative as above, for derivative order k and degree n: a few times
// the worst measured over six seeds (the log prints the table for this one).
//
// The kernel (de Casteljau) stays within a few ulps of the long double reference at every
// degree. OCCT's Geom_BezierCurve / Geom2d_BezierCurve evaluation does not: its error grows
// about 2.7x per degree (~1e-15 at degree 3, ~1e-13 at degree 8, ~3e-6 at degree 25 for
// polynomial points), so the kernel-vs-OCCT bound is eps * C * 2.7^n. For rational curves
// (weights in [1/4, 4]) the derivatives also carry the weight ratios, hence larger C.
constexpr double eps = 2.220446049250313e-16;

double occt_bound(int order, int n, bool rational) {
  constexpr double polynomial_c = 2.0;                      // measured <= 0.5
  constexpr double rational_c[3] = {16.0, 128.0, 4096.0};  // measured <= 4.4, 30, 800
  const double c = rational ? rational_c[order] : polynomial_c;
  return c * eps * std::pow(2.7, n);
}

double kernel_bound(int order, bool rational) {
  constexpr double polynomial_b[3] = {4e-15, 8e-15, 1.6e-14};  // measured 7.6e-16, 1.1e-15, 2.1e-15
  constexpr double rational_b[3] = {4e-15, 2.5e-14, 4e-13};    // measured 1.0e-15, 4.6e-15, 8.1e-14
  return rational ? rational_b[order] : polynomial_b[order];
}

template <int D>
void check_all(const char* label) {
  std::mt19937 rng(seed + D);
  for (int rational = 0; rational <= 1; ++rational) {
    Table worst{};
    int count = 0;
    for (int degree = 1; degree <= occt::max_bezier_degree; ++degree)
      for (int i = 0; i < curves_per_case; ++i) {
        const auto c = castel::test::random_scaled_bezier<D>(rng, degree, rational != 0);
        const auto h = occt::to_occt(c);
        BOOST_REQUIRE(!h.IsNull());
        BOOST_TEST(h->Degree() == degree);
        BOOST_TEST(h->IsRational() == (rational != 0));
        BOOST_TEST((h->Weights() == nullptr) == (rational == 0));
        const auto back = occt::from_occt(h);
        BOOST_TEST(back.is_rational() == (rational != 0));
        BOOST_TEST(same_bits(c, back), label << " degree " << degree << " curve " << i
                                              << ": round trip not bit-exact");
        compare_evaluation(c, h, worst);
        ++count;
      }
    const char* kind = rational != 0 ? "rational" : "polynomial";
    BOOST_TEST_MESSAGE(label << " " << kind << ": " << count << " curves x " << samples
                             << " t, worst relative errors (point / D1 / D2):");
    for (int n = 1; n <= occt::max_bezier_degree; ++n) {
      std::ostringstream line;
      line << "  degree " << std::setw(2) << n << std::scientific << std::setprecision(1);
      for (int pr = 0; pr < 3; ++pr) {
        line << "  " << pair_name[pr];
        for (int k = 0; k < 3; ++k)
          line << (k == 0 ? " " : " / ") << worst[static_cast<std::size_t>(n)][pr][static_cast<std::size_t>(k)];
      }
      BOOST_TEST_MESSAGE(line.str());
      for (int k = 0; k < 3; ++k) {
        const auto& w = worst[static_cast<std::size_t>(n)];
        const auto kk = static_cast<std::size_t>(k);
        BOOST_TEST(w[kernel_occt][kk] <= occt_bound(k, n, rational != 0),
                   label << " " << kind << " degree " << n << " order " << k << " kernel-OCCT");
        BOOST_TEST(w[kernel_ref][kk] <= kernel_bound(k, rational != 0),
                   label << " " << kind << " degree " << n << " order " << k << " kernel-ref");
      }
    }
  }
}

template <int D>
Bezier<D> line_of_degree(int degree, bool rational) {
  std::vector<Vec<D>> poles;
  std::vector<double> weights;
  for (int i = 0; i <= degree; ++i) {
    Vec<D> p;
    p[0] = i;
    poles.push_back(p);
    if (rational) weights.push_back(1.0 + 0.01 * i);
  }
  return Bezier<D>(std::move(poles), std::move(weights));
}


}  // namespace

BOOST_AUTO_TEST_CASE(round_trip_and_evaluation_3d) { check_all<3>("3D"); }

BOOST_AUTO_TEST_CASE(round_trip_and_evaluation_2d) { check_all<2>("2D"); }

BOOST_AUTO_TEST_CASE(degree_25_accepted_26_and_30_refused) {
  for (bool rational : {false, true}) {
    BOOST_TEST(occt::to_occt(line_of_degree<3>(25, rational))->Degree() == 25);
    BOOST_TEST(occt::to_occt(line_of_degree<2>(25, rational))->Degree() == 25);
    // castel's largest degree is OCCT's (limits.hpp): a degree-26 curve is never built.
    BOOST_TEST(castel::test::error_message([&] { line_of_degree<3>(26, rational); }) ==
               "degree = 26 exceeds castel's largest degree, 25 (OCCT's too)");
    BOOST_TEST(castel::test::error_message([&] { line_of_degree<2>(30, rational); }) ==
               "degree = 30 exceeds castel's largest degree, 25 (OCCT's too)");
  }
}

BOOST_AUTO_TEST_CASE(null_handles_refused) {
  const Handle(Geom_BezierCurve) h3;
  const Handle(Geom2d_BezierCurve) h2;
  BOOST_CHECK_THROW(occt::from_occt(h3), castel::Error);
  BOOST_CHECK_THROW(occt::from_occt(h2), castel::Error);
  BOOST_TEST(castel::test::error_message([&] { occt::from_occt(h3); }) == "from_occt: null Geom_BezierCurve handle");
  BOOST_TEST(castel::test::error_message([&] { occt::from_occt(h2); }) == "from_occt: null Geom2d_BezierCurve handle");
}

// OCCT's exceptions come out as castel::Error with OCCT's type and message (occt_guard.hpp).
// A weight OCCT refuses (<= gp::Resolution()) used to reach OCCT; castel's own range
// (limits.hpp) now refuses it first.
BOOST_AUTO_TEST_CASE(occt_exceptions_become_castel_errors) {
  const std::string m = castel::test::error_message([] {
    castel::occt::detail::guarded("to_occt(Bezier<3>)", []() -> int { throw Standard_ConstructionError("weight too small"); });
  });
  BOOST_TEST(m == "to_occt(Bezier<3>): OCCT Standard_ConstructionError: weight too small");
  const double tiny = 1e-310;  // subnormal, below DBL_MIN = gp::Resolution()
  BOOST_TEST(castel::test::error_message([&] { Bezier<3>({{{0, 0, 0}}, {{1, 0, 0}}, {{2, 1, 0}}}, {1.0, tiny, 1.0}); }).find(
                 "weights[1] = 1e-310 is outside castel's range [1e-100, 1e100]") == 0u);
}

// OCCT stores a curve whose weights are all equal as non-rational: the one case where
// "rational stays rational" cannot hold. The poles survive bit for bit, the weights go.
BOOST_AUTO_TEST_CASE(equal_weights_become_polynomial) {
  const Bezier<3> c({{{0, 0, 0}}, {{1, 2, 0}}, {{3, 1, 1}}}, {2.0, 2.0, 2.0});
  const auto h = occt::to_occt(c);
  BOOST_TEST(!h->IsRational());
  const auto back = occt::from_occt(h);
  BOOST_TEST(!back.is_rational());
  BOOST_TEST(same_bits(Bezier<3>(c.poles()), back));
}
