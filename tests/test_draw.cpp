#include <BRep_Tool.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_MapOfShape.hxx>
#include <TopoDS.hxx>
#include <sys/wait.h>

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "castel/occt/edge_conversion.hpp"
#include "castel/occt/model.hpp"
#include "castel/tessellation.hpp"
#include "document_continuity.hpp"
#include "support_files.hpp"
#include "support_process.hpp"

// Runs OCCT's DRAW Test Harness in batch mode (no display) through the build's castel-draw
// launcher, which points pload at the plugin, and checks what castel's commands print
// against castel's own library and OCCT read in this process.
namespace {

struct Run {
  int code;
  std::string out;
};

Run draw(const std::string& name, const std::string& script) {
  const std::string path = std::string(CASTEL_TEST_TMP) + "/" + name + ".tcl";
  std::ofstream(path) << script << "\nexit\n";
  const std::string cmd = std::string(CASTEL_DRAW_LAUNCHER) + " -b -f " + path + " 2>&1";
  const castel::test::ShellRun shell = castel::test::run_shell(cmd);
  BOOST_REQUIRE(shell.opened);
  BOOST_REQUIRE(WIFEXITED(shell.status));  // DRAW never dies of a signal
  Run r{WEXITSTATUS(shell.status), shell.out};
  BOOST_TEST_MESSAGE(name << ":\n" << r.out);
  return r;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The first line of `text` that contains `part`, or "".
std::string line_with(const std::string& text, const std::string& part) {
  const auto at = text.find(part);
  if (at == std::string::npos) return "";
  const auto start = text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
  return text.substr(start, text.find('\n', at) - start);
}

// The number that follows `before` in `line` (the first match).
double number_after(const std::string& line, const std::string& before) {
  const std::regex re(before + R"(\s*(-?[0-9.]+(e[-+]?[0-9]+)?))");
  std::smatch m;
  BOOST_REQUIRE_MESSAGE(std::regex_search(line, m, re), "'" << before << "' and a number in '" << line << "'");
  return std::stod(m[1]);
}

// The whitespace-separated fields of a line.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

const std::string real_step = "splinecage.stp";  // 4 B-spline faces bounded by 22 cubic B-spline edges

// The k-th edge (1-based) as `explode shape e` takes it: TopExp_Explorer order, each edge
// once, with its orientation where it is met first.
TopoDS_Edge exploded_edge(const TopoDS_Shape& shape, int k) {
  TopTools_MapOfShape seen;
  int i = 0;
  for (TopExp_Explorer e(shape, TopAbs_EDGE); e.More(); e.Next())
    if (seen.Add(e.Current()) && ++i == k) return TopoDS::Edge(e.Current());
  return {};
}

TopoDS_Shape read_step(const std::string& path) {
  STEPControl_Reader reader;
  BOOST_REQUIRE(reader.ReadFile(path.c_str()) == IFSelect_RetDone);
  reader.TransferRoots();
  return reader.OneShape();
}

}  // namespace

BOOST_AUTO_TEST_CASE(pload_finds_the_plugin_and_its_help) {
  // The plugin's own resource file (CSF_castelDefaults) and OCCT's DrawPlugin with CASTEL added.
  for (const std::string load : {"pload -castel", "pload -castel CASTEL", "pload ALL CASTEL", "pload castel"}) {
    const Run r = draw("load", load + "\nputs [lsort [info commands castel_*]]\nputs [help castel_tessellate]");
    BOOST_TEST(r.code == 0);
    BOOST_TEST(has(r.out, "castel_analyze castel_convert castel_tessellate castel_verify"), load);
    BOOST_TEST(has(r.out, "certified max deviation"), load);
  }
}

BOOST_AUTO_TEST_CASE(analyze_a_circle_measures_its_curvature) {
  // A circle of radius 5 converts to a periodic rational quadratic with two interior knots
  // of multiplicity 2 and its seam: three places, each G3, with curvature 1/5 both sides.
  const Run r = draw("analyze_circle", "pload MODELING\npload -castel\ncircle c 0 0 0 5\nputs [castel_analyze c]");
  BOOST_TEST(has(r.out, "c: curve Geom_Circle"));
  BOOST_TEST(has(r.out, "c: 3 places (0 joints, 2 knots, 1 seam): G3 3, G2 0, G1 0, G0 0, gaps 0"));
  int rows = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    const auto f = fields(line);
    if (f.size() < 9 || f[0] != "G3") continue;
    ++rows;
    BOOST_TEST(std::stod(f[2]) == 0.0);                           // gap
    BOOST_TEST(std::stod(f[3]) < 1e-10);                          // angle in degrees
    BOOST_TEST(std::stod(f[5]) == 0.2, boost::test_tools::tolerance(1e-4));  // k in, 4 digits printed
    BOOST_TEST(std::stod(f[6]) == 0.2, boost::test_tools::tolerance(1e-4));  // k out
  }
  BOOST_TEST(rows == 3);
  BOOST_TEST(has(r.out, "worst: G3 C1"));  // C1 at knots of multiplicity 2 of a quadratic
}

BOOST_AUTO_TEST_CASE(analyze_a_real_step_shape_as_the_library_does,
                     *boost::unit_test::precondition(castel::test::have_real_files())) {
  const std::string file = castel::test::real_file(real_step);
  const Run r = draw("analyze_step", "pload ALL\npload -castel\ntestreadstep " + file + " s\nputs [castel_analyze s]");
  BOOST_TEST(r.code == 0);
  // The same file read by castel (read_model) and measured by the CLI's document_continuity.
  const castel::occt::Model model = castel::occt::read_model(file);
  BOOST_REQUIRE(model.units == "mm");  // DRAW's reader scales to mm: the same coordinates
  const auto a = castel::cli::document_continuity(castel::occt::to_document(model), castel::ContinuityTolerances{});
  int joints = 0, knots = 0, seams = 0, by_g[5] = {0, 0, 0, 0, 0};
  double worst_angle = 0;
  for (const auto& p : a.places) {
    (p.kind == "joint" ? joints : p.kind == "knot" ? knots : seams) += 1;
    ++by_g[p.joint.G + 1];
    if (p.joint.G == 0) worst_angle = std::max(worst_angle, p.joint.angle_deg);
  }
  BOOST_TEST(joints == 16);  // 4 closed wires of 4 edges: SOURCES.md's census has 22 edges, 4 faces
  const std::string summary = "s: " + std::to_string(a.places.size()) + " places (" + std::to_string(joints) +
                              " joints, " + std::to_string(knots) + " knots, " + std::to_string(seams) +
                              " seams): G3 " + std::to_string(by_g[4]) + ", G2 " + std::to_string(by_g[3]) + ", G1 " +
                              std::to_string(by_g[2]) + ", G0 " + std::to_string(by_g[1]) + ", gaps " +
                              std::to_string(by_g[0]);
  BOOST_TEST(has(r.out, summary), summary);
  BOOST_TEST(has(r.out, "s: shape: 22 edges, 4 wires, 4 faces"));
  // Worst first: the first row is the sharpest corner, its angle printed to 4 digits.
  const std::string first = line_with(r.out, "  G0   C0");
  BOOST_TEST(std::stod(fields(first)[3]) == worst_angle, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(has(r.out, "4 wires, worst first:"));
  BOOST_TEST(has(r.out, "worst: G0 C0 joint"));
}

BOOST_AUTO_TEST_CASE(tessellate_an_edge_of_a_real_step_shape,
                     *boost::unit_test::precondition(castel::test::have_real_files())) {
  const std::string file = castel::test::real_file(real_step);
  const double tol = 1e-3;
  const Run r = draw("tessellate_step", "pload ALL\npload -castel\ntestreadstep " + file +
                                            " s\nexplode s e\nputs [castel_tessellate p s_3 0.001]\nputs [whatis p]"
                                            "\nputs [castel_tessellate q s_3 0.001 -angle 2]");
  // The same edge through the adapter and the kernel here.
  const auto c = castel::occt::from_occt_edge(exploded_edge(read_step(file), 3));
  const auto t = castel::tessellate(c.curve, castel::TessellationOptions(tol));
  const std::string line = line_with(r.out, "p: ");
  BOOST_TEST(number_after(line, "p:") == static_cast<double>(t.points.size()));
  BOOST_TEST(number_after(line, "certified max deviation") == t.max_deviation, boost::test_tools::tolerance(1e-5));
  BOOST_TEST(number_after(line, "certified max deviation") <= tol);
  BOOST_TEST(has(r.out, "p is a polygon3D"));
  // A 2 degree turn between chords needs more points than the tolerance alone.
  BOOST_TEST(number_after(line_with(r.out, "q: "), "q:") > static_cast<double>(t.points.size()));
}

BOOST_AUTO_TEST_CASE(convert_and_verify_curves_of_a_real_step_shape,
                     *boost::unit_test::precondition(castel::test::have_real_files())) {
  const std::string file = castel::test::real_file(real_step);
  const Run r = draw("convert_step", "pload ALL\npload -castel\ntestreadstep " + file +
                                         " s\nexplode s e\nmkcurve t s_3\nconvert b t\n"
                                         "puts [castel_convert cb b]\nputs [castel_convert ct t]\nputs [castel_verify b]\n"
                                         "puts [dump cb]\ncircle k 1 2 3 5\nputs [castel_convert ck k]");
  const auto c = castel::occt::from_occt_edge(exploded_edge(read_step(file), 3));
  const std::string head = "cb: B-spline of degree " + std::to_string(c.curve.degree()) + ", " +
                           std::to_string(c.curve.pole_count()) + " poles, " +
                           std::to_string(c.curve.interior_knots().size() + 2) +
                           " knots, polynomial; from Geom_BSplineCurve exactly";
  BOOST_TEST(has(r.out, head), head);
  BOOST_TEST(has(r.out, "  bit for bit: yes"));
  BOOST_TEST(number_after(line_with(r.out, "max distance to b "), "samples:") == 0.0);
  BOOST_TEST(has(r.out, "max distance to t at 1000 samples: 0 (same parameters)"));
  BOOST_TEST(has(r.out, "BSplineCurve"));  // cb is a DRAW curve that dump shows
  // verify: OCCT gives castel's curve back bit for bit, and the two evaluate alike.
  BOOST_TEST(has(line_with(r.out, "OCCT round trip bit for bit"), " ok"));
  BOOST_TEST(number_after(line_with(r.out, "kernel D0 vs OCCT"), "vs OCCT\\s+[0-9]+\\s+[-0-9.e+]+") < 1e-13);
  BOOST_TEST(has(r.out, "all checks passed"));
#if CASTEL_TEST_DRAW_WITH_CGAL
  BOOST_TEST(has(line_with(r.out, "kernel D0 vs exact"), " ok"));
#else
  BOOST_TEST(has(r.out, "not available, this build has no CGAL adapter"));
#endif
  // A circle: OCCT's rational quadratic, periodic, on the circle to rounding.
  BOOST_TEST(has(r.out, "ck: B-spline of degree 2, 6 poles, 4 knots, rational, periodic; from Geom_Circle exactly"));
  BOOST_TEST(number_after(line_with(r.out, "max distance to k "), "samples:") < 1e-12);
  BOOST_TEST(has(line_with(r.out, "max distance to k "), "(to the nearest point)"));
}

BOOST_AUTO_TEST_CASE(bad_arguments_say_how_and_return_1) {
  const Run r = draw("bad_arguments",
                     "pload ALL\npload -castel\ncircle c 0 0 0 5\nbox b 1 1 1\n"
                     "foreach cmd {{castel_analyze} {castel_analyze nothing} {castel_analyze c -preset foo} "
                     "{castel_analyze c -tol} {castel_analyze c -tol -1} {castel_tessellate p} "
                     "{castel_tessellate p c 0} {castel_tessellate p b 0.1} {castel_tessellate p c 0.1 -angle 200} "
                     "{castel_convert r} {castel_convert r b} {castel_verify} {castel_verify b}} {\n"
                     "  set code [catch $cmd msg]\n  puts \"\\[$cmd\\] $code $msg\"\n}\nputs alive");
  BOOST_TEST(r.code == 0);
  BOOST_TEST(has(r.out, "alive"));  // nothing crashed
  for (const std::string expected :
       {"[castel_analyze] 1 castel_analyze: give a DRAW curve or shape",
        "[castel_analyze nothing] 1 castel_analyze: 'nothing' is neither a 3D curve nor a shape of DRAW",
        "[castel_analyze c -preset foo] 1 castel_analyze: -preset = 'foo' must be occt or class-a",
        "[castel_analyze c -tol] 1 castel_analyze: -tol: a value must follow it",
        "[castel_analyze c -tol -1] 1 castel_analyze: -tol = -1 must be > 0",
        "[castel_tessellate p] 1 castel_tessellate: give a result name",
        "[castel_tessellate p c 0] 1 castel_tessellate: tol = 0 must be > 0",
        "[castel_tessellate p b 0.1] 1 castel_tessellate: 'b' is a shape but not an edge",
        "[castel_tessellate p c 0.1 -angle 200] 1 castel_tessellate: -angle must be in (0, 180] degrees",
        "[castel_convert r] 1 castel_convert: give a result name and a curve",
        "[castel_convert r b] 1 castel_convert: 'b' is not a 3D curve of DRAW",
        "[castel_verify] 1 castel_verify: give one curve", "[castel_verify b] 1 castel_verify: 'b' is not a 3D curve"})
    BOOST_TEST(has(r.out, expected), expected);
  BOOST_TEST(has(r.out, "usage: castel_tessellate result edge_or_curve tol [-angle DEG] [-max-len L]"));
}
