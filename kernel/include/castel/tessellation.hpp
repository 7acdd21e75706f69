// Chord-tolerance tessellation with a certificate: a polyline whose vertices lie on the curve
// and whose every chord is proved, by a bound and not by sampling, to stay within the
// tolerance of the curve it replaces (chord_deviation.hpp), with close to the fewest points.
//
// Placement: greedily, from each vertex the farthest next one whose chord's certified bound
// is within the tolerance (accepted from 0.99 of it), which for bounds that grow with the
// chord gives the fewest chords (the interval-covering argument). The first trial comes from
// the curvature at the vertex (a chord's sagitta is k ds^2 / 8), corrected by how far the
// last two chords' steps to the aim were from their predictions (the trend extrapolated),
// the next from sqrt(bound) growing linearly with the step, then regula falsi. Each run between forced vertices is
// first tried as one chord (a bound need not grow with the chord). Where a part's bound is
// over the tolerance but within 4 times it, the part is halved (up to 4 times) and the larger
// half bound taken. The count is compared with the asymptotic optimum
// N* = (1/sqrt(8 e)) * integral of sqrt(curvature) ds (Levien 2019, "Flattening quadratic
// Béziers", ../shared/notes/peers.md §4), which optimal_segment_count computes.
//
// Forced vertices: the ends, every knot whose multiplicity is at least the degree (the curve
// may have a corner there), and every cusp (a zero of C' inside a span, found on the
// hodograph).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "castel/bspline.hpp"

namespace castel {

struct TessellationOptions {
  TessellationOptions() = default;
  TessellationOptions(double chord_tolerance) : tolerance(chord_tolerance) {}  // NOLINT: tessellate(c, 1e-3)

  double tolerance = 0;                  ///< largest distance from the curve to its chord, model units, > 0
  std::optional<double> max_angle_deg;   ///< largest angle between consecutive chords (not across forced vertices)
  std::optional<double> max_length;      ///< largest chord length
  std::size_t min_points = 2;            ///< at least this many vertices
  std::size_t max_points = 10'000'000;   ///< a tolerance that needs more is an error saying how many
};

template <int D>
struct Tessellation {
  std::vector<double> params;   ///< increasing; the domain's ends included
  /// The curve at params: at the forced vertices the kernel's points (`evaluate`, so that
  /// curves meeting there share them), elsewhere de Casteljau on the curve's Bézier pieces,
  /// which differs from `evaluate` by rounding (a few ulps of the largest coordinate).
  std::vector<Vec<D>> points;
  /// Per segment i (params[i] to params[i + 1]): a certified upper bound on the distance
  /// from every curve point of that parameter range to the chord points[i] points[i + 1].
  std::vector<double> deviation_bounds;
  std::vector<std::size_t> forced;  ///< indices of the forced vertices (ends, C0 knots, cusps), increasing
  double max_deviation = 0;         ///< the largest of deviation_bounds
};

/// The certified tessellation of `curve` (a periodic curve over one period, closed). Throws
/// castel::Error when the tolerance is not finite and > 0, an optional limit is not finite
/// and > 0, min_points > max_points, or more than max_points vertices would be needed
/// (the message says how many).
template <int D>
Tessellation<D> tessellate(const BSpline<D>& curve, const TessellationOptions& options);

/// A certified upper bound on the distance from every point of `curve` over [a, b] (within
/// its domain, a < b) to the segment [A, B], wherever A and B are (chord_deviation.hpp, on
/// each Bézier piece the range crosses; a piece's bound above `refine_above` is tightened by
/// halving it, up to 4 times, as tessellate does).
template <int D>
double chord_bound(const BSpline<D>& curve, double a, double b, const Vec<D>& A, const Vec<D>& B,
                   double refine_above = 0.0);

/// N* = (1/sqrt(8 tolerance)) * integral of sqrt(curvature) ds over the curve, the
/// asymptotic minimum of segments for the chord tolerance (peers.md §4), by adaptive
/// Gauss–Legendre quadrature on each Bézier piece (to 1e-8 relative where the integrand is
/// smooth; an inflection's sqrt singularity costs a few digits).
template <int D>
double optimal_segment_count(const BSpline<D>& curve, double tolerance);

}  // namespace castel
