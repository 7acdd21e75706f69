// The curve document of DESIGN.md as C++ values: each curve keeps the recipe its author
// wrote (its source: Bézier poles, Hermite points and tangents, ...) and the canonical
// curve built from it. Reading and writing JSON is castel::json's job; this header needs
// only the standard library.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/lagrange.hpp"
#include "castel/natural_cubic.hpp"
#include "castel/parametrization.hpp"

namespace castel {

template <int D>
struct BezierSource {
  std::vector<Vec<D>> poles;
  std::vector<double> weights;  // empty: polynomial
};

template <int D>
struct BSplineSource {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Vec<D>> poles;
  std::vector<double> weights;
  bool periodic = false;
};

/// Interpolating families: `params` when given, else `parametrization` picks them.
template <int D>
struct HermiteSource {
  std::vector<Vec<D>> points, tangents;
  std::vector<double> params;
  Parametrization parametrization = Parametrization::uniform;
};

template <int D>
struct LagrangeSource {
  std::vector<Vec<D>> points;
  std::vector<double> params;
  Parametrization parametrization = Parametrization::chord;
};

template <int D>
struct PolylineSource {
  std::vector<Vec<D>> points;
  std::vector<double> params;
  Parametrization parametrization = Parametrization::chord;
};

/// Cardinal spline and Catmull-Rom: tension, knot spacing |P_i+1 - P_i|^alpha.
template <int D>
struct CardinalSource {
  std::vector<Vec<D>> points;
  double tension = 0.0;
  double alpha = 0.0;
  bool closed = false;
};

/// Kochanek-Bartels: each of tension, continuity, bias is empty (0), one value for every
/// key, or one value per point.
template <int D>
struct KochanekBartelsSource {
  std::vector<Vec<D>> points;
  std::vector<double> tension, continuity, bias;
  bool closed = false;
};

template <int D>
struct NaturalCubicSource {
  std::vector<Vec<D>> points;
  std::vector<double> params;
  Parametrization parametrization = Parametrization::chord;
  EndCondition end = EndCondition::natural;
  std::optional<Vec<D>> start_tangent, end_tangent;  // end == clamped only
};

/// Barsky's uniform cubic Beta-spline: beta1 (bias) > 0, beta2 (tension) >= 0.
template <int D>
struct BetaSplineSource {
  std::vector<Vec<D>> poles;
  double beta1 = 1.0;
  double beta2 = 0.0;
  bool closed = false;
};

template <int D>
using CurveSource =
    std::variant<BezierSource<D>, BSplineSource<D>, HermiteSource<D>, LagrangeSource<D>,
                 PolylineSource<D>, CardinalSource<D>, KochanekBartelsSource<D>,
                 NaturalCubicSource<D>, BetaSplineSource<D>>;

/// What evaluation runs on: the canonical forms, and the barycentric Lagrange interpolant,
/// which keeps its own evaluator for stability (DESIGN.md, "One canonical form").
template <int D>
using CanonicalCurve = std::variant<Bezier<D>, BSpline<D>, Lagrange<D>>;

/// Builds the canonical curve of a source; throws castel::Error naming the field at fault.
template <int D>
CanonicalCurve<D> build_curve(const CurveSource<D>& source);

/// "bezier", "bspline", "hermite", "lagrange", "polyline", "cardinal", "kochanek_bartels",
/// "natural_cubic", "beta_spline": the JSON kinds of DESIGN.md.
template <int D>
const char* kind_name(const CurveSource<D>& source);

template <int D>
struct DocumentCurve {
  std::string name;  // may be empty
  CurveSource<D> source;
  CanonicalCurve<D> curve;

  DocumentCurve(std::string curve_name, CurveSource<D> curve_source)
      : name(std::move(curve_name)), source(std::move(curve_source)), curve(build_curve(source)) {}
};

/// A wire names its curves by name or by 0-based index, in order. `reversed` is empty (every
/// curve runs forward) or has one flag per curve: true where the wire runs that curve from
/// its end to its start, as a STEP or BREP wire may use an edge.
struct Wire {
  std::string name;
  std::vector<std::variant<std::string, std::size_t>> curves;
  std::vector<bool> reversed;
  /// true: the last curve's end joins the first one's start, a joint to analyse (a face's
  /// loop); false: open; none: not said (analyze takes it as closed when the ends meet).
  std::optional<bool> closed;
};

template <int D>
struct DocumentOf {
  std::string units = "mm";
  std::vector<DocumentCurve<D>> curves;
  std::vector<Wire> wires;

  /// The curve a command-line selector names: a name first, else a 0-based index.
  /// Throws castel::Error when it names none.
  std::size_t select(const std::string& selector) const;
  /// Resolves every wire's references; throws naming `wires[i].curves[j]` when one fails, or
  /// `wires[i].reversed` when it is neither empty nor one flag per curve.
  std::vector<std::vector<std::size_t>> resolve_wires() const;
};

using Document = std::variant<DocumentOf<2>, DocumentOf<3>>;

/// The domain of any canonical curve.
template <int D>
Domain domain_of(const CanonicalCurve<D>& curve);

/// d[0..k] at t for any canonical curve.
template <int D>
std::vector<Vec<D>> derivatives_of(const CanonicalCurve<D>& curve, double t, int k,
                                   Extrapolation policy);

}  // namespace castel
