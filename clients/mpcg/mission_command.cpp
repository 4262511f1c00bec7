// mpcg mission: publishes a Mission (and with --config, the GuidanceConfig
// of that scenario) on the transient-local topics, then stays up so that a
// guidance_server started or restarted later still gets them.
//
// --ros2: the scenario's waypoints as a nav_msgs/Path on rt/NS/mission
// (latched: transient local, keep last 1). A Path carries only the
// waypoints; the surge, turn radius, switch distance and guidance settings
// are guidance_server's parameters in that profile (docs/ros2.md), so the
// command prints the flags that give the server the same mission.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

struct MissionOptions {
  process::ProcessOptions process;
  std::string vehicle = "asv-1";
  std::string config;
  std::string waypoints;
  double surge = 0.5;
  std::uint32_t mission_id = 1;
  double exit_after = -1.0;             // s; < 0: until SIGINT/SIGTERM
  std::string guidance;                 // overrides the config's; "" keeps it (default mpc)
  std::string turn_radius;              // overrides the config's (and the lawnmower's); "" keeps it
  std::string preset;                   // overrides the config's; "" keeps it (default mission)
  std::string ros2_namespace = "asv1";  // --ros2: the vehicle's namespace and id
  std::string frame_id = ros2::kDefaultMapFrame;
};

msg::Mission waypoint_mission(const MissionOptions& o, const std::vector<path::Point>& points,
                              double surge, double switch_distance) {
  msg::Mission mission;
  mission.vehicle_id = o.vehicle;
  mission.mission_id = o.mission_id;
  mission.kind = msg::MissionKind::kWaypoints;
  for (const path::Point& p : points) mission.waypoints.push_back({p.x, p.y});
  mission.surge_speed = surge;
  mission.switch_distance = switch_distance;
  return mission;
}

/// A flag parsed as the scenario table parses it (the same name in errors).
void apply_setting(scenarios::Scenario& scenario, const std::string& key,
                   const std::string& value) {
  for (const scenarios::SettingSpec& spec : scenarios::scenario_settings()) {
    if (spec.key == key) spec.apply(scenario, value);
  }
}

/// --surge is the scenario's U: refused outside U's range, naming --surge.
void check_surge(double surge) {
  for (const scenarios::SettingSpec& spec : scenarios::scenario_settings()) {
    if (spec.key == "U" && !spec.range->contains(surge)) {
      throw InputError("surge", "must be in " + spec.range->text() + " " + spec.unit + ", got " +
                                    scenarios::format_number(surge));
    }
  }
}

/// The scenario the mission comes from: the config's, else the default
/// lawnmower's at --surge; --waypoints and --turn-radius on top. Checked as
/// `mpcg simulate` checks it, so a radius the bound cannot fly (with the
/// scenario's current) is refused naming turn-radius.
scenarios::Scenario mission_scenario(const MissionOptions& o) {
  check_surge(o.surge);
  scenarios::Scenario scenario = scenarios::preset_scenario();  // as `mpcg simulate`
  if (o.config.empty()) {
    scenario = default_lawnmower_scenario();
    scenario.U = o.surge;
  }
  scenarios::apply_preset_and_config(scenario, o.preset, o.config);
  if (!o.waypoints.empty()) {
    scenario.waypoints = scenarios::parse_waypoints(o.waypoints);
    // The lawnmower's semicircles are not these waypoints' (a config's radius is).
    if (o.config.empty()) scenario.turn_radius = 0.0;
  }
  if (!o.turn_radius.empty()) apply_setting(scenario, "turn-radius", o.turn_radius);
  scenarios::validate(scenario);
  return scenario;
}

/// Stays up until a stop signal or --exit-after: transient-local samples
/// live in their writer, and late joiners still get them.
void stay_up(const MissionOptions& o) {
  const double start = process::monotonic_seconds();
  while (!process::stop_requested() &&
         (o.exit_after < 0 || process::monotonic_seconds() - start < o.exit_after)) {
    std::this_thread::sleep_for(50ms);
  }
}

/// The flags with which guidance_server --ros2 flies the mission this
/// command would publish natively.
std::string server_flags(const MissionOptions& o, const scenarios::Scenario& scenario) {
  if (!o.config.empty()) return "--config " + o.config;
  char text[128];
  std::snprintf(text, sizeof text, "--U %g --turn-radius %g", scenario.U, scenario.turn_radius);
  std::string flags = text;
  if (scenario.switch_distance > 0.0) {
    std::snprintf(text, sizeof text, " --switch-distance %g", scenario.switch_distance);
    flags += text;
  }
  return flags;
}

/// --ros2: what the profile cannot carry is refused by name (exit 2).
void check_ros2_flags(const CLI::App& command, MissionOptions& o) {
  if (command.count("--vehicle") > 0) {
    throw InputError("vehicle", "with --ros2 the vehicle id is the --namespace");
  }
  if (!o.guidance.empty() && guidance::parse_law(o.guidance) != msg::GuidanceLaw::kMpc) {
    throw InputError("guidance", "only yaw-rate laws (mpc) fly in the ROS 2 profile");
  }
  if (command.count("--mission-id") > 0) {
    throw InputError("mission-id", "a Path has no id in the ROS 2 profile (the server numbers)");
  }
  if (o.frame_id.empty()) throw InputError("frame-id", "must not be empty");
  o.ros2_namespace = ros2::normalize_namespace(o.ros2_namespace);
}

int run_ros2_mission(const MissionOptions& o) {
  const scenarios::Scenario scenario = mission_scenario(o);
  if (scenario.guidance != msg::GuidanceLaw::kMpc) {
    throw InputError("guidance", "only yaw-rate laws (mpc) fly in the ROS 2 profile");
  }
  std::vector<msg::Point2> waypoints;
  for (const path::Point& p : scenario.waypoints) waypoints.push_back({p.x, p.y});
  const msg::ros2::Path path = ros2::to_path(waypoints, process::wall_time(), o.frame_id);
  // Refuse to publish what the server would reject (naming the Path's field).
  ros2::to_mission(path, {scenario.U, scenario.switch_distance, scenario.turn_radius},
                   o.ros2_namespace, 1, o.frame_id);
  const ros2::VehicleTopics topics = ros2::vehicle_topics(o.ros2_namespace);
  auto participant = process::make_participant(o.process, "mpcg-mission");
  auto missions = participant->create_writer<msg::ros2::Path>(
      topics.mission, process::ros2_qos(process::Ros2Topic::kMission, false));
  missions.write(path);
  std::printf(
      "mpcg mission: ROS 2 namespace '%s': nav_msgs/Path of %zu waypoints on %s, on %s domain "
      "%d; guidance_server --ros2 --namespace %s %s flies it as natively\n",
      o.ros2_namespace.c_str(), path.poses.size(), topics.mission.c_str(), o.process.dds.c_str(),
      process::effective_domain(o.process), o.ros2_namespace.c_str(),
      server_flags(o, scenario).c_str());
  std::fflush(stdout);
  stay_up(o);
  return 0;
}

struct MissionMessages {
  msg::Mission mission;
  std::optional<msg::GuidanceConfig> config;
};

/// What run_mission publishes, checked as the server checks it (InputError).
MissionMessages mission_messages(const MissionOptions& o) {
  const scenarios::Scenario scenario = mission_scenario(o);
  std::optional<msg::GuidanceConfig> config;
  msg::Mission mission = default_lawnmower_mission(o.vehicle, o.surge);
  mission.mission_id = o.mission_id;
  if (!o.config.empty()) {
    mission = waypoint_mission(o, scenario.waypoints, scenario.U, scenario.switch_distance);
    mission.guidance_law = scenario.guidance;
  }
  // Without either the server's own defaults rule (its --preset, mission).
  if (!o.config.empty() || !o.preset.empty()) {
    std::optional<navigation::CurrentEstimatorSettings> estimator;
    if (scenario.current_estimation) estimator = scenario.current_estimator;
    config = checks::to_guidance_config(scenarios::effective_mpc(scenario), estimator);
    config->vehicle_id = o.vehicle;
    config->config_id = o.mission_id;
  }
  if (!o.waypoints.empty())
    mission = waypoint_mission(o, scenario.waypoints, o.surge, scenario.switch_distance);
  mission.turn_radius = scenario.turn_radius;
  if (!o.guidance.empty()) mission.guidance_law = guidance::parse_law(o.guidance);
  checks::check(mission);  // refuse to publish what the server would reject
  return {mission, config};
}

int run_mission(const MissionOptions& o) {
  const auto [mission, config] = mission_messages(o);
  auto participant = process::make_participant(o.process, "mpcg-mission", o.vehicle);
  auto missions = participant->create_writer<msg::Mission>();
  missions.write(mission);
  dds::Writer<msg::GuidanceConfig> configs;
  if (config) {
    configs = participant->create_writer<msg::GuidanceConfig>();
    configs.write(*config);
  }
  std::printf(
      "mpcg mission: vehicle '%s', mission %u (%s, %zu waypoints, turn radius %g m, %g m/s)%s "
      "on %s domain %d\n",
      mission.vehicle_id.c_str(), mission.mission_id, msg::to_string(mission.kind),
      checks::mission_waypoints(mission).size(), mission.turn_radius, mission.surge_speed,
      config ? (config->current_estimation ? " + guidance config (current estimation on)"
                                           : " + guidance config")
             : "",
      o.process.dds.c_str(), o.process.domain);
  std::fflush(stdout);
  stay_up(o);
  return 0;
}

}  // namespace

namespace {

// The default lawnmower (docs/scenarios.md), the one definition of it.
constexpr double kLawnmowerLeg = 20.0;     // m
constexpr double kLawnmowerSpacing = 5.0;  // m
constexpr int kLawnmowerLegs = 4;

}  // namespace

void check_launch_mission(const std::string& config, const std::string& preset,
                          const std::string& vehicle, bool ros2) {
  MissionOptions o;
  o.config = config;
  o.preset = preset;
  o.vehicle = vehicle;
  if (!ros2) {
    mission_messages(o);
    return;
  }
  if (mission_scenario(o).guidance != msg::GuidanceLaw::kMpc) {
    throw InputError("guidance", "only yaw-rate laws (mpc) fly in the ROS 2 profile");
  }
}

double default_lawnmower_turn_radius() {
  return 0.5 * kLawnmowerSpacing;  // a semicircle from one survey leg to the next
}

msg::Mission default_lawnmower_mission(const std::string& vehicle_id, double surge_speed) {
  msg::Mission mission;
  mission.vehicle_id = vehicle_id;
  mission.mission_id = 1;
  mission.kind = msg::MissionKind::kLawnmower;
  mission.lawnmower = {{0.0, 0.0}, 0.0, kLawnmowerLeg, kLawnmowerSpacing, kLawnmowerLegs};
  mission.surge_speed = surge_speed;
  mission.turn_radius = default_lawnmower_turn_radius();
  return mission;
}

scenarios::Scenario default_lawnmower_scenario() {
  scenarios::Scenario scenario = scenarios::preset_scenario();  // as `mpcg simulate`
  scenario.waypoints =
      path::lawnmower_waypoints({0.0, 0.0}, 0.0, kLawnmowerLeg, kLawnmowerSpacing, kLawnmowerLegs);
  scenario.turn_radius = default_lawnmower_turn_radius();
  scenario.duration = 400.0;  // 95 m at 0.5 m/s, turns and current included
  return scenario;
}

CommandRunner add_mission_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "mission",
      "Publish a mission (default: the lawnmower of 4 survey legs joined by 3 semicircle turns) "
      "and stay up for late joiners");
  auto o = std::make_shared<MissionOptions>();
  process::add_process_flags(*command, o->process);
  process::add_ros2_flag(*command, o->process);
  command->add_option("--vehicle", o->vehicle, "vehicle id")->capture_default_str();
  command
      ->add_option("--namespace", o->ros2_namespace,
                   "--ros2: the vehicle's ROS 2 namespace (rt/NS/mission), also its id")
      ->capture_default_str();
  command->add_option("--frame-id", o->frame_id, "--ros2: the map frame of the Path")
      ->capture_default_str();
  command
      ->add_option("--config", o->config,
                   "scenario YAML: its waypoints, U, switch-distance, turn-radius, MPC and "
                   "current-estimation settings (published as a GuidanceConfig too)")
      ->check(CLI::ExistingFile);
  command->add_option("--waypoints", o->waypoints, "'x1,y1;x2,y2;...' instead of the lawnmower");
  command->add_option("--preset", o->preset,
                      "guidance settings to start from: mission (default) | paper (the paper's "
                      "OCP); overrides the config's preset");
  command->add_option("--surge", o->surge, "surge speed [m/s] (without --config), U's range");
  command->add_option("--mission-id", o->mission_id, "a new id starts a new mission");
  command->add_option("--guidance", o->guidance,
                      "guidance law: mpc | lcf | ilos | los (default: the config's, else mpc)");
  command->add_option("--turn-radius", o->turn_radius,
                      "join the lines by arcs of this radius [m]; 0 = corners (default: the "
                      "config's; the lawnmower's is half its spacing)");
  command->add_option("--exit-after", o->exit_after, "exit after this long [s]; < 0: never")
      ->default_str("never");
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    if (!o->process.ros2) {
      for (const std::string name : {"namespace", "frame-id"}) {
        if (command->count("--" + name) > 0) throw InputError(name, "needs --ros2");
      }
      return run_mission(*o);
    }
    check_ros2_flags(*command, *o);
    return run_ros2_mission(*o);
  };
}

}  // namespace mpcg::cli
