#include "document_continuity.hpp"

#include <algorithm>

#include "castel/canonical_conversion.hpp"
#include "castel/curve_continuity.hpp"
#include "castel/error.hpp"
#include "castel/length_units.hpp"

namespace castel::cli {

template <int D>
DocumentContinuity document_continuity(const DocumentOf<D>& doc, const ContinuityTolerances& tol) {
  DocumentContinuity out;
  std::vector<BSpline<D>> curves;
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    curves.push_back(as_bspline(doc.curves[i].curve).curve);
    out.names.push_back(doc.curves[i].name.empty() ? std::to_string(i) : doc.curves[i].name);
  }
  std::vector<std::vector<std::size_t>> places_of_curve(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    for (const auto& k : knot_continuity(curves[i], tol)) {
      places_of_curve[i].push_back(out.places.size());
      out.places.push_back({"knot", 0, {i}, {k.t}, coordinates(curves[i].evaluate(k.t)), k.multiplicity, k.joint});
    }
    if (const auto s = seam_continuity(curves[i], tol)) {
      const Domain d = curves[i].domain();
      places_of_curve[i].push_back(out.places.size());
      out.places.push_back({"seam", 0, {i}, {d.last, d.first}, coordinates(curves[i].evaluate(d.first)), 0, *s});
    }
  }
  const auto chains = doc.resolve_wires();
  for (std::size_t w = 0; w < chains.size(); ++w) {
    const auto& idx = chains[w];
    const auto& rev = doc.wires[w].reversed;
    std::vector<ChainLink<D>> links;
    for (std::size_t i = 0; i < idx.size(); ++i) links.push_back({&curves[idx[i]], !rev.empty() && rev[i]});
    const bool closed = doc.wires[w].closed.value_or(chain_ends_meet(links, tol.position));
    WireContinuity wire{doc.wires[w].name.empty() ? std::to_string(w) : doc.wires[w].name, idx, closed, {}};
    // One curve: its seam, when it has one, is the closing place (not measured twice).
    const bool seam_closes = idx.size() == 1 && std::any_of(places_of_curve[idx[0]].begin(), places_of_curve[idx[0]].end(),
                                                            [&](std::size_t p) { return out.places[p].kind == "seam"; });
    const auto joints = chain_continuity(links, closed && !seam_closes, tol);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const std::size_t a = j, b = (j + 1) % idx.size();
      const double ta = end_parameter(links[a], true), tb = end_parameter(links[b], false);
      wire.places.push_back(out.places.size());
      out.places.push_back({"joint", w, {idx[a], idx[b]}, {ta, tb}, coordinates(links[b].curve->evaluate(tb)), 0, joints[j]});
    }
    std::vector<bool> counted(curves.size(), false);  // a curve used twice in the wire counts once
    for (std::size_t i : idx)
      if (!counted[i]) {
        counted[i] = true;
        wire.places.insert(wire.places.end(), places_of_curve[i].begin(), places_of_curve[i].end());
      }
    out.wires.push_back(std::move(wire));
  }
  return out;
}

bool worse(const Place& a, const Place& b) {
  if (a.joint.G != b.joint.G) return a.joint.G < b.joint.G;
  if (a.joint.angle_deg != b.joint.angle_deg) return a.joint.angle_deg > b.joint.angle_deg;
  return a.joint.curvature_vector_rel > b.joint.curvature_vector_rel;
}

double position_in_document_units(double position, const std::string& tolerance_units,
                                  const std::string& document_units, const std::string& file) {
  if (tolerance_units == "file") return position;
  const auto from = find_length_unit(tolerance_units);
  if (!from) throw Error("--tol-units: '" + tolerance_units + "' is no length unit castel knows; `castel analyze --help` lists them");
  const auto to = find_length_unit(document_units);
  if (!to)
    throw Error(file + ": units: '" + document_units +
                "' is no length unit castel knows; give --tol-units file to take the tolerances in its own unit, "
                "or set the file's unit to one of those `castel analyze --help` lists");
  return position * (from->millimetres / to->millimetres);
}

template DocumentContinuity document_continuity<2>(const DocumentOf<2>&, const ContinuityTolerances&);
template DocumentContinuity document_continuity<3>(const DocumentOf<3>&, const ContinuityTolerances&);

}  // namespace castel::cli
