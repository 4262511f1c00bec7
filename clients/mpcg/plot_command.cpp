// mpcg plot LOG.csv|RUN_DIR [--out DIR]: the log is checked and the
// mission's path sampled here, with the guidance's own geometry; the script
// (clients/plot/run_plots.py) only draws what it is given.
#include "plot_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "compare_common.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "mpcg/simulation/run_summary.hpp"

#ifndef MPCG_RUN_PLOT_SCRIPT
#define MPCG_RUN_PLOT_SCRIPT "clients/plot/run_plots.py"
#endif

namespace mpcg::cli {

namespace fs = std::filesystem;

namespace {

constexpr double kArcStep = 2.0 * kPi / 180.0;  // rad between drawn points of an arc

// What the script draws beside the log: the path as polylines, the bound.
nlohmann::json plot_spec(const fs::path& log) {
  const simulation::RunMission mission = simulation::run_mission_beside(log);
  nlohmann::json segments = nlohmann::json::array();
  if (mission.path) {
    for (const auto& points : path::polylines(*mission.path, kArcStep)) {
      nlohmann::json line = nlohmann::json::array();
      for (const path::Point& p : points) line.push_back({p.x, p.y});
      segments.push_back(std::move(line));
    }
  }
  const double r_max = mission.r_max.value_or(scenarios::Scenario{}.r_max);
  fs::path run = fs::absolute(log).parent_path();
  return {{"segments", std::move(segments)},
          {"rmax_deg", rad_to_deg(r_max)},
          {"title", run.filename().string()}};
}

// A temporary file for the spec, removed when it goes out of scope.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& text) {
    char name[] = "/tmp/mpcg-plot-XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) throw std::runtime_error("mpcg plot: cannot create a temporary file");
    close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~TemporaryFile() { std::remove(path_.c_str()); }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A run directory stands for its log.csv.
fs::path log_of(const fs::path& input, const std::string& field) {
  const fs::path log = fs::is_directory(input) ? input / "log.csv" : input;
  if (!fs::is_regular_file(log)) {
    throw InputError(field, "'" + input.string() + "' is neither a log.csv nor a run directory " +
                                "holding one");
  }
  return log;
}

}  // namespace

bool plot_run(const fs::path& log, const fs::path& out, const std::string& field) {
  const std::vector<simulation::LogRow> rows = [&] {
    try {
      return simulation::read_log_csv(log);
    } catch (const InputError& error) {
      throw InputError(field, "'" + log.string() + "' is not a log.csv: " + error.what());
    }
  }();
  if (rows.empty()) throw InputError(field, "'" + log.string() + "' has no rows to draw");
  if (fs::exists(out) && !fs::is_directory(out)) {
    throw InputError("--out", "'" + out.string() + "' is a file, not a directory");
  }
  fs::create_directories(out);
  const TemporaryFile spec(plot_spec(log).dump());
  const bool drawn = draw_figures(MPCG_RUN_PLOT_SCRIPT, {log.string(), spec.path(), out.string()});
  if (drawn) std::printf("figures: %s/{path,errors,yaw_rate,solver}.png\n", out.c_str());
  return drawn;
}

void add_plot_flag(CLI::App& command, bool& plot) {
  command.add_flag("--plot", plot,
                   "also draw the run's figures beside its log (path, d and beta, r against the "
                   "bound, solver: mpcg plot)");
}

void plot_if_asked(bool plot, const fs::path& log) {
  // A run that ended early (a mission not complete, a timeout) is worth
  // its figures too; one that wrote no log has none.
  if (plot && fs::is_regular_file(log)) plot_run(log, log.parent_path(), "--plot");
}

CommandRunner add_plot_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "plot", "Figures of one run: path, d and beta, r and r_ref against the bound, solver");
  auto input = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  command->add_option("run", *input, "a log.csv, or a run directory holding one")->required();
  command->add_option("--out", *out, "where the figures go (default: beside the log)");
  return [command, input, out]() {
    if (!command->parsed()) return -1;
    const fs::path log = log_of(*input, "run");
    return plot_run(log, out->empty() ? log.parent_path() : fs::path(*out), "run") ? 0 : 1;
  };
}

}  // namespace mpcg::cli
