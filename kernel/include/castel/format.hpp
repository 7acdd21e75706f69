// Small helpers for error messages: numbers as they would round-trip, indexed names.
#pragma once

#include <cstddef>
#include <string>

namespace castel {

/// The shortest text that reads back as the same double ("0.1", "NaN", "inf", "-inf").
std::string fmt_number(double x);

/// "name[i]".
std::string fmt_index(const char* name, std::size_t i);
inline std::string fmt_index(const std::string& name, std::size_t i) {
  return fmt_index(name.c_str(), i);
}

}  // namespace castel
