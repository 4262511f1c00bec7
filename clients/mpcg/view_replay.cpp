#include "view_replay.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"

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
  std::ifstream in(log.parent_path() / "summary.json");
  if (!in) return;
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.contains("scenario")) return;
  const nlohmann::json& s = summary["scenario"];
  if (s.contains("rmax-deg")) run.r_max = deg_to_rad(s["rmax-deg"].get<double>());
  if (!s.contains("waypoints")) return;
  std::vector<path::Point> waypoints;
  for (const auto& p : s["waypoints"])
    waypoints.push_back({p[0].get<double>(), p[1].get<double>()});
  const double radius = s.value("turn-radius", 0.0);
  try {
    run.segments = sample_path(path::Path::from_waypoints(waypoints, radius));
  } catch (const InputError&) {
    run.segments.clear();  // the run was made with it, so only a hand-edited summary gets here
  }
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
