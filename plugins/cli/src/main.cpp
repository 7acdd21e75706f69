// castel: the command-line tool. Exit codes (DESIGN.md): 2 for bad input or unreadable
// files, 1 when a requested check fails, 0 otherwise.
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "castel/error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"castel: a curve kernel for CAD. Bezier, Hermite, Lagrange, B-spline and NURBS curves:\n"
               "evaluation, conversion, continuity analysis and tessellation.",
               "castel"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "castel 0.1.0");
  std::map<const CLI::App*, castel::cli::Action> actions;
  for (auto add : {castel::cli::add_info, castel::cli::add_eval, castel::cli::add_convert, castel::cli::add_fit,
                    castel::cli::add_analyze, castel::cli::add_tessellate, castel::cli::add_sample
#if CASTEL_CLI_WITH_VERIFY
                    , castel::cli::add_verify
#endif
       }) {
    const std::size_t before = app.get_subcommands({}).size();
    auto action = add(app);
    actions[app.get_subcommands({})[before]] = std::move(action);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "castel: error: " << e.what() << "\n(run 'castel --help' for usage)\n";
    return 2;
  }
  try {
    for (const auto& [sub, action] : actions)
      if (sub->parsed()) return action();
    return 2;
  } catch (const castel::Error& e) {
    std::cerr << "castel: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "castel: error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "castel: error: internal: " << e.what() << "\n";
    return 2;
  }
}
