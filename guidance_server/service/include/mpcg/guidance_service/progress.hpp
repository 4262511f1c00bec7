// Where each vehicle is in its mission, kept by guidance_server in its
// --state-file so that a restarted server goes on with the active segment
// (not the nearest one: on an out-and-back mission the nearest segment is
// often the wrong leg). The solver, d_int and the current estimate restart,
// as after any restart of the guidance (docs/reliability.md section 9).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mpcg::guidance_service {

struct VehicleProgress {
  std::string vehicle_id;
  std::uint32_t mission_id = 0;
  std::size_t segment = 0;  ///< the active segment of the mission's path (lines and arcs)
  bool complete = false;

  bool operator==(const VehicleProgress& other) const {
    return vehicle_id == other.vehicle_id && mission_id == other.mission_id &&
           segment == other.segment && complete == other.complete;
  }
};

/// The state file's text (JSON: "format" and "vehicles").
std::string progress_text(const std::vector<VehicleProgress>& progress);

/// Parses progress_text's output; throws mpcg::InputError naming `field`
/// (the flag, "state-file") and what is wrong for anything else.
std::vector<VehicleProgress> parse_progress(const std::string& text, const std::string& field);

}  // namespace mpcg::guidance_service
