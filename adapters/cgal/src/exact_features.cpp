// Exact inflections and curvature extrema (exact_features.hpp): the span's polynomial built
// exactly (exact_polynomials.hpp), its real roots isolated exactly by CGAL's
// Algebraic_kernel_d_1 over CORE integers (MPFI, which the default kernel needs, is absent).
#include "castel/cgal/exact_features.hpp"

// GCC 12 at -O2 reports CGAL's reference-counted Polynomial handle as a use after free: a
// false positive inside CGAL's Handle, as in exact_bspline.cpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <CGAL/CORE_arithmetic_kernel.h>
#include <CGAL/Algebraic_kernel_d_1.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

#include "castel/bspline_decomposition.hpp"
#include "exact_arithmetic.hpp"
#include "exact_polynomials.hpp"

namespace castel::cgal {
namespace {

using detail::nearest;
using detail::Poly;
using detail::PolyVec;
using detail::Q;
using detail::span_knots;
using detail::span_poles;
using detail::span_polynomials;

using Integer = CGAL::CORE_arithmetic_kernel::Integer;  // CORE::BigInt
using Root_kernel = CGAL::Algebraic_kernel_d_1<Integer>;
using Root = Root_kernel::Algebraic_real_1;
using Bound = Root_kernel::Bound;  // CORE::BigRat
using Integer_polynomial = Root_kernel::Polynomial_1;

Poly derivative(const Poly& f) { return detail::Poly_traits::Differentiate()(f); }

// x'y'' - y'x''.
Poly signed_area(const PolyVec<2>& c) {
  const Poly x1 = derivative(c[0]), y1 = derivative(c[1]);
  return x1 * derivative(y1) - y1 * derivative(x1);
}

// (x'y''' - y'x''')(x'^2 + y'^2) - 3 (x'y'' - y'x'')(x'x'' + y'y''), kappa' |C'|^5.
Poly curvature_derivative_numerator(const PolyVec<2>& c) {
  const Poly x1 = derivative(c[0]), y1 = derivative(c[1]);
  const Poly x2 = derivative(x1), y2 = derivative(y1);
  const Poly area = x1 * y2 - y1 * x2;
  return derivative(area) * (x1 * x1 + y1 * y1) - Poly(Q(3)) * area * (x1 * x2 + y1 * y2);
}

// det(H, H', H'') of H = (X, Y, W): C' x C'' = det / W^3.
Poly homogeneous_determinant(const PolyVec<3>& h) {
  const Poly x1 = derivative(h[0]), y1 = derivative(h[1]), w1 = derivative(h[2]);
  const Poly x2 = derivative(x1), y2 = derivative(y1), w2 = derivative(w1);
  return h[0] * (y1 * w2 - w1 * y2) - h[1] * (x1 * w2 - w1 * x2) + h[2] * (x1 * y2 - y1 * x2);
}

// kappa' |G|^5 / W^2 = (det' W + 3 det W') |G|^2 - 3 det W (G . G'), G = W (X', Y') - W' (X, Y)
// (curve_features.hpp).
Poly rational_curvature_derivative_numerator(const PolyVec<3>& h) {
  const Poly det = homogeneous_determinant(h);
  const Poly& w = h[2];
  const Poly w1 = derivative(w);
  const Poly gx = w * derivative(h[0]) - w1 * h[0], gy = w * derivative(h[1]) - w1 * h[1];
  const Poly three(Q(3));
  return (derivative(det) * w + three * det * w1) * (gx * gx + gy * gy) -
         three * det * w * (gx * derivative(gx) + gy * derivative(gy));
}

struct Feature {
  Poly (*polynomial)(const PolyVec<2>&);
  Poly (*rational)(const PolyVec<3>&);
};

constexpr Feature inflection{signed_area, homogeneous_determinant};
constexpr Feature curvature_extremum{curvature_derivative_numerator,
                                     rational_curvature_derivative_numerator};

// The feature's polynomial on span `span` in s = t - knots[span], times a positive constant
// (span_polynomials' scale, to a power), which changes no sign.
Poly span_feature_polynomial(const BSpline<2>& curve, int span, const Feature& feature) {
  const int p = curve.degree();
  const std::vector<Q> knots = span_knots(curve, span);
  const Q& start = knots[static_cast<std::size_t>(p) - 1];
  Q scale;
  if (!curve.is_rational())
    return feature.polynomial(
        span_polynomials<2>(span_poles<2, 2>(curve, span), knots, p, start, p, scale));
  return feature.rational(
      span_polynomials<3>(span_poles<2, 3>(curve, span), knots, p, start, p, scale));
}

// The sign of f (not 0) just after s = 0: that of its first non-zero coefficient.
int sign_after_zero(const Poly& f) {
  for (int j = 0; j <= f.degree(); ++j)
    if (const int s = sgn(f[j]); s != 0) return s;
  return 0;
}

// The sign of f (not 0) just before s = h: f(h - e) = sum_j g_j (-e)^j with g(s) = f(h + s).
int sign_before(Poly f, const Q& h) {
  f.translate(h);
  for (int j = 0; j <= f.degree(); ++j)
    if (const int s = sgn(f[j]); s != 0) return j % 2 == 0 ? s : -s;
  return 0;
}

// A positive multiple of f (not 0) with coprime integer coefficients: the lcm of the
// denominators cleared, the content divided out.
Integer_polynomial integer_multiple(const Poly& f) {
  mpz_class denominator = 1, content = 0;
  for (int j = 0; j <= f.degree(); ++j)
    mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), f[j].get_den_mpz_t());
  std::vector<mpz_class> n(static_cast<std::size_t>(f.degree()) + 1);
  for (int j = 0; j <= f.degree(); ++j) {
    const auto J = static_cast<std::size_t>(j);
    n[J] = f[j].get_num() * (denominator / f[j].get_den());
    mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), n[J].get_mpz_t());
  }
  std::vector<Integer> c;
  c.reserve(n.size());
  for (auto& v : n) {
    v /= content;
    c.emplace_back(v.get_mpz_t());
  }
  return Integer_polynomial(c.begin(), c.end());
}

bool even_significand(double d) { return (std::bit_cast<std::uint64_t>(d) & 1u) == 0; }

// The double nearest to origin + root, ties to even. The isolating interval shrinks to
// 2^-bits, bits doubling, until both ends round alike or to two neighbours, between which
// an exact comparison with their midpoint decides. It ends: the interval's width goes to 0
// while a double's spacing stays at least 2^-1074.
double nearest_parameter(const Root& root, const Bound& origin) {
  const Root_kernel kernel;
  const auto approximate = kernel.approximate_absolute_1_object();
  const auto compare = kernel.compare_1_object();
  for (int bits = 64;; bits *= 2) {
    const auto [lo, hi] = approximate(root, bits);
    const double a = nearest(Bound(origin + lo).get_mp());
    const double b = nearest(Bound(origin + hi).get_mp());
    if (a == b) return a;
    if (std::nextafter(a, b) != b) continue;
    const Bound midpoint = (Bound(a) + Bound(b)) / Bound(2) - origin;
    switch (compare(root, midpoint)) {
      case CGAL::SMALLER: return a;
      case CGAL::LARGER: return b;
      default: return even_significand(a) ? a : b;
    }
  }
}

// The roots of odd multiplicity of f (not 0) in 0 < s < length, as start + s rounded.
std::vector<double> odd_roots_inside(const Poly& f, const Q& start, const Q& length) {
  const Root_kernel kernel;
  std::vector<std::pair<Root, int>> roots;
  kernel.solve_1_object()(integer_multiple(f), std::back_inserter(roots));
  const auto compare = kernel.compare_1_object();
  const Bound zero(0), end(length.get_mpq_t()), origin(start.get_mpq_t());
  std::vector<double> t;
  for (const auto& [root, multiplicity] : roots)
    if (multiplicity % 2 == 1 && compare(root, zero) == CGAL::LARGER &&
        compare(root, end) == CGAL::SMALLER)
      t.push_back(nearest_parameter(root, origin));
  std::sort(t.begin(), t.end());
  return t;
}

// The kernel's bspline_features (curve_features.cpp), span by span on the exact polynomials.
std::vector<double> bspline_features(const BSpline<2>& curve, const Feature& feature) {
  const int p = curve.degree();
  if (p < 2) return {};
  const Domain dom = curve.domain();
  const auto& u = curve.knots();
  std::vector<double> result;
  int carried = 0, first_carried = 0;  // the sign before the current span; the first one
  double carried_at = dom.first;       // where the last curved span ended
  for (int span = p; span < curve.pole_count(); ++span) {
    const double first = u[static_cast<std::size_t>(span)];
    const double last = u[static_cast<std::size_t>(span) + 1];
    if (!(first < last)) continue;
    const Poly f = span_feature_polynomial(curve, span, feature);
    if (f.is_zero()) continue;  // straight (or constant curvature): no sign
    const Q length = Q(last) - Q(first);
    const int start_sign = sign_after_zero(f);
    if (carried != 0 && start_sign != carried) result.push_back(carried_at);
    if (first_carried == 0) first_carried = start_sign;
    const std::vector<double> roots = odd_roots_inside(f, Q(first), length);
    result.insert(result.end(), roots.begin(), roots.end());
    carried = sign_before(f, length);
    carried_at = last;
  }
  if (curve.is_periodic() && carried != 0 && carried != first_carried) {
    if (carried_at == dom.last)
      result.insert(result.begin(), dom.first);
    else
      result.push_back(carried_at);
  }
  return result;
}

// A Bézier curve is one span on [0, 1]: no knot, so only its interior roots.
std::vector<double> bezier_features(const Bezier<2>& curve, const Feature& feature) {
  if (curve.degree() < 2) return {};
  return bspline_features(to_bspline(curve), feature);
}

}  // namespace

std::vector<double> exact_inflections(const Bezier<2>& curve) {
  return bezier_features(curve, inflection);
}

std::vector<double> exact_inflections(const BSpline<2>& curve) {
  return bspline_features(curve, inflection);
}

std::vector<double> exact_curvature_extrema(const Bezier<2>& curve) {
  return bezier_features(curve, curvature_extremum);
}

std::vector<double> exact_curvature_extrema(const BSpline<2>& curve) {
  return bspline_features(curve, curvature_extremum);
}

}  // namespace castel::cgal
