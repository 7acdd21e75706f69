// IGES: OCCT translates the shapes (IGESControl_Writer, an entity 126 per edge, a composite
// curve 102 per free wire); castel sends the model itself through IGESData_IGESWriter with
// exact reals, as IGESControl_Writer::Write does.
#include <BRep_Builder.hxx>
#include <IGESControl_Writer.hxx>
#include <TopoDS_Compound.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <IGESData_IGESWriter.hxx>
#include <IGESSelect_WorkLibrary.hxx>

#include <fstream>
#include <string>

#include "castel/error.hpp"
#include "exact_real_writing.hpp"
#include "occt_guard.hpp"
#include "shape_writing.hpp"

namespace castel::occt::detail {

std::vector<std::string> write_iges(const std::string& path, const DocumentShapes& s) {
  const LengthUnit unit = unit_of(s, path);
  const TopLevel top_level_shapes = top_level(s, "IGES");
  guarded((path + ": IGES").c_str(), [&] {
    IGESControl_Writer writer(unit.occt, 0);  // 0: curves and faces, not the BRep entities
    const StaticSetting session_unit("xstep.cascade.unit", unit.occt);
    // The model's unit relative to OCCT's is then exactly 1, so that GeomToIGES divides
    // every pole by 1 (IGESData_GlobalSection::UnitValue).
    IGESData_GlobalSection header = writer.Model()->GlobalSection();
    header.SetCascadeUnit(unit.millimetres);
    writer.Model()->SetGlobalSection(header);
    // Each curve once: in its wire's composite curve (102), else by itself (126).
    TopoDS_Compound top;
    BRep_Builder builder;
    builder.MakeCompound(top);
    for (const auto& item : top_level_shapes.items)
      builder.Add(top, item.wire ? TopoDS_Shape(s.wires[item.index]) : TopoDS_Shape(s.edges[item.index]));
    if (!writer.AddShape(top)) throw Error(path + ": OCCT could not translate the curves to IGES");
    writer.ComputeModel();

    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot be opened for writing");
    IGESData_IGESWriter iw(writer.Model());
    set_exact_reals(iw.FloatWriter());
    iw.SendModel(IGESSelect_WorkLibrary::DefineProtocol());
    if (!iw.Print(out)) throw Error(path + ": OCCT's IGES writer failed");
    out.flush();
    if (!out) throw Error(path + ": writing failed");
  });
  std::vector<std::string> notes = top_level_shapes.notes;
  for (std::size_t i = 0; i < s.curves.size(); ++i) {
    const auto& c = s.curves[i];
    const auto& u = c.knots();
    const auto p = static_cast<std::size_t>(c.degree());
    const bool clamped = !c.is_periodic() && u[0] == u[p] && u[u.size() - 1] == u[u.size() - 1 - p];
    if (!clamped)
      notes.push_back(s.labels[i] + " is " + (c.is_periodic() ? "periodic" : "unclamped") +
                      ": OCCT's IGES reader clamps every curve to its domain, so it reads back as the same "
                      "curve with other knots and poles (the file holds castel's)");
  }
  return notes;
}

}  // namespace castel::occt::detail
