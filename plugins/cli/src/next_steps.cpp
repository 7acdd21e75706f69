#include "next_steps.hpp"

namespace castel::cli {

namespace {

bool has(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// `castel info FILE`, or `castel info` with FILE left to the user when there are several.
std::string info_command(const std::string& file) { return "`castel info " + (file.empty() ? std::string("FILE") : file) + "`"; }

std::string next_step(const std::string& m, const std::string& command, const std::string& file) {
  // Curve selection (the document's select).
  if (has(m, "no curve is named '") || has(m, "does not exist: the document has"))
    return "run " + info_command(file) + " to list its curves (--curve takes a name or a 0-based index)";
  // Files.
  if (ends_with(m, ": no such file") || has(m, ": cannot open the file (missing, a directory, or unreadable)"))
    return "check the path (a relative one starts from the current folder)";
  if (has(m, ": cannot open for writing") || has(m, ": cannot be opened for writing") || has(m, ": cannot write") ||
      has(m, ": writing failed"))
    return "check that the folder exists and that you may write there";
  if (has(m, ": malformed JSON: ")) return "fix the JSON at that line and column (NaN and Infinity are not JSON)";
  // STEP, IGES and BREP files OCCT could not read.
  if (has(m, "it holds no STEP data") || has(m, "it holds no IGES data") || has(m, "not an OCCT BREP file") ||
      has(m, "OCCT cannot read it") || has(m, "OCCT's reader died of") || has(m, "the file is cut short") ||
      has(m, "OCCT aborted on this file"))
    return "check that the file is whole and of the kind its extension says";
  if (has(m, "the file holds no shape that OCCT can transfer") || has(m, "OCCT transferred no shape"))
    return "check that the file holds geometry; --raw reads it without OCCT's shape healing";
  // A curve document that does not validate: the message names the field.
  if (!file.empty() && m.rfind(file + ": ", 0) == 0 && !has(m, "; ") && file.size() > 5 &&
      file.compare(file.size() - 5, 5, ".json") == 0 && command != "fit")
    return "fix that field of " + file +
           " (data/samples/families.json in castel's sources has an example of every kind of curve)";
  // Tessellation limits.
  if (command == "tessellate" && has(m, "tolerance = ")) return "give a larger --tol (in the file's units)";
  // Fitting: the kernel names the parameter of the fit.
  if (command == "fit") {
    if (has(m, "pole_count = ")) return "give --poles between --degree + 1 and the number of points";
    if (has(m, "singular")) return "give fewer --poles, a lower --degree or more points";
    if (has(m, "needs at least") || has(m, "are needed")) return "give more points or a lower --degree";
    if (has(m, "coincides with") || has(m, "params")) return "remove repeated points, or give increasing t values";
  }
  return "";
}

}  // namespace

std::string with_next_step(const std::string& message, const std::string& command, const std::string& file) {
  const std::string step = next_step(message, command, file);
  return step.empty() ? message : message + "; " + step;
}

std::string help_step(const std::string& command) {
  return "run `castel " + (command.empty() ? std::string() : command + " ") + "--help`";
}

}  // namespace castel::cli
