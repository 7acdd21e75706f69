// The length units a curve document, STEP or IGES file may be in, by castel's names, and
// their size in millimetres (exact: the inch is 25.4 mm by definition, NIST SP 811 B.8).
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>

namespace castel {

struct LengthUnit {
  std::string_view name;  ///< castel's name: "mm", "inch", ...
  double millimetres;
};

/// In the order of IGES's unit flags 1, 2, 4..11 (IGES 5.3 §2.2.4.3, parameter 14).
inline constexpr std::array<LengthUnit, 10> length_units{{
    {"inch", 25.4},
    {"mm", 1.0},
    {"ft", 304.8},
    {"mi", 1609344.0},
    {"m", 1000.0},
    {"km", 1.0e6},
    {"mil", 0.0254},
    {"um", 1.0e-3},
    {"cm", 10.0},
    {"uin", 2.54e-5},
}};

/// By castel's name, in any case; none for a name castel does not know.
inline std::optional<LengthUnit> find_length_unit(std::string_view name) {
  std::string wanted(name);
  std::transform(wanted.begin(), wanted.end(), wanted.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& u : length_units)
    if (u.name == wanted) return u;
  return std::nullopt;
}

}  // namespace castel
