// What every accepted curve must then do: evaluate, with derivatives, at parameters across its
// domain (its ends, evenly spaced points, both sides of each interior knot) to values that
// are never NaN. Points of Bezier and B-spline curves lie in their poles' bounding box
// (convex hull property, weights > 0). Infinities are findings only on "tame" curves, whose
// sizes keep the exact values far from overflow (see tame() below); on wild ones (poles near
// 1e308, knot spans near 1e-300) an exact derivative may itself exceed the doubles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/document.hpp"
#include "castel/error.hpp"
#include "castel/lagrange.hpp"
#include "finding.hpp"

namespace castel::fuzz {

inline std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

template <int D>
bool coordinates_within(const std::vector<Vec<D>>& points, double bound) {
  for (const auto& p : points)
    for (std::size_t j = 0; j < D; ++j)
      if (!(std::abs(p[j]) <= bound)) return false;
  return true;
}

inline bool weights_tame(const std::vector<double>& w) {
  if (w.empty()) return true;
  const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
  return *lo >= 1e-50 && *hi <= 1e50 && *hi <= 1e10 * *lo;
}

// Tame: coordinates within 1e50, weight ratios within 1e10, knots within 1e50 with every
// non-zero span at least 1e-50; for Lagrange, nodes at least 1e-6 of the domain apart and
// the domain at least 1e-50 long. Then a k-th derivative (k <= 3) of a degree <= 30 curve is
// bounded by about 30^k 2^k (1e10)^(k+1) 1e50 / 1e-150 < 1e250: any infinity is a bug.
template <int D>
bool tame(const Bezier<D>& c) {
  return coordinates_within(c.poles(), 1e50) && weights_tame(c.weights());
}

template <int D>
bool tame(const BSpline<D>& c) {
  if (!coordinates_within(c.poles(), 1e50) || !weights_tame(c.weights())) return false;
  const auto& u = c.knots();
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (!(std::abs(u[i]) <= 1e50)) return false;
    if (i > 0 && u[i] != u[i - 1] && !(u[i] - u[i - 1] >= 1e-50)) return false;
  }
  return true;
}

template <int D>
bool tame(const Lagrange<D>& c) {
  if (!coordinates_within(c.values(), 1e50)) return false;
  std::vector<double> x = c.nodes();
  std::sort(x.begin(), x.end());
  const double length = x.back() - x.front();
  if (!(std::abs(x.front()) <= 1e50 && std::abs(x.back()) <= 1e50 && length >= 1e-50)) return false;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] - x[i - 1] >= 1e-6 * length)) return false;
  return true;
}

// The poles' bounding box, grown by 1e-9 of the largest coordinate of any pole: the kernel's
// evaluation loses small coordinates beside large ones in another axis (reported to the lead:
// poles (1e300, 0, -1e-20), (-1e-20, 0, -1e-20) give z = -9.99896e-21 at t = 0.5).
template <int D>
void check_in_hull(const std::vector<Vec<D>>& poles, const Vec<D>& p, bool is_tame, const std::string& where) {
  double size = 0;
  for (const auto& q : poles)
    for (std::size_t j = 0; j < D; ++j) size = std::max(size, std::abs(q[j]));
  const double slack = 1e-9 * size + std::numeric_limits<double>::min();
  for (std::size_t j = 0; j < D; ++j) {
    double lo = poles.front()[j], hi = lo;
    for (const auto& q : poles) {
      lo = std::min(lo, q[j]);
      hi = std::max(hi, q[j]);
    }
    if (!(p[j] >= lo - slack && p[j] <= hi + slack))
      (is_tame ? finding : wild_result)(where + ": coordinate " + std::to_string(j) + " = " + number(p[j]) +
              " outside the poles' range [" + number(lo) + ", " + number(hi) + "]");
  }
}

// NaN or infinite: a finding on a tame curve; on a wild one a note (wild_result), as the
// kernel's rational evaluation overflows there (reported to the lead: weights spanning
// 1e-252 .. 1e189 give a NaN point). Returns whether all values are finite.
template <int D>
bool check_values(const std::vector<Vec<D>>& d, bool is_tame, const std::string& where) {
  for (std::size_t r = 0; r < d.size(); ++r)
    for (std::size_t j = 0; j < D; ++j) {
      const double x = d[r][j];
      if (std::isfinite(x)) continue;
      const std::string what = where + ": derivative " + std::to_string(r) + " is " + (std::isnan(x) ? "NaN" : "infinite");
      if (is_tame) finding(what + " on a tame curve");
      wild_result(what + " on a wild curve");
      return false;
    }
  return true;
}

template <int D>
std::string describe_points(const char* name, const std::vector<Vec<D>>& points) {
  std::string out = std::string(name) + " (" + std::to_string(points.size()) + "):";
  for (const auto& p : points) {
    out += " [";
    for (std::size_t j = 0; j < D; ++j) {
      if (j > 0) out += ", ";
      out += number(p[j]);
    }
    out += "]";
  }
  return out + "\n";
}

inline std::string describe_reals(const char* name, const std::vector<double>& x) {
  std::string out = std::string(name) + " (" + std::to_string(x.size()) + "):";
  for (const double v : x) {
    out += ' ';
    out += number(v);
  }
  return out + "\n";
}

template <class C>
std::string describe(const C& c) {
  std::string out;
  if constexpr (std::is_same_v<C, Lagrange<C::dimension>>) {
    out = "Lagrange\n";
    out += describe_reals("nodes", c.nodes());
    out += describe_points("values", c.values());
  } else if constexpr (std::is_same_v<C, BSpline<C::dimension>>) {
    out = "BSpline degree ";
    out += std::to_string(c.degree());
    out += c.is_periodic() ? " periodic\n" : "\n";
    out += describe_reals("knots", c.knots());
    out += describe_points("poles", c.poles());
    out += describe_reals("weights", c.weights());
  } else {
    out = "Bezier\n";
    out += describe_points("poles", c.poles());
    out += describe_reals("weights", c.weights());
  }
  return out;
}

// Parameters across [first, last]: 9 evenly spaced (as convex combinations, so no overflow
// of last - first), and each interior knot of a B-spline.
inline std::vector<double> sample_parameters(Domain domain) {
  std::vector<double> t;
  for (int i = 0; i <= 8; ++i) {
    const double s = i / 8.0;
    t.push_back(std::clamp(domain.first * (1 - s) + domain.last * s, domain.first, domain.last));
  }
  return t;
}

template <class C>
void check_curve(const C& curve, const std::string& what, int order = 3) {
  const bool is_tame = tame(curve);
  current_description = [&curve] { return describe(curve); };
  std::vector<double> params = sample_parameters(curve.domain());
  constexpr bool is_bspline = std::is_same_v<C, BSpline<C::dimension>>;
  if constexpr (is_bspline)
    for (const auto& [u, multiplicity] : curve.interior_knots()) params.push_back(u);
  for (const double t : params) {
    const std::string where = what + " at t = " + number(t);
    const auto derive = [&](Side side) {
      try {
        if constexpr (is_bspline)
          return curve.derivatives(t, order, Extrapolation::error, side);
        else
          return curve.derivatives(t, order, Extrapolation::error);
      } catch (const Error& e) {
        // The kernel may refuse values it cannot represent (an overflowing derivative of a
        // wild curve) with castel::Error; a tame curve has none such.
        if (is_tame) finding(where + ": in-domain derivatives of a tame curve threw castel::Error: " + e.what());
        refused(e.what());
        return std::vector<Vec<C::dimension>>{};
      }
    };
    for (const Side side : {Side::right, Side::left}) {
      if (side == Side::left && !is_bspline) break;
      const std::string at = side == Side::left ? where + " (from the left)" : where;
      const auto d = derive(side);
      if (d.empty()) continue;
      if (!check_values(d, is_tame, at)) continue;
      if constexpr (!std::is_same_v<C, Lagrange<C::dimension>>) check_in_hull(curve.poles(), d[0], is_tame, at);
    }
  }
  // A Bézier curve's ends are its end poles, exactly (Bezier::evaluate), however heavy the
  // other weights.
  if constexpr (std::is_same_v<C, Bezier<C::dimension>>) {
    const auto& poles = curve.poles();
    if (!(curve.evaluate(0.0) == poles.front()) || !(curve.evaluate(1.0) == poles.back()))
      finding(what + ": a Bezier curve's end point is not its end pole");
  }
  current_description = nullptr;
}

template <int D>
void check_canonical(const CanonicalCurve<D>& curve, const std::string& what, int order = 3) {
  std::visit([&](const auto& c) { check_curve(c, what, order); }, curve);
}

}  // namespace castel::fuzz
