// What to do after an error. Every castel error names the problem and where; when the user
// can do something about it, the message ends with that ("...; run `castel info FILE` to list
// its curves"). The command-line tool's own messages say it where they are thrown; the
// kernel's and the adapters' messages stay as they are, and get their next step here, where
// the tool catches them.
#pragma once

#include <string>

namespace castel::cli {

/// `message` with its next step appended after "; " when the message is one whose next step
/// is known (a curve that no --curve names, a missing or unreadable file, a document that does
/// not validate, a tessellation tolerance out of reach, ...). `command` is the subcommand that
/// failed and `file` the file it was reading ("" when there is none or several).
std::string with_next_step(const std::string& message, const std::string& command, const std::string& file);

/// The ending of a command-line parse error: "run `castel COMMAND --help`" (`castel --help`
/// when no subcommand was given).
std::string help_step(const std::string& command);

}  // namespace castel::cli
