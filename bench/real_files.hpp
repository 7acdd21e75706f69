// The real files the benchmarks run over: $CASTEL_REAL_DATA, else the folder found when
// configuring (CASTEL_REAL_DATA_DEFAULT, ../shared/data/real), every .stp and .igs, sorted.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace castel::bench {

inline std::filesystem::path real_data_dir() {
  if (const char* env = std::getenv("CASTEL_REAL_DATA"); env != nullptr && *env != '\0') return env;
  return CASTEL_REAL_DATA_DEFAULT;
}

inline std::vector<std::filesystem::path> real_files() {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(real_data_dir(), ec)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".stp" || ext == ".igs") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace castel::bench
