// castel analyze [FILE|DIR...] [--preset occt|class-a] [--tol-pos X] [--tol-units U]
// [--tol-angle DEG] [--tol-curv REL] [--tol-deriv REL] [--format text|json|jsonl]
// [--fail-on LEVEL] [--worst N] [--comb N] [--html OUT] [--jobs N] [--shard K/N] [--timeout SEC]: the
// continuity at every wire joint, interior knot and seam (document_continuity.hpp), worst
// first; a batch in parallel, each STEP/IGES/BREP file in a child process (batch_run.hpp).
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/canonical_conversion.hpp"
#include "castel/curvature_comb.hpp"
#include "castel/error.hpp"
#include "castel/length_units.hpp"
#include "batch_child.hpp"
#include "batch_files.hpp"
#include "batch_run.hpp"
#include "commands.hpp"
#include "continuity_text.hpp"
#include "document_continuity.hpp"
#include "html_report.hpp"
#include "input.hpp"
#include "input_options.hpp"
#include "next_steps.hpp"
#include "option_checks.hpp"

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
  InputOptions input;  // input.timeout: --timeout, for batch children and reading children alike
  std::size_t jobs = 0;  // 0: default_jobs()
  std::optional<std::string> shard;
  bool child = false;  // analyse one FILE for a batch run's parent and write its result only
};

// One file's result: its text, or its JSON object (json, jsonl), or why it could not be
// analysed. A batch keeps them in the input order.
struct FileResult {
  std::string file;
  std::string text;
  nlohmann::json json;
  bool below_fail_on = false;
  std::string error;  // not empty: the file could not be analysed
  std::string notes;  // a child's messages on stderr (OCCT's notes), relayed in order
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

nlohmann::json counts_json(const ContinuityCounts& c) {
  return {{"joints", c.joints}, {"knots", c.knots}, {"seams", c.seams}, {"G3", c.by_level[4]}, {"G2", c.by_level[3]},
          {"G1", c.by_level[2]}, {"G0", c.by_level[1]}, {"gaps", c.by_level[0]}};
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

// The options of a child that analyses `file` as this run would, its result as one JSON
// line (json, jsonl) or its text.
std::vector<std::string> child_arguments(const std::string& file, const AnalyzeOptions& o) {
  std::vector<std::string> a{"analyze", "--child", "--format", o.format == "text" ? "text" : "jsonl",
                             "--preset", o.preset, "--tol-units", o.tol_units};
  const auto add = [&](const char* name, const std::optional<double>& x) {
    if (x) a.insert(a.end(), {name, fmt::format("{}", *x)});  // {} is the shortest exact form
  };
  add("--tol-pos", o.tol_pos);
  add("--tol-angle", o.tol_angle_deg);
  add("--tol-curv", o.tol_curv);
  add("--tol-deriv", o.tol_deriv);
  if (!o.fail_on.empty()) a.insert(a.end(), {"--fail-on", o.fail_on});
  if (o.worst) a.insert(a.end(), {"--worst", std::to_string(*o.worst)});
  if (o.comb > 0) a.insert(a.end(), {"--comb", std::to_string(o.comb)});
  if (o.input.raw) a.emplace_back("--raw");
  a.insert(a.end(), {"--", file});
  return a;
}

// A child's outcome as the file's result: exit 0 or 1 (--fail-on) with its output, or an
// error: its own message (exit 2), or the signal it died of.
FileResult child_result(const std::string& file, const AnalyzeOptions& o, ChildOutcome c) {
  FileResult r{file, "", nullptr, c.exit_code == 1, "", ""};
  if (c.timed_out) {
    r.notes = std::move(c.err);
    r.error = fmt::format("no answer after {} s; killed. Raise --timeout or check the file", o.input.timeout);
    return r;
  }
  constexpr std::string_view error_prefix = "castel: error: ";
  if (const auto at = c.err.rfind(error_prefix); c.exit_code == 2 && at != std::string::npos &&
                                                 (at == 0 || c.err[at - 1] == '\n')) {
    r.error = c.err.substr(at + error_prefix.size());
    while (!r.error.empty() && r.error.back() == '\n') r.error.pop_back();
    c.err.erase(at);
  }
  r.notes = std::move(c.err);
  if (c.signal != 0)
    r.error = "the reader died of " + describe_signal(c.signal) + "; the other files were analysed";
  else if (c.exit_code != 0 && c.exit_code != 1 && r.error.empty())
    r.error = fmt::format("the reader exited with code {}", c.exit_code);
  if (!r.error.empty()) return r;
  if (o.format == "text") {
    r.text = std::move(c.out);
  } else {
    r.json = nlohmann::json::parse(c.out, nullptr, false);
    if (r.json.is_discarded() || !r.json.is_object()) r.error = "the reader's output is not a JSON object";
  }
  return r;
}

// "FILE: what", whether or not the message names the file already.
std::string error_line(const FileResult& r) {
  return "castel: error: " + (r.error.rfind(r.file, 0) == 0 ? r.error : r.file + ": " + r.error) + "\n";
}

// A file that could not be analysed, in json and jsonl: {"file": FILE, "error": what} (what
// without the file's name, which "file" gives).
nlohmann::json error_json(const FileResult& r) {
  const std::string prefix = r.file + ": ";
  return {{"file", r.file}, {"error", r.error.rfind(prefix, 0) == 0 ? r.error.substr(prefix.size()) : r.error}};
}

}  // namespace

Action add_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "Continuity (C0..C3, G0..G3, with measured values) at every wire joint, interior knot and seam");
  sub->add_option("FILE", o->files,
                  "curve documents (.json), STEP, IGES or BREP files, or directories of them (searched recursively; "
                  "default: the bundled sample)");
  sub->add_option("--preset", o->preset,
                  "tolerances: occt (LocalAnalysis's defaults: 0.001 mm, 0.0573 deg, 1%) or class-a (0.001 mm, "
                  "0.01 deg, 0.5%)")
      ->check(CLI::IsMember({"occt", "class-a"}));
  sub->add_option("--tol-pos", o->tol_pos, "gap tolerance, in --tol-units (default 0.001)")
      ->check(positive_number("--tol-pos 0.01"));
  std::vector<std::string> unit_names{"file"};
  for (const auto& u : length_units) unit_names.emplace_back(u.name);
  sub->add_option("--tol-units", o->tol_units,
                  "the unit of the gap tolerance: a length unit (default mm), converted to each file's own unit, "
                  "or 'file' to take it in each file's unit")
      ->check(CLI::IsMember(unit_names));
  sub->add_option("--tol-angle", o->tol_angle_deg, "angle tolerance in degrees (occt: 0.0573, i.e. 0.001 rad)")
      ->check(positive_number("--tol-angle 0.1"));
  sub->add_option("--tol-curv", o->tol_curv, "relative curvature tolerance (occt: 0.01)")
      ->check(positive_number("--tol-curv 0.01"));
  sub->add_option("--tol-deriv", o->tol_deriv,
                  "relative tolerance on the derivatives D1..D3 for C1..C3 (occt: 0.001, class-a: 0.0001)")
      ->check(positive_number("--tol-deriv 0.001"));
  sub->add_option("--format", o->format,
                  "text (default), json, or jsonl (one JSON object per file and line, as each completes)")
      ->check(CLI::IsMember({"text", "json", "jsonl"}));
  sub->add_option("--fail-on", o->fail_on, "exit 1 when any place of any file is below this level: G0, G1, G2 or G3")
      ->check(CLI::IsMember({"G0", "G1", "G2", "G3"}));
  sub->add_option("--worst", o->worst, "text: list only the N worst places and wires of each file (0: the summaries only)");
  sub->add_option("--comb", o->comb,
                  "json, jsonl: add each curve's curvature comb, N+1 teeth per knot span, at one scale per file")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--html", o->html,
                  "also write a self-contained HTML page: every curve with its curvature comb, the places coloured "
                  "by the G they reach, the table worst first");
  add_input_options(*sub, o->input);
  sub->add_option("--jobs", o->jobs, "files analysed at once (default: the machine's cores)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{4096}));
  sub->add_option("--shard", o->shard,
                  "K/N: analyse shard K of N (1 <= K <= N): of the sorted, de-duplicated files, those whose index i "
                  "(from 0) has i % N == K - 1; the N shards together take every file once");
  // For the batch run's children (with the tests' hooks of run_test_hooks).
  sub->add_flag("--child", o->child, "analyse one FILE for a batch run, in a child process")->group("");
  sub->footer(
      "Examples:\n"
      "  castel analyze part.stp --preset class-a --fail-on G2\n"
      "  castel analyze hull.igs --tol-pos 0.01 --worst 20\n"
      "  castel analyze profile.json --format json --comb 16 > profile.analysis.json\n"
      "  castel analyze parts/ --format jsonl --jobs 8 --shard 3/10 > parts.3.jsonl\n"
      "\n"
      "Many files run in parallel, each STEP, IGES or BREP file in a child process, so that a crash\n"
      "of OCCT's reader costs that file only; results print in the input order; a progress bar\n"
      "shows on stderr when it is a terminal. Exit codes: 0 every file analysed and no place below\n"
      "--fail-on; 1 a place is below --fail-on; 2 a file could not be analysed (each reported on\n"
      "stderr, and in json and jsonl as {\"file\", \"error\"}; the others are analysed and printed)\n"
      "or the arguments are wrong.");
  return [o]() {
    if (o->comb > 0 && o->format == "text") throw Error("--comb: the comb data is JSON; add --format json or --format jsonl");
    std::vector<std::string> files = expand_directories(o->files);
    if (files.empty()) files.push_back(CASTEL_SAMPLE_DIR "/carbody.json");
    if (o->shard) files = take_shard(std::move(files), parse_shard(*o->shard));
    if (o->child && files.size() != 1) throw Error("--child: a child analyses exactly one FILE");
    const int required = o->fail_on.empty() ? -1 : o->fail_on[1] - '0';
    // One file read and measured in this process (for its result, and for the --html page).
    const auto measure = [&](const std::string& f) {
      Document doc = read_input(f, o->input);
      const std::string units = std::visit([](const auto& d) { return d.units; }, doc);
      ContinuityTolerances tol = tolerances(*o);
      tol.position = position_in_document_units(tol.position, o->tol_units, units, f);
      DocumentContinuity a = std::visit([&](const auto& d) { return document_continuity(d, tol); }, doc);
      return AnalysedFile{f, std::move(doc), tol, std::move(a)};
    };
    // One file in this process: its text or its JSON object, and whether it is below --fail-on.
    const auto analyse_here = [&](const std::string& f) {
      FileResult r;
      r.file = f;
      const AnalysedFile measured = measure(f);
      const Document& doc = measured.document;
      const std::string units = std::visit([](const auto& d) { return d.units; }, doc);
      const ContinuityTolerances& tol = measured.tolerances;
      const DocumentContinuity& a = measured.continuity;
      for (const auto& p : a.places) r.below_fail_on = r.below_fail_on || p.joint.G < required;
      const std::vector<std::size_t> order = places_worst_first(a), wires = wires_worst_first(a);
      const ContinuityCounts all = counts(a, order);
      if (o->format != "text") {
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
          const auto worst = worst_place(a, wire.places);
          wire_list.push_back({{"name", wire.name},
                               {"curves", names_of(a, wire.curves)},
                               {"closed", wire.closed},
                               {"G", worst ? nlohmann::json(a.places[*worst].joint.G) : nlohmann::json(nullptr)},
                               {"C", worst ? nlohmann::json(a.places[*worst].joint.C) : nlohmann::json(nullptr)},
                               {"counts", counts_json(counts(a, wire.places))}});
        }
        nlohmann::json file = {{"file", f},
                               {"units", units},
                               {"tolerances",
                                {{"position", tol.position},
                                 {"angle_deg", tol.angle_deg},
                                 {"curvature", tol.curvature},
                                 {"derivative", tol.derivative}}},
                               {"counts", counts_json(all)},
                               {"joints", std::move(joints)},
                               {"wires", std::move(wire_list)},
                               {"curves", std::move(curves)}};
        if (o->comb > 0) {
          nlohmann::json combs = std::visit([&](const auto& d) { return combs_json(d, o->comb); }, doc);
          file["comb_scale"] = combs["scale"];
          for (std::size_t c = 0; c < a.names.size(); ++c) file["curves"][c]["comb"] = std::move(combs["curves"][c]);
        }
        r.json = std::move(file);
      } else {
        r.text = continuity_text(f, a, tolerance_line(tol, *o, units), o->worst);
      }
      return r;
    };
    if (o->child) {
      const int result_fd = reserve_stdout_for_result();
      run_test_hooks(files[0]);
      o->input.isolate_reader = false;  // this is the child
      const FileResult r = analyse_here(files[0]);
      write_result(result_fd, o->format == "text" ? r.text : r.json.dump() + "\n");
      return r.below_fail_on ? 1 : 0;
    }
    // A single file is analysed here; in a batch, STEP, IGES and BREP files in children. A
    // file's error is its result, with what to do next.
    const bool batch = files.size() > 1;
    std::vector<FileResult> results(files.size());  // every file's result, in the input order
    const auto analyse = [&](std::size_t i) {
      try {
        results[i] = batch && is_occt_file(files[i])
                         ? child_result(files[i], *o, run_self(child_arguments(files[i], *o), o->input.timeout))
                         : analyse_here(files[i]);
      } catch (const std::bad_alloc&) {
        results[i] = FileResult{files[i], "", nullptr, false, "out of memory", ""};
      } catch (const Error& e) {
        results[i] = FileResult{files[i], "", nullptr, false, with_next_step(e.what(), "analyze", files[i]), ""};
      } catch (const std::exception& e) {
        results[i] = FileResult{files[i], "", nullptr, false, std::string("internal: ") + e.what(), ""};
      }
    };
    bool failed = false, unreadable = false;
    const auto emit = [&](std::size_t i) {
      const FileResult& r = results[i];
      std::cerr << r.notes;
      if (!r.error.empty()) std::cerr << error_line(r);
      unreadable = unreadable || !r.error.empty();
      failed = failed || r.below_fail_on;
      if (o->format == "jsonl") write_output("", (r.error.empty() ? r.json : error_json(r)).dump() + "\n");
      if (!r.error.empty()) return;
      if (o->format == "text") write_output("", r.text);
    };
    if (batch) {
      run_in_order(files, o->jobs > 0 ? o->jobs : default_jobs(), analyse, emit);
    } else if (!files.empty()) {  // an empty shard prints nothing
      analyse(0);
      emit(0);
    }
    if (o->format == "json") {
      nlohmann::json out_files = nlohmann::json::array();
      for (const auto& r : results) out_files.push_back(r.error.empty() ? r.json : error_json(r));
      write_output("", nlohmann::json{{"files", std::move(out_files)}}.dump(2) + "\n");
    }
    // The page draws the measured curves, so the files analysed are measured again here (a
    // batch's children return only their text or JSON); a file that failed is left out.
    if (!o->html.empty()) {
      std::vector<AnalysedFile> report;
      for (const auto& r : results)
        if (r.error.empty() && !r.file.empty()) report.push_back(measure(r.file));
      write_output(o->html, html_report(report, {.title = "castel analyze", .preset = o->preset}));
    }
    return unreadable ? 2 : failed ? 1 : 0;
  };
}

}  // namespace castel::cli
