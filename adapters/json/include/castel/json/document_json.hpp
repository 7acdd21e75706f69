// Reading and writing the curve document of DESIGN.md as JSON (nlohmann_json). Numbers are
// written in the shortest form that reads back as the same double, so a document
// round-trips bit for bit.
#pragma once

#include <string>

#include "castel/document.hpp"

namespace castel::json {

/// Parses a document; `source` names it in messages (a file name). Throws castel::Error
/// naming the problem and where it is (`roof.json: curves[2].poles[4][1] is NaN`).
Document read_document(const std::string& text, const std::string& source = "<input>");

/// Reads a file; a missing or unreadable file is a castel::Error naming it.
Document read_document_file(const std::string& path);

/// The document as JSON text, two-space indented.
std::string write_document(const Document& document);

}  // namespace castel::json
