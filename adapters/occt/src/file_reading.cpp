#include "file_reading.hpp"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESBasic_Name.hxx>
#include <IGESGeom_BSplineCurve.hxx>
#include <IGESData_BasicEditor.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_EntityIterator.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Message_ProgressScope.hxx>
#include <Resource_Manager.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeProcess_Context.hxx>
#include <StepData_StepModel.hxx>
#include <StepGeom_CompositeCurve.hxx>
#include <StepGeom_CompositeCurveSegment.hxx>
#include <StepGeom_TrimmedCurve.hxx>
#include <StepRepr_RepresentationItem.hxx>
#include <StepShape_EdgeCurve.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopAbs.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Iterator.hxx>
#include <TransferBRep.hxx>
#include <Transfer_Binder.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <map>
#include <vector>
#include <optional>

#include "castel/bspline_reparametrization.hpp"
#include "castel/error.hpp"
#include "length_units.hpp"
#include "occt_static.hpp"

namespace castel::occt::detail {

namespace {

// Read raw: a shape-processing sequence with no operator (XSAlgo_AlgoContainer::ProcessShape
// then returns the translated shape as it is). OCCT shares one Resource_Manager per
// resource file, so the empty sequence is added to it before every raw read.
constexpr const char* raw_sequence = "CastelRaw";

// The shape-processing sequence to read with: OCCT's healing, or the empty raw one.
std::string healing(const char* resource, const char* healing_sequence, bool heal) {
  if (heal) return healing_sequence;
  const Handle(ShapeProcess_Context) context = new ShapeProcess_Context(resource, "");
  context->ResourceManager()->SetResource((std::string(raw_sequence) + ".exec.op").c_str(), "");
  return raw_sequence;
}

// OCCT's check messages by text, with the entities they are about (#12 in STEP, D7 in IGES).
using Checks = std::map<std::string, std::vector<std::string>>;

void add_checks(const Interface_CheckIterator& checks, const Handle(Interface_InterfaceModel)& model, Checks& out) {
  for (checks.Start(); checks.More(); checks.Next()) {
    const Handle(Interface_Check)& check = checks.Value();
    std::string where;
    if (!model.IsNull() && checks.Number() > 0 && checks.Number() <= model->NbEntities())
      if (const auto label = model->StringLabel(model->Value(checks.Number())); !label.IsNull()) where = label->ToCString();
    for (Standard_Integer i = 1; i <= check->NbFails(); ++i) out[std::string("fail: ") + check->CFail(i)].push_back(where);
    for (Standard_Integer i = 1; i <= check->NbWarnings(); ++i)
      out[std::string("warning: ") + check->CWarning(i)].push_back(where);
  }
}

// "OCCT fail: text (D7, D9)", "OCCT warning: text (40 entities: #12, #15, #20, ...)".
void append_checks(const Checks& checks, std::vector<std::string>& out) {
  for (const auto& [text, where] : checks) {
    std::vector<std::string> labels;
    for (const auto& w : where)
      if (!w.empty()) labels.push_back(w);
    std::string line = "OCCT " + text;
    if (!labels.empty()) {
      line += " (";
      if (where.size() > 5) line += std::to_string(where.size()) + " entities: ";
      for (std::size_t i = 0; i < labels.size() && i < 5; ++i) line += (i ? ", " : "") + labels[i];
      line += labels.size() > 5 ? ", ...)" : ")";
    } else if (where.size() > 1) {
      line += " (" + std::to_string(where.size()) + " times)";
    }
    out.push_back(line);
  }
}

std::string text_of(const Handle(TCollection_HAsciiString)& s) {
  if (s.IsNull()) return "";
  std::string t = s->ToCString();
  return t == "NONE" ? "" : t;  // CATIA and others write NONE for "no name"
}

std::string step_name(const Handle(Standard_Transient)& entity) {
  if (const auto edge = Handle(StepShape_EdgeCurve)::DownCast(entity); !edge.IsNull()) {
    std::string n = text_of(edge->Name());
    if (n.empty() && !edge->EdgeGeometry().IsNull()) n = text_of(edge->EdgeGeometry()->Name());
    return n;
  }
  if (const auto trimmed = Handle(StepGeom_TrimmedCurve)::DownCast(entity); !trimmed.IsNull()) {
    std::string n = text_of(trimmed->Name());
    if (n.empty() && !trimmed->BasisCurve().IsNull()) n = text_of(trimmed->BasisCurve()->Name());
    return n;
  }
  if (const auto item = Handle(StepRepr_RepresentationItem)::DownCast(entity); !item.IsNull())
    return text_of(item->Name());
  return "";
}

// The name property (406 form 15) where there is one, else the 8-character entity label
// (without its subscript: it numbers entities that share a label).
std::string iges_name(const Handle(Standard_Transient)& entity) {
  const auto e = Handle(IGESData_IGESEntity)::DownCast(entity);
  if (e.IsNull()) return "";
  std::string n;
  for (Interface_EntityIterator it = e->Properties(); it.More() && n.empty(); it.Next())
    if (const auto name = Handle(IGESBasic_Name)::DownCast(it.Value()); !name.IsNull()) n = text_of(name->Value());
  if (n.empty() && e->HasShortLabel()) n = text_of(e->ShortLabel());
  while (!n.empty() && n.back() == ' ') n.pop_back();
  return n;
}

// The names of a COMPOSITE_CURVE's segment curves, in order (its wire's edges are not in
// the transfer's map: the composite curve's translation makes them).
std::vector<std::string> step_segment_names(const Handle(Standard_Transient)& entity) {
  std::vector<std::string> names;
  const auto composite = Handle(StepGeom_CompositeCurve)::DownCast(entity);
  if (composite.IsNull() || composite->Segments().IsNull()) return names;
  for (Standard_Integer i = 1; i <= composite->NbSegments(); ++i)
    names.push_back(step_name(composite->SegmentsValue(i)->ParentCurve()));
  return names;
}

std::vector<std::string> no_segment_names(const Handle(Standard_Transient)&) { return {}; }

// Each entity the transfer mapped to a shape, with that shape.
template <class F>
void for_each_result(XSControl_Reader& reader, F f) {
  const Handle(Transfer_TransientProcess) process = reader.WS()->TransferReader()->TransientProcess();
  if (process.IsNull()) return;
  for (Standard_Integer i = 1; i <= process->NbMapped(); ++i) {
    const Handle(Transfer_Binder) binder = process->MapItem(i);
    if (binder.IsNull() || !binder->HasResult()) continue;
    const TopoDS_Shape s = TransferBRep::ShapeResult(binder);
    if (!s.IsNull()) f(process->Mapped(i), s);
  }
}

// Every edge and wire the transfer made, by the entity it came from.
template <class Name, class SegmentNames>
void collect_names(XSControl_Reader& reader, Name name_of, SegmentNames segment_names, ReadShape& out) {
  for_each_result(reader, [&](const Handle(Standard_Transient)& entity, const TopoDS_Shape& s) {
    if ((s.ShapeType() != TopAbs_EDGE && s.ShapeType() != TopAbs_WIRE) || out.names.IsBound(s)) return;
    const std::string name = name_of(entity);
    if (!name.empty()) out.names.Bind(s, name);
    if (s.ShapeType() != TopAbs_WIRE) return;
    const auto names = segment_names(entity);
    std::vector<TopoDS_Shape> edges;
    for (TopoDS_Iterator it(s); it.More(); it.Next()) edges.push_back(it.Value());
    if (names.size() != edges.size()) return;  // the translation split or merged segments
    for (std::size_t k = 0; k < edges.size(); ++k)
      if (!names[k].empty() && !out.names.IsBound(edges[k])) out.names.Bind(edges[k], names[k]);
  });
}

// The curve an IGES B-spline entity holds, as written: its flat knots, poles and weights
// (PROP3 says polynomial or rational), periodic when it is an unwrapped periodic curve
// (as_periodic), else as it is, unclamped or not. None when the entity has a
// transformation matrix or is not a valid castel curve.
std::optional<BSpline<3>> written_bspline(const Handle(IGESGeom_BSplineCurve)& e) {
  if (e.IsNull() || e->HasTransf()) return std::nullopt;
  const int p = e->Degree(), n = e->NbPoles();
  std::vector<double> knots, weights;
  std::vector<Vec3> poles;
  for (int i = -p; i <= n; ++i) knots.push_back(e->Knot(i));
  for (int i = 0; i < n; ++i) {
    const gp_Pnt q = e->Pole(i);
    poles.push_back({{q.X(), q.Y(), q.Z()}});
    if (!e->IsPolynomial(Standard_True)) weights.push_back(e->Weight(i));
  }
  try {
    BSpline<3> c(p, knots, poles, weights, false);
    if (auto periodic = as_periodic(c)) return periodic;
    return c;
  } catch (const Error&) {
    return std::nullopt;  // OCCT's own reading stands
  }
}

void collect_written_curves(XSControl_Reader& reader, ReadShape& out) {
  for_each_result(reader, [&](const Handle(Standard_Transient)& entity, const TopoDS_Shape& s) {
    const auto curve = Handle(IGESGeom_BSplineCurve)::DownCast(entity);
    if (curve.IsNull() || s.ShapeType() != TopAbs_EDGE || out.written_curve.IsBound(s)) return;
    if (auto c = written_bspline(curve)) {
      out.written_curve.Bind(s, static_cast<int>(out.written_curves.size()));
      out.written_curves.push_back(std::move(*c));
    }
  });
}

// OCCT's own words on a failed read are in the messages read_model collects around it.
void check_status(IFSelect_ReturnStatus status, const std::string& path, const char* format) {
  if (status == IFSelect_RetDone) return;
  throw Error(path + ": " + (status == IFSelect_RetVoid ? "it holds no " + std::string(format) + " data"
                                                        : "OCCT cannot read it as " + std::string(format)));
}

template <class Reader>
void transfer(Reader& reader, const std::string& path, const Message_ProgressRange& progress, ReadShape& out) {
  const Handle(Interface_InterfaceModel) model = reader.Model();
  Checks checks;
  add_checks(reader.WS()->ModelCheckList(), model, checks);
  if (reader.NbRootsForTransfer() == 0) throw Error(path + ": the file holds no shape that OCCT can transfer");
  reader.TransferRoots(progress);
  const Handle(Transfer_TransientProcess) process = reader.WS()->TransferReader()->TransientProcess();
  add_checks(process->CheckList(Standard_False), model, checks);
  append_checks(checks, out.warnings);
  // What OCCT did not translate is said, not dropped: a curve entity OCCT could not build
  // (knots out of order, a segfault caught while reading it) gives no shape.
  for (Standard_Integer i = 1; i <= reader.NbRootsForTransfer(); ++i) {
    const Handle(Standard_Transient) root = reader.RootForTransfer(i);
    const Handle(Transfer_Binder) binder = process->Find(root);
    const TopoDS_Shape shape = binder.IsNull() || !binder->HasResult() ? TopoDS_Shape() : TransferBRep::ShapeResult(binder);
    if (!shape.IsNull() && TopExp_Explorer(shape, TopAbs_EDGE).More()) continue;
    const auto label = model->StringLabel(root);
    out.warnings.push_back(std::string("OCCT made no edge of entity ") + (label.IsNull() ? "?" : label->ToCString()) +
                           " (" + root->DynamicType()->Name() + ")" +
                           (shape.IsNull() ? "" : std::string(": it gave a ") + TopAbs::ShapeTypeToString(shape.ShapeType())));
  }
  out.shape = reader.OneShape();
  if (out.shape.IsNull()) throw Error(path + ": OCCT transferred no shape from the file");
}

void read_step(const std::string& path, bool heal, const Message_ProgressRange& progress, ReadShape& out) {
  STEPControl_Reader reader;
  const StaticSetting sequence("read.step.sequence", healing("STEP", "FromSTEP", heal));
  check_status(reader.ReadFile(path.c_str()), path, "STEP");
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.FileUnits(lengths, angles, solid_angles);
  if (!lengths.IsEmpty()) {
    static const std::map<std::string, std::string> si{{"millimetre", "mm"}, {"metre", "m"}, {"centimetre", "cm"},
                                                       {"kilometre", "km"}, {"micrometre", "um"}};
    std::string name = lengths.First().ToCString();
    if (const auto it = si.find(name); it != si.end()) name = it->second;
    if (name == "FOOT" || name == "foot") name = "ft";
    if (const auto unit = find_length_unit(name)) {
      out.units = unit->castel;
      reader.SetSystemLengthUnit(unit->millimetres);  // no scaling: coordinates as written
    } else {
      out.warnings.push_back("the file's length unit '" + name + "' is not one castel knows: OCCT scaled it to mm");
    }
    if (lengths.Length() > 1)
      out.warnings.push_back("the file has " + std::to_string(lengths.Length()) + " length units; castel used the first");
  }
  transfer(reader, path, progress, out);
  collect_names(reader, step_name, step_segment_names, out);
}

// An IGES file ends with its terminate line: section letter T in column 73 (IGES 5.3, §2.2.4.6).
// A file cut short has none; OCCT's reader does not say so.
bool iges_terminated(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  if (!in || size <= 0) return false;
  const std::streamoff tail = std::min<std::streamoff>(size, 1024);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  const auto end = text.find_last_not_of(" \r\n\x1a");  // trailing blanks and a DOS end-of-file mark
  if (end == std::string::npos) return false;
  const auto newline = text.find_last_of('\n', end);
  const std::size_t start = newline == std::string::npos ? 0 : newline + 1;
  return end + 1 - start >= 73 && text[start + 72] == 'T';
}

void read_iges(const std::string& path, bool heal, const Message_ProgressRange& progress, ReadShape& out) {
  IGESControl_Reader reader;
  const StaticSetting sequence("read.iges.sequence", healing("IGES", "FromIGES", heal));
  // B-splines whole, not split at C0 knots (occt-cgal.md §1.9).
  const StaticSetting whole("read.iges.bspline.continuity", "0");
  check_status(reader.ReadFile(path.c_str()), path, "IGES");
  IGESData_GlobalSection& global = reader.IGESModel()->ChangeGlobalSection();
  std::optional<LengthUnit> unit = iges_length_unit(global.UnitFlag());
  if (global.UnitFlag() == 3 && !global.UnitName().IsNull()) unit = find_length_unit(global.UnitName()->ToCString());
  if (unit) {
    out.units = unit->castel;
    global.SetCascadeUnit(IGESData_BasicEditor::UnitFlagValue(unit->iges_flag));  // no scaling
  } else {
    out.warnings.push_back("the file's unit flag " + std::to_string(global.UnitFlag()) +
                           " is not one castel knows: OCCT scaled it to mm");
  }
  const bool terminated = iges_terminated(path);
  try {
    transfer(reader, path, progress, out);
  } catch (const Error& e) {
    if (terminated) throw;
    throw Error(path + ": the file is cut short: its last line is not IGES's terminate (T) line, and OCCT found no "
                       "shape in what is there");
  }
  if (!terminated)
    out.warnings.push_back("the file is cut short: its last line is not IGES's terminate (T) line, so entities may be "
                           "missing");
  collect_names(reader, iges_name, no_segment_names, out);
  collect_written_curves(reader, out);
}

std::string first_line(const std::string& text) {
  const auto start = text.find_first_not_of(" \n\r");
  if (start == std::string::npos) return "";
  return text.substr(start, text.find_first_of("\n\r", start) - start);
}

void read_brep(const std::string& path, const Message_ProgressRange& progress, ReadShape& out) {
  // OCCT looks for its version line through the whole file, and prints to stdout when it
  // finds none: a BREP file names it on its first lines.
  std::string head(4096, '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (head.find("CASCADE Topology V") == std::string::npos)
    throw Error(path + ": not an OCCT BREP file (no 'CASCADE Topology' line at its start)");
  BRep_Builder builder;
  // BRepTools_ShapeSet writes its complaints ("Not a TShape table") to std::cout itself.
  std::ostringstream said;
  struct RestoreCout {
    std::streambuf* buffer;
    ~RestoreCout() { std::cout.rdbuf(buffer); }
  } restore{std::cout.rdbuf(said.rdbuf())};
  if (!BRepTools::Read(out.shape, path.c_str(), builder, progress) || out.shape.IsNull())
    throw Error(path + ": OCCT cannot read it as BREP" + (said.str().empty() ? "" : " (" + first_line(said.str()) + ")"));
  out.warnings.push_back("BREP files carry no length unit: mm assumed");
}

}  // namespace

ReadShape read_shape(const std::string& path, FileFormat format, bool heal, const Message_ProgressRange& progress) {
  ReadShape out;
  switch (format) {
    case FileFormat::step: read_step(path, heal, progress, out); break;
    case FileFormat::iges: read_iges(path, heal, progress, out); break;
    case FileFormat::brep: read_brep(path, progress, out); break;
  }
  return out;
}

}  // namespace castel::occt::detail
