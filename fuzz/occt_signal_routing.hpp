// OCCT's signal handlers under libFuzzer (fuzz/README.md). OSD::SetSignal, which castel::occt
// calls in its first read_model, takes every crash signal over from ASan and libFuzzer: a
// segfault outside OCCT's OCC_CATCH_SIGNALS blocks then killed the fuzzer with no stack and
// no saved input. After each read_model, route_signals() puts a router in front of OCCT's
// SIGSEGV, SIGBUS, SIGFPE and SIGILL handlers: inside an OCC_CATCH_SIGNALS block
// (Standard_ErrorHandler::IsInTryBlock) the signal goes to OCCT, which turns it into the
// exception castel reports as castel::Error, as in the CLI; anywhere else the sanitizer's
// handler is put back and the faulting instruction runs again, so ASan reports the stack and
// libFuzzer saves the input. The other signals OCCT took (SIGINT, SIGTERM, ...) get the
// sanitizer's or libFuzzer's handler back.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <ucontext.h>
#include <unistd.h>

#include <Standard_ErrorHandler.hxx>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "finding.hpp"

extern "C" void __sanitizer_print_stack_trace() __attribute__((weak));

namespace castel::fuzz {

class OcctSignalRouting {
 public:
  /// Saves the handlers in place (ASan's and libFuzzer's): call before the first read_model,
  /// after libFuzzer installed its own (which it does after LLVMFuzzerInitialize).
  static void save_sanitizer_handlers() {
    for (int sig = 1; sig < count; ++sig)
      if (sig != SIGKILL && sig != SIGSTOP) saved_ok()[at(sig)] = ::sigaction(sig, nullptr, &sanitizer()[at(sig)]) == 0;
    is_saved() = true;
    if (const char* dir = std::getenv("CASTEL_FUZZ_OCCT_SIGNAL_DIR")) note_dir() = dir;
  }

  /// Takes back from OCCT each signal whose handler is neither the sanitizer's nor the router.
  static void route_signals() {
    if (!is_saved()) return;
    for (int sig = 1; sig < count; ++sig) {
      if (!saved_ok()[at(sig)]) continue;
      struct sigaction now {};
      if (::sigaction(sig, nullptr, &now) != 0 || same_handler(now, sanitizer()[at(sig)]) || is_router(now)) continue;
      if (is_fault(sig)) {
        occt()[at(sig)] = now;
        struct sigaction router = now;  // OCCT's mask and flags: it longjmps out as before
        // On ASan's alternate stack: a stack overflow must reach a handler too.
        router.sa_flags |= SA_SIGINFO | SA_ONSTACK;
        router.sa_sigaction = &route;
        ::sigaction(sig, &router, nullptr);
      } else {
        ::sigaction(sig, &sanitizer()[at(sig)], nullptr);
      }
    }
  }

 private:
  static constexpr int count = 32;  // the classic signals, 1 to 31
  static constexpr std::size_t at(int sig) { return static_cast<std::size_t>(sig); }
  using Actions = std::array<struct sigaction, count>;
  static Actions& sanitizer() { static Actions a{}; return a; }
  static Actions& occt() { static Actions a{}; return a; }
  static std::array<bool, count>& saved_ok() { static std::array<bool, count> a{}; return a; }
  static bool& is_saved() { static bool b = false; return b; }
  // Where the inputs of the first three OCCT-caught faults go (scripts/fuzz: the crash folder).
  static std::string& note_dir() { static std::string d; return d; }

  // The input being run as <note_dir>/occt-signal-<k>, with open and write only (async-signal-safe).
  static void save_input(int k) {
    if (note_dir().empty()) return;
    char path[4096];
    std::snprintf(path, sizeof path, "%s/occt-signal-%d", note_dir().c_str(), k);
    const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return;
    std::size_t done = 0;
    while (done < current_input.size) {
      const ssize_t n = ::write(fd, current_input.data + done, current_input.size - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::close(fd);
    std::fprintf(stderr, "FUZZ OCCT SIGNAL: input (%zu bytes) saved as %s\n", current_input.size, path);
  }

  static bool is_fault(int sig) { return sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE || sig == SIGILL; }
  static bool uses_siginfo(const struct sigaction& a) { return (a.sa_flags & SA_SIGINFO) != 0; }
  static bool same_handler(const struct sigaction& a, const struct sigaction& b) {
    return uses_siginfo(a) == uses_siginfo(b) &&
           (uses_siginfo(a) ? a.sa_sigaction == b.sa_sigaction : a.sa_handler == b.sa_handler);
  }
  static bool is_router(const struct sigaction& a) { return uses_siginfo(a) && a.sa_sigaction == &route; }

  // The faulting instruction's address (x86-64 Linux; 0 elsewhere: then only the first shows).
  static std::uintptr_t faulting_pc(void* context) {
#if defined(__x86_64__) && defined(__linux__)
    if (context != nullptr)
      return static_cast<std::uintptr_t>(static_cast<ucontext_t*>(context)->uc_mcontext.gregs[REG_RIP]);
#endif
    (void)context;
    return 0;
  }

  static void route(int sig, siginfo_t* info, void* context) {
    const struct sigaction& to_occt = occt()[at(sig)];
    if (Standard_ErrorHandler::IsInTryBlock()) {
      // An OCCT bug all the same (memory OCCT should not touch): the first fault at each of
      // five faulting instructions is shown, so that a seed's fault does not hide the others.
      static std::array<std::uintptr_t, 5> seen{};
      static std::size_t shown = 0;
      const std::uintptr_t pc = faulting_pc(context);
      const auto end = seen.begin() + static_cast<std::ptrdiff_t>(shown);
      if (shown < seen.size() && std::find(seen.begin(), end, pc) == end) {
        seen[shown++] = pc;
        std::fprintf(stderr, "FUZZ OCCT SIGNAL: signal %d at address %p inside OCC_CATCH_SIGNALS; OCCT turns it into an exception\n",
                     sig, info != nullptr ? info->si_addr : nullptr);
        if (&__sanitizer_print_stack_trace != nullptr) __sanitizer_print_stack_trace();
        save_input(static_cast<int>(shown));
      }
      if (uses_siginfo(to_occt))
        to_occt.sa_sigaction(sig, info, context);
      else if (to_occt.sa_handler != SIG_DFL && to_occt.sa_handler != SIG_IGN)
        to_occt.sa_handler(sig);
      return;
    }
    // Outside OCCT's blocks: the sanitizer's handler takes the fault when the instruction
    // runs again, or, for a signal sent (raise, kill), when this handler returns.
    ::sigaction(sig, &sanitizer()[at(sig)], nullptr);
    if (info == nullptr || info->si_code <= 0) ::raise(sig);
  }
};

}  // namespace castel::fuzz
