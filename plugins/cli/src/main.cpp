// castel: the command-line tool. Exit codes (DESIGN.md): 2 for bad input or unreadable
// files, 1 when a requested check fails, 0 otherwise.
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "castel/error.hpp"
#include "commands.hpp"
#include "next_steps.hpp"

namespace {

// The subcommand on the command line, if any: the one parsed, or being parsed when parsing failed.
const CLI::App* chosen_subcommand(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->parsed()) return sub;
  return nullptr;
}

// The one file the subcommand reads (its FILE, IN or POINTS), or "" when it has none or several.
std::string file_argument(const CLI::App* sub) {
  if (sub == nullptr) return "";
  for (const char* name : {"FILE", "IN", "POINTS"})
    if (const CLI::Option* o = sub->get_option_no_throw(name); o != nullptr && o->results().size() == 1)
      return o->results()[0];
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"castel: a curve kernel for CAD. Bezier, Hermite, Lagrange, B-spline and NURBS curves:\n"
               "evaluation, conversion, continuity analysis and tessellation.",
               "castel"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "castel 0.1.0");
  std::map<const CLI::App*, castel::cli::Action> actions;
  for (auto add : {castel::cli::add_info, castel::cli::add_eval, castel::cli::add_convert, castel::cli::add_fit,
                    castel::cli::add_analyze, castel::cli::add_tessellate, castel::cli::add_sample
#if CASTEL_CLI_WITH_OCCT
                    , castel::cli::add_read_model
#endif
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
    // CLI11's message, where it is (the subcommand) and where to read more.
    const CLI::App* sub = chosen_subcommand(app);
    const std::string command = sub != nullptr ? sub->get_name() : "";
    // A word where the subcommand goes that names none: say so, and which there are.
    if (sub == nullptr && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const CLI::App* s : app.get_subcommands({}))
        if (!s->get_group().empty()) names += (names.empty() ? "" : ", ") + s->get_name();  // "": hidden
      const std::string word = argv[1];
      std::cerr << "castel: error: '" << word << "' is not a castel command"
                << (word == "verify" ? " in this build (verify needs CASTEL_WITH_OCCT and CASTEL_WITH_CGAL)" : "")
                << "; give one of " << names << ", or run `castel --help`\n";
      return 2;
    }
    std::cerr << "castel: error: " << (command.empty() ? "" : command + ": ") << e.what() << "; "
              << castel::cli::help_step(command) << "\n";
    return 2;
  }
  const CLI::App* sub = chosen_subcommand(app);
  try {
    for (const auto& [s, action] : actions)
      if (s == sub) return action();
    return 2;
  } catch (const castel::Error& e) {
    std::cerr << "castel: error: " << castel::cli::with_next_step(e.what(), sub->get_name(), file_argument(sub)) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "castel: error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "castel: error: internal: " << e.what() << "\n";
    return 2;
  }
}
