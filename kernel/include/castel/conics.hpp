// Exact conic arcs as rational quadratic Bézier curves (Farin, "Curves and Surfaces for
// CAGD", §13.6; The NURBS Book §7.3): an arc of sweep angle theta < 180 degrees has poles
// P0, the intersection of the end tangents, P2, and middle weight cos(theta / 2).
#pragma once

#include "castel/bezier.hpp"

namespace castel {

/// The arc of the ellipse C + cos(phi) U + sin(phi) V for phi from `start` to
/// `start + sweep` (radians, |sweep| < pi). U and V are conjugate semi-diameters (the
/// semi-axes when perpendicular); an affine image of a circular arc stays a rational
/// quadratic with the same weights.
template <int D>
Bezier<D> ellipse_arc(const Vec<D>& center, const Vec<D>& u, const Vec<D>& v, double start,
                      double sweep);

/// A circular arc in the plane: centre, radius > 0, start angle and sweep (radians,
/// 0 < |sweep| < pi; negative sweeps run clockwise).
Bezier<2> circular_arc(const Vec<2>& center, double radius, double start, double sweep);

/// A circular arc in 3D in the plane spanned by the orthonormal directions x_axis and
/// y_axis, angles measured from x_axis towards y_axis.
Bezier<3> circular_arc(const Vec<3>& center, const Vec<3>& x_axis, const Vec<3>& y_axis,
                       double radius, double start, double sweep);

}  // namespace castel
