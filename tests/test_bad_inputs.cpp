#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

// The corpus of tests/bad_inputs (see its README.md) through analyze, info, tessellate, eval and convert: each
// file is refused with exit code 2 (never a signal), one line on stderr naming the file and the
// problem, and nothing on stdout.
namespace {

struct Run {
  bool signalled;
  int code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Spawns the castel binary itself (no shell between), so the wait status is castel's own.
Run cli(const std::vector<std::string>& args) {
  const std::string out_file = std::string(CASTEL_TEST_TMP) + "/stdout.txt";
  const std::string err_file = std::string(CASTEL_TEST_TMP) + "/stderr.txt";
  std::vector<std::string> words{CASTEL_CLI};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, CASTEL_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  BOOST_REQUIRE(spawned == 0);
  int status = 0;
  BOOST_REQUIRE(waitpid(pid, &status, 0) == pid);
  return {WIFSIGNALED(status), WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out_file), slurp(err_file)};
}

const std::string corpus = CASTEL_SOURCE_DIR "/tests/bad_inputs/";

// Each command refuses `path` with exit 2, no output, and one stderr line
// "castel: error: PATH..." that holds `problem`.
void refused(const std::string& path, const std::string& problem) {
  const std::string converted = std::string(CASTEL_TEST_TMP) + "/converted.json";
  const std::array<std::vector<std::string>, 5> commands{{{"analyze", path},
                                                          {"info", path},
                                                          {"tessellate", path, "--tol", "0.1"},
                                                          {"eval", path, "--n", "3"},
                                                          {"convert", path, converted}}};
  for (const auto& args : commands) {
    BOOST_TEST_CONTEXT("castel " << args[0] << " " << path) {
      const Run r = cli(args);
      BOOST_TEST(!r.signalled);
      BOOST_TEST(r.code == 2);
      BOOST_TEST(r.out.empty(), r.out);
      BOOST_TEST(r.err.rfind("castel: error: " + path + ": ", 0) == 0u, r.err);
      BOOST_TEST(r.err.find(problem) != std::string::npos, r.err);
      BOOST_TEST(r.err.find('\n') == r.err.size() - 1, r.err);  // exactly one line
    }
  }
}

struct Case {
  const char* file;
  const char* problem;
};

// The problem each file of the corpus must name (a distinctive part of the message).
const Case json_cases[] = {
    {"malformed.json", "malformed JSON: parse error at line 1, column 73"},
    {"truncated.json", "malformed JSON: parse error at line 1, column 66: syntax error while parsing value - unexpected end of input"},
    {"nan_literal.json", "malformed JSON: parse error at line 1, column 67"},
    {"huge_number.json", "malformed JSON: number overflow parsing '1e999' at line 1, column 67"},
    {"wrong_knot_count.json", "curves[0].knots: 8 are needed (poles 4 + degree 3 + 1), got 7"},
    {"decreasing_knots.json", "curves[0].knots must be non-decreasing: knots[5] = 0.3 < knots[4] = 0.7"},
    {"zero_weight.json", "curves[0].weights[1] = 0 must be finite and > 0"},
    {"negative_weight.json", "curves[0].weights[1] = -0.5 must be finite and > 0"},
    {"degree_zero.json", "curves[0].degree = 0 must lie in [1, 25], castel's largest degree (OCCT's too)"},
    {"degree_26.json", "curves[0].degree = 26 must lie in [1, 25], castel's largest degree (OCCT's too)"},
    {"bezier_degree_26.json", "curves[0].degree = 26 exceeds castel's largest degree, 25 (OCCT's too)"},
    {"empty_poles.json", "curves[0].poles: at least 2 are needed, got 0"},
    {"array_document.json", "the document must be a JSON object, got an array"},
    {"empty.json", "malformed JSON: parse error at line 1, column 1: syntax error while parsing value - unexpected end of input"},
};

#if CASTEL_TEST_WITH_OCCT
const Case exchange_cases[] = {
    {"random_bytes.stp", "OCCT cannot read it as STEP"},
    {"truncated.stp", "OCCT cannot read it as STEP; OCCT: ERR StepFile : Undefined Parsing: Line 62: Incorrect syntax: unexpected end of file"},
    {"truncated.igs", "the file is cut short: its last line is not IGES's terminate (T) line, and OCCT found no shape "
                      "in what is there; check that the file is whole"},
};
#else
const Case exchange_cases[] = {
    {"random_bytes.stp", "OCCT adapter"},
    {"truncated.stp", "OCCT adapter"},
    {"truncated.igs", "OCCT adapter"},
};
#endif

}  // namespace

BOOST_AUTO_TEST_CASE(curve_documents) {
  for (const Case& c : json_cases) refused(corpus + c.file, c.problem);
}

BOOST_AUTO_TEST_CASE(step_and_iges_files) {
  for (const Case& c : exchange_cases) refused(corpus + c.file, c.problem);
}

BOOST_AUTO_TEST_CASE(directory_and_missing_file) {
  const std::string dir = std::string(CASTEL_TEST_TMP) + "/folder.json";
  std::filesystem::create_directories(dir);
  refused(dir, "a directory");
  refused(std::string(CASTEL_TEST_TMP) + "/missing.json", "no such file");
}

// Files over castel's size limits are refused before they are read: sparse files of one
// MiB more than each limit (no disk is used).
BOOST_AUTO_TEST_CASE(files_over_the_size_limits) {
  const auto sparse = [](const std::string& name, std::uintmax_t bytes) {
    const std::string path = std::string(CASTEL_TEST_TMP) + "/" + name;
    std::ofstream(path, std::ios::binary) << "{";
    std::filesystem::resize_file(path, bytes);
    return path;
  };
  const std::string json = sparse("huge.json", (std::uintmax_t{256} << 20) + (1u << 20));
  refused(json, "257 MB is more than castel reads as a curve document (256 MB)");
  std::filesystem::remove(json);
  const std::string csv = sparse("huge.csv", (std::uintmax_t{256} << 20) + (1u << 20));
  const Run fit = cli({"fit", csv, "--tol", "0.01", "-o", std::string(CASTEL_TEST_TMP) + "/fit.json"});
  BOOST_TEST(!fit.signalled);
  BOOST_TEST(fit.code == 2);
  BOOST_TEST(fit.err == "castel: error: " + csv + ": 257 MB is more than castel fit reads (256 MB)\n");
  std::filesystem::remove(csv);
#if CASTEL_TEST_WITH_OCCT
  const std::string stp = sparse("huge.stp", (std::uintmax_t{1} << 30) + (1u << 20));
  refused(stp, "1025 MB is more than castel reads (1024 MB): OCCT needs several times a file's size in memory");
  std::filesystem::remove(stp);
#endif
}

#if CASTEL_TEST_WITH_OCCT
// What fuzz_model_reading found OCCT's readers do on broken files (fuzz/crashers/model_reading:
// a segfault outside OCCT's catch blocks, which makes OCCT abort the process, and faults it
// catches itself): each command still exits 2 with one line. The input's first byte chose
// its format there (odd IGES, even STEP); the file is the bytes after it. (iges_conic_arc_hang.bin hangs OCCT; the reading
// child's timeout covers it, test_cli a_single_hanging_reader_is_killed.)
BOOST_AUTO_TEST_CASE(files_that_break_occts_reader) {
  const std::string crashers = CASTEL_SOURCE_DIR "/fuzz/crashers/model_reading/";
  for (const char* name : {"step_file_units_null_name", "step_add_entity_null_caught",
                           "step_compute_transformation_null_caught", "step_property_definition_null_caught"}) {
    const std::string bytes = slurp(crashers + name + ".bin");
    BOOST_REQUIRE(!bytes.empty());
    const std::string path = std::string(CASTEL_TEST_TMP) + "/" + name + ((bytes[0] & 1) != 0 ? ".igs" : ".stp");
    std::ofstream(path, std::ios::binary) << bytes.substr(1);
    refused(path, "");
  }
}
#endif

// Root reads a file whatever its mode, so the case is skipped when the tests run as root.
BOOST_AUTO_TEST_CASE(unreadable_file) {
  if (geteuid() == 0) {
    BOOST_TEST_MESSAGE("running as root, which reads a chmod 000 file anyway: unreadable_file skipped");
    return;
  }
  const std::string path = std::string(CASTEL_TEST_TMP) + "/unreadable.json";
  std::filesystem::copy_file(corpus + "zero_weight.json", path, std::filesystem::copy_options::overwrite_existing);
  BOOST_REQUIRE(chmod(path.c_str(), 0) == 0);
  refused(path, "cannot open the file");
  chmod(path.c_str(), 0644);
}
