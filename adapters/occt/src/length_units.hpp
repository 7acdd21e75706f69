// The kernel's length units (castel/length_units.hpp) as OCCT and IGES name them: OCCT's name
// is castel's in capitals ("MM", "INCH": xstep.cascade.unit, write.step.unit,
// write.iges.unit), and the kernel's table is in the order of IGES's unit flags.
#pragma once

#include <array>
#include <cctype>
#include <optional>
#include <string>

#include "castel/length_units.hpp"

namespace castel::occt::detail {

struct LengthUnit {
  std::string castel;  // "mm"
  std::string occt;    // "MM"
  int iges_flag;       // IGES global section parameter 14
  double millimetres;
};

// IGES 5.3 §2.2.4.3, parameter 14: flag 3 (unit named in parameter 15) has no row.
inline constexpr std::array<int, castel::length_units.size()> iges_unit_flags{1, 2, 4, 5, 6, 7, 8, 9, 10, 11};

inline LengthUnit occt_length_unit(std::size_t i) {
  const castel::LengthUnit& u = castel::length_units[i];
  std::string occt(u.name);
  for (char& c : occt) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return {std::string(u.name), occt, iges_unit_flags[i], u.millimetres};
}

/// By castel's name or OCCT's, in any case.
inline std::optional<LengthUnit> find_length_unit(const std::string& name) {
  const auto unit = castel::find_length_unit(name);
  for (std::size_t i = 0; unit && i < castel::length_units.size(); ++i)
    if (castel::length_units[i].name == unit->name) return occt_length_unit(i);
  return std::nullopt;
}

/// By IGES's unit flag; none for flag 3 and unknown flags.
inline std::optional<LengthUnit> iges_length_unit(int flag) {
  for (std::size_t i = 0; i < iges_unit_flags.size(); ++i)
    if (iges_unit_flags[i] == flag) return occt_length_unit(i);
  return std::nullopt;
}

inline std::string lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace castel::occt::detail
