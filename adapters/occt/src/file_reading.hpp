// The format-specific half of read_model: a STEP, IGES or BREP file into an OCCT shape, in
// the file's own length unit, with the names of its edges and wires and OCCT's messages.
#pragma once

#include <Message_ProgressRange.hxx>
#include <NCollection_DataMap.hxx>
#include <TopTools_ShapeMapHasher.hxx>
#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/occt/model.hpp"

namespace castel::occt::detail {

struct ReadShape {
  TopoDS_Shape shape;
  std::string units = "mm";
  std::vector<std::string> warnings;
  // Edges and wires (orientation ignored) to the name the file gives them.
  NCollection_DataMap<TopoDS_Shape, std::string, TopTools_ShapeMapHasher> names;
  // IGES: edges made from a B-spline entity (126) without a transformation, to the curve
  // the entity holds, as written (OCCT's reader clamps unclamped and periodic ones).
  NCollection_DataMap<TopoDS_Shape, int, TopTools_ShapeMapHasher> written_curve;
  std::vector<BSpline<3>> written_curves;
};

/// Throws castel::Error naming the file when OCCT cannot read it or transfers no shape.
ReadShape read_shape(const std::string& path, FileFormat format, bool heal, const Message_ProgressRange& progress);

}  // namespace castel::occt::detail
