// mpcg view: what the viewer knows of each vehicle, fed by the DDS thread
// and read by the HTTP threads (docs/view.md). Every accepted reference
// becomes one Sample, kept in a bounded history per vehicle: the trail on
// the map and the page's time plots are drawn from it, so a slow page
// decimates what it draws, never what the viewer received.
#pragma once

#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg/path/path.hpp"

namespace mpcg::cli::view {

/// One guidance step of one vehicle: the pose it answered and the answer.
struct Sample {
  std::uint64_t n = 0;       ///< fleet-wide order of arrival (the event stream's cursor)
  double t = 0.0;            ///< s, the NavState's stamp
  double received_ms = 0.0;  ///< ms since the epoch when the viewer took it (delay measurement)
  double x = 0.0, y = 0.0, psi = 0.0, r = 0.0;
  double d = 0.0, beta = 0.0, r_ref = 0.0, solve_ms = 0.0;
  int line = -1;
  int iterations = 0;
};

/// The mission path sampled for drawing: one polyline per segment (a line's
/// two ends, an arc's points every few degrees), in the order of
/// YawRateReference.active_line.
using Polyline = std::vector<std::array<double, 2>>;
std::vector<Polyline> sample_path(const path::Path& path);
/// Sets out["path"] (every segment's points in order) and out["segments"]
/// (the same, one array per segment).
void add_path_json(const std::vector<Polyline>& segments, nlohmann::json& out);

struct VehicleState {
  std::deque<Sample> history;             ///< oldest first, at most Fleet::kHistory
  std::optional<msg::NavState> nav;       ///< the latest
  std::optional<msg::NavState> answered;  ///< the one the latest reference answered
  std::optional<msg::YawRateReference> reference;
  std::optional<msg::Status> status;  ///< the guidance_server's for this vehicle
  std::optional<msg::CurrentEstimate> estimate;
  std::vector<Polyline> segments;
  /// The horizon as published (the ROS 2 profile's mpc/predicted_path);
  /// without it, the one integrated from `reference`.
  std::optional<Polyline> published_prediction;
  std::uint32_t mission_id = 0;
  std::uint64_t path_rev = 0;  ///< changes with the mission (the stream resends the path)
  double r_max = msg::GuidanceConfig{}.r_max;  ///< rad/s, until a GuidanceConfig says otherwise
  std::string law;
};

/// What one event-stream client has been sent so far.
struct Cursor {
  std::uint64_t n = 0;                         ///< samples up to this one
  std::map<std::string, std::uint64_t> paths;  ///< path_rev per vehicle
};

class Fleet {
 public:
  static constexpr std::size_t kHistory = 2400;  ///< samples per vehicle: 5 min at 8 Hz

  void on_nav(const msg::NavState& nav);
  void on_reference(const msg::YawRateReference& reference);
  void on_status(const msg::Status& status);
  void on_estimate(const msg::CurrentEstimate& estimate);
  void on_mission(const msg::Mission& mission);
  void on_config(const msg::GuidanceConfig& config);
  /// A predicted horizon published in x/y (mpc/predicted_path).
  void on_prediction(const std::string& vehicle_id, Polyline points);

  /// GET /api/state: every vehicle, its latest state, path and trail.
  nlohmann::json state() const;
  /// The next event for `cursor` (the samples it has not had, a path it has
  /// not had), waiting up to `wait_ms` for one; null if none came.
  nlohmann::json next_event(Cursor& cursor, int wait_ms) const;
  /// Wakes every waiting stream (at shutdown).
  void wake_all() const;

 private:
  nlohmann::json vehicle_json(const std::string& id, const VehicleState& v,
                              const std::deque<Sample>& samples, bool with_path) const;
  void changed();

  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::map<std::string, VehicleState> vehicles_;
  std::map<std::string, std::deque<msg::NavState>>
      recent_navs_;  ///< to pair a reference with its pose
  std::uint64_t n_ = 0;
  std::uint64_t path_revs_ = 0;
};

}  // namespace mpcg::cli::view
