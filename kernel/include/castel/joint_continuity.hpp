// Continuity where two curve ends meet (a wire's joint, an interior knot from its two sides, a
// closed curve's seam), measured from one-sided derivatives: C0..C3 (parametric) and G0..G3
// (geometric), with the values behind each verdict. Unlike OCCT's LocalAnalysis, angles are
// never folded (a reversal is 180 degrees, not 0) and a straight piece beside a curved one is
// G1 with a curvature jump, not an exception (../shared/notes/occt-cgal.md §1.8).
//
// Geometric orders (Barsky and DeRose 1989, "Geometric continuity of parametric curves"):
// G1 the unit tangents agree; G2 the curvature vectors K = (C'' - (C''.T) T) / |C'|^2 agree;
// G3 their arc-length derivatives dK/ds agree too, which holds dk/ds, the normal's turning
// and, in 3D, the torsion (dK/ds = k' N - k^2 T + k tau B, Frenet).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "castel/vec.hpp"

namespace castel {

/// What counts as equal. position, angle_deg and curvature default to OCCT
/// LocalAnalysis_CurveContinuity's (0.001 model units, 0.001 rad, 1% of curvature);
/// derivative is castel's own (LocalAnalysis's IsC1 looks at no ratio).
struct ContinuityTolerances {
  double position = 1e-3;                 ///< gap, in model units (G0, C0)
  double angle_deg = 0.0572957795130823;  ///< tangents and curvature vectors (0.001 rad)
  double curvature = 0.01;                ///< |K_out - K_in| / max |K| (G2), the same for dK/ds (G3)
  double derivative = 1e-3;               ///< |D_j out - D_j in| / max |D_j| (C1..C3)
  /// A curvature at most this counts as 0 (straight). analyse_joint takes none as 0;
  /// curve_continuity's functions take none as 8 position / L^2, L the larger pole-box
  /// diagonal of the curves at the place: a bend whose sagitta over the whole curve stays
  /// within the position tolerance (OCCT's LocalAnalysis: 8 EpsC0 / Maxlen^2).
  std::optional<double> straight_curvature;
};

/// The measured continuity at one joint.
struct JointContinuity {
  double gap = 0;            ///< |P_out - P_in|
  double angle_deg = 0;      ///< between the incoming and outgoing unit tangents, 0 to 180
  std::optional<double> speed_ratio;  ///< |D1 out| / |D1 in|; none where either is 0
  bool curvature_measured = false;  ///< the curvature fields below hold values (G1 reached)
  double curvature_in = 0, curvature_out = 0;  ///< |K|; +inf at a cusp-like end
  double curvature_rel = 0;  ///< ||K_out| - |K_in|| / max; 0 when both are 0, 1 when one is
  double curvature_angle_deg = 0;  ///< between the curvature vectors; 0 when either is 0
  double curvature_vector_rel = 0; ///< |K_out - K_in| / max |K|, the G2 criterion
  double curvature_rate_in = 0, curvature_rate_out = 0;  ///< |dK/ds|
  double curvature_rate_rel = 0;   ///< |dK/ds out - dK/ds in| / max(|dK/ds|, |K|^2), the G3 criterion
  double derivative_rel[4] = {0, 0, 0, 0};  ///< [j]: |D_j out - D_j in| / max |D_j|, j = 1..3
  int C = -1;  ///< parametric order reached, -1 (a gap) to 3
  int G = -1;  ///< geometric order reached, -1 (a gap) to 3
  std::string reason;  ///< why G stops where it does ("" at G3)
};

/// The continuity from `in` (d[0..3] at the end of the incoming curve) to `out` (d[0..3] at
/// the start of the outgoing one), both with respect to parameters increasing in the direction
/// of travel (a reversed curve's d_k times (-1)^k). in_scale and out_scale are the widths of
/// parameter each side's derivatives are seen over (its knot span): a derivative is zero
/// when it is negligible as a length over that width (frenet_frame). Degenerate cases, on
/// purpose:
/// - a vanishing first derivative: the tangent is the direction of travel the first non-zero
///   derivative d_j gives ((-1)^(j-1) d_j coming in), G2 and above are not measured (reason
///   says so); C is parametric and may exceed G there (C' = 0 on both sides is C1 even at a
///   cusp); at regular ends C is at most G (a parametric order the geometry does not reach
///   is an artefact of comparing derivatives relatively);
/// - a zero-length side (every derivative 0): G0 at best, reason "zero-length curve";
/// - a straight side next to a curved one: G1 at best, curvature_rel = 1.
/// Reasons at G0: "cusp: the tangent reverses" (180 degrees within the angle tolerance),
/// "near-cusp: the tangent almost reverses" (above 179 degrees), "corner: tangents differ".
/// Throws castel::Error unless both have 4 vectors, all finite.
template <int D>
JointContinuity analyse_joint(const std::vector<Vec<D>>& in, const std::vector<Vec<D>>& out,
                              const ContinuityTolerances& tolerances = {}, double in_scale = 1.0,
                              double out_scale = 1.0);

/// d[0..k] of a curve run backwards (t -> -t): d_k times (-1)^k.
template <int D>
std::vector<Vec<D>> reversed_derivatives(std::vector<Vec<D>> d);

}  // namespace castel
