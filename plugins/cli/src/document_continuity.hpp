// Every place of a curve document where continuity is measured (curve_continuity.hpp): each
// wire joint, interior knot and seam, with the wires' summaries, as analyze reports them and
// 7/10's report will draw them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "castel/document.hpp"
#include "castel/joint_continuity.hpp"

namespace castel::cli {

/// A point's coordinates as a list (for JSON).
template <int D>
std::vector<double> coordinates(const Vec<D>& p) {
  return std::vector<double>(p.c.begin(), p.c.end());
}

/// One measured place: a wire joint (two curves), an interior knot or a seam (one).
struct Place {
  std::string kind;                 // "joint", "knot", "seam"
  std::size_t wire = 0;             // a joint's wire, its index in the document
  std::vector<std::size_t> curves;  // indices in the document: two for a joint, else one
  std::vector<double> t;            // the parameters: one for a knot, in and out otherwise
  std::vector<double> point;
  int multiplicity = 0;             // a knot's
  JointContinuity joint;
};

struct WireContinuity {
  std::string name;
  std::vector<std::size_t> curves;
  bool closed = false;
  std::vector<std::size_t> places;  // its joints, and the knots and seams of its curves
};

struct DocumentContinuity {
  std::vector<std::string> names;   // each curve's name, or its index where it has none
  std::vector<Place> places;        // curve by curve (knots in order, then the seam), then the wires' joints
  std::vector<WireContinuity> wires;
};

/// A wire is closed when the document says so, else when its last end meets its first start
/// within the position tolerance. A wire of one closed curve has the curve's seam as its
/// closing place; a wire said to be closed whose one curve is not gets a closing joint (its
/// gap).
template <int D>
DocumentContinuity document_continuity(const DocumentOf<D>& doc, const ContinuityTolerances& tolerances);

/// Worst first: the lowest G, then the largest angle, then the largest curvature difference.
bool worse(const Place& a, const Place& b);

/// The position tolerance `position` given in `tolerance_units` ("file": the document's own
/// unit, else a length unit of length_units.hpp) in the document's unit `document_units`.
/// Throws castel::Error naming `file` when either unit is unknown.
double position_in_document_units(double position, const std::string& tolerance_units,
                                  const std::string& document_units, const std::string& file);

}  // namespace castel::cli
