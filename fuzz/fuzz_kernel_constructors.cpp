// Fuzz target: the kernel's public constructors fed raw degrees, knots, poles and weights
// (byte_reader.hpp decodes them), in 2D and 3D. Refusing with castel::Error is fine; a curve
// that is accepted must evaluate, with derivatives, to values that are never NaN across its
// domain (curve_checks.hpp). Anything else escaping is a finding. Sizes are bounded here
// (degree <= 30, at most 200 poles) so that one input runs in well under 10 ms.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "castel/beta_spline.hpp"
#include "castel/bezier.hpp"
#include "castel/bezier_spline.hpp"
#include "castel/bspline.hpp"
#include "castel/bspline_families.hpp"
#include "castel/cardinal.hpp"
#include "castel/error.hpp"
#include "castel/hermite.hpp"
#include "castel/kochanek_bartels.hpp"
#include "castel/lagrange.hpp"
#include "castel/natural_cubic.hpp"
#include "castel/parametrization.hpp"
#include "castel/polyline.hpp"
#include "byte_reader.hpp"
#include "curve_checks.hpp"
#include "finding.hpp"

namespace {

using castel::fuzz::ByteReader;
using castel::fuzz::check_curve;

constexpr std::size_t max_poles = 200;
constexpr int max_degree = 30;

castel::Parametrization parametrization(ByteReader& in) {
  return static_cast<castel::Parametrization>(in.byte() % 3);
}

// Weights: none (mostly), one per pole, or a wrong count.
std::vector<double> weights(ByteReader& in, std::size_t poles) {
  const std::uint8_t k = in.byte();
  if (k % 3 == 0) return {};
  std::size_t n = poles;
  if (k % 16 == 1 && n > 0) --n;
  if (k % 16 == 2) ++n;
  std::vector<double> w;
  for (std::size_t i = 0; i < n; ++i) w.push_back(in.positive());
  return w;
}

// Params: none (the constructor's default), or one per point, mostly increasing.
std::vector<double> params(ByteReader& in, std::size_t points) {
  if (in.flag()) return {};
  const std::size_t n = in.byte() % 8 == 0 ? in.count(0, max_poles) : points;
  return in.increasing(n);
}

template <int D>
void fuzz_bspline(ByteReader& in) {
  const int degree = in.integer(-1, max_degree);
  const std::size_t poles = in.count(0, max_poles);
  std::size_t knots = poles + static_cast<std::size_t>(std::max(degree, 0)) + 1;
  if (in.byte() % 8 == 0) knots = in.count(0, max_poles + max_degree + 1);
  auto k = in.increasing(knots);
  auto p = in.points<D>(poles);
  auto w = weights(in, poles);
  const bool periodic = in.byte() % 4 == 0;
  check_curve(castel::BSpline<D>(degree, std::move(k), std::move(p), std::move(w), periodic), "BSpline");
}

template <int D>
void fuzz_bezier(ByteReader& in) {
  auto p = in.points<D>(in.count(0, max_degree + 2));
  auto w = weights(in, p.size());
  check_curve(castel::Bezier<D>(std::move(p), std::move(w)), "Bezier");
}

template <int D>
void fuzz_hermite(ByteReader& in) {
  const std::size_t n = in.count(0, max_poles / 3);
  auto points = in.points<D>(n);
  auto tangents = in.points<D>(in.byte() % 8 == 0 ? in.count(0, max_poles / 3) : n);
  switch (in.byte() % 3) {
    case 0: check_curve(castel::hermite_spline(points, tangents, params(in, n)), "hermite_spline"); break;
    case 1: check_curve(castel::hermite_spline(points, tangents, parametrization(in)), "hermite_spline"); break;
    default: {
      const auto p0 = in.point<D>(), p1 = in.point<D>(), d0 = in.point<D>(), d1 = in.point<D>();
      check_curve(castel::hermite_segment(p0, p1, d0, d1), "hermite_segment");
    }
  }
}

template <int D>
void fuzz_lagrange(ByteReader& in) {
  const std::size_t n = in.count(0, max_degree + 2);
  auto nodes = in.byte() % 2 == 0 ? in.increasing(n) : in.reals(n);
  auto values = in.points<D>(in.byte() % 8 == 0 ? in.count(0, max_degree + 2) : n);
  check_curve(castel::Lagrange<D>(std::move(nodes), std::move(values)), "Lagrange");
}

template <int D>
void fuzz_natural_cubic(ByteReader& in) {
  const std::size_t n = in.count(0, max_poles);
  auto points = in.points<D>(n);
  castel::NaturalCubicOptions<D> options;
  options.end = static_cast<castel::EndCondition>(in.byte() % 4);
  if (options.end == castel::EndCondition::periodic && n > 0 && in.byte() % 4 != 0) points.back() = points.front();
  if (in.flag()) options.start_tangent = in.point<D>();
  if (in.flag()) options.end_tangent = in.point<D>();
  if (in.flag())
    check_curve(castel::natural_cubic_spline(points, parametrization(in), options), "natural_cubic_spline");
  else
    check_curve(castel::natural_cubic_spline(points, in.increasing(in.byte() % 8 == 0 ? in.count(0, max_poles) : n),
                                             options),
                "natural_cubic_spline");
}

template <int D>
void fuzz_cardinal(ByteReader& in) {
  auto points = in.points<D>(in.count(0, max_poles / 3));
  castel::CardinalOptions<D> options;
  options.tension = in.real();
  options.alpha = in.real();
  options.closed = in.flag();
  if (in.flag())
    check_curve(castel::cardinal_spline(points, options), "cardinal_spline");
  else
    check_curve(castel::catmull_rom(points, options.alpha, options.closed), "catmull_rom");
}

template <int D>
void fuzz_kochanek_bartels(ByteReader& in) {
  const std::size_t n = in.count(0, max_poles / 3);
  auto points = in.points<D>(n);
  castel::KochanekBartelsOptions<D> options;
  for (auto* v : {&options.tension, &options.continuity, &options.bias}) {
    const std::uint8_t k = in.byte() % 4;
    *v = in.reals(k == 0 ? 0 : k == 1 ? 1 : k == 2 ? n : in.count(0, max_poles / 3));
  }
  options.closed = in.flag();
  check_curve(castel::kochanek_bartels(points, options), "kochanek_bartels");
}

template <int D>
void fuzz_beta_spline(ByteReader& in) {
  auto poles = in.points<D>(in.count(0, max_poles / 3));
  const double beta1 = in.real(), beta2 = in.real();
  check_curve(castel::beta_spline(poles, beta1, beta2, in.flag()), "beta_spline");
}

template <int D>
void fuzz_uniform_families(ByteReader& in) {
  const int degree = in.integer(-1, max_degree);
  auto poles = in.points<D>(in.count(0, max_poles));
  switch (in.byte() % 3) {
    case 0: check_curve(castel::uniform_bspline(degree, std::move(poles)), "uniform_bspline"); break;
    case 1: {
      auto w = weights(in, poles.size());
      check_curve(castel::periodic_bspline(degree, std::move(poles), std::move(w)), "periodic_bspline");
      break;
    }
    default: {
      auto w = weights(in, poles.size());
      check_curve(castel::open_uniform_bspline(degree, std::move(poles), std::move(w)), "open_uniform_bspline");
    }
  }
}

template <int D>
void fuzz_bezier_chains(ByteReader& in) {
  if (in.flag()) {
    const std::size_t segments = in.count(0, max_poles / 3);
    auto poles = in.points<D>(in.byte() % 8 == 0 ? in.count(0, max_poles) : 3 * segments + 1);
    const bool closed = in.flag();
    if (closed && !poles.empty() && in.byte() % 4 != 0) poles.back() = poles.front();
    const auto breaks = in.increasing(in.byte() % 8 == 0 ? in.count(0, max_poles) : segments + 1);
    check_curve(castel::cubic_bezier_chain(std::move(poles), breaks, closed), "cubic_bezier_chain");
  } else {
    const std::size_t n = in.count(0, max_poles / 3);
    auto points = in.points<D>(n);
    const auto continuity = static_cast<castel::JointContinuity>(in.byte() % 3);
    check_curve(castel::bezier_spline(points, continuity, params(in, n)), "bezier_spline");
  }
}

template <int D>
void fuzz_polyline(ByteReader& in) {
  const std::size_t n = in.count(0, max_poles);
  auto points = in.points<D>(n);
  if (in.flag())
    check_curve(castel::polyline(points, parametrization(in)), "polyline");
  else
    check_curve(castel::polyline(points, in.increasing(in.byte() % 8 == 0 ? in.count(0, max_poles) : n)),
                "polyline");
}

template <int D>
void fuzz_one(std::uint8_t which, ByteReader& in) {
  switch ((which & 0x7f) % 11) {
    case 0: fuzz_bspline<D>(in); break;
    case 1: fuzz_bezier<D>(in); break;
    case 2: fuzz_hermite<D>(in); break;
    case 3: fuzz_lagrange<D>(in); break;
    case 4: fuzz_natural_cubic<D>(in); break;
    case 5: fuzz_cardinal<D>(in); break;
    case 6: fuzz_kochanek_bartels<D>(in); break;
    case 7: fuzz_beta_spline<D>(in); break;
    case 8: fuzz_uniform_families<D>(in); break;
    case 9: fuzz_bezier_chains<D>(in); break;
    default: fuzz_polyline<D>(in); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  castel::fuzz::current_input = {data, size};
  ByteReader in(data, size);
  const std::uint8_t which = in.byte();
  castel::fuzz::only_castel_errors("a constructor or an accepted curve", [&] {
    if (which & 0x80)
      fuzz_one<3>(which, in);
    else
      fuzz_one<2>(which, in);
  });
  return 0;
}
