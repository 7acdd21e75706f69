#include "batch_files.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <system_error>

#include "castel/error.hpp"
#include "input.hpp"

namespace castel::cli {

namespace {

bool is_read_by_castel(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext == ".json" || is_occt_file(p.string());
}

std::vector<std::string> files_inside(const std::string& directory) {
  std::vector<std::string> files;
  std::error_code ec;
  namespace fs = std::filesystem;
  fs::recursive_directory_iterator it(directory, fs::directory_options::skip_permission_denied, ec), end;
  for (; !ec && it != end; it.increment(ec))
    if (std::error_code e; it->is_regular_file(e) && is_read_by_castel(it->path())) files.push_back(it->path().string());
  if (ec) throw Error(directory + ": cannot list the directory: " + ec.message() + "; check that you may read it");
  if (files.empty())
    throw Error(directory + ": a directory without any .stp .step .igs .iges .brep or .json file; give another folder, or the files themselves");
  std::sort(files.begin(), files.end());
  return files;
}

std::size_t parse_count(const std::string& text, const std::string& whole) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw Error("--shard: '" + whole + "' is not K/N (shard K of N, 1 <= K <= N), e.g. --shard 2/8");
  return value;
}

}  // namespace

std::vector<std::string> expand_directories(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  for (const auto& a : arguments) {
    if (std::error_code ec; std::filesystem::is_directory(a, ec)) {
      const auto inside = files_inside(a);
      files.insert(files.end(), inside.begin(), inside.end());
    } else {
      files.push_back(a);
    }
  }
  return files;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw Error("--shard: '" + text + "' is not K/N (shard K of N, 1 <= K <= N), e.g. --shard 2/8");
  const Shard s{parse_count(text.substr(0, slash), text), parse_count(text.substr(slash + 1), text)};
  if (s.n == 0 || s.k == 0 || s.k > s.n)
    throw Error("--shard: '" + text + "': K must be 1 to N and N at least 1, e.g. --shard 2/8");
  return s;
}

std::vector<std::string> take_shard(std::vector<std::string> files, const Shard& shard) {
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  std::vector<std::string> mine;
  for (std::size_t i = 0; i < files.size(); ++i)
    if (i % shard.n == shard.k - 1) mine.push_back(files[i]);
  return mine;
}

}  // namespace castel::cli
