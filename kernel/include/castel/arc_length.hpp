// Arc length of any differentiable curve, to a requested absolute tolerance, by adaptive
// Gauss–Legendre quadrature of the speed |C'(t)|, and its inverse.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "castel/curve.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

/// The documented default: 1e-9 model units.
inline constexpr double default_length_tolerance = 1e-9;

struct ArcLength {
  double length = 0;
  /// The estimated absolute error: the sum over the accepted intervals of
  /// |G10(whole) - (G10(left) + G10(right))|, a conservative estimate for smooth speeds
  /// since the two-half sum is far more accurate than the whole-interval rule.
  double error_estimate = 0;
};

namespace detail {

// 10-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz and Stegun, Table 25.4).
inline constexpr std::array<double, 5> gl10_x = {0.1488743389816312108848260, 0.4333953941292471907992659,
                                                 0.6794095682990244062343274, 0.8650633666889845107320967,
                                                 0.9739065285171717200779640};
inline constexpr std::array<double, 5> gl10_w = {0.2955242247147528701738930, 0.2692667193099963550912269,
                                                 0.2190863625159820439955349, 0.1494513491505805931457763,
                                                 0.0666713443086881375935688};

template <DifferentiableCurve C>
double speed(const C& c, double t) {
  return norm(c.derivatives(t, 1, Extrapolation::clamp)[1]);
}

template <DifferentiableCurve C>
double gauss_legendre_10(const C& c, double a, double b) {
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0;
  for (std::size_t i = 0; i < 5; ++i)
    s += gl10_w[i] * (speed(c, m - h * gl10_x[i]) + speed(c, m + h * gl10_x[i]));
  return s * h;
}

template <DifferentiableCurve C>
void adaptive_length(const C& c, double a, double b, double whole, double tol, int depth,
                     ArcLength& out) {
  const double m = 0.5 * (a + b);
  const double left = gauss_legendre_10(c, a, m), right = gauss_legendre_10(c, m, b);
  const double diff = std::fabs(left + right - whole);
  if (diff <= tol || depth >= 40 || !(m > a && m < b)) {
    out.length += left + right;
    out.error_estimate += diff;
    return;
  }
  adaptive_length(c, a, m, left, 0.5 * tol, depth + 1, out);
  adaptive_length(c, m, b, right, 0.5 * tol, depth + 1, out);
}

// Where the speed may not be smooth: the distinct interior knots of a B-spline.
template <class C>
std::vector<double> smooth_pieces(const C& c, double a, double b) {
  std::vector<double> cuts{a};
  if constexpr (requires { c.interior_knots(); }) {
    for (const auto& [u, mult] : c.interior_knots())
      if (u > a && u < b) cuts.push_back(u);
  }
  cuts.push_back(b);
  return cuts;
}

}  // namespace detail

/// The length of the curve between t0 and t1 (t0 <= t1, within the domain), to `tol`.
template <DifferentiableCurve C>
ArcLength arc_length(const C& c, double t0, double t1, double tol = default_length_tolerance) {
  const Domain dom = c.domain();
  if (!std::isfinite(t0) || !std::isfinite(t1) || t0 > t1 || t0 < dom.first || t1 > dom.last)
    throw Error("arc_length: [t0, t1] = [" + fmt_number(t0) + ", " + fmt_number(t1) +
                "] must be an interval of the domain [" + fmt_number(dom.first) + ", " +
                fmt_number(dom.last) + "]");
  if (!std::isfinite(tol) || !(tol > 0)) throw Error("tol = " + fmt_number(tol) + " must be > 0");
  ArcLength out;
  const auto cuts = detail::smooth_pieces(c, t0, t1);
  const double piece_tol = tol / static_cast<double>(cuts.size() - 1);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i + 1] > cuts[i])) continue;
    detail::adaptive_length(c, cuts[i], cuts[i + 1], detail::gauss_legendre_10(c, cuts[i], cuts[i + 1]),
                            piece_tol, 0, out);
  }
  return out;
}

template <DifferentiableCurve C>
ArcLength arc_length(const C& c, double tol = default_length_tolerance) {
  const Domain d = c.domain();
  return arc_length(c, d.first, d.last, tol);
}

/// The parameter t at which the arc length from the start of the domain is s
/// (0 <= s <= length), within `tol` in length. Newton's method on L(t) - s with L' = |C'|,
/// safeguarded by bisection where the speed vanishes or a step leaves the bracket.
template <DifferentiableCurve C>
double parameter_at_length(const C& c, double s, double tol = default_length_tolerance) {
  const Domain d = c.domain();
  const double total = arc_length(c, d.first, d.last, 0.1 * tol).length;
  if (!std::isfinite(s) || s < 0 || s > total * (1 + 1e-15) + tol)
    throw Error("parameter_at_length: s = " + fmt_number(s) + " must lie in [0, " +
                fmt_number(total) + "], the curve's length");
  if (s <= 0) return d.first;
  if (s >= total) return d.last;
  double lo = d.first, hi = d.last;
  double t = d.first + d.length() * (s / total);
  for (int iter = 0; iter < 100; ++iter) {
    const double f = arc_length(c, d.first, t, 0.1 * tol).length - s;
    if (std::fabs(f) <= tol) return t;
    (f > 0 ? hi : lo) = t;
    const double v = detail::speed(c, t);
    double next = v > 0 ? t - f / v : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == t) return t;
    t = next;
  }
  return t;
}

}  // namespace castel
