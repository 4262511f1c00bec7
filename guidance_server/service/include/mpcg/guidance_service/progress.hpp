// Where each vehicle is in its mission, kept by guidance_server in its
// --state-file so that a restarted server goes on with the active segment
// (not the nearest one: on an out-and-back mission the nearest segment is
// often the wrong leg), the MPC's d_int on it and the current estimate. The
// solver's warm start restarts (docs/reliability.md section 9).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mpcg::guidance_service {

/// The current estimate a session had (msg::CurrentEstimate's fields).
struct CurrentProgress {
  double nu_x = 0.0, nu_y = 0.0;                  ///< m/s, earth frame
  double var_x = 0.0, var_y = 0.0, cov_xy = 0.0;  ///< (m/s)^2
  int samples = 0;                                ///< fixes fused since its last reset

  bool operator==(const CurrentProgress& other) const {
    return nu_x == other.nu_x && nu_y == other.nu_y && var_x == other.var_x &&
           var_y == other.var_y && cov_xy == other.cov_xy && samples == other.samples;
  }
};

struct VehicleProgress {
  VehicleProgress() = default;
  /// A leg, without law state (as a format 1 file has it).
  VehicleProgress(std::string vehicle, std::uint32_t mission, std::size_t active_segment, bool done)
      : vehicle_id(std::move(vehicle)),
        mission_id(mission),
        segment(active_segment),
        complete(done) {}

  std::string vehicle_id;
  std::uint32_t mission_id = 0;
  std::size_t segment = 0;  ///< the active segment of the mission's path (lines and arcs)
  bool complete = false;
  /// The law's state at the last answered NavState (stamp, s; 0: none yet):
  /// the MPC's d_int on `segment` and the current estimate, if estimating.
  double stamp = 0.0;
  double d_int = 0.0;  ///< m s
  std::optional<CurrentProgress> current;
  /// Heard from another server's reference rather than read from a state
  /// file (for the log only; not saved).
  bool from_peer = false;

  /// The same mission and leg (what must reach the disk at once).
  bool same_leg(const VehicleProgress& other) const {
    return vehicle_id == other.vehicle_id && mission_id == other.mission_id &&
           segment == other.segment && complete == other.complete;
  }
  bool operator==(const VehicleProgress& other) const {
    return same_leg(other) && stamp == other.stamp && d_int == other.d_int &&
           current == other.current;
  }
};

/// The state file's text (JSON: "format" and "vehicles").
std::string progress_text(const std::vector<VehicleProgress>& progress);

/// Parses progress_text's output; throws mpcg::InputError naming `field`
/// (the flag, "state-file") and what is wrong for anything else.
std::vector<VehicleProgress> parse_progress(const std::string& text, const std::string& field);

}  // namespace mpcg::guidance_service
