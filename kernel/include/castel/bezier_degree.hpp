// Degree elevation (exact) and degree reduction (least squares, with its error) of Bézier
// curves.
#pragma once

#include <optional>

#include "castel/bezier.hpp"

namespace castel {

/// The same curve as a Bézier of degree n + times: Q_i = i/(n+1) P_{i-1} + (1 - i/(n+1)) P_i
/// applied `times` times, on (w P, w) when rational (Farin, "Curves and Surfaces for CAGD",
/// §5.1). Exact in exact arithmetic; here up to rounding.
template <int D>
Bezier<D> elevate_degree(const Bezier<D>& curve, int times = 1);

template <int D>
struct DegreeReduction {
  Bezier<D> curve;
  /// A rigorous bound on max_t |C(t) - R(t)| for polynomial curves: the largest distance
  /// between the poles of C and those of R elevated back to C's degree (convex hull
  /// property of the difference). Not available for rational curves.
  std::optional<double> error_bound;
  /// The largest distance found on a dense sample (the reduced curve's true error is at
  /// least this).
  double sampled_error = 0;
};

/// The Bézier of degree `target` (1 <= target < degree) closest to the curve in the L2
/// sense over [0, 1] (the Bernstein Gram system, Lutterkort, Peters and Reif 1999,
/// "Polynomial degree reduction in the L2-norm equals best Euclidean approximation of
/// Bézier coefficients"). With keep_ends the end points are kept exactly (constrained
/// least squares), as a CAD profile needs. Rational curves are reduced in homogeneous
/// coordinates; then only the sampled error is known.
template <int D>
DegreeReduction<D> reduce_degree(const Bezier<D>& curve, int target, bool keep_ends = true);

}  // namespace castel
