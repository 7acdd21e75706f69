// The file list of a batch run: directories expanded to the files castel reads, and
// `--shard K/N`, which splits a corpus across machines or job-array tasks.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace castel::cli {

/// The FILE arguments with every directory replaced by the .stp .step .igs .iges .brep and
/// .json files inside it (recursively, sorted by path); other arguments are kept as they are
/// (a missing file is an error of that file later). A directory with none of them is a
/// castel::Error.
std::vector<std::string> expand_directories(const std::vector<std::string>& arguments);

struct Shard {
  std::size_t k = 1, n = 1;  // shard k of n, 1 <= k <= n
};

/// "K/N" with 1 <= K <= N; anything else is a castel::Error naming --shard.
Shard parse_shard(const std::string& text);

/// The files of shard K/N: sorts and de-duplicates `files`, then keeps the file of index i
/// when i % N == K - 1, so that the N shards together take every file exactly once.
std::vector<std::string> take_shard(std::vector<std::string> files, const Shard& shard);

}  // namespace castel::cli
