#include "draw_document.hpp"

#include <BRepTools.hxx>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "castel/occt/curve_conversion.hpp"
#include "castel/occt/model.hpp"
#include "draw_arguments.hpp"

namespace castel::draw {

namespace {

// A file that is removed when it goes out of scope.
struct TemporaryFile {
  std::string path;
  TemporaryFile() {
    static std::atomic<unsigned> count{0};
    path = (std::filesystem::temp_directory_path() / fmt::format("castel_draw_{}_{}.brep", ::getpid(), count++)).string();
  }
  ~TemporaryFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
};

DocumentCurve<3> as_document_curve(const std::string& name, const BSpline<3>& c) {
  return {name, BSplineSource<3>{c.degree(), c.knots(), c.poles(), c.weights(), c.is_periodic()}};
}

}  // namespace

DrawDocument draw_document(const char* name) {
  DrawDocument out;
  out.document.units = "model units";
  if (const Handle(Geom_Curve) curve = curve_variable(name); !curve.IsNull()) {
    const occt::CurveConversion c = occt::from_occt_curve(curve);
    out.document.curves.push_back(as_document_curve(name, c.curve));
    out.what = "curve " + c.source;
    if (!c.exact) out.notes.push_back(fmt::format("{} is approximated by a B-spline within {:.3g}", c.source, c.error));
    return out;
  }
  const TopoDS_Shape shape = shape_variable(name);
  if (shape.IsNull()) throw UsageError(std::string("'") + name + "' is neither a 3D curve nor a shape of DRAW");
  TemporaryFile brep;
  if (!BRepTools::Write(shape, brep.path.c_str()))
    throw Error(std::string(name) + ": the shape cannot be written to " + brep.path);
  occt::Model model = occt::read_model(brep.path);
  for (auto& c : model.curves)
    if (c.name.empty()) c.name = "e" + std::to_string(c.edge);
  out.document = occt::to_document(model);
  out.document.units = "model units";
  out.what = fmt::format("shape: {} edges, {} wires, {} faces", model.edges, model.wires.size(), model.faces);
  for (const auto& c : model.curves)
    if (!c.exact) out.notes.push_back(fmt::format("{} ({}) is approximated within {:.3g}", c.name, c.source, c.error));
  for (const auto& s : model.skipped) out.notes.push_back(fmt::format("edge e{} skipped: {}", s.edge, s.reason));
  return out;
}

}  // namespace castel::draw
