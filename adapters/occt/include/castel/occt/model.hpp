// A STEP, IGES or BREP file as castel sees it: one curve per unique edge, the wires that
// chain them, the names the file gives, its length unit and what OCCT's reader said.
//
// Coordinates stay in the file's own length unit (OCCT would scale them to millimetres):
// castel reports the numbers the file's author wrote. IGES B-splines are read whole, not
// split at their C0 knots (DESIGN.md, "Reading files faithfully").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/document.hpp"

namespace castel::occt {

enum class FileFormat { step, iges, brep };

/// By the extension, in any case: .stp .step, .igs .iges, .brep. Throws castel::Error for
/// any other, naming the path.
FileFormat file_format(const std::string& path);

struct ReadOptions {
  bool heal = true;          // OCCT's default shape healing (ShapeFix) after translation; false: raw
  double tolerance = 1e-7;   // for edge curves that are not exactly B-splines (from_occt_curve)
  bool progress_bar = false; // OCCT's progress drives a bar on stderr (the CLI sets it on a terminal)
};

struct ModelCurve {
  std::string name;         // the file's name for the edge or its curve; may be empty
  BSpline<3> curve;         // the edge's 3D curve: located, trimmed to the edge, in its own direction
  std::string source;       // OCCT's type of the edge's curve: "Geom_BSplineCurve", "Geom_Circle", ...
  bool exact = true;        // false: approximated (offset and other curves), within `error`
  double error = 0.0;
  std::size_t edge = 0;     // 1-based index in TopExp::MapShapes(shape, TopAbs_EDGE) order
  bool free = false;        // true: the edge belongs to no face
};

/// An ordered chain of connected edges (BRepTools_WireExplorer order); reversed[i] is true
/// where the wire runs curves[i] from its end to its start. Edges without a curve
/// (degenerated, skipped) are left out of the chain.
struct ModelWire {
  std::string name;
  std::vector<std::size_t> curves;  // 0-based indices into Model::curves
  std::vector<bool> reversed;
  bool closed = false;
  std::size_t face = 0;             // 1-based index of its face in MapShapes(shape, TopAbs_FACE), 0: free
};

/// An edge that gave no curve, and why: degenerated, no 3D curve, conversion refused.
struct SkippedEdge {
  std::size_t edge = 0;
  std::string reason;
};

struct Model {
  std::string file;
  FileFormat format = FileFormat::step;
  std::string units = "mm";  // castel's name for the file's length unit: mm, cm, m, km, um, inch, ft, mi, mil, uin
  std::vector<ModelCurve> curves;
  std::vector<ModelWire> wires;
  std::vector<SkippedEdge> skipped;
  std::vector<std::string> warnings;  // the reader's own messages (fails and warnings of the load and transfer)
  std::size_t faces = 0;              // unique faces
  std::size_t edges = 0;              // unique edges, skipped ones included
};

/// The largest STEP, IGES or BREP file read_model takes: 1 GiB (OCCT's reader needs several
/// times a file's size in memory).
inline constexpr std::uintmax_t max_model_file_bytes = std::uintmax_t{1} << 30;

/// Reads a file. Throws castel::Error naming the file: missing, a directory, empty, larger
/// than max_model_file_bytes, not of its format, truncated, no shape, or OCCT failing (with
/// OCCT's message where it has one).
Model read_model(const std::string& path, const ReadOptions& options = {});

/// The model as a curve document: one "bspline" curve per model curve, named as in the file
/// (unnamed ones are selected by index), wires with their orientation, the unit.
DocumentOf<3> to_document(const Model& model);

}  // namespace castel::occt
