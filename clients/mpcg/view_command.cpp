// mpcg view: a live web view of the fleet (docs/view.md). A DDS subscriber
// only: its stream readers are best-effort, so however slow the viewer or
// its pages are, no writer of the guidance loop ever waits for it. With
// --replay it serves recorded log.csv files instead, and joins no domain;
// with --ros2 it reads the ROS 2 profile's topics of each --namespace.
#include "view_command.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <thread>

#include "mpcg/common/input_error.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "system_commands.hpp"
#include "view_fleet.hpp"
#include "view_replay.hpp"
#include "view_ros2.hpp"
#include "view_server.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

constexpr int kViewerNice = 10;

struct ViewOptions {
  process::ProcessOptions process;
  int port = 8080;
  std::string bind = "127.0.0.1";
  std::vector<std::string> replay;
  std::string web = MPCG_VIEW_WEB_DIR;
  double duration = -1.0;  // s; < 0: until SIGINT
  // --ros2: the vehicles' namespaces, and what the guidance was given that
  // the topics do not carry (the scenario: turn radius, r_max, ...).
  std::vector<std::string> namespaces;
  std::string frame_id = ros2::kDefaultMapFrame;
  std::string preset;
  std::string config;
  view::Ros2ViewSettings ros2;  // from the scenario, by check_view_options
};

// Keep-last 16 best effort: a burst survives a busy viewer, and a reliable
// writer never blocks on this reader.
dds::QosProfile watch_qos(dds::MessageType type) {
  dds::QosProfile qos = dds::default_qos(type);
  qos.reliability = dds::Reliability::kBestEffort;
  qos.history_depth = 16;
  qos.deadline = 0.0;
  return qos;
}

void wait_until_stopped(const ViewOptions& o, const std::function<void()>& step) {
  const double start = process::monotonic_seconds();
  while (!process::stop_requested() &&
         (o.duration < 0 || process::monotonic_seconds() - start < o.duration)) {
    step();
  }
}

void announce(const ViewOptions& o, int port, const char* what) {
  std::printf("mpcg view: %s on http://%s:%d/\n", what, o.bind.c_str(), port);
  std::fflush(stdout);
}

int run_replay(const ViewOptions& o) {
  const std::vector<view::ReplayRun> runs = view::load_replays(o.replay);
  view::ViewServer server(nullptr, &runs, o.web);
  announce(o, server.start(o.bind, o.port), "replaying");
  wait_until_stopped(o, [] { std::this_thread::sleep_for(100ms); });
  return 0;
}

// Nice 10 before any thread starts (Linux threads inherit it): on a host
// shared with the guidance, the viewer's CPU never comes before the loop's.
void yield_to_guidance() {
  if (setpriority(PRIO_PROCESS, 0, kViewerNice) != 0) {
    spdlog::warn("mpcg view: could not lower its priority: {}", std::strerror(errno));
  }
}

view::Ros2ViewSettings ros2_settings(const ViewOptions& o) {
  scenarios::Scenario scenario = scenarios::preset_scenario();
  scenarios::apply_preset_and_config(scenario, o.preset, o.config);
  view::Ros2ViewSettings settings;
  settings.frame_id = o.frame_id;
  settings.turn_radius = scenario.turn_radius;
  settings.switch_distance = scenario.switch_distance;
  settings.r_max = scenario.r_max;
  return settings;
}

// One vehicle namespace's ROS 2 topics.
struct Ros2Vehicle {
  std::string ns;
  dds::Reader<msg::ros2::Odometry> odom;
  dds::Reader<msg::ros2::Path> mission;
  dds::Reader<msg::ros2::Twist> cmd_vel;
  dds::Reader<msg::ros2::Path> predicted_path;
};

// The streams best effort, as the native ones: a reliable publisher never
// waits for the viewer. The mission stays reliable and transient local (a
// viewer started late gets it).
dds::QosProfile ros2_watch_qos(process::Ros2Topic topic) {
  dds::QosProfile qos = process::ros2_qos(topic, false);
  if (topic != process::Ros2Topic::kMission && topic != process::Ros2Topic::kDiagnostics) {
    qos.reliability = dds::Reliability::kBestEffort;
  }
  return qos;
}

int run_live_ros2(const ViewOptions& o) {
  yield_to_guidance();
  view::Fleet fleet;
  view::Ros2Feed feed(fleet, o.ros2);
  view::ViewServer server(&fleet, nullptr, o.web);
  const int port = server.start(o.bind, o.port);
  auto participant = process::make_participant(o.process, "mpcg-view");
  using process::Ros2Topic;
  process::Wakeup wakeup;
  std::vector<Ros2Vehicle> vehicles;
  for (const std::string& ns : o.namespaces) {
    const ros2::VehicleTopics topics = ros2::vehicle_topics(ns);
    Ros2Vehicle v{ns,
                  participant->create_reader<msg::ros2::Odometry>(
                      topics.odom, ros2_watch_qos(Ros2Topic::kOdometryIn)),
                  participant->create_reader<msg::ros2::Path>(topics.mission,
                                                              ros2_watch_qos(Ros2Topic::kMission)),
                  participant->create_reader<msg::ros2::Twist>(topics.cmd_vel,
                                                               ros2_watch_qos(Ros2Topic::kCommand)),
                  participant->create_reader<msg::ros2::Path>(
                      topics.predicted_path, ros2_watch_qos(Ros2Topic::kPredictedPath))};
    v.odom.set_on_data([&] { wakeup.notify(); });
    v.cmd_vel.set_on_data([&] { wakeup.notify(); });
    vehicles.push_back(std::move(v));
  }
  auto diagnostics = participant->create_reader<msg::ros2::DiagnosticArray>(
      ros2::kDiagnosticsTopic, ros2_watch_qos(Ros2Topic::kDiagnostics));
  announce(o, port, "serving");
  wait_until_stopped(o, [&] {
    wakeup.wait(100ms);
    for (const auto& array : diagnostics.take()) feed.on_diagnostics(array);
    for (Ros2Vehicle& v : vehicles) {
      for (const auto& path : v.mission.take()) feed.on_path(v.ns, path);
      for (const auto& path : v.predicted_path.take()) feed.on_predicted_path(v.ns, path);
      // cmd_vels first: each answers odometry that came before it.
      const auto cmd_vels = v.cmd_vel.take();
      for (const auto& twist : cmd_vels) feed.on_cmd_vel(v.ns, twist);
      for (const auto& odometry : v.odom.take()) feed.on_odometry(v.ns, odometry);
    }
  });
  server.stop();
  return 0;
}

int run_live(const ViewOptions& o) {
  if (o.process.ros2) return run_live_ros2(o);
  yield_to_guidance();
  view::Fleet fleet;
  view::ViewServer server(&fleet, nullptr, o.web);
  const int port = server.start(o.bind, o.port);  // a taken port fails before DDS starts
  auto participant = process::make_participant(o.process, "mpcg-view");
  using dds::MessageType;
  auto navs = participant->create_reader<msg::NavState>(watch_qos(MessageType::kNavState));
  auto refs =
      participant->create_reader<msg::YawRateReference>(watch_qos(MessageType::kYawRateReference));
  auto estimates = process::optional_entity(dds::kTopicCurrentEstimate, [&] {
    return participant->create_reader<msg::CurrentEstimate>(
        watch_qos(MessageType::kCurrentEstimate));
  });
  auto missions = participant->create_reader<msg::Mission>();
  auto configs = participant->create_reader<msg::GuidanceConfig>();
  auto statuses = participant->create_reader<msg::Status>();
  process::Wakeup wakeup;
  navs.set_on_data([&] { wakeup.notify(); });
  refs.set_on_data([&] { wakeup.notify(); });
  announce(o, port, "serving");
  wait_until_stopped(o, [&] {
    wakeup.wait(100ms);
    for (const auto& m : missions.take()) fleet.on_mission(m);
    for (const auto& c : configs.take()) fleet.on_config(c);
    for (const auto& s : statuses.take()) fleet.on_status(s);
    if (estimates) {
      for (const auto& e : estimates.take()) fleet.on_estimate(e);
    }
    // Poses before the references that answer them.
    for (const auto& n : navs.take()) fleet.on_nav(n);
    for (const auto& r : refs.take()) fleet.on_reference(r);
  });
  server.stop();
  return 0;
}

// Before anything starts: each flag where it means something.
void check_view_options(const CLI::App& command, ViewOptions& o) {
  if (!o.process.ros2) {
    for (const char* flag : {"--namespace", "--frame-id", "--preset", "--config"}) {
      if (command.count(flag) > 0) throw InputError(flag, "needs --ros2");
    }
    return;
  }
  if (!o.replay.empty()) throw InputError("--replay", "plays logs: not with --ros2");
  if (o.namespaces.empty()) {
    throw InputError("--namespace", "--ros2 needs at least one --namespace NS (e.g. asv1)");
  }
  for (std::string& ns : o.namespaces) ns = ros2::normalize_namespace(ns, "--namespace");
  if (o.frame_id.empty()) throw InputError("--frame-id", "must not be empty");
  process::ros2_environment();  // a bad ROS_DOMAIN_ID or ROS_LOCALHOST_ONLY
  o.ros2 = ros2_settings(o);    // a bad --config or --preset: refused here
}

}  // namespace

CommandRunner add_view_command(CLI::App& app) {
  CLI::App* command =
      app.add_subcommand("view", "A live web view of the fleet, or of recorded runs (--replay)");
  auto o = std::make_shared<ViewOptions>();
  process::add_process_flags(*command, o->process);
  command->add_option("--port", o->port, "HTTP port (0: any free one, printed)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  command
      ->add_option("--bind", o->bind, "address to serve on (another than loopback only when asked)")
      ->capture_default_str();
  command->add_option("--replay", o->replay, "play these log.csv files instead of DDS");
  command->add_option("--web", o->web, "the page's files")->capture_default_str();
  command->add_option("--duration", o->duration, "exit after this many s (default: never)");
  process::add_ros2_flag(*command, o->process);
  command->add_option("--namespace", o->namespaces,
                      "--ros2: a vehicle namespace to show (repeatable; the vehicle id)");
  command->add_option("--frame-id", o->frame_id, "--ros2: the map frame of odometry and Path")
      ->capture_default_str();
  command->add_option("--preset", o->preset, "--ros2: the scenario's preset (mission | paper)");
  command
      ->add_option("--config", o->config,
                   "--ros2: the scenario YAML the guidance was given (turn radius, "
                   "switch distance, r_max: what the topics do not carry)")
      ->check(CLI::ExistingFile);
  return [command, o]() {
    if (!command->parsed()) return -1;
    check_view_options(*command, *o);
    process::install_stop_handlers();
    return o->replay.empty() ? run_live(*o) : run_replay(*o);
  };
}

}  // namespace mpcg::cli
