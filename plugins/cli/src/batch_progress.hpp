// The progress bar of a batch run: one line on stderr, redrawn in place, only when stderr
// is a terminal (a log file or a CI runner gets the results and errors only).
#pragma once

#include <cstddef>
#include <string>

namespace castel::cli {

class ProgressBar {
 public:
  /// Draws nothing unless stderr is a terminal.
  explicit ProgressBar(std::size_t total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// "[#####.....] 12/40 current-file".
  void show(std::size_t done, const std::string& current);
  /// Clears the line, so that a message or a result can be printed before the next show.
  void clear();

 private:
  std::size_t total_;
  bool on_ = false, drawn_ = false;
};

}  // namespace castel::cli
