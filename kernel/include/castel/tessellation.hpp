// Chord-tolerance tessellation with a certificate: a polyline whose vertices lie on the curve
// and whose every chord is proved, by a bound and not by sampling, to stay within the
// tolerance of the curve it replaces (chord_deviation.hpp), with close to the fewest points.
//
// Placement: the asymptotically optimal segment count for a chord tolerance e is
// N* = (1/sqrt(8 e)) * integral of sqrt(curvature) ds (Levien 2019, "Flattening quadratic
// Béziers", generalised here to Bézier and B-spline pieces of any degree, rational or not:
// ../shared/notes/peers.md §4). Points start at equal steps of that integral, then each run
// between forced vertices is equidistributed on the certified bounds themselves (the
// minimax partition: every chord's bound as close to the tolerance as the count allows), and
// the count is the smallest for which every bound is within the tolerance.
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
  std::vector<Vec<D>> points;   ///< the curve at params (the kernel's correctly rounded points)
  /// Per segment i (params[i] to params[i + 1]): a certified upper bound on the distance
  /// from every curve point of that parameter range to the chord points[i] points[i + 1].
  std::vector<double> deviation_bounds;
  std::vector<std::size_t> forced;  ///< indices of the forced vertices (ends, C0 knots, cusps), increasing
  double max_deviation = 0;         ///< the largest of deviation_bounds
  double optimal_segments = 0;      ///< N* estimated (within 20%, worst near inflections); optimal_segment_count is accurate
};

/// The certified tessellation of `curve` (a periodic curve over one period, closed). Throws
/// castel::Error when the tolerance is not finite and > 0, an optional limit is not finite
/// and > 0, min_points > max_points, or more than max_points vertices would be needed
/// (the message says how many).
template <int D>
Tessellation<D> tessellate(const BSpline<D>& curve, const TessellationOptions& options);

/// A certified upper bound on the distance from every point of `curve` over [a, b] (within
/// its domain, a < b) to the segment [A, B], wherever A and B are (chord_deviation.hpp, on
/// each Bézier piece the range crosses).
template <int D>
double chord_bound(const BSpline<D>& curve, double a, double b, const Vec<D>& A, const Vec<D>& B);

/// N* = (1/sqrt(8 tolerance)) * integral of sqrt(curvature) ds over the curve, the
/// asymptotic minimum of segments for the chord tolerance (peers.md §4), by Gauss–Legendre
/// quadrature on each Bézier piece (relative error below 1e-6 for pieces without
/// inflections; an inflection's sqrt singularity costs a few digits).
template <int D>
double optimal_segment_count(const BSpline<D>& curve, double tolerance);

}  // namespace castel
