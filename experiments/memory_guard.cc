// The programs' out-of-memory handling (rrl/cli/program.h: guard_memory) installed before main,
// with the executable's name, so that memory running out while main builds its command line is
// "NAME: error: out of memory" and exit 1 too; run() installs it again with the program's name.

#include <cerrno>

#include "rrl/cli/program.h"

namespace {
const bool guarded_before_main = (rrl::cli::guard_memory(program_invocation_short_name), true);
}  // namespace
