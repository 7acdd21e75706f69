// What evaluation does with a parameter outside the curve's domain: DESIGN.md asks for an
// explicit policy, never a silent answer.
#pragma once

#include <string>

namespace castel {

enum class Extrapolation {
  error,   ///< throw castel::Error naming the parameter and the domain
  clamp,   ///< evaluate at the nearest end of the domain
  extend,  ///< continue the end polynomial (rational function) beyond the domain
};

/// Applies `policy` to `t` for the domain [a, b]: returns the parameter to evaluate at.
/// `what` names the parameter in the error message (`t`, `--at[3]`).
double apply_extrapolation(double t, double a, double b, Extrapolation policy,
                           const char* what = "t");

Extrapolation parse_extrapolation(const std::string& name);
const char* to_string(Extrapolation policy);

}  // namespace castel
