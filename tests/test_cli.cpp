#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <boost/test/unit_test.hpp>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "castel/json/document_json.hpp"
#if CASTEL_TEST_WITH_OCCT
#include "support_files.hpp"
#include "support_occt.hpp"
#include "support_process.hpp"
#endif

// Runs the castel binary the way a user does and checks what it prints and its exit code.
namespace {

struct Run {
  int code;
  std::string out, err;
};

Run cli(const std::string& args) {
  const std::string err_file = std::string(CASTEL_TEST_TMP) + "/stderr.txt";
  const std::string cmd = std::string(CASTEL_CLI) + " " + args + " 2>" + err_file;
  const castel::test::ShellRun shell = castel::test::run_shell(cmd);
  BOOST_REQUIRE(shell.opened);
  BOOST_REQUIRE(WIFEXITED(shell.status));  // never dies of a signal
  Run r{WEXITSTATUS(shell.status), shell.out, ""};
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(CASTEL_TEST_TMP) / name).string();
  std::ofstream(path) << text;
  return path;
}

const std::string sample = CASTEL_SOURCE_DIR "/data/samples/lecture.json";

}  // namespace

BOOST_AUTO_TEST_CASE(help_and_usage) {
  const Run h = cli("--help");
  BOOST_TEST(h.code == 0);
  BOOST_TEST(h.out.find("eval") != std::string::npos);
  const Run e = cli("eval --help");
  BOOST_TEST(e.code == 0);
  BOOST_TEST(e.out.find("--derivs") != std::string::npos);
  const Run none = cli("");
  BOOST_TEST(none.code == 2);
  const Run bad = cli("eval " + sample + " --n 1");
  BOOST_TEST(bad.code == 2);
  BOOST_TEST(bad.err.rfind("castel: error:", 0) == 0u);
}

// eval's JSON has the fields of DESIGN.md; the values are the curve's.
BOOST_AUTO_TEST_CASE(eval_json_and_csv) {
  const Run r = cli("eval " + sample + " --n 3 --derivs 2 --curve hood");
  BOOST_TEST(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  const auto& samples = j["curves"][0]["samples"];
  BOOST_TEST(j["curves"][0]["name"] == "hood");
  BOOST_TEST(samples.size() == 3u);
  // hood: poles (0,0) (40,12) (90,20) (140,24); B(1/2) = (66.25, 15), B'(1/2) = 3/4 (P3+P2-P1-P0) = (142.5, 24).
  BOOST_TEST(samples[1]["t"].get<double>() == 0.5);
  BOOST_TEST(samples[1]["d"][0][0].get<double>() == 66.25);
  BOOST_TEST(samples[1]["d"][0][1].get<double>() == 15.0);
  BOOST_TEST(samples[1]["d"][1][0].get<double>() == 142.5, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(samples[1]["d"][1][1].get<double>() == 24.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(samples[2]["d"][0][0].get<double>() == 140.0);
  BOOST_TEST(samples[1]["d"].size() == 3u);
  const Run c = cli("eval " + sample + " --at 0,1 --curve 4 --format csv");
  BOOST_TEST(c.code == 0, c.err);
  BOOST_TEST(c.out == "curve,t,extrapolated,x,y\nsill,0,0,360,20\nsill,1,0,360,19\n");
}

BOOST_AUTO_TEST_CASE(extrapolation_is_an_error_or_flagged) {
  const Run r = cli("eval " + sample + " --at 4 --curve boot");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err == "castel: error: curve boot: --at[0]: t = 4 is outside the domain [0, 3] (extrapolation policy: error); "
                       "give parameters inside it, or --extrapolate clamp or extend\n");
  const Run x = cli("eval " + sample + " --at 4 --curve boot --extrapolate extend");
  BOOST_TEST(x.code == 0, x.err);
  BOOST_TEST(nlohmann::json::parse(x.out)["curves"][0]["samples"][0]["extrapolated"] == true);
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_with_a_message) {
  const Run missing = cli("eval /nonexistent/file.json --n 3");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("/nonexistent/file.json: no such file; check the path") != std::string::npos, missing.err);
  const Run dir = cli(std::string("info ") + CASTEL_TEST_TMP + "/.json");
  BOOST_TEST(dir.code == 2);
  const std::string nan_doc = write_tmp("nan.json", R"({"castel": 1, "curves": [{"kind": "bezier", "poles": [[0, 0], [1, NaN]]}]})");
  const Run nan = cli("eval " + nan_doc + " --n 2");
  BOOST_TEST(nan.code == 2);
  BOOST_TEST(nan.err.find("malformed JSON") != std::string::npos, nan.err);
  const std::string dup = write_tmp("dup.json", R"({"castel": 1, "curves": [{"kind": "lagrange", "points": [[0, 0], [1, 1], [2, 0]], "params": [0, 1, 0]}]})");
  const Run d = cli("eval " + dup + " --n 2");
  BOOST_TEST(d.code == 2);
  BOOST_TEST(d.err.find("curves[0].params must be strictly increasing") != std::string::npos, d.err);
  const Run step = cli("info " + std::string(CASTEL_SOURCE_DIR) + "/data/none.stp");
  BOOST_TEST(step.code == 2);
#if CASTEL_TEST_WITH_OCCT
  BOOST_TEST(step.err == "castel: error: " CASTEL_SOURCE_DIR "/data/none.stp: no such file; check the path (a relative one starts from the current folder)\n");
#else
  BOOST_TEST(step.err.find("OCCT adapter") != std::string::npos, step.err);
#endif
  const Run nan_t = cli("eval " + sample + " --at 0.5,nan --curve hood");
  BOOST_TEST(nan_t.code == 2);
  BOOST_TEST(nan_t.err == "castel: error: curve hood: --at[1]: t is NaN; give numbers: --at 0,0.5,1\n");
  const Run unknown = cli("eval " + sample + " --n 2 --curve nosuch");
  BOOST_TEST(unknown.code == 2);
  BOOST_TEST(unknown.err == "castel: error: no curve is named 'nosuch'; run `castel info " + sample +
                              "` to list its curves (--curve takes a name or a 0-based index)\n");
}

namespace {

const std::string families = CASTEL_SOURCE_DIR "/data/samples/families.json";

// The points of `castel eval FILE --n N` for every curve: [curve][sample] -> point.
std::vector<std::vector<std::vector<double>>> sampled_points(const std::string& file, int n) {
  const Run r = cli("eval " + file + " --n " + std::to_string(n));
  BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
  std::vector<std::vector<std::vector<double>>> out;
  const auto doc = nlohmann::json::parse(r.out);  // kept alive: parse(...)["curves"] would dangle
  for (const auto& c : doc["curves"]) {
    out.emplace_back();
    for (const auto& s : c["samples"]) out.back().push_back(s["d"][0].get<std::vector<double>>());
  }
  return out;
}

}  // namespace

// convert --to bspline writes one B-spline per curve that evaluates as the source did.
BOOST_AUTO_TEST_CASE(convert_writes_the_canonical_bspline) {
  const std::string out = std::string(CASTEL_TEST_TMP) + "/families_bspline.json";
  const Run r = cli("convert " + families + " " + out + " --to bspline");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out.find("curve nat (natural_cubic): bspline of degree 3") != std::string::npos, r.out);
  std::ifstream in(out);
  const auto doc = nlohmann::json::parse(in);
  BOOST_REQUIRE(doc["curves"].size() == 14u);
  for (const auto& c : doc["curves"]) BOOST_TEST(c["kind"] == "bspline");
  BOOST_TEST(doc["wires"][0]["curves"] == nlohmann::json::parse("[0, 1]"));
  const auto a = sampled_points(families, 33), b = sampled_points(out, 33);
  BOOST_REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < a[i].size(); ++k)
      for (std::size_t j = 0; j < 2; ++j)
        BOOST_TEST(std::fabs(a[i][k][j] - b[i][k][j]) <= 1e-12 * (1 + std::fabs(a[i][k][j])), "curve " << i);  // sizes ~1..100
}

// convert --to bezier cuts B-splines at their knots; a wire keeps the pieces in order.
BOOST_AUTO_TEST_CASE(convert_writes_bezier_pieces) {
  const std::string out = std::string(CASTEL_TEST_TMP) + "/families_bezier.json";
  const Run r = cli("convert " + families + " " + out + " --to bezier");
  BOOST_TEST(r.code == 0, r.err);
  std::ifstream in(out);
  const auto doc = nlohmann::json::parse(in);
  // roof has one interior knot: two cubic pieces, roof.0 and roof.1, and a wire "roof".
  BOOST_TEST(doc["curves"][0]["name"] == "roof.0");
  BOOST_TEST(doc["curves"][1]["name"] == "roof.1");
  BOOST_TEST(doc["curves"][0]["poles"][0] == nlohmann::json::parse("[0, 0]"));
  BOOST_TEST(doc["curves"][1]["poles"][3] == nlohmann::json::parse("[4, 0]"));
  for (const auto& c : doc["curves"]) BOOST_TEST(c["kind"] == "bezier");
  bool roof = false, profile = false;
  for (const auto& w : doc["wires"]) {
    if (w["name"] == "roof") roof = w["curves"] == nlohmann::json::parse("[0, 1]");
    if (w["name"] == "profile") profile = w["curves"] == nlohmann::json::parse("[0, 1, 2]");
  }
  BOOST_TEST(roof);
  BOOST_TEST(profile);
}

// A Hermite spline sampled from one cubic has removable knots: --tol removes them.
BOOST_AUTO_TEST_CASE(convert_tol_removes_knots) {
  // C(t) = (t, t^3) on [0, 2], C'(t) = (1, 3 t^2).
  const std::string in = write_tmp("one_cubic.json", R"({"castel": 1, "curves": [{"name": "c", "kind": "hermite",
      "points": [[0, 0], [1, 1], [2, 8]], "tangents": [[1, 0], [1, 3], [1, 12]], "params": [0, 1, 2]}]})");
  const std::string out = std::string(CASTEL_TEST_TMP) + "/one_cubic_out.json";
  const Run r = cli("convert " + in + " " + out + " --tol 1e-9");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(r.out == "curve c (hermite): bspline of degree 3, 4 poles, 3 knots removed\n");
  const Run exact = cli("convert " + in + " - ");
  BOOST_TEST(exact.code == 0, exact.err);
  BOOST_TEST(nlohmann::json::parse(exact.out)["curves"][0]["poles"].size() == 7u);
  const Run bad = cli("convert " + in + " out.dxf");
  BOOST_TEST(bad.code == 2);
  BOOST_TEST(bad.err == "castel: error: out.dxf: convert writes curve documents (.json, .stp .step .igs .iges .brep); name the "
                       "output with one of those extensions, or '-' for standard output\n");
}

// fit reports the lecture's error E = sum e_i, e_i = |F(x_i) - f(x_i)|, and its largest e_i,
// for the curve it writes.
BOOST_AUTO_TEST_CASE(fit_reports_the_lecture_error) {
  std::string csv = "x,y\n";
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i <= 60; ++i) {
    const double x = i / 10.0;
    points.push_back({x, std::sin(x)});
    csv += std::to_string(x) + "," + std::to_string(std::sin(x)) + "\n";
  }
  const std::string in = write_tmp("sine.csv", csv);
  for (const std::string mode : {"--tol 1e-3", "--poles 8", "--interpolate"}) {
    const std::string out = std::string(CASTEL_TEST_TMP) + "/sine_fit.json";
    const Run r = cli("fit " + in + " " + mode + " -o " + out + " --format json");
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
    const auto report = nlohmann::json::parse(r.out);
    const auto params = report["params"].get<std::vector<double>>();
    BOOST_REQUIRE(params.size() == points.size());
    const castel::Document doc = castel::json::read_document_file(out);
    const auto& curve = std::get<castel::BSpline<2>>(std::get<castel::DocumentOf<2>>(doc).curves[0].curve);
    BOOST_TEST(report["poles"].get<int>() == curve.pole_count());
    double total = 0, largest = 0;
    std::size_t where = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto c = curve.evaluate(params[i]);
      const double e = std::hypot(c[0] - std::stod(std::to_string(points[i][0])),
                                  c[1] - std::stod(std::to_string(points[i][1])));
      total += e;
      if (e > largest) largest = e, where = i;
    }
    BOOST_TEST(report["error"]["total"].get<double>() == total, boost::test_tools::tolerance(1e-9) << mode);
    BOOST_TEST(report["error"]["max"].get<double>() == largest, boost::test_tools::tolerance(1e-9) << mode);
    if (largest > 1e-12) BOOST_TEST(report["error"]["max_index"].get<std::size_t>() == where);
    if (mode == "--tol 1e-3") BOOST_TEST(largest <= 1e-3);
    if (mode == "--poles 8") BOOST_TEST(curve.pole_count() == 8);
    if (mode == "--interpolate") BOOST_TEST(largest <= 1e-12);
  }
  const Run text = cli("fit " + in + " --poles 8 -o -");
  BOOST_TEST(text.code == 0, text.err);
  BOOST_TEST(text.err.find("fit: 61 points, degree 3, 8 poles\nerror: E = sum of e_i = ") == 0u, text.err);
  const Run none = cli("fit " + in + " -o -");
  BOOST_TEST(none.code == 2);
  BOOST_TEST(none.err == "castel: error: fit needs one of --interpolate, --tol X, --poles N; e.g. castel fit " + in +
                           " --tol 0.01 -o -\n");
  const std::string bad = write_tmp("bad.csv", "1,2\n3,x\n");
  const Run b = cli("fit " + bad + " --interpolate -o -");
  BOOST_TEST(b.code == 2);
  BOOST_TEST(b.err == "castel: error: " + bad + ":2: '3,x' is not a row of numbers; remove it (only the first line may be a header)\n");
  const std::string two = write_tmp("two.csv", "# two points\n0,0\n1,1\n");
  const Run t = cli("fit " + two + " --tol 0.1 -o -");
  BOOST_TEST(t.code == 2);
  BOOST_TEST(t.err == "castel: error: " + two + ": points: degree 3 needs at least 4, got 2; give more points or a lower --degree\n");
}

// The points file: columns by their header names, blanks in .txt, a BOM, and messages that
// name the file and line or the option at fault.
BOOST_AUTO_TEST_CASE(fit_reads_points_files_as_written) {
  const std::string out = std::string(CASTEL_TEST_TMP) + "/yx_fit.json";
  const std::string yx = write_tmp("yx.csv", "y,x\n0,1\n1,2\n0,3\n1,4\n");
  const Run r = cli("fit " + yx + " --interpolate --degree 1 -o " + out);
  BOOST_REQUIRE_MESSAGE(r.code == 0, r.err);
  std::ifstream in(out);
  const auto doc = nlohmann::json::parse(in);
  BOOST_TEST(doc["curves"][0]["poles"][0] == nlohmann::json::parse("[1, 0]"));
  BOOST_TEST(doc["curves"][0]["poles"][3] == nlohmann::json::parse("[4, 1]"));
  const std::string txt = write_tmp("blanks.TXT", "\xEF\xBB\xBF# x y\n0\t0\n1  1\n+2 0\n3 1\n");
  const Run b = cli("fit " + txt + " --interpolate -o -");
  BOOST_TEST(b.code == 0, b.err);
  const std::string twice = write_tmp("twice.csv", "t,x,y,t\n0,0,0,0\n");
  BOOST_TEST(cli("fit " + twice + " --interpolate -o -").err ==
             "castel: error: " + twice + ":1: header names column 't' twice; keep one of them\n");
  const std::string huge = write_tmp("huge.csv", "0,0\n2,1e400\n");
  BOOST_TEST(cli("fit " + huge + " --interpolate -o -").err ==
             "castel: error: " + huge + ":2: value 2 '1e400' is out of the range of double; scale the points\n");
  const std::string back = write_tmp("back.csv", "t,x,y\n0,0,0\n1,1,1\n0.5,2,0\n2,3,1\n");
  BOOST_TEST(cli("fit " + back + " --interpolate -o -").err ==
             "castel: error: " + back + ":4: t = 0.5 must be greater than t = 1 on line 3 (parameters increase); sort the rows by t, or remove the t column\n");
  const std::string header3 = write_tmp("header3.csv", "x,y,z\n0,0\n");
  BOOST_TEST(cli("fit " + header3 + " --interpolate -o -").err ==
             "castel: error: " + header3 + ":2: 2 values, but the header has 3; give every row as many values\n");
  BOOST_TEST(cli("fit " + yx + " --interpolate -o fit.dxf").err ==
             "castel: error: fit.dxf: fit writes curve documents (.json, .stp .step .igs .iges .brep); name the output "
                 "with one of those extensions, or '-' for standard output\n");
  const Run many = cli("fit " + yx + " --poles 10 -o -");
  BOOST_TEST(many.code == 2);
  BOOST_TEST(many.err == "castel: error: --poles 10: at most one per point, and " + yx + " has 4; give --poles 4 or fewer, or --interpolate\n");
  const Run nan = cli("fit " + yx + " --tol nan -o -");
  BOOST_TEST(nan.code == 2);
  BOOST_TEST(nan.err.find("--tol") != std::string::npos, nan.err);
}

// Piece names NAME.k must not take another curve's name.
BOOST_AUTO_TEST_CASE(convert_keeps_names_unique) {
  const std::string in = write_tmp("clash.json", R"({"castel": 1, "curves": [
      {"name": "a", "kind": "polyline", "points": [[0, 0], [1, 1], [2, 0]]},
      {"name": "a.0", "kind": "bezier", "poles": [[0, 0], [1, 1]]}]})");
  const Run r = cli("convert " + in + " - --to bezier");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err == "castel: error: curve a (polyline): its piece 0 would be named a.0, which another curve "
                      "has; rename one of them\n");
}

#if CASTEL_TEST_WITH_OCCT
// STEP, IGES and BREP files through the commands: info counts what OCCT's own exploration
// counts, convert writes and reads them keeping every number, eval prints only JSON.
namespace {
const std::string real_files = castel::test::real_files_dir().string() + "/";
}

BOOST_AUTO_TEST_CASE(info_on_real_files_counts_what_occt_explores, *boost::unit_test::precondition(castel::test::have_real_files())) {
  for (const std::string file : {"occt_screw.stp", "key_k1_catia.stp", "occt_hammer.igs", "napa_hull_patches.igs"}) {
    const Run r = cli("info " + real_files + file);
    BOOST_TEST(r.code == 0, r.err);
    const std::string header = r.out.substr(0, r.out.find('\n'));
    // "FILE: STEP, 3D, units mm, 10 faces, 22 edges: 22 curves, 0 skipped; 10 wires (10 closed)"
    int faces = -1, edges = -1, curves = -1, skipped = -1;
    const auto at = header.find(", units ");
    BOOST_REQUIRE(at != std::string::npos);
    char unit[16] = {};
    BOOST_REQUIRE(std::sscanf(header.c_str() + at, ", units %15s %d faces, %d edges: %d curves, %d skipped", unit, &faces,
                              &edges, &curves, &skipped) == 5);
    std::string u(unit);
    u.pop_back();  // the comma
    const double mm = u == "mm" ? 1.0 : u == "inch" ? 25.4 : u == "m" ? 1000.0 : 0.0;
    BOOST_REQUIRE(mm > 0);
    const castel::test::Exploration x = castel::test::explore(real_files + file, mm);
    BOOST_TEST(faces == x.faces, file);
    BOOST_TEST(edges == x.edges, file);
    BOOST_TEST(curves == x.edges - x.degenerated - x.without_curve, file);
    BOOST_TEST(skipped == x.degenerated + x.without_curve, file);
    // One line per curve.
    std::size_t listed = 0;
    for (auto p = r.out.find("\n  ["); p != std::string::npos; p = r.out.find("\n  [", p + 1)) ++listed;
    BOOST_TEST(listed == static_cast<std::size_t>(curves), file);
  }
}

BOOST_AUTO_TEST_CASE(convert_writes_and_reads_step_iges_and_brep) {
  const std::string tmp = CASTEL_TEST_TMP;
  const Run json = cli("convert " + sample + " -");
  BOOST_REQUIRE(json.code == 0);
  const auto want = nlohmann::json::parse(json.out)["curves"];
  for (const std::string ext : {"stp", "igs", "brep"}) {
    const std::string file = tmp + "/lecture." + ext;
    const Run w = cli("convert " + sample + " " + file);
    BOOST_TEST(w.code == 0, w.err);
    const Run back = cli("convert " + file + " -");
    BOOST_TEST(back.code == 0, back.err);
    const auto got = nlohmann::json::parse(back.out)["curves"];
    BOOST_REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      BOOST_TEST(got[i]["knots"] == want[i]["knots"], ext << " curve " << i);
      BOOST_TEST(got[i]["degree"] == want[i]["degree"], ext << " curve " << i);
      // The lecture's curves are planar: z = 0 in the file.
      BOOST_REQUIRE(got[i]["poles"].size() == want[i]["poles"].size());
      for (std::size_t k = 0; k < want[i]["poles"].size(); ++k) {
        const auto& p = want[i]["poles"][k];
        const auto& q = got[i]["poles"][k];
        BOOST_TEST((q[0] == p[0] && q[1] == p[1] && q[2] == 0.0), ext << " curve " << i << " pole " << k);
      }
      if (want[i].contains("weights")) BOOST_TEST(got[i]["weights"] == want[i]["weights"], ext << " curve " << i);
      if (ext == "stp") BOOST_TEST(got[i]["name"] == want[i]["name"], ext << " curve " << i);  // IGES, BREP: no names
    }
    // The lecture's silhouette is a chain of curves that meet: every format keeps it.
    const auto wires = nlohmann::json::parse(back.out)["wires"];
    BOOST_REQUIRE(wires.size() == 1u);
    BOOST_TEST(wires[0]["curves"] == nlohmann::json::parse(json.out)["wires"][0]["curves"], ext);
  }
}

// Between a document and a file, convert keeps each curve as it is (--to keep): the four
// periodic curves of families.json stay periodic through BREP and STEP; --to bspline clamps.
BOOST_AUTO_TEST_CASE(convert_keeps_periodic_curves_in_files) {
  const std::string families = CASTEL_SOURCE_DIR "/data/samples/families.json";
  auto periodic = [](const std::string& json) {
    int n = 0;
    const auto doc = nlohmann::json::parse(json);  // kept: a range-for over parse(...)["curves"] would dangle
    for (const auto& c : doc["curves"]) n += c["periodic"].get<bool>() ? 1 : 0;
    return n;
  };
  for (const std::string ext : {"brep", "stp"}) {
    const std::string file = std::string(CASTEL_TEST_TMP) + "/families." + ext;
    const Run w = cli("convert " + families + " " + file);
    BOOST_TEST(w.code == 0, w.err);
    BOOST_TEST(w.err.find("castel: warning: " + file + ": the document is 2D") == 0u, w.err);
    const Run back = cli("convert " + file + " -");
    BOOST_TEST(back.code == 0, back.err);
    BOOST_TEST(periodic(back.out) == 4, ext);
    BOOST_TEST(cli("convert " + families + " " + file + " --to bspline").code == 0);
    BOOST_TEST(periodic(cli("convert " + file + " -").out) == 0, ext);
  }
  const Run tol = cli("convert " + families + " x.stp --tol 1e-3");
  BOOST_TEST(tol.code == 2);
  BOOST_TEST(tol.err == "castel: error: --tol needs --to bspline or --to bezier; add one, or leave --tol out\n");
}

BOOST_AUTO_TEST_CASE(eval_on_a_step_file_prints_only_json, *boost::unit_test::precondition(castel::test::have_real_files())) {
  const Run r = cli("eval " + real_files + "occt_screw.stp --n 3 --derivs 1 --curve 0");
  BOOST_TEST(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);  // OCCT's own messages stay out of stdout
  BOOST_TEST(j["curves"][0]["samples"].size() == 3u);
  const Run raw = cli("info --raw " + real_files + "b1_euclid.stp");
  BOOST_TEST(raw.code == 0, raw.err);
  BOOST_TEST(raw.out.find("414 faces, 1161 edges") != std::string::npos, raw.out.substr(0, 200));
}

BOOST_AUTO_TEST_CASE(bad_cad_files_exit_2) {
  std::string noise(3000, '\0');
  unsigned state = 12345;
  for (auto& ch : noise) ch = static_cast<char>((state = state * 1103515245u + 12345u) >> 16);
  for (const std::string ext : {"stp", "igs", "brep"}) {
    const std::string f = write_tmp("noise." + ext, noise);
    const Run r = cli("info " + f);
    BOOST_TEST(r.code == 2, ext);
    BOOST_TEST(r.err.rfind("castel: error: " + f + ": ", 0) == 0u, r.err);
    BOOST_TEST(r.out.empty(), r.out);
  }
  const Run dir = cli(std::string("eval ") + CASTEL_TEST_TMP + " --n 2");
  BOOST_TEST(dir.code == 2);
  // A parameter line shifted by a shortened real made OCCT 7.6.3's IGES reader segfault
  // (IGESGeom_BSplineCurve::Init): with OCCT's signal handlers it reports the entity instead.
  const Run shifted = cli("info " CASTEL_SOURCE_DIR "/tests/data/bad/shifted_parameter_segfault.igs");
  BOOST_TEST(shifted.code == 0, shifted.err);
  BOOST_TEST(shifted.out.find(": IGES, 3D, units mm, 0 faces, 0 edges: 0 curves") != std::string::npos, shifted.out);
  BOOST_TEST(shifted.out.find("OCCT fail: Parameter data : parameter 2 (Degree of basis functions)") != std::string::npos,
             shifted.out);
  BOOST_TEST(shifted.out.find("OCCT made no edge of entity D1 (IGESBasic_Group)") != std::string::npos, shifted.out);
}
#endif

#if CASTEL_TEST_WITH_VERIFY
// castel verify: the kernel and OCCT against exact arithmetic. Random curves pass; a kernel
// result moved on purpose (--perturb, hidden) is caught: exit 1 and the check named.
BOOST_AUTO_TEST_CASE(verify_passes_and_catches_a_perturbed_kernel) {
  // 40 random curves pass every check: the kernel within its limits of exact arithmetic and
  // no further from it than OCCT, the OCCT round trip, CGAL's own Bézier points.
  const Run r = cli("verify --random 40 --seed 1 --format json");
  BOOST_TEST(r.code == 0, r.out + r.err);
  const auto j = nlohmann::json::parse(r.out);
  BOOST_TEST(j["curves"] == 40);
  BOOST_TEST(j["ok"] == true);
  auto check = [](const nlohmann::json& doc, const std::string& what) {
    for (const auto& c : doc["checks"])
      if (c["what"] == what) return c;
    return nlohmann::json();
  };
  for (const auto& c : j["checks"]) {
    BOOST_TEST(c["ok"] == true, c.dump());
    BOOST_TEST(c["n"].get<int>() > 0, c.dump());
  }
  BOOST_TEST(j["checks"].size() == 14u);
  // Moved by 1e-10 of the size, the kernel's points fail their checks: exit 1.
  const Run bad = cli("verify --random 12 --seed 1 --perturb 1e-10 --format json");
  BOOST_TEST(bad.code == 1, bad.err);
  const auto b = nlohmann::json::parse(bad.out);
  BOOST_TEST(b["ok"] == false);
  BOOST_TEST(check(b, "kernel D0 vs exact, degree <= 7")["ok"] == false);
  BOOST_TEST(check(b, "kernel D0 vs exact, degree <= 7")["max_rel"].get<double>() >= 1e-10 * 0.999);
  BOOST_TEST(check(b, "kernel D0 vs exact, degree > 7")["ok"] == false);
  // The bundled samples pass every check (their Lagrange curves have no exact reference here).
  const Run docs = cli("verify " + sample + " " CASTEL_SOURCE_DIR "/data/samples/families.json");
  BOOST_TEST(docs.code == 0, docs.out + docs.err);
  BOOST_TEST(docs.out.find("castel verify: 18 curves (2 Lagrange curves skipped)") == 0u, docs.out);
  BOOST_TEST(cli("verify").err == "castel: error: verify needs FILE... or --random N; e.g. castel verify --random 100 --seed 1\n");
}

BOOST_AUTO_TEST_CASE(verify_on_real_files, *boost::unit_test::precondition(castel::test::have_real_files())) {
  for (const std::string file : {"occt_screw.stp", "occt_hammer.igs", "key_k1_catia.stp"}) {
    const Run r = cli("verify " + real_files + file);
    BOOST_TEST(r.code == 0, file << ": " << r.out + r.err);
  }
}
#endif

// castel analyze: every joint, knot and seam, worst first; JSON as DESIGN.md; --fail-on.
BOOST_AUTO_TEST_CASE(analyze_the_bundled_sample) {
  // With no FILE: the car-body sample (data/samples/README.md states its continuity).
  const Run carbody = cli("analyze");
  BOOST_TEST(carbody.code == 0, carbody.err);
  BOOST_TEST(carbody.out.find("carbody.json: 65 places (12 joints, 52 knots, 1 seam): G3 8, G2 49, G1 5, G0 3, gaps 0\n") !=
                 std::string::npos,
             carbody.out);
  const Run text = cli("analyze " + sample);
  BOOST_TEST(text.code == 0, text.err);
  BOOST_TEST(text.out.find("lecture.json: 7 places (5 joints, 2 knots, 0 seams): G3 0, G2 1, G1 2, G0 4, gaps 0\n"
                            "  tolerances: position 0.001 mm, angle 0.0573 deg, curvature 1%, derivatives 0.001\n") != std::string::npos,
             text.out);
  // Worst first: the closing corner sill -> hood (163 degrees) heads the table.
  BOOST_TEST(text.out.find("place: reason\n  G0   C0   0          163.3      125.3    -          -          -         "
                           "joint sill -> hood (wire side_silhouette): corner: tangents differ\n") != std::string::npos,
             text.out);
  // The wire's summary: its joints and its curves' knots (the sill's corner; the shoulder is in no wire).
  BOOST_TEST(text.out.find("  1 wire, worst first:\n  G0   wire side_silhouette: closed, 5 curves; 5 joints, 1 knot, "
                           "0 seams: G3 0, G2 0, G1 2, G0 4, gaps 0; worst joint sill -> hood\n") != std::string::npos,
             text.out);
  const Run worst = cli("analyze " + sample + " --worst 2");
  BOOST_TEST(worst.out.find("  ... and 5 better places\n") != std::string::npos, worst.out);
  const Run summaries = cli("analyze " + sample + " --worst 0");  // the summary and tolerance lines only
  BOOST_TEST(std::count(summaries.out.begin(), summaries.out.end(), '\n') == 2, summaries.out);
  const Run json = cli("analyze " + sample + " --format json");
  BOOST_TEST(json.code == 0, json.err);
  const auto j = nlohmann::json::parse(json.out);
  const auto& file = j["files"][0];
  BOOST_TEST(file["joints"].size() == 5u);  // the closed wire side_silhouette
  for (const auto& joint : file["joints"])
    for (const char* key : {"curves", "t", "point", "gap", "angle_deg", "speed_ratio", "curvature", "curvature_rel", "C", "G"})
      BOOST_TEST(joint.contains(key), key);
  BOOST_TEST(file["joints"][0]["curves"] == nlohmann::json({"sill", "hood"}));
  BOOST_TEST(file["joints"][0]["angle_deg"].get<double>() > 160.0);
  // The shoulder's simple knot of a cubic: C2 and G2 (its dK/ds jumps).
  bool shoulder = false;
  for (const auto& c : file["curves"])
    if (c["name"] == "shoulder") {
      shoulder = true;
      BOOST_TEST(c["knots"].size() == 1u);
      BOOST_TEST(c["knots"][0]["C"] == 2);
      BOOST_TEST(c["knots"][0]["G"] == 2);
      BOOST_TEST(c["knots"][0]["multiplicity"] == 1);
    }
  BOOST_TEST(shoulder);
  BOOST_TEST(file["curves"].size() == 6u);  // every curve, knots or not
  BOOST_TEST(file["counts"]["joints"] == 5);
  BOOST_TEST(file["wires"][0]["G"] == 0);
  BOOST_TEST(file["wires"][0]["closed"] == true);
  BOOST_TEST(file["tolerances"]["position"] == 0.001);
  BOOST_TEST(cli("analyze " + sample + " --fail-on G0").code == 0);
  BOOST_TEST(cli("analyze " + sample + " --fail-on G1").code == 1);
  BOOST_TEST(cli("analyze " + sample + " --preset class-a --tol-angle 0.05").code == 0);
  BOOST_TEST(cli("analyze " + sample + " --fail-on G4").code == 2);
}

// The gap tolerance is in millimetres unless told otherwise, converted to each file's unit;
// a wire says whether it is closed, else its ends decide.
BOOST_AUTO_TEST_CASE(analyze_takes_the_files_unit_and_its_wires_closure) {
  // Two lines in metres meeting with a gap of 0.4 mm, and back to the start.
  const std::string metres = write_tmp("metres.json", R"({"castel": 1, "units": "m", "curves": [
      {"name": "a", "kind": "polyline", "points": [[0, 0], [1, 0]]},
      {"name": "b", "kind": "polyline", "points": [[1.0004, 0], [0, 0]]}],
    "wires": [{"name": "w", "curves": ["a", "b"]}]})");
  const auto analysed = [&](const std::string& args) {
    const Run r = cli("analyze " + metres + " --format json " + args);
    BOOST_TEST(r.code == 0, r.err);
    return nlohmann::json::parse(r.out)["files"][0];
  };
  const auto mm = analysed("");
  BOOST_TEST(mm["tolerances"]["position"].get<double>() == 1e-6, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(mm["counts"]["gaps"] == 1);  // 0.4 mm is above 0.001 mm
  BOOST_TEST(mm["joints"].size() == 2u);  // closed: b ends where a starts
  BOOST_TEST(analysed("--tol-pos 0.5")["counts"]["gaps"] == 0);  // 0.5 mm
  BOOST_TEST(analysed("--tol-units file")["counts"]["gaps"] == 0);  // 0.001 m
  BOOST_TEST(analysed("--tol-pos 0.01 --tol-units inch")["counts"]["gaps"] == 1);  // 0.254 mm
  const Run text = cli("analyze " + metres);
  BOOST_TEST(text.out.find("  tolerances: position 1e-06 m (0.001 mm), angle") != std::string::npos, text.out);
  // Said open, the wire has one joint; said closed, two even where its ends are apart.
  const std::string open = write_tmp("open.json", R"({"castel": 1, "curves": [
      {"name": "a", "kind": "polyline", "points": [[0, 0], [1, 0]]},
      {"name": "b", "kind": "polyline", "points": [[1, 0], [0, 0]]}],
    "wires": [{"name": "w", "curves": ["a", "b"], "closed": false}]})");
  const Run o = cli("analyze " + open + " --format json");
  BOOST_TEST(nlohmann::json::parse(o.out)["files"][0]["joints"].size() == 1u, o.out);
  const std::string apart = write_tmp("apart.json", R"({"castel": 1, "curves": [
      {"name": "a", "kind": "polyline", "points": [[0, 0], [1, 0]]},
      {"name": "b", "kind": "polyline", "points": [[1, 0], [1, 1]]}],
    "wires": [{"name": "w", "curves": ["a", "b"], "closed": true}]})");
  const Run c = cli("analyze " + apart + " --format json");
  const auto joints = nlohmann::json::parse(c.out)["files"][0]["joints"];
  BOOST_TEST(joints.size() == 2u, c.out);
  BOOST_TEST(joints[0]["G"] == -1);  // the closing joint: a gap of 1.414
  BOOST_TEST(joints[0]["gap"].get<double>() == std::sqrt(2.0), boost::test_tools::tolerance(1e-15));
  // One curve said to be closed whose ends are apart: its closing joint is the gap.
  const std::string one = write_tmp("one.json", R"({"castel": 1, "curves": [
      {"name": "a", "kind": "polyline", "points": [[0, 0], [1, 0], [1, 1]]}],
    "wires": [{"name": "w", "curves": ["a"], "closed": true}]})");
  const auto one_file = nlohmann::json::parse(cli("analyze " + one + " --format json").out)["files"][0];
  BOOST_TEST(one_file["joints"].size() == 1u);
  BOOST_TEST(one_file["wires"][0]["G"] == -1);
  // Not said, its ends apart: open, nothing measured at its closure; G and C are null.
  const std::string unsaid = write_tmp("unsaid.json", R"({"castel": 1, "curves": [
      {"name": "a", "kind": "bezier", "poles": [[0, 0], [1, 0], [1, 1]]}],
    "wires": [{"name": "w", "curves": ["a"]}]})");
  const auto unsaid_file = nlohmann::json::parse(cli("analyze " + unsaid + " --format json").out)["files"][0];
  BOOST_TEST(unsaid_file["joints"].size() == 0u);
  BOOST_TEST(unsaid_file["wires"][0]["closed"] == false);
  BOOST_TEST(unsaid_file["wires"][0]["G"].is_null());
  const std::string furlongs = write_tmp("furlongs.json", R"({"castel": 1, "units": "furlong", "curves": [
      {"kind": "polyline", "points": [[0, 0], [1, 0]]}]})");
  const Run u = cli("analyze " + furlongs);
  BOOST_TEST(u.code == 2);
  BOOST_TEST(u.err == "castel: error: " + furlongs + ": units: 'furlong' is no length unit castel knows; give "
                                                     "--tol-units file to take the tolerances in its own unit, or set the file's unit to one of those "
                                                     "`castel analyze --help` lists\n",
             u.err);
  BOOST_TEST(cli("analyze " + furlongs + " --tol-units file").code == 0);
}

// --comb: each curve's curvature comb in the JSON, at one scale for the file.
BOOST_AUTO_TEST_CASE(analyze_gives_the_curvature_combs) {
  const Run r = cli("analyze " + sample + " --format json --comb 4");
  BOOST_TEST(r.code == 0, r.err);
  const auto file = nlohmann::json::parse(r.out)["files"][0];
  const double scale = file["comb_scale"].get<double>();
  BOOST_TEST(scale > 0);
  for (const auto& c : file["curves"]) {
    BOOST_TEST(c.contains("comb"), c["name"]);
    for (const auto& tooth : c["comb"]) {
      // A tooth is the curvature times the scale long, normal to the curve.
      const double k = tooth["curvature"].get<double>();
      const double dx = tooth["tip"][0].get<double>() - tooth["point"][0].get<double>();
      const double dy = tooth["tip"][1].get<double>() - tooth["point"][1].get<double>();
      BOOST_TEST(std::hypot(dx, dy) == std::abs(k) * scale, boost::test_tools::tolerance(1e-9));
    }
  }
  // The hood (a cubic Bézier, one span) has 5 teeth; the sill (2 segments) 2 x 5, all straight.
  BOOST_TEST(file["curves"][0]["comb"].size() == 5u);
  BOOST_TEST(file["curves"][4]["comb"].size() == 10u);
  BOOST_TEST(file["curves"][4]["comb"][3]["curvature"] == 0.0);
  const Run text = cli("analyze " + sample + " --comb 4");
  BOOST_TEST(text.code == 2);
  BOOST_TEST(text.err == "castel: error: --comb: the comb data is JSON; add --format json or --format jsonl\n", text.err);
}

// castel tessellate: DESIGN.md's JSON and more, the other formats well formed, errors exit 2.
namespace {

// Two 3D Bézier curves chained by a wire whose joint has a gap of 0.01.
const char* const gapped_wire =
    R"({"castel": 1, "curves": [{"name": "a", "kind": "bezier", "poles": [[0, 0, 0], [1, 1, 0], [2, 0, 1]]},
                                {"name": "b", "kind": "bezier", "poles": [[2, 0, 1.01], [3, 1, 1], [4, 0, 0]]}],
        "wires": [{"name": "w", "curves": ["a", "b"]}]})";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    out.push_back(text.substr(at, end - at));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(tessellate_json_has_the_designs_fields) {
  const Run r = cli("tessellate " + sample + " --tol 0.01");
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  BOOST_TEST(j["tol"].get<double>() == 0.01);
  BOOST_TEST(j["units"] == "mm");
  BOOST_TEST_REQUIRE(j["curves"].size() == 6u);
  for (const auto& c : j["curves"]) {
    const std::size_t n = c["points"].size();
    BOOST_TEST(n >= 2u);
    BOOST_TEST(c["params"].size() == n);
    BOOST_TEST(c["deviation_bounds"].size() == n - 1);
    BOOST_TEST(c["segments"].get<std::size_t>() == n - 1);
    BOOST_TEST(c["max_deviation"].get<double>() <= 0.01);
    double largest = 0;
    for (const auto& b : c["deviation_bounds"]) largest = std::max(largest, b.get<double>());
    BOOST_TEST(c["max_deviation"].get<double>() == largest);
    BOOST_TEST(c["n_star"].get<double>() >= 0.0);
    BOOST_TEST(c["forced"][0].get<std::size_t>() == 0u);
    for (std::size_t i = 0; i + 1 < n; ++i) BOOST_TEST(c["params"][i].get<double>() < c["params"][i + 1].get<double>());
  }
  // hood: poles (0,0) (40,12) (90,20) (140,24), curved: N* > 0 and at least N* segments, near it.
  const auto& hood = j["curves"][0];
  BOOST_TEST(hood["name"] == "hood");
  BOOST_TEST(hood["points"][0] == nlohmann::json::parse("[0.0, 0.0]"));
  BOOST_TEST(hood["points"].back() == nlohmann::json::parse("[140.0, 24.0]"));
  BOOST_TEST(hood["n_star"].get<double>() > 4.0);
  BOOST_TEST(hood["segments"].get<double>() <= 1.5 * hood["n_star"].get<double>() + 2);
  // The sample's wire is closed and meets at every joint: watertight, its last point its first.
  BOOST_TEST_REQUIRE(j["wires"].size() == 1u);
  const auto& w = j["wires"][0];
  BOOST_TEST(w["name"] == "side_silhouette");
  BOOST_TEST(w["closed"] == true);
  BOOST_TEST(w["watertight"] == true);
  BOOST_TEST(w["points"].front() == w["points"].back());
  BOOST_TEST(w["joints"].size() == w["curves"].size());
  // --curve: one curve, no wire; -o writes the file.
  const std::string out = std::string(CASTEL_TEST_TMP) + "/hood.tess.json";
  const Run one = cli("tessellate " + sample + " --tol 0.01 --curve hood -o " + out);
  BOOST_TEST_REQUIRE(one.code == 0, one.err);
  BOOST_TEST(one.out.empty());
  std::ifstream f(out);
  const auto k = nlohmann::json::parse(f);
  BOOST_TEST(k["curves"].size() == 1u);
  BOOST_TEST(k["curves"][0]["points"] == hood["points"]);
  BOOST_TEST(k["wires"].empty());
  // The options reach the tessellation: a length limit gives more, shorter segments.
  const Run limited = cli("tessellate " + sample + " --tol 0.01 --curve hood --max-len 5 --angle 2 --min-points 40");
  BOOST_TEST_REQUIRE(limited.code == 0, limited.err);
  const auto lj = nlohmann::json::parse(limited.out);
  const auto& lp = lj["curves"][0]["points"];
  BOOST_TEST(lp.size() >= 40u);
  for (std::size_t i = 0; i + 1 < lp.size(); ++i)
    BOOST_TEST(std::hypot(lp[i + 1][0].get<double>() - lp[i][0].get<double>(),
                          lp[i + 1][1].get<double>() - lp[i][1].get<double>()) <= 5.0);
}

BOOST_AUTO_TEST_CASE(tessellate_wires_report_their_gaps) {
  const std::string doc = write_tmp("gapped.json", gapped_wire);
  const auto fine = nlohmann::json::parse(cli("tessellate " + doc + " --tol 0.001").out);
  const auto& w = fine["wires"][0];
  BOOST_TEST(w["watertight"] == false);
  BOOST_TEST(w["closed"] == false);
  BOOST_TEST(w["joints"][0]["shared"] == false);
  BOOST_TEST(w["joints"][0]["gap"].get<double>() == 0.01, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(w["points"].size() == fine["curves"][0]["points"].size() + fine["curves"][1]["points"].size());
  const auto coarse = nlohmann::json::parse(cli("tessellate " + doc + " --tol 0.02").out);
  const auto& v = coarse["wires"][0];
  BOOST_TEST(v["watertight"] == true);
  BOOST_TEST(v["joints"][0]["shared"] == true);
  // The shared vertex is the midpoint of (2, 0, 1) and (2, 0, 1.01), once in the wire, where
  // the second link starts; the segments it ends are certified against it (and halved where
  // needed), so the wire keeps the tolerance.
  const std::size_t joint = v["link_starts"][1].get<std::size_t>();
  BOOST_TEST(v["points"][joint][2].get<double>() == 0.5 * (1 + 1.01));
  BOOST_TEST(v["points"].size() >= joint + coarse["curves"][1]["points"].size());
  BOOST_TEST(v["max_deviation"].get<double>() <= 0.02);
}

BOOST_AUTO_TEST_CASE(tessellate_csv_and_obj_are_well_formed) {
  const auto j = nlohmann::json::parse(cli("tessellate " + sample + " --tol 0.05").out);
  std::size_t vertices = 0;
  for (const auto& c : j["curves"]) vertices += c["points"].size();
  const Run c = cli("tessellate " + sample + " --tol 0.05 --format csv");
  BOOST_TEST_REQUIRE(c.code == 0, c.err);
  const auto rows = lines_of(c.out);
  BOOST_TEST_REQUIRE(rows.size() == vertices + 1);
  BOOST_TEST(rows[0] == "curve,i,t,x,y");
  BOOST_TEST(rows[1] == "hood,0,0,0,0");
  for (const auto& row : rows) BOOST_TEST(std::count(row.begin(), row.end(), ',') == 4, row);
  const Run c3 = cli("tessellate " + write_tmp("gapped.json", gapped_wire) + " --tol 0.01 --format csv");
  BOOST_TEST(lines_of(c3.out)[0] == "curve,i,t,x,y,z");
  BOOST_TEST(lines_of(c3.out)[1] == "a,0,0,0,0,0");

  const Run o = cli("tessellate " + sample + " --tol 0.05 --format obj");
  BOOST_TEST_REQUIRE(o.code == 0, o.err);
  std::size_t v = 0;
  std::vector<std::vector<long>> elements;
  for (const auto& line : lines_of(o.out)) {
    if (line.rfind("v ", 0) == 0) {
      ++v;
      double x, y, z;
      BOOST_TEST(std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z) == 3, line);
    } else if (line.rfind("l ", 0) == 0) {
      std::vector<long> idx;
      for (std::size_t at = 2; at < line.size();) {
        std::size_t used = 0;
        idx.push_back(std::stol(line.substr(at), &used));
        at += used;
        while (at < line.size() && line[at] == ' ') ++at;
      }
      elements.push_back(idx);
    } else {
      BOOST_TEST((line.empty() || line[0] == '#' || line.rfind("o ", 0) == 0), line);
    }
  }
  // One element per curve, then the closed wire's, which comes back to its first vertex.
  BOOST_TEST_REQUIRE(elements.size() == j["curves"].size() + 1);
  for (const auto& e : elements)
    for (long i : e) BOOST_TEST((i >= 1 && i <= static_cast<long>(v)), i);
  for (std::size_t k = 0; k < j["curves"].size(); ++k) BOOST_TEST(elements[k].size() == j["curves"][k]["points"].size());
  BOOST_TEST(elements.back().front() == elements.back().back());
  BOOST_TEST(elements.back().size() == j["wires"][0]["points"].size());
  BOOST_TEST(v == vertices + j["wires"][0]["points"].size() - 1);
}

BOOST_AUTO_TEST_CASE(tessellate_svg_is_self_contained) {
  const Run s = cli("tessellate " + sample + " --tol 0.05 --format svg");
  BOOST_TEST_REQUIRE(s.code == 0, s.err);
  BOOST_TEST(s.out.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" ", 0) == 0u);
  BOOST_TEST(s.out.size() > 7u);
  BOOST_TEST(s.out.substr(s.out.size() - 7) == "</svg>\n");
  // No external reference: the namespace is the only URL, no link, image, script or import.
  for (const char* banned : {"href", "<image", "<script", "url(", "@import", "<use"})
    BOOST_TEST(s.out.find(banned) == std::string::npos, banned);
  BOOST_TEST(s.out.find("http") == s.out.find("http://www.w3.org/2000/svg"));
  std::size_t polylines = 0;
  for (std::size_t at = 0; (at = s.out.find("<polyline ", at)) != std::string::npos; ++at) ++polylines;
  BOOST_TEST(polylines == 6u);
  BOOST_TEST(s.out.find("vector-effect=\"non-scaling-stroke\"") != std::string::npos);
  BOOST_TEST(s.out.find("viewBox=\"") != std::string::npos);
  BOOST_TEST(s.out.find("-0,") == std::string::npos);
  // y up: the hood's last point (140, 24) is drawn at (140, -24).
  BOOST_TEST(s.out.find(" 140,-24") != std::string::npos);
  // 3D: the view picks the coordinates drawn; the gap above the tolerance is marked.
  const std::string doc = write_tmp("gapped.json", gapped_wire);
  const Run xz = cli("tessellate " + doc + " --tol 0.001 --format svg --view xz");
  BOOST_TEST_REQUIRE(xz.code == 0, xz.err);
  BOOST_TEST(xz.out.find("points=\"0,0 ") != std::string::npos);
  BOOST_TEST(xz.out.find(" 4,0\"") != std::string::npos);
  BOOST_TEST(xz.out.find(" 2,-1\"") != std::string::npos);  // a's end (2, 0, 1) seen from -y
  BOOST_TEST(xz.out.find("class=\"gap\"") != std::string::npos);
  const Run iso = cli("tessellate " + doc + " --tol 0.001 --format svg --view iso");
  BOOST_TEST(iso.code == 0, iso.err);
  BOOST_TEST(iso.out.find("(view iso)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(tessellate_bad_input_exits_2) {
  const Run none = cli("tessellate " + sample);
  BOOST_TEST(none.code == 2);
  BOOST_TEST(none.err.find("--tol is required") != std::string::npos, none.err);
  for (const std::string tol : {"0", "-1", "nan", "inf"}) {
    const Run r = cli("tessellate " + sample + " --tol " + tol);
    BOOST_TEST(r.code == 2, tol);
    BOOST_TEST(r.err.rfind("castel: error: --tol = ", 0) == 0u, r.err);
    BOOST_TEST(r.err.find("must be finite and > 0") != std::string::npos, r.err);
  }
  const Run word = cli("tessellate " + sample + " --tol abc");
  BOOST_TEST(word.code == 2);
  const Run angle = cli("tessellate " + sample + " --tol 0.1 --angle 200");
  BOOST_TEST(angle.code == 2);
  BOOST_TEST(angle.err == "castel: error: --angle = 200 must be in (0, 180] degrees; e.g. --angle 15\n");
  const Run len = cli("tessellate " + sample + " --tol 0.1 --max-len 0");
  BOOST_TEST(len.code == 2);
  BOOST_TEST(len.err.rfind("castel: error: --max-len = 0 must be finite and > 0", 0) == 0u, len.err);
  BOOST_TEST(cli("tessellate " + sample + " --tol 0.1 --min-points 1").code == 2);
  BOOST_TEST(cli("tessellate " + sample + " --tol 0.1 --format dxf").code == 2);
  const Run curve = cli("tessellate " + sample + " --tol 0.1 --curve nosuch");
  BOOST_TEST(curve.code == 2);
  BOOST_TEST(curve.err.find("nosuch") != std::string::npos, curve.err);
  const Run view = cli("tessellate " + sample + " --tol 0.1 --format svg --view xz");
  BOOST_TEST(view.code == 2);
  BOOST_TEST(view.err == "castel: error: --view xz: a planar document is drawn in its own plane (xy); leave --view out\n");
  const Run json_view = cli("tessellate " + sample + " --tol 0.1 --view iso");
  BOOST_TEST(json_view.code == 2);
  BOOST_TEST(json_view.err == "castel: error: --view iso: only --format svg draws a view; add --format svg\n");
  // A tolerance far too fine for the coordinates is refused by the tessellation, naming the curve.
  const Run tiny = cli("tessellate " + sample + " --tol 1e-300");
  BOOST_TEST(tiny.code == 2);
  BOOST_TEST(tiny.err.rfind("castel: error: curve hood: tolerance = 1e-300", 0) == 0u, tiny.err);
  const Run help = cli("tessellate --help");
  BOOST_TEST(help.code == 0);
  BOOST_TEST(help.out.find("castel tessellate data/samples/lecture.json --tol") != std::string::npos);
}

#if CASTEL_TEST_WITH_OCCT
// On real files: every curve within the tolerance by its certificate, the faces' loops watertight.
BOOST_AUTO_TEST_CASE(tessellate_real_files, *boost::unit_test::precondition(castel::test::have_real_files())) {
  for (const std::string file : {"occt_screw.stp", "key_k1_catia.stp", "occt_hammer.igs"}) {
    const Run r = cli("tessellate " + castel::test::real_file(file) + " --tol 1e-3");
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    const auto j = nlohmann::json::parse(r.out);
    BOOST_TEST(!j["curves"].empty(), file);
    for (const auto& c : j["curves"]) BOOST_TEST(c["max_deviation"].get<double>() <= 1e-3, file << " " << c["name"]);
    BOOST_TEST(!j["wires"].empty(), file);
    for (const auto& w : j["wires"]) {
      BOOST_TEST(w["watertight"] == true, file << " wire " << w["name"]);
      if (w["closed"] == true) BOOST_TEST(w["points"].front() == w["points"].back(), file << " wire " << w["name"]);
    }
  }
}
#endif

// Batch runs of analyze: many files in parallel, STEP, IGES and BREP files each in a child
// process, the results in the input order, a bad file reported and the others analysed.
#include <cstdlib>
#include <random>

namespace {

const std::string samples_dir = CASTEL_SOURCE_DIR "/data/samples/";

// Lines of a --format jsonl output, each parsed (a line that is not one JSON object fails).
std::vector<nlohmann::json> jsonl_objects(const std::string& out) {
  std::vector<nlohmann::json> objects;
  std::size_t at = 0;
  while (at < out.size()) {
    const auto end = out.find('\n', at);
    BOOST_REQUIRE_MESSAGE(end != std::string::npos, "the last line has no newline");
    const auto j = nlohmann::json::parse(out.substr(at, end - at), nullptr, false);
    BOOST_TEST_REQUIRE(j.is_object(), out.substr(at, end - at));
    objects.push_back(j);
    at = end + 1;
  }
  return objects;
}

std::vector<std::string> files_of(const std::vector<nlohmann::json>& objects) {
  std::vector<std::string> files;
  for (const auto& j : objects) files.push_back(j["file"].get<std::string>());
  return files;
}

std::string joined(const std::vector<std::string>& files) {
  std::string s;
  for (const auto& f : files) s += " " + f;
  return s;
}

// 4096 random bytes named .stp (a fixed seed).
std::string random_step_file() {
  std::mt19937 random(20240611);
  std::string bytes(4096, '\0');
  for (auto& b : bytes) b = static_cast<char>(random() & 0xff);
  return write_tmp("random_bytes.stp", bytes);
}

// The good files of the batch tests: the samples in all three formats and, where present,
// small real files from other CAD systems.
std::vector<std::string> good_batch_files() {
#if CASTEL_TEST_WITH_OCCT
  std::vector<std::string> files{samples_dir + "carbody.stp", samples_dir + "lecture.json",
                                 samples_dir + "carbody.igs", samples_dir + "carbody.json"};
  if (castel::test::have_real_files()(0))
    for (const char* f : {"single_bspline_curve.igs", "rhino_free_curves.igs", "fuselage.stp", "splinecage.stp"})
      files.push_back(castel::test::real_file(f));
#else
  std::vector<std::string> files{samples_dir + "lecture.json", samples_dir + "carbody.json"};
#endif
  return files;
}

}  // namespace

#if CASTEL_TEST_WITH_OCCT
// The samples, a file of random bytes, every real file (their directory as one argument,
// where present) and a missing file: exit 2, the two bad ones reported, the others in order.
BOOST_AUTO_TEST_CASE(analyze_batch_reports_bad_files_and_analyses_the_others) {
  std::vector<std::string> files{samples_dir + "carbody.stp", samples_dir + "lecture.json",
                                 samples_dir + "carbody.igs", samples_dir + "carbody.json"};
  const std::string bad = random_step_file(), missing = std::string(CASTEL_TEST_TMP) + "/no_such_file.stp";
  std::vector<std::string> args = files;
  args.insert(args.begin() + 1, bad);
  if (castel::test::have_real_files()(0)) {
    args.push_back(castel::test::real_files_dir().string());
    std::vector<std::string> real;
    for (const auto& e : std::filesystem::directory_iterator(castel::test::real_files_dir()))
      if (e.path().extension() != ".md") real.push_back(e.path().string());
    std::sort(real.begin(), real.end());
    files.insert(files.end(), real.begin(), real.end());
  }
  args.push_back(missing);
  const Run r = cli("analyze --format jsonl --jobs 2" + joined(args));
  BOOST_TEST(r.code == 2, r.err);
  // Every file has its line in the input order, the two bad ones {"file", "error"}.
  const auto objects = jsonl_objects(r.out);
  std::vector<std::string> in_order = files;
  in_order.insert(in_order.begin() + 1, bad);
  in_order.push_back(missing);
  BOOST_TEST(files_of(objects) == in_order, boost::test_tools::per_element());
  BOOST_TEST(objects[1]["error"].get<std::string>().rfind("OCCT cannot read it as STEP", 0) == 0u, objects[1]);
  BOOST_TEST(objects.back()["error"] == "no such file; check the path (a relative one starts from the current folder)");
  for (std::size_t i = 0; i + 1 < objects.size(); ++i)
    if (i != 1) BOOST_TEST(!objects[i].contains("error"), in_order[i]);
  // The car body in all three formats: the same joints (data/samples/README.md: 4 G0 joints).
  BOOST_TEST(objects[0]["counts"] == objects[4]["counts"]);
  BOOST_TEST(objects[3]["counts"] == objects[4]["counts"]);
  BOOST_TEST(r.err.find("castel: error: " + bad + ": ") != std::string::npos, r.err);
  BOOST_TEST(r.err.find("castel: error: " + missing + ": no such file; check the path") != std::string::npos, r.err);
  BOOST_TEST(r.err.find("castel: error:", r.err.find(missing) + 1) == std::string::npos, r.err);  // two errors only
  // Text: every good file's summary, in order.
  files.resize(4);
  args = {files[0], bad, files[1], files[2], files[3], missing};
  const Run t = cli("analyze --worst 0" + joined(args));
  BOOST_TEST(t.code == 2, t.err);
  std::size_t at = 0;
  for (const auto& f : files) {
    const auto found = t.out.find(f + ": ", at);
    BOOST_TEST(found != std::string::npos, f);
    at = found == std::string::npos ? at : found + 1;
  }
  BOOST_TEST(t.out.find(bad) == std::string::npos);
}
#endif

// The exit codes: 1 when a place of any file is below --fail-on, 2 (before 1) when a file
// could not be analysed.
BOOST_AUTO_TEST_CASE(analyze_batch_exit_codes) {
  const std::string lecture = samples_dir + "lecture.json", carbody = samples_dir + "carbody.json";
  BOOST_TEST(cli("analyze " + lecture + " " + carbody + " --worst 0").code == 0);
  const Run g3 = cli("analyze " + lecture + " " + carbody + " --worst 0 --fail-on G1");
  BOOST_TEST(g3.code == 1, g3.err);  // the car body has G0 joints (data/samples/README.md)
  const Run missing = cli("analyze " + lecture + " " + carbody + " /nonexistent/x.json --worst 0 --fail-on G1");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("castel: error: /nonexistent/x.json: ") != std::string::npos, missing.err);
  BOOST_TEST(missing.out.find(carbody + ": ") != std::string::npos);
  for (const char* shard : {"0/3", "4/3", "1/0", "a/b", "2", "1/3x"}) {
    const Run s = cli("analyze " + lecture + " --shard " + shard);
    BOOST_TEST(s.code == 2, shard);
    BOOST_TEST(s.err.rfind(std::string("castel: error: --shard: '") + shard + "'", 0) == 0u, s.err);
  }
  BOOST_TEST(cli("analyze " + lecture + " --jobs 0").code == 2);
  const Run help = cli("analyze --help");
  BOOST_TEST(help.out.find("i % N == K - 1") != std::string::npos, help.out);
  BOOST_TEST(help.out.find("Exit codes: 0") != std::string::npos, help.out);
}

// --shard 1/3, 2/3, 3/3 take every file of the sorted, de-duplicated list exactly once.
BOOST_AUTO_TEST_CASE(analyze_shards_cover_every_file_once) {
  std::vector<std::string> files = good_batch_files();
  files.push_back(samples_dir + "families.json");
  std::vector<std::string> args = files;
  args.push_back(files[1]);  // a duplicate
  std::vector<std::string> taken;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const Run r = cli("analyze --format jsonl --shard " + std::string(shard) + joined(args));
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    const auto mine = files_of(jsonl_objects(r.out));
    BOOST_TEST(std::is_sorted(mine.begin(), mine.end()), shard);
    BOOST_TEST(mine.size() >= files.size() / 3, shard);
    BOOST_TEST(mine.size() <= files.size() / 3 + 1, shard);
    taken.insert(taken.end(), mine.begin(), mine.end());
  }
  std::sort(taken.begin(), taken.end());
  std::sort(files.begin(), files.end());
  BOOST_TEST(taken == files, boost::test_tools::per_element());
  // More shards than files: an empty shard is no error.
  const Run empty = cli("analyze --format jsonl --shard 5/5 " + files[0] + " " + files[1]);
  BOOST_TEST(empty.code == 0, empty.err);
  BOOST_TEST(empty.out.empty());
}

// jsonl: one JSON object per line, the objects of --format json's "files", in the same order.
BOOST_AUTO_TEST_CASE(analyze_jsonl_is_one_object_per_line) {
  const std::vector<std::string> files = good_batch_files();
  const Run l = cli("analyze --format jsonl --comb 2" + joined(files));
  BOOST_TEST_REQUIRE(l.code == 0, l.err);
  const auto objects = jsonl_objects(l.out);
  BOOST_TEST(std::count(l.out.begin(), l.out.end(), '\n') == static_cast<long>(files.size()));
  const Run j = cli("analyze --format json --comb 2" + joined(files));
  BOOST_TEST_REQUIRE(j.code == 0, j.err);
  const auto doc = nlohmann::json::parse(j.out);
  BOOST_TEST_REQUIRE(doc["files"].size() == objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) BOOST_TEST(doc["files"][i] == objects[i], files[i]);
  BOOST_TEST(objects[0]["curves"][0].contains("comb"));  // the child got --comb
  // One file alone is analysed in this process: the same object.
  const Run one = cli("analyze --format jsonl --comb 2 " + files[0]);
  BOOST_TEST_REQUIRE(one.code == 0, one.err);
  BOOST_TEST(jsonl_objects(one.out) == std::vector<nlohmann::json>{objects[0]});
}

// A directory expands to the files castel reads inside it, recursively, sorted.
BOOST_AUTO_TEST_CASE(analyze_a_directory) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(CASTEL_TEST_TMP) / "batch_dir";
  fs::remove_all(dir);
  fs::create_directories(dir / "b_sub");
  fs::copy_file(samples_dir + "lecture.json", dir / "c.json");
  fs::copy_file(samples_dir + "carbody.json", dir / "a.json");
  write_tmp("batch_dir/notes.txt", "not a curve file\n");
#if CASTEL_TEST_WITH_OCCT
  fs::copy_file(samples_dir + "carbody.stp", dir / "b_sub" / "a.STP");
  const std::vector<std::string> expected{(dir / "a.json").string(), (dir / "b_sub" / "a.STP").string(),
                                          (dir / "c.json").string()};
#else
  const std::vector<std::string> expected{(dir / "a.json").string(), (dir / "c.json").string()};
#endif
  const Run r = cli("analyze --format jsonl " + dir.string());
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  BOOST_TEST(files_of(jsonl_objects(r.out)) == expected, boost::test_tools::per_element());
  fs::create_directories(dir / "empty");
  const Run e = cli("analyze " + (dir / "empty").string());
  BOOST_TEST(e.code == 2);
  BOOST_TEST(e.err == "castel: error: " + (dir / "empty").string() +
                          ": a directory without any .stp .step .igs .iges .brep or .json file; give another folder, or the "
                          "files themselves\n");
}

// --jobs 1 and --jobs 2 print the same, in the input order.
BOOST_AUTO_TEST_CASE(analyze_jobs_do_not_change_the_output) {
  const std::vector<std::string> files = good_batch_files();
  for (const char* format : {"text", "jsonl", "json"}) {
    const Run one = cli(std::string("analyze --format ") + format + " --jobs 1" + joined(files));
    const Run two = cli(std::string("analyze --format ") + format + " --jobs 2" + joined(files));
    BOOST_TEST(one.code == 0, one.err);
    BOOST_TEST(two.code == 0, two.err);
    BOOST_TEST(one.out == two.out, format);
    BOOST_TEST(!one.out.empty());
  }
}

namespace {

// cli() with one environment variable set (popen's shell inherits it).
Run cli_with(const std::string& args, const char* name, const char* value) {
  ::setenv(name, value, 1);
  const Run r = cli(args);
  ::unsetenv(name);
  return r;
}

}  // namespace

// A child that dies of a signal (the test hook CASTEL_TEST_CHILD_ABORT makes the child of
// that file abort, as a crashing reader would) is that file's error; the batch goes on.
BOOST_AUTO_TEST_CASE(analyze_batch_survives_a_crashing_reader) {
  const std::string stp = samples_dir + "carbody.stp", igs = samples_dir + "carbody.igs",
                    json = samples_dir + "lecture.json";
  const Run r = cli_with("analyze --format jsonl " + stp + " " + json + " " + igs, "CASTEL_TEST_CHILD_ABORT", "carbody.stp");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("castel: error: " + stp + ": the reader died of signal 6 (SIGABRT); the other files were analysed\n") !=
                 std::string::npos,
             r.err);
  const std::vector<std::string> every{stp, json, igs};
  const auto objects = jsonl_objects(r.out);
  BOOST_TEST(files_of(objects) == every, boost::test_tools::per_element());
#if CASTEL_TEST_WITH_OCCT
  BOOST_TEST(objects[0]["error"] == "the reader died of signal 6 (SIGABRT); the other files were analysed");
  BOOST_TEST(!objects[2].contains("error"));
#endif
  // The hook is honoured by the children only: a single file is read in this process.
  const Run alone = cli_with("analyze --format jsonl " + json, "CASTEL_TEST_CHILD_ABORT", "1");
  BOOST_TEST(alone.code == 0, alone.err);
  const Run all = cli_with("analyze --format jsonl " + stp + " " + json + " " + igs, "CASTEL_TEST_CHILD_ABORT", "1");
  BOOST_TEST(all.code == 2);
  const auto both = jsonl_objects(all.out);
  BOOST_TEST(files_of(both) == every, boost::test_tools::per_element());
  BOOST_TEST(!both[1].contains("error"));
#if CASTEL_TEST_WITH_OCCT
  BOOST_TEST(both[2].contains("error"));
#endif
}

// analyze --html: one self-contained page beside the text, for one file and for a batch.
BOOST_AUTO_TEST_CASE(analyze_writes_the_html_report) {
  const std::string page = std::string(CASTEL_TEST_TMP) + "/report.html";
  const Run one = cli("analyze --html " + page);
  BOOST_TEST(one.code == 0, one.err);
  BOOST_TEST(one.out.find("carbody.json: 65 places") != std::string::npos);  // the text as before
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  BOOST_TEST(html.rfind("<!DOCTYPE html>", 0) == 0u);
  for (const char* name : {"boot_lid", "bonnet", "tennis_ball_seam", "shoulder_mid"})
    BOOST_TEST(html.find(name) != std::string::npos, name);
  BOOST_TEST(html.find("http") == std::string::npos);
  const std::string two = std::string(CASTEL_TEST_TMP) + "/report2.html";
  const Run batch = cli("analyze " + sample + " " + std::string(CASTEL_SOURCE_DIR) + "/data/samples/carbody.json --html " + two);
  BOOST_TEST(batch.code == 0, batch.err);
  std::ifstream in2(two);
  const std::string html2((std::istreambuf_iterator<char>(in2)), {});
  BOOST_TEST(html2.find("lecture.json") != std::string::npos);
  BOOST_TEST(html2.find("carbody.json") != std::string::npos);
}

// Every subcommand's --help ends with an example (issue 8's usability).
BOOST_AUTO_TEST_CASE(every_subcommand_has_an_example) {
  for (const char* command : {"info", "eval", "convert", "fit", "analyze", "tessellate", "sample"}) {
    const Run h = cli(std::string(command) + " --help");
    BOOST_TEST(h.code == 0, command);
    BOOST_TEST(h.out.find("Example") != std::string::npos, command << ": " << h.out);
    BOOST_TEST(h.out.find(std::string("castel ") + command) != std::string::npos, command);
  }
#if CASTEL_TEST_WITH_VERIFY
  BOOST_TEST(cli("verify --help").out.find("castel verify --random") != std::string::npos);
#endif
}

// Every error names the problem and where, and ends with what to do next (issue 8's
// usability): a table of bad invocations, each exit 2, its message and its next step.
BOOST_AUTO_TEST_CASE(errors_say_what_to_do_next) {
  const std::string weights = write_tmp("zero_weight.json", R"({"castel": 1, "curves": [
      {"kind": "bezier", "poles": [[0, 0], [1, 1]], "weights": [1, 0]}]})");
  const std::string furlongs = write_tmp("furlongs2.json", R"({"castel": 1, "units": "furlong", "curves": [
      {"kind": "polyline", "points": [[0, 0], [1, 0]]}]})");
  const std::string two = write_tmp("two_points.csv", "0,0\n1,1\n");
  const std::string missing = std::string(CASTEL_TEST_TMP) + "/missing.json";
  struct Case {
    std::string args, message, next;
  };
  const std::vector<Case> cases{
      // CLI11's parse errors, each with the subcommand's --help.
      {"", "A subcommand is required", "; run `castel --help`"},
      {"eval", "eval: FILE is required", "; run `castel eval --help`"},
      {"eval " + sample + " --n 1", "eval: --n: Value 1 not in range 2 to 10000000", "; run `castel eval --help`"},
      {"analyze " + sample + " --bogus", "analyze: The following argument was not expected: --bogus",
       "; run `castel analyze --help`"},
      {"analyze " + sample + " --tol-pos -1", "analyze: --tol-pos: '-1' is not a number > 0",
       "; give one, e.g. --tol-pos 0.01; run `castel analyze --help`"},
      {"analyze " + sample + " --timeout soon", "analyze: --timeout: 'soon' is not a number >= 0",
       "; give one, e.g. --timeout 60; run `castel analyze --help`"},
      {"analyze " + sample + " --tol-units furlong", "analyze: --tol-units: furlong not in {file,",
       "; run `castel analyze --help`"},
      // Files.
      {"eval " + missing + " --n 3", missing + ": no such file",
       "; check the path (a relative one starts from the current folder)"},
      {"eval " CASTEL_SOURCE_DIR "/data --n 2", "/data: a directory",
       "; give a file in it (only castel analyze takes directories)"},
      {"info " CASTEL_SOURCE_DIR "/README.md", "README.md: unknown file type '.md'",
       "; name the file with one of those extensions if it is one"},
      {"convert " + sample + " out.dxf", "out.dxf: convert writes curve documents",
       "; name the output with one of those extensions, or '-' for standard output"},
      {"convert " + sample + " /nonexistent/out.json", "/nonexistent/out.json: cannot open for writing",
       "; check that the folder exists and that you may write there"},
      {"sample -o /proc/castel_sample", "-o: /proc/castel_sample: cannot make the folder",
       "; give -o a folder you may write to"},
      // Document validation from the kernel and the JSON reader: kept, with the next step.
      {"eval " + weights + " --n 3", weights + ": curves[0].weights[1] = 0 must be finite and > 0",
       "; fix that field of " + weights +
           " (data/samples/families.json in castel's sources has an example of every kind of curve)"},
      {"analyze " + furlongs, furlongs + ": units: 'furlong' is no length unit castel knows",
       "; give --tol-units file to take the tolerances in its own unit, or set the file's unit to one of those "
       "`castel analyze --help` lists"},
      // Curves and parameters.
      {"eval " + sample + " --n 3 --curve nosuch", "no curve is named 'nosuch'",
       "; run `castel info " + sample + "` to list its curves (--curve takes a name or a 0-based index)"},
      {"tessellate " + sample + " --tol 0.1 --curve 99", "curve 99 does not exist: the document has 6 curves",
       "; run `castel info " + sample + "` to list its curves (--curve takes a name or a 0-based index)"},
      {"eval " + sample, "eval needs --at T[,T...] or --n N", "; e.g. castel eval " + sample + " --n 5"},
      {"eval " + sample + " --at 5 --curve boot", "curve boot: --at[0]: t = 5 is outside the domain [0, 3]",
       "; give parameters inside it, or --extrapolate clamp or extend"},
      // Options that do not go together, and their syntax.
      {"analyze " + sample + " --comb 4", "--comb: the comb data is JSON", "; add --format json or --format jsonl"},
      {"analyze " + sample + " --shard 2", "--shard: '2' is not K/N (shard K of N, 1 <= K <= N)", ", e.g. --shard 2/8"},
      {"tessellate " + sample + " --tol 0.1 --view iso", "--view iso: only --format svg draws a view",
       "; add --format svg"},
      // Tessellation limits.
      {"tessellate " + sample + " --tol 0", "--tol = 0 must be finite and > 0",
       "; give --tol a positive number, e.g. --tol 0.01"},
      {"tessellate " + sample + " --tol 1e-300", "curve hood: tolerance = 1e-300 is below what doubles resolve",
       "; give a larger --tol (in the file's units)"},
      // Fitting.
      {"fit " + two + " -o fit.json", "fit needs one of --interpolate, --tol X, --poles N",
       "; e.g. castel fit " + two + " --tol 0.01 -o fit.json"},
      {"fit " + two + " --interpolate -o -", two + ": points: degree 3 needs at least 4, got 2",
       "; give more points or a lower --degree"},
      {"fit " + sample + " --tol 0.1 -o -", sample + ": the object has no \"points\"",
       " (a curve document goes to castel eval, not fit)"},
  };
  BOOST_TEST(cases.size() >= 15u);
  for (const auto& c : cases) {
    const Run r = cli(c.args);
    BOOST_TEST(r.code == 2, c.args);
    BOOST_TEST(r.err.rfind("castel: error: ", 0) == 0u, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
    const std::string tail = c.next + "\n";
    BOOST_TEST((r.err.size() >= tail.size() && r.err.compare(r.err.size() - tail.size(), tail.size(), tail) == 0),
               c.args << ": " << r.err);
    BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1, c.args << ": " << r.err);  // one line
  }
}

// json and jsonl give a file that could not be analysed its own entry, {"file", "error"}, in
// the input order; the error is on stderr too.
BOOST_AUTO_TEST_CASE(analyze_json_gives_failed_files_an_entry) {
  const std::string missing = std::string(CASTEL_TEST_TMP) + "/missing_for_json.json";
  const std::string why = "no such file; check the path (a relative one starts from the current folder)";
  const Run j = cli("analyze --format json " + missing + " " + sample);
  BOOST_TEST(j.code == 2);
  const auto doc = nlohmann::json::parse(j.out);
  BOOST_TEST_REQUIRE(doc["files"].size() == 2u);
  BOOST_TEST(doc["files"][0] == (nlohmann::json{{"file", missing}, {"error", why}}));
  BOOST_TEST(doc["files"][1]["file"] == sample);
  BOOST_TEST(!doc["files"][1].contains("error"));
  BOOST_TEST(j.err == "castel: error: " + missing + ": " + why + "\n");
  const Run l = cli("analyze --format jsonl " + sample + " " + missing);
  BOOST_TEST(l.code == 2);
  const auto lines = jsonl_objects(l.out);
  BOOST_TEST_REQUIRE(lines.size() == 2u);
  BOOST_TEST(lines[0] == doc["files"][1]);
  BOOST_TEST(lines[1] == doc["files"][0]);
  // One file alone, analysed in this process: its line too.
  const Run one = cli("analyze --format jsonl " + missing);
  BOOST_TEST(one.code == 2);
  BOOST_TEST(jsonl_objects(one.out) == std::vector<nlohmann::json>{doc["files"][0]});
  BOOST_TEST(one.err == j.err);
  // Text prints nothing for it.
  const Run text = cli("analyze " + missing);
  BOOST_TEST(text.code == 2);
  BOOST_TEST(text.out.empty());
  BOOST_TEST(text.err == j.err);
}

// A child that gives no answer within --timeout is killed (SIGKILL) and reaped, and reported
// as that file's error; the batch goes on. CASTEL_TEST_CHILD_HANG makes that file's child
// say its pid and sleep.
BOOST_AUTO_TEST_CASE(analyze_batch_kills_a_hanging_reader) {
  const std::string stp = samples_dir + "carbody.stp", igs = samples_dir + "carbody.igs",
                    json = samples_dir + "lecture.json";
  const Run r = cli_with("analyze --format jsonl --timeout 1 " + stp + " " + json + " " + igs, "CASTEL_TEST_CHILD_HANG",
                         "carbody.stp");
  BOOST_TEST(r.code == 2);
  const std::string why = "no answer after 1 s; killed. Raise --timeout or check the file";
  BOOST_TEST(r.err.find("castel: error: " + stp + ": " + why + "\n") != std::string::npos, r.err);
  const auto objects = jsonl_objects(r.out);
  BOOST_TEST_REQUIRE(objects.size() == 3u);
  BOOST_TEST(objects[0] == (nlohmann::json{{"file", stp}, {"error", why}}));
  BOOST_TEST(!objects[1].contains("error"));
#if CASTEL_TEST_WITH_OCCT
  BOOST_TEST(!objects[2].contains("error"), objects[2].dump().substr(0, 200));
#endif
  // The child said its pid; it is gone (killed and waited for), not left sleeping.
  const std::string said = "castel: test: child ";
  const auto at = r.err.find(said);
  BOOST_TEST_REQUIRE(at != std::string::npos, r.err);
  const pid_t pid = static_cast<pid_t>(std::stol(r.err.substr(at + said.size())));
  BOOST_TEST(pid > 0);
  BOOST_TEST(::kill(pid, 0) == -1);
  BOOST_TEST(errno == ESRCH);
}

#if CASTEL_TEST_WITH_OCCT
// A single STEP, IGES or BREP file is read in a child process too, by every command, so that
// a crash of OCCT's reader is that file's error: one line, exit 2 (CASTEL_TEST_CHILD_ABORT
// makes the reading child abort).
BOOST_AUTO_TEST_CASE(single_files_survive_a_crashing_reader) {
  const std::string stp = samples_dir + "carbody.stp", out = std::string(CASTEL_TEST_TMP) + "/crashed.json";
  const std::string line = "castel: error: " + stp +
                           ": OCCT's reader died of signal 6 (SIGABRT) reading it; check that the file is whole "
                           "and of the kind its extension says\n";
  for (const std::string& command : {"info " + stp, "analyze " + stp, "tessellate " + stp + " --tol 0.1",
                                     "convert " + stp + " " + out, "eval " + stp + " --curve 0 --at 0"}) {
    const Run r = cli_with(command, "CASTEL_TEST_CHILD_ABORT", "1");
    BOOST_TEST(r.code == 2, command);
    BOOST_TEST(r.err == line, command);
    BOOST_TEST(r.out.empty(), command);
  }
}

// A single file's reader that outlives --timeout is killed and waited for, by every command.
BOOST_AUTO_TEST_CASE(a_single_hanging_reader_is_killed) {
  const std::string stp = samples_dir + "carbody.stp", out = std::string(CASTEL_TEST_TMP) + "/hung.json";
  for (const std::string& command : {"analyze " + stp, "info " + stp, "tessellate " + stp + " --tol 0.1",
                                     "convert " + stp + " " + out, "eval " + stp + " --curve 0 --at 0"}) {
    const Run r = cli_with(command + " --timeout 1", "CASTEL_TEST_CHILD_HANG", "1");
    BOOST_TEST(r.code == 2, command);
    const std::string said = "castel: test: child ";
    BOOST_TEST_REQUIRE(r.err.rfind(said, 0) == 0u, command << ": " << r.err);
    const pid_t pid = static_cast<pid_t>(std::stol(r.err.substr(said.size())));
    BOOST_TEST(r.err.find("castel: error: " + stp + ": OCCT's reader gave no answer after 1 s and was killed; "
                          "check that the file is whole (--timeout SEC gives it longer)\n") != std::string::npos,
               command << ": " << r.err);
    BOOST_TEST(::kill(pid, 0) == -1, command);
    BOOST_TEST(errno == ESRCH, command);
  }
}

// What the reading child hands back is the model OCCT read, bit for bit: the document
// convert writes equals the one read in this process.
BOOST_AUTO_TEST_CASE(the_reading_child_hands_back_every_bit) {
  for (const std::string& file : {samples_dir + "carbody.stp", samples_dir + "carbody.igs"}) {
    const std::string out = std::string(CASTEL_TEST_TMP) + "/through_child.json";
    const Run r = cli("convert " + file + " " + out);
    BOOST_TEST_REQUIRE(r.code == 0, r.err);
    const std::string here = castel::json::write_document(castel::occt::to_document(castel::occt::read_model(file)));
    std::ifstream in(out);
    const std::string there((std::istreambuf_iterator<char>(in)), {});
    BOOST_TEST(there == here, file);
  }
}
#endif

namespace {

#if !CASTEL_TEST_WITH_VERIFY
// Without `castel verify` in this build: the tour's verify output lines left out (from the
// "$ castel verify" line to the end of its block), so that the rest is still compared.
std::vector<std::string> without_verify_output(const std::vector<std::string>& lines) {
  std::vector<std::string> kept;
  bool skipping = false;
  for (const auto& l : lines) {
    if (l.rfind("$ castel verify", 0) == 0) skipping = true;
    if (l == "```") skipping = false;
    if (!skipping) kept.push_back(l);
  }
  return kept;
}
#endif

}  // namespace

#if CASTEL_TEST_WITH_OCCT
// README's "A short tour" is the real output of its commands: scripts/readme_tour runs them
// with this castel (in a scratch folder, so that no path of this machine shows) and prints the
// block, which must be README's, line for line.
BOOST_AUTO_TEST_CASE(readme_tour_is_the_real_output) {
  const std::string command =
      "CASTEL=" CASTEL_CLI " bash " CASTEL_SOURCE_DIR "/scripts/readme_tour --print 2>&1";
  FILE* p = popen(command.c_str(), "r");
  BOOST_REQUIRE(p != nullptr);
  std::string printed;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) printed.append(buf, n);
  const int status = pclose(p);
  BOOST_TEST_REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0), printed);
  std::ifstream in(CASTEL_SOURCE_DIR "/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), {});
  const std::string begin = "<!-- tour:begin -->\n", end = "<!-- tour:end -->\n";
  const auto from = readme.find(begin), to = readme.find(end);
  BOOST_TEST_REQUIRE((from != std::string::npos && to != std::string::npos && from < to));
  auto expected = lines_of(readme.substr(from + begin.size(), to - from - begin.size()));
  auto actual = lines_of(printed);
  BOOST_TEST((std::find(expected.begin(), expected.end(), "$ castel verify data/samples/carbody.json") != expected.end()));
#if !CASTEL_TEST_WITH_VERIFY
  BOOST_TEST_MESSAGE("castel verify is not built (CASTEL_WITH_CGAL=OFF): the tour's verify output is not compared");
  expected = without_verify_output(expected);
  actual = without_verify_output(actual);
#endif
  // The first line that differs, then the counts: rerun bash scripts/readme_tour when the output changed.
  for (std::size_t i = 0; i < std::min(expected.size(), actual.size()); ++i)
    if (expected[i] != actual[i]) {
      BOOST_TEST(actual[i] == expected[i], "README.md's tour, line " << i + 1 << " of its block");
      break;
    }
  BOOST_TEST(actual.size() == expected.size());
  BOOST_TEST((std::find(actual.begin(), actual.end(), "(exit 2)") == actual.end()));
}
#endif

// A number too big for a double in fit's JSON points is placed by line and column, as in a
// curve document.
BOOST_AUTO_TEST_CASE(fit_places_a_number_overflow) {
  const std::string points = write_tmp("overflow_points.json", "{\"points\": [[0, 0],\n [1, 1e999], [2, 3]]}\n");
  const Run r = cli("fit " + points + " --interpolate -o -");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err == "castel: error: " + points +
                          ": malformed JSON: number overflow parsing '1e999' at line 2, column 6; fix the JSON at that "
                          "line and column (NaN and Infinity are not JSON)\n",
             r.err);
}
