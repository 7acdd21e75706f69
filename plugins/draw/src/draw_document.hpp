// A DRAW variable as a castel curve document: a curve (one B-spline, exactly where
// from_occt_curve is exact) or a shape (every unique edge and wire, as read_model reads a
// file). read_model takes files only, so a shape goes through a temporary BREP file, which
// BRepTools writes with every real exact; its curves are named e1, e2, ... by their edge's
// index in TopExp::MapShapes order, which is the order of `explode shape e`.
#pragma once

#include <string>
#include <vector>

#include "castel/document.hpp"

namespace castel::draw {

struct DrawDocument {
  DocumentOf<3> document;
  std::string what;                // "curve Geom_Circle", "shape: 12 edges, 3 wires"
  std::vector<std::string> notes;  // approximations, skipped edges
};

/// Throws castel::Error naming `name` when it is neither a 3D curve nor a shape, or when
/// its conversion fails.
DrawDocument draw_document(const char* name);

}  // namespace castel::draw
