#include "batch_child.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <optional>
#include <thread>
#include <sys/resource.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "castel/error.hpp"

extern char** environ;

namespace castel::cli {

namespace {

// A pipe whose ends are closed on exec, so that children spawned at the same time by other
// threads do not inherit them (posix_spawn's dup2 clears the flag on the child's copy).
struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(std::string("cannot create a pipe: ") + std::strerror(errno));
    read = fds[0];
    write = fds[1];
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  void close_read() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
};

using Clock = std::chrono::steady_clock;

// Milliseconds left until the deadline, for poll: -1 (no limit) without one, else >= 0.
int poll_timeout(const std::optional<Clock::time_point>& deadline) {
  if (!deadline) return -1;
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(*deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 60'000));
}

bool past(const std::optional<Clock::time_point>& deadline) { return deadline && Clock::now() >= *deadline; }

// Reads both pipes until both are closed or the deadline passes (false); poll, so that a
// child filling one pipe while the parent waits on the other cannot deadlock.
bool drain(Pipe& out, Pipe& err, ChildOutcome& r, const std::optional<Clock::time_point>& deadline) {
  std::array<char, 65536> buf;
  while (out.read >= 0 || err.read >= 0) {
    if (past(deadline)) return false;
    std::array<pollfd, 2> fds{pollfd{out.read, POLLIN, 0}, pollfd{err.read, POLLIN, 0}};
    if (::poll(fds.data(), fds.size(), poll_timeout(deadline)) < 0) {
      if (errno == EINTR) continue;
      throw Error(std::string("cannot read from the child process: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      Pipe& p = i == 0 ? out : err;
      const ssize_t n = ::read(p.read, buf.data(), buf.size());
      if (n > 0)
        (i == 0 ? r.out : r.err).append(buf.data(), static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR)
        p.close_read();
    }
  }
  return true;
}

// waitpid, retried on EINTR; with WNOHANG, 0 while the child runs.
pid_t wait_for(pid_t pid, int& status, int flags) {
  for (;;) {
    const pid_t got = ::waitpid(pid, &status, flags);
    if (got >= 0) return got;
    if (errno != EINTR) throw Error(std::string("cannot wait for the child process: ") + std::strerror(errno));
  }
}

}  // namespace

ChildOutcome run_self(const std::vector<std::string>& arguments, double timeout_seconds, bool pass_stderr) {
  Pipe out, err;
  SpawnActions a;
  posix_spawn_file_actions_addopen(&a.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&a.actions, out.write, STDOUT_FILENO);
  if (!pass_stderr) posix_spawn_file_actions_adddup2(&a.actions, err.write, STDERR_FILENO);
  const std::string self = "/proc/self/exe";
  std::vector<char*> argv{const_cast<char*>("castel")};
  for (const auto& s : arguments) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = ::posix_spawn(&pid, self.c_str(), &a.actions, nullptr, argv.data(), environ); e != 0)
    throw Error(std::string("cannot start a child process (/proc/self/exe): ") + std::strerror(e));
  out.close_write();
  err.close_write();
  if (pass_stderr) err.close_read();
  std::optional<Clock::time_point> deadline;
  if (timeout_seconds > 0)
    deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_seconds));
  ChildOutcome r;
  int status = 0;
  bool answered = drain(out, err, r, deadline);
  // Its output closed, it may still not exit: wait for it until the deadline too.
  while (answered && wait_for(pid, status, deadline ? WNOHANG : 0) == 0) {
    if (past(deadline)) answered = false;
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!answered) {  // killed and reaped: no zombie is left
    ::kill(pid, SIGKILL);
    wait_for(pid, status, 0);
    r.timed_out = true;
  }
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  return r;
}

std::string describe_signal(int signal) {
  const char* abbrev = ::sigabbrev_np(signal);
  return "signal " + std::to_string(signal) + (abbrev ? std::string(" (SIG") + abbrev + ")" : std::string());
}

int reserve_stdout_for_result() {
  const int result = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  if (result < 0 || ::dup2(STDERR_FILENO, STDOUT_FILENO) < 0)
    throw Error(std::string("--child: cannot set up the result descriptor: ") + std::strerror(errno));
  return result;
}

void write_result(int fd, const std::string& text) {
  for (std::size_t at = 0; at < text.size();) {
    const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("--child: cannot write the result");
    at += static_cast<std::size_t>(n);
  }
}

void run_test_hooks(const std::string& file) {
  const auto hooked = [&](const char* name) {
    const char* hook = std::getenv(name);
    return hook && (std::string(hook) == "1" || std::filesystem::path(file).filename() == hook);
  };
  if (hooked("CASTEL_TEST_CHILD_ABORT")) {
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);  // a test: no core file
    std::abort();
  }
  if (hooked("CASTEL_TEST_CHILD_HANG")) {
    std::cerr << "castel: test: child " << ::getpid() << " hangs" << std::endl;
    for (;;) ::pause();
  }
}

}  // namespace castel::cli
