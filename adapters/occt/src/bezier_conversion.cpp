#include "castel/occt/bezier_conversion.hpp"

#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "castel/error.hpp"
#include "castel/limits.hpp"
#include "occt_guard.hpp"

namespace castel::occt {
namespace {

using detail::castel_weights;
using detail::guarded;

// Every castel Bézier fits in OCCT's (limits.hpp): nothing to check at run time.
static_assert(max_degree <= max_bezier_degree);

template <int D>
TColStd_Array1OfReal occt_weights(const Bezier<D>& curve) {
  const auto& w = curve.weights();
  TColStd_Array1OfReal out(1, static_cast<Standard_Integer>(w.size()));
  for (std::size_t i = 0; i < w.size(); ++i) out(static_cast<Standard_Integer>(i) + 1) = w[i];
  return out;
}

// Geom_BezierCurve for D = 3, Geom2d_BezierCurve for D = 2.
template <int D>
auto occt_curve(const Bezier<D>& curve) {
  using Curve = std::conditional_t<D == 3, Geom_BezierCurve, Geom2d_BezierCurve>;
  return guarded(D == 3 ? "to_occt(Bezier<3>)" : "to_occt(Bezier<2>)", [&]() -> Handle(Curve) {
    const auto poles = detail::occt_poles(curve.poles(), curve.poles().size());
    if (!curve.is_rational()) return new Curve(poles);
    return new Curve(poles, occt_weights(curve));
  });
}

template <int D, class Handle_>
Bezier<D> castel_curve(const Handle_& curve, const char* what) {
  auto [poles, weights] = guarded(what, [&] {
    return std::pair(detail::castel_poles<D>(curve->Poles()),
                     castel_weights(curve->IsRational() ? curve->Weights() : nullptr));
  });
  return Bezier<D>(std::move(poles), std::move(weights));
}

}  // namespace

Handle(Geom_BezierCurve) to_occt(const Bezier<3>& curve) { return occt_curve(curve); }

Handle(Geom2d_BezierCurve) to_occt(const Bezier<2>& curve) { return occt_curve(curve); }

Bezier<3> from_occt(const Handle(Geom_BezierCurve)& curve) {
  if (curve.IsNull()) throw Error("from_occt: null Geom_BezierCurve handle");
  return castel_curve<3>(curve, "from_occt(Geom_BezierCurve)");
}

Bezier<2> from_occt(const Handle(Geom2d_BezierCurve)& curve) {
  if (curve.IsNull()) throw Error("from_occt: null Geom2d_BezierCurve handle");
  return castel_curve<2>(curve, "from_occt(Geom2d_BezierCurve)");
}

}  // namespace castel::occt
