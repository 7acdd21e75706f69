// STEP, IGES and BREP files for the commands (only in a build with the OCCT adapter).
#pragma once

#include <string>

#include "castel/occt/model.hpp"
#include "input.hpp"

namespace castel::cli {

/// read_model with a progress bar when stderr is a terminal; in a child process unless
/// options.isolate_reader is false. A reader that dies of a signal or outlives
/// options.timeout is a castel::Error naming the file.
occt::Model read_model_input(const std::string& path, const InputOptions& options);

/// In the reading child: the file read here, as the JSON object read_model_input expects
/// ({"model": ...} or {"error": message}).
std::string read_model_answer(const std::string& path, const InputOptions& options);

/// One line on stderr when OCCT had messages or edges gave no curve: `castel info` lists them.
void report_model_notes(const occt::Model& model);

}  // namespace castel::cli
