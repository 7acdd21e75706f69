#include "model_input.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "batch_child.hpp"
#include "castel/error.hpp"
#include "model_json.hpp"

namespace castel::cli {

namespace {

occt::Model read_model_here(const std::string& path, const InputOptions& options) {
  occt::ReadOptions read;
  read.heal = !options.raw;
  read.progress_bar = ::isatty(STDERR_FILENO) == 1;
  return occt::read_model(path, read);
}

// `castel read-model --child` (command_read_model.cpp) reads the file and answers one JSON
// object on its stdout: {"model": ...} or {"error": message}. On a terminal its stderr is
// ours, so OCCT's progress bar still shows; otherwise it is captured and only castel's own
// lines ("castel: ...") are passed on, so that what OCCT prints when it aborts
// (fuzz/crashers/model_reading) does not reach a log.
occt::Model read_model_in_child(const std::string& path, const InputOptions& options) {
  std::vector<std::string> arguments{"read-model", "--child"};
  if (options.raw) arguments.emplace_back("--raw");
  arguments.insert(arguments.end(), {"--", path});
  const ChildOutcome c = run_self(arguments, options.timeout, ::isatty(STDERR_FILENO) == 1);
  std::istringstream said(c.err);
  for (std::string line; std::getline(said, line);)
    if (line.rfind("castel: ", 0) == 0) std::cerr << line << "\n";
  if (c.timed_out)
    throw Error(fmt::format("{}: OCCT's reader gave no answer after {} s and was killed; check that the file is "
                            "whole (--timeout SEC gives it longer)",
                            path, options.timeout));
  if (c.signal != 0)
    throw Error(path + ": OCCT's reader died of " + describe_signal(c.signal) +
                " reading it");
  const nlohmann::json answer = nlohmann::json::parse(c.out, nullptr, false);
  if (answer.is_object() && answer.contains("error") && answer["error"].is_string())
    throw Error(answer["error"].get<std::string>());
  if (c.exit_code != 0 || !answer.is_object() || !answer.contains("model"))
    throw Error(fmt::format("{}: OCCT's reader stopped (exit code {}) without a model: OCCT aborted on this file",
                            path, c.exit_code));
  return model_from_json(answer["model"]);
}

}  // namespace

occt::Model read_model_input(const std::string& path, const InputOptions& options) {
  return options.isolate_reader ? read_model_in_child(path, options) : read_model_here(path, options);
}

std::string read_model_answer(const std::string& path, const InputOptions& options) {
  try {
    InputOptions here = options;
    here.isolate_reader = false;
    return nlohmann::json{{"model", model_json(read_model_input(path, here))}}.dump();
  } catch (const Error& e) {
    return nlohmann::json{{"error", e.what()}}.dump();
  }
}

void report_model_notes(const occt::Model& model) {
  if (model.warnings.empty() && model.skipped.empty()) return;
  std::cerr << fmt::format("castel: note: {}: {} edge{} without a curve, {} message{} from OCCT's reader "
                           "('castel info {}' lists them)\n",
                           model.file, model.skipped.size(), model.skipped.size() == 1 ? "" : "s",
                           model.warnings.size(), model.warnings.size() == 1 ? "" : "s", model.file);
}

}  // namespace castel::cli
