#include "mpcg/simulation/run_summary.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::simulation {

RunMission run_mission_beside(const std::filesystem::path& log) {
  RunMission mission;
  std::ifstream in(log.parent_path() / "summary.json");
  if (!in) return mission;
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.contains("scenario")) return mission;
  const nlohmann::json& s = summary["scenario"];
  try {
    if (s.contains("rmax-deg")) mission.r_max = deg_to_rad(s["rmax-deg"].get<double>());
    if (!s.contains("waypoints")) return mission;
    std::vector<path::Point> waypoints;
    for (const auto& p : s["waypoints"]) {
      waypoints.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    }
    mission.path = path::Path::from_waypoints(waypoints, s.value("turn-radius", 0.0));
  } catch (const nlohmann::json::exception&) {
    mission.path.reset();
  } catch (const InputError&) {
    mission.path.reset();
  }
  return mission;
}

}  // namespace mpcg::simulation
