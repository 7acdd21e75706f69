// The castel subcommands: each registers its options on the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace castel::cli {

/// A registered subcommand's action, run after parsing.
using Action = std::function<int()>;

Action add_info(CLI::App& app);
Action add_eval(CLI::App& app);
Action add_convert(CLI::App& app);
Action add_fit(CLI::App& app);
Action add_analyze(CLI::App& app);
Action add_tessellate(CLI::App& app);
Action add_sample(CLI::App& app);
#if CASTEL_CLI_WITH_OCCT
Action add_read_model(CLI::App& app);  // hidden: the child that reads STEP, IGES and BREP files
#endif
#if CASTEL_CLI_WITH_VERIFY
Action add_verify(CLI::App& app);  // needs the OCCT and CGAL adapters
#endif

}  // namespace castel::cli
