// The 3D curve of a BRep edge as a castel B-spline, the way the edge uses it: with the
// edge's location (OCCT applies the TopLoc_Location to a copy of the curve), trimmed to the
// edge's parameter range, and run in the edge's orientation.
//
// Trimming is exact knot insertion (castel's segment for a non-periodic B-spline or Bézier,
// OCCT's GeomConvert through a Geom_TrimmedCurve for periodic ones and conics). A range
// within Precision::PConfusion() (1e-9) of the curve's own is taken as the whole curve,
// so that the edge's curve comes back bit for bit. The parameter stays OCCT's: t on the
// castel curve is t on the edge (reversed: first + last - t).
#pragma once

#include <TopoDS_Edge.hxx>

#include "castel/occt/curve_conversion.hpp"

namespace castel::occt {

/// Throws castel::Error for a null edge, a degenerated edge (no 3D curve: a pole of its
/// face), an edge with only curves on surfaces, and what from_occt_curve refuses.
/// `tolerance` applies to curves that are approximated (from_occt_curve).
CurveConversion from_occt_edge(const TopoDS_Edge& edge, double tolerance = 1e-7);

}  // namespace castel::occt
