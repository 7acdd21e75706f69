#include "continuity_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace castel::draw {

namespace {

using cli::DocumentContinuity;
using cli::Place;
using cli::WireContinuity;

std::string level(int g, char kind) { return g < 0 ? std::string("none") : fmt::format("{}{}", kind, g); }

std::string plural(std::size_t n, const char* what) { return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"); }

std::string place_name(const DocumentContinuity& a, const Place& p, bool with_wire = true) {
  if (p.kind == "joint")
    return fmt::format("joint {} -> {}{}", a.names[p.curves[0]], a.names[p.curves[1]],
                       with_wire ? " (wire " + a.wires[p.wire].name + ")" : std::string());
  if (p.kind == "knot") return fmt::format("knot {} t={:.6g} (m={})", a.names[p.curves[0]], p.t[0], p.multiplicity);
  return fmt::format("seam {}", a.names[p.curves[0]]);
}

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
  std::size_t by_level[5] = {0, 0, 0, 0, 0};  // none (a gap), G0..G3
  std::size_t joints = 0, knots = 0, seams = 0;
  void add(const Place& p) {
    ++by_level[p.joint.G + 1];
    (p.kind == "joint" ? joints : p.kind == "knot" ? knots : seams) += 1;
  }
  std::string levels() const {
    return fmt::format("G3 {}, G2 {}, G1 {}, G0 {}, gaps {}", by_level[4], by_level[3], by_level[2], by_level[1],
                       by_level[0]);
  }
};

Counts counts(const DocumentContinuity& a, const std::vector<std::size_t>& places) {
  Counts c;
  for (std::size_t i : places) c.add(a.places[i]);
  return c;
}

std::optional<std::size_t> worst_of(const DocumentContinuity& a, const std::vector<std::size_t>& places) {
  if (places.empty()) return std::nullopt;
  return *std::min_element(places.begin(), places.end(),
                           [&](std::size_t x, std::size_t y) { return cli::worse(a.places[x], a.places[y]); });
}

std::string wire_line(const DocumentContinuity& a, const WireContinuity& w) {
  const auto worst = worst_of(a, w.places);
  const Counts c = counts(a, w.places);
  return fmt::format("  {:<4} wire {}: {}, {}; {}, {}, {}: {}{}\n",
                     worst ? level(a.places[*worst].joint.G, 'G') : std::string("-"), w.name,
                     w.closed ? "closed" : "open", plural(w.curves.size(), "curve"), plural(c.joints, "joint"),
                     plural(c.knots, "knot"), plural(c.seams, "seam"), c.levels(),
                     worst ? "; worst " + place_name(a, a.places[*worst], false) : std::string());
}

std::vector<std::size_t> all_places(const DocumentContinuity& a) {
  std::vector<std::size_t> order(a.places.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  return order;
}

}  // namespace

std::string continuity_table(const std::string& title, const DocumentContinuity& a, const ContinuityTolerances& tol,
                             const std::string& units, std::optional<std::size_t> worst) {
  std::vector<std::size_t> order = all_places(a);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return cli::worse(a.places[x], a.places[y]); });
  std::vector<std::size_t> wires(a.wires.size());
  for (std::size_t i = 0; i < wires.size(); ++i) wires[i] = i;
  // By their worst places; a wire without any (one open curve without knots) last.
  std::stable_sort(wires.begin(), wires.end(), [&](std::size_t x, std::size_t y) {
    const auto px = worst_of(a, a.wires[x].places), py = worst_of(a, a.wires[y].places);
    return px && (!py || cli::worse(a.places[*px], a.places[*py]));
  });
  const Counts all = counts(a, order);
  std::string text = fmt::format("{}: {} ({}, {}, {}): {}\n", title, plural(order.size(), "place"),
                                 plural(all.joints, "joint"), plural(all.knots, "knot"), plural(all.seams, "seam"),
                                 all.levels());
  text += fmt::format("  tolerances: position {:.3g} {}, angle {:.3g} deg, curvature {:.3g}%, derivatives {:.3g}\n",
                      tol.position, units, tol.angle_deg, 100 * tol.curvature, tol.derivative);
  const std::size_t shown = std::min(order.size(), worst.value_or(order.size()));
  if (shown > 0) text += table_header;
  for (std::size_t i = 0; i < shown; ++i) text += text_line(a, a.places[order[i]]);
  if (shown > 0 && shown < order.size()) text += fmt::format("  ... and {} better places\n", order.size() - shown);
  const std::size_t shown_wires = std::min(wires.size(), worst.value_or(wires.size()));
  if (shown_wires > 0) text += fmt::format("  {}, worst first:\n", plural(wires.size(), "wire"));
  for (std::size_t i = 0; i < shown_wires; ++i) text += wire_line(a, a.wires[wires[i]]);
  if (shown_wires > 0 && shown_wires < wires.size())
    text += fmt::format("  ... and {} better wires\n", wires.size() - shown_wires);
  return text;
}

std::string worst_place_line(const DocumentContinuity& a) {
  const auto worst = worst_of(a, all_places(a));
  if (!worst) return "worst: none (no joint, interior knot or seam)\n";
  const Place& p = a.places[*worst];
  return fmt::format("worst: {} {} {}{}{}\n", level(p.joint.G, 'G'), level(p.joint.C, 'C'), place_name(a, p),
                     p.joint.reason.empty() ? "" : ": ", p.joint.reason);
}

}  // namespace castel::draw
