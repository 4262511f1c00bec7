#include "server_options.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "mpcg/common/files.hpp"

namespace mpcg::guidance_server {

namespace {

// Real time: 4 Ts. Lock-step: longer, so a loaded machine never takes a
// slow sample for a dead vehicle (that would restart the solver and the run
// would no longer repeat `mpcg simulate`).
constexpr double kStaleAfterRealTime = 0.5;
constexpr double kStaleAfterLockstep = 2.0;

}  // namespace

guidance_service::GuidanceServiceOptions service_options(const ServerOptions& o) {
  guidance_service::GuidanceServiceOptions s;
  // Without a GuidanceConfig a vehicle flies the preset, as `mpcg simulate`
  // does. Simulated time keeps the simulator's solve budget, so a lock-step
  // run solves exactly what `mpcg simulate` solves however loaded the
  // machine; real time gets the real-time budget.
  const scenarios::Scenario preset =
      scenarios::preset_scenario(scenarios::parse_preset(o.preset, "preset"));
  s.mpc_defaults = preset.mpc;
  if (!o.process.lockstep)
    s.mpc_defaults.ipopt.max_solve_time = mpc::IpoptSettings{}.max_solve_time;
  if (o.max_solve_time > 0.0) s.mpc_defaults.ipopt.max_solve_time = o.max_solve_time;
  if (preset.current_estimation) s.estimator_defaults = preset.current_estimator;
  s.detect_stale = true;
  s.max_vehicles = o.max_vehicles;
  // The ROS 2 profile serves the namespaces it was started with: their
  // sessions (and the parameters file's configuration) live as long as it.
  s.session_timeout = o.process.ros2 ? 0.0 : o.session_timeout;
  s.stale_after = o.stale_after >= 0.0
                      ? o.stale_after
                      : (o.process.lockstep ? kStaleAfterLockstep : kStaleAfterRealTime);
  s.position_gate = o.position_gate;
  return s;
}

std::vector<guidance_service::VehicleProgress> read_state_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) return {};  // a first start: nothing to resume
  std::ostringstream text;
  text << in.rdbuf();
  return guidance_service::parse_progress(text.str(), "state-file");
}

StateFile::StateFile(std::string file, std::vector<guidance_service::VehicleProgress> known)
    : file_(std::move(file)), saved_(std::move(known)) {}

namespace {

bool same_legs(const std::vector<guidance_service::VehicleProgress>& a,
               const std::vector<guidance_service::VehicleProgress>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const auto& x, const auto& y) { return x.same_leg(y); });
}

}  // namespace

void StateFile::save(const std::vector<guidance_service::VehicleProgress>& progress, double now) {
  if (file_.empty() || progress == saved_) return;
  // A leg switch at once; d_int and the estimate (new every sample) once a second.
  if (same_legs(progress, saved_) && now - saved_at_ < kLawStateInterval) return;
  try {
    write_file_atomically(file_, guidance_service::progress_text(progress));
    saved_ = progress;
    saved_at_ = now;
    failed_ = false;
  } catch (const std::exception& error) {
    if (!failed_) spdlog::error("guidance_server: --state-file not written: {}", error.what());
    failed_ = true;
  }
}

}  // namespace mpcg::guidance_server
