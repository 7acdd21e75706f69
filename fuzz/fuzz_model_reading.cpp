// Fuzz target: the STEP and IGES reading path. The bytes after the first go to a temporary
// file named .stp (first byte even) or .igs (odd), which castel::occt::read_model reads and
// to_document turns into a curve document; every curve read must then evaluate to finite
// values (curve_checks.hpp). Refusing with castel::Error is fine; anything else escaping is
// a finding. OCCT itself is not instrumented; its signal handlers are routed so that a crash
// gives a stack and a saved input (occt_signal_routing.hpp, fuzz/README.md).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "castel/error.hpp"
#include "castel/occt/model.hpp"
#include "curve_checks.hpp"
#include "finding.hpp"
#include "occt_signal_routing.hpp"

namespace {

using castel::fuzz::finding;

std::string temporary_file(bool iges) {
  return (std::filesystem::temp_directory_path() /
          ("castel_fuzz_" + std::to_string(::getpid()) + (iges ? ".igs" : ".stp")))
      .string();
}

// Under libFuzzer only (LLVMFuzzerInitialize ran): the replay, as the CLI, keeps OCCT's handlers.
bool under_libfuzzer = false;

// After read_model returns or throws: OCCT's signal handlers go behind the router.
struct RouteSignalsOnExit {
  ~RouteSignalsOnExit() { castel::fuzz::OcctSignalRouting::route_signals(); }
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  under_libfuzzer = true;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  castel::fuzz::current_input = {data, size};
  static const bool saved = [] {  // at the first input: libFuzzer's handlers are in by then
    if (!under_libfuzzer) return true;
    castel::fuzz::OcctSignalRouting::save_sanitizer_handlers();
    // A first read_model on a dummy file, so that OCCT's handlers are in and routed before
    // the first real input too (a crasher replayed alone).
    const std::string dummy = temporary_file(false) + ".brep";
    std::ofstream(dummy) << "not a BREP file\n";
    try {
      const RouteSignalsOnExit route;
      (void)castel::occt::read_model(dummy, {});
    } catch (const castel::Error&) {
    }
    std::filesystem::remove(dummy);
    return true;
  }();
  (void)saved;
  if (size == 0) return 0;
  const std::string path = temporary_file((data[0] & 1) != 0);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  // Anything but castel::Error escaping is a finding (an OCCT Standard_Failure castel let through?).
  castel::fuzz::only_castel_errors("read_model, to_document or an accepted curve", [&] {
    castel::occt::ReadOptions options;
    options.heal = (data[0] & 2) == 0;
    const castel::occt::Model model = [&] {
      const RouteSignalsOnExit route;
      return castel::occt::read_model(path, options);
    }();
    for (std::size_t i = 0; i < model.curves.size(); ++i)
      castel::fuzz::check_curve(model.curves[i].curve, "curves[" + std::to_string(i) + "]", 2);
    const castel::DocumentOf<3> document = castel::occt::to_document(model);
    if (document.curves.size() != model.curves.size())
      finding("to_document gives " + std::to_string(document.curves.size()) + " curves for " +
              std::to_string(model.curves.size()) + " model curves");
    document.resolve_wires();
  });
  std::filesystem::remove(path);
  return 0;
}
