// A chain of curves tessellated into polylines that meet: consecutive curves share their
// joint vertex bit for bit, each curve run the way the wire runs it, so that the wire's
// polyline is watertight wherever its curves meet within the tolerance.
//
// Where two curve ends differ by a gap g <= tolerance, the shared vertex is their midpoint
// and each polyline's end vertex moves by g / 2 off its curve. The end segment is certified
// again against the moved vertex (chord_bound takes any chord) and halved at its middle
// parameter while that is over the tolerance, which ends: the bound of a chord from the
// moved vertex tends to g / 2 <= tol / 2. So every segment of the wire keeps the tolerance.
// A gap above the tolerance is not closed: both ends stay, the joint says so, and the wire
// is not watertight.
#pragma once

#include <cstddef>
#include <vector>

#include "castel/curve_continuity.hpp"
#include "castel/tessellation.hpp"

namespace castel {

/// The joint from link i to link i + 1 (the last to the first for a closed wire's last joint).
template <int D>
struct TessellatedJoint {
  double gap = 0;       ///< the distance between the two curve ends
  bool shared = false;  ///< gap <= tolerance: both polylines end at `point`, bit for bit
  Vec<D> point{};       ///< the shared vertex (the midpoint of the two ends), when shared
};

template <int D>
struct WireTessellation {
  /// One per link, in the direction the wire runs it: a reversed link's params decrease, its
  /// points, deviation_bounds and forced run from its parameter end to its start. The end
  /// vertices are the joints' shared points; the segments they end are certified against
  /// them (and halved where needed: a moved end may add vertices).
  std::vector<Tessellation<D>> curves;
  std::vector<TessellatedJoint<D>> joints;  ///< links - 1 for an open wire, links when closed
  /// The wire as one polyline: each shared joint vertex once; both ends of an open joint.
  /// A closed wire's last point is its first one.
  std::vector<Vec<D>> points;
  /// Where each link's polyline starts in `points`.
  std::vector<std::size_t> link_starts;
  bool closed = false;
  bool watertight = false;   ///< every joint shared (an open wire's ends are not a joint)
  double max_deviation = 0;  ///< the largest certified deviation bound over the curves
};

/// Tessellates every link's curve (tessellation.hpp) and joins the polylines. Throws
/// castel::Error when links is empty or a link's curve is null, and tessellate's errors
/// with the link named (`links[2]: ...`).
template <int D>
WireTessellation<D> tessellate_wire(const std::vector<ChainLink<D>>& links, bool closed,
                                    const TessellationOptions& options);

/// The same from tessellations already made: forward[i] is tessellate(*links[i].curve, ...),
/// in its curve's own direction; joints are shared when their gap is <= tolerance. For
/// callers that also need each curve alone (a file's curves and its wires).
template <int D>
WireTessellation<D> join_tessellations(const std::vector<ChainLink<D>>& links,
                                       std::vector<Tessellation<D>> forward, bool closed, double tolerance);

}  // namespace castel
