// Checks of numeric options whose messages say what to give: CLI11's PositiveNumber prints
// its range as "0.000000 to 1797693134862315708...", which tells a user nothing.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace castel::cli {

/// A finite number > 0 (or >= 0 with `zero_too`); the message gives `example`, e.g. "--tol 0.01".
inline CLI::Validator positive_number(const std::string& example, bool zero_too = false) {
  return CLI::Validator(
      [example, zero_too](std::string& text) -> std::string {
        double x = 0;
        std::size_t used = 0;
        try {
          x = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const bool ok = used == text.size() && used > 0 && std::isfinite(x) && (x > 0 || (zero_too && x == 0));
        return ok ? std::string()
                  : "'" + text + "' is not a number " + (zero_too ? ">= 0" : "> 0") + "; give one, e.g. " + example;
      },
      zero_too ? "NUMBER >= 0" : "NUMBER > 0");
}

}  // namespace castel::cli
