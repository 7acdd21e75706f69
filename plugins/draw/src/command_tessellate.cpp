// castel_tessellate result edge_or_curve tol [-angle DEG] [-max-len L]: the certified
// polyline of tessellation.hpp as a DRAW polygon (Poly_Polygon3D, with its parameters).
#include <DrawTrSurf.hxx>
#include <Poly_Polygon3D.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopoDS.hxx>

#include <fmt/format.h>

#include <string>

#include "castel/occt/curve_conversion.hpp"
#include "castel/occt/edge_conversion.hpp"
#include "castel/tessellation.hpp"
#include "commands.hpp"
#include "draw_arguments.hpp"

namespace castel::draw {

namespace {

constexpr const char* usage = "castel_tessellate result edge_or_curve tol [-angle DEG] [-max-len L]";

// An edge as the edge runs its curve (located, trimmed, oriented), or a curve as it is.
occt::CurveConversion curve_of(const char* name) {
  if (const Handle(Geom_Curve) curve = curve_variable(name); !curve.IsNull()) return occt::from_occt_curve(curve);
  const TopoDS_Shape shape = shape_variable(name);
  if (shape.IsNull()) throw UsageError(std::string("'") + name + "' is neither a 3D curve nor an edge of DRAW");
  if (shape.ShapeType() != TopAbs_EDGE)
    throw UsageError(std::string("'") + name + "' is a shape but not an edge; take its edges with `explode " + name +
                     " e`");
  return occt::from_occt_edge(TopoDS::Edge(shape));
}

int tessellate_command(Draw_Interpretor& di, Standard_Integer argc, const char** argv) {
  return run_command(di, "castel_tessellate", usage, [&] {
    if (argc < 4) throw UsageError("give a result name, an edge or curve and a tolerance");
    TessellationOptions options(parse_positive("tol", argv[3]));
    for (int i = 4; i < argc; i += 2) {
      const std::string option = argv[i];
      if (i + 1 >= argc) throw UsageError(option + ": a value must follow it");
      if (option == "-angle") {
        const double a = parse_positive("-angle", argv[i + 1]);
        if (a > 180) throw UsageError("-angle must be in (0, 180] degrees");
        options.max_angle_deg = a;
      } else if (option == "-max-len") {
        options.max_length = parse_positive("-max-len", argv[i + 1]);
      } else {
        throw UsageError("unknown option '" + option + "'");
      }
    }
    const occt::CurveConversion c = curve_of(argv[2]);
    const Tessellation<3> t = tessellate(c.curve, options);
    const auto n = static_cast<Standard_Integer>(t.points.size());
    TColgp_Array1OfPnt nodes(1, n);
    TColStd_Array1OfReal params(1, n);
    for (Standard_Integer i = 1; i <= n; ++i) {
      const Vec<3>& p = t.points[static_cast<std::size_t>(i - 1)];
      nodes(i) = gp_Pnt(p[0], p[1], p[2]);
      params(i) = t.params[static_cast<std::size_t>(i - 1)];
    }
    Handle(Poly_Polygon3D) polygon = new Poly_Polygon3D(nodes, params);
    polygon->Deflection(t.max_deviation);
    DrawTrSurf::Set(argv[1], polygon);
    std::string text = fmt::format(
        "{}: {} points, {} segments ({} forced vertices); certified max deviation {:.6g} (tol {:.6g}); "
        "N* = {:.1f}\n",
        argv[1], t.points.size(), t.points.size() - 1, t.forced.size(), t.max_deviation, options.tolerance,
        optimal_segment_count(c.curve, options.tolerance));
    if (!c.exact)
      text += fmt::format("  note: {} is approximated by a B-spline within {:.3g}; the deviation is to that B-spline\n",
                          c.source, c.error);
    print(di, text);
    return 0;
  });
}

}  // namespace

void add_tessellate(Draw_Interpretor& di) {
  di.Add("castel_tessellate",
         "castel_tessellate result edge_or_curve tol [-angle DEG] [-max-len L]\n"
         "\t\ta polygon (Poly_Polygon3D) whose vertices lie on the curve and whose every chord is\n"
         "\t\tproved within tol of it (castel's certified tessellation); prints the point count\n"
         "\t\tand the certified max deviation. -angle: largest turn between chords; -max-len: the\n"
         "\t\tlongest chord. An edge is taken as it runs its curve (location, range, orientation).",
         __FILE__, tessellate_command, command_group);
}

}  // namespace castel::draw
