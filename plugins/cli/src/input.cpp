#include "input.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "castel/error.hpp"
#include "castel/json/document_json.hpp"
#if CASTEL_CLI_WITH_OCCT
#include "castel/occt/file_writing.hpp"
#include "castel/occt/model.hpp"
#include "model_input.hpp"
#endif

namespace castel::cli {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext;
}

#if !CASTEL_CLI_WITH_OCCT
[[noreturn]] void no_occt(const std::string& path) {
  throw Error(path + ": ." + lower_extension(path) +
              " files need the OCCT adapter, which this build of castel does not have (CASTEL_WITH_OCCT=OFF); build castel with "
              "-DCASTEL_WITH_OCCT=ON, or convert the file to .json with a castel that has it");
}
#endif

}  // namespace

bool is_occt_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == "stp" || ext == "step" || ext == "igs" || ext == "iges" || ext == "brep";
}

Document read_input(const std::string& path, const InputOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path + ": no such file; check the path (a relative one starts from the current folder)");
  if (std::filesystem::is_directory(path, ec))
    throw Error(path + ": a directory; give a file in it (only castel analyze takes directories)");
  const std::string ext = lower_extension(path);
  if (ext == "json") return json::read_document_file(path);
  if (is_occt_file(path)) {
#if CASTEL_CLI_WITH_OCCT
    const occt::Model model = read_model_input(path, options);
    report_model_notes(model);
    return occt::to_document(model);
#else
    (void)options;
    no_occt(path);
#endif
  }
  if (ext.empty())
    throw Error(path + ": a file name without an extension: castel reads .json curve documents and .stp .step .igs "
                ".iges .brep files, by their extension; name the file with one of those if it is one");
  throw Error(path + ": unknown file type '." + ext +
              "': castel reads .json curve documents and .stp .step .igs .iges .brep files; name the file with "
              "one of those extensions if it is one");
}

void require_document_output(const std::string& path, const std::string& command, bool files_too) {
  if (path == "-" || lower_extension(path) == "json") return;
  if (files_too && is_occt_file(path)) {
#if !CASTEL_CLI_WITH_OCCT
    no_occt(path);
#endif
    return;
  }
  throw Error(path + ": " + command + " writes curve documents (.json" +
              (files_too ? ", .stp .step .igs .iges .brep)" : ")") +
              "; name the output with one of those extensions, or '-' for standard output");
}

void write_document_output(const std::string& path, const Document& doc) {
#if CASTEL_CLI_WITH_OCCT
  if (is_occt_file(path)) {
    for (const auto& note : occt::write_file(path, doc)) std::cerr << "castel: warning: " << path << ": " << note << "\n";
    return;
  }
#endif
  write_output(path, json::write_document(doc));
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    std::cout.flush();
    if (!std::cout) throw Error("cannot write to standard output");
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open for writing");
  out << text;
  out.close();
  if (!out) throw Error(path + ": cannot write");
}

}  // namespace castel::cli
