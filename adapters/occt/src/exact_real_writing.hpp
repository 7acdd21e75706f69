// Every real of a written STEP or IGES file printed so that it reads back bit for bit.
//
// OCCT's writers print a real through Interface_FloatWriter into a char[24]
// (StepData_StepWriter::Send, IGESData_IGESWriter::Send): at most 23 characters. 17
// significant digits always read back exactly, and "%#.17G" keeps the decimal point a STEP
// real needs, in at most 23 characters while the exponent has two digits, that is for
// 1e-99 <= |x| < 1e100. Outside that range a negative real would need 24, so there the
// format is "%#.15E" (16 digits, 23 characters at most): never an overflow, and exact for
// every real whose 16-digit rounding reads back as itself (0, 1e-300, -5e-324, ...). A real
// that does not is refused before writing (exactly_printable). Zero suppression stays off:
// Interface_FloatWriter::Convert scans only 16 characters for it and truncates longer text.
#pragma once

#include <Interface_FloatWriter.hxx>

#include <cstdlib>
#include <string>

namespace castel::occt::detail {

inline constexpr const char* exact_real_format = "%#.17G";
inline constexpr const char* extreme_real_format = "%#.15E";
inline constexpr double exact_range_low = 1e-99;
inline constexpr double exact_range_high = 1e100;

inline void set_exact_reals(Interface_FloatWriter& writer) {
  writer.SetFormat(extreme_real_format, Standard_True);  // resets: no range, no zero suppression
  writer.SetFormatForRange(exact_real_format, exact_range_low, exact_range_high);
  writer.SetZeroSuppress(Standard_False);
}

/// The text an exact writer prints for x (as Interface_FloatWriter::Convert does).
inline std::string printed_real(double x) {
  char text[64] = {};
  Interface_FloatWriter::Convert(x, text, Standard_False, exact_range_low, exact_range_high,
                                 extreme_real_format, exact_real_format);
  return text;
}

/// True when the printed text reads back as x (and fits OCCT's buffer).
inline bool exactly_printable(double x) {
  const std::string text = printed_real(x);
  return text.size() <= 23 && std::strtod(text.c_str(), nullptr) == x;
}

}  // namespace castel::occt::detail
