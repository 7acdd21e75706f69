#include "batch_run.hpp"

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <mutex>

#include "batch_progress.hpp"

namespace castel::cli {

std::size_t default_jobs() { return static_cast<std::size_t>(std::max(1, tbb::info::default_concurrency())); }

// tbb::parallel_pipeline: a serial in-order stage hands out the indices, a parallel stage
// analyses (at most `jobs` files at once: the live tokens), a serial in-order stage emits.
void run_in_order(const std::vector<std::string>& files, std::size_t jobs,
                  const std::function<void(std::size_t)>& analyse, const std::function<void(std::size_t)>& emit) {
  jobs = std::clamp<std::size_t>(jobs, 1, std::max<std::size_t>(files.size(), 1));
  // Children spend their time waiting on a child process: allow more threads than cores
  // when --jobs asks for them.
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, jobs);
  tbb::task_arena arena(static_cast<int>(jobs));
  std::mutex terminal;  // the progress bar and everything printed
  ProgressBar bar(files.size());
  std::size_t next = 0, done = 0;
  std::string current;
  arena.execute([&] {
    tbb::parallel_pipeline(
        jobs,
        tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                            [&](tbb::flow_control& fc) -> std::size_t {
                                              if (next == files.size()) fc.stop();
                                              return next < files.size() ? next++ : 0;
                                            }) &
            tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel,
                                                       [&](std::size_t i) {
                                                         {
                                                           const std::lock_guard lock(terminal);
                                                           current = files[i];
                                                           bar.show(done, current);
                                                         }
                                                         analyse(i);
                                                         const std::lock_guard lock(terminal);
                                                         bar.show(++done, current);
                                                         return i;
                                                       }) &
            tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order, [&](std::size_t i) {
              const std::lock_guard lock(terminal);
              bar.clear();
              emit(i);
              bar.show(done, current);
            }));
  });
  bar.clear();
}

}  // namespace castel::cli
