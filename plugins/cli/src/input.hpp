// Reading the FILE arguments of the castel commands and writing their outputs: the
// extension decides the format (.json curve documents; .stp .step .igs .iges .brep through
// the OCCT adapter when castel is built with it).
#pragma once

#include <string>

#include "castel/document.hpp"

namespace castel::cli {

struct InputOptions {
  bool raw = false;  // STEP/IGES without OCCT's shape healing
  // STEP, IGES and BREP files are read by OCCT in a child process (model_input.cpp), so that
  // a crash of its reader is an error for that file; false: in this process (a child itself).
  bool isolate_reader = true;
  double timeout = 600;  // seconds the reading child may take (0: no limit); then it is killed
};

/// True for the extensions the OCCT adapter reads and writes.
bool is_occt_file(const std::string& path);

/// A curve document from a .json file, or from a STEP, IGES or BREP file (one B-spline per
/// edge, the file's wires and unit; OCCT's messages and skipped edges summed up on stderr).
/// Anything else is a castel::Error.
Document read_input(const std::string& path, const InputOptions& options = {});

/// Commands that write curve documents take OUT as .json, '-' (standard output as JSON), or,
/// when `files_too`, a STEP, IGES or BREP file; anything else is a castel::Error.
void require_document_output(const std::string& path, const std::string& command, bool files_too);

/// Writes a document to OUT as require_document_output allowed.
void write_document_output(const std::string& path, const Document& doc);

/// Where a command's output goes: a file when `path` is set, else standard output.
void write_output(const std::string& path, const std::string& text);

}  // namespace castel::cli
