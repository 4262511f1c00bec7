// What a run's summary.json says about the mission its log.csv flew: the
// waypoints, the turn radius and the yaw-rate bound of its "scenario", for
// the tools that draw a log (mpcg view --replay, mpcg plot).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "mpcg/path/path.hpp"

namespace mpcg::simulation {

struct RunMission {
  std::optional<path::Path> path;  ///< none without waypoints (a real vehicle's log)
  std::optional<double> r_max;     ///< rad/s, none if the summary does not say
};

/// The mission of the summary.json beside `log` (simulate, compare, record
/// and launch write one); an empty RunMission when there is none, or it is
/// not JSON, or has no "scenario". A path its own run could not have flown
/// (a hand-edited summary) is left out.
RunMission run_mission_beside(const std::filesystem::path& log);

}  // namespace mpcg::simulation
