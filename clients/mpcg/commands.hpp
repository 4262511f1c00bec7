// The mpcg sub-commands. Each registers itself on the top-level app and
// returns the function that runs it after parsing.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace mpcg::cli {

/// Runs after a successful parse; returns the process exit status.
using CommandRunner = std::function<int()>;

CommandRunner add_simulate_command(CLI::App& app);
CommandRunner add_bench_command(CLI::App& app);
CommandRunner add_tune_command(CLI::App& app);
CommandRunner add_compare_command(CLI::App& app);
CommandRunner add_evaluate_command(CLI::App& app);
CommandRunner add_plot_command(CLI::App& app);

/// Exit status for rejected input (bad flag, bad config value).
inline constexpr int kExitBadInput = 2;

}  // namespace mpcg::cli
