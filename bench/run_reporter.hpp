// Google Benchmark's console output with a hook: each measured run is handed to on_run()
// (its name without "/min_time:...", its CPU seconds per iteration) before it is printed,
// so that a castel row can carry its ratio to an OCCT row of the same run.
#pragma once

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace castel::bench {

class RunReporter : public benchmark::ConsoleReporter {
 public:
  RunReporter() : ConsoleReporter(OO_None) {}  // counters inline, plain text for logs

  void ReportRuns(const std::vector<Run>& runs) final {
    std::vector<Run> out = runs;
    for (auto& r : out)
      if (r.run_type == Run::RT_Iteration && !r.error_occurred && r.iterations > 0)
        on_run(r, r.run_name.function_name, r.cpu_accumulated_time / static_cast<double>(r.iterations));
    ConsoleReporter::ReportRuns(out);
  }

 protected:
  /// May add counters to r.
  virtual void on_run(Run& r, const std::string& name, double seconds) = 0;
};

}  // namespace castel::bench
