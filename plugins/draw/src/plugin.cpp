// The plugin's entry point: `pload` finds PLUGINFACTORY (Draw_PluginMacro.hxx) in
// libcastel_draw.so and calls it with the interpreter.
#include <Draw_PluginMacro.hxx>

#include "commands.hpp"

namespace castel::draw {

struct Plugin {
  static void Factory(Draw_Interpretor& di) {
    static bool done = false;  // pload twice adds the commands once
    if (done) return;
    done = true;
    add_analyze(di);
    add_tessellate(di);
    add_convert(di);
    add_verify(di);
  }
};

}  // namespace castel::draw

DPLUGIN(castel::draw::Plugin)
