#include "castel/chord_deviation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>


namespace castel {

namespace {

// The loops below take the degree as a template argument N, 1 to fixed_degrees, or 0 for any
// degree (read at run time): the same arithmetic in the same order, which a known count lets
// the compiler unroll (a tessellation runs them dozens of times a chord).
constexpr std::size_t fixed_degrees = 15;

template <std::size_t N>
using Degree = std::integral_constant<std::size_t, N>;

template <class F, std::size_t... K>
auto with_degree(std::size_t n, F&& f, std::index_sequence<K...>) {
  decltype(f(Degree<0>{})) result{};
  const bool fixed = ((n == K + 1 && (result = f(Degree<K + 1>{}), true)) || ...);
  if (!fixed) result = f(Degree<0>{});
  return result;
}

// f(Degree<n>{}) for degrees up to fixed_degrees, else f(Degree<0>{}).
template <class F>
auto with_degree(std::size_t n, F&& f) {
  return with_degree(n, f, std::make_index_sequence<fixed_degrees>{});
}

// The largest value on [0, 1] of f/g, f = a0 + a1 u + a2 u^2, g = b0 + b1 u + b2 u^2 > 0 there:
// at an end or where f'g - fg' = (a1 b0 - a0 b1) + 2 (a2 b0 - a0 b2) u + (a2 b1 - a1 b2) u^2
// vanishes (the cubic terms cancel).
double max_ratio(double a0, double a1, double a2, double b0, double b1, double b2) {
  if (b1 == 0 && b2 == 0) {
    // A constant denominator (a polynomial piece's): f's largest value over b0, one division
    // (x / b0 is monotone in x, so this is the largest of the ratios, to the bit).
    const auto f = [&](double u) { return a0 + u * (a1 + u * a2); };
    double top = std::max(f(0.0), f(1.0));
    if (const double c0 = a1 * b0, c1 = 2 * (a2 * b0); c1 != 0)
      if (const double u = -c0 / c1; u > 0 && u < 1) top = std::max(top, f(u));
    return b0 == 1 ? top : top / b0;
  }
  const auto ratio = [&](double u) { return (a0 + u * (a1 + u * a2)) / (b0 + u * (b1 + u * b2)); };
  double best = std::max(ratio(0.0), ratio(1.0));
  const double c0 = a1 * b0 - a0 * b1, c1 = 2 * (a2 * b0 - a0 * b2), c2 = a2 * b1 - a1 * b2;
  const auto consider = [&](double u) {
    if (u > 0 && u < 1) best = std::max(best, ratio(u));
  };
  const double scale = std::max({std::abs(c0), std::abs(c1), std::abs(c2)});
  if (scale == 0) return best;
  if (std::abs(c2) <= 1e-14 * scale) {
    if (c1 != 0) consider(-c0 / c1);
    return best;
  }
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (disc < 0) return best;
  // The stable pair of roots (no cancellation between -c1 and the root of the discriminant).
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  consider(q / c2);
  if (q != 0) consider(c0 / q);
  return best;
}

// Splits the Bernstein coefficients p[0..m) at 1/2 (de Casteljau): p becomes the right half,
// `left` the left half.
template <std::size_t M>
void halve(double* p, double* left, std::size_t m_any) {
  const std::size_t m = M ? M : m_any;
  left[0] = p[0];
  for (std::size_t r = 1; r < m; ++r) {
    for (std::size_t i = 0; i + r < m; ++i) p[i] = 0.5 * (p[i] + p[i + 1]);
    left[r] = p[0];
  }
}

// The largest (or, `lowest`, the smallest) coefficient of each quarter of the Bernstein
// polynomial q[0..m), m <= 32 (M: m if fixed).
template <std::size_t M>
std::array<double, 4> quarter_extremes(const double* q, std::size_t m_any, bool lowest) {
  if constexpr (M > 0) {
    // The same halvings on values, the two halves' own halvings side by side (pairs: the
    // same operations on each, which the compiler can do two at a time). Each level sums
    // without the factor 1/2, which is put back once a coefficient leaves the triangle:
    // 0.5 (a + b) level by level is 2^-r times the plain sums to the bit (scaling by a power
    // of two commutes with rounding), and the chain of dependent operations is half as long.
    constexpr auto power_of_half = [] {
      std::array<double, M> t{};
      t[0] = 1;
      for (std::size_t r = 1; r < M; ++r) t[r] = 0.5 * t[r - 1];
      return t;
    }();
    std::array<double, M> p;
    std::copy(q, q + M, p.begin());
    std::array<std::array<double, 2>, M> halves, lefts;  // [k][0]: [0, 1/2]'s, [k][1]: [1/2, 1]'s
    halves[0][0] = p[0];
    for (std::size_t r = 1; r < M; ++r) {
      for (std::size_t i = 0; i + r < M; ++i) p[i] = p[i] + p[i + 1];
      halves[r][0] = p[0] * power_of_half[r];
    }
    for (std::size_t i = 0; i < M; ++i) halves[i][1] = p[i] * power_of_half[M - 1 - i];
    lefts[0] = halves[0];
    for (std::size_t r = 1; r < M; ++r) {
      for (std::size_t i = 0; i + r < M; ++i)
        for (std::size_t k = 0; k < 2; ++k) halves[i][k] = halves[i][k] + halves[i + 1][k];
      for (std::size_t k = 0; k < 2; ++k) lefts[r][k] = halves[0][k] * power_of_half[r];
    }
    for (std::size_t i = 0; i < M; ++i)
      for (std::size_t k = 0; k < 2; ++k) halves[i][k] *= power_of_half[M - 1 - i];
    // lefts: quarters 0 and 2, halves: quarters 1 and 3.
    std::array<double, 2> e_left = lefts[0], e_right = halves[0];
    for (std::size_t i = 1; i < M; ++i)
      for (std::size_t k = 0; k < 2; ++k) {
        e_left[k] = lowest ? std::min(e_left[k], lefts[i][k]) : std::max(e_left[k], lefts[i][k]);
        e_right[k] = lowest ? std::min(e_right[k], halves[i][k]) : std::max(e_right[k], halves[i][k]);
      }
    return {e_left[0], e_right[0], e_left[1], e_right[1]};
  }
  const std::size_t m = M ? M : m_any;
  std::array<double, 4 * (M ? M : 32)> quarter;  // [0, 1/4), [1/4, 1/2), [1/2, 3/4), [3/4, 1], m each
  double* const q0 = quarter.data();
  double* const q1 = q0 + m;
  double* const q2 = q1 + m;
  double* const q3 = q2 + m;
  std::copy(q, q + m, q3);
  halve<M>(q3, q1, m);  // q1: [0, 1/2], q3: [1/2, 1]
  halve<M>(q1, q0, m);
  halve<M>(q3, q2, m);
  std::array<double, 4> out;
  for (std::size_t k = 0; k < 4; ++k) {
    const double* p = q0 + k * m;
    double e = p[0];
    if (lowest)
      for (std::size_t i = 1; i < m; ++i) e = std::min(e, p[i]);
    else
      for (std::size_t i = 1; i < m; ++i) e = std::max(e, p[i]);
    out[k] = e;
  }
  return out;
}

// An upper bound on max over [0, 1] of c(u) / w(u), c and w given by their Bernstein
// coefficients of one degree below 32, w > 0: on each quarter of [0, 1] (de Casteljau twice)
// c is at most its largest coefficient and w at least its smallest (the convex hull
// property). Infinity where a quarter's w coefficients are not all positive.
template <std::size_t M>
double max_ratio_by_quarters(std::span<const double> c, std::span<const double> w) {
  const std::size_t m = M ? M : c.size();
  const std::array<double, 4> c_max = quarter_extremes<M>(c.data(), m, false);
  bool constant = true;
  for (std::size_t i = 1; i < m; ++i) constant = constant && w[i] == w[0];
  const std::array<double, 4> w_min = constant ? std::array<double, 4>{w[0], w[0], w[0], w[0]}
                                               : quarter_extremes<M>(w.data(), m, true);
  double best = 0;
  if (constant) {  // one division (monotone: the largest ratio is the largest c over w)
    if (!(w[0] > 0)) return std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < 4; ++k) best = std::max(best, c_max[k]);
    return w[0] == 1 ? best : best / w[0];
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (!(w_min[k] > 0)) return std::numeric_limits<double>::infinity();
    best = std::max(best, c_max[k] / w_min[k]);
  }
  return best;
}

// A polynomial cubic piece (weights all w): N less its chord-end interpolant is exactly
// 3u(1-u)((1-u) r1 + u r2). With e along the longer r and r_j = s_j e + rest_j,
// |W(u)| <= (ends + |S(u)| + max |rest_j|) / w, S(u) = 3u(1-u)((1-u) s1 + u s2), whose
// largest |S| is at a root of S' = 3 (s1 + (2 s2 - 4 s1) u + 3 (s1 - s2) u^2): exact for a
// planar piece (the rest is rounding). Lowers `bound` to it; true where the piece is planar
// to 1e-3 of r, so that no other term could do better. Since also |W(u)| >= (|S(u)| - ends -
// max |rest_j|) / w, `truth_above` gets how far across the curve strays at least (less
// rounding), which no halving could go below.
template <int D>
bool planar_cubic_bound(const Vec<D>& r1, const Vec<D>& r2, double ends, double w, double& bound, double& truth_above) {
  // The longer r by squares (one square root: sqrt is monotone).
  const double m1 = dot(r1, r1), m2 = dot(r2, r2), longer = std::sqrt(std::max(m1, m2));
  if (!(longer > 0)) return false;
  const Vec<D> e = (m1 >= m2 ? r1 : r2) * (1 / longer);  // one division
  const double s1 = dot(r1, e), s2 = dot(r2, e);
  const Vec<D> rest1 = r1 - s1 * e, rest2 = r2 - s2 * e;
  const double rest = std::sqrt(std::max(dot(rest1, rest1), dot(rest2, rest2)));
  const auto S = [&](double u) { return std::abs(3 * u * (1 - u) * ((1 - u) * s1 + u * s2)); };
  double top = 0;
  const auto consider = [&](double u) {
    if (u > 0 && u < 1) top = std::max(top, S(u));
  };
  const double a = s1, b = 2 * s2 - 4 * s1, c = 3 * (s1 - s2);
  if (std::abs(c) <= 1e-14 * (std::abs(a) + std::abs(b))) {
    if (b != 0) consider(-a / b);
  } else if (const double disc = b * b - 4 * a * c; disc >= 0) {
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    consider(q / c);
    if (q != 0) consider(a / q);
  }
  const double sum = ends + top + rest;
  bound = std::min(bound, (w == 1 ? sum : sum / w) * (1 + 1e-12));
  const double least = top - ends - rest;
  truth_above = (w == 1 ? least : least / w) * (1 - 1e-12);
  return rest <= 1e-3 * longer;
}

// The split of degree n's interior coefficient j + 1 (chord_deviation.hpp): its place
// f = (j + 1) / n on the chord-end interpolant, and the factor C(n, j + 1) / C(n - 2, j)
// from u (1 - u) G's coefficient to G's; tabled below degree 32.
constexpr double split_lift(std::size_t n, std::size_t j) {
  const double dn = static_cast<double>(n);
  return dn * (dn - 1) / (static_cast<double>(j + 1) * static_cast<double>(n - 1 - j));
}

struct SplitTable {
  std::array<std::array<double, 32>, 32> f{}, lift{};
};

constexpr SplitTable make_split_table() {
  SplitTable t;
  for (std::size_t n = 2; n < 32; ++n)
    for (std::size_t j = 0; j + 2 <= n; ++j) {
      t.f[n][j] = static_cast<double>(j + 1) / static_cast<double>(n);
      t.lift[n][j] = split_lift(n, j);
    }
  return t;
}

constexpr SplitTable split_table = make_split_table();

// min over [0, 1] of b0 + b1 u + b2 u^2.
double min_quadratic(double b0, double b1, double b2) {
  double m = std::min(b0, b0 + b1 + b2);
  if (b2 > 0) {
    const double u = -b1 / (2 * b2);
    if (u > 0 && u < 1) m = std::min(m, b0 + u * (b1 + u * b2));
  }
  return m;
}

}  // namespace

template <int D>
std::vector<Vec<D + 1>> restrict_homogeneous(std::span<const Vec<D + 1>> h, double u0, double u1) {
  std::vector<Vec<D + 1>> q;
  restrict_homogeneous<D>(h, u0, u1, q);
  return q;
}

template <int D>
void restrict_homogeneous(std::span<const Vec<D + 1>> h, double u0, double u1, std::vector<Vec<D + 1>>& q) {
  q.resize(h.size());
  restrict_homogeneous<D>(h, u0, u1, std::span<Vec<D + 1>>(q));
}

namespace {

template <int D, std::size_t N>
void restrict_into(std::span<const Vec<D + 1>> h, double u0, double u1, Vec<D + 1>* out) {
  const std::size_t n = N ? N : h.size() - 1;
  // A fixed degree works on a local copy (no aliasing with h for the compiler to fear).
  std::array<Vec<D + 1>, N + 1> local;
  Vec<D + 1>* const q = N ? local.data() : out;
  std::copy(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(n + 1), q);
  // Left part of the split at u1: q[i] becomes the first point of the i-th level.
  if (u1 < 1) {
    for (std::size_t r = 1; r <= n; ++r)
      for (std::size_t i = n; i >= r; --i) q[i] = (1 - u1) * q[i - 1] + u1 * q[i];
  }
  // Right part of [0, u1] split at u0 / u1.
  if (u0 > 0) {
    const double v = u1 > 0 ? u0 / u1 : 0.0;
    for (std::size_t r = 1; r <= n; ++r)
      for (std::size_t i = 0; i + r <= n; ++i) q[i] = (1 - v) * q[i] + v * q[i + 1];
  }
  if (N) std::copy(q, q + n + 1, out);
}

}  // namespace

template <int D>
void restrict_homogeneous(std::span<const Vec<D + 1>> h, double u0, double u1, std::span<Vec<D + 1>> q) {
  with_degree(h.size() - 1, [&](auto degree) {
    restrict_into<D, degree()>(h, u0, u1, q.data());
    return 0;
  });
}

namespace {

// restrict_into's pass at u1 (the same products in the same order), keeping the last point
// of each level too: the right part.
template <int D, std::size_t N>
void split_into(std::span<const Vec<D + 1>> h, double u, Vec<D + 1>* left, Vec<D + 1>* right) {
  const std::size_t n = N ? N : h.size() - 1;
  std::array<Vec<D + 1>, N + 1> local;
  Vec<D + 1>* const q = N ? local.data() : left;
  std::copy(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(n + 1), q);
  right[n] = q[n];
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t i = n; i >= r; --i) q[i] = (1 - u) * q[i - 1] + u * q[i];
    right[n - r] = q[n];
  }
  if (N) std::copy(q, q + n + 1, left);
}

}  // namespace

template <int D>
void split_homogeneous(std::span<const Vec<D + 1>> h, double u, std::span<Vec<D + 1>> left,
                       std::span<Vec<D + 1>> right) {
  with_degree(h.size() - 1, [&](auto degree) {
    split_into<D, degree()>(h, u, left.data(), right.data());
    return 0;
  });
}

namespace {

// Each pole against the chord: Q = h / w as s = (Q - A).c along the chord and (Q - A) - s c
// across it (returned); `out`: how far s lies outside [0, length]; `coordinate`: raised to
// the pole's largest coordinate. bound_of and hull_bound_of share it, so that their
// farthest-pole terms are equal to the bit.
template <int D>
inline Vec<D> across(const Chord<D>& chord, const Vec<D + 1>& h, double& coordinate, double& out) {
  Vec<D> r;
  const double w = h[D];
  if (w == 1) {  // a polynomial piece's: no division (h_i / 1 is h_i exactly)
    for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) {
      coordinate = std::max(coordinate, std::abs(h[k]));
      r[k] = h[k] - chord.A[k];
    }
  } else {
    const double inverse = 1 / w;
    for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) {
      const double q = h[k] * inverse;
      coordinate = std::max(coordinate, std::abs(q));
      r[k] = q - chord.A[k];
    }
  }
  const double s = dot(r, chord.c);
  out = std::max(std::max(0.0, -s), s - chord.length);
  return r - s * chord.c;
}

// The rounding allowance of the header's comment.
double rounding_of(std::size_t n, double coordinate) {
  return 8.0 * static_cast<double>(n + 2) * std::numeric_limits<double>::epsilon() * coordinate;
}

// A chord of (nearly) no length, which bound_of measures from A alone.
bool degenerate(double length, double coordinate) { return !(length > 1e-12 * coordinate) || length == 0; }

// The farthest pole's distance to the segment plus the rounding: bound_of's own last term,
// so never below it.
template <int D, std::size_t N>
double hull_bound_of(std::span<const Vec<D + 1>> h, const Chord<D>& chord) {
  const std::size_t n = N ? N : h.size() - 1;
  double coordinate = chord.coordinate;
  double to_segment2 = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    double out;
    const Vec<D> r = across(chord, h[i], coordinate, out);
    to_segment2 = std::max(to_segment2, dot(r, r) + out * out);
  }
  if (degenerate(chord.length, coordinate)) return std::numeric_limits<double>::infinity();
  return std::sqrt(to_segment2) + rounding_of(n, coordinate);
}

// The bound, its quarter-by-quarter term computed only where the others are above
// `tighten_above` (it costs as much as all of them together).
template <int D, std::size_t N>
double bound_of(std::span<const Vec<D + 1>> h, const Chord<D>& chord, double tighten_above,
                double* truth_above = nullptr) {
  const std::size_t n = N ? N : h.size() - 1;
  // Scratch: on the stack for a fixed degree, else kept between calls (a tessellation asks
  // for many thousands of bounds), fixed up to degree 31, so that it needs neither an
  // allocation nor zeroing.
  constexpr std::size_t small = 32;
  std::array<Vec<D>, N + 1> across_fixed;
  std::array<double, N + 1> w_fixed;
  thread_local std::array<Vec<D>, small> across_small;
  thread_local std::array<double, small> w_small;
  thread_local std::vector<Vec<D>> across_large;
  thread_local std::vector<double> w_large;
  Vec<D>* across_of = N ? across_fixed.data() : across_small.data();
  double* w = N ? w_fixed.data() : w_small.data();
  if (!N && h.size() > small) {
    across_large.resize(h.size());
    w_large.resize(h.size());
    across_of = across_large.data(), w = w_large.data();
  }
  const double length = chord.length;
  // One pass: each pole Q_i = h_i / w_i as s_i along the chord and W_i across it, in squares
  // until the end (one square root each, not one per pole).
  double coordinate = chord.coordinate;
  double beyond = 0, hull2 = 0, to_segment2 = 0;  // to_segment: the farthest pole from [A, B]
  for (std::size_t i = 0; i <= n; ++i) {
    w[i] = h[i][D];
    double out;
    across_of[i] = across(chord, h[i], coordinate, out);
    beyond = std::max(beyond, out);
    const double a2 = dot(across_of[i], across_of[i]);
    hull2 = std::max(hull2, a2);
    to_segment2 = std::max(to_segment2, a2 + out * out);
  }
  const double rounding = rounding_of(n, coordinate);
  // A chord of (nearly) no length: the distance to A, by the convex hull.
  if (degenerate(length, coordinate)) {
    double to_A2 = 0;
    for (std::size_t i = 0; i <= n; ++i) {
      Vec<D> r;
      for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) r[k] = h[i][k] * (1 / w[i]) - chord.A[k];
      to_A2 = std::max(to_A2, dot(r, r));
    }
    return std::sqrt(to_A2) + length + rounding;
  }
  double bound = std::sqrt(hull2);
  if (n >= 1) {
    // N = sum w_i W_i B_i split as (1 - u) N_0 + u N_n + u (1 - u) G(u), likewise w with H.
    const double dn = static_cast<double>(n);
    const Vec<D> n0 = w[0] * across_of[0], nn = w[n] * across_of[n];
    const double alpha = norm(n0), beta = norm(nn);
    // bern: the Bernstein coefficients of the triangle inequality's bound on |N(u)|.
    std::array<double, N ? N + 1 : small> bern;
    std::array<Vec<D>, 2> r_cubic;
    double g2_max = 0, h_min = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j + 2 <= n; ++j) {
      const double f = n < small ? split_table.f[n][j] : static_cast<double>(j + 1) / dn;
      const double lift = n < small ? split_table.lift[n][j] : split_lift(n, j);
      const Vec<D> r = w[j + 1] * across_of[j + 1] - ((1 - f) * n0 + f * nn);
      if (n == 3) r_cubic[j] = r;
      const double r2 = dot(r, r);
      g2_max = std::max(g2_max, r2 * lift * lift);
      h_min = std::min(h_min, (w[j + 1] - ((1 - f) * w[0] + f * w[n])) * lift);
      if (n < small) bern[j + 1] = r2;  // made the coefficient below, where the quarters need it
    }
    const double g_max = std::sqrt(g2_max);
    if (n < 2) h_min = 0;
    const double b0 = w[0], b1 = w[n] - w[0] + h_min, b2 = -h_min;
    if (min_quadratic(b0, b1, b2) > 0)
      bound = std::min(bound, max_ratio(alpha, beta - alpha + g_max, -g_max, b0, b1, b2) * (1 + 1e-12));
    double least = 0;
    const bool planar_cubic = n == 3 && w[0] == w[1] && w[1] == w[2] && w[2] == w[3] &&
                              planar_cubic_bound<D>(r_cubic[0], r_cubic[1], std::max(alpha, beta), w[0], bound, least);
    if (truth_above && planar_cubic) *truth_above = least - rounding;
    // (sqrt(bound^2 + beyond^2) + rounding > tighten_above, without the square root.)
    const double quarters_above = tighten_above - rounding;
    if (!planar_cubic && n >= 3 && n < small &&
        (quarters_above < 0 || bound * bound + beyond * beyond > quarters_above * quarters_above)) {
      for (std::size_t j = 0; j + 2 <= n; ++j) {
        const double f = split_table.f[n][j];
        bern[j + 1] = (1 - f) * alpha + f * beta + std::sqrt(bern[j + 1]);
      }
      bern[0] = alpha, bern[n] = beta;
      bound = std::min(bound, max_ratio_by_quarters<N ? N + 1 : 0>(std::span<const double>(bern.data(), n + 1),
                                                    std::span<const double>(w, n + 1)) * (1 + 1e-12));
    }
  }
  return std::sqrt(std::min(bound * bound + beyond * beyond, to_segment2)) + rounding;
}

// The distance from the point of homogeneous h to the segment [A, B].
template <int D>
double homogeneous_distance_to_segment(const Vec<D + 1>& h, const Vec<D>& A, const Vec<D>& B) {
  Vec<D> p;
  const double w = h[static_cast<std::size_t>(D)];
  for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) p[k] = w == 1 ? h[k] : h[k] / w;  // x / 1 is x
  return castel::distance_to_segment(p, A, B);
}

// The halving of the refined bound, depth first, in `scratch` (two halves per level, no
// allocation); `whole` is h's own bound. The halves share a point of the curve: where it is
// farther than refine_above from the segment, so is the curve, no halving can bring the bound
// to refine_above, and `whole` stands.
template <int D, std::size_t N>
double refine(std::span<const Vec<D + 1>> h, const Chord<D>& chord, double whole, double refine_above,
              int depth, std::span<Vec<D + 1>> scratch) {
  const std::size_t n = N ? N : h.size() - 1;
  const std::span<Vec<D + 1>> left = scratch.first(n + 1), right = scratch.subspan(n + 1, n + 1);
  // de Casteljau at 1/2 (detail::de_casteljau_split_into), the triangle in `right`, on sums
  // without the factor 1/2, put back as a point leaves the triangle (quarter_extremes: the
  // same to the bit, half the chain of dependent operations).
  std::copy(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(n + 1), right.begin());
  left[0] = right[0];
  double half_power = 1;
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t i = 0; i + r <= n; ++i) right[i] += right[i + 1];
    half_power *= 0.5;
    left[r] = right[0] * half_power;
  }
  half_power = 1;
  for (std::size_t i = n; i-- > 0;) {
    half_power *= 0.5;
    right[i] *= half_power;
  }
  if (homogeneous_distance_to_segment<D>(right[0], chord.A, chord.B) > refine_above) return whole;
  double halves = 0;
  for (const std::span<Vec<D + 1>> half : {left, right}) {
    double e = bound_of<D, N>(std::span<const Vec<D + 1>>(half), chord, 0.9 * refine_above);
    if (e > refine_above && depth > 1)
      e = refine<D, N>(half, chord, e, refine_above, depth - 1, scratch.subspan(2 * (n + 1)));
    halves = std::max(halves, e);
    if (halves >= whole) return whole;
  }
  return halves;
}

}  // namespace

template <int D>
Chord<D>::Chord(const Vec<D>& a, const Vec<D>& b) : A(a), B(b) {
  const Vec<D> chord = B - A;
  length = norm(chord);
  c = length > 0 ? chord * (1 / length) : chord;  // one division
  coordinate = std::max(max_abs(A), max_abs(B));
}

template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B) {
  const Chord<D> chord(A, B);
  return with_degree(h.size() - 1, [&](auto degree) { return bound_of<D, degree()>(h, chord, 0.0); });
}

template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Chord<D>& chord, double refine_above, int depth) {
  return with_degree(h.size() - 1, [&](auto degree) {
    constexpr std::size_t N = degree();
    // Bounds well below refine_above are not tightened: 0.9 of it. Nor those of a curve
    // known to stray farther than refine_above (no halving can pass it).
    double truth_above = 0;
    const double whole = bound_of<D, N>(h, chord, 0.9 * refine_above, &truth_above);
    if (whole <= refine_above || depth <= 0 || h.size() < 3 || truth_above > refine_above) return whole;
    thread_local std::vector<Vec<D + 1>> scratch;
    scratch.resize(2 * h.size() * static_cast<std::size_t>(depth));
    return refine<D, N>(h, chord, whole, refine_above, depth, std::span<Vec<D + 1>>(scratch));
  });
}

template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B, double refine_above,
                             int depth) {
  return chord_deviation_bound<D>(h, Chord<D>(A, B), refine_above, depth);
}

template <int D>
double chord_hull_bound(std::span<const Vec<D + 1>> h, const Chord<D>& chord) {
  return with_degree(h.size() - 1, [&](auto degree) { return hull_bound_of<D, degree()>(h, chord); });
}

template <int D>
double chord_hull_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B) {
  return chord_hull_bound<D>(h, Chord<D>(A, B));
}

template <int D>
double chord_deviation_bound(const Bezier<D>& curve, double u0, double u1, const Vec<D>& A, const Vec<D>& B) {
  const std::vector<Vec<D + 1>> h = curve.homogeneous();
  const auto part = restrict_homogeneous<D>(h, u0, u1);
  return chord_deviation_bound<D>(std::span<const Vec<D + 1>>(part), A, B);
}

template std::vector<Vec<3>> restrict_homogeneous<2>(std::span<const Vec<3>>, double, double);
template void restrict_homogeneous<2>(std::span<const Vec<3>>, double, double, std::vector<Vec<3>>&);
template void restrict_homogeneous<3>(std::span<const Vec<4>>, double, double, std::vector<Vec<4>>&);
template void restrict_homogeneous<2>(std::span<const Vec<3>>, double, double, std::span<Vec<3>>);
template void restrict_homogeneous<3>(std::span<const Vec<4>>, double, double, std::span<Vec<4>>);
template void split_homogeneous<2>(std::span<const Vec<3>>, double, std::span<Vec<3>>, std::span<Vec<3>>);
template void split_homogeneous<3>(std::span<const Vec<4>>, double, std::span<Vec<4>>, std::span<Vec<4>>);
template std::vector<Vec<4>> restrict_homogeneous<3>(std::span<const Vec<4>>, double, double);
template double chord_deviation_bound<2>(std::span<const Vec<3>>, const Vec<2>&, const Vec<2>&);
template double chord_deviation_bound<3>(std::span<const Vec<4>>, const Vec<3>&, const Vec<3>&);
template double chord_deviation_bound<2>(std::span<const Vec<3>>, const Vec<2>&, const Vec<2>&, double, int);
template double chord_deviation_bound<3>(std::span<const Vec<4>>, const Vec<3>&, const Vec<3>&, double, int);
template struct Chord<2>;
template struct Chord<3>;
template double chord_deviation_bound<2>(std::span<const Vec<3>>, const Chord<2>&, double, int);
template double chord_deviation_bound<3>(std::span<const Vec<4>>, const Chord<3>&, double, int);
template double chord_hull_bound<2>(std::span<const Vec<3>>, const Chord<2>&);
template double chord_hull_bound<3>(std::span<const Vec<4>>, const Chord<3>&);
template double chord_hull_bound<2>(std::span<const Vec<3>>, const Vec<2>&, const Vec<2>&);
template double chord_hull_bound<3>(std::span<const Vec<4>>, const Vec<3>&, const Vec<3>&);
template double chord_deviation_bound<2>(const Bezier<2>&, double, double, const Vec<2>&, const Vec<2>&);
template double chord_deviation_bound<3>(const Bezier<3>&, double, double, const Vec<3>&, const Vec<3>&);

}  // namespace castel
