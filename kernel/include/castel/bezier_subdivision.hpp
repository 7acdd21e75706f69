// Subdivision of Bézier curves by de Casteljau's algorithm: exact up to rounding, the two
// halves reproduce the curve (Farin, "Curves and Surfaces for CAGD", §4.6).
#pragma once

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "castel/bezier.hpp"

namespace castel {

namespace detail {

/// de Casteljau's triangle on coefficients of any kind (points, homogeneous points, the
/// scalars of a Bernstein polynomial): the left edge gives them over [0, t], the right edge
/// (read backwards) over [t, 1]. Each step is (1 - t) a + t b. `left` and `right` hold
/// q.size() points each and must not overlap q.
template <class P>
void de_casteljau_split_into(std::span<const P> q, double t, std::span<P> left, std::span<P> right) {
  const std::size_t n = q.size() - 1;
  const double s = 1.0 - t;
  std::copy(q.begin(), q.end(), right.begin());  // the triangle, computed in place in `right`
  left[0] = right[0];
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t i = 0; i + r <= n; ++i) right[i] = s * right[i] + t * right[i + 1];
    left[r] = right[0];
  }
}

template <class P>
std::pair<std::vector<P>, std::vector<P>> de_casteljau_split(const std::vector<P>& q, double t) {
  std::vector<P> left(q.size()), right(q.size());
  de_casteljau_split_into<P>(std::span<const P>(q), t, std::span<P>(left), std::span<P>(right));
  return {std::move(left), std::move(right)};
}

}  // namespace detail

/// The pieces over [0, t] and [t, 1], each reparametrised to [0, 1]. 0 < t < 1.
template <int D>
std::pair<Bezier<D>, Bezier<D>> split(const Bezier<D>& curve, double t);

/// The piece over [t0, t1], reparametrised to [0, 1]. 0 <= t0 < t1 <= 1.
template <int D>
Bezier<D> segment(const Bezier<D>& curve, double t0, double t1);

}  // namespace castel
