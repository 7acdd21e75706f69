#include "castel/chord_deviation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "castel/bezier_subdivision.hpp"

namespace castel {

namespace {

template <int D>
double largest_coordinate(const Vec<D>& v) {
  double m = 0;
  for (double x : v.c) m = std::max(m, std::abs(x));
  return m;
}

// The largest value on [0, 1] of f/g, f = a0 + a1 u + a2 u^2, g = b0 + b1 u + b2 u^2 > 0 there:
// at an end or where f'g - fg' = (a1 b0 - a0 b1) + 2 (a2 b0 - a0 b2) u + (a2 b1 - a1 b2) u^2
// vanishes (the cubic terms cancel).
double max_ratio(double a0, double a1, double a2, double b0, double b1, double b2) {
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
  q.assign(h.begin(), h.end());
  const std::size_t n = q.size() - 1;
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
}

template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B) {
  const std::size_t n = h.size() - 1;
  // Scratch kept between calls: a tessellation asks for thousands of bounds.
  thread_local std::vector<Vec<D>> q, across;
  thread_local std::vector<double> w;
  q.resize(h.size());
  across.resize(h.size());
  w.resize(h.size());
  double coordinate = std::max(largest_coordinate(A), largest_coordinate(B));
  for (std::size_t i = 0; i <= n; ++i) {
    w[i] = h[i][D];
    const double inverse = 1 / w[i];
    for (int k = 0; k < D; ++k) q[i][static_cast<std::size_t>(k)] = h[i][static_cast<std::size_t>(k)] * inverse;
    coordinate = std::max(coordinate, largest_coordinate(q[i]));
  }
  const double rounding = 8.0 * static_cast<double>(n + 2) * std::numeric_limits<double>::epsilon() * coordinate;
  const Vec<D> chord = B - A;
  const double length = norm(chord);
  double hull = 0;  // max |Q_i - A|, or max |W_i| below
  if (!(length > 1e-12 * coordinate) || length == 0) {
    // A chord of (nearly) no length: the distance to A, by the convex hull.
    for (const auto& p : q) hull = std::max(hull, distance(p, A));
    return hull + length + rounding;
  }
  const Vec<D> c = chord / length;
  // Squares until the end: one square root each, not one per pole.
  double beyond = 0, hull2 = 0, to_segment2 = 0;  // to_segment: the hull bound, the farthest pole from [A, B]
  for (std::size_t i = 0; i <= n; ++i) {
    const Vec<D> r = q[i] - A;
    const double s = dot(r, c);
    const double out = std::max({0.0, -s, s - length});
    beyond = std::max(beyond, out);
    across[i] = r - s * c;
    const double a2 = dot(across[i], across[i]);
    hull2 = std::max(hull2, a2);
    to_segment2 = std::max(to_segment2, a2 + out * out);
  }
  double bound = std::sqrt(hull2);
  if (n >= 1) {
    // N = sum w_i W_i B_i split as (1 - u) N_0 + u N_n + u (1 - u) G(u), likewise w with H.
    const double dn = static_cast<double>(n);
    const Vec<D> n0 = w[0] * across[0], nn = w[n] * across[n];
    double g2_max = 0, h_min = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j + 2 <= n; ++j) {
      const double f = static_cast<double>(j + 1) / dn;
      const double lift = dn * (dn - 1) / (static_cast<double>(j + 1) * static_cast<double>(n - 1 - j));
      const Vec<D> g = w[j + 1] * across[j + 1] - ((1 - f) * n0 + f * nn);
      g2_max = std::max(g2_max, dot(g, g) * lift * lift);
      h_min = std::min(h_min, (w[j + 1] - ((1 - f) * w[0] + f * w[n])) * lift);
    }
    const double g_max = std::sqrt(g2_max);
    if (n < 2) h_min = 0;
    const double alpha = norm(n0), beta = norm(nn);
    const double b0 = w[0], b1 = w[n] - w[0] + h_min, b2 = -h_min;
    if (min_quadratic(b0, b1, b2) > 0)
      bound = std::min(bound, max_ratio(alpha, beta - alpha + g_max, -g_max, b0, b1, b2) * (1 + 1e-12));
  }
  return std::sqrt(std::min(bound * bound + beyond * beyond, to_segment2)) + rounding;
}

template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B, double refine_above,
                             int depth) {
  const double whole = chord_deviation_bound<D>(h, A, B);
  if (whole <= refine_above || depth <= 0 || h.size() < 3) return whole;
  const auto [left, right] = detail::de_casteljau_split(std::vector<Vec<D + 1>>(h.begin(), h.end()), 0.5);
  const double halves = std::max(chord_deviation_bound<D>(std::span<const Vec<D + 1>>(left), A, B, refine_above, depth - 1),
                                 chord_deviation_bound<D>(std::span<const Vec<D + 1>>(right), A, B, refine_above, depth - 1));
  return std::min(whole, halves);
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
template std::vector<Vec<4>> restrict_homogeneous<3>(std::span<const Vec<4>>, double, double);
template double chord_deviation_bound<2>(std::span<const Vec<3>>, const Vec<2>&, const Vec<2>&);
template double chord_deviation_bound<3>(std::span<const Vec<4>>, const Vec<3>&, const Vec<3>&);
template double chord_deviation_bound<2>(std::span<const Vec<3>>, const Vec<2>&, const Vec<2>&, double, int);
template double chord_deviation_bound<3>(std::span<const Vec<4>>, const Vec<3>&, const Vec<3>&, double, int);
template double chord_deviation_bound<2>(const Bezier<2>&, double, double, const Vec<2>&, const Vec<2>&);
template double chord_deviation_bound<3>(const Bezier<3>&, double, double, const Vec<3>&, const Vec<3>&);

}  // namespace castel
