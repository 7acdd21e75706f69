#include "batch_progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cstdio>

namespace castel::cli {

namespace {

std::size_t terminal_width() {
  winsize w{};
  return ::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 20 ? static_cast<std::size_t>(w.ws_col) : 80;
}

}  // namespace

ProgressBar::ProgressBar(std::size_t total) : total_(total), on_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::show(std::size_t done, const std::string& current) {
  if (!on_) return;
  constexpr std::size_t cells = 30;
  const std::size_t full = total_ == 0 ? cells : done * cells / total_;
  std::string line = fmt::format("\r[{}{}] {}/{} ", std::string(full, '#'), std::string(cells - full, '.'), done, total_);
  // The current file's tail, so that the line never wraps.
  const std::size_t room = terminal_width() - 1 > line.size() ? terminal_width() - 1 - line.size() : 0;
  line += current.size() <= room ? current : (room > 3 ? "..." + current.substr(current.size() - (room - 3)) : "");
  std::fputs(line.c_str(), stderr);
  std::fputs("\033[K", stderr);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace castel::cli
