// Where the team's real STEP and IGES files are (tests/CMakeLists.txt finds them), and a
// Boost.Test precondition that skips, saying why, the tests that need them when they are not.
#pragma once

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <string>

namespace castel::test {

/// The folder of ../shared/data/real; empty when the build did not find it.
inline std::filesystem::path real_files_dir() { return CASTEL_REAL_DATA; }

/// The path of one real file, as a string.
inline std::string real_file(const std::string& name) { return (real_files_dir() / name).string(); }

/// * boost::unit_test::precondition(castel::test::have_real_files)
struct have_real_files {
  boost::test_tools::assertion_result operator()(boost::unit_test::test_unit_id) const {
    boost::test_tools::assertion_result ok(!real_files_dir().empty() && std::filesystem::is_directory(real_files_dir()));
    if (!ok) ok.message() << "the team's real files (../shared/data/real) were not found: set CASTEL_REAL_DATA";
    return ok;
  }
};

}  // namespace castel::test
