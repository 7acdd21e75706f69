// castel analyze [FILE...] [--preset occt|class-a] [--tol-pos X] [--tol-units U] [--tol-angle DEG]
// [--tol-curv REL] [--format text|json] [--fail-on LEVEL] [--worst N] [--comb N]: the
// continuity at every wire joint, interior knot and seam (document_continuity.hpp), worst first.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/canonical_conversion.hpp"
#include "castel/curvature_comb.hpp"
#include "castel/error.hpp"
#include "castel/length_units.hpp"
#include "commands.hpp"
#include "document_continuity.hpp"
#include "html_report.hpp"
#include "input.hpp"

namespace castel::cli {

namespace {

struct AnalyzeOptions {
  std::vector<std::string> files;
  std::string preset = "occt";
  std::optional<double> tol_pos, tol_angle_deg, tol_curv, tol_deriv;
  std::string tol_units = "mm";
  std::string format = "text";
  std::string fail_on;  // "", G0..G3
  std::optional<std::size_t> worst;
  int comb = 0;  // teeth per knot span; 0: no comb data
  std::string html;  // --html OUT: also the HTML report (html_report.hpp)
  InputOptions input;
};

// The presets (README's "Continuity analysis" gives the reasoning). occt:
// LocalAnalysis_CurveContinuity's defaults, 0.001 mm, 0.001 rad, 1%, derivatives to 1e-3.
// class-a: 0.001 mm, 0.01 degree, 0.5%, derivatives to 1e-4.
ContinuityTolerances tolerances(const AnalyzeOptions& o) {
  ContinuityTolerances t;
  if (o.preset == "class-a") {
    t.angle_deg = 0.01;
    t.curvature = 0.005;
    t.derivative = 1e-4;
  }
  if (o.tol_pos) t.position = *o.tol_pos;
  if (o.tol_angle_deg) t.angle_deg = *o.tol_angle_deg;
  if (o.tol_curv) t.curvature = *o.tol_curv;
  if (o.tol_deriv) t.derivative = *o.tol_deriv;
  return t;
}

std::string level(int g, char kind) { return g < 0 ? std::string("none") : fmt::format("{}{}", kind, g); }

// JSON has no infinity: a curvature not measured (below G1) or infinite is null.
nlohmann::json number_or_null(bool measured, double x) {
  return measured && std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

std::vector<std::string> names_of(const DocumentContinuity& a, const std::vector<std::size_t>& curves) {
  std::vector<std::string> names;
  for (std::size_t i : curves) names.push_back(a.names[i]);
  return names;
}

nlohmann::json as_json(const DocumentContinuity& a, const Place& p) {
  const JointContinuity& j = p.joint;
  nlohmann::json out = {{"kind", p.kind},
                        {"curves", names_of(a, p.curves)},
                        {"t", p.t},
                        {"point", p.point},
                        {"gap", j.gap},
                        {"angle_deg", j.angle_deg},
                        {"speed_ratio", j.speed_ratio ? nlohmann::json(*j.speed_ratio) : nlohmann::json(nullptr)},
                        {"curvature", {number_or_null(j.curvature_measured, j.curvature_in),
                                       number_or_null(j.curvature_measured, j.curvature_out)}},
                        {"curvature_rel", number_or_null(j.curvature_measured, j.curvature_rel)},
                        {"curvature_vector_rel", number_or_null(j.curvature_measured, j.curvature_vector_rel)},
                        {"curvature_angle_deg", number_or_null(j.curvature_measured, j.curvature_angle_deg)},
                        {"curvature_rate_rel", number_or_null(j.curvature_measured, j.curvature_rate_rel)},
                        {"C", j.C},
                        {"G", j.G},
                        {"reason", j.reason}};
  if (p.kind == "joint") out["wire"] = a.wires[p.wire].name;
  if (p.kind == "knot") out["multiplicity"] = p.multiplicity;
  return out;
}

std::string place_name(const DocumentContinuity& a, const Place& p, bool with_wire = true) {
  if (p.kind == "joint")
    return fmt::format("joint {} -> {}{}", a.names[p.curves[0]], a.names[p.curves[1]],
                       with_wire ? " (wire " + a.wires[p.wire].name + ")" : std::string());
  if (p.kind == "knot") return fmt::format("knot {} t={:.6g} (m={})", a.names[p.curves[0]], p.t[0], p.multiplicity);
  return fmt::format("seam {}", a.names[p.curves[0]]);
}

// The measured columns first, so that they line up whatever the names; the place and the
// reason last. K rel is |K_out - K_in| / max |K|, the G2 criterion on the curvature vectors.
const char* const table_header = "  G    C    gap        angle deg  speed    k in       k out      K rel     place: reason\n";

std::string text_line(const DocumentContinuity& a, const Place& p) {
  const JointContinuity& j = p.joint;
  const auto k = [&](double x) { return j.curvature_measured ? fmt::format("{:.4g}", x) : std::string("-"); };
  return fmt::format("  {:<4} {:<4} {:<10.3g} {:<10.4g} {:<8} {:<10} {:<10} {:<9} {}{}{}\n", level(j.G, 'G'),
                     level(j.C, 'C'), j.gap, j.angle_deg, j.speed_ratio ? fmt::format("{:.4g}", *j.speed_ratio) : "-",
                     k(j.curvature_in), k(j.curvature_out), k(j.curvature_vector_rel), place_name(a, p),
                     j.reason.empty() ? "" : ": ", j.reason);
}

struct Counts {
  int by_level[5] = {0, 0, 0, 0, 0};  // none (a gap), G0..G3
  int joints = 0, knots = 0, seams = 0;
  void add(const Place& p) {
    ++by_level[p.joint.G + 1];
    (p.kind == "joint" ? joints : p.kind == "knot" ? knots : seams) += 1;
  }
  std::string levels() const {
    return fmt::format("G3 {}, G2 {}, G1 {}, G0 {}, gaps {}", by_level[4], by_level[3], by_level[2], by_level[1],
                       by_level[0]);
  }
  nlohmann::json as_json() const {
    return {{"joints", joints}, {"knots", knots}, {"seams", seams}, {"G3", by_level[4]}, {"G2", by_level[3]},
            {"G1", by_level[2]}, {"G0", by_level[1]}, {"gaps", by_level[0]}};
  }
};

Counts counts(const DocumentContinuity& a, const std::vector<std::size_t>& places) {
  Counts c;
  for (std::size_t i : places) c.add(a.places[i]);
  return c;
}

// A wire's worst place (the first of its places under `worse`), if it has any.
std::optional<std::size_t> worst_place(const DocumentContinuity& a, const WireContinuity& w) {
  if (w.places.empty()) return std::nullopt;
  return *std::min_element(w.places.begin(), w.places.end(),
                           [&](std::size_t x, std::size_t y) { return worse(a.places[x], a.places[y]); });
}

std::string plural(std::size_t n, const char* what) { return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"); }

std::string wire_line(const DocumentContinuity& a, const WireContinuity& w) {
  const auto worst = worst_place(a, w);
  const Counts c = counts(a, w.places);
  return fmt::format("  {:<4} wire {}: {}, {}; {}, {}, {}: {}{}\n",
                     worst ? level(a.places[*worst].joint.G, 'G') : std::string("-"), w.name,
                     w.closed ? "closed" : "open", plural(w.curves.size(), "curve"),
                     plural(static_cast<std::size_t>(c.joints), "joint"), plural(static_cast<std::size_t>(c.knots), "knot"),
                     plural(static_cast<std::size_t>(c.seams), "seam"), c.levels(),
                     worst ? "; worst " + place_name(a, a.places[*worst], false) : std::string());
}

// The comb of every curve at one scale: its 95th-percentile tooth a tenth of the document's
// size (the diagonal of its poles' box), so that teeth compare across curves and joints.
template <int D>
nlohmann::json combs_json(const DocumentOf<D>& doc, int teeth_per_span) {
  std::vector<CurvatureComb<D>> combs;
  std::vector<Vec<D>> poles;
  for (const auto& c : doc.curves) {
    const BSpline<D> b = as_bspline(c.curve).curve;
    combs.push_back(curvature_comb(b, teeth_per_span));
    poles.insert(poles.end(), b.poles().begin(), b.poles().end());
  }
  const double size = poles.empty() ? 0.0 : bounding_box(poles).diagonal();
  const double scale = size > 0 ? comb_scale(combs, 0.1 * size) : 0.0;
  nlohmann::json out = {{"scale", scale}, {"curves", nlohmann::json::array()}};
  for (const auto& comb : combs) {
    nlohmann::json teeth = nlohmann::json::array();
    for (std::size_t i = 0; i < comb.teeth.size(); ++i) {
      const auto& tooth = comb.teeth[i];
      teeth.push_back({{"t", tooth.t},
                       {"side", tooth.side == Side::left ? "left" : "right"},
                       {"point", coordinates(tooth.point)},
                       {"curvature", number_or_null(true, tooth.curvature)},
                       {"tip", coordinates(comb.tip(i, scale))}});
    }
    out["curves"].push_back(std::move(teeth));
  }
  return out;
}

std::string tolerance_line(const ContinuityTolerances& t, const AnalyzeOptions& o, const std::string& units) {
  const std::string given =
      o.tol_units == "file" || o.tol_units == units
          ? std::string()
          : fmt::format(" ({:.3g} {})", tolerances(o).position, o.tol_units);
  return fmt::format("  tolerances: position {:.3g} {}{}, angle {:.3g} deg, curvature {:.3g}%, derivatives {:.3g}\n",
                     t.position, units, given, t.angle_deg, 100 * t.curvature, t.derivative);
}

}  // namespace

Action add_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "Continuity (C0..C3, G0..G3, with measured values) at every wire joint, interior knot and seam");
  sub->add_option("FILE", o->files, "curve documents (.json), STEP, IGES or BREP files (default: the bundled sample)");
  sub->add_option("--preset", o->preset,
                  "tolerances: occt (LocalAnalysis's defaults: 0.001 mm, 0.0573 deg, 1%) or class-a (0.001 mm, "
                  "0.01 deg, 0.5%)")
      ->check(CLI::IsMember({"occt", "class-a"}));
  sub->add_option("--tol-pos", o->tol_pos, "gap tolerance, in --tol-units (default 0.001)")->check(CLI::PositiveNumber);
  std::vector<std::string> unit_names{"file"};
  for (const auto& u : length_units) unit_names.emplace_back(u.name);
  sub->add_option("--tol-units", o->tol_units,
                  "the unit of the gap tolerance: a length unit (default mm), converted to each file's own unit, "
                  "or 'file' to take it in each file's unit")
      ->check(CLI::IsMember(unit_names));
  sub->add_option("--tol-angle", o->tol_angle_deg, "angle tolerance in degrees (occt: 0.0573, i.e. 0.001 rad)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--tol-curv", o->tol_curv, "relative curvature tolerance (occt: 0.01)")->check(CLI::PositiveNumber);
  sub->add_option("--tol-deriv", o->tol_deriv,
                  "relative tolerance on the derivatives D1..D3 for C1..C3 (occt: 0.001, class-a: 0.0001)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--format", o->format, "text (default) or json")->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--fail-on", o->fail_on, "exit 1 when any place is below this level: G0, G1, G2 or G3")
      ->check(CLI::IsMember({"G0", "G1", "G2", "G3"}));
  sub->add_option("--worst", o->worst, "text: list only the N worst places and wires of each file (0: the summaries only)");
  sub->add_option("--comb", o->comb,
                  "json: add each curve's curvature comb, N+1 teeth per knot span, at one scale per file")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--html", o->html,
                  "also write a self-contained HTML page: every curve with its curvature comb, the places coloured "
                  "by the G they reach, the table worst first");
  sub->add_flag("--raw", o->input.raw, "read STEP and IGES without OCCT's shape healing");
  sub->footer(
      "Examples:\n"
      "  castel analyze part.stp --preset class-a --fail-on G2\n"
      "  castel analyze hull.igs --tol-pos 0.01 --worst 20\n"
      "  castel analyze profile.json --format json --comb 16 > profile.analysis.json");
  return [o]() {
    if (o->comb > 0 && o->format != "json") throw Error("--comb: the comb data is JSON; add --format json");
    std::vector<std::string> files = o->files;
    if (files.empty()) files.push_back(CASTEL_SAMPLE_DIR "/carbody.json");
    const int required = o->fail_on.empty() ? -1 : o->fail_on[1] - '0';
    bool failed = false;
    std::string text;
    nlohmann::json out_files = nlohmann::json::array();
    std::vector<AnalysedFile> report;
    for (const auto& f : files) {
      const Document doc = read_input(f, o->input);
      const std::string units = std::visit([](const auto& d) { return d.units; }, doc);
      ContinuityTolerances tol = tolerances(*o);
      tol.position = position_in_document_units(tol.position, o->tol_units, units, f);
      const DocumentContinuity a = std::visit([&](const auto& d) { return document_continuity(d, tol); }, doc);
      for (const auto& p : a.places) failed = failed || p.joint.G < required;
      if (!o->html.empty()) report.push_back({f, doc, tol, a});
      std::vector<std::size_t> order(a.places.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t x, std::size_t y) { return worse(a.places[x], a.places[y]); });
      std::vector<std::size_t> wires(a.wires.size());
      for (std::size_t i = 0; i < wires.size(); ++i) wires[i] = i;
      // By their worst places; a wire without any (one open curve without knots) last.
      std::stable_sort(wires.begin(), wires.end(), [&](std::size_t x, std::size_t y) {
        const auto px = worst_place(a, a.wires[x]), py = worst_place(a, a.wires[y]);
        return px && (!py || worse(a.places[*px], a.places[*py]));
      });
      const Counts all = counts(a, order);
      if (o->format == "json") {
        // DESIGN.md: joints, worst first; every curve in the file's order with its knots and seam.
        nlohmann::json joints = nlohmann::json::array(), curves = nlohmann::json::array(),
                       wire_list = nlohmann::json::array();
        for (std::size_t i : order)
          if (a.places[i].kind == "joint") joints.push_back(as_json(a, a.places[i]));
        for (std::size_t c = 0; c < a.names.size(); ++c)
          curves.push_back({{"name", a.names[c]}, {"index", c}, {"knots", nlohmann::json::array()}});
        for (const auto& p : a.places) {
          if (p.kind == "knot") curves[p.curves[0]]["knots"].push_back(as_json(a, p));
          if (p.kind == "seam") curves[p.curves[0]]["seam"] = as_json(a, p);
        }
        for (std::size_t w : wires) {
          const WireContinuity& wire = a.wires[w];
          const auto worst = worst_place(a, wire);
          wire_list.push_back({{"name", wire.name},
                               {"curves", names_of(a, wire.curves)},
                               {"closed", wire.closed},
                               {"G", worst ? nlohmann::json(a.places[*worst].joint.G) : nlohmann::json(nullptr)},
                               {"C", worst ? nlohmann::json(a.places[*worst].joint.C) : nlohmann::json(nullptr)},
                               {"counts", counts(a, wire.places).as_json()}});
        }
        nlohmann::json file = {{"file", f},
                               {"units", units},
                               {"tolerances",
                                {{"position", tol.position},
                                 {"angle_deg", tol.angle_deg},
                                 {"curvature", tol.curvature},
                                 {"derivative", tol.derivative}}},
                               {"counts", all.as_json()},
                               {"joints", std::move(joints)},
                               {"wires", std::move(wire_list)},
                               {"curves", std::move(curves)}};
        if (o->comb > 0) {
          nlohmann::json combs = std::visit([&](const auto& d) { return combs_json(d, o->comb); }, doc);
          file["comb_scale"] = combs["scale"];
          for (std::size_t c = 0; c < a.names.size(); ++c) file["curves"][c]["comb"] = std::move(combs["curves"][c]);
        }
        out_files.push_back(std::move(file));
      } else {
        const std::size_t shown = std::min(order.size(), o->worst.value_or(order.size()));
        text += fmt::format("{}: {} ({}, {}, {}): {}\n", f, plural(order.size(), "place"),
                            plural(static_cast<std::size_t>(all.joints), "joint"),
                            plural(static_cast<std::size_t>(all.knots), "knot"),
                            plural(static_cast<std::size_t>(all.seams), "seam"), all.levels());
        text += tolerance_line(tol, *o, units);
        if (shown > 0) text += table_header;
        for (std::size_t i = 0; i < shown; ++i) text += text_line(a, a.places[order[i]]);
        if (shown > 0 && shown < order.size()) text += fmt::format("  ... and {} better places\n", order.size() - shown);
        const std::size_t shown_wires = std::min(wires.size(), o->worst.value_or(wires.size()));
        if (shown_wires > 0) text += fmt::format("  {}, worst first:\n", plural(wires.size(), "wire"));
        for (std::size_t i = 0; i < shown_wires; ++i) text += wire_line(a, a.wires[wires[i]]);
        if (shown_wires > 0 && shown_wires < wires.size())
          text += fmt::format("  ... and {} better wires\n", wires.size() - shown_wires);
      }
    }
    if (!o->html.empty()) write_output(o->html, html_report(report, {.title = "castel analyze", .preset = o->preset}));
    if (o->format == "json")
      write_output("", nlohmann::json{{"files", std::move(out_files)}}.dump(2) + "\n");
    else
      write_output("", text);
    return failed ? 1 : 0;
  };
}

}  // namespace castel::cli
