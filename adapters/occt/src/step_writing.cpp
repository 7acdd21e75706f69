// STEP: OCCT translates the shapes (STEPControl_Writer, GeometricCurveSet); castel names the
// curves, adds each wire as a COMPOSITE_CURVE, and sends the model itself through
// StepData_StepWriter with exact reals, as StepSelect_WorkLibrary::WriteFile does.
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <StepData_Protocol.hxx>
#include <StepData_StepModel.hxx>
#include <StepData_StepWriter.hxx>
#include <StepGeom_BSplineCurve.hxx>
#include <StepGeom_CompositeCurve.hxx>
#include <StepGeom_CompositeCurveSegment.hxx>
#include <StepGeom_HArray1OfCompositeCurveSegment.hxx>
#include <StepGeom_TrimmedCurve.hxx>
#include <StepShape_GeometricCurveSet.hxx>
#include <StepShape_HArray1OfGeometricSetSelect.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <XSControl_WorkSession.hxx>

#include <fstream>
#include <string>
#include <vector>

#include "castel/error.hpp"
#include "exact_real_writing.hpp"
#include "occt_guard.hpp"
#include "shape_writing.hpp"

namespace castel::occt::detail {
namespace {

// The GEOMETRIC_CURVE_SET OCCT made of the compound.
Handle(StepShape_GeometricCurveSet) curve_set(const Handle(StepData_StepModel)& model) {
  Handle(StepShape_GeometricCurveSet) set;
  for (Standard_Integer i = 1; i <= model->NbEntities() && set.IsNull(); ++i)
    set = Handle(StepShape_GeometricCurveSet)::DownCast(model->Value(i));
  if (set.IsNull() || set->Elements().IsNull()) throw Error("OCCT wrote no GEOMETRIC_CURVE_SET");
  return set;
}

// The TRIMMED_CURVE of each edge. TopoDSToStep_WireframeBuilder explores the compound in
// order and writes each edge once: the set's elements are the edges, in order (the shape
// healing before the transfer copies the shapes, so the FinderProcess has no map from
// castel's edges).
std::vector<Handle(StepGeom_TrimmedCurve)> edge_curves(const DocumentShapes& s,
                                                       const Handle(StepShape_GeometricCurveSet)& set) {
  const auto elements = set->Elements();
  if (elements->Length() != static_cast<Standard_Integer>(s.edges.size()))
    throw Error("OCCT wrote " + std::to_string(elements->Length()) + " curves for " +
                std::to_string(s.edges.size()) + " edges");
  std::vector<Handle(StepGeom_TrimmedCurve)> curves;
  for (Standard_Integer i = elements->Lower(); i <= elements->Upper(); ++i) {
    curves.push_back(Handle(StepGeom_TrimmedCurve)::DownCast(elements->Value(i).Curve()));
    if (curves.back().IsNull())
      throw Error(s.labels[curves.size() - 1] + ": OCCT wrote no TRIMMED_CURVE for it");
  }
  return curves;
}

// Each wire as a COMPOSITE_CURVE of its edges' trimmed curves with their sense, in the curve
// set in place of those curves: STEP's GeometricCurveSet translation keeps only the edges.
void add_composite_curves(const DocumentShapes& s, const Handle(StepData_StepModel)& model,
                          const Handle(StepData_Protocol)& protocol,
                          const Handle(StepShape_GeometricCurveSet)& set,
                          const std::vector<Handle(StepGeom_TrimmedCurve)>& curves, const TopLevel& top) {
  if (s.wires.empty()) return;
  std::vector<Handle(StepGeom_CompositeCurve)> composites(s.wires.size());
  for (std::size_t w = 0; w < s.wires.size(); ++w) {
    const auto& cs = s.wire_curves[w];
    if (cs.empty()) continue;
    auto segments = new StepGeom_HArray1OfCompositeCurveSegment(1, static_cast<Standard_Integer>(cs.size()));
    for (std::size_t k = 0; k < cs.size(); ++k) {
      // Continuous where this edge's end vertex is the next one's start vertex (the last
      // edge's next is the first: continuous when the wire closes).
      const std::size_t next = (k + 1) % cs.size();
      const TopoDS_Edge e = wire_edge(s, w, k), f = wire_edge(s, w, next);
      const bool joined = TopExp::LastVertex(e, Standard_True).IsSame(TopExp::FirstVertex(f, Standard_True));
      Handle(StepGeom_CompositeCurveSegment) segment = new StepGeom_CompositeCurveSegment;
      segment->Init(joined ? StepGeom_tcContinuous : StepGeom_tcDiscontinuous,
                    !s.wire_reversed[w][k], curves[cs[k]]);
      segments->SetValue(static_cast<Standard_Integer>(k) + 1, segment);
    }
    Handle(StepGeom_CompositeCurve) composite = new StepGeom_CompositeCurve;
    composite->Init(new TCollection_HAsciiString(s.wire_names[w].c_str()), segments, StepData_LFalse);
    composites[w] = composite;
  }
  // The set lists each curve once: inside its wire's composite curve, else by itself.
  const auto& items = top.items;
  auto elements = new StepShape_HArray1OfGeometricSetSelect(1, static_cast<Standard_Integer>(items.size()));
  Standard_Integer j = 1;
  for (const auto& item : items) {
    StepShape_GeometricSetSelect select;
    if (item.wire) {
      select.SetValue(composites[item.index]);
      model->AddWithRefs(composites[item.index], protocol);
    } else {
      select.SetValue(curves[item.index]);
    }
    elements->SetValue(j++, select);
  }
  set->SetElements(elements);
}

}  // namespace

std::vector<std::string> write_step(const std::string& path, const DocumentShapes& s) {
  const LengthUnit unit = unit_of(s, path);
  const TopLevel top = top_level(s, "STEP");
  guarded((path + ": STEP").c_str(), [&] {
    STEPControl_Writer writer;  // initialises the STEP statics
    const StaticSetting step_unit("write.step.unit", unit.occt);
    const StaticSetting session_unit("xstep.cascade.unit", unit.occt);  // so that OCCT does not scale
    const StaticSetting one_set("write.step.assembly", "Off");  // Auto: one product per edge
    // The model read write.step.unit when the writer made it: both its units set here.
    writer.Model()->SetLocalLengthUnit(unit.millimetres);
    writer.Model()->SetWriteLengthUnit(unit.millimetres);
    if (writer.Transfer(s.compound, STEPControl_GeometricCurveSet) != IFSelect_RetDone)
      throw Error(path + ": OCCT could not translate the curves to STEP");
    const Handle(StepData_StepModel) model = writer.Model();
    const Handle(StepData_Protocol) protocol = Handle(StepData_Protocol)::DownCast(writer.WS()->Protocol());
    if (model.IsNull() || protocol.IsNull()) throw Error(path + ": OCCT's STEP session has no model");
    const auto set = curve_set(model);
    const auto curves = edge_curves(s, set);
    for (std::size_t i = 0; i < s.edges.size(); ++i) {
      if (!s.names[i].empty()) curves[i]->SetName(new TCollection_HAsciiString(s.names[i].c_str()));
      // closed_curve is "for information only" (ISO 10303-42), but OCCT's reader makes a
      // closed curve that says .T. periodic, dropping a pole and rebuilding the knots outside
      // the period (StepToGeom::MakeBSplineCurve): every curve says .F. so that it reads back
      // as written, a periodic one in its unwrapped form, which castel's reader recognises.
      const auto basis = Handle(StepGeom_BSplineCurve)::DownCast(curves[i]->BasisCurve());
      if (!basis.IsNull()) basis->SetClosedCurve(StepData_LFalse);
    }
    add_composite_curves(s, model, protocol, set, curves, top);

    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot be opened for writing");
    StepData_StepWriter sw(model);
    set_exact_reals(sw.FloatWriter());
    sw.SendModel(protocol);
    if (!sw.Print(out)) throw Error(path + ": OCCT's STEP writer failed");
    out.flush();
    if (!out) throw Error(path + ": writing failed");
  });
  return top.notes;
}

}  // namespace castel::occt::detail
