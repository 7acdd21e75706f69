#include "castel/occt/model.hpp"

#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Message_ProgressScope.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>

#include "castel/bounding_box.hpp"
#include "castel/bspline_reparametrization.hpp"
#include "castel/error.hpp"
#include "castel/occt/edge_conversion.hpp"
#include "file_reading.hpp"
#include "length_units.hpp"
#include "occt_guard.hpp"
#include "occt_messages.hpp"

namespace castel::occt {

namespace {

std::string lower_extension(const std::string& path) {
  return detail::lower_case(std::filesystem::path(path).extension().string());
}

// What the file system can tell before OCCT sees the file.
void check_readable(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw Error(path + ": no such file");
  if (std::filesystem::is_directory(status)) throw Error(path + ": is a directory, not a file");
  if (!std::filesystem::is_regular_file(status)) throw Error(path + ": is not a regular file");
  if (!std::ifstream(path, std::ios::binary)) throw Error(path + ": cannot be opened for reading (permissions?)");
  const auto size = std::filesystem::file_size(path, ec);
  if (size == 0) throw Error(path + ": is empty");
  if (!ec && size > max_model_file_bytes)
    throw Error(path + ": " + std::to_string(size >> 20) + " MB is more than castel reads (" +
                std::to_string(max_model_file_bytes >> 20) + " MB): OCCT needs several times a file's size in memory");
}

// The edge's curve and its entry in the model, or why it has none.
std::optional<ModelCurve> convert_edge(const TopoDS_Edge& edge, std::size_t index, bool free, double tolerance,
                                       std::vector<SkippedEdge>& skipped) {
  try {
    CurveConversion c = from_occt_edge(TopoDS::Edge(edge.Oriented(TopAbs_FORWARD)), tolerance);
    return ModelCurve{"", std::move(c.curve), std::move(c.source), c.exact, c.error, index, free};
  } catch (const Error& e) {
    std::string why = e.what();
    if (why.rfind("edge: ", 0) == 0) why = why.substr(6);
    skipped.push_back({index, why});
    return std::nullopt;
  }
}

// An IGES B-spline as its file holds it, in place of OCCT's reading of it, where the two are
// the same curve over the same domain (to 1e-9 of its size at 8 points a span): OCCT's
// IGES reader clamps unclamped and periodic curves, so only the file's own numbers read back
// what castel wrote.
void take_written(const BSpline<3>& written, ModelCurve& m) {
  const Domain a = written.domain(), b = m.curve.domain();
  if (a.first != b.first || a.last != b.last || written.degree() != m.curve.degree()) return;
  const double size = std::max(bounding_box(written).diagonal(), 1e-300);
  std::vector<double> breaks{a.first};
  for (const auto& [u, mult] : written.interior_knots()) breaks.push_back(u);
  breaks.push_back(a.last);
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s)
    for (int k = 0; k <= 8; ++k) {
      const double t = k == 8 ? breaks[s + 1] : breaks[s] + (breaks[s + 1] - breaks[s]) * k / 8.0;
      if (!(norm(written.evaluate(t) - m.curve.evaluate(t)) <= 1e-9 * size)) return;
    }
  m.curve = written;
}

}  // namespace

FileFormat file_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".stp" || ext == ".step") return FileFormat::step;
  if (ext == ".igs" || ext == ".iges") return FileFormat::iges;
  if (ext == ".brep") return FileFormat::brep;
  throw Error(path + ": unknown file type '" + ext + "': OCCT files are .stp .step .igs .iges .brep");
}

Model read_model(const std::string& path, const ReadOptions& options) {
  const FileFormat format = file_format(path);
  check_readable(path);
  detail::convert_signals();
  Model model;
  model.file = path;
  model.format = format;
  detail::CapturedMessages messages;  // OCCT prints to stdout otherwise
  Handle(detail::ProgressBar) bar;
  if (options.progress_bar) bar = new detail::ProgressBar(std::filesystem::path(path).filename().string());
  Message_ProgressScope scope(bar.IsNull() ? Message_ProgressRange() : bar->Start(), "reading", 10);
  detail::ReadShape read;
  try {
    read = detail::guarded(path.c_str(), [&] { return detail::read_shape(path, format, options.heal, scope.Next(9)); });
  } catch (const Error& e) {
    const auto said = messages.lines();  // OCCT's own word on the failure, where it has one
    if (said.empty()) throw;
    throw Error(std::string(e.what()) + "; " + said.front() +
                (said.size() > 1 ? " (and " + std::to_string(said.size() - 1) + " more)" : ""));
  }
  model.units = read.units;
  model.warnings = std::move(read.warnings);
  for (auto& line : messages.lines()) model.warnings.push_back(std::move(line));

  detail::guarded(path.c_str(), [&] {
    TopTools_IndexedMapOfShape faces, edges, wires;
    TopExp::MapShapes(read.shape, TopAbs_FACE, faces);
    TopExp::MapShapes(read.shape, TopAbs_EDGE, edges);
    TopExp::MapShapes(read.shape, TopAbs_WIRE, wires);
    TopTools_IndexedDataMapOfShapeListOfShape edge_faces, wire_faces;
    TopExp::MapShapesAndAncestors(read.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
    TopExp::MapShapesAndAncestors(read.shape, TopAbs_WIRE, TopAbs_FACE, wire_faces);
    model.faces = static_cast<std::size_t>(faces.Extent());
    model.edges = static_cast<std::size_t>(edges.Extent());

    Message_ProgressScope converting(scope.Next(), "converting", std::max(1, edges.Extent()));
    std::vector<std::size_t> curve_of(model.edges + 1, SIZE_MAX);  // edge index -> curve index
    for (Standard_Integer i = 1; i <= edges.Extent(); ++i, converting.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(edges(i));
      const bool free = !edge_faces.Contains(edge) || edge_faces.FindFromKey(edge).IsEmpty();
      auto m = convert_edge(edge, static_cast<std::size_t>(i), free, options.tolerance, model.skipped);
      if (!m) continue;
      if (const std::string* name = read.names.Seek(edge)) m->name = *name;
      if (const int* w = read.written_curve.Seek(edge)) take_written(read.written_curves[static_cast<std::size_t>(*w)], *m);
      if (auto periodic = as_periodic(m->curve)) m->curve = std::move(*periodic);  // as STEP holds castel's
      curve_of[static_cast<std::size_t>(i)] = model.curves.size();
      model.curves.push_back(std::move(*m));
    }

    for (Standard_Integer w = 1; w <= wires.Extent(); ++w) {
      // As its face uses it: the explorer follows a reversed wire of a face only as it is.
      const TopoDS_Wire& wire = TopoDS::Wire(wires(w));
      ModelWire mw;
      TopoDS_Face face;
      if (wire_faces.Contains(wire) && !wire_faces.FindFromKey(wire).IsEmpty()) {
        face = TopoDS::Face(wire_faces.FindFromKey(wire).First());
        mw.face = static_cast<std::size_t>(faces.FindIndex(face));
      }
      if (const std::string* name = read.names.Seek(wire)) mw.name = *name;
      int explored = 0, in_wire = 0;
      for (TopoDS_Iterator it(wire); it.More(); it.Next()) ++in_wire;
      BRepTools_WireExplorer explorer;
      if (face.IsNull()) explorer.Init(wire); else explorer.Init(wire, face);
      for (; explorer.More(); explorer.Next()) {
        ++explored;
        const auto index = static_cast<std::size_t>(edges.FindIndex(explorer.Current()));
        if (index == 0 || curve_of[index] == SIZE_MAX) {  // degenerated (a point) or skipped
          if (index != 0 && !BRep_Tool::Degenerated(explorer.Current()))
            model.warnings.push_back("OCCT's wire " + std::to_string(w) + " (TopExp::MapShapes order): its edge " +
                                     std::to_string(index) + " gave no curve, so the chain has a gap there");
          continue;
        }
        mw.curves.push_back(curve_of[index]);
        mw.reversed.push_back(explorer.Orientation() == TopAbs_REVERSED);
      }
      if (explored != in_wire)
        model.warnings.push_back("OCCT's wire " + std::to_string(w) + " (TopExp::MapShapes order): its explorer followed " +
                                 std::to_string(explored) + " of its " + std::to_string(in_wire) +
                                 " edges (they are not connected end to start)");
      TopoDS_Vertex first, last;
      TopExp::Vertices(wire, first, last);
      mw.closed = !first.IsNull() && first.IsSame(last);
      if (!mw.curves.empty()) model.wires.push_back(std::move(mw));
    }
  });
  return model;
}

DocumentOf<3> to_document(const Model& model) {
  DocumentOf<3> doc;
  doc.units = model.units;
  for (const auto& c : model.curves) {
    BSplineSource<3> source{c.curve.degree(), c.curve.knots(), c.curve.poles(), c.curve.weights(), c.curve.is_periodic()};
    doc.curves.emplace_back(c.name, std::move(source));
  }
  for (const auto& w : model.wires) {
    Wire wire;
    wire.name = w.name;
    for (std::size_t i : w.curves) wire.curves.emplace_back(i);
    wire.reversed = w.reversed;
    wire.closed = w.closed;
    doc.wires.push_back(std::move(wire));
  }
  return doc;
}

}  // namespace castel::occt
