#include "view_replay.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "mpcg/simulation/run_summary.hpp"

namespace mpcg::cli::view {

namespace {

std::string run_id(const std::filesystem::path& file, std::set<std::string>& taken) {
  std::string base = file.parent_path().filename().string();
  if (base.empty() || base == ".") base = file.stem().string();
  std::string id = base;
  for (int i = 2; taken.count(id); ++i) id = base + "#" + std::to_string(i);
  taken.insert(id);
  return id;
}

// The mission and r_max of the run, from the scenario its summary.json
// records; a log without one (a real vehicle's) replays without its path.
void read_summary(const std::filesystem::path& log, ReplayRun& run) {
  const simulation::RunMission mission = simulation::run_mission_beside(log);
  if (mission.r_max) run.r_max = *mission.r_max;
  if (mission.path) run.segments = sample_path(*mission.path);
}

nlohmann::json row_json(const simulation::LogRow& r) {
  return {{"t", r.t},
          {"x", r.x},
          {"y", r.y},
          {"psi", r.psi},
          {"r", r.r},
          {"r_ref", r.r_ref},
          {"d", r.d},
          {"beta", r.beta},
          {"line", r.line},
          {"solve_ms", r.solve_ms},
          {"iterations", r.iterations},
          {"status", r.solver_status}};
}

nlohmann::json run_header(const ReplayRun& run) {
  nlohmann::json out = {{"id", run.id}, {"r_max", run.r_max}};
  add_path_json(run.segments, out);
  return out;
}

}  // namespace

std::vector<ReplayRun> load_replays(const std::vector<std::string>& files) {
  std::vector<ReplayRun> runs;
  std::set<std::string> taken;
  for (const std::string& name : files) {
    const std::filesystem::path file(name);
    if (!std::filesystem::is_regular_file(file)) {
      throw InputError("--replay", "'" + name + "' is not a file");
    }
    ReplayRun run;
    try {
      run.rows = simulation::read_log_csv(file);
    } catch (const InputError& error) {
      throw InputError("--replay", "'" + name + "' is not a log.csv: " + error.what());
    }
    if (run.rows.empty()) throw InputError("--replay", "'" + name + "' has no rows");
    run.id = run_id(file, taken);
    read_summary(file, run);
    runs.push_back(std::move(run));
  }
  return runs;
}

nlohmann::json replay_json(const std::vector<ReplayRun>& runs) {
  nlohmann::json out = nlohmann::json::array();
  for (const ReplayRun& run : runs) {
    nlohmann::json one = run_header(run);
    nlohmann::json rows = nlohmann::json::array();
    for (const simulation::LogRow& r : run.rows) rows.push_back(row_json(r));
    one["rows"] = std::move(rows);
    out.push_back(std::move(one));
  }
  return {{"runs", std::move(out)}};
}

nlohmann::json replay_state(const std::vector<ReplayRun>& runs, double t) {
  nlohmann::json vehicles = nlohmann::json::array();
  for (const ReplayRun& run : runs) {
    // The last row at or before t (the first one before the run starts).
    auto it = std::upper_bound(run.rows.begin(), run.rows.end(), t,
                               [](double v, const simulation::LogRow& r) { return v < r.t; });
    const simulation::LogRow& row = it == run.rows.begin() ? run.rows.front() : *std::prev(it);
    nlohmann::json one = run_header(run);
    one.update(row_json(row));
    one["prediction"] = nlohmann::json::array();  // a log keeps no horizon
    vehicles.push_back(std::move(one));
  }
  return {{"vehicles", std::move(vehicles)}};
}

}  // namespace mpcg::cli::view
