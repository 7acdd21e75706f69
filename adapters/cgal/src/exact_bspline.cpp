// Exact B-spline / NURBS derivatives: exact, division-free de Boor on polynomial-valued
// control points gives the span's coordinate functions (their Taylor polynomials at t, to
// degree k, times a known constant) as CGAL::Polynomial<Exact_rational>, which CGAL
// differentiates and evaluates exactly.
#include "castel/cgal/exact_bspline.hpp"

// GCC 12 at -O2 (not -O3) reports CGAL's reference-counted Polynomial handle, replaced
// on assignment, as a use after free; it is a false positive inside CGAL's Handle.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <CGAL/Polynomial.h>
#include <CGAL/Polynomial_traits_d.h>

#include <array>
#include <cstddef>
#include <vector>

#include "castel/extrapolation.hpp"
#include "exact_arithmetic.hpp"

namespace castel::cgal {
namespace {

using detail::check_order;
using detail::Q;
using detail::QVec;
using detail::quotient_rule;
using detail::round_all;

using Poly = CGAL::Polynomial<Q>;
using Poly_traits = CGAL::Polynomial_traits_d<Poly>;

template <int M>
using PolyVec = std::array<Poly, M>;

/// Keeps the coefficients of degree 0..k: reduction modulo s^(k+1) commutes with sums and
/// products, so the kept coefficients stay exact while the work stays O(k) per operation.
Poly truncated(const Poly& f, int k) {
  if (f.degree() <= k) return f;
  return Poly(f.begin(), f.begin() + (k + 1));
}

/// The curve on span `span` (knots[span] < knots[span + 1]) near t, as polynomials in the
/// shifted variable s = x - t truncated above degree k, one per coordinate of `poles` (the
/// span's p + 1 poles), all multiplied by one positive constant `scale` that the caller
/// divides out: de Boor's algorithm (de Boor 1972; The NURBS Book §5.3, point by knot
/// insertion) run on constant polynomials,
///   d_j <- ((u_b - x) d_(j-1) + (x - u_a) d_j) / (u_b - u_a),  x - u_a = (t - u_a) + s,
/// without its divisions: level r multiplies d_j by the product of the other
/// denominators of its level instead, so the whole level shares one denominator. Every
/// input is a double, hence a dyadic rational; without divisions every intermediate stays
/// dyadic and GMP's canonicalisation (a gcd per operation) stays cheap, where dividing
/// would spread full-mantissa knot differences through every denominator. Shifting to t
/// keeps the coefficients the size of the derivatives and the truncation keeps the work
/// O(p^2 k). `knots` holds the span's 2p knots u[span - p + 1 .. span + p]; every
/// denominator u_b - u_a covers [knots[span], knots[span + 1]], so it is positive.
template <int M>
PolyVec<M> span_polynomials(const std::vector<QVec<M>>& poles, const std::vector<Q>& knots,
                            int p, const Q& t, int k, Q& scale) {
  const auto P = static_cast<std::size_t>(p);
  std::vector<PolyVec<M>> d(P + 1);
  for (std::size_t j = 0; j <= P; ++j)
    for (int c = 0; c < M; ++c) d[j][c] = Poly(poles[j][c]);
  scale = 1;
  std::vector<Q> length(P + 1), before(P + 2), after(P + 2);
  for (std::size_t r = 1; r <= P; ++r) {
    for (std::size_t j = r; j <= P; ++j) length[j] = knots[j + P - r] - knots[j - 1];
    // before[j] = product of length[r..j-1], after[j] = product of length[j+1..p].
    before[r] = 1;
    for (std::size_t j = r; j <= P; ++j) before[j + 1] = before[j] * length[j];
    after[P] = 1;
    for (std::size_t j = P; j > r; --j) after[j - 1] = after[j] * length[j];
    scale *= before[P + 1];
    for (std::size_t j = P; j >= r; --j) {
      const Q others = before[j] * after[j];
      const Poly to_b(Q(others * (knots[j + P - r] - t)), Q(-others));  // (u_b - x) * others
      const Poly from_a(Q(others * (t - knots[j - 1])), others);         // (x - u_a) * others
      for (int c = 0; c < M; ++c)
        d[j][c] = truncated(to_b * d[j - 1][c] + from_a * d[j][c], k);
    }
  }
  return d[P];
}

/// d^j/ds^j of each polynomial at s = 0 (x = t), j = 0..k, by CGAL's Differentiate; zero
/// above the degree.
template <int M>
std::vector<QVec<M>> polynomial_derivatives(PolyVec<M> f, int k) {
  const Poly_traits::Differentiate differentiate;
  const Q zero;
  std::vector<QVec<M>> d(static_cast<std::size_t>(k) + 1);  // Q() is 0
  for (std::size_t j = 0; j < d.size(); ++j) {
    bool all_zero = true;
    for (int c = 0; c < M; ++c) {
      d[j][c] = f[c].evaluate(zero);
      all_zero = all_zero && f[c].is_zero();
      f[c] = differentiate(f[c]);
    }
    if (all_zero) break;
  }
  return d;
}

/// The span's p + 1 poles as exact rationals: P, or (w P, w) when M = D + 1.
template <int D, int M>
std::vector<QVec<M>> span_poles(const BSpline<D>& curve, int span) {
  const int p = curve.degree();
  std::vector<QVec<M>> q(static_cast<std::size_t>(p) + 1);
  for (int r = 0; r <= p; ++r) {
    const int i = span - p + r;
    const Vec<D>& pole = curve.poles()[static_cast<std::size_t>(i)];
    const auto R = static_cast<std::size_t>(r);
    if constexpr (M == D) {
      for (int c = 0; c < D; ++c) q[R][c] = Q(pole[c]);
    } else {
      const Q w(curve.weight(i));
      for (int c = 0; c < D; ++c) q[R][c] = Q(pole[c]) * w;
      q[R][D] = w;
    }
  }
  return q;
}

}  // namespace

template <int D>
std::vector<Vec<D>> exact_derivatives(const BSpline<D>& curve, double t, int k, Side side) {
  check_order(k);
  // The kernel's own check (finite, inside the domain or the period), and its own span.
  const double u = curve.parameter(t, Extrapolation::error);
  const int span = curve.find_span(u, side);
  const int p = curve.degree();
  std::vector<Q> knots(2 * static_cast<std::size_t>(p));
  for (int m = 0; m < 2 * p; ++m)
    knots[static_cast<std::size_t>(m)] = Q(curve.knots()[static_cast<std::size_t>(span - p + 1 + m)]);
  const Q exact_t(u);  // exact: every double is a rational
  Q scale;
  if (!curve.is_rational()) {
    std::vector<QVec<D>> d = polynomial_derivatives<D>(
        span_polynomials<D>(span_poles<D, D>(curve, span), knots, p, exact_t, k, scale), k);
    for (auto& v : d)
      for (auto& x : v) x /= scale;
    return round_all<D>(d);
  }
  // The common scale of the numerator and the weight function cancels in the quotient.
  return round_all<D>(quotient_rule<D>(polynomial_derivatives<D + 1>(
      span_polynomials<D + 1>(span_poles<D, D + 1>(curve, span), knots, p, exact_t, k, scale),
      k)));
}

template std::vector<Vec<2>> exact_derivatives<2>(const BSpline<2>&, double, int, Side);
template std::vector<Vec<3>> exact_derivatives<3>(const BSpline<3>&, double, int, Side);

}  // namespace castel::cgal
