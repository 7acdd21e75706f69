#include "castel/curve_features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <span>
#include <limits>
#include <string>
#include <utility>

#include "castel/bezier_subdivision.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/compensated_de_boor.hpp"
#include "castel/double_double.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// A polynomial in Bernstein form, its coefficients in double-double, with, for each
// coefficient, the sum of the magnitudes of the terms it was computed from: its rounding
// error is a small multiple of eps^2 times that. In doubles (eps times that) the
// coefficients of a high-degree feature polynomial lose their signs where the curve is
// nearly singular: a near-cusp's curvature extremum went missing on a degree-21 rational
// curve, and others moved by 1e-2 in t.
struct Bernstein {
  std::vector<DoubleDouble> c;
  std::vector<double> mag;
  int degree() const { return static_cast<int>(c.size()) - 1; }
};

// C(n, 0..n) in double-double: each step c (n - k + 1) / k has a relative error of a few
// eps^2, so the binomials of degree 200 are good to about 1e-29.
std::vector<DoubleDouble> binomials(int n) {
  std::vector<DoubleDouble> b{DoubleDouble(1.0)};
  for (int k = 1; k <= n; ++k)
    b.push_back(b.back() * DoubleDouble(static_cast<double>(n - k + 1)) / DoubleDouble(static_cast<double>(k)));
  return b;
}

// (f g)_k = sum_{i+j=k} C(m,i) C(n,j) / C(m+n,k) f_i g_j (Farouki and Rajan 1988, eq. 7):
// summed in the scaled basis (C(m,i) f_i times C(n,j) g_j), divided by C(m+n,k) once.
Bernstein product(const Bernstein& f, const Bernstein& g) {
  const int m = f.degree(), n = g.degree();
  const auto bm = binomials(m), bn = binomials(n), bmn = binomials(m + n);
  std::vector<DoubleDouble> fs(f.c.size()), gs(g.c.size());
  for (std::size_t i = 0; i < fs.size(); ++i) fs[i] = bm[i] * f.c[i];
  for (std::size_t j = 0; j < gs.size(); ++j) gs[j] = bn[j] * g.c[j];
  Bernstein r{std::vector<DoubleDouble>(static_cast<std::size_t>(m + n + 1)),
              std::vector<double>(static_cast<std::size_t>(m + n + 1), 0.0)};
  for (std::size_t i = 0; i < fs.size(); ++i)
    for (std::size_t j = 0; j < gs.size(); ++j) {
      r.c[i + j] += fs[i] * gs[j];
      r.mag[i + j] += bm[i].hi * bn[j].hi * f.mag[i] * g.mag[j];
    }
  for (std::size_t k = 0; k < r.c.size(); ++k) {
    r.c[k] = r.c[k] / bmn[k];
    r.mag[k] /= bmn[k].hi;
  }
  return r;
}

// a + s b, of the same degree.
Bernstein combine(const Bernstein& a, double s, const Bernstein& b) {
  Bernstein r = a;
  for (std::size_t k = 0; k < r.c.size(); ++k) {
    r.c[k] += DoubleDouble(s) * b.c[k];
    r.mag[k] += std::fabs(s) * b.mag[k];
  }
  return r;
}

// d/dt: m (f_{i+1} - f_i), degree m - 1 (m >= 1).
Bernstein derivative(const Bernstein& f) {
  const int m = f.degree();
  Bernstein r;
  for (std::size_t i = 0; i + 1 < f.c.size(); ++i) {
    r.c.push_back(DoubleDouble(static_cast<double>(m)) * (f.c[i + 1] - f.c[i]));
    r.mag.push_back(m * (f.mag[i + 1] + f.mag[i]));
  }
  return r;
}

// x' and y' of a polynomial Bézier curve divided by its degree and by a power of two: a
// positive factor, which changes no sign, chosen so that the products neither overflow nor
// underflow; the powers of two are exact. Empty when the curve is one point.
std::pair<Bernstein, Bernstein> hodograph_coordinates(const Bezier<2>& curve) {
  const auto& P = curve.poles();
  double big = 0;
  for (const auto& p : P) big = std::fmax(big, max_abs(p));
  if (!(big > 0)) return {};
  const int e1 = std::ilogb(big);
  std::vector<std::array<DoubleDouble, 2>> d;  // the differences, exactly
  double dbig = 0;
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    std::array<DoubleDouble, 2> q;
    for (std::size_t j = 0; j < 2; ++j) {
      q[j] = dd::two_sum(std::ldexp(P[i + 1][j], -e1), -std::ldexp(P[i][j], -e1));
      dbig = std::fmax(dbig, std::fabs(q[j].hi));
    }
    d.push_back(q);
  }
  if (!(dbig > 0)) return {};
  const int e2 = std::ilogb(dbig);
  Bernstein x, y;
  for (const auto& q : d) {
    x.c.push_back({std::ldexp(q[0].hi, -e2), std::ldexp(q[0].lo, -e2)});
    y.c.push_back({std::ldexp(q[1].hi, -e2), std::ldexp(q[1].lo, -e2)});
  }
  for (Bernstein* f : {&x, &y})
    for (const auto& v : f->c) f->mag.push_back(std::fabs(v.hi));
  return {x, y};
}

// The homogeneous coordinates (w (P - P0), w) of a rational Bézier curve as Bernstein
// polynomials. Translated to the first pole: curvature does not see translations, and the
// cancellation in det(H, H', H'') is then relative to the curve's size, not its position.
// (X, Y) and W are scaled by powers of two (positive factors: no sign changes). Empty when
// the curve is one point.
struct Homogeneous {
  Bernstein x, y, w;
};

Homogeneous homogeneous_coordinates(const Bezier<2>& curve) {
  const auto& P = curve.poles();
  double big = 0, wbig = 0;
  std::vector<std::array<DoubleDouble, 2>> q;  // P - P0, exactly
  for (std::size_t i = 0; i < P.size(); ++i) {
    q.push_back({dd::two_sum(P[i][0], -P[0][0]), dd::two_sum(P[i][1], -P[0][1])});
    big = std::fmax(big, std::fmax(std::fabs(q.back()[0].hi), std::fabs(q.back()[1].hi)));
    wbig = std::fmax(wbig, curve.weight(static_cast<int>(i)));
  }
  if (!(big > 0)) return {};
  const int e = std::ilogb(big), ew = std::ilogb(wbig);
  Homogeneous h;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double w = std::ldexp(curve.weight(static_cast<int>(i)), -ew);
    for (std::size_t j = 0; j < 2; ++j) {
      const DoubleDouble v = DoubleDouble(w) * DoubleDouble(std::ldexp(q[i][j].hi, -e), std::ldexp(q[i][j].lo, -e));
      (j == 0 ? h.x : h.y).c.push_back(v);
    }
    h.w.c.push_back(DoubleDouble(w));
  }
  for (Bernstein* f : {&h.x, &h.y, &h.w})
    for (const auto& v : f->c) f->mag.push_back(std::fabs(v.hi));
  return h;
}

// det(H, H', H''), of degree 3p - 3: C' x C'' = det / W^3 (Farin, "Curves and Surfaces for
// CAGD", §13.3 for the curvature of rational curves), so it has the sign of the curvature.
Bernstein homogeneous_determinant(const Homogeneous& h) {
  const Bernstein x1 = derivative(h.x), y1 = derivative(h.y), w1 = derivative(h.w);
  const Bernstein x2 = derivative(x1), y2 = derivative(y1), w2 = derivative(w1);
  const Bernstein a = combine(product(y1, w2), -1.0, product(w1, y2));
  const Bernstein b = combine(product(x1, w2), -1.0, product(w1, x2));
  const Bernstein c = combine(product(x1, y2), -1.0, product(y1, x2));
  return combine(combine(product(h.x, a), -1.0, product(h.y, b)), 1.0, product(h.w, c));
}

// kappa = det W^3 / |G|^3 with G = W H' - W' H (the (x, y) part, C' = G / W^2), so
// kappa' = W^2 ((det' W + 3 det W') |G|^2 - 3 det W (G . G')) / |G|^5: the bracket, of
// degree 8p - 6.
Bernstein rational_curvature_derivative_numerator(const Homogeneous& h) {
  const Bernstein det = homogeneous_determinant(h);
  const Bernstein w1 = derivative(h.w);
  const Bernstein gx = combine(product(h.w, derivative(h.x)), -1.0, product(w1, h.x));
  const Bernstein gy = combine(product(h.w, derivative(h.y)), -1.0, product(w1, h.y));
  const Bernstein speed2 = combine(product(gx, gx), 1.0, product(gy, gy));
  const Bernstein tangential = combine(product(gx, derivative(gx)), 1.0, product(gy, derivative(gy)));
  const Bernstein growth = combine(product(derivative(det), h.w), 3.0, product(det, w1));
  return combine(product(growth, speed2), -3.0, product(product(det, h.w), tangential));
}

// True when every coefficient is below its rounding bound in doubles, 8 (degree + 8) eps
// times its magnitude (a piece straight, or of constant curvature, to the rounding of a
// double computation: it carries no sign); otherwise the coefficients below that bound in
// double-double, eps^2 instead of eps, become 0.
bool snap_to_zero(Bernstein& f) {
  const double k = 8.0 * (f.degree() + 8) * eps;
  bool all_small = true;
  for (std::size_t i = 0; i < f.c.size(); ++i)
    if (std::fabs(f.c[i].hi) > k * f.mag[i]) all_small = false;
  if (all_small) return true;
  for (std::size_t i = 0; i < f.c.size(); ++i)
    if (std::fabs(f.c[i].hi) <= k * eps * f.mag[i]) f.c[i] = DoubleDouble();
  return false;
}

// x'y'' - y'x'', degree 2p - 3 (p >= 2); det(H, H', H'') when rational. Empty for a point.
Bernstein signed_area_polynomial(const Bezier<2>& curve) {
  if (curve.is_rational()) {
    const Homogeneous h = homogeneous_coordinates(curve);
    return h.x.c.empty() ? Bernstein{} : homogeneous_determinant(h);
  }
  const auto [x1, y1] = hodograph_coordinates(curve);
  if (x1.c.empty()) return {};
  const Bernstein x2 = derivative(x1), y2 = derivative(y1);
  return combine(product(x1, y2), -1.0, product(y1, x2));
}

// (x'y''' - y'x''')(x'^2 + y'^2) - 3 (x'y'' - y'x'')(x'x'' + y'y''), degree 4p - 6 (p >= 2).
// x'y''' - y'x''' is the derivative of x'y'' - y'x''.
Bernstein curvature_derivative_numerator(const Bezier<2>& curve) {
  if (curve.is_rational()) {
    const Homogeneous h = homogeneous_coordinates(curve);
    return h.x.c.empty() ? Bernstein{} : rational_curvature_derivative_numerator(h);
  }
  const auto [x1, y1] = hodograph_coordinates(curve);
  if (x1.c.empty()) return {};
  const Bernstein x2 = derivative(x1), y2 = derivative(y1);
  const Bernstein area = combine(product(x1, y2), -1.0, product(y1, x2));
  const Bernstein speed2 = combine(product(x1, x1), 1.0, product(y1, y1));
  const Bernstein tangential = combine(product(x1, x2), 1.0, product(y1, y2));
  return combine(product(derivative(area), speed2), -3.0, product(area, tangential));
}

int sign(double v) { return (v > 0) - (v < 0); }
int sign(const DoubleDouble& v) { return sign(v.hi); }  // normalised: hi carries the sign

using Coefficients = std::vector<DoubleDouble>;

int first_sign(const Coefficients& b) {
  for (const auto& v : b)
    if (sign(v) != 0) return sign(v);
  return 0;
}

int last_sign(const Coefficients& b) {
  for (auto it = b.rbegin(); it != b.rend(); ++it)
    if (sign(*it) != 0) return sign(*it);
  return 0;
}

int sign_variations(const Coefficients& b) {
  int count = 0, previous = 0;
  for (const auto& v : b) {
    const int s = sign(v);
    if (s == 0) continue;
    if (previous != 0 && s != previous) ++count;
    previous = s;
  }
  return count;
}

// de Casteljau in double-double at r.
DoubleDouble value_at(Coefficients q, double r) {
  for (std::size_t level = 1; level < q.size(); ++level)
    for (std::size_t i = 0; i + level < q.size(); ++i) q[i] = q[i] + DoubleDouble(r) * (q[i + 1] - q[i]);
  return q[0];
}

// The one sign change in (a, c) (one sign variation of b): bisection until the bracket is
// at most tol wide, or cannot shrink in doubles.
double bisect(const Coefficients& b, double a, double c, double tol) {
  const int sa = first_sign(b);
  double lo = a, hi = c;
  while (hi - lo > tol) {
    const double mid = lo + 0.5 * (hi - lo);
    if (!(mid > lo && mid < hi)) break;
    const int s = sign(value_at(b, (mid - a) / (c - a)));
    if (s == 0) return mid;
    (s == sa ? lo : hi) = mid;
  }
  return lo + 0.5 * (hi - lo);
}

// Appends the parameters in (a, c) where the polynomial with coefficients b over [a, c]
// changes sign, in increasing order.
void isolate(const Coefficients& b, double a, double c, double tol, std::vector<double>& roots) {
  const int v = sign_variations(b);
  if (v == 0) return;
  if (v == 1) {
    roots.push_back(bisect(b, a, c, tol));
    return;
  }
  const double m = a + 0.5 * (c - a);
  if (c - a <= tol || !(m > a && m < c)) {
    // A cluster narrower than tol: it changes the sign iff its ends differ.
    if (first_sign(b) != last_sign(b)) roots.push_back(m);
    return;
  }
  const auto [left, right] = detail::de_casteljau_split(b, 0.5);
  isolate(left, a, m, tol, roots);
  if (sign(left.back()) == 0 && last_sign(left) != 0 && last_sign(left) != first_sign(right))
    roots.push_back(m);  // an exact root on the split
  isolate(right, m, c, tol, roots);
}

// The sign changes of f over [first, last] and its signs just inside both ends (0 when f is
// identically 0 to rounding).
struct SignChanges {
  std::vector<double> roots;
  int start_sign = 0, end_sign = 0;
};

SignChanges sign_changes(Bernstein f, double first, double last, double tol) {
  SignChanges s;
  if (f.c.empty() || snap_to_zero(f)) return s;
  isolate(f.c, first, last, tol, s.roots);
  s.start_sign = first_sign(f.c);
  s.end_sign = last_sign(f.c);
  return s;
}

enum class Feature { inflection, curvature_extremum };

// The sign at t of the feature's function, computed from the curve's own derivatives in
// double-double (compensated de Boor, not rounded): x'y'' - y'x'' or
// (x'y''' - y'x''')(x'^2 + y'^2) - 3 (x'y'' - y'x'')(x'x'' + y'y''), of the Cartesian
// derivatives of a rational curve too (the same signs as det(H, H', H'') and the rational
// bracket). Its error is about eps^2 of the terms, where the Bernstein coefficients formed in
// doubles carry eps of them: the roots they give move by that over the function's slope,
// more than the tolerance at high degrees (rational curves of degree 15 to 22: up to 1e-2).
using SignAt = std::function<int(double, Side)>;

// The largest |coordinate|'s binary exponent, 0 for a zero vector.
int exponent(const DoubleDoubleVec<2>& v) {
  const double m = std::fmax(std::fabs(v[0].hi), std::fabs(v[1].hi));
  return m > 0 ? std::ilogb(m) : 0;
}

// d[1..3] are scaled first to d_k s c^k with s, c powers of two making |d1| and |d2| about 1
// (c = 2^(e1 - e2), s = 2^(e2 - 2 e1)): both functions are homogeneous (s^2 c^3 and
// s^4 c^6), so their signs do not change, and the products neither overflow nor underflow
// for curves of any size or speed.
int feature_sign(std::span<DoubleDoubleVec<2>> d, Feature kind) {
  const int e1 = exponent(d[1]), e2 = exponent(d[2]);
  for (int k = 1; k <= (kind == Feature::inflection ? 2 : 3); ++k) {
    const int e = (e2 - 2 * e1) + k * (e1 - e2);
    for (auto& x : d[static_cast<std::size_t>(k)]) x = {std::ldexp(x.hi, e), std::ldexp(x.lo, e)};
  }
  const auto cross = [](const DoubleDoubleVec<2>& a, const DoubleDoubleVec<2>& b) { return a[0] * b[1] - a[1] * b[0]; };
  const auto dot2 = [](const DoubleDoubleVec<2>& a, const DoubleDoubleVec<2>& b) { return a[0] * b[0] + a[1] * b[1]; };
  const DoubleDouble f =
      kind == Feature::inflection
          ? cross(d[1], d[2])
          : cross(d[1], d[3]) * dot2(d[1], d[1]) - DoubleDouble(3.0) * cross(d[1], d[2]) * dot2(d[1], d[2]);
  return sign(f.hi);  // hi + lo is normalised: hi carries the sign
}

SignAt accurate_sign(const Bezier<2>& curve, Feature kind) {
  return [&curve, kind](double t, Side) {
    std::array<DoubleDoubleVec<2>, 4> d;
    compensated_bezier_derivatives<2, DoubleDoubleVec<2>>(curve.poles(), curve.weights(), t, std::span(d));
    return feature_sign(d, kind);
  };
}

SignAt accurate_sign(const BSpline<2>& curve, Feature kind) {
  return [&curve, kind](double t, Side side) {
    const auto piece = curve.span_piece(curve.find_span(t, side));
    std::array<DoubleDoubleVec<2>, 4> d;
    compensated_derivatives<2, DoubleDoubleVec<2>>(curve.degree(), piece.knots, piece.poles, piece.weights, t,
                                                   std::span(d));
    return feature_sign(d, kind);
  };
}

// Each root r found on the Bernstein coefficients in (a, c), moved to the accurate sign
// change near it: a bracket around r grown by factors of 8 from tol up to halfway to its
// neighbours, then bisection to tol on the accurate signs. A root whose neighbourhood shows
// no accurate sign change (the function flat to eps^2) stays where it was found.
void refine(std::vector<double>& roots, double a, double c, double tol, const SignAt& sign_at) {
  const std::vector<double> found = roots;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const double r = found[i];
    const double lo_limit = i == 0 ? a : 0.5 * (found[i - 1] + r);
    const double hi_limit = i + 1 == found.size() ? c : 0.5 * (r + found[i + 1]);
    double lo = r, hi = r;
    int s_lo = 0, s_hi = 0;
    for (double delta = tol;; delta *= 8) {
      lo = std::max(r - delta, lo_limit);
      hi = std::min(r + delta, hi_limit);
      s_lo = sign_at(lo, Side::right);
      s_hi = sign_at(hi, Side::left);
      if ((s_lo != 0 && s_hi != 0 && s_lo != s_hi) || (lo == lo_limit && hi == hi_limit)) break;
    }
    if (s_lo == 0 || s_hi == 0 || s_lo == s_hi) continue;
    while (hi - lo > tol) {
      const double mid = lo + 0.5 * (hi - lo);
      if (!(mid > lo && mid < hi)) break;
      const int s = sign_at(mid, Side::right);
      if (s == 0) {
        lo = hi = mid;
        break;
      }
      (s == s_lo ? lo : hi) = mid;
    }
    roots[i] = lo + 0.5 * (hi - lo);
  }
}

// Sign changes closer together than tol count by parity (curve_features.hpp): each run of
// roots with gaps of at most tol becomes its middle one when it is odd, nothing when even.
// Double-double noise splits a multiple root into such a run (a cusp's triple extremum into
// three roots 4e-15 apart).
void merge_clusters(std::vector<double>& roots, double tol) {
  std::vector<double> merged;
  for (std::size_t i = 0; i < roots.size();) {
    std::size_t j = i;
    while (j + 1 < roots.size() && roots[j + 1] - roots[j] <= tol) ++j;
    if ((j - i) % 2 == 0) merged.push_back(roots[i + (j - i) / 2]);
    i = j + 1;
  }
  roots = std::move(merged);
}

// The roots of one piece [a, c] refined and merged; those within tol of an end are the
// end's (a Bézier curve's ends are never reported, a knot's change is reported at the knot),
// so they leave the list and flip the sign on that side: a feature exactly at a knot (the
// ellipse's vertices) comes out as the knot, not as noise 1e-15 inside a piece.
void settle(SignChanges& s, double a, double c, double tol, const SignAt& sign_at) {
  refine(s.roots, a, c, tol, sign_at);
  merge_clusters(s.roots, tol);
  const auto near_start = std::count_if(s.roots.begin(), s.roots.end(), [&](double r) { return r - a <= tol; });
  const auto near_end = std::count_if(s.roots.begin(), s.roots.end(), [&](double r) { return c - r <= tol; });
  if (near_start % 2 == 1) s.start_sign = -s.start_sign;
  if (near_end % 2 == 1) s.end_sign = -s.end_sign;
  std::erase_if(s.roots, [&](double r) { return r - a <= tol || c - r <= tol; });
}

double checked_tolerance(double tolerance, const Domain& d) {
  if (tolerance == -1) return default_feature_tolerance(d);
  check_finite(tolerance, "tolerance");
  if (!(tolerance > 0))
    throw Error("tolerance = " + fmt_number(tolerance) +
                " must be > 0 (or -1 for 1e-14 of the domain length)");
  return tolerance;
}

Bernstein feature_polynomial(const Bezier<2>& curve, Feature kind) {
  return kind == Feature::inflection ? signed_area_polynomial(curve) : curvature_derivative_numerator(curve);
}

std::vector<double> bezier_features(const Bezier<2>& curve, double tolerance, Feature kind) {
  const double tol = checked_tolerance(tolerance, curve.domain());
  if (curve.degree() < 2) return {};
  SignChanges s = sign_changes(feature_polynomial(curve, kind), 0.0, 1.0, tol);
  settle(s, 0.0, 1.0, tol, accurate_sign(curve, kind));
  return s.roots;
}

std::vector<double> bspline_features(const BSpline<2>& curve, double tolerance, Feature kind) {
  const Domain dom = curve.domain();
  const double tol = checked_tolerance(tolerance, dom);
  if (curve.degree() < 2) return {};
  std::vector<double> result;
  int carried = 0, first_carried = 0;  // the sign before the current piece; the first one
  double carried_at = dom.first;       // where the last curved piece ended
  const SignAt sign_at = accurate_sign(curve, kind);
  for (const auto& piece : decompose_to_bezier(curve)) {
    SignChanges s = sign_changes(feature_polynomial(piece.curve, kind), piece.first, piece.last, tol);
    settle(s, piece.first, piece.last, tol, sign_at);
    if (s.start_sign == 0) continue;  // straight (or constant curvature): no sign
    if (carried != 0 && s.start_sign != carried) result.push_back(carried_at);
    if (first_carried == 0) first_carried = s.start_sign;
    result.insert(result.end(), s.roots.begin(), s.roots.end());
    carried = s.end_sign;
    carried_at = piece.last;
  }
  if (curve.is_periodic() && carried != 0 && carried != first_carried) {
    if (carried_at == dom.last)
      result.insert(result.begin(), dom.first);
    else
      result.push_back(carried_at);
  }
  return result;
}

}  // namespace

double default_feature_tolerance(const Domain& domain) {
  // A parameter is not held more finely than its ulp.
  const double end = std::fmax(std::fabs(domain.first), std::fabs(domain.last));
  return std::fmax(1e-14 * domain.length(), 2 * (std::nextafter(end, HUGE_VAL) - end));
}

std::vector<double> inflections(const Bezier<2>& curve, double tolerance) {
  return bezier_features(curve, tolerance, Feature::inflection);
}

std::vector<double> inflections(const BSpline<2>& curve, double tolerance) {
  return bspline_features(curve, tolerance, Feature::inflection);
}

std::vector<double> curvature_extrema(const Bezier<2>& curve, double tolerance) {
  return bezier_features(curve, tolerance, Feature::curvature_extremum);
}

std::vector<double> curvature_extrema(const BSpline<2>& curve, double tolerance) {
  return bspline_features(curve, tolerance, Feature::curvature_extremum);
}

}  // namespace castel
