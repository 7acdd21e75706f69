#include "castel/extrapolation.hpp"


#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/validation.hpp"

namespace castel {

double apply_extrapolation(double t, double a, double b, Extrapolation policy, const char* what) {
  check_finite(t, what);
  if (t >= a && t <= b) return t;
  switch (policy) {
    case Extrapolation::clamp: return t < a ? a : b;
    case Extrapolation::extend: return t;
    case Extrapolation::error: break;
  }
  throw Error(std::string(what) + " = " + fmt_number(t) + " is outside the domain [" +
              fmt_number(a) + ", " + fmt_number(b) + "] (extrapolation policy: error)");
}

Extrapolation parse_extrapolation(const std::string& name) {
  if (name == "error") return Extrapolation::error;
  if (name == "clamp") return Extrapolation::clamp;
  if (name == "extend") return Extrapolation::extend;
  throw Error("extrapolation policy '" + name + "' is not one of error, clamp, extend");
}

const char* to_string(Extrapolation policy) {
  switch (policy) {
    case Extrapolation::error: return "error";
    case Extrapolation::clamp: return "clamp";
    case Extrapolation::extend: return "extend";
  }
  return "error";
}

}  // namespace castel
