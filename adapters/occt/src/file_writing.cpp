#include "castel/occt/file_writing.hpp"

#include <BRepTools.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include "castel/error.hpp"
#include "occt_guard.hpp"
#include "shape_writing.hpp"

namespace castel::occt {
namespace {

enum class WrittenFormat { step, iges, brep };

// By the extension, in any case (model.hpp's file_format, which this tree does not define).
WrittenFormat written_format(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash)
                        ? std::string()
                        : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "stp" || ext == "step") return WrittenFormat::step;
  if (ext == "igs" || ext == "iges") return WrittenFormat::iges;
  if (ext == "brep") return WrittenFormat::brep;
  throw Error(path + ": not a file castel writes (the extension must be .stp, .step, .igs, "
              ".iges or .brep, in any case)");
}

void write_brep(const std::string& path, const TopoDS_Shape& shape) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot be opened for writing");
  detail::guarded((path + ": BRepTools::Write").c_str(), [&] { BRepTools::Write(shape, out); });
  out.flush();
  if (!out) throw Error(path + ": writing failed");
}

}  // namespace

TopoDS_Shape to_occt_shape(const Document& doc) { return detail::document_shapes(doc).compound; }

void write_file(const std::string& path, const Document& doc) {
  const WrittenFormat format = written_format(path);
  detail::DocumentShapes shapes;
  try {
    shapes = detail::document_shapes(doc);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
  switch (format) {
    case WrittenFormat::brep:
      write_brep(path, shapes.compound);
      break;
    case WrittenFormat::step:
      detail::check_exactly_printable(shapes, path);
      detail::write_step(path, shapes);
      break;
    case WrittenFormat::iges:
      detail::check_exactly_printable(shapes, path);
      detail::write_iges(path, shapes);
      break;
  }
}

}  // namespace castel::occt
