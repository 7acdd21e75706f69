// castel sample [-o DIR]: writes the bundled car-body sample (carbody_sample.hpp,
// data/samples/README.md) as DIR/carbody.json, and as DIR/carbody.stp and DIR/carbody.igs when
// castel is built with the OCCT adapter.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

#include "carbody_sample.hpp"
#include "castel/error.hpp"
#include "commands.hpp"
#include "input.hpp"

namespace castel::cli {

Action add_sample(CLI::App& app) {
  auto dir = std::make_shared<std::string>(".");
  CLI::App* sub = app.add_subcommand(
      "sample", "Write the car-body sample with known continuity (carbody.json, .stp, .igs) to a folder");
  sub->add_option("-o,--output", *dir, "the folder to write to, made if missing (default: the current one)");
  sub->footer("Example:\n  castel sample -o data/samples    # regenerates the bundled sample\n"
              "  castel analyze carbody.json --preset class-a");
  return [dir]() {
    std::error_code error;
    std::filesystem::create_directories(*dir, error);
    if (error) throw Error("-o: " + *dir + ": cannot make the folder: " + error.message() + "; give -o a folder you may write to");
    const Document doc = carbody_sample();
    const auto& d = std::get<DocumentOf<3>>(doc);
    const std::string what = fmt::format("{} curves, {} wires", d.curves.size(), d.wires.size());
    std::vector<std::string> names{"carbody.json"};
#if CASTEL_CLI_WITH_OCCT
    names.push_back("carbody.stp");
    names.push_back("carbody.igs");
#endif
    for (const auto& name : names) {
      const std::string path = (std::filesystem::path(*dir) / name).string();
      write_document_output(path, doc);
      std::cout << fmt::format("wrote {} ({})\n", path, what);
    }
#if !CASTEL_CLI_WITH_OCCT
    std::cout << "castel is built without the OCCT adapter: no STEP or IGES written\n";
#endif
    return 0;
  };
}

}  // namespace castel::cli
