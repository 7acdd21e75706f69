#include <boost/test/unit_test.hpp>

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_BSplineCurve.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <BRepTools.hxx>
#include <TopExp.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <gp_Ax1.hxx>
#include <gp_Circ.hxx>
#include <gp_Trsf.hxx>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/edge_conversion.hpp"
#include "castel/occt/file_writing.hpp"
#include "castel/occt/model.hpp"
#include "support.hpp"
#include "support_bspline.hpp"
#include "support_files.hpp"
#include "support_occt.hpp"

// Edges as castel curves (location, range, orientation), and whole STEP, IGES and BREP files
// read into a model that agrees with OCCT's own exploration of them.

using namespace castel;
using castel::test::error_message;
namespace fs = std::filesystem;

namespace {

const fs::path real_dir = test::real_files_dir();
const fs::path occt_samples = "/usr/share/opencascade/data";

double distance(const Vec3& a, const gp_Pnt& b) { return std::hypot(a[0] - b.X(), a[1] - b.Y(), a[2] - b.Z()); }

// A cubic B-spline with an interior double knot, poles in [-5, 5]^3.
Handle(Geom_BSplineCurve) sample_curve(bool periodic) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-5, 5);
  const int n = 7;
  std::vector<Vec3> poles(n);
  for (auto& p : poles) p = {u(rng), u(rng), u(rng)};
  if (periodic) {
    for (int i = 0; i < 3; ++i) poles.push_back(poles[static_cast<std::size_t>(i)]);
    std::vector<double> knots;
    for (int i = 0; i < n + 3 + 4; ++i) knots.push_back(i);
    return occt::to_occt(BSpline<3>(3, knots, poles, {}, true));
  }
  return occt::to_occt(BSpline<3>(3, {0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1}, poles, {}));
}

std::vector<fs::path> files_in(const fs::path& dir, bool recursive) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  auto keep = [&](const fs::directory_entry& e) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (e.is_regular_file() && (ext == ".stp" || ext == ".step" || ext == ".igs" || ext == ".iges" || ext == ".brep"))
      out.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir)) keep(e);
  else
    for (const auto& e : fs::directory_iterator(dir)) keep(e);
  std::sort(out.begin(), out.end());
  return out;
}

double bounding_size(const occt::Model& m) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& c : m.curves)
    for (const auto& p : c.curve.poles())
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return m.curves.empty() ? 1.0 : std::max(1e-300, norm(hi - lo));
}

// The file's length unit in millimetres, from castel's name for it.
double millimetres(const std::string& unit) {
  static const std::map<std::string, double> mm{{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}, {"inch", 25.4}, {"ft", 304.8}};
  const auto it = mm.find(unit);
  BOOST_REQUIRE_MESSAGE(it != mm.end(), "unit " << unit);
  return it->second;
}

std::string temp_file(const std::string& name, const std::string& bytes) {
  const fs::path p = fs::temp_directory_path() / ("castel_test_occt_model_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// OCCT's readers print to stdout; the test's own ones need not.
struct QuietOcct {
  QuietOcct() { Message::DefaultMessenger()->ChangePrinters().Clear(); }
};
BOOST_TEST_GLOBAL_FIXTURE(QuietOcct);

}  // namespace

BOOST_AUTO_TEST_CASE(an_edge_keeps_its_location_range_and_orientation) {
  const Handle(Geom_BSplineCurve) curve = sample_curve(false);
  // The whole curve: bit for bit what from_occt gives.
  const TopoDS_Edge whole = BRepBuilderAPI_MakeEdge(curve);
  const auto w = occt::from_occt_edge(whole);
  BOOST_TEST(w.exact);
  BOOST_TEST(w.source == "Geom_BSplineCurve");
  BOOST_TEST((w.curve.poles() == occt::from_occt(curve).poles()));
  BOOST_TEST((w.curve.knots() == occt::from_occt(curve).knots()));

  // A located, trimmed edge, then reversed: equal to OCCT's adaptor at the same parameter.
  gp_Trsf move;
  move.SetRotation(gp_Ax1(gp_Pnt(1, 2, 3), gp_Dir(1, 1, 0)), 0.7);
  gp_Trsf shift;
  shift.SetTranslation(gp_Vec(10, -4, 2));
  const TopoDS_Edge trimmed = TopoDS::Edge(BRepBuilderAPI_MakeEdge(curve, 0.2, 0.7).Edge().Moved(TopLoc_Location(shift * move)));
  const BRepAdaptor_Curve adaptor(trimmed);
  const auto t = occt::from_occt_edge(trimmed);
  BOOST_TEST(t.curve.domain().first == 0.2);
  BOOST_TEST(t.curve.domain().last == 0.7);
  const auto r = occt::from_occt_edge(TopoDS::Edge(trimmed.Reversed()));
  BOOST_TEST(r.curve.domain().first == 0.2);
  BOOST_TEST(r.curve.domain().last == 0.7);
  double worst = 0, worst_reversed = 0;
  for (int k = 0; k <= 100; ++k) {
    const double u = 0.2 + 0.5 * k / 100.0;
    worst = std::max(worst, distance(t.curve.evaluate(u), adaptor.Value(u)));
    worst_reversed = std::max(worst_reversed, distance(r.curve.evaluate(0.9 - u), adaptor.Value(u)));
  }
  BOOST_TEST(worst <= 1e-13 * 20);  // poles of size ~20 after the move
  BOOST_TEST(worst_reversed <= 1e-13 * 20);
  // The ends are the edge's vertices.
  BOOST_TEST(distance(r.curve.evaluate(0.2), adaptor.Value(0.7)) <= 1e-13 * 20);
}

BOOST_AUTO_TEST_CASE(periodic_and_circular_edges) {
  // A periodic B-spline edge across its seam: OCCT trims it (Geom_TrimmedCurve).
  const Handle(Geom_BSplineCurve) periodic = sample_curve(true);
  const double first = periodic->FirstParameter(), period = periodic->LastParameter() - first;
  const double a = first + 0.6 * period, b = first + 1.3 * period;
  const TopoDS_Edge seam = BRepBuilderAPI_MakeEdge(periodic, a, b);
  const BRepAdaptor_Curve adaptor(seam);
  const auto c = occt::from_occt_edge(seam);
  BOOST_TEST(c.exact);
  BOOST_TEST(std::fabs(c.curve.domain().first - a) <= 1e-12 * period);
  BOOST_TEST(std::fabs(c.curve.domain().last - b) <= 1e-12 * period);
  double worst = 0;
  for (int k = 0; k <= 100; ++k) {
    const double u = a + (b - a) * k / 100.0;
    worst = std::max(worst, distance(c.curve.evaluate(std::clamp(u, c.curve.domain().first, c.curve.domain().last)), adaptor.Value(u)));
  }
  BOOST_TEST(worst <= 1e-12 * 10);

  // A circular arc: exact rational, its ends the edge's, every point at the radius.
  const TopoDS_Edge arc = BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(1, 2, 3), gp_Dir(0, 1, 1)), 2.5), 0.3, 2.0);
  const BRepAdaptor_Curve on_arc(arc);
  const auto ca = occt::from_occt_edge(arc);
  BOOST_TEST(ca.exact);
  BOOST_TEST(ca.source == "Geom_Circle");
  BOOST_TEST(distance(ca.curve.evaluate(ca.curve.domain().first), on_arc.Value(0.3)) <= 1e-14 * 5);
  BOOST_TEST(distance(ca.curve.evaluate(ca.curve.domain().last), on_arc.Value(2.0)) <= 1e-14 * 5);
  double off = 0;
  for (int k = 0; k <= 200; ++k) {
    const Vec3 p = ca.curve.evaluate(ca.curve.domain().first + ca.curve.domain().length() * k / 200.0);
    off = std::max(off, std::fabs(distance(p, gp_Pnt(1, 2, 3)) - 2.5));
  }
  BOOST_TEST(off <= 1e-14 * 5);
}

BOOST_AUTO_TEST_CASE(edges_without_a_curve_are_reported) {
  BRep_Builder builder;
  TopoDS_Edge bare;
  builder.MakeEdge(bare);
  BOOST_TEST(error_message([&] { occt::from_occt_edge(bare); }) ==
             "edge: it has no 3D curve, only curves on its faces' surfaces");
  builder.Degenerated(bare, Standard_True);
  BOOST_TEST(error_message([&] { occt::from_occt_edge(bare); }) ==
             "edge: degenerated (it has no 3D curve: a pole or a collapsed side of its face)");
  BOOST_TEST(error_message([&] { occt::from_occt_edge(TopoDS_Edge()); }) == "edge: the TopoDS_Edge is null");
}

// Every real file: castel's model counts what OCCT's exploration counts, and every curve is
// where OCCT's edge is, at the same parameter (B-splines) or at its ends (the rest; a conic's
// B-spline parameter is OCCT's rational one, not the angle).
BOOST_AUTO_TEST_CASE(real_files_read_as_occt_explores_them) {
  std::vector<fs::path> files = test::have_real_files()(0) ? files_in(real_dir, false) : std::vector<fs::path>{};
  if (files.empty()) BOOST_TEST_MESSAGE("the team's real files were not found: OCCT's samples only");
  const auto samples = files_in(occt_samples, true);
  files.insert(files.end(), samples.begin(), samples.end());
  BOOST_TEST(files.size() >= 40u);  // 40 real files, 41 OCCT samples
  for (const auto& file : files) {
    BOOST_TEST_CONTEXT(file.filename().string()) {
      const occt::Model m = occt::read_model(file.string());
      const test::Exploration x = test::explore(file, millimetres(m.units));
      BOOST_TEST(m.faces == static_cast<std::size_t>(x.faces));
      BOOST_TEST(m.edges == static_cast<std::size_t>(x.edges));
      BOOST_TEST(m.curves.size() + m.skipped.size() == m.edges);
      const auto degenerated = std::count_if(m.skipped.begin(), m.skipped.end(),
                                             [](const auto& s) { return s.reason.rfind("degenerated", 0) == 0; });
      BOOST_TEST(degenerated == x.degenerated);
      BOOST_TEST(static_cast<int>(m.skipped.size()) == x.degenerated + x.without_curve);
      const auto bsplines = std::count_if(m.curves.begin(), m.curves.end(),
                                          [](const auto& c) { return c.source == "Geom_BSplineCurve"; });
      BOOST_TEST(bsplines <= x.bspline_edges);  // a Bezier or a trimmed B-spline adapts as a B-spline too
      BOOST_TEST(m.wires.size() <= static_cast<std::size_t>(x.wires));
      BOOST_REQUIRE(m.edges == static_cast<std::size_t>(x.edges));  // the same edges, by index

      const double size = bounding_size(m);
      double worst = 0;
      for (const auto& c : m.curves) {
        const BRepAdaptor_Curve edge(TopoDS::Edge(x.edge_map(static_cast<int>(c.edge)).Oriented(TopAbs_FORWARD)));
        const Domain d = c.curve.domain();
        if (c.source == "Geom_BSplineCurve") {
          for (int k = 0; k <= 8; ++k) {
            const double u = k == 8 ? d.last : d.first + d.length() * k / 8.0;
            worst = std::max(worst, distance(c.curve.evaluate(u), edge.Value(u)));
          }
        } else {
          worst = std::max(worst, distance(c.curve.evaluate(d.first), edge.Value(edge.FirstParameter())));
          worst = std::max(worst, distance(c.curve.evaluate(d.last), edge.Value(edge.LastParameter())));
        }
      }
      BOOST_TEST(worst <= 1e-12 * size);

      // Wires are chains: each curve, run as the wire runs it, starts where the last ended,
      // within the tolerance of the vertex the two edges share (healed files have gaps).
      double gap = 0;
      for (const auto& w : m.wires)
        for (std::size_t i = 0; i + 1 < w.curves.size(); ++i) {
          const auto& a = m.curves[w.curves[i]];
          const auto& b = m.curves[w.curves[i + 1]];
          const Vec3 end = w.reversed[i] ? a.curve.evaluate(a.curve.domain().first) : a.curve.evaluate(a.curve.domain().last);
          const Vec3 start = w.reversed[i + 1] ? b.curve.evaluate(b.curve.domain().last) : b.curve.evaluate(b.curve.domain().first);
          TopoDS_Vertex common;
          const bool shared = TopExp::CommonVertex(TopoDS::Edge(x.edge_map(static_cast<int>(a.edge))),
                                                   TopoDS::Edge(x.edge_map(static_cast<int>(b.edge))), common);
          BOOST_TEST(shared);
          const double tolerance = shared ? 2 * BRep_Tool::Tolerance(common) : 0.0;
          BOOST_TEST(norm(end - start) <= tolerance + 1e-12 * size);
          gap = std::max(gap, norm(end - start));
        }
      BOOST_TEST_MESSAGE(file.filename().string() << ": " << m.units << ", " << m.faces << " faces, " << m.edges
                         << " edges, " << m.curves.size() << " curves, " << m.skipped.size() << " skipped, "
                         << m.wires.size() << " wires; worst distance to OCCT " << worst / size
                         << " of the size; largest gap in a wire " << gap / size << " of the size");
    }
  }
}

// Units as the files declare them (checked against their text: fuselage.stp
// CONVERSION_BASED_UNIT('FOOT'), as1_proe_analytic.stp ('INCH'), spaceship_s1_alias.stp
// SI_UNIT(.CENTI.,.METRE.), t4m_prostep.stp SI_UNIT($,.METRE.), surf114.igs unit flag 1,
// dtmb5415_hull.igs unit flag 6).
BOOST_AUTO_TEST_CASE(length_units_are_the_files_own, *boost::unit_test::precondition(test::have_real_files())) {
  const std::map<std::string, std::string> units{{"fuselage.stp", "ft"},        {"as1_proe_analytic.stp", "inch"},
                                                 {"spaceship_s1_alias.stp", "cm"}, {"t4m_prostep.stp", "m"},
                                                 {"surf114.igs", "inch"},        {"dtmb5415_hull.igs", "m"},
                                                 {"occt_screw.stp", "mm"},       {"rhino_free_curves.igs", "mm"}};
  for (const auto& [file, unit] : units) BOOST_TEST(occt::read_model((real_dir / file).string()).units == unit, file);
}

BOOST_AUTO_TEST_CASE(names_come_from_the_file, *boost::unit_test::precondition(test::have_real_files())) {
  // Rhino writes a name property (406 form 15) per curve; Alias names every STEP edge curve.
  const occt::Model rhino = occt::read_model((real_dir / "rhino_free_curves.igs").string());
  const std::string rhino_text = slurp(real_dir / "rhino_free_curves.igs");
  BOOST_TEST(rhino.curves.size() == 6u);
  for (const auto& c : rhino.curves) {
    BOOST_TEST(!c.name.empty());
    BOOST_TEST(rhino_text.find(c.name) != std::string::npos, c.name);
  }
  const occt::Model alias = occt::read_model((real_dir / "key_k1_alias.stp").string());
  const std::string alias_text = slurp(real_dir / "key_k1_alias.stp");
  std::size_t named = 0;
  for (const auto& c : alias.curves)
    if (!c.name.empty()) {
      ++named;
      BOOST_TEST(alias_text.find("'" + c.name + "'") != std::string::npos, c.name);
    }
  BOOST_TEST(named == alias.curves.size());
}

BOOST_AUTO_TEST_CASE(raw_reading_skips_the_healing, *boost::unit_test::precondition(test::have_real_files())) {
  // b1_euclid.stp has 1161 EDGE_CURVE and 414 ADVANCED_FACE entities (counted in its text);
  // OCCT's healing adds a face and 17 edges.
  const std::string file = (real_dir / "b1_euclid.stp").string();
  const std::string text = slurp(file);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
  };
  occt::ReadOptions raw;
  raw.heal = false;
  const occt::Model r = occt::read_model(file, raw);
  BOOST_TEST(r.edges == count("EDGE_CURVE("));
  BOOST_TEST(r.faces == count("ADVANCED_FACE("));
  const occt::Model healed = occt::read_model(file);
  BOOST_TEST(healed.edges > r.edges);
  BOOST_TEST(healed.faces == r.faces + 1);
  // Raw reading leaves OCCT's own readers healing as before.
  BOOST_TEST(std::string(Interface_Static::CVal("read.step.sequence")) == "FromSTEP");
}

BOOST_AUTO_TEST_CASE(a_model_becomes_a_document, *boost::unit_test::precondition(test::have_real_files())) {
  const occt::Model m = occt::read_model((real_dir / "occt_screw.stp").string());
  const DocumentOf<3> doc = occt::to_document(m);
  BOOST_TEST(doc.units == "mm");
  BOOST_REQUIRE(doc.curves.size() == m.curves.size());
  for (std::size_t i = 0; i < m.curves.size(); ++i) {
    const auto& b = std::get<BSpline<3>>(doc.curves[i].curve);
    BOOST_TEST((b.poles() == m.curves[i].curve.poles()));
    BOOST_TEST((b.knots() == m.curves[i].curve.knots()));
    BOOST_TEST((b.weights() == m.curves[i].curve.weights()));
  }
  const auto chains = doc.resolve_wires();
  BOOST_REQUIRE(chains.size() == m.wires.size());
  for (std::size_t w = 0; w < chains.size(); ++w) {
    BOOST_TEST((chains[w] == m.wires[w].curves));
    BOOST_TEST((doc.wires[w].reversed == m.wires[w].reversed));
    BOOST_TEST((doc.wires[w].closed == std::optional<bool>(m.wires[w].closed)));
  }
}

BOOST_AUTO_TEST_CASE(the_progress_bar_goes_to_stderr, *boost::unit_test::precondition(test::have_real_files())) {
  const std::string log = temp_file("stderr.txt", "");
  std::fflush(stderr);
  const int saved = ::dup(2);
  BOOST_REQUIRE(std::freopen(log.c_str(), "w", stderr) != nullptr);
  occt::ReadOptions options;
  options.progress_bar = true;
  const occt::Model m = occt::read_model((real_dir / "occt_hammer.igs").string(), options);
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  const std::string shown = slurp(log);
  fs::remove(log);
  BOOST_TEST(m.curves.size() == 208u);
  BOOST_TEST(shown.find("reading occt_hammer.igs [") != std::string::npos, shown);
  BOOST_TEST(shown.find("100%") != std::string::npos, shown);
}

BOOST_AUTO_TEST_CASE(bad_files_say_what_is_wrong) {
  const auto read = [](const std::string& path) { return error_message([&] { occt::read_model(path); }); };
  BOOST_TEST(read("/nonexistent/x.stp") == "/nonexistent/x.stp: no such file");
  const fs::path dir = fs::temp_directory_path() / ("castel_test_occt_model_dir_" + std::to_string(::getpid()) + ".stp");
  fs::create_directories(dir);
  BOOST_TEST(read(dir.string()) == dir.string() + ": is a directory, not a file");
  fs::remove(dir);
  const std::string empty = temp_file("empty.stp", "");
  BOOST_TEST(read(empty) == empty + ": is empty");
  BOOST_TEST(read("curves.dxf") == "curves.dxf: unknown file type '.dxf': OCCT files are .stp .step .igs .iges .brep");

  std::mt19937 rng(7);
  std::string noise(4000, '\0');
  for (auto& ch : noise) ch = static_cast<char>(rng() & 0xff);
  for (const char* ext : {"stp", "igs", "brep"}) {
    const std::string f = temp_file(std::string("noise.") + ext, noise);
    const std::string msg = read(f);
    BOOST_TEST(msg.rfind(f + ": ", 0) == 0u, msg);
    BOOST_TEST(msg.find("OCCT") != std::string::npos, msg);
    fs::remove(f);
  }
  // Truncated in the middle of its data section.
  const std::string screw = slurp(occt_samples / "step" / "screw.step");  // occt-misc
  const std::string cut = temp_file("cut.stp", screw.substr(0, screw.size() / 2));
  BOOST_TEST(read(cut).rfind(cut + ": OCCT cannot read it as STEP; OCCT: ERR StepFile : Undefined Parsing: Line ", 0) == 0u,
             read(cut));
  BOOST_TEST(read(cut).find("unexpected end of file") != std::string::npos, read(cut));
  const std::string hammer = slurp(occt_samples / "iges" / "hammer.iges");
  const std::string cut_iges = temp_file("cut.igs", hammer.substr(0, 20000));
  BOOST_TEST(read(cut_iges) == cut_iges + ": the file is cut short: its last line is not IGES's terminate (T) line, "
                                          "and OCCT found no shape in what is there");
  fs::remove(cut_iges);
  // Cut at a line, after 90% of its lines: OCCT still transfers 39 faces, and the model says
  // the file is cut short. The whole file does not.
  std::string head;
  const auto lines = static_cast<std::size_t>(std::count(hammer.begin(), hammer.end(), '\n'));
  for (std::size_t i = 0, at = 0; i < lines * 9 / 10; ++i) {
    const std::size_t end = hammer.find('\n', at) + 1;
    head += hammer.substr(at, end - at);
    at = end;
  }
  const std::string cut90 = temp_file("cut90.igs", head);
  const auto has_cut_note = [](const occt::Model& m) {
    return std::any_of(m.warnings.begin(), m.warnings.end(),
                       [](const std::string& w) { return w.find("the file is cut short") == 0; });
  };
  const occt::Model partial = occt::read_model(cut90);
  BOOST_TEST(partial.faces == 39u);
  BOOST_TEST(has_cut_note(partial));
  BOOST_TEST(!has_cut_note(occt::read_model((occt_samples / "iges" / "hammer.iges").string())));
  fs::remove(cut90);
  // Well-formed, but with nothing to transfer.
  const std::string nothing = temp_file("nothing.stp",
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('a','',(''),(''),'','','');\n"
      "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\nEND-ISO-10303-21;\n");
  BOOST_TEST(read(nothing) == nothing + ": the file holds no shape that OCCT can transfer");
  for (const auto& f : {empty, cut, nothing}) fs::remove(f);
}

namespace {

// A curve's exact data, as bytes: equal keys are the same curve bit for bit. Weights that are
// all equal are left out: OCCT's readers make such a curve polynomial, the same curve exactly.
std::string exact_key(const BSpline<3>& c) {
  std::string k = std::to_string(c.degree()) + (c.is_periodic() ? "p" : "n");
  auto add = [&](double x) { k.append(reinterpret_cast<const char*>(&x), sizeof x); };
  for (double u : c.knots()) add(u);
  for (const auto& p : c.poles())
    for (int j = 0; j < 3; ++j) add(p[j]);
  const auto& w = c.weights();
  if (std::adjacent_find(w.begin(), w.end(), std::not_equal_to<>()) != w.end())
    for (double x : w) add(x);
  return k;
}

}  // namespace

// Every real file, read, written back in its own format and read again, gives the same
// curves bit for bit, each once (the faces' wires share them, so most of those wires are
// left out of STEP and IGES, with a note each).
BOOST_AUTO_TEST_CASE(real_files_written_back_keep_every_curve, *boost::unit_test::precondition(test::have_real_files())) {
  for (const auto& file : files_in(real_dir, false)) {
    if (file.extension() == ".brep") continue;
    BOOST_TEST_CONTEXT(file.filename().string()) {
      const occt::Model m = occt::read_model(file.string());
      const std::string copy = temp_file("copy" + file.extension().string(), "");
      const auto notes = occt::write_file(copy, Document(occt::to_document(m)));
      const occt::Model back = occt::read_model(copy);
      fs::remove(copy);
      BOOST_TEST(back.units == m.units);
      BOOST_TEST(back.curves.size() == m.curves.size());
      std::multimap<std::string, std::size_t> written;
      for (std::size_t i = 0; i < back.curves.size(); ++i) written.emplace(exact_key(back.curves[i].curve), i);
      std::vector<std::size_t> unmatched;
      for (std::size_t i = 0; i < m.curves.size(); ++i) {
        const auto it = written.find(exact_key(m.curves[i].curve));
        if (it == written.end())
          unmatched.push_back(i);
        else
          written.erase(it);
      }
      for (std::size_t i : unmatched)
        BOOST_ERROR("curve " << i << " (edge " << m.curves[i].edge << ") came back changed");
      const std::size_t reformed = unmatched.size();
      BOOST_TEST_MESSAGE(file.filename().string() << ": " << m.curves.size() << " curves written back, "
                         << m.curves.size() - reformed << " bit for bit, " << reformed << " changed; "
                         << back.wires.size() << " of " << m.wires.size() << " wires kept (" << notes.size()
                         << " share a curve with an earlier one)");
    }
  }
}

// A curve OCCT's reader cannot build (decreasing knots, wrong multiplicities) throws inside
// OCCT's translation, which catches it and goes on ("Entity not mapped to TopoDS"; inside a
// composite curve, "Curve can not be translated"): castel passes that on and reads the rest.
BOOST_AUTO_TEST_CASE(a_broken_curve_is_reported_and_the_rest_read) {
  DocumentOf<3> doc;
  doc.curves.emplace_back("a", BezierSource<3>{{{{0, 0, 0}}, {{1, 1, 0}}, {{2, 1, 0}}, {{3, 0, 0}}}, {}});
  doc.curves.emplace_back("b", BezierSource<3>{{{{3, 0, 0}}, {{4, -1, 0}}, {{5, 0, 0}}}, {}});
  const std::string good = temp_file("good.stp", "");
  BOOST_TEST(occt::write_file(good, Document(doc)).empty());
  std::string text = slurp(good);
  const std::string knots = "(4,4),(0.000000000000000E+00,1.0000000000000000)";
  const auto at = text.find(knots);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, text);
  text.replace(at, knots.size(), "(4,9),(1.0000000000000000,0.000000000000000E+00)");
  const std::string bad = temp_file("bad_knots.stp", text);
  const occt::Model m = occt::read_model(bad);
  BOOST_TEST(m.curves.size() == 1u);
  BOOST_TEST(m.curves[0].curve.degree() == 2);
  BOOST_REQUIRE(m.warnings.size() == 1u);
  BOOST_TEST(m.warnings[0].find("Entity not mapped to TopoDS") != std::string::npos, m.warnings[0]);
  fs::remove(good);
  fs::remove(bad);
}

// Malformed files found in review, kept in tests/data/bad: one with knots out of order loses
// that curve, and says which entity; a BREP file whose curve table is broken says what OCCT
// said (it prints it on std::cout, which castel takes in). (The IGES file that made OCCT's
// reader segfault is test_cli's: Boost.Test's own signal handling would catch the fault
// before OCCT's handlers do.)
BOOST_AUTO_TEST_CASE(malformed_files_are_reported) {
  const fs::path bad = fs::path(CASTEL_SOURCE_DIR) / "tests" / "data" / "bad";
  const occt::Model knots = occt::read_model((bad / "knots_out_of_order.igs").string());
  BOOST_TEST(knots.curves.size() == 2u);
  BOOST_TEST((std::find(knots.warnings.begin(), knots.warnings.end(), "OCCT fail: Knots are not in ascending order (D5)") !=
              knots.warnings.end()));
  const std::string brep = (bad / "no_surface_table.brep").string();
  BOOST_TEST(error_message([&] { occt::read_model(brep); }) == brep + ": OCCT cannot read it as BREP (Not a surface table)");
}
