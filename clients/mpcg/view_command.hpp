// mpcg view (docs/view.md): the fleet on a web page, live or replayed.
#pragma once

#include "commands.hpp"

namespace mpcg::cli {

CommandRunner add_view_command(CLI::App& app);

}  // namespace mpcg::cli
