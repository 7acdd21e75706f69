// Curvature, torsion and the Frenet frame from a curve's derivatives (do Carmo,
// "Differential Geometry of Curves and Surfaces", §1-5).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "castel/curve.hpp"
#include "castel/vec.hpp"

namespace castel {

template <int D>
struct FrenetFrame {
  Vec<D> point;
  Vec<D> tangent;  ///< unit; at a singular point, from the first non-zero derivative
  Vec<D> normal;   ///< unit, towards the centre of curvature; zero where undefined
  Vec<3> binormal; ///< tangent x normal (in 2D, (0, 0, +-1)); zero where undefined
  double curvature = 0;  ///< >= 0; +inf at a cusp
  double signed_curvature = 0;  ///< 2D: positive turning left; 3D: equals curvature
  double torsion = 0;    ///< 3D only; 0 in 2D and where the normal is undefined
  bool regular = true;   ///< C'(t) != 0
  bool normal_defined = true;  ///< curvature finite and > 0
  /// j: the tangent is d_j's direction (1 where regular, 0 at a point). Coming into t from
  /// below, the direction of travel is (-1)^(j-1) d_j, since C'(t - e) ~ d_j (-e)^(j-1).
  int tangent_order = 1;
};

namespace detail {

inline Vec<3> to3(const Vec<2>& v) { return {{v[0], v[1], 0.0}}; }
inline Vec<3> to3(const Vec<3>& v) { return v; }

inline double factorial(int n) {
  double f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

}  // namespace detail

/// The Frenet frame from d[0..k] (k >= 3 preferred). `parameter_scale` h is the width of
/// parameter over which the curve is seen (a knot span, the domain): a derivative counts as
/// zero when |d_j| h^j is at most 1e-14 of the largest |d_i| h^i, lengths against lengths,
/// so that the verdicts do not change with the parametrisation's speed. At a singular point, where
/// d1 .. d(j-1) vanish, the tangent is d_j's direction and, with d_k the first derivative
/// not parallel to d_j, the curvature limit is infinite for k < 2j (a cusp), zero for
/// k > 2j, and |d_j x d_k| j ((j-1)!)^2 / ((2j-1)! |d_j|^3) for k = 2j (the leading terms
/// of |C' x C''| / |C'|^3).
template <int D>
FrenetFrame<D> frenet_frame(std::vector<Vec<D>> d, double parameter_scale = 1.0) {
  FrenetFrame<D> f;
  f.point = d[0];
  const int kmax = static_cast<int>(d.size()) - 1;
  // On d_i h^i, the curve in the parameter t / h: the same frame and curvature, and every
  // derivative a length.
  double power = 1;
  for (int i = 1; i <= kmax; ++i) d[static_cast<std::size_t>(i)] = (power *= parameter_scale) * d[static_cast<std::size_t>(i)];
  double scale = 0;
  for (int i = 1; i <= kmax; ++i) scale = std::fmax(scale, norm(d[i]));
  const double zero = 1e-14 * scale;
  int j = 1;
  while (j <= kmax && !(norm(d[j]) > zero)) ++j;
  if (j > kmax) {  // every derivative vanishes: a point, not a curve
    f.regular = false;
    f.normal_defined = false;
    f.tangent_order = 0;
    return f;
  }
  f.regular = j == 1;
  f.tangent_order = j;
  const double dj = norm(d[j]);
  f.tangent = d[j] / dj;
  int k = j + 1;
  while (k <= kmax && !(cross_norm(d[j], d[k]) > zero * norm(d[k]) + 1e-300)) ++k;
  if (k > kmax || k > 2 * j) {  // straight to the order we can see
    f.normal_defined = false;
    return f;
  }
  if (k < 2 * j) {
    f.curvature = f.signed_curvature = std::numeric_limits<double>::infinity();
    f.normal_defined = false;
    return f;
  }
  const Vec<3> c3 = cross(detail::to3(d[j]), detail::to3(d[k]));
  const double jf = detail::factorial(j - 1);
  const double factor = j * jf * jf / detail::factorial(2 * j - 1);
  f.curvature = norm(c3) * factor / (dj * dj * dj);
  f.signed_curvature = D == 2 ? (c3[2] >= 0 ? f.curvature : -f.curvature) : f.curvature;
  // The normal: the part of d_k orthogonal to the tangent.
  Vec<D> nrm = d[k] - dot(d[k], f.tangent) * f.tangent;
  f.normal = nrm / norm(nrm);
  f.binormal = cross(detail::to3(f.tangent), detail::to3(f.normal));
  if constexpr (D == 3) {
    if (j == 1 && kmax >= 3) {
      const double c2 = dot(c3, c3);
      f.torsion = dot(c3, d[3]) / c2;  // (C' x C'') . C''' / |C' x C''|^2
    }
  }
  return f;
}

/// The frame at t; at a knot of a B-spline the derivatives are the right-side ones. The
/// parameter scale is the domain's length.
template <DifferentiableCurve C>
auto frenet_frame(const C& c, double t) {
  return frenet_frame<C::point_type::dimension>(c.derivatives(t, 4, Extrapolation::error), c.domain().length());
}

/// |C' x C''| / |C'|^3, with the singular cases of frenet_frame.
template <DifferentiableCurve C>
double curvature(const C& c, double t) {
  return frenet_frame(c, t).curvature;
}

/// (C' x C'') . C''' / |C' x C''|^2 for a 3D curve; 0 where the normal is undefined.
template <DifferentiableCurve C>
double torsion(const C& c, double t) {
  return frenet_frame(c, t).torsion;
}

}  // namespace castel
