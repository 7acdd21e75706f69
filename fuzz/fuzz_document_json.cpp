// Fuzz target: the JSON curve document reader (castel::json::read_document), then what a
// user does next with a document it accepted: evaluate every curve (curve_checks.hpp),
// resolve the wires, write it back and read that again, which must give the same text.
// Only castel::Error may escape the reader; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <variant>

#include "castel/document.hpp"
#include "castel/error.hpp"
#include "castel/json/document_json.hpp"
#include "curve_checks.hpp"
#include "finding.hpp"

namespace {

using castel::fuzz::finding;

template <int D>
void check_document(const castel::DocumentOf<D>& document) {
  for (std::size_t i = 0; i < document.curves.size(); ++i)
    castel::fuzz::check_canonical(document.curves[i].curve, "curves[" + std::to_string(i) + "]");
  try {
    document.resolve_wires();
  } catch (const castel::Error&) {
    // A wire naming no curve is the document's fault, refused with a message.
  }
}

castel::Document read(const std::string& text, const char* what, bool& refused) {
  castel::Document document;
  refused = !castel::fuzz::only_castel_errors(what, [&] { document = castel::json::read_document(text, "<fuzz>"); });
  return document;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  castel::fuzz::current_input = {data, size};
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool refused = false;
  const castel::Document document = read(text, "read_document", refused);
  if (refused) return 0;
  std::visit([](const auto& d) { check_document(d); }, document);

  std::string written;
  try {
    written = castel::json::write_document(document);
  } catch (const std::exception& e) {
    finding(std::string("write_document of an accepted document threw: ") + e.what());
  }
  const castel::Document reread = read(written, "read_document of write_document's text", refused);
  if (refused) {
    try {
      castel::json::read_document(written, "<written>");
    } catch (const castel::Error& e) {
      finding(std::string("the written document does not read back: ") + e.what() + "\n" + written);
    }
  }
  if (reread.index() != document.index()) finding("the written document reads back in another dimension");
  if (castel::json::write_document(reread) != written)
    finding("writing the re-read document gives other text than the first writing:\n" + written);
  return 0;
}
