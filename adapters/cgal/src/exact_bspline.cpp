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
#include <array>
#include <cstddef>
#include <vector>

#include "castel/extrapolation.hpp"
#include "exact_arithmetic.hpp"
#include "exact_polynomials.hpp"

namespace castel::cgal {
namespace {

using detail::check_order;
using detail::Poly;
using detail::Poly_traits;
using detail::PolyVec;
using detail::Q;
using detail::QVec;
using detail::quotient_rule;
using detail::round_all;
using detail::span_knots;
using detail::span_poles;
using detail::span_polynomials;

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

}  // namespace

template <int D>
std::vector<Vec<D>> exact_derivatives(const BSpline<D>& curve, double t, int k, Side side) {
  check_order(k);
  // The kernel's own check (finite, inside the domain or the period), and its own span.
  const double u = curve.parameter(t, Extrapolation::error);
  const int span = curve.find_span(u, side);
  const int p = curve.degree();
  const std::vector<Q> knots = span_knots(curve, span);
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
