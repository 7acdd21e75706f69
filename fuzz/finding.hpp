// What a fuzz target does on a finding: says what broke on stderr, then abort(), which both
// libFuzzer (a crash, the input saved) and the g++ replay (a failed ctest) report.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace castel::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// A refusal (castel::Error), said on stderr only when CASTEL_FUZZ_VERBOSE is set: to see
/// which seeds reach past validation (`CASTEL_FUZZ_VERBOSE=1 replay_<target> corpus/<target>`).
inline void refused(const char* message) {
  static const bool verbose = std::getenv("CASTEL_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "refused: %s\n", message);
}

}  // namespace castel::fuzz
