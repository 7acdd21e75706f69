// A batch run: every file analysed in parallel (oneTBB), the results given out in the
// input order whatever the order in which they complete.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace castel::cli {

/// The machine's cores, as oneTBB counts them (the process's affinity mask): --jobs' default.
std::size_t default_jobs();

/// Runs analyse(i) for every file i on `jobs` threads and calls emit(i) for i = 0, 1, 2, ...
/// as soon as file i is done (and all before it were emitted), one call at a time, so that
/// emit may print: the progress bar (stderr, when it is a terminal) is cleared around it.
/// Files are started in order too, so that the output flows while the batch runs.
void run_in_order(const std::vector<std::string>& files, std::size_t jobs,
                  const std::function<void(std::size_t)>& analyse, const std::function<void(std::size_t)>& emit);

}  // namespace castel::cli
