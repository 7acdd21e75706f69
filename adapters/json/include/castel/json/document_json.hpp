// Reading and writing the curve document of DESIGN.md as JSON (nlohmann_json). Numbers are
// written in the shortest form that reads back as the same double, so a document
// round-trips bit for bit.
#pragma once

#include <cstdint>
#include <string>

#include "castel/document.hpp"

namespace castel::json {

/// The largest curve document castel reads: 256 MiB of JSON (its parse tree takes several
/// times that in memory; 10^6 3D poles take about 70 MB).
inline constexpr std::uintmax_t max_document_bytes = std::uintmax_t{256} << 20;

/// Throws castel::Error naming `source` when `bytes` exceeds max_document_bytes.
void check_document_size(std::uintmax_t bytes, const std::string& source);

/// Parses a document; `source` names it in messages (a file name). Throws castel::Error
/// naming the problem and where it is (`roof.json: curves[2].poles[4][1] is NaN`).
Document read_document(const std::string& text, const std::string& source = "<input>");

/// Reads a file; a missing or unreadable file is a castel::Error naming it.
Document read_document_file(const std::string& path);

/// The message for JSON text nlohmann_json could not parse: `source: malformed JSON: ...`,
/// with the line and column also where nlohmann gives none (a number overflowing a double).
std::string malformed_json(const std::string& source, const std::string& text, const std::string& parser_message);

/// The document as JSON text, two-space indented.
std::string write_document(const Document& document);

}  // namespace castel::json
