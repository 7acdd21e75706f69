// Google Benchmark's console output with a hook: each measured run is handed to on_run()
// (its name without "/min_time:...", its CPU seconds per iteration) before it is printed,
// so that a castel row can carry its ratio to an OCCT row of the same run; seconds_ holds
// every run's seconds so far, by name.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace castel::bench {

class RunReporter : public benchmark::ConsoleReporter {
 public:
  RunReporter() : ConsoleReporter(OO_None) {}  // counters inline, plain text for logs

  void ReportRuns(const std::vector<Run>& runs) final {
    std::vector<Run> out = runs;
    for (auto& r : out)
      if (r.run_type == Run::RT_Iteration && !r.error_occurred && r.iterations > 0) {
        const double seconds = r.cpu_accumulated_time / static_cast<double>(r.iterations);
        seconds_[r.run_name.function_name] = seconds;
        on_run(r, r.run_name.function_name, seconds);
      }
    ConsoleReporter::ReportRuns(out);
  }

 protected:
  /// May add counters to r; seconds_ already holds this run's seconds.
  virtual void on_run(Run& r, const std::string& name, double seconds) = 0;

  std::map<std::string, double> seconds_;  // CPU seconds per iteration of every run so far
};

}  // namespace castel::bench
