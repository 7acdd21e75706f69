// castel read-model --child [--raw] FILE: not for users (hidden from --help). The child
// process in which read_model_input (model_input.cpp) has OCCT read a STEP, IGES or BREP
// file, so that a crash of OCCT's reader costs an error message, not castel.
#include <memory>
#include <string>

#include "batch_child.hpp"
#include "commands.hpp"
#include "model_input.hpp"

namespace castel::cli {

Action add_read_model(CLI::App& app) {
  struct Options {
    std::string file;
    InputOptions input;
    bool child = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("read-model", "the child that reads a STEP, IGES or BREP file");
  sub->group("");  // hidden from --help
  sub->add_option("FILE", o->file)->required();
  sub->add_flag("--raw", o->input.raw);
  sub->add_flag("--child", o->child)->required();
  return [o]() {
    const int result_fd = reserve_stdout_for_result();
    run_test_hooks(o->file);
    write_result(result_fd, read_model_answer(o->file, o->input));
    return 0;
  };
}

}  // namespace castel::cli
