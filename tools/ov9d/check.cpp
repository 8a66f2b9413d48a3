// `ov9d check DATASET`: placeholder until the check helper lands it.
#include "commands.h"

namespace ov9d::cli {
void add_check_command(CLI::App& app, Action* action) {}
}  // namespace ov9d::cli
