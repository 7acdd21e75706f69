#include "svg_drawing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "castel/error.hpp"

namespace castel::cli {

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

std::string escaped(const std::string& text) { return xml_escaped(text); }

// Ten digits: far below a page pixel at any zoom a viewer offers, and half the size of 17.
std::string number(double x) { return fmt::format("{:.10g}", x); }

// The page is y down: a model point at (x, y) is drawn at (x, -y) (+ 0 turns -0 into 0).
double flipped(double y) { return -y + 0.0; }
std::string page(const PagePoint& p) { return fmt::format("{:.10g},{:.10g}", p.x, flipped(p.y)); }

}  // namespace

View parse_view(const std::string& name) {
  if (name == "xy") return View::xy;
  if (name == "xz") return View::xz;
  if (name == "yz") return View::yz;
  if (name == "iso") return View::iso;
  throw Error("--view: '" + name + "' is not a view: give xy, xz, yz or iso");
}

const char* view_name(View view) {
  switch (view) {
    case View::xy: return "xy";
    case View::xz: return "xz";
    case View::yz: return "yz";
    case View::iso: return "iso";
  }
  return "xy";
}

PagePoint project(const Vec<3>& p, View view) {
  switch (view) {
    case View::xy: return {p[0], p[1]};
    case View::xz: return {p[0], p[2]};
    case View::yz: return {p[1], p[2]};
    case View::iso: break;
  }
  // Right (1, 1, 0) / sqrt 2 and up (-1, 1, 2) / sqrt 6: right x up = (1, -1, 1) / sqrt 3
  // points at the eye, so the view is right-handed; x and y go right as in the front and side views.
  return {(p[0] + p[1]) / std::sqrt(2.0), (2 * p[2] - p[0] + p[1]) / std::sqrt(6.0)};
}

PagePoint project(const Vec<2>& p, View view) {
  if (view != View::xy)
    throw Error(std::string("--view ") + view_name(view) + ": a planar document is drawn in its own plane (xy); leave --view out");
  return {p[0], p[1]};
}

View fitting_view(const std::vector<Vec<3>>& points) {
  if (points.empty()) return View::xy;
  Vec<3> lo = points.front(), hi = points.front();
  for (const auto& p : points)
    for (std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const auto flat = [&](std::size_t k) { return hi[k] - lo[k] <= 1e-12 * extent; };
  if (flat(2)) return View::xy;
  if (flat(1)) return View::xz;
  if (flat(0)) return View::yz;
  return View::iso;
}

std::string svg_drawing(const Drawing& drawing, const SvgOptions& o) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  const auto extend = [&](const PagePoint& p) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  };
  for (const auto& l : drawing.polylines)
    for (const auto& p : l.points) extend(p);
  for (const auto& m : drawing.marks) extend(m.at);
  for (const auto& s : drawing.segments)
    for (const auto& ab : s.segments) extend(ab[0]), extend(ab[1]);
  for (const auto& l : drawing.labels) extend(l.at);
  if (!(x0 <= x1)) x0 = y0 = 0, x1 = y1 = 1;  // nothing to draw
  double extent = std::max(x1 - x0, y1 - y0);
  if (!(extent > 0)) extent = std::max(1.0, std::max(std::fabs(x0), std::fabs(y0)));  // a single point
  const double margin = o.margin * extent;
  const double w = (x1 - x0) + 2 * margin, h = (y1 - y0) + 2 * margin;
  const double scale = std::min(o.max_width_px / w, o.max_height_px / h);  // page pixels per model unit
  const double radius = o.mark_px / scale;
  std::string out = fmt::format(
      "<svg{} width=\"{}\" height=\"{}\" viewBox=\"{} {} {} {}\">\n",
      o.standalone ? " xmlns=\"http://www.w3.org/2000/svg\"" : "", number(w * scale), number(h * scale),
      number(x0 - margin), number(-(y1 + margin)), number(w), number(h));
  if (!drawing.title.empty()) out += "<title>" + escaped(drawing.title) + "</title>\n";
  out += fmt::format(
      "<style>\n"
      "polyline {{ fill: none; stroke-width: {}px; stroke-linejoin: round; stroke-linecap: round; }}\n"
      ".curve {{ stroke: #1f5fa8; }}\n"
      ".wire {{ stroke: #2e7d32; }}\n"
      "circle.vertex {{ fill: #1f5fa8; }}\n"
      "circle.forced {{ fill: #c62828; }}\n"
      "circle.gap {{ fill: none; stroke: #ef6c00; stroke-width: {}px; }}\n",
      number(o.stroke_px), number(o.stroke_px));
  // Only page sizes in the style sheet: inline in HTML, every <svg>'s style sheet applies to
  // the whole page. Sizes in model units (a label's) are attributes.
  if (!drawing.segments.empty()) out += "path { fill: none; stroke-width: 1px; }\n";
  if (!drawing.labels.empty())
    out += "text { font-family: sans-serif; fill: #263238; stroke: #ffffff; paint-order: stroke; "
           "stroke-linejoin: round; }\n";
  out += o.css + "</style>\n";
  for (const auto& s : drawing.segments) {
    out += "<path class=\"" + escaped(s.style) + "\" vector-effect=\"non-scaling-stroke\" d=\"";
    for (std::size_t i = 0; i < s.segments.size(); ++i)
      out += (i > 0 ? " M" : "M") + page(s.segments[i][0]) + " L" + page(s.segments[i][1]);
    out += "\"/>\n";
  }
  for (const auto& l : drawing.polylines) {
    out += "<polyline class=\"" + escaped(l.style) + "\" vector-effect=\"non-scaling-stroke\" points=\"";
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      if (i > 0) out += ' ';
      out += page(l.points[i]);
    }
    out += "\">";
    if (!l.title.empty()) out += "<title>" + escaped(l.title) + "</title>";
    out += "</polyline>\n";
  }
  for (const auto& m : drawing.marks) {
    out += fmt::format("<circle class=\"{}\" vector-effect=\"non-scaling-stroke\" cx=\"{}\" cy=\"{}\" r=\"{}\">",
                       escaped(m.style), number(m.at.x), number(flipped(m.at.y)), number(m.size * radius));
    if (!m.title.empty()) out += "<title>" + escaped(m.title) + "</title>";
    out += "</circle>\n";
  }
  if (!drawing.labels.empty())
    out += fmt::format("<g font-size=\"{}\" stroke-width=\"{}\">\n", number(o.label_px / scale), number(3 / scale));
  for (const auto& l : drawing.labels) {
    const double offset = 1.6 * radius;  // clear of a mark of the default size
    out += fmt::format("<text class=\"{}\" x=\"{}\" y=\"{}\">{}</text>\n", escaped(l.style), number(l.at.x + offset),
                       number(flipped(l.at.y + offset)), escaped(l.text));
  }
  if (!drawing.labels.empty()) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace castel::cli
