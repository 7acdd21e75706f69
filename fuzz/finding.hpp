// What a fuzz target does on a finding: says what broke on stderr, then abort(), which both
// libFuzzer (a crash, the input saved) and the g++ replay (a failed ctest) report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <string>

#include "castel/error.hpp"

namespace castel::fuzz {

/// Describes the curve being checked, for the finding's message (set by curve_checks.hpp).
inline std::function<std::string()> current_description;

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  if (current_description) std::fprintf(stderr, "%s\n", current_description().c_str());
  std::fflush(stderr);
  std::abort();
}

/// The input being run, set by each target, for wild_result's note.
struct CurrentInput {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};
inline CurrentInput current_input;

/// A NaN or infinite derivative of a "wild" curve (curve_checks.hpp): reported for the lead,
/// not a crash, so that a run goes on to find other things. The first three of a process
/// are said on stderr with the input in hex ("FUZZ WILD"), then only counted.
inline void wild_result(const std::string& what) {
  static int count = 0;
  if (++count > 3) return;
  std::fprintf(stderr, "FUZZ WILD: %s; input (%zu bytes, hex): ", what.c_str(), current_input.size);
  for (std::size_t i = 0; i < current_input.size && i < 4096; ++i) std::fprintf(stderr, "%02x", current_input.data[i]);
  std::fprintf(stderr, "\n");
}

/// A refusal (castel::Error), said on stderr only when CASTEL_FUZZ_VERBOSE is set: to see
/// which seeds reach past validation (`CASTEL_FUZZ_VERBOSE=1 replay_<target> corpus/<target>`).
inline void refused(const char* message) {
  static const bool verbose = std::getenv("CASTEL_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "refused: %s\n", message);
}

/// Runs f, which may refuse bad input with castel::Error only: a castel::Error is a refusal
/// (false), any other exception a finding that names `what`. True when f returned.
template <class F>
bool only_castel_errors(const std::string& what, F&& f) {
  try {
    f();
    return true;
  } catch (const castel::Error& e) {
    refused(e.what());  // what bad input must get
  } catch (const std::exception& e) {
    finding(what + " threw a std::exception that is not castel::Error: " + e.what());
  } catch (...) {
    finding(what + " threw something that is not a std::exception");
  }
  return false;
}

}  // namespace castel::fuzz
