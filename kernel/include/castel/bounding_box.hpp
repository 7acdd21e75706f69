// Axis-aligned bounding boxes from the convex hull property: a Bézier or B-spline curve
// (rational with positive weights included) lies in the convex hull of its poles, so the
// poles' box contains the curve.
#pragma once

#include <vector>

#include "castel/vec.hpp"

namespace castel {

template <int D>
struct Box {
  Vec<D> min, max;
  Vec<D> size() const { return max - min; }
  double diagonal() const { return norm(max - min); }
  bool contains(const Vec<D>& p, double tol = 0) const {
    for (int i = 0; i < D; ++i)
      if (p[i] < min[i] - tol || p[i] > max[i] + tol) return false;
    return true;
  }
};

template <int D>
Box<D> bounding_box(const std::vector<Vec<D>>& points) {
  Box<D> b{points.front(), points.front()};
  for (const auto& p : points)
    for (int i = 0; i < D; ++i) {
      b.min[i] = p[i] < b.min[i] ? p[i] : b.min[i];
      b.max[i] = p[i] > b.max[i] ? p[i] : b.max[i];
    }
  return b;
}

/// The box of a curve's poles (Bezier, BSpline): it contains the curve.
template <class C>
auto bounding_box(const C& curve) -> decltype(bounding_box(curve.poles())) {
  return bounding_box(curve.poles());
}

}  // namespace castel
