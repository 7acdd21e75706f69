#include "html_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <variant>

#include "castel/bounding_box.hpp"
#include "castel/canonical_conversion.hpp"
#include "castel/curvature_comb.hpp"
#include "castel/error.hpp"
#include "castel/tessellation.hpp"
#include "continuity_text.hpp"
#include "svg_drawing.hpp"

namespace castel::cli {

namespace {

std::string esc(const std::string& text) {
  return xml_escaped(text);
}

// G3..G0 and a gap (G = -1): the marks' and the table's CSS classes.
const char* level_class(int g) {
  switch (g) {
    case 3:
      return "lv3";
    case 2:
      return "lv2";
    case 1:
      return "lv1";
    case 0:
      return "lv0";
  }
  return "lvgap";
}

std::string level_name(int g) {
  return g < 0 ? std::string("gap") : fmt::format("G{}", g);
}
std::string c_name(int c) {
  return c < 0 ? std::string("none") : fmt::format("C{}", c);
}

std::string value(double x, const char* spec = "{:.4g}") {
  if (std::isinf(x)) return "&#8734;";
  return std::isfinite(x) ? fmt::format(fmt::runtime(spec), x) : std::string("&#8211;");
}

// An angle below 1e-9 degrees is rounding (the README's smooth joints): shown as about 0, the
// value on hover.
std::string angle(double deg) {
  return std::fabs(deg) < 1e-9 ? fmt::format("<span title=\"{:.4g}\">&#8776;0</span>", deg)
                               : value(deg);
}

// "bonnet → windscreen", "roof knot t=0.3 (m=1)", "tennis_ball_seam seam".
std::string page_place_name(const DocumentContinuity& a, const Place& p) {
  if (p.kind == "joint") return a.names[p.curves[0]] + " \u2192 " + a.names[p.curves[1]];
  if (p.kind == "knot")
    return fmt::format("{} knot t={:.6g} (m={})", a.names[p.curves[0]], p.t[0], p.multiplicity);
  return a.names[p.curves[0]] + " seam";
}

std::string place_title(const DocumentContinuity& a, const Place& p, std::size_t rank) {
  const JointContinuity& j = p.joint;
  std::string t = fmt::format("#{} {} {}: {} {}, gap {:.3g}, angle {:.4g} deg", rank, p.kind,
                              page_place_name(a, p), level_name(j.G), c_name(j.C), j.gap, j.angle_deg);
  if (j.curvature_measured)
    t += fmt::format(", K rel {:.3g}, dK/ds rel {:.3g}", j.curvature_vector_rel,
                     j.curvature_rate_rel);
  if (!j.reason.empty()) t += "; " + j.reason;
  return t;
}

// Coloured chips: "G3 12 · G2 30 ...", the levels present only.
std::string level_chips(const ContinuityCounts& c) {
  std::string out;
  for (int g = 3; g >= -1; --g)
    if (c.by_level[g + 1] > 0)
      out += fmt::format("<span class=\"chip {}\">{} {}</span> ", level_class(g), level_name(g),
                         c.by_level[g + 1]);
  return out.empty() ? std::string("no places") : out;
}

// A panel of the page: a wire, or a curve in no wire.
struct Panel {
  std::string heading;
  std::string summary;  // HTML
  std::vector<std::size_t> curves;
  std::vector<std::size_t> places;
};

struct ViewChoice {
  View view;
  const char* label;
};

constexpr std::array<ViewChoice, 4> all_views{{{View::xz, "front (xz)"},
                                               {View::yz, "side (yz)"},
                                               {View::xy, "top (xy)"},
                                               {View::iso, "iso"}}};

template <int D>
PagePoint on_page(const Vec<D>& p, View view) {
  if constexpr (D == 2)
    return project(p, View::xy);
  else
    return project(p, view);
}

template <int D>
Vec<D> as_vec(const std::vector<double>& c) {
  Vec<D> v;
  for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) v[k] = c[k];
  return v;
}

// Everything a file's drawings need, once per file: each curve as a B-spline and its comb.
template <int D>
struct FileCurves {
  std::vector<BSpline<D>> curves;
  std::vector<CurvatureComb<D>> combs;
};

template <int D>
FileCurves<D> file_curves(const DocumentOf<D>& doc, const DocumentContinuity& a,
                          const HtmlReportOptions& o) {
  FileCurves<D> out;
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    try {
      out.curves.push_back(as_bspline(doc.curves[i].curve).curve);
      const int spans = static_cast<int>(out.curves.back().interior_knots().size()) + 1;
      const int per_span = std::clamp((o.comb_teeth_per_curve + spans - 1) / spans, 4, 64);
      out.combs.push_back(curvature_comb(out.curves.back(), per_span));
    } catch (const Error& e) {
      throw Error("curve " + a.names[i] + ": " + e.what());
    }
  }
  return out;
}

// One set of views of some curves and places: each view an <svg> in a div of class "view";
// several views are switched by radio buttons and CSS alone.
template <int D>
std::string views_html(const FileCurves<D>& fc, const DocumentContinuity& a, const Panel& panel,
                       const std::vector<std::size_t>& rank, bool combs, bool label_all,
                       const std::string& id, double height_px, const std::string& units,
                       const HtmlReportOptions& o, std::string& caption) {
  std::vector<Vec<D>> poles;
  for (std::size_t i : panel.curves) {
    const auto& own = fc.curves[i].poles();
    if (!std::isfinite(bounding_box(own).diagonal()))
      throw Error("curve " + a.names[i] +
                  ": its poles are too far apart to draw (their box's diagonal overflows)");
    poles.insert(poles.end(), own.begin(), own.end());
  }
  const double size = poles.empty() ? 0.0 : bounding_box(poles).diagonal();
  const double tol = size > 0 ? 2.5e-4 * size : 1e-6;
  std::vector<Tessellation<D>> polylines;
  for (std::size_t i : panel.curves) {
    try {
      polylines.push_back(tessellate(fc.curves[i], TessellationOptions(tol)));
    } catch (const Error& e) {
      throw Error("curve " + a.names[i] + ": " + e.what());
    }
  }
  double scale = 0;
  if (combs && size > 0) {
    std::vector<CurvatureComb<D>> mine;
    for (std::size_t i : panel.curves) mine.push_back(fc.combs[i]);
    scale = comb_scale(mine, 0.1 * size);
  }
  const double clip = 0.15 * size;
  const std::string unit = units.empty() ? std::string() : " " + esc(units);
  caption = fmt::format("tessellated within {:.3g}{}", tol, unit);
  if (combs)
    caption +=
        scale > 0
            ? fmt::format(
                  "; comb scale {:.4g}{}&#178; (tooth = curvature &#215; scale), teeth longer "
                  "than {:.3g}{} clipped (drawn orange)",
                  scale, unit, clip, unit)
            : std::string("; straight: no comb");

  // The views: a planar set in its own plane; else front, side, top and iso.
  std::vector<ViewChoice> views;
  std::size_t first = 0;
  if constexpr (D == 2) {
    views.push_back({View::xy, "xy"});
  } else {
    std::vector<Vec<3>> points;
    for (const auto& t : polylines) points.insert(points.end(), t.points.begin(), t.points.end());
    const View fitting = fitting_view(points);
    if (fitting != View::iso) {
      views.push_back({fitting, fitting == View::xy   ? "top (xy)"
                                : fitting == View::xz ? "front (xz)"
                                                      : "side (yz)"});
    } else {
      views.assign(all_views.begin(), all_views.end());
      // Nearly flat (the smallest extent at most 0.35 of the largest): seen along that axis first.
      const Box<3> box = bounding_box(points);
      const Vec<3> e = box.max - box.min;
      const std::size_t thin =
          static_cast<std::size_t>(std::min_element(e.c.begin(), e.c.end()) - e.c.begin());
      const double largest = std::max({e[0], e[1], e[2]});
      first = 3;
      if (e[thin] <= 0.35 * largest) first = thin == 0 ? 1 : thin == 1 ? 0 : 2;
    }
  }

  SvgOptions svg;
  svg.standalone = false;
  svg.max_width_px = o.drawing_width_px;
  svg.max_height_px = height_px;
  svg.stroke_px = 1.6;
  svg.mark_px = 3;
  std::string out = "<div class=\"views\">\n";
  if (views.size() > 1)
    for (std::size_t v = 0; v < views.size(); ++v)
      out += fmt::format(
          "<input type=\"radio\" name=\"{0}\" id=\"{0}-{1}\" class=\"v-{1}\"{2}/><label "
          "for=\"{0}-{1}\">{3}</label>\n",
          id, view_name(views[v].view), v == first ? " checked=\"checked\"" : "", views[v].label);
  for (std::size_t v = 0; v < views.size(); ++v) {
    const View view = views[v].view;
    Drawing d;
    d.title = panel.heading + " (" + views[v].label + ")";
    if (scale > 0) {
      DrawnSegments teeth{"tooth", {}}, clipped{"tooth-clipped", {}};
      for (std::size_t i : panel.curves) {
        const CurvatureComb<D>& comb = fc.combs[i];
        DrawnPolyline envelope{a.names[i] + ": curvature comb", {}, "envelope"};
        for (std::size_t k = 0; k < comb.teeth.size(); ++k) {
          const Vec<D> p = comb.teeth[k].point;
          Vec<D> tip = comb.tip(k, scale);
          const double length = distance(p, tip);
          const bool long_tooth = length > clip;
          if (long_tooth) tip = p + (clip / length) * (tip - p);
          if (length > 0)
            (long_tooth ? clipped : teeth)
                .segments.push_back({on_page(p, view), on_page(tip, view)});
          envelope.points.push_back(on_page(tip, view));
        }
        d.polylines.push_back(std::move(envelope));
      }
      d.segments.push_back(std::move(teeth));
      d.segments.push_back(std::move(clipped));
    }
    for (std::size_t c = 0; c < panel.curves.size(); ++c) {
      const std::size_t i = panel.curves[c];
      DrawnPolyline line{a.names[i], {}, "curve"};
      for (const auto& p : polylines[c].points) line.points.push_back(on_page(p, view));
      if (!line.points.empty())
        d.labels.push_back({line.points[line.points.size() / 2], a.names[i], "name"});
      d.polylines.push_back(std::move(line));
    }
    // Better places drawn first, so that the worst lie on top.
    std::vector<std::size_t> places = panel.places;
    std::sort(places.begin(), places.end(),
              [&](std::size_t x, std::size_t y) { return rank[x] > rank[y]; });
    for (std::size_t pi : places) {
      const Place& p = a.places[pi];
      const PagePoint at = on_page(as_vec<D>(p.point), view);
      const double size_factor = p.kind == "joint" ? 1.6 : p.kind == "seam" ? 1.4 : 1.0;
      d.marks.push_back({at, place_title(a, p, rank[pi]),
                         std::string("mark ") + level_class(p.joint.G), size_factor});
      if (label_all || p.kind == "joint")
        d.labels.push_back({at, fmt::format("#{}", rank[pi]), "label"});
    }
    out += fmt::format("<div class=\"view view-{}\">\n", view_name(view)) + svg_drawing(d, svg) +
           "</div>\n";
  }
  return out + "</div>\n";
}

// K rel: |K out - K in| / max |K| (G2's criterion); dK/ds rel: G3's (joint_continuity.hpp).
std::string place_header(const std::string& units) {
  const std::string per = units.empty() ? std::string() : " (1/" + esc(units) + ")";
  return "<tr><th>#</th><th>G</th><th>C</th><th class=\"text\">kind</th><th "
         "class=\"text\">place</th>"
         "<th class=\"text\">wire</th><th>gap</th><th>angle&#176;</th>"
         "<th>speed</th><th>&#954; in" +
         per + "</th><th>&#954; out" + per +
         "</th><th>K rel</th><th>dK/ds rel</th><th class=\"text\">reason</th></tr>\n";
}

std::string place_row(const DocumentContinuity& a, const Place& p, std::size_t rank,
                      const std::string& wire) {
  const JointContinuity& j = p.joint;
  const auto k = [&](double x) { return j.curvature_measured ? value(x) : std::string("&#8211;"); };
  return fmt::format(
      "<tr class=\"{}\"><td>{}</td><td class=\"g\">{}</td><td>{}</td><td class=\"text\">{}</td><td "
      "class=\"name\">{}</td>"
      "<td class=\"text\">{}</td>"
      "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td "
      "class=\"reason\">{}</td></tr>\n",
      level_class(j.G), rank, level_name(j.G), c_name(j.C), p.kind, esc(page_place_name(a, p)),
      esc(wire), value(j.gap, "{:.3g}"), angle(j.angle_deg),
      j.speed_ratio ? value(*j.speed_ratio) : std::string("&#8211;"), k(j.curvature_in),
      k(j.curvature_out), k(j.curvature_vector_rel), k(j.curvature_rate_rel), esc(j.reason));
}

template <int D>
std::string file_section(const AnalysedFile& f, const DocumentOf<D>& doc, std::size_t file_index,
                         const HtmlReportOptions& o) {
  const DocumentContinuity& a = f.continuity;
  const FileCurves<D> fc = file_curves(doc, a, o);
  // Worst first, as analyze's table: the rank labels the marks.
  const std::vector<std::size_t> order = places_worst_first(a);
  std::vector<std::size_t> rank(a.places.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = r + 1;
  std::vector<std::string> wire_of(a.places.size());
  for (const auto& w : a.wires)
    for (std::size_t p : w.places)
      if (wire_of[p].empty()) wire_of[p] = w.name;

  std::vector<Panel> panels;
  std::vector<bool> in_wire(a.names.size(), false);
  for (const auto& w : a.wires) {
    Panel panel{"wire " + w.name, {}, {}, w.places};
    for (std::size_t c : w.curves)
      if (std::find(panel.curves.begin(), panel.curves.end(), c) == panel.curves.end())
        panel.curves.push_back(c);
    for (std::size_t c : w.curves) in_wire[c] = true;
    const ContinuityCounts n = counts(a, w.places);
    const auto worst = worst_place(a, w.places);
    panel.summary = fmt::format(
        "{}, {}: {}, {}, {}. {}{}", w.closed ? "closed" : "open", plural(w.curves.size(), "curve"),
        plural(n.joints, "joint"), plural(n.knots, "knot"), plural(n.seams, "seam"), level_chips(n),
        worst ? fmt::format(" worst: #{} {}", rank[*worst], esc(page_place_name(a, a.places[*worst])))
              : std::string());
    panels.push_back(std::move(panel));
  }
  for (std::size_t c = 0; c < a.names.size(); ++c) {
    if (in_wire[c]) continue;
    Panel panel{"curve " + a.names[c], {}, {c}, {}};
    for (std::size_t p = 0; p < a.places.size(); ++p)
      if (a.places[p].kind != "joint" && a.places[p].curves[0] == c) panel.places.push_back(p);
    const ContinuityCounts n = counts(a, panel.places);
    const auto worst = worst_place(a, panel.places);
    const BSpline<D>& b = fc.curves[c];
    panel.summary = fmt::format(
        "degree {}, {}, {}{}. {}{}", b.degree(), plural(b.poles().size(), "pole"),
        plural(n.knots, "interior knot"), n.seams > 0 ? ", closed" : "", level_chips(n),
        worst ? fmt::format(" worst: #{} {}", rank[*worst], esc(page_place_name(a, a.places[*worst])))
              : std::string());
    panels.push_back(std::move(panel));
  }

  // Too many to draw: the worst max_panels, in the document's order; the rest in the overview
  // and the table only.
  std::size_t left_out = 0;
  if (panels.size() > o.max_panels) {
    const auto worst_rank = [&](const Panel& p) {
      const auto w = worst_place(a, p.places);
      return w ? rank[*w] : a.places.size() + 1;
    };
    std::vector<std::size_t> by_rank(panels.size());
    for (std::size_t k = 0; k < by_rank.size(); ++k) by_rank[k] = k;
    std::stable_sort(by_rank.begin(), by_rank.end(), [&](std::size_t x, std::size_t y) {
      return worst_rank(panels[x]) < worst_rank(panels[y]);
    });
    std::vector<bool> kept(panels.size(), false);
    for (std::size_t k = 0; k < o.max_panels; ++k) kept[by_rank[k]] = true;
    std::vector<Panel> chosen;
    for (std::size_t k = 0; k < panels.size(); ++k)
      if (kept[k]) chosen.push_back(std::move(panels[k]));
    left_out = panels.size() - chosen.size();
    panels = std::move(chosen);
  }

  const ContinuityCounts all = counts(a, order);
  const ContinuityTolerances& t = f.tolerances;
  std::string out = fmt::format("<section class=\"file\">\n<h2>{}</h2>\n", esc(f.file));
  out += fmt::format("<p class=\"summary\">{} {}, {}, {}D, in {}: {} ({}, {}, {}). {}</p>\n",
                     a.names.size(), a.names.size() == 1 ? "curve" : "curves",
                     plural(a.wires.size(), "wire"), D,
                     esc(doc.units.empty() ? std::string("unstated units") : doc.units),
                     plural(order.size(), "place"), plural(all.joints, "joint"),
                     plural(all.knots, "knot"), plural(all.seams, "seam"), level_chips(all));
  out += fmt::format(
      "<p class=\"tolerances\">Tolerances{}: position {:.3g} {}, angle {:.4g}&#176;, curvature "
      "{:.3g}%, "
      "derivatives {:.3g} (relative).</p>\n",
      o.preset.empty() ? std::string() : " (" + esc(o.preset) + ")", t.position, esc(doc.units),
      t.angle_deg, 100 * t.curvature, t.derivative);
  if (!a.wires.empty()) {
    out +=
        "<table "
        "class=\"wires\">\n<tr><th>wire</th><th></th><th>curves</th><th>joints</th><th>knots</"
        "th><th>seams</th>"
        "<th>worst</th><th>worst place</th><th>levels</th></tr>\n";
    for (const auto& w : a.wires) {
      const ContinuityCounts n = counts(a, w.places);
      const auto worst = worst_place(a, w.places);
      const int g = worst ? a.places[*worst].joint.G : 3;
      out += fmt::format(
          "<tr><td "
          "class=\"name\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td "
          "class=\"g {}\">{}</td>"
          "<td>{}</td><td>{}</td></tr>\n",
          esc(w.name), w.closed ? "closed" : "open", w.curves.size(), n.joints, n.knots, n.seams,
          worst ? level_class(g) : "", worst ? level_name(g) : std::string("&#8211;"),
          worst ? fmt::format("#{} {}", rank[*worst], esc(page_place_name(a, a.places[*worst])))
                : std::string(),
          level_chips(n));
    }
    out += "</table>\n";
  }
  const std::string id = fmt::format("f{}", file_index);
  if (panels.size() + left_out > 1) {
    Panel overview{"every curve", {}, {}, order};
    for (std::size_t c = 0; c < a.names.size(); ++c) overview.curves.push_back(c);
    std::string caption;
    const std::string views = views_html(fc, a, overview, rank, false, false, id + "-all",
                                         o.overview_height_px, doc.units, o, caption);
    out +=
        "<div class=\"panel\">\n<h3>Every curve</h3>\n<p class=\"caption\">The places coloured by "
        "the G they reach, "
        "joints large and labelled by their rank in the table; " +
        caption + ".</p>\n" + views + "</div>\n";
  }
  for (std::size_t k = 0; k < panels.size(); ++k) {
    std::string caption;
    const std::string views =
        views_html(fc, a, panels[k], rank, true, true, fmt::format("{}-p{}", id, k),
                   o.panel_height_px, doc.units, o, caption);
    out += "<div class=\"panel\">\n<h3>" + esc(panels[k].heading) + "</h3>\n<p class=\"summary\">" +
           panels[k].summary + "</p>\n<p class=\"caption\">" + caption + ".</p>\n" + views +
           "</div>\n";
  }
  if (left_out > 0)
    out += fmt::format(
        "<p class=\"caption\">{} more wires and curves, whose worst places are better, are drawn "
        "in the "
        "overview only; their places are in the table.</p>\n",
        left_out);
  out += "<h3>Every place, worst first</h3>\n<div class=\"scroll\">\n<table class=\"places\">\n" +
         place_header(doc.units);
  for (std::size_t r = 0; r < order.size(); ++r)
    out += place_row(a, a.places[order[r]], r + 1, wire_of[order[r]]);
  out += "</table>\n</div>\n</section>\n";
  return out;
}

// The page's style sheet; the drawings' own rules for the marks and combs too (inline, every
// <svg>'s style sheet is the page's).
const char* const page_css =
    R"(body { font: 14px/1.45 system-ui, "DejaVu Sans", sans-serif; color: #263238; margin: 0; background: #f5f7f8; }
main { max-width: 1280px; margin: 0 auto; padding: 16px 20px 40px; }
h1 { font-size: 24px; margin: 8px 0 4px; }
h2 { font-size: 19px; margin: 28px 0 6px; padding-top: 12px; border-top: 2px solid #cfd8dc; font-family: monospace; }
h3 { font-size: 16px; margin: 18px 0 4px; }
p { margin: 4px 0; }
.caption { color: #607d8b; font-size: 12.5px; }
.panel { background: #ffffff; border: 1px solid #dfe5e8; border-radius: 6px; padding: 8px 12px 10px; margin: 12px 0; }
.views svg { display: block; max-width: 100%; height: auto; margin: 6px auto 0; }
.scroll { overflow-x: auto; }
.view { display: none; }
.views > .view:only-child { display: block; }
.v-xz:checked ~ .view-xz, .v-yz:checked ~ .view-yz, .v-xy:checked ~ .view-xy, .v-iso:checked ~ .view-iso { display: block; }
.views > input { position: absolute; opacity: 0; width: 0; height: 0; }
.views > label { display: inline-block; padding: 2px 10px; margin: 4px 4px 0 0; border: 1px solid #90a4ae; border-radius: 4px; cursor: pointer; font-size: 12.5px; background: #eceff1; }
.views > input:checked + label { background: #37474f; color: #ffffff; border-color: #37474f; }
.views > input:focus-visible + label { outline: 2px solid #0277bd; }
table { border-collapse: collapse; margin: 6px 0; font-size: 12.5px; background: #ffffff; }
th, td { border: 1px solid #dfe5e8; padding: 2px 7px; text-align: right; white-space: nowrap; }
th { background: #eceff1; }
th.text { text-align: left; }
td.name, td.reason, table.wires td, table.wires th, td.text { text-align: left; }
td.name { font-family: monospace; }
td.reason { white-space: normal; min-width: 150px; max-width: 260px; }
tr.lv0 td.g, tr.lv1 td.g, tr.lv2 td.g, tr.lv3 td.g, tr.lvgap td.g, td.g { font-weight: bold; }
.chip { display: inline-block; padding: 0 7px; border-radius: 9px; font-size: 12.5px; font-weight: bold; }
.chip.lv3, td.lv3, tr.lv3 td.g { background: #c8e6c9; color: #1b5e20; }
.chip.lv2, td.lv2, tr.lv2 td.g { background: #bbdefb; color: #0d47a1; }
.chip.lv1, td.lv1, tr.lv1 td.g { background: #ffe0b2; color: #8a4b00; }
.chip.lv0, td.lv0, tr.lv0 td.g { background: #ffcdd2; color: #b71c1c; }
.chip.lvgap, td.lvgap, tr.lvgap td.g { background: #4a148c; color: #ffffff; }
.legend { display: flex; flex-wrap: wrap; gap: 4px 18px; align-items: center; margin: 8px 0; padding: 8px 12px; background: #ffffff; border: 1px solid #dfe5e8; border-radius: 6px; font-size: 12.5px; }
.legend svg { vertical-align: middle; }
polyline.curve { stroke: #263238; }
polyline.envelope { stroke: #7986cb; stroke-width: 1px; }
path.tooth { stroke: #c5cae9; }
path.tooth-clipped { stroke: #ffcc80; }
circle.mark { stroke: #ffffff; stroke-width: 1px; }
circle.lv3 { fill: #2e7d32; }
circle.lv2 { fill: #0277bd; }
circle.lv1 { fill: #ef9a00; }
circle.lv0 { fill: #d32f2f; }
circle.lvgap { fill: #4a148c; stroke: #ff6f00; stroke-width: 2px; }
text.name { font-style: italic; fill: #546e7a; }
text.label { font-weight: bold; }
)";

std::string dot(const char* level) {
  return fmt::format(
      "<svg width=\"14\" height=\"14\" viewBox=\"0 0 14 14\"><circle class=\"mark {}\" cx=\"7\" "
      "cy=\"7\" r=\"5\"/></svg>",
      level);
}

std::string legend() {
  std::string out = "<div class=\"legend\">";
  out += dot("lv3") + " G3: tangent, curvature and its rate agree";
  out += dot("lv2") + " G2: tangent and curvature";
  out += dot("lv1") + " G1: tangent only";
  out += dot("lv0") + " G0: a corner";
  out += dot("lvgap") + " gap: the ends do not meet";
  out += "<span>large dots: joints; small: knots; #N: rank in the table (1 is the worst)</span>";
  out +=
      "<span><svg width=\"34\" height=\"14\" viewBox=\"0 0 34 14\"><path class=\"tooth\" d=\"M4,13 "
      "L4,3 M10,13 L10,5 "
      "M16,13 L16,6 M22,13 L22,5 M28,13 L28,3\"/><polyline class=\"envelope\" fill=\"none\" "
      "points=\"4,3 10,5 16,6 22,5 28,3\"/></svg> curvature comb: teeth away from the centre of "
      "curvature, as long "
      "as curvature &#215; scale (clipped ones orange); its envelope steps at a G2 break and kinks "
      "at a G3 break</span>";
  return out + "</div>\n";
}

}  // namespace

std::string html_report(const std::vector<AnalysedFile>& files, const HtmlReportOptions& o) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n";
  std::string short_names;
  for (const auto& f : files)
    short_names +=
        (short_names.empty() ? ": " : ", ") + std::filesystem::path(f.file).filename().string();
  out += "<title>" + esc(o.title + short_names) + "</title>\n<style>\n" + page_css +
         "</style>\n</head>\n<body>\n<main>\n";
  out += "<h1>" + esc(o.title) + "</h1>\n";
  std::string names;
  for (const auto& f : files) names += (names.empty() ? "" : ", ") + esc(f.file);
  out += fmt::format(
      "<p>{}: {}. The continuity at every wire joint, interior knot and seam, measured from "
      "one-sided "
      "derivatives (C0..C3, G0..G3); the places are coloured by the G they reach.</p>\n",
      plural(files.size(), "file"), names);
  out += legend();
  for (std::size_t i = 0; i < files.size(); ++i) {
    try {
      out += std::visit([&](const auto& doc) { return file_section(files[i], doc, i, o); },
                        files[i].document);
    } catch (const Error& e) {
      throw Error(files[i].file + ": " + e.what());
    }
  }
  return out + "</main>\n</body>\n</html>\n";
}

}  // namespace castel::cli
