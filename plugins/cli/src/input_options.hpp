// The options every command that reads FILE arguments shares: --raw and --timeout.
#pragma once

#include <CLI/CLI.hpp>

#include "input.hpp"
#include "option_checks.hpp"

namespace castel::cli {

inline void add_input_options(CLI::App& sub, InputOptions& input) {
  sub.add_flag("--raw", input.raw, "read STEP and IGES without OCCT's shape healing");
  sub.add_option("--timeout", input.timeout,
                 "seconds the reading of a STEP, IGES or BREP file may take (default 600; 0: no limit); a reader "
                 "still running then is killed and that file reported")
      ->check(positive_number("--timeout 60", true));
}

}  // namespace castel::cli
