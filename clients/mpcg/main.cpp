// mpcg: the command-line front end of the model predictive guidance.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "commands.hpp"
#include "system_commands.hpp"
#ifdef MPCG_WITH_VIEW  // not in the container images (MPCG_BUILD_VIEW)
#include "view_command.hpp"
#endif
#include "mpcg/common/input_error.hpp"
#include "mpcg/process/command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mpcg: model predictive guidance for underactuated marine vehicles"};
  mpcg::process::prepare_command_line(app, "mpcg");  // before any option: defaults, --version
  app.require_subcommand(1);
  std::vector<mpcg::cli::CommandRunner> commands = {
      mpcg::cli::add_simulate_command(app), mpcg::cli::add_bench_command(app),
      mpcg::cli::add_tune_command(app),     mpcg::cli::add_compare_command(app),
      mpcg::cli::add_evaluate_command(app), mpcg::cli::add_mission_command(app),
      mpcg::cli::add_record_command(app),   mpcg::cli::add_monitor_command(app),
      mpcg::cli::add_launch_command(app),   mpcg::cli::add_plot_command(app),
#ifdef MPCG_WITH_VIEW
      mpcg::cli::add_view_command(app),
#endif
  };
  const int parsed = mpcg::process::parse_command_line(app, argc, argv, "mpcg");
  if (parsed >= 0) return parsed;  // --help, --version, or a bad command line (2)
  try {
    for (const auto& run : commands) {
      const int status = run();
      if (status >= 0) return status;
    }
  } catch (const mpcg::InputError& error) {
    std::fprintf(stderr, "mpcg: invalid input: %s\n", error.what());
    return mpcg::cli::kExitBadInput;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "mpcg: error: %s\n", error.what());
    return 1;
  }
  return 1;
}
