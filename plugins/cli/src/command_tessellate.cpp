// castel tessellate FILE --tol X [--angle DEG] [--max-len L] [--min-points N]
// [--format json|csv|obj|svg] [--view V] [--curve SEL] [-o OUT]: every curve as a polyline
// within a certified chord tolerance (tessellation.hpp), and every wire as one polyline whose
// joints are shared (wire_tessellation.hpp).
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "castel/canonical_conversion.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/wire_tessellation.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "input_options.hpp"
#include "svg_drawing.hpp"

namespace castel::cli {

namespace {

struct TessellateCommand {
  std::string file;
  double tol = 0;
  std::optional<double> angle_deg, max_len;
  std::size_t min_points = 2;
  std::string format = "json";
  std::string view = "auto";
  std::string curve;
  std::string output;
  InputOptions input;
};

template <int D>
struct TessellatedCurve {
  std::string name;
  std::size_t index;
  Tessellation<D> polyline;
  double conversion_error;  // the B-spline form's distance to the source (Lagrange only)
  double n_star;            // optimal_segment_count: tessellate's own figure is an estimate
};

template <int D>
struct TessellatedWire {
  std::string name;
  std::vector<std::size_t> curves;  // document indices
  WireTessellation<D> polyline;
};

template <int D>
struct TessellatedDocument {
  std::string units;
  std::vector<TessellatedCurve<D>> curves;
  std::vector<TessellatedWire<D>> wires;
};

void check_positive(double x, const char* option, const char* what) {
  if (!std::isfinite(x) || !(x > 0)) throw Error(fmt::format("{0} = {1} must be finite and > 0 ({2}); give {0} a positive number, e.g. {0} 0.01", option, fmt_number(x), what));
}

TessellationOptions tessellation_options(const TessellateCommand& c) {
  check_positive(c.tol, "--tol", "the largest distance from a curve to its polyline, in the file's units");
  TessellationOptions o;
  o.tolerance = c.tol;
  if (c.angle_deg) {
    if (!std::isfinite(*c.angle_deg) || !(*c.angle_deg > 0) || *c.angle_deg > 180)
      throw Error("--angle = " + fmt_number(*c.angle_deg) + " must be in (0, 180] degrees; e.g. --angle 15");
    o.max_angle_deg = c.angle_deg;
  }
  if (c.max_len) {
    check_positive(*c.max_len, "--max-len", "the longest segment, in the file's units");
    o.max_length = c.max_len;
  }
  o.min_points = c.min_points;
  return o;
}

template <int D>
TessellatedDocument<D> tessellate_document(const DocumentOf<D>& doc, const TessellateCommand& c) {
  const TessellationOptions options = tessellation_options(c);
  TessellatedDocument<D> out{doc.units, {}, {}};
  std::vector<std::size_t> chosen;
  if (!c.curve.empty())
    chosen.push_back(doc.select(c.curve));
  else
    for (std::size_t i = 0; i < doc.curves.size(); ++i) chosen.push_back(i);
  std::vector<BSpline<D>> curves;
  for (std::size_t index : chosen) {
    const auto& dc = doc.curves[index];
    const std::string name = dc.name.empty() ? std::to_string(index) : dc.name;
    auto converted = as_bspline(dc.curve);
    Tessellation<D> t;
    try {
      t = tessellate(converted.curve, options);
    } catch (const Error& e) {
      throw Error("curve " + name + ": " + e.what());
    }
    out.curves.push_back({name, index, std::move(t), converted.error,
                          optimal_segment_count(converted.curve, options.tolerance)});
    curves.push_back(std::move(converted.curve));
  }
  if (!c.curve.empty()) return out;  // one curve: no wire is whole
  const auto chains = doc.resolve_wires();
  for (std::size_t w = 0; w < chains.size(); ++w) {
    const auto& rev = doc.wires[w].reversed;
    std::vector<ChainLink<D>> links;
    std::vector<Tessellation<D>> forward;
    for (std::size_t i = 0; i < chains[w].size(); ++i) {
      links.push_back({&curves[chains[w][i]], !rev.empty() && rev[i]});
      forward.push_back(out.curves[chains[w][i]].polyline);
    }
    if (links.empty()) continue;
    // As analyze decides: what the document says, else whether the ends meet (here within the tolerance).
    const bool closed = doc.wires[w].closed.value_or(chain_ends_meet(links, c.tol));
    out.wires.push_back({doc.wires[w].name.empty() ? std::to_string(w) : doc.wires[w].name, chains[w],
                         join_tessellations(links, std::move(forward), closed, c.tol)});
  }
  return out;
}

template <int D>
nlohmann::json point_list(const std::vector<Vec<D>>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points) out.push_back(std::vector<double>(p.c.begin(), p.c.end()));
  return out;
}

template <int D>
std::string as_json(const TessellatedDocument<D>& d, const TessellateCommand& c) {
  nlohmann::json curves = nlohmann::json::array(), wires = nlohmann::json::array();
  for (const auto& tc : d.curves) {
    const Tessellation<D>& t = tc.polyline;
    nlohmann::json j = {{"name", tc.name},
                        {"index", tc.index},
                        {"params", t.params},
                        {"points", point_list(t.points)},
                        {"max_deviation", t.max_deviation},
                        {"deviation_bounds", t.deviation_bounds},
                        {"forced", t.forced},
                        {"segments", t.points.size() - 1},
                        {"n_star", tc.n_star}};
    if (tc.conversion_error > 0) j["conversion_error"] = tc.conversion_error;
    curves.push_back(std::move(j));
  }
  for (const auto& tw : d.wires) {
    const WireTessellation<D>& w = tw.polyline;
    nlohmann::json names = nlohmann::json::array(), joints = nlohmann::json::array();
    for (std::size_t i : tw.curves) names.push_back(d.curves[i].name);
    for (const auto& jt : w.joints) joints.push_back({{"gap", jt.gap}, {"shared", jt.shared}});
    wires.push_back({{"name", tw.name},
                     {"curves", std::move(names)},
                     {"closed", w.closed},
                     {"watertight", w.watertight},
                     {"max_deviation", w.max_deviation},
                     {"joints", std::move(joints)},
                     {"link_starts", w.link_starts},
                     {"points", point_list(w.points)}});
  }
  nlohmann::json options = {{"tol", c.tol}, {"min_points", c.min_points}};
  if (c.angle_deg) options["angle_deg"] = *c.angle_deg;
  if (c.max_len) options["max_len"] = *c.max_len;
  return nlohmann::json{{"tol", c.tol},
                        {"units", d.units},
                        {"options", std::move(options)},
                        {"curves", std::move(curves)},
                        {"wires", std::move(wires)}}
             .dump(2) +
         "\n";
}

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char ch : text) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

template <int D>
std::string as_csv(const TessellatedDocument<D>& d) {
  std::string out = D == 2 ? "curve,i,t,x,y\n" : "curve,i,t,x,y,z\n";
  for (const auto& tc : d.curves) {
    const std::string name = csv_field(tc.name);
    for (std::size_t i = 0; i < tc.polyline.points.size(); ++i) {
      out += fmt::format("{},{},{}", name, i, tc.polyline.params[i]);
      for (double x : tc.polyline.points[i].c) out += fmt::format(",{}", x);
      out += "\n";
    }
  }
  return out;
}

// OBJ names are one token: blanks become underscores.
std::string obj_name(std::string name) {
  for (char& ch : name)
    if (ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n') ch = '_';
  return name;
}

template <int D>
std::string obj_vertex(const Vec<D>& p) {
  if constexpr (D == 2)
    return fmt::format("v {} {} 0\n", p[0], p[1]);
  else
    return fmt::format("v {} {} {}\n", p[0], p[1], p[2]);
}

template <int D>
std::string as_obj(const TessellatedDocument<D>& d, const TessellateCommand& c) {
  std::string out = fmt::format("# castel tessellate {}: tol {} {}, {} curves, {} wires\n", c.file, c.tol, d.units,
                                d.curves.size(), d.wires.size());
  std::size_t next = 1;  // OBJ indices start at 1
  for (const auto& tc : d.curves) {
    out += "o curve_" + obj_name(tc.name) + "\n";
    std::string line = "l";
    for (const auto& p : tc.polyline.points) {
      out += obj_vertex(p);
      line += fmt::format(" {}", next++);
    }
    out += line + "\n";
  }
  for (const auto& tw : d.wires) {
    // A joint's vertex once; a closed wire's last point is its first, so it names that vertex again.
    const auto& pts = tw.polyline.points;
    const std::size_t own = tw.polyline.closed ? pts.size() - 1 : pts.size(), first = next;
    out += "o wire_" + obj_name(tw.name) + "\n";
    std::string line = "l";
    for (std::size_t i = 0; i < own; ++i) {
      out += obj_vertex(pts[i]);
      line += fmt::format(" {}", next++);
    }
    if (tw.polyline.closed) line += fmt::format(" {}", first);
    out += line + "\n";
  }
  return out;
}

template <int D>
std::string as_svg(const TessellatedDocument<D>& d, const TessellateCommand& c) {
  View view = View::xy;
  if (c.view != "auto")
    view = parse_view(c.view);
  else if constexpr (D == 3) {
    std::vector<Vec<3>> all;
    for (const auto& tc : d.curves) all.insert(all.end(), tc.polyline.points.begin(), tc.polyline.points.end());
    view = fitting_view(all);
  }
  Drawing drawing;
  drawing.title = fmt::format("{}: tessellated within {} {} (view {})", c.file, c.tol, d.units, view_name(view));
  std::size_t vertices = 0;
  for (const auto& tc : d.curves) vertices += tc.polyline.points.size();
  for (const auto& tc : d.curves) {
    DrawnPolyline line{fmt::format("{}: {} segments, max deviation {:.3g}", tc.name, tc.polyline.points.size() - 1,
                                   tc.polyline.max_deviation),
                       {},
                       "curve"};
    for (const auto& p : tc.polyline.points) line.points.push_back(project(p, view));
    drawing.polylines.push_back(std::move(line));
    // Every vertex while they stay legible; the forced ones (ends, corners, cusps) stand out.
    if (vertices <= 20000)
      for (std::size_t i = 0, f = 0; i < tc.polyline.points.size(); ++i) {
        const bool forced = f < tc.polyline.forced.size() && tc.polyline.forced[f] == i;
        if (forced) ++f;
        drawing.marks.push_back({project(tc.polyline.points[i], view),
                                 fmt::format("{} t = {}", tc.name, tc.polyline.params[i]), forced ? "forced" : "vertex"});
      }
  }
  for (const auto& tw : d.wires)
    for (std::size_t j = 0; j < tw.polyline.joints.size(); ++j)
      if (!tw.polyline.joints[j].shared) {
        const auto& in = tw.polyline.curves[j].points.back();
        drawing.marks.push_back({project(in, view),
                                 fmt::format("wire {}: gap {:.3g} above the tolerance", tw.name, tw.polyline.joints[j].gap),
                                 "gap"});
      }
  return svg_drawing(drawing);
}

template <int D>
std::string render(const DocumentOf<D>& doc, const TessellateCommand& c) {
  if (c.view != "auto") {
    if (c.format != "svg") throw Error("--view " + c.view + ": only --format svg draws a view; add --format svg");
    if (D == 2 && c.view != "xy") throw Error("--view " + c.view + ": a planar document is drawn in its own plane (xy); leave --view out");
  }
  const TessellatedDocument<D> d = tessellate_document(doc, c);
  if (c.format == "csv") return as_csv(d);
  if (c.format == "obj") return as_obj(d, c);
  if (c.format == "svg") return as_svg(d, c);
  return as_json(d, c);
}

}  // namespace

Action add_tessellate(CLI::App& app) {
  auto c = std::make_shared<TessellateCommand>();
  CLI::App* sub = app.add_subcommand(
      "tessellate", "Polylines within a certified chord tolerance, close to the fewest points; wires watertight");
  sub->add_option("FILE", c->file, "curve document (.json), STEP, IGES or BREP file")->required();
  sub->add_option("--tol", c->tol, "the largest distance from a curve to its polyline, in the file's units (required)")
      ->required();
  sub->add_option("--angle", c->angle_deg, "the largest angle between consecutive segments, in degrees");
  sub->add_option("--max-len", c->max_len, "the longest segment, in the file's units");
  sub->add_option("--min-points", c->min_points, "at least N vertices per curve (default 2)")
      ->check(CLI::Range(std::size_t{2}, std::size_t{10'000'000}));
  sub->add_option("--format", c->format, "json (default), csv, obj or svg")
      ->check(CLI::IsMember({"json", "csv", "obj", "svg"}));
  sub->add_option("--view", c->view,
                  "svg of a 3D file: xy, xz, yz or iso (default: the plane the curves lie in, else iso)")
      ->check(CLI::IsMember({"auto", "xy", "xz", "yz", "iso"}));
  sub->add_option("--curve", c->curve, "one curve, by name or 0-based index (default: all, and the wires)");
  sub->add_option("-o,--output", c->output, "write to this file instead of standard output");
  add_input_options(*sub, c->input);
  sub->footer(
      "Examples:\n"
      "  castel tessellate data/samples/lecture.json --tol 0.01\n"
      "  castel tessellate part.stp --tol 1e-3 --angle 15 --format obj -o part.obj\n"
      "  castel tessellate part.stp --tol 1e-3 --format svg --view iso -o part.svg");
  return [c]() {
    tessellation_options(*c);  // bad options fail before the file is read
    const Document doc = read_input(c->file, c->input);
    write_output(c->output, std::visit([&](const auto& d) { return render(d, *c); }, doc));
    return 0;
  };
}

}  // namespace castel::cli
