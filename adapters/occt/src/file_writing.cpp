#include "castel/occt/file_writing.hpp"

#include <BRepTools.hxx>

#include <fstream>
#include <string>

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
  const detail::CapturedMessages quiet;  // OCCT's writers print their statistics to stdout
  detail::DocumentShapes shapes;
  try {
    shapes = detail::document_shapes(doc);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  if (format == FileFormat::brep) {
    write_brep(path, shapes.compound);
    return {};
  }
  detail::check_exactly_printable(shapes, path);
  return format == FileFormat::step ? detail::write_step(path, shapes) : detail::write_iges(path, shapes);
}

}  // namespace castel::occt
