// What the guidance_server's two adapters share: the options of the
// process and the guidance service they make of them.
#pragma once

#include <string>
#include <vector>

#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/navigation/nav_frame.hpp"
#include "mpcg/navigation/position_gate.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace mpcg::guidance_server {

struct ServerOptions {
  process::ProcessOptions process;
  std::string vehicle;        ///< native: empty serves every vehicle
  double stale_after = -1.0;  ///< < 0: the mode's default (real time 0.5 s, lock-step 2 s)
  double ts = 0.125;
  /// s, the solve budget (--max-solve-time), a GuidanceConfig's cap too;
  /// <= 0: the mode's (real time 0.1 s, lock-step the simulator's 2 s).
  double max_solve_time = -1.0;
  /// --state-file: each vehicle's mission progress, written as it changes
  /// and read back at start (native topics only); "" for none.
  std::string state_file;
  /// The progress read from it at start.
  std::vector<guidance_service::VehicleProgress> resume;
  /// The plausibility gate on NavState positions (--max-ground-speed, --position-tolerance).
  navigation::PositionGateSettings position_gate;
  /// The stated fleet: sessions at most; a new vehicle beyond it is refused.
  std::size_t max_vehicles = 128;
  /// s without a NavState before a vehicle's session closes (native topics).
  double session_timeout = 60.0;
  std::string preset = "mission";  ///< the guidance settings of vehicles without a GuidanceConfig
  /// How NavState reports positions and headings (--nav-frame, --heading,
  /// --datum; docs/navigation.md): turned into the local ENU frame on input,
  /// the references' r_ref and psi_ref back into the heading convention.
  navigation::NavFrameSettings nav_frame;
  /// --strength: the ownership strength of the references and current
  /// estimates (hot standby, docs/reliability.md): the controllers take the
  /// strongest live server's. Native topics only.
  long strength = 0;
  /// --wait-readers: lock-step only, a NavState is answered only while the
  /// vehicle's reference writer has this many matched readers (0: always).
  unsigned wait_readers = 0;
  std::string wait_vehicle;  ///< --wait-vehicle: the vehicle it applies to; "" every one
  /// --peer-wait: s after start during which, while discovery shows another
  /// server, a vehicle the state file does not name is not answered until
  /// that server's reference for it is heard (transient-local, a round trip
  /// after discovery): a late standby or a restart beside one goes on with
  /// the active leg. 0: no wait.
  double peer_wait = 1.0;

  // The ROS 2 profile (--ros2, docs/ros2.md).
  std::vector<std::string> namespaces;  ///< the vehicles served, normalized
  std::string frame_id = "map";         ///< the map frame of odometry and paths
  std::string params_file;              ///< ROS 2 parameters, applied per namespace
  /// The scenario the settings come from (--preset, --config, --U, ...).
  scenarios::Scenario scenario;
  /// A GuidanceConfig is made of `scenario` only when the command line asked
  /// for guidance settings (--preset, --config, --params-file); otherwise
  /// the service's defaults rule, as for a native vehicle without one.
  bool guidance_settings_given = false;
};

/// The service's options: defaults of the preset, the mode's solve budget
/// and staleness.
guidance_service::GuidanceServiceOptions service_options(const ServerOptions& options);

/// The progress in `file`, none if it does not exist; throws
/// mpcg::InputError naming "state-file" for a file that is not one.
std::vector<guidance_service::VehicleProgress> read_state_file(const std::string& file);

/// Keeps --state-file up to date: rewrites it (atomically) when a vehicle's
/// leg changed since the last write, and when only the law state (d_int, the
/// current estimate) did, at most once per kLawStateInterval.
class StateFile {
 public:
  explicit StateFile(std::string file, std::vector<guidance_service::VehicleProgress> known = {});
  /// Whether there is a file to keep (--state-file given).
  bool enabled() const { return !file_.empty(); }
  /// `now`: monotonic s.
  void save(const std::vector<guidance_service::VehicleProgress>& progress, double now);

  static constexpr double kLawStateInterval = 1.0;  // s

 private:
  std::string file_;
  std::vector<guidance_service::VehicleProgress> saved_;
  double saved_at_ = -1e300;
  bool failed_ = false;  // logged once
};

/// The native topics (docs/dds.md) until SIGINT/SIGTERM; the exit status.
int run_native_server(const ServerOptions& options);
/// The ROS 2 profile's topics (docs/ros2.md) until SIGINT/SIGTERM.
int run_ros2_server(const ServerOptions& options);

}  // namespace mpcg::guidance_server
