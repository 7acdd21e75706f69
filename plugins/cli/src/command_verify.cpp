// castel verify [FILE...] [--random N] [--seed S] [--format text|json]: the kernel and OCCT
// against exact arithmetic (castel::cgal), curve by curve, and who is closer to the truth.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/cgal/exact_bezier.hpp"
#include "castel/cgal/exact_bspline.hpp"
#include "castel/cgal/exact_features.hpp"
#include "castel/curve_features.hpp"
#include "castel/document.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/occt_evaluation.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "input_options.hpp"

namespace castel::cli {

namespace {

constexpr int orders = 3;  // D0, D1, D2

struct VerifyOptions {
  std::vector<std::string> files;
  int random = 0;
  unsigned seed = 1;
  std::string format = "text";
  double perturb = 0.0;  // testing only: the kernel's D0 moved by this fraction of the size
  InputOptions input;
};

// The worst error of one kind over the samples of one curve: absolute, relative to the
// curve's size (D_k scaled by h^k (p-k)!/p!, h the span length: the k-th derivative as a
// length), and in ulps of the value's magnitude.
struct Error3 {
  double abs = 0, rel = 0, ulps = 0;
  void update(double a, double r, double u) {
    abs = std::max(abs, a);
    rel = std::max(rel, r);
    ulps = std::max(ulps, u);
  }
};

struct CurveResult {
  std::string name;
  int degree = 0;
  std::size_t samples = 0;
  Error3 kernel[orders], occt[orders];
  bool occt_compared = false;
  bool round_trip = true;  // from_occt(to_occt(c)) bit for bit
  // Planar polynomial Bézier curves (a B-spline with one span over [0, 1] is one): the exact
  // reference against CGAL's own algorithm, Arr_Bezier_curve_traits_2, at every sample.
  std::size_t arrangement_samples = 0, arrangement_differ = 0;
  // Planar curves: the kernel's inflections and curvature extrema against CGAL's exact roots
  // (Algebraic_kernel_d_1): the distance relative to the domain's length, in ulps of the
  // larger of the root and the length, and against the finders' default tolerance.
  struct Features {
    bool compared = false, same_count = true;
    std::size_t roots = 0;
    double abs = 0, rel = 0, ulps = 0, of_tolerance = 0;
  } inflections, curvature_extrema;
};

double ulp_of(double x) {
  x = std::fabs(x);
  return std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
}

// The kernel's roots against the exact ones: the same number, then the largest distance,
// also against the finders' default tolerance.
CurveResult::Features compare_roots(const std::vector<double>& kernel, const std::vector<double>& exact,
                                    const Domain& domain) {
  CurveResult::Features f;
  f.compared = true;
  f.roots = exact.size();
  f.same_count = kernel.size() == exact.size();
  if (!f.same_count) return f;
  const double length = domain.length();
  const double tolerance = default_feature_tolerance(domain);
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double d = std::fabs(kernel[i] - exact[i]);
    f.abs = std::max(f.abs, d);
    f.ulps = std::max(f.ulps, d / ulp_of(std::max(std::fabs(exact[i]), length)));
    f.of_tolerance = std::max(f.of_tolerance, d / tolerance);
  }
  f.rel = f.abs / length;
  return f;
}

// The curve as a Bézier curve on [0, 1] with the same poles, when it is one.
template <int D>
std::optional<Bezier<D>> as_bezier(const Bezier<D>& c) {
  return c;
}
template <int D>
std::optional<Bezier<D>> as_bezier(const BSpline<D>& c) {
  const auto& u = c.knots();
  const auto p = static_cast<std::size_t>(c.degree());
  if (c.pole_count() != c.degree() + 1 || c.is_periodic() || u.front() != 0.0 || u[p] != 0.0 ||
      u[p + 1] != 1.0 || u.back() != 1.0)
    return std::nullopt;
  return Bezier<D>(c.poles(), c.weights());
}

// |a - exact| in ulps of the larger of the exact value's largest coordinate and `magnitude`
// (the size of such a value on this curve: an ulp of 0 would make any error infinite).
template <int D>
double ulps_between(const Vec<D>& a, const Vec<D>& exact, double magnitude) {
  const double largest = std::max(magnitude, max_abs(exact));
  return norm(a - exact) / ulp_of(largest);
}

// from_occt(to_occt(c)) holds c's degree, poles, weights and the knots of its domain bit for
// bit; a periodic curve's knots outside its period come back as k +- period (OCCT keeps one
// period), within 4 ulps of the largest knot.
template <int D>
bool same_after_round_trip(const BSpline<D>& c, const BSpline<D>& back) {
  // Equal weights come back as none in 2D (Geom2d_BSplineCurve drops them): the same curve.
  const auto& w = c.weights();
  const bool equal_weights = std::adjacent_find(w.begin(), w.end(), std::not_equal_to<>()) == w.end();
  const bool same_weights = back.weights() == w || (back.weights().empty() && equal_weights);
  if (back.degree() != c.degree() || back.is_periodic() != c.is_periodic() || !(back.poles() == c.poles()) ||
      !same_weights || back.knots().size() != c.knots().size())
    return false;
  const auto& u = c.knots();
  const double largest = std::max(std::fabs(u.front()), std::fabs(u.back()));
  const double allowed = 4 * ulp_of(largest);
  const Domain d = c.domain();
  for (std::size_t i = 0; i < u.size(); ++i) {
    const bool inside = u[i] >= d.first && u[i] <= d.last;
    if (inside ? back.knots()[i] != u[i] : !(std::fabs(back.knots()[i] - u[i]) <= allowed)) return false;
  }
  return true;
}

// Samples of one span [a, b]: both ends from inside the span, and 7 points between.
std::vector<std::pair<double, Side>> span_samples(double a, double b) {
  std::vector<std::pair<double, Side>> s{{a, Side::right}};
  for (int i = 1; i < 8; ++i) s.push_back({a + (b - a) * i / 8.0, Side::right});
  s.push_back({b, Side::left});
  return s;
}

template <int D, class Curve>
CurveResult check_curve(const std::string& name, const Curve& c, const VerifyOptions& o) {
  CurveResult r;
  r.name = name;
  r.degree = c.degree();
  const auto box = bounding_box(c);
  double size = 0;
  for (int j = 0; j < D; ++j) size = std::max(size, box.max[j] - box.min[j]);
  size = std::max(size, 1e-300);
  // A point is resolved at best to half an ulp of its coordinates: D0 is measured against the
  // size, or a quarter of the largest coordinate when that is larger (1e-14 of it is then
  // about 11 ulps); derivatives do not depend on where the curve lies.
  double largest = 0;
  for (const auto& P : c.poles()) largest = std::max(largest, max_abs(P));
  const double point_size = std::max(size, largest / 4);
  std::optional<occt::OcctEvaluator<D>> peer;
  try {
    peer.emplace(c);
    r.occt_compared = true;
  } catch (const Error&) {
    // degree above 25, an interior break: OCCT cannot hold the curve
  }
  std::vector<std::pair<double, double>> spans;  // [a, b] of each knot span
  if constexpr (std::is_same_v<Curve, BSpline<D>>) {
    std::vector<double> breaks{c.domain().first};
    for (const auto& [u, m] : c.interior_knots()) breaks.push_back(u);
    breaks.push_back(c.domain().last);
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) spans.push_back({breaks[i], breaks[i + 1]});
    if (r.occt_compared) {
      r.round_trip = same_after_round_trip(c, occt::from_occt(occt::to_occt(c)));
    }
  } else {
    spans.push_back({0.0, 1.0});
  }
  std::optional<Bezier<2>> planar;
  if constexpr (D == 2) {
    if (!c.is_rational()) planar = as_bezier(c);
    r.inflections = compare_roots(inflections(c), cgal::exact_inflections(c), c.domain());
    r.curvature_extrema = compare_roots(curvature_extrema(c), cgal::exact_curvature_extrema(c), c.domain());
  }
  for (const auto& [a, b] : spans) {
    const double h = b - a;
    for (const auto& [t, side] : span_samples(a, b)) {
      std::vector<Vec<D>> exact, kernel;
      if constexpr (std::is_same_v<Curve, BSpline<D>>) {
        exact = cgal::exact_derivatives(c, t, orders - 1, side);
        kernel = c.derivatives(t, orders - 1, Extrapolation::error, side);
      } else {
        exact = cgal::exact_derivatives(c, t, orders - 1);
        kernel = c.derivatives(t, orders - 1);
      }
      if (o.perturb != 0) kernel[0][0] += o.perturb * size;
      std::vector<Vec<D>> other;
      if (peer) other = peer->derivatives(t, orders - 1, side);
      double scale = 1;
      for (int k = 0; k < orders; ++k) {
        if (k > 0) scale *= h / std::max(1, c.degree() - k + 1);
        const auto K = static_cast<std::size_t>(k);
        const double magnitude = (k == 0 ? point_size : size) / scale, e = norm(kernel[K] - exact[K]);
        r.kernel[k].update(e, e / magnitude, ulps_between<D>(kernel[K], exact[K], magnitude));
        if (peer) {
          const double f = norm(other[K] - exact[K]);
          r.occt[k].update(f, f / magnitude, ulps_between<D>(other[K], exact[K], magnitude));
        }
      }
      if (planar) {
        ++r.arrangement_samples;
        if (!(cgal::cgal_arrangement_point(*planar, t) == cgal::exact_point(*planar, t))) ++r.arrangement_differ;
      }
      ++r.samples;
    }
  }
  return r;
}

template <int D>
void check_document(const DocumentOf<D>& doc, const std::string& file, const VerifyOptions& o,
                    std::vector<CurveResult>& out, std::size_t& skipped) {
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const std::string name = file + ":" + (doc.curves[i].name.empty() ? std::to_string(i) : doc.curves[i].name);
    std::visit(
        [&](const auto& c) {
          using C = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<C, Lagrange<D>>)
            ++skipped;  // the barycentric form has no exact reference here
          else
            out.push_back(check_curve<D>(name, c, o));
        },
        doc.curves[i].curve);
  }
}

// N random B-splines: degree 1..25, rational or not, 2D or 3D, interior knots of every
// multiplicity up to the degree, poles in a box of size 10^[-2, 3] up to twice its size away.
template <int D>
BSpline<D> random_curve(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-2.0, 3.0), log_w(std::log(0.25), std::log(4.0));
  const int p = 1 + static_cast<int>(rng() % 25);
  std::vector<double> knots(static_cast<std::size_t>(p) + 1, 0.0);
  const int spans = 1 + static_cast<int>(rng() % 4);
  for (int j = 1; j < spans; ++j) {
    const auto m = 1 + rng() % static_cast<unsigned>(p);
    knots.insert(knots.end(), m, static_cast<double>(j) / spans + 0.01 * unit(rng));
  }
  knots.insert(knots.end(), static_cast<std::size_t>(p) + 1, 1.0);
  const std::size_t n = knots.size() - static_cast<std::size_t>(p) - 1;
  const double size = std::pow(10.0, exponent(rng));
  Vec<D> centre;
  for (int j = 0; j < D; ++j) centre[j] = 2 * size * unit(rng);
  std::vector<Vec<D>> poles(n);
  for (auto& P : poles)
    for (int j = 0; j < D; ++j) P[j] = centre[j] + size * unit(rng);
  std::vector<double> weights;
  if (rng() % 2 == 1)
    for (std::size_t i = 0; i < n; ++i) weights.push_back(std::exp(log_w(rng)));
  return BSpline<D>(p, knots, poles, weights);
}

struct Check {
  std::string what;
  std::size_t n = 0;
  double max_abs = 0, max_rel = 0, max_ulps = 0;
  std::optional<double> limit;  // none: for information
  bool ok = true;
  std::string worst;  // where, for a check that compares curve by curve
};

std::vector<Check> summarize(const std::vector<CurveResult>& results) {
  std::vector<Check> checks;
  // The kernel against exact arithmetic: 1e-14 of the size for D0 up to degree 7, 1e-12
  // for the rest (the bound the real files are held to).
  const auto kernel_check = [&](const std::string& what, int k, bool low_degree, double limit) {
    Check c{what, 0, 0, 0, 0, limit, true, {}};
    for (const auto& r : results) {
      if ((r.degree <= 7) != low_degree && k == 0) continue;
      c.n += r.samples;
      c.max_abs = std::max(c.max_abs, r.kernel[k].abs);
      c.max_rel = std::max(c.max_rel, r.kernel[k].rel);
      c.max_ulps = std::max(c.max_ulps, r.kernel[k].ulps);
    }
    c.ok = c.max_rel <= limit;
    checks.push_back(c);
  };
  kernel_check("kernel D0 vs exact, degree <= 7", 0, true, 1e-14);
  kernel_check("kernel D0 vs exact, degree > 7", 0, false, 1e-12);
  kernel_check("kernel D1 vs exact", 1, true, 1e-12);
  kernel_check("kernel D2 vs exact", 2, true, 1e-12);
  for (int k = 0; k < orders; ++k) {
    Check c{fmt::format("OCCT D{} vs exact", k), 0, 0, 0, 0, std::nullopt, true, {}};
    for (const auto& r : results)
      if (r.occt_compared) {
        c.n += r.samples;
        c.max_abs = std::max(c.max_abs, r.occt[k].abs);
        c.max_rel = std::max(c.max_rel, r.occt[k].rel);
        c.max_ulps = std::max(c.max_ulps, r.occt[k].ulps);
      }
    checks.push_back(c);
  }
  // Curve by curve, the kernel no further from exact than OCCT, relative to the curve's
  // size; ties within 4 eps of it allowed. max_rel is the largest excess over OCCT's error.
  constexpr double tie = 4 * std::numeric_limits<double>::epsilon();
  for (int k = 0; k < orders; ++k) {
    Check c{fmt::format("kernel D{} no further from exact than OCCT (curves)", k), 0, 0, 0, 0, tie, true, {}};
    for (const auto& r : results)
      if (r.occt_compared) {
        ++c.n;
        const double excess = r.kernel[k].rel - r.occt[k].rel;
        if (excess > c.max_rel)
          c.worst = fmt::format("{} (degree {}): kernel {:.3g}, OCCT {:.3g} of the size", r.name, r.degree,
                                r.kernel[k].rel, r.occt[k].rel);
        c.max_rel = std::max(c.max_rel, excess);
        c.max_abs = std::max(c.max_abs, r.kernel[k].abs - r.occt[k].abs);
        c.max_ulps = std::max(c.max_ulps, r.kernel[k].ulps - r.occt[k].ulps);
      }
    c.ok = c.max_rel <= tie;
    checks.push_back(c);
  }
  Check trip{"OCCT round trip bit for bit (curves)", 0, 0, 0, 0, 0.0, true, {}};  // max_abs counts the failures
  for (const auto& r : results)
    if (r.occt_compared) {
      ++trip.n;
      if (!r.round_trip) {
        trip.max_abs += 1, trip.ok = false;
        if (trip.worst.empty()) trip.worst = r.name;
      }
    }
  checks.push_back(trip);
  Check arrangement{"exact = CGAL Arr_Bezier_curve_traits_2 (planar points)", 0, 0, 0, 0, 0.0,
                    true, {}};  // max_abs counts the points that differ
  for (const auto& r : results) {
    arrangement.n += r.arrangement_samples;
    arrangement.max_abs += static_cast<double>(r.arrangement_differ);
    if (r.arrangement_differ > 0 && arrangement.worst.empty()) arrangement.worst = r.name;
  }
  arrangement.ok = arrangement.max_abs == 0;
  checks.push_back(arrangement);
  // Within the finders' tolerance (1e-14 of the domain's length, or 2 ulps of its far end);
  // n counts roots, max rel is relative to the length.
  const auto feature_check = [&](const std::string& what, CurveResult::Features CurveResult::*member) {
    Check c{what, 0, 0, 0, 0, 1e-14, true, {}};
    double worst = 0;
    for (const auto& r : results) {
      const auto& f = r.*member;
      if (!f.compared) continue;
      c.n += f.roots;
      if (!f.same_count) {
        if (c.ok) c.worst = fmt::format("{} (degree {}): not as many roots as exact", r.name, r.degree);
        c.ok = false;
      } else if (c.ok && f.of_tolerance > worst) {
        c.worst = fmt::format("{} (degree {}): {:.3g} of the domain, {:.3g} of the tolerance", r.name, r.degree,
                              f.rel, f.of_tolerance);
      }
      worst = std::max(worst, f.of_tolerance);
      c.max_abs = std::max(c.max_abs, f.abs);
      c.max_rel = std::max(c.max_rel, f.rel);
      c.max_ulps = std::max(c.max_ulps, f.ulps);
    }
    c.ok = c.ok && worst <= 1;
    checks.push_back(c);
  };
  feature_check("kernel inflections vs exact (planar, roots)", &CurveResult::inflections);
  feature_check("kernel curvature extrema vs exact (planar, roots)", &CurveResult::curvature_extrema);
  return checks;
}

std::string as_text(const std::vector<Check>& checks, std::size_t curves, std::size_t skipped, bool ok) {
  std::string out = fmt::format("castel verify: {} curves{}\n", curves,
                                skipped > 0 ? fmt::format(" ({} Lagrange curves skipped)", skipped) : "");
  out += fmt::format("  {:<56} {:>8} {:>11} {:>11} {:>9} {:>9}  {}\n", "check", "n", "max abs", "max rel", "max ulps",
                     "limit", "");
  for (const auto& c : checks)
    out += fmt::format("  {:<56} {:>8} {:>11.3g} {:>11.3g} {:>9.3g} {:>9}  {}\n", c.what, c.n, c.max_abs, c.max_rel,
                       c.max_ulps, c.limit ? fmt::format("{:.0e}", *c.limit) : "-",
                       c.limit ? (c.ok ? "ok" : "FAILED") : "info");
  for (const auto& c : checks)
    if (!c.ok && !c.worst.empty()) out += fmt::format("  {}: worst {}\n", c.what, c.worst);
  out += ok ? "all checks passed\n" : "some checks FAILED\n";
  return out;
}

std::string as_json(const std::vector<Check>& checks, std::size_t curves, bool ok) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : checks) {
    nlohmann::json j = {{"what", c.what}, {"n", c.n}, {"max_abs", c.max_abs}, {"max_rel", c.max_rel},
                        {"max_ulps", c.max_ulps}, {"ok", c.ok}};
    j["limit"] = c.limit ? nlohmann::json(*c.limit) : nlohmann::json(nullptr);
    if (!c.worst.empty()) j["worst"] = c.worst;
    list.push_back(std::move(j));
  }
  return nlohmann::json{{"ok", ok}, {"curves", curves}, {"checks", std::move(list)}}.dump(2) + "\n";
}

}  // namespace

Action add_verify(CLI::App& app) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "verify", "Check the kernel and OCCT against exact arithmetic (CGAL) on the files' curves or random ones");
  sub->footer(
      "Examples:\n"
      "  castel verify --random 100 --seed 1\n"
      "  castel verify part.stp --format json");
  sub->add_option("FILE", o->files, "curve documents (.json), STEP, IGES or BREP files");
  sub->add_option("--random", o->random, "N random B-splines (degree 1..25, rational or not, 2D and 3D)")
      ->check(CLI::Range(0, 1000000));
  sub->add_option("--seed", o->seed, "seed of the random curves (default 1)");
  sub->add_option("--format", o->format, "text (default) or json")->check(CLI::IsMember({"text", "json"}));
  add_input_options(*sub, o->input);
  sub->add_option("--perturb", o->perturb, "testing: move the kernel's points by this fraction of the size")
      ->group("");  // hidden: it exists so that a test can show verify failing
  return [o]() {
    if (o->files.empty() && o->random == 0) throw Error("verify needs FILE... or --random N; e.g. castel verify --random 100 --seed 1");
    std::vector<CurveResult> results;
    std::size_t skipped = 0;
    for (const auto& f : o->files) {
      const Document doc = read_input(f, o->input);
      std::visit([&](const auto& d) { check_document(d, f, *o, results, skipped); }, doc);
    }
    std::mt19937 rng(o->seed);
    for (int i = 0; i < o->random; ++i) {
      const std::string name = "random:" + std::to_string(i);
      if (rng() % 2 == 0)
        results.push_back(check_curve<2>(name, random_curve<2>(rng), *o));
      else
        results.push_back(check_curve<3>(name, random_curve<3>(rng), *o));
    }
    const auto checks = summarize(results);
    const bool ok = std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.ok; });
    write_output("", o->format == "json" ? as_json(checks, results.size(), ok) : as_text(checks, results.size(), skipped, ok));
    return ok ? 0 : 1;
  };
}

}  // namespace castel::cli
