#include "shape_writing.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <Precision.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <gp_Pnt.hxx>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "castel/bspline_decomposition.hpp"
#include "castel/canonical_conversion.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "exact_real_writing.hpp"
#include "occt_guard.hpp"

namespace castel::occt::detail {
namespace {

template <int D>
std::vector<Vec<3>> lifted(const std::vector<Vec<D>>& poles) {
  std::vector<Vec<3>> out;
  out.reserve(poles.size());
  for (const auto& p : poles) {
    Vec<3> q{};  // z = 0 for 2D curves
    for (int k = 0; k < D; ++k) q[k] = p[k];
    out.push_back(q);
  }
  return out;
}

template <int D>
BSpline<3> lifted(const BSpline<D>& c) {
  return BSpline<3>(c.degree(), c.knots(), lifted(c.poles()), c.weights(), c.is_periodic());
}

// A Bezier curve is the B-spline on [0, 1] with both ends of multiplicity degree + 1: exact.
template <int D>
BSpline<3> as_bspline_3d(const Bezier<D>& c) {
  if (c.degree() < 1) throw Error("a Bezier curve of degree 0 (one point) has no edge");
  return lifted(to_bspline(c));
}

template <int D>
BSpline<3> as_bspline_3d(const BSpline<D>& c) { return lifted(c); }

// The barycentric interpolant through its Bezier form; as_bspline measures that error.
template <int D>
BSpline<3> as_bspline_3d(const Lagrange<D>& c) {
  return lifted(as_bspline(CanonicalCurve<D>(c)).curve);
}

std::string curve_label(std::size_t i, const std::string& name) {
  std::string s = fmt_index("curves", i);
  if (!name.empty()) s += " '" + name + "'";
  return s;
}

template <int D>
void add_curves(const DocumentOf<D>& doc, DocumentShapes& out) {
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const auto& dc = doc.curves[i];
    out.labels.push_back(curve_label(i, dc.name));
    out.names.push_back(dc.name);
    try {
      out.curves.push_back(std::visit([](const auto& c) { return as_bspline_3d(c); }, dc.curve));
      // OCCT's writers leave out an edge whose poles are all one point, without a word.
      const auto& poles = out.curves.back().poles();
      if (std::all_of(poles.begin(), poles.end(), [&](const Vec3& p) { return norm(p - poles[0]) <= Precision::Confusion(); }))
        throw Error("all its poles are within 1e-7 of one point: a curve of zero length makes no edge");
      // A periodic curve goes to OCCT unwrapped, as the unclamped curve it also is: OCCT's
      // periodic form rebuilds the knots outside the period (k +- period, an ulp off for most
      // values) and its STEP and IGES writers un-periodize through weighted poles; castel's
      // reader makes the unwrapped form periodic again (as_periodic), bit for bit.
      const BSpline<3>& c = out.curves.back();
      out.occt_curves.push_back(
          to_occt(c.is_periodic() ? BSpline<3>(c.degree(), c.knots(), c.poles(), c.weights(), false) : c));
    } catch (const Error& e) {
      throw Error(out.labels.back() + ": " + e.what());
    }
  }
  out.wire_curves = doc.resolve_wires();
  for (std::size_t w = 0; w < doc.wires.size(); ++w) {
    out.wire_names.push_back(doc.wires[w].name);
    std::vector<bool> reversed = doc.wires[w].reversed;
    reversed.resize(out.wire_curves[w].size(), false);
    out.wire_reversed.push_back(std::move(reversed));
  }
}

// Endpoints 2i (start) and 2i + 1 (end) of curve i, merged into shared vertices.
struct EndpointSets {
  std::vector<std::size_t> parent;
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

// Builds the edges so that the ends a wire runs from one curve into the next, and the two
// ends of a closed curve, are one vertex when they lie within BRepLib::Precision()
// (Precision::Confusion(), 1e-7 model units); the vertex sits at the first of its points,
// its tolerance covering all of them.
void build_edges(DocumentShapes& s) {
  const std::size_t n = s.curves.size();
  std::vector<gp_Pnt> ends(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = s.occt_curves[i];
    ends[2 * i] = c->Value(c->FirstParameter());
    ends[2 * i + 1] = c->Value(c->LastParameter());
  }
  const double precision = BRepLib::Precision();
  EndpointSets sets{std::vector<std::size_t>(2 * n)};
  std::iota(sets.parent.begin(), sets.parent.end(), std::size_t{0});
  auto near = [&](std::size_t a, std::size_t b) { return ends[a].Distance(ends[b]) <= precision; };
  for (std::size_t i = 0; i < n; ++i)
    if (near(2 * i, 2 * i + 1)) sets.join(2 * i, 2 * i + 1);
  for (std::size_t w = 0; w < s.wire_curves.size(); ++w) {
    const auto& cs = s.wire_curves[w];
    auto run_start = [&](std::size_t k) { return 2 * cs[k] + (s.wire_reversed[w][k] ? 1 : 0); };
    auto run_end = [&](std::size_t k) { return 2 * cs[k] + (s.wire_reversed[w][k] ? 0 : 1); };
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const std::size_t next = (k + 1) % cs.size();
      if (next == 0 && cs.size() < 2) break;
      if (near(run_end(k), run_start(next))) sets.join(run_end(k), run_start(next));
    }
  }
  std::vector<TopoDS_Vertex> vertex(2 * n);
  std::vector<double> tolerance(2 * n, precision);
  for (std::size_t a = 0; a < 2 * n; ++a) {
    const std::size_t r = sets.find(a);
    tolerance[r] = std::max(tolerance[r], ends[a].Distance(ends[r]) * (1 + 1e-9));
  }
  BRep_Builder builder;
  for (std::size_t a = 0; a < 2 * n; ++a) {
    const std::size_t r = sets.find(a);
    if (vertex[r].IsNull()) builder.MakeVertex(vertex[r], ends[r], tolerance[r]);
    vertex[a] = vertex[r];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = s.occt_curves[i];
    BRepBuilderAPI_MakeEdge make(c, vertex[2 * i], vertex[2 * i + 1], c->FirstParameter(),
                                 c->LastParameter());
    if (!make.IsDone())
      throw Error(s.labels[i] + ": OCCT cannot make an edge of it (BRepBuilderAPI_EdgeError " +
                  std::to_string(static_cast<int>(make.Error())) + ")");
    s.edges.push_back(make.Edge());
  }
}

void build_wires(DocumentShapes& s) {
  BRep_Builder builder;
  for (std::size_t w = 0; w < s.wire_curves.size(); ++w) {
    TopoDS_Wire wire;
    builder.MakeWire(wire);
    for (std::size_t k = 0; k < s.wire_curves[w].size(); ++k) builder.Add(wire, wire_edge(s, w, k));
    s.wires.push_back(wire);
  }
  builder.MakeCompound(s.compound);
  for (const auto& e : s.edges) builder.Add(s.compound, e);
  for (const auto& w : s.wires) builder.Add(s.compound, w);
}

void check_real(double x, const std::string& file, const std::string& label,
                const std::string& what) {
  if (!exactly_printable(x))
    throw Error(file + ": " + label + ": " + what + " = " + fmt_number(x) +
                " cannot be written exactly (OCCT prints it as " + printed_real(x) +
                "; a real below 1e-99 or from 1e100 in magnitude must read back from 16 digits)");
}

}  // namespace

TopLevel top_level(const DocumentShapes& s, const char* format) {
  const bool iges = std::string(format) == "IGES";
  TopLevel out;
  std::vector<std::size_t> owner(s.edges.size(), SIZE_MAX);  // the written wire holding each curve
  std::vector<std::vector<std::size_t>> wires_starting_at(s.edges.size());
  for (std::size_t w = 0; w < s.wire_curves.size(); ++w) {
    const auto& cs = s.wire_curves[w];
    if (cs.empty()) continue;
    // What the format's reader would not give back as it is: a second edge of a curve used
    // twice, a curve its composite-curve translation moves to close a gap, or, in IGES,
    // whose 102 entity has no sense flag, a reversed copy of a curve the wire runs reversed.
    std::string clash;
    for (std::size_t k = 0; k < cs.size() && clash.empty(); ++k) {
      if (owner[cs[k]] != SIZE_MAX)
        clash = s.labels[cs[k]] + " is in wires[" + std::to_string(owner[cs[k]]) +
                "] already, and the reader would make a second edge of it";
      else if (std::count(cs.begin(), cs.end(), cs[k]) > 1)
        clash = "it runs " + s.labels[cs[k]] + " twice, and the reader would make a second edge of it";
      else if (k + 1 < cs.size() &&
               !TopExp::LastVertex(wire_edge(s, w, k), Standard_True).IsSame(TopExp::FirstVertex(wire_edge(s, w, k + 1), Standard_True)))
        clash = s.labels[cs[k]] + " and " + s.labels[cs[k + 1]] +
                " do not meet (within 1e-7), and the reader would move them to close the gap";
      else if (iges && cs.size() == 1)
        clash = "it has one curve, and OCCT writes a one-edge wire as the edge alone";
      else if (iges && s.wire_reversed[w][k])
        clash = "it runs " + s.labels[cs[k]] + " reversed, and IGES keeps a reversed copy of it";
    }
    const std::string label = "wires[" + std::to_string(w) + "]" + (s.wire_names[w].empty() ? "" : " '" + s.wire_names[w] + "'");
    if (!clash.empty()) {
      out.notes.push_back(label + " is not written as a wire in " + format + " (its curves are): " + clash);
      continue;
    }
    for (std::size_t i : cs) owner[i] = w;
    wires_starting_at[*std::min_element(cs.begin(), cs.end())].push_back(w);
  }
  for (std::size_t i = 0; i < s.edges.size(); ++i) {
    if (owner[i] == SIZE_MAX) out.items.push_back({false, i});
    for (std::size_t w : wires_starting_at[i]) out.items.push_back({true, w});
  }
  return out;
}

TopoDS_Edge wire_edge(const DocumentShapes& s, std::size_t w, std::size_t k) {
  const TopoDS_Edge& e = s.edges[s.wire_curves[w][k]];
  return s.wire_reversed[w][k] ? TopoDS::Edge(e.Reversed()) : e;
}

DocumentShapes document_shapes(const Document& doc) {
  DocumentShapes s;
  std::visit(
      [&](const auto& d) {
        s.units = d.units;
        add_curves(d, s);
      },
      doc);
  guarded("to_occt_shape", [&] {
    build_edges(s);
    build_wires(s);
  });
  return s;
}

void check_exactly_printable(const DocumentShapes& s, const std::string& file) {
  for (std::size_t i = 0; i < s.curves.size(); ++i) {
    const auto& c = s.curves[i];
    for (std::size_t j = 0; j < c.poles().size(); ++j)
      for (int k = 0; k < 3; ++k)
        check_real(c.poles()[j][k], file, s.labels[i],
                   fmt_index("poles", j) + "[" + std::to_string(k) + "]");
    for (std::size_t j = 0; j < c.weights().size(); ++j)
      check_real(c.weights()[j], file, s.labels[i], fmt_index("weights", j));
    for (std::size_t j = 0; j < c.knots().size(); ++j)
      check_real(c.knots()[j], file, s.labels[i], fmt_index("knots", j));
    const auto& occt = s.occt_curves[i];
    for (const double t : {occt->FirstParameter(), occt->LastParameter()}) {
      const gp_Pnt p = occt->Value(t);
      for (int k = 1; k <= 3; ++k)
        check_real(p.Coord(k), file, s.labels[i],
                   "its end point's coordinate " + std::to_string(k - 1));
    }
  }
}

}  // namespace castel::occt::detail
