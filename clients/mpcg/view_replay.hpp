// mpcg view --replay: recorded log.csv files (mpcg simulate, record,
// compare) played on the same page, side by side, with a time slider.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mpcg/simulation/closed_loop.hpp"
#include "view_fleet.hpp"

namespace mpcg::cli::view {

struct ReplayRun {
  std::string id;  ///< the run's folder name ("mpc", "ilos"), made unique
  std::vector<simulation::LogRow> rows;
  std::vector<Polyline> segments;  ///< from summary.json's scenario beside it; empty without
  double r_max = msg::GuidanceConfig{}.r_max;  ///< rad/s, idem
};

/// Reads the logs. Throws InputError("--replay") naming the file that is
/// missing or is not a log.csv (and what is wrong with it).
std::vector<ReplayRun> load_replays(const std::vector<std::string>& files);

/// GET /api/replay: every run with all its rows (the page decimates).
nlohmann::json replay_json(const std::vector<ReplayRun>& runs);
/// GET /api/state?t=: each run as the live state is, at time t (s; the end
/// when t is past it).
nlohmann::json replay_state(const std::vector<ReplayRun>& runs, double t);

}  // namespace mpcg::cli::view
