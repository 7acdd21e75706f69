// A B-spline as Bézier pieces and back: decomposition (The NURBS Book A5.6) and assembly.
// Both are exact up to rounding; rational pieces keep their weights.
#pragma once

#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/homogeneous_bspline.hpp"

namespace castel {

/// One Bézier piece of a B-spline and the parameter range [first, last] of the B-spline
/// it covers (the piece itself is parametrised over [0, 1]).
template <int D>
struct BezierPiece {
  Bezier<D> curve;
  double first, last;
};

/// The pieces of c over its non-empty knot spans, in order: every interior knot is raised to
/// multiplicity degree (A5.6 does this by knot insertion), after which each span's degree + 1
/// poles are its Bézier poles. A periodic curve is decomposed over one period; periodic and
/// unclamped curves are clamped first (periodic_to_clamped).
template <int D>
std::vector<BezierPiece<D>> decompose_to_bezier(const BSpline<D>& c);

namespace detail {

/// The same pieces without a Bezier each: the clamped homogeneous B-spline whose interior
/// knots all have multiplicity degree, so that the span starting at knots[i] (i >= degree,
/// knots[i] < knots[i + 1]) has the Bézier poles poles[i - degree .. i]. One allocation for
/// all the pieces, for loops that take many curves apart.
template <int D>
HomogeneousBSpline<D> bezier_homogeneous(const BSpline<D>& c);

}  // namespace detail

/// b as a clamped B-spline over [first, last] (first < last): knots first and last each
/// degree + 1 times, the same poles and weights. Exact.
template <int D>
BSpline<D> to_bspline(const Bezier<D>& b, double first = 0.0, double last = 1.0);

/// The B-spline made of the pieces, in order. Ranges must be contiguous
/// (pieces[k + 1].first == pieces[k].last) and non-empty. Pieces of lower degree are
/// elevated to the highest degree; if one piece is rational all are. Where consecutive
/// pieces meet (the end pole equals the next start pole to rounding, 4 ulps) the joint
/// knot has multiplicity degree and the two poles become one (a rational piece's weights
/// are scaled so that its first weight equals the previous last, which leaves it
/// unchanged); where they do not, multiplicity degree + 1, a break. No knot is removed.
template <int D>
BSpline<D> from_bezier_pieces(const std::vector<BezierPiece<D>>& pieces);

}  // namespace castel
