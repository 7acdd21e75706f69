// A curve document as the OCCT shapes the writers start from: one edge per curve, one wire
// per document wire, in a compound; shared by the STEP, IGES and BREP writers.
#pragma once

#include <Geom_BSplineCurve.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>

#include <cstddef>
#include <string>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/document.hpp"
#include "castel/error.hpp"
#include "length_units.hpp"
#include "occt_static.hpp"

namespace castel::occt::detail {

struct DocumentShapes {
  std::string units;                      // castel's name of the document's unit
  std::vector<std::string> labels;        // "curves[3] 'roof'" for the messages
  std::vector<std::string> names;         // the curves' names (may be empty)
  std::vector<BSpline<3>> curves;         // every curve as a 3D B-spline (2D at z = 0)
  std::vector<Handle(Geom_BSplineCurve)> occt_curves;
  std::vector<TopoDS_Edge> edges;         // edges[i] runs curves[i] forward over its domain
  std::vector<std::string> wire_names;
  std::vector<std::vector<std::size_t>> wire_curves;
  std::vector<std::vector<bool>> wire_reversed;
  std::vector<TopoDS_Wire> wires;
  TopoDS_Compound compound;               // the edges, then the wires
};

/// What STEP and IGES files list at their top level, where an edge cannot be both free and
/// in a wire, nor in two wires (their readers would make a second edge of it): every wire
/// whose curves no earlier wire holds, at the place of its first curve, and every other
/// curve by itself, in document order. `notes` says which wires are left out and why.
struct TopLevelItem {
  bool wire = false;  // which of the two `index` counts
  std::size_t index = 0;
};
struct TopLevel {
  std::vector<TopLevelItem> items;
  std::vector<std::string> notes;
};
TopLevel top_level(const DocumentShapes& shapes, const char* format);

/// The k-th edge of wire w, oriented as the wire runs it.
TopoDS_Edge wire_edge(const DocumentShapes& shapes, std::size_t w, std::size_t k);

/// Throws castel::Error naming the curve (`curves[3] 'roof': ...`) or the wire at fault.
DocumentShapes document_shapes(const Document& doc);

/// Refuses (naming the curve and the value) a pole, weight, knot or vertex coordinate that
/// exact_real_writing.hpp cannot print exactly; `file` starts the message.
void check_exactly_printable(const DocumentShapes& shapes, const std::string& file);

inline LengthUnit unit_of(const DocumentShapes& s, const std::string& path) {
  const auto unit = find_length_unit(s.units);
  if (!unit) throw Error(path + ": units: '" + s.units + "' is no length unit STEP or IGES knows");
  return *unit;
}

/// Both return the notes of top_level.
std::vector<std::string> write_step(const std::string& path, const DocumentShapes& shapes);
std::vector<std::string> write_iges(const std::string& path, const DocumentShapes& shapes);

}  // namespace castel::occt::detail
