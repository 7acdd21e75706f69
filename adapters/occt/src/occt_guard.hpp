// Shared by the adapter's translation units: OCCT exceptions become castel::Error, and
// poles and weights move between castel's vectors and OCCT's 1-based arrays.
#pragma once

#include <OSD.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

#include <type_traits>

#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "castel/error.hpp"
#include "castel/vec.hpp"

namespace castel::occt::detail {

// Once per process, OCCT's signal handlers (OSD::SetSignal): a segmentation fault inside
// OCCT's readers (seen on malformed IGES) then becomes an exception that OCCT's own
// OCC_CATCH_SIGNALS blocks catch and report, instead of killing the process. Floating-point
// traps stay off. The handlers are process-wide: a program using castel::occt gets them.
inline void convert_signals() {
  static std::once_flag once;
  std::call_once(once, [] { OSD::SetSignal(Standard_False); });
}

// Runs f, turning any OCCT exception into a castel::Error that carries OCCT's message.
template <class F>
auto guarded(const char* what, F&& f) -> decltype(f()) {
  try {
    return std::forward<F>(f)();
  } catch (const Standard_Failure& e) {
    const char* msg = e.GetMessageString();
    throw Error(std::string(what) + ": OCCT " + e.DynamicType()->Name() + ": " +
                (msg != nullptr && *msg != '\0' ? msg : "(no message)"));
  }
}

// OCCT reports no weights (nullptr) for a non-rational curve.
inline std::vector<double> castel_weights(const TColStd_Array1OfReal* w) {
  std::vector<double> out;
  if (w == nullptr) return out;
  out.reserve(static_cast<std::size_t>(w->Length()));
  for (Standard_Integer i = w->Lower(); i <= w->Upper(); ++i) out.push_back((*w)(i));
  return out;
}

// The first `count` poles as OCCT's array: TColgp_Array1OfPnt in 3D, ...Pnt2d in 2D.
template <int D>
auto occt_poles(const std::vector<Vec<D>>& poles, std::size_t count) {
  std::conditional_t<D == 3, TColgp_Array1OfPnt, TColgp_Array1OfPnt2d> out(
      1, static_cast<Standard_Integer>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const auto& p = poles[i];
    if constexpr (D == 3)
      out(static_cast<Standard_Integer>(i) + 1) = gp_Pnt(p[0], p[1], p[2]);
    else
      out(static_cast<Standard_Integer>(i) + 1) = gp_Pnt2d(p[0], p[1]);
  }
  return out;
}

// OCCT's pole array as castel's points.
template <int D, class Array>
std::vector<Vec<D>> castel_poles(const Array& poles) {
  std::vector<Vec<D>> out;
  out.reserve(static_cast<std::size_t>(poles.Length()));
  for (Standard_Integer i = poles.Lower(); i <= poles.Upper(); ++i) {
    Vec<D> v;
    for (int j = 0; j < D; ++j) v[j] = poles(i).Coord(j + 1);
    out.push_back(v);
  }
  return out;
}

}  // namespace castel::occt::detail
