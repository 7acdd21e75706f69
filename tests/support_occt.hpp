// Helpers shared by the OCCT test suites: bit-for-bit comparison of B-splines and OCCT's
// one-sided derivatives on a chosen knot span.
#pragma once

#include <BRepAdaptor_Curve.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_BSplineCurve.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <array>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "castel/bspline.hpp"
#include "castel/format.hpp"
#include "castel/occt/model.hpp"

namespace castel::test {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// "" when a and b have the same degree, periodicity and every knot, pole and weight bit
/// for bit; else the first difference, e.g. "poles[3][1]: 0.5 against 0.50000000000000011".
template <int D>
std::string bit_difference(const BSpline<D>& a, const BSpline<D>& b) {
  if (a.degree() != b.degree())
    return "degree: " + std::to_string(a.degree()) + " against " + std::to_string(b.degree());
  if (a.is_periodic() != b.is_periodic()) return "periodic: differs";
  const auto values = [](const std::string& what, const std::vector<double>& x,
                         const std::vector<double>& y) -> std::string {
    if (x.size() != y.size())
      return what + ": " + std::to_string(x.size()) + " values against " + std::to_string(y.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!same_bits(x[i], y[i]))
        return fmt_index(what, i) + ": " + fmt_number(x[i]) + " against " + fmt_number(y[i]);
    return "";
  };
  if (auto d = values("knots", a.knots(), b.knots()); !d.empty()) return d;
  if (auto d = values("weights", a.weights(), b.weights()); !d.empty()) return d;
  if (a.poles().size() != b.poles().size())
    return "poles: " + std::to_string(a.poles().size()) + " against " + std::to_string(b.poles().size());
  for (std::size_t i = 0; i < a.poles().size(); ++i)
    for (std::size_t j = 0; j < static_cast<std::size_t>(D); ++j)
      if (!same_bits(a.poles()[i][j], b.poles()[i][j]))
        return fmt_index(fmt_index("poles", i), j) + ": " + fmt_number(a.poles()[i][j]) + " against " +
               fmt_number(b.poles()[i][j]);
  return "";
}

/// OCCT's point and first three derivatives at t on the span between its distinct knots
/// `from` and `from + 1` (Geom_BSplineCurve::LocalD3): at a knot, the one-sided limit from
/// that span, where D0..D3 would give the right-hand one (occt-cgal.md §1.1).
inline std::array<Vec3, 4> occt_local_d3(const Handle(Geom_BSplineCurve)& g, double t, int from) {
  gp_Pnt p;
  gp_Vec v1, v2, v3;
  g->LocalD3(t, from, from + 1, p, v1, v2, v3);
  const auto vec = [](const gp_XYZ& x) { return Vec3{{x.X(), x.Y(), x.Z()}}; };
  return {vec(p.XYZ()), vec(v1.XYZ()), vec(v2.XYZ()), vec(v3.XYZ())};
}

// OCCT's own reading and exploration of a file, with its defaults (healing on) except where
// castel reads differently on purpose: IGES B-splines kept whole, and coordinates in the
// file's unit, not scaled to millimetres (healing's tolerances are in model units, so the
// scale changes what it does).
struct Exploration {
  TopoDS_Shape shape;
  int faces = 0, edges = 0, wires = 0, degenerated = 0, without_curve = 0, bspline_edges = 0;
  TopTools_IndexedMapOfShape edge_map;
};

inline void require(bool ok) {
  if (!ok) throw std::runtime_error("OCCT's own reader failed on a file castel read");
}

inline Exploration explore(const std::filesystem::path& file, double unit_mm) {
  Exploration x;
  const occt::FileFormat format = occt::file_format(file.string());
  if (format == occt::FileFormat::step) {
    STEPControl_Reader r;
    require(r.ReadFile(file.c_str()) == IFSelect_RetDone);
    r.SetSystemLengthUnit(unit_mm);
    r.TransferRoots();
    x.shape = r.OneShape();
  } else if (format == occt::FileFormat::iges) {
    IGESControl_Reader r;
    Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
    require(r.ReadFile(file.c_str()) == IFSelect_RetDone);
    r.IGESModel()->ChangeGlobalSection().SetCascadeUnit(unit_mm);
    r.TransferRoots();
    x.shape = r.OneShape();
    Interface_Static::SetIVal("read.iges.bspline.continuity", 1);
  } else {
    BRep_Builder b;
    require(BRepTools::Read(x.shape, file.c_str(), b));
  }
  TopTools_IndexedMapOfShape faces, wires;
  TopExp::MapShapes(x.shape, TopAbs_FACE, faces);
  TopExp::MapShapes(x.shape, TopAbs_WIRE, wires);
  TopExp::MapShapes(x.shape, TopAbs_EDGE, x.edge_map);
  x.faces = faces.Extent();
  x.wires = wires.Extent();
  x.edges = x.edge_map.Extent();
  for (int i = 1; i <= x.edges; ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(x.edge_map(i));
    Standard_Real f, l;
    if (BRep_Tool::Degenerated(e))
      ++x.degenerated;
    else if (BRep_Tool::Curve(e, f, l).IsNull())
      ++x.without_curve;
    else if (BRepAdaptor_Curve(e).GetType() == GeomAbs_BSplineCurve)
      ++x.bspline_edges;
  }
  return x;
}

}  // namespace castel::test
