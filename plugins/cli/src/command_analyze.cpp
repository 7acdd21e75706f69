// castel analyze [FILE...] [--preset occt|class-a] [--tol-pos X] [--tol-angle DEG]
// [--tol-curv REL] [--format text|json] [--fail-on LEVEL]: the continuity at every wire joint,
// interior knot and seam (curve_continuity.hpp), worst first.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "castel/canonical_conversion.hpp"
#include "castel/curve_continuity.hpp"
#include "castel/document.hpp"
#include "castel/error.hpp"
#include "commands.hpp"
#include "input.hpp"

namespace castel::cli {

namespace {

struct AnalyzeOptions {
  std::vector<std::string> files;
  std::string preset = "occt";
  std::optional<double> tol_pos, tol_angle_deg, tol_curv;
  std::string format = "text";
  std::string fail_on;  // "", G0..G3
  InputOptions input;
};

// occt: LocalAnalysis_CurveContinuity's defaults (0.001 model units, 0.001 rad, 1%).
// class-a: automotive class-A surfacing practice, 0.001 mm gaps, 0.01 degree tangents and
// 0.5% curvature, an order tighter than OCCT on angles (a light line shows a 0.05 degree
// break in a reflection) and half its curvature tolerance.
ContinuityTolerances tolerances(const AnalyzeOptions& o) {
  ContinuityTolerances t;
  if (o.preset == "class-a") {
    t.position = 1e-3;
    t.angle_deg = 0.01;
    t.curvature = 0.005;
  }
  if (o.tol_pos) t.position = *o.tol_pos;
  if (o.tol_angle_deg) t.angle_deg = *o.tol_angle_deg;
  if (o.tol_curv) t.curvature = *o.tol_curv;
  return t;
}

// One measured place: a wire joint (two curves), an interior knot or a seam (one).
struct Place {
  std::string kind;  // "joint", "knot", "seam"
  std::string where;  // the wire's name for a joint
  std::vector<std::string> curves;
  std::size_t curve = 0;  // a knot's or seam's curve, its index in the document
  std::vector<double> t;
  std::vector<double> point;
  int multiplicity = 0;
  JointContinuity joint;
};

template <int D>
std::vector<double> as_list(const Vec<D>& p) {
  std::vector<double> v;
  for (int i = 0; i < D; ++i) v.push_back(p[static_cast<std::size_t>(i)]);
  return v;
}

template <int D>
std::vector<Place> analyse_document(const DocumentOf<D>& doc, const ContinuityTolerances& tol) {
  std::vector<BSpline<D>> curves;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    curves.push_back(as_bspline(doc.curves[i].curve).curve);
    names.push_back(doc.curves[i].name.empty() ? std::to_string(i) : doc.curves[i].name);
  }
  std::vector<Place> places;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    for (const auto& k : knot_continuity(curves[i], tol))
      places.push_back({"knot", "", {names[i]}, i, {k.t}, as_list(curves[i].evaluate(k.t)), k.multiplicity, k.joint});
    if (const auto s = seam_continuity(curves[i], tol)) {
      const Domain d = curves[i].domain();
      places.push_back({"seam", "", {names[i]}, i, {d.last, d.first}, as_list(curves[i].evaluate(d.first)), 0, *s});
    }
  }
  const auto wires = doc.resolve_wires();
  for (std::size_t w = 0; w < wires.size(); ++w) {
    const auto& idx = wires[w];
    const auto& rev = doc.wires[w].reversed;
    std::vector<ChainLink<D>> links;
    for (std::size_t i = 0; i < idx.size(); ++i) links.push_back({&curves[idx[i]], !rev.empty() && rev[i]});
    // Closed when the last curve's end meets the first one's start (a single curve's own
    // closure is its seam).
    const auto end_point = [&](const ChainLink<D>& link, bool at_end) {
      return link.curve->evaluate(end_parameter(link, at_end));
    };
    const bool closed =
        idx.size() > 1 && distance(end_point(links.back(), true), end_point(links.front(), false)) <= tol.position;
    const auto joints = chain_continuity(links, closed, tol);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const std::size_t a = j, b = (j + 1) % idx.size();
      const double ta = end_parameter(links[a], true), tb = end_parameter(links[b], false);
      places.push_back({"joint", doc.wires[w].name.empty() ? std::to_string(w) : doc.wires[w].name,
                        {names[idx[a]], names[idx[b]]}, 0, {ta, tb}, as_list(links[b].curve->evaluate(tb)), 0,
                        joints[j]});
    }
  }
  return places;
}

// Worst first: the lowest G, then the largest angle, then the largest curvature difference.
bool worse(const Place& a, const Place& b) {
  if (a.joint.G != b.joint.G) return a.joint.G < b.joint.G;
  if (a.joint.angle_deg != b.joint.angle_deg) return a.joint.angle_deg > b.joint.angle_deg;
  return a.joint.curvature_vector_rel > b.joint.curvature_vector_rel;
}

std::string level(int g, char kind) { return g < 0 ? std::string("none") : fmt::format("{}{}", kind, g); }

// JSON has no infinity: a curvature not measured (below G1) or infinite is null.
nlohmann::json number_or_null(bool measured, double x) {
  return measured && std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json as_json(const Place& p) {
  const JointContinuity& j = p.joint;
  nlohmann::json out = {{"kind", p.kind},
                        {"curves", p.curves},
                        {"t", p.t},
                        {"point", p.point},
                        {"gap", j.gap},
                        {"angle_deg", j.angle_deg},
                        {"speed_ratio", j.speed_ratio ? nlohmann::json(*j.speed_ratio) : nlohmann::json(nullptr)},
                        {"curvature", {number_or_null(j.curvature_measured, j.curvature_in),
                                       number_or_null(j.curvature_measured, j.curvature_out)}},
                        {"curvature_rel", number_or_null(j.curvature_measured, j.curvature_rel)},
                        {"curvature_angle_deg", j.curvature_angle_deg},
                        {"curvature_rate_rel", j.curvature_rate_rel},
                        {"C", j.C},
                        {"G", j.G},
                        {"reason", j.reason}};
  if (!p.where.empty()) out["wire"] = p.where;
  if (p.kind == "knot") out["multiplicity"] = p.multiplicity;
  return out;
}

std::string text_line(const Place& p) {
  const JointContinuity& j = p.joint;
  const std::string what = p.kind == "joint"
                               ? fmt::format("joint {} -> {} (wire {})", p.curves[0], p.curves[1], p.where)
                               : p.kind == "knot" ? fmt::format("knot {} t={:.6g} (m={})", p.curves[0], p.t[0], p.multiplicity)
                                                  : fmt::format("seam {}", p.curves[0]);
  const auto k = [&](double x) { return j.curvature_measured ? fmt::format("{:.3g}", x) : std::string("-"); };
  return fmt::format("  {:<4} {:<3} {:<44} gap {:9.3g}  angle {:9.4g}  speed {:>8}  k {:>9} {:>9}  rel {:>8}  {}\n",
                     level(j.G, 'G'), level(j.C, 'C'), what, j.gap, j.angle_deg,
                     j.speed_ratio ? fmt::format("{:.4g}", *j.speed_ratio) : "-", k(j.curvature_in),
                     k(j.curvature_out), k(j.curvature_rel), j.reason);
}

std::string summary(const std::vector<Place>& places) {
  int by_level[5] = {0, 0, 0, 0, 0};  // none, G0..G3
  for (const auto& p : places) ++by_level[p.joint.G + 1];
  return fmt::format("{} places: G3 {}, G2 {}, G1 {}, G0 {}, gaps {}", places.size(), by_level[4], by_level[3],
                     by_level[2], by_level[1], by_level[0]);
}

}  // namespace

Action add_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "Continuity (C0..C3, G0..G3, with measured values) at every wire joint, interior knot and seam");
  sub->add_option("FILE", o->files, "curve documents (.json), STEP, IGES or BREP files (default: the bundled sample)");
  sub->add_option("--preset", o->preset, "tolerances: occt (LocalAnalysis's defaults) or class-a")
      ->check(CLI::IsMember({"occt", "class-a"}));
  sub->add_option("--tol-pos", o->tol_pos, "gap tolerance in model units (occt: 0.001)")->check(CLI::PositiveNumber);
  sub->add_option("--tol-angle", o->tol_angle_deg, "angle tolerance in degrees (occt: 0.0573, i.e. 0.001 rad)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--tol-curv", o->tol_curv, "relative curvature tolerance (occt: 0.01)")->check(CLI::PositiveNumber);
  sub->add_option("--format", o->format, "text (default) or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--fail-on", o->fail_on, "exit 1 when any place is below this level: G0, G1, G2 or G3")
      ->check(CLI::IsMember({"G0", "G1", "G2", "G3"}));
  sub->add_flag("--raw", o->input.raw, "read STEP and IGES without OCCT's shape healing");
  sub->footer("Example: castel analyze part.stp --preset class-a --fail-on G2");
  return [o]() {
    std::vector<std::string> files = o->files;
    if (files.empty()) files.push_back(CASTEL_SAMPLE_DIR "/lecture.json");
    const ContinuityTolerances tol = tolerances(*o);
    const int required = o->fail_on.empty() ? -1 : o->fail_on[1] - '0';
    bool failed = false;
    std::string text;
    nlohmann::json out_files = nlohmann::json::array();
    for (const auto& f : files) {
      const Document doc = read_input(f, o->input);
      const std::vector<Place> places = std::visit([&](const auto& d) { return analyse_document(d, tol); }, doc);
      for (const auto& p : places) failed = failed || p.joint.G < required;
      std::vector<Place> sorted = places;
      std::stable_sort(sorted.begin(), sorted.end(), worse);
      if (o->format == "json") {
        // DESIGN.md: joints, worst first; per curve (in the file's order) its knots in order
        // and its seam.
        nlohmann::json joints = nlohmann::json::array(), curves = nlohmann::json::array();
        for (const auto& p : sorted)
          if (p.kind == "joint") joints.push_back(as_json(p));
        // Places come curve by curve, each curve's knots in order, then its seam (analyse_document).
        for (const auto& p : places) {
          if (p.kind == "joint") continue;
          if (curves.empty() || curves.back()["index"] != p.curve)
            curves.push_back({{"name", p.curves[0]}, {"index", p.curve}, {"knots", nlohmann::json::array()}});
          if (p.kind == "knot")
            curves.back()["knots"].push_back(as_json(p));
          else
            curves.back()["seam"] = as_json(p);
        }
        out_files.push_back({{"file", f}, {"joints", std::move(joints)}, {"curves", std::move(curves)}});
      } else {
        text += fmt::format("{}: {}\n", f, summary(places));
        for (const auto& p : sorted) text += text_line(p);
      }
    }
    if (o->format == "json")
      write_output("", nlohmann::json{{"files", std::move(out_files)}}.dump(2) + "\n");
    else
      write_output("", text);
    return failed ? 1 : 0;
  };
}

}  // namespace castel::cli
