#include "model_input.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <iostream>

namespace castel::cli {

occt::Model read_model_input(const std::string& path, const InputOptions& options) {
  occt::ReadOptions read;
  read.heal = !options.raw;
  read.progress_bar = ::isatty(STDERR_FILENO) == 1;
  return occt::read_model(path, read);
}

void report_model_notes(const occt::Model& model) {
  if (model.warnings.empty() && model.skipped.empty()) return;
  std::cerr << fmt::format("castel: note: {}: {} edge{} without a curve, {} message{} from OCCT's reader "
                           "('castel info {}' lists them)\n",
                           model.file, model.skipped.size(), model.skipped.size() == 1 ? "" : "s",
                           model.warnings.size(), model.warnings.size() == 1 ? "" : "s", model.file);
}

}  // namespace castel::cli
