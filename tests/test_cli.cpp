#define BOOST_TEST_MODULE cli
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

// Runs the castel binary the way a user does and checks what it prints and its exit code.
namespace {

struct Run {
  int code;
  std::string out, err;
};

Run castel(const std::string& args) {
  const std::string err_file = std::string(CASTEL_TEST_TMP) + "/stderr.txt";
  const std::string cmd = std::string(CASTEL_CLI) + " " + args + " 2>" + err_file;
  Run r{-1, "", ""};
  FILE* p = popen(cmd.c_str(), "r");
  BOOST_REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  BOOST_REQUIRE(WIFEXITED(status));  // never dies of a signal
  r.code = WEXITSTATUS(status);
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = std::string(CASTEL_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string sample = CASTEL_SOURCE_DIR "/data/samples/lecture.json";

}  // namespace

BOOST_AUTO_TEST_CASE(help_and_usage) {
  const Run h = castel("--help");
  BOOST_TEST(h.code == 0);
  BOOST_TEST(h.out.find("eval") != std::string::npos);
  const Run e = castel("eval --help");
  BOOST_TEST(e.code == 0);
  BOOST_TEST(e.out.find("--derivs") != std::string::npos);
  const Run none = castel("");
  BOOST_TEST(none.code == 2);
  const Run bad = castel("eval " + sample + " --n 1");
  BOOST_TEST(bad.code == 2);
  BOOST_TEST(bad.err.rfind("castel: error:", 0) == 0u);
}

// eval's JSON has the fields of DESIGN.md; the values are the curve's.
BOOST_AUTO_TEST_CASE(eval_json_and_csv) {
  const Run r = castel("eval " + sample + " --n 3 --derivs 2 --curve hood");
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
  const Run c = castel("eval " + sample + " --at 0,1 --curve 4 --format csv");
  BOOST_TEST(c.code == 0, c.err);
  BOOST_TEST(c.out == "curve,t,extrapolated,x,y\nsill,0,0,360,20\nsill,1,0,360,19\n");
}

BOOST_AUTO_TEST_CASE(extrapolation_is_an_error_or_flagged) {
  const Run r = castel("eval " + sample + " --at 4 --curve boot");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err == "castel: error: curve boot: --at[0]: t = 4 is outside the domain [0, 3] (extrapolation policy: error)\n");
  const Run x = castel("eval " + sample + " --at 4 --curve boot --extrapolate extend");
  BOOST_TEST(x.code == 0, x.err);
  BOOST_TEST(nlohmann::json::parse(x.out)["curves"][0]["samples"][0]["extrapolated"] == true);
}

BOOST_AUTO_TEST_CASE(bad_input_exits_2_with_a_message) {
  const Run missing = castel("eval /nonexistent/file.json --n 3");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("/nonexistent/file.json: cannot open the file") != std::string::npos, missing.err);
  const Run dir = castel(std::string("info ") + CASTEL_TEST_TMP + "/.json");
  BOOST_TEST(dir.code == 2);
  const std::string nan_doc = write_tmp("nan.json", R"({"castel": 1, "curves": [{"kind": "bezier", "poles": [[0, 0], [1, NaN]]}]})");
  const Run nan = castel("eval " + nan_doc + " --n 2");
  BOOST_TEST(nan.code == 2);
  BOOST_TEST(nan.err.find("malformed JSON") != std::string::npos, nan.err);
  const std::string dup = write_tmp("dup.json", R"({"castel": 1, "curves": [{"kind": "lagrange", "points": [[0, 0], [1, 1], [2, 0]], "params": [0, 1, 0]}]})");
  const Run d = castel("eval " + dup + " --n 2");
  BOOST_TEST(d.code == 2);
  BOOST_TEST(d.err.find("curves[0].params must be strictly increasing") != std::string::npos, d.err);
  const Run step = castel("info " + std::string(CASTEL_SOURCE_DIR) + "/data/none.stp");
  BOOST_TEST(step.code == 2);
  BOOST_TEST(step.err.find("OCCT adapter") != std::string::npos, step.err);
  const Run nan_t = castel("eval " + sample + " --at 0.5,nan --curve hood");
  BOOST_TEST(nan_t.code == 2);
  BOOST_TEST(nan_t.err == "castel: error: curve hood: --at[1]: t is NaN\n");
  const Run unknown = castel("eval " + sample + " --n 2 --curve nosuch");
  BOOST_TEST(unknown.code == 2);
  BOOST_TEST(unknown.err == "castel: error: no curve is named 'nosuch'\n");
}
