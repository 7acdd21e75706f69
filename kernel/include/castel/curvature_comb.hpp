// The curvature comb (porcupine plot) a surfacing engineer reads a profile by: teeth normal
// to the curve, as long as the curvature times a scale, pointing away from the centre of
// curvature as Rhino's CurvatureGraph and CATIA's porcupine analysis draw them. The tips'
// polyline is a graph of curvature over the curve: a step in it is a G2 break, a kink a G3
// break, a change of side an inflection.
#pragma once

#include <cstddef>
#include <vector>

#include "castel/bspline.hpp"

namespace castel {

template <int D>
struct CombTooth {
  double t = 0;
  Side side = Side::right;  ///< at a knot, which one-sided limit; a knot has a tooth on each side
  Vec<D> point;
  Vec<D> curvature_vector;  ///< k N, towards the centre of curvature; zero where straight or undefined
  double curvature = 0;     ///< |K|, +inf at a cusp; in 2D signed, positive turning left
};

template <int D>
struct CurvatureComb {
  std::vector<CombTooth<D>> teeth;  ///< in parameter order
  double largest_curvature = 0;     ///< the largest finite |k|

  /// Where tooth i ends at `scale` (length per unit curvature): point - scale K. A tooth
  /// without a finite curvature vector ends at its point.
  Vec<D> tip(std::size_t i, double scale) const { return teeth[i].point - scale * teeth[i].curvature_vector; }
};

/// The largest number of teeth a comb may have; more is an error that says how many.
inline constexpr std::size_t max_comb_teeth = 10'000'000;

/// `teeth_per_span` + 1 teeth over every non-empty knot span, evenly spaced in its
/// parameter, both ends included (one-sided at the knots, so a curvature jump shows as two
/// teeth at one point). Curvatures from frenet_frame on d[0..3], so singular points follow
/// its rules. Throws castel::Error for teeth_per_span < 1 or beyond max_comb_teeth.
template <int D>
CurvatureComb<D> curvature_comb(const BSpline<D>& curve, int teeth_per_span = 16);

/// The scale (length per unit curvature) at which combs drawn together show the 95th
/// percentile of their finite non-zero |k| as a tooth of `length`: one scale, so teeth
/// compare across curves and joints, and a spike such as a small fillet does not flatten
/// the rest (its teeth are longer; a drawing may clip them). 0 when every curve is straight.
/// Throws castel::Error unless length is finite and > 0.
template <int D>
double comb_scale(const std::vector<CurvatureComb<D>>& combs, double length);

}  // namespace castel
