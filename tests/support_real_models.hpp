// The real files of ../shared/data/real/ read once per test program (OCCT's healing on, as
// castel reads by default), sorted by name: for the suites that walk all of them.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "castel/occt/model.hpp"
#include "support_files.hpp"

namespace castel::test {

struct RealFile {
  std::string name;
  occt::Model model;
};

inline const std::vector<RealFile>& real_models() {
  static const std::vector<RealFile> files = [] {
    std::vector<RealFile> out;
    for (const auto& entry : std::filesystem::directory_iterator(real_files_dir())) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".stp" || ext == ".igs") out.push_back({entry.path().filename().string(), occt::read_model(entry.path().string())});
    }
    std::sort(out.begin(), out.end(), [](const RealFile& a, const RealFile& b) { return a.name < b.name; });
    return out;
  }();
  return files;
}

}  // namespace castel::test
