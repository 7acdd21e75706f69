// One file of a batch analysed in a child process: castel runs itself (/proc/self/exe) so
// that a crash of OCCT's reader, which is neither thread-safe nor proof against every
// broken file, costs that file only.
#pragma once

#include <string>
#include <vector>

namespace castel::cli {

struct ChildOutcome {
  int exit_code = -1;  // the child's exit status, or -1 when it died of a signal
  int signal = 0;      // the signal it died of, 0 when it exited
  bool timed_out = false;  // it gave no answer within the timeout and was killed (SIGKILL)
  std::string out, err;
};

/// Runs this executable with `arguments` (argv[1]...), its standard input /dev/null, and
/// returns its exit and everything it wrote to stdout and stderr. A child still running
/// `timeout_seconds` after its start (0: no limit) is killed with SIGKILL and reaped, and
/// its outcome says so. A failure to start it is a castel::Error.
/// With `pass_stderr` the child writes to this process's stderr (a progress bar on the
/// terminal) and `err` stays empty.
ChildOutcome run_self(const std::vector<std::string>& arguments, double timeout_seconds = 0,
                      bool pass_stderr = false);

/// "signal 11 (SIGSEGV)".
std::string describe_signal(int signal);

/// In a child: sends everything later written to stdout (by castel or by a library) to
/// stderr and returns a descriptor to the original stdout, for the result only.
int reserve_stdout_for_result();

/// Writes all of `text` to the result descriptor; a castel::Error when it cannot.
void write_result(int fd, const std::string& text);

/// In a child reading `file`: the tests' hooks. CASTEL_TEST_CHILD_ABORT=1 (or = the file's
/// base name) makes it abort as a crashing reader would; CASTEL_TEST_CHILD_HANG makes it say
/// its pid on stderr and sleep, as a reader in an endless loop would.
void run_test_hooks(const std::string& file);

}  // namespace castel::cli
