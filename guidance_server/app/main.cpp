// guidance_server: model predictive guidance for a fleet of vehicles over
// DDS, on the native topics (native_server.cpp) or, with --ros2, as a ROS 2
// node on the wire (ros2_server.cpp). Both adapters drive the same
// GuidanceService.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "mpcg/common/input_error.hpp"
#include "mpcg/common/range.hpp"
#include "mpcg/process/command_line.hpp"
#include "mpcg/ros2/profile.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "server_options.hpp"

namespace {

using namespace mpcg;
using guidance_server::ServerOptions;

// The mission settings a Path does not carry (the ROS 2 profile's).
const std::vector<std::string> kRos2MissionKeys = {"U", "turn-radius", "switch-distance"};

/// The ROS 2 options checked and the scenario built, before anything starts.
void prepare_ros2(const CLI::App& app, ServerOptions& options,
                  const scenarios::ScenarioOptions& scenario_options) {
  if (options.namespaces.empty()) {
    throw InputError("namespace", "--ros2 needs at least one --namespace NS (e.g. asv1)");
  }
  for (std::string& ns : options.namespaces) ns = ros2::normalize_namespace(ns, "namespace");
  if (options.frame_id.empty()) throw InputError("frame-id", "must name the map frame");
  options.scenario = scenario_options.build(
      scenarios::preset_scenario(scenarios::parse_preset(options.preset, "preset")));
  options.guidance_settings_given =
      app.count("--preset") > 0 || app.count("--config") > 0 || !options.params_file.empty();
}

/// The ROS 2 profile's flags mean nothing on the native topics.
void refuse_ros2_flags(const CLI::App& app) {
  for (const std::string flag : {"namespace", "frame-id", "params-file", "config"}) {
    if (app.count("--" + flag) > 0) throw InputError(flag, "is for --ros2 only");
  }
  for (const std::string& key : kRos2MissionKeys) {
    if (app.count("--" + key) > 0) throw InputError(key, "is for --ros2 only");
  }
}

/// ROS 2 odometry is ENU with math headings by convention (REP 103).
void refuse_nav_frame_flags(const CLI::App& app) {
  for (const std::string flag : {"nav-frame", "heading", "datum"}) {
    if (app.count("--" + flag) > 0) {
      throw InputError(flag, "is for the native topics (ROS 2 odometry is ENU, REP 103)");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"guidance_server: model predictive guidance over DDS for a fleet of vehicles"};
  process::prepare_command_line(app, "guidance_server");  // before any option
  ServerOptions options;
  process::add_process_flags(app, options.process);
  process::add_ros2_flag(app, options.process);
  app.add_option("--vehicle", options.vehicle, "serve only this vehicle id (default: every one)");
  app.add_option("--preset", options.preset,
                 "guidance settings of a vehicle without a GuidanceConfig: mission | paper (the "
                 "paper's OCP)")
      ->capture_default_str();
  app.add_option("--stale-after", options.stale_after,
                 "wall time without NavState before safe references [s]")
      ->check(process::in_range(0.0, 3600.0, "s", true))
      ->default_str("0.5, lock-step 2");
  app.add_option("--state-file", options.state_file,
                 "each vehicle's mission progress, kept up to date and read back at start, so "
                 "a restarted server goes on with the active leg (native topics)");
  app.add_option("--max-ground-speed", options.position_gate.max_speed,
                 "a NavState further from the last accepted one than this speed reaches "
                 "(plus --position-tolerance) is refused [m/s]")
      ->check(process::in_range(0.0, 100.0, "m/s", true))
      ->capture_default_str();
  app.add_option("--position-tolerance", options.position_gate.tolerance,
                 "navigation noise and corrections the position gate allows on top [m]")
      ->check(process::in_range(0.0, 10000.0, "m"))
      ->capture_default_str();
  app.add_option("--max-solve-time", options.max_solve_time,
                 "wall-time budget per solve, the most a vehicle's GuidanceConfig may ask for: "
                 "the vehicles are solved one after another [s]")
      ->check(process::in_range(ranges::kSolveTime.low, ranges::kSolveTime.high, "s",
                                ranges::kSolveTime.low_open))
      ->default_str("0.1, lock-step 2");
  app.add_option("--max-vehicles", options.max_vehicles,
                 "the fleet served: sessions at most; a new vehicle id beyond it is refused, "
                 "logged and counted")
      ->check(process::in_range(1.0, 100000.0, "vehicles"))
      ->capture_default_str();
  app.add_option("--session-timeout", options.session_timeout,
                 "wall time without NavState before a vehicle's session closes (no more safe "
                 "references, its instances unregistered) [s]; 0: never")
      ->check(process::in_range(0.0, 86400.0, "s"))
      ->capture_default_str();
  app.add_option("--strength", options.strength,
                 "ownership strength of this server's references: the controllers take the "
                 "strongest live server's, a weaker one is a hot standby (docs/reliability.md)")
      ->check(process::in_range(0.0, static_cast<double>(dds::kMaxOwnershipStrength), ""))
      ->capture_default_str();
  app.add_option("--wait-readers", options.wait_readers,
                 "--lockstep: answer a vehicle's NavState only while its reference writer has "
                 "at least this many readers (mpcg launch: the controller and the recorder), so "
                 "a reader that matches late pauses the loop instead of missing samples")
      ->check(process::in_range(0.0, 1000.0, ""))
      ->capture_default_str();
  app.add_option("--peer-wait", options.peer_wait,
                 "after start, while another guidance server is discovered, wait up to this "
                 "long for its last reference of a vehicle the state file does not name before "
                 "answering it, so that a late standby goes on with the active leg, not the "
                 "nearest one [s]; 0: no wait")
      ->check(process::in_range(0.0, 10.0, "s"))
      ->capture_default_str();
  app.add_option("--wait-vehicle", options.wait_vehicle,
                 "--wait-readers applies to this vehicle id only (default: every vehicle)");
  app.add_option("--namespace", options.namespaces,
                 "--ros2: a vehicle namespace to serve (repeatable; the vehicle id)");
  app.add_option("--frame-id", options.frame_id, "--ros2: the map frame of odometry and paths")
      ->capture_default_str();
  app.add_option("--params-file", options.params_file,
                 "--ros2: ROS 2 parameters YAML (scenario keys, per /NS/guidance_server block)")
      ->check(CLI::ExistingFile);
  std::string nav_frame = "enu", heading = "math", datum;
  app.add_option("--nav-frame", nav_frame,
                 "NavState positions: enu (x east, y north, m) | ned (x north, y east, m) | "
                 "geodetic (x latitude, y longitude, deg WGS84; needs --datum)")
      ->capture_default_str();
  app.add_option("--heading", heading,
                 "NavState psi and r: math (CCW from east, CCW positive) | compass (CW from "
                 "north, CW positive; the references' r_ref and psi_ref too)")
      ->capture_default_str();
  app.add_option("--datum", datum,
                 "LAT,LON[,ALT]: deg, deg, m; the local frame's origin for --nav-frame geodetic");
  // --config and the mission's settings a Path does not carry (--ros2).
  scenarios::ScenarioOptions scenario_options;
  scenario_options.add_to(app, kRos2MissionKeys);
  const int parsed = process::parse_command_line(app, argc, argv, "guidance_server");
  if (parsed >= 0) return parsed;  // --help, --version, or a bad command line (2)
  process::install_stop_handlers();
  try {
    options.nav_frame = navigation::parse_nav_frame_settings(nav_frame, heading, datum);
    if (options.process.ros2) {
      refuse_nav_frame_flags(app);
      // A Path carries no mission id to tell a restarted mission from a new one.
      if (app.count("--state-file") > 0) {
        throw InputError("state-file", "is for the native topics (a ROS 2 Path has no mission id)");
      }
      if (app.count("--strength") > 0) {
        throw InputError("strength",
                         "is for the native topics: the ROS 2 profile's cmd_vel is shared "
                         "ownership, ROS 2's default (docs/ros2.md)");
      }
      if (app.count("--peer-wait") > 0) {
        throw InputError("peer-wait",
                         "is for the native topics: the ROS 2 profile's cmd_vel carries no "
                         "mission progress");
      }
      prepare_ros2(app, options, scenario_options);
      return guidance_server::run_ros2_server(options);
    }
    refuse_ros2_flags(app);
    if (!options.state_file.empty())
      options.resume = guidance_server::read_state_file(options.state_file);
    return guidance_server::run_native_server(options);
  } catch (const InputError& error) {
    std::fprintf(stderr, "guidance_server: invalid input: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "guidance_server: error: %s\n", error.what());
    return 1;
  }
}
