// castel's DRAW commands, each added to the interpreter with its help under the group "castel".
#pragma once

#include <Draw_Interpretor.hxx>

namespace castel::draw {

inline constexpr const char* command_group = "castel";

void add_analyze(Draw_Interpretor& di);
void add_tessellate(Draw_Interpretor& di);
void add_convert(Draw_Interpretor& di);
void add_verify(Draw_Interpretor& di);

}  // namespace castel::draw
