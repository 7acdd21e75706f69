// IGES: OCCT translates the shapes (IGESControl_Writer, an entity 126 per edge, a composite
// curve 102 per free wire); castel sends the model itself through IGESData_IGESWriter with
// exact reals, as IGESControl_Writer::Write does. The 126 entities hold castel's knots,
// poles and weights as they are (a periodic curve unwrapped), which castel's reader takes
// (OCCT's reader clamps unclamped curves).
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
    IGESControl_Writer writer(unit.occt.c_str(), 0);  // 0: curves and faces, not the BRep entities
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
  return top_level_shapes.notes;
}

}  // namespace castel::occt::detail
