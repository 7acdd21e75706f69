// The length units STEP, IGES and OCCT share, by castel's names (the CLI and documents use
// them) and OCCT's ("MM", "INCH": xstep.cascade.unit, write.step.unit, write.iges.unit).
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>

namespace castel::occt::detail {

struct LengthUnit {
  const char* castel;  // "mm"
  const char* occt;    // "MM"
  int iges_flag;       // IGES global section parameter 14
  double millimetres;
};

// In the order of IGES's unit flags 1..11 (IGES 5.3 §2.2.4.3, parameter 14), which OCCT's
// xstep.cascade.unit enumeration follows; flag 3 (unit named in parameter 15) has no row.
inline constexpr std::array<LengthUnit, 10> length_units{{
    {"inch", "INCH", 1, 25.4},
    {"mm", "MM", 2, 1.0},
    {"ft", "FT", 4, 304.8},
    {"mi", "MI", 5, 1609344.0},
    {"m", "M", 6, 1000.0},
    {"km", "KM", 7, 1.0e6},
    {"mil", "MIL", 8, 0.0254},
    {"um", "UM", 9, 1.0e-3},
    {"cm", "CM", 10, 10.0},
    {"uin", "UIN", 11, 2.54e-5},
}};

inline std::string lower_case(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// By castel's name or OCCT's, in any case.
inline std::optional<LengthUnit> find_length_unit(const std::string& name) {
  const std::string wanted = lower_case(name);
  for (const auto& u : length_units)
    if (wanted == u.castel || wanted == lower_case(u.occt)) return u;
  return std::nullopt;
}

}  // namespace castel::occt::detail
