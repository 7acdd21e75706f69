// castel_verify curve: the checks of `castel verify` that apply to one DRAW curve. The curve
// goes to castel (from_occt_curve) and is evaluated at 9 parameters a knot span, both sides
// of every knot, by the kernel and by OCCT (OcctEvaluator); with the CGAL adapter both are
// measured against exact arithmetic (castel::cgal) with `castel verify`'s limits, without it
// the kernel is compared with OCCT only and the exact checks are said to be unavailable.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/curve_conversion.hpp"
#include "castel/occt/occt_evaluation.hpp"
#include "commands.hpp"
#include "draw_arguments.hpp"
#if CASTEL_DRAW_WITH_CGAL
#include "castel/cgal/exact_bspline.hpp"
#endif

namespace castel::draw {

namespace {

constexpr const char* usage = "castel_verify curve";
constexpr int orders = 3;  // D0, D1, D2

struct Check {
  std::string what;
  std::size_t n = 0;
  double max_abs = 0, max_rel = 0;
  std::optional<double> limit;  // none: for information
  bool ok = true;
};

// Samples of one span [a, b]: both ends from inside the span, and 7 points between (as castel verify).
std::vector<std::pair<double, Side>> span_samples(double a, double b) {
  std::vector<std::pair<double, Side>> s{{a, Side::right}};
  for (int i = 1; i < 8; ++i) s.push_back({a + (b - a) * i / 8.0, Side::right});
  s.push_back({b, Side::left});
  return s;
}

// from_occt(to_occt(c)) holds c's degree, poles, weights and the knots of its domain bit for
// bit; a periodic curve's knots outside its period come back as k +- period (OCCT keeps one
// period), within 4 ulps of the largest knot (castel verify's rule).
bool same_after_round_trip(const BSpline<3>& c, const BSpline<3>& back) {
  if (back.degree() != c.degree() || back.is_periodic() != c.is_periodic() || !(back.poles() == c.poles()) ||
      back.weights() != c.weights() || back.knots().size() != c.knots().size())
    return false;
  const auto& u = c.knots();
  const double largest = std::max(std::fabs(u.front()), std::fabs(u.back()));
  const double allowed = 4 * (std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest);
  const Domain d = c.domain();
  for (std::size_t i = 0; i < u.size(); ++i) {
    const bool inside = u[i] >= d.first && u[i] <= d.last;
    if (inside ? back.knots()[i] != u[i] : !(std::fabs(back.knots()[i] - u[i]) <= allowed)) return false;
  }
  return true;
}

struct Measured {
  std::size_t samples = 0;
  double kernel_occt[orders][2] = {};  // the kernel against OCCT: abs, rel
  double kernel_exact[orders][2] = {}, occt_exact[orders][2] = {};
};

// castel verify's measures: D_k relative to the curve's size scaled by h^k (p-k)!/p! (h the
// span's length: the k-th derivative as a length); D0 against the size or a quarter of the
// largest coordinate, when larger.
Measured measure(const BSpline<3>& c, const occt::OcctEvaluator<3>& peer) {
  Measured m;
  const auto box = bounding_box(c);
  double size = 0, largest = 0;
  for (int j = 0; j < 3; ++j) size = std::max(size, box.max[j] - box.min[j]);
  size = std::max(size, 1e-300);
  for (const auto& P : c.poles()) largest = std::max(largest, max_abs(P));
  const double point_size = std::max(size, largest / 4);
  std::vector<double> breaks{c.domain().first};
  for (const auto& [u, mult] : c.interior_knots()) breaks.push_back(u);
  breaks.push_back(c.domain().last);
  const auto update = [](double (&e)[2], double abs, double rel) {
    e[0] = std::max(e[0], abs);
    e[1] = std::max(e[1], rel);
  };
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double h = breaks[s + 1] - breaks[s];
    for (const auto& [t, side] : span_samples(breaks[s], breaks[s + 1])) {
      const auto kernel = c.derivatives(t, orders - 1, Extrapolation::error, side);
      const auto other = peer.derivatives(t, orders - 1, side);
#if CASTEL_DRAW_WITH_CGAL
      const auto exact = cgal::exact_derivatives(c, t, orders - 1, side);
#endif
      double scale = 1;
      for (int k = 0; k < orders; ++k) {
        if (k > 0) scale *= h / std::max(1, c.degree() - k + 1);
        const auto K = static_cast<std::size_t>(k);
        const double magnitude = (k == 0 ? point_size : size) / scale;
        const double d = norm(kernel[K] - other[K]);
        update(m.kernel_occt[k], d, d / magnitude);
#if CASTEL_DRAW_WITH_CGAL
        const double e = norm(kernel[K] - exact[K]), f = norm(other[K] - exact[K]);
        update(m.kernel_exact[k], e, e / magnitude);
        update(m.occt_exact[k], f, f / magnitude);
#endif
      }
      ++m.samples;
    }
  }
  return m;
}

std::vector<Check> checks_of(const BSpline<3>& c, const Measured& m, bool round_trip) {
  std::vector<Check> checks;
#if CASTEL_DRAW_WITH_CGAL
  // castel verify's limits: 1e-14 of the size for D0 up to degree 7, 1e-12 otherwise.
  const double d0_limit = c.degree() <= 7 ? 1e-14 : 1e-12;
  for (int k = 0; k < orders; ++k) {
    const double limit = k == 0 ? d0_limit : 1e-12;
    checks.push_back({fmt::format("kernel D{} vs exact", k), m.samples, m.kernel_exact[k][0], m.kernel_exact[k][1],
                      limit, m.kernel_exact[k][1] <= limit});
  }
  for (int k = 0; k < orders; ++k)
    checks.push_back({fmt::format("OCCT D{} vs exact", k), m.samples, m.occt_exact[k][0], m.occt_exact[k][1],
                      std::nullopt, true});
  constexpr double tie = 4 * std::numeric_limits<double>::epsilon();
  for (int k = 0; k < orders; ++k) {
    const double excess = m.kernel_exact[k][1] - m.occt_exact[k][1];
    checks.push_back({fmt::format("kernel D{} no further from exact than OCCT", k), 1,
                      std::max(0.0, m.kernel_exact[k][0] - m.occt_exact[k][0]), std::max(0.0, excess), tie,
                      excess <= tie});
  }
#else
  (void)c;
#endif
  for (int k = 0; k < orders; ++k)
    checks.push_back({fmt::format("kernel D{} vs OCCT", k), m.samples, m.kernel_occt[k][0], m.kernel_occt[k][1],
                      std::nullopt, true});
  checks.push_back({"OCCT round trip bit for bit", 1, round_trip ? 0.0 : 1.0, round_trip ? 0.0 : 1.0, 0.0, round_trip});
  return checks;
}

int verify(Draw_Interpretor& di, Standard_Integer argc, const char** argv) {
  return run_command(di, "castel_verify", usage, [&] {
    if (argc != 2) throw UsageError("give one curve");
    const Handle(Geom_Curve) curve = curve_variable(argv[1]);
    if (curve.IsNull()) throw UsageError(std::string("'") + argv[1] + "' is not a 3D curve of DRAW");
    const occt::CurveConversion conversion = occt::from_occt_curve(curve);
    const BSpline<3>& c = conversion.curve;
    std::string text = fmt::format("castel_verify {}: {} as a {}B-spline of degree {}, {} poles, {} spans{}\n", argv[1],
                                   conversion.source, c.is_periodic() ? "periodic " : "", c.degree(), c.pole_count(), c.interior_knots().size() + 1,
                                   conversion.exact ? "" : fmt::format(" (approximated within {:.3g})", conversion.error));
    std::optional<occt::OcctEvaluator<3>> peer;
    try {
      peer.emplace(c);
    } catch (const Error& e) {
      text += fmt::format("  OCCT cannot hold it ({}): nothing to compare\n", e.what());
      print(di, text);
      return 0;
    }
    const bool round_trip = same_after_round_trip(c, occt::from_occt(occt::to_occt(c)));
    const std::vector<Check> checks = checks_of(c, measure(c, *peer), round_trip);
    text += fmt::format("  {:<48} {:>6} {:>11} {:>11} {:>9}\n", "check", "n", "max abs", "max rel", "limit");
    bool ok = true;
    for (const auto& k : checks) {
      ok = ok && k.ok;
      text += fmt::format("  {:<48} {:>6} {:>11.3g} {:>11.3g} {:>9}  {}\n", k.what, k.n, k.max_abs, k.max_rel,
                          k.limit ? fmt::format("{:.0e}", *k.limit) : "-", k.limit ? (k.ok ? "ok" : "FAILED") : "info");
    }
    if (!CASTEL_DRAW_WITH_CGAL)
      text += "  exact checks (kernel and OCCT vs exact arithmetic): not available, this build has no CGAL adapter "
              "(configure with -DCASTEL_WITH_CGAL=ON)\n";
    text += "  inflections and curvature extrema vs exact: not applicable (planar curves only)\n";
    text += ok ? "all checks passed\n" : "some checks FAILED\n";
    print(di, text);
    return 0;
  });
}

}  // namespace

void add_verify(Draw_Interpretor& di) {
  di.Add("castel_verify",
         "castel_verify curve\n"
         "\t\tthe checks of `castel verify` on one curve: castel's kernel and OCCT evaluate D0..D2 at\n"
         "\t\t9 parameters a knot span, both sides of every knot; with CGAL both are measured against\n"
         "\t\texact arithmetic (the kernel within 1e-14 of the size for D0, 1e-12 otherwise, and no\n"
         "\t\tfurther from exact than OCCT), else the kernel against OCCT; the curve must come back\n"
         "\t\tfrom OCCT bit for bit. Prints a table and 'all checks passed' or 'some checks FAILED'.",
         __FILE__, verify, command_group);
}

}  // namespace castel::draw
