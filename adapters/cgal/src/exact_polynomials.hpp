// Private to castel::cgal: a B-spline span's coordinate functions as exact polynomials
// (CGAL::Polynomial over the exact rationals), shared by the exact derivatives
// (exact_bspline.cpp) and the exact feature finders (exact_features.cpp). Includes CGAL, so
// only the adapter's sources may include it; GCC 12 needs -Wuse-after-free silenced before
// it (see exact_bspline.cpp).
#pragma once

#include <CGAL/Polynomial.h>
#include <CGAL/Polynomial_traits_d.h>

#include <array>
#include <cstddef>
#include <vector>

#include "castel/bspline.hpp"
#include "exact_arithmetic.hpp"

namespace castel::cgal::detail {

using Poly = CGAL::Polynomial<Q>;
using Poly_traits = CGAL::Polynomial_traits_d<Poly>;

template <int M>
using PolyVec = std::array<Poly, M>;

/// Keeps the coefficients of degree 0..k: reduction modulo s^(k+1) commutes with sums and
/// products, so the kept coefficients stay exact while the work stays O(k) per operation.
inline Poly truncated(const Poly& f, int k) {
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

/// The span's 2p knots u[span - p + 1 .. span + p] as exact rationals, as span_polynomials
/// takes them (u[span] is at index p - 1).
template <int D>
std::vector<Q> span_knots(const BSpline<D>& curve, int span) {
  const int p = curve.degree();
  std::vector<Q> knots(2 * static_cast<std::size_t>(p));
  for (int m = 0; m < 2 * p; ++m)
    knots[static_cast<std::size_t>(m)] = Q(curve.knots()[static_cast<std::size_t>(span - p + 1 + m)]);
  return knots;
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

}  // namespace castel::cgal::detail
