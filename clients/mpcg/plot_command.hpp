// mpcg plot: the figures of one run (docs/plot.md), also drawn by the
// commands that take --plot.
#pragma once

#include <filesystem>
#include <string>

#include "commands.hpp"

namespace mpcg::cli {

/// Draws the figures of the run whose log is `log` into `out` (created if
/// needed): path.png (the mission's lines and arcs, from the summary.json
/// beside the log, and the vehicle's track), errors.png (d, beta),
/// yaw_rate.png (r and r_ref against +-r_max), solver.png (solve time,
/// iterations) and plot.json (what each figure drew). Throws
/// InputError(field) when `log` is not a readable log.csv and
/// InputError("--out") when `out` is a file; returns false, saying why, when
/// python3 with matplotlib is missing or the script fails.
bool plot_run(const std::filesystem::path& log, const std::filesystem::path& out,
              const std::string& field);

/// --plot on a command that writes a run: draw its figures beside its log.
void add_plot_flag(CLI::App& command, bool& plot);
/// What a command with --plot does once its run ended: plot_run of `log`
/// into its directory, if the run wrote one. A missing matplotlib is said,
/// and is not the run's failure.
void plot_if_asked(bool plot, const std::filesystem::path& log);

CommandRunner add_plot_command(CLI::App& app);

}  // namespace mpcg::cli
