// What every castel curve offers, as C++20 concepts, so that generic algorithms (arc
// length, curvature, sampling) ask only for what they use. Bezier, BSpline and the
// barycentric Lagrange interpolant all satisfy DifferentiableCurve.
#pragma once

#include <concepts>
#include <vector>

#include "castel/extrapolation.hpp"
#include "castel/vec.hpp"

namespace castel {

/// The parameter interval [first, last] of a curve.
struct Domain {
  double first = 0;
  double last = 1;
  double length() const { return last - first; }
  bool contains(double t) const { return t >= first && t <= last; }
};

template <class C>
concept Curve = requires(const C& c, double t) {
  typename C::point_type;
  { c.domain() } -> std::same_as<Domain>;
  { c.evaluate(t, Extrapolation::error) } -> std::same_as<typename C::point_type>;
};

/// derivatives(t, k) returns the point and the first k derivatives with respect to the
/// curve's own parameter: d[0] = C(t), d[j] = C^(j)(t).
template <class C>
concept DifferentiableCurve = Curve<C> && requires(const C& c, double t, int k) {
  { c.derivatives(t, k, Extrapolation::error) } -> std::same_as<std::vector<typename C::point_type>>;
};

}  // namespace castel
