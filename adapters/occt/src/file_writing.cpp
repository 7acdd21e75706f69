#include "castel/occt/file_writing.hpp"

#include <BRepTools.hxx>
#include <UnitsMethods.hxx>

#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include "castel/error.hpp"
#include "castel/occt/model.hpp"
#include "occt_guard.hpp"
#include "occt_messages.hpp"
#include "shape_writing.hpp"

namespace castel::occt {
namespace {

void write_brep(const std::string& path, const TopoDS_Shape& shape) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot be opened for writing");
  detail::guarded((path + ": BRepTools::Write").c_str(), [&] { BRepTools::Write(shape, out); });
  out.flush();
  if (!out) throw Error(path + ": writing failed");
}

}  // namespace

TopoDS_Shape to_occt_shape(const Document& doc) { return detail::document_shapes(doc).compound; }

std::vector<std::string> write_file(const std::string& path, const Document& doc) {
  const FileFormat format = file_format(path);
  const std::size_t count = std::visit([](const auto& d) { return d.curves.size(); }, doc);
  if (count == 0) throw Error(path + ": the document has no curves to write");
  detail::convert_signals();
  const detail::CapturedMessages quiet;  // OCCT's writers print their statistics to stdout
  // The writers set OCCT's session unit to the document's; the process keeps its own.
  const double session_unit = UnitsMethods::GetCasCadeLengthUnit();
  struct RestoreUnit {
    double mm;
    ~RestoreUnit() { UnitsMethods::SetCasCadeLengthUnit(mm); }
  } restore{session_unit};
  detail::DocumentShapes shapes;
  try {
    shapes = detail::document_shapes(doc);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  std::vector<std::string> notes;
  if (doc.index() == 0) notes.push_back("the document is 2D: its curves are written in the plane z = 0 and read back 3D");
  if (format == FileFormat::brep) {
    write_brep(path, shapes.compound);
    if (shapes.units != "mm")
      notes.push_back("BREP files carry no length unit: the document's '" + shapes.units + "' is not written (castel reads BREP as mm)");
    return notes;
  }
  detail::check_exactly_printable(shapes, path);
  try {
    const auto written = format == FileFormat::step ? detail::write_step(path, shapes) : detail::write_iges(path, shapes);
    notes.insert(notes.end(), written.begin(), written.end());
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw Error(path + ": " + what);
  }
  return notes;
}

}  // namespace castel::occt
