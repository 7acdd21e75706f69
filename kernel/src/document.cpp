#include "castel/document.hpp"

#include <charconv>
#include <iterator>
#include <string>

#include "castel/beta_spline.hpp"
#include "castel/cardinal.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/hermite.hpp"
#include "castel/kochanek_bartels.hpp"
#include "castel/polyline.hpp"

namespace castel {

namespace {

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

// Interpolation parameters: the given ones, or those the parametrization picks; then the
// points are checked first, so that a missing or NaN point is named as such.
template <int D>
std::vector<double> params_of(const std::vector<Vec<D>>& points, const std::vector<double>& given,
                              Parametrization p) {
  if (given.empty()) check_points(points, 2, "points");
  return interpolation_parameters(points, given, p);
}

}  // namespace

template <int D>
CanonicalCurve<D> build_curve(const CurveSource<D>& source) {
  return std::visit(
      overloaded{
          [](const BezierSource<D>& s) -> CanonicalCurve<D> { return Bezier<D>(s.poles, s.weights); },
          [](const BSplineSource<D>& s) -> CanonicalCurve<D> {
            return BSpline<D>(s.degree, s.knots, s.poles, s.weights, s.periodic);
          },
          [](const HermiteSource<D>& s) -> CanonicalCurve<D> {
            return hermite_spline(s.points, s.tangents, params_of(s.points, s.params, s.parametrization));
          },
          [](const LagrangeSource<D>& s) -> CanonicalCurve<D> {
            return Lagrange<D>(params_of(s.points, s.params, s.parametrization), s.points);
          },
          [](const PolylineSource<D>& s) -> CanonicalCurve<D> {
            return polyline(s.points, params_of(s.points, s.params, s.parametrization));
          },
          [](const CardinalSource<D>& s) -> CanonicalCurve<D> {
            return cardinal_spline(s.points, CardinalOptions<D>{s.tension, s.alpha, s.closed});
          },
          [](const KochanekBartelsSource<D>& s) -> CanonicalCurve<D> {
            return kochanek_bartels(
                s.points, KochanekBartelsOptions<D>{s.tension, s.continuity, s.bias, s.closed});
          },
          [](const NaturalCubicSource<D>& s) -> CanonicalCurve<D> {
            NaturalCubicOptions<D> options;
            options.end = s.end;
            options.start_tangent = s.start_tangent;
            options.end_tangent = s.end_tangent;
            if (!s.params.empty()) return natural_cubic_spline(s.points, s.params, options);
            return natural_cubic_spline(s.points, s.parametrization, options);
          },
          [](const BetaSplineSource<D>& s) -> CanonicalCurve<D> {
            return beta_spline(s.poles, s.beta1, s.beta2, s.closed);
          },
      },
      source);
}

template <int D>
const char* kind_name(const CurveSource<D>& source) {
  static constexpr const char* names[] = {"bezier",   "bspline",          "hermite",
                                          "lagrange", "polyline",         "cardinal",
                                          "kochanek_bartels", "natural_cubic", "beta_spline"};
  static_assert(std::size(names) == std::variant_size_v<CurveSource<D>>);
  return names[source.index()];
}

template <int D>
std::size_t DocumentOf<D>::select(const std::string& selector) const {
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (!curves[i].name.empty() && curves[i].name == selector) return i;
  std::size_t index = 0;
  const auto* end = selector.data() + selector.size();
  const auto r = std::from_chars(selector.data(), end, index);
  if (!selector.empty() && r.ec == std::errc() && r.ptr == end) {
    if (index < curves.size()) return index;
    throw Error("curve " + selector + " does not exist: the document has " +
                std::to_string(curves.size()) + " curves (0-based indices)");
  }
  throw Error("no curve is named '" + selector + "'");
}

template <int D>
std::vector<std::vector<std::size_t>> DocumentOf<D>::resolve_wires() const {
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t w = 0; w < wires.size(); ++w) {
    std::vector<std::size_t> chain;
    for (std::size_t j = 0; j < wires[w].curves.size(); ++j) {
      const std::string where = "wires[" + std::to_string(w) + "].curves[" + std::to_string(j) + "]";
      const auto& ref = wires[w].curves[j];
      if (const auto* index = std::get_if<std::size_t>(&ref)) {
        if (*index >= curves.size())
          throw Error(where + " = " + std::to_string(*index) + " is not a curve index (the document has " +
                      std::to_string(curves.size()) + " curves)");
        chain.push_back(*index);
      } else {
        const auto& name = std::get<std::string>(ref);
        std::size_t found = curves.size();
        for (std::size_t i = 0; i < curves.size() && found == curves.size(); ++i)
          if (curves[i].name == name) found = i;  // the first, as select() picks
        if (found == curves.size()) throw Error(where + " = '" + name + "' names no curve");
        chain.push_back(found);
      }
    }
    if (!wires[w].reversed.empty() && wires[w].reversed.size() != chain.size())
      throw Error("wires[" + std::to_string(w) + "].reversed has " + std::to_string(wires[w].reversed.size()) +
                  " flags for " + std::to_string(chain.size()) + " curves (one per curve, or none)");
    out.push_back(std::move(chain));
  }
  return out;
}

template <int D>
Domain domain_of(const CanonicalCurve<D>& curve) {
  return std::visit([](const auto& c) { return c.domain(); }, curve);
}

template <int D>
std::vector<Vec<D>> derivatives_of(const CanonicalCurve<D>& curve, double t, int k,
                                   Extrapolation policy) {
  return std::visit([&](const auto& c) { return c.derivatives(t, k, policy); }, curve);
}

template CanonicalCurve<2> build_curve(const CurveSource<2>&);
template CanonicalCurve<3> build_curve(const CurveSource<3>&);
template const char* kind_name(const CurveSource<2>&);
template const char* kind_name(const CurveSource<3>&);
template struct DocumentOf<2>;
template struct DocumentOf<3>;
template Domain domain_of(const CanonicalCurve<2>&);
template Domain domain_of(const CanonicalCurve<3>&);
template std::vector<Vec<2>> derivatives_of(const CanonicalCurve<2>&, double, int, Extrapolation);
template std::vector<Vec<3>> derivatives_of(const CanonicalCurve<3>&, double, int, Extrapolation);

}  // namespace castel
