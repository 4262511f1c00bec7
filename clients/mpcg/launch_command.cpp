// mpcg launch: the whole loop on loopback, one process each (posix_spawn):
// mission client, guidance_server, low_level_controller, recorder and
// vehicle_sim, each on the vendor asked for, in real time or lock-step.
// Waits for the recorder to finish the mission (or, with --duration, to have
// recorded that much of the run), stops every child (also on error or
// Ctrl-C), and prints the indices per leg from summary.json.
//
// --ros2: the loop in the ROS 2 profile (docs/ros2.md): mission --ros2,
// guidance_server --ros2 (the mission's settings as its parameters: the same
// scenario file), vehicle_sim --ros2 (which runs the low-level controller
// itself) and record --ros2; no low_level_controller process.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "mpcg/common/input_error.hpp"
#include "mpcg/process/child_process.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "plot_command.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct LaunchOptions {
  process::ProcessOptions process;
  std::string dds_mission, dds_guidance, dds_controller, dds_vehicle, dds_recorder;
  std::string vehicle = "asv-1";
  bool plot = false;  // --plot: the run's figures beside its log
  std::string config;
  std::string preset;  // passed to the mission and the recorder; "" keeps the config's
  std::string out = "runs/launch";
  double timeout = 900.0;  // s of wall time
  double duration = -1.0;  // s of the run to record; < 0: until the mission is complete
  std::string ros2_namespace = "asv1";  // --ros2: the vehicle's namespace and id
};

fs::path bin_dir() {
  return fs::read_symlink("/proc/self/exe").parent_path();
}

std::string write_default_scenario(const fs::path& out) {
  const scenarios::Scenario scenario = default_lawnmower_scenario();
  const fs::path file = out / "scenario.yaml";
  std::ofstream yaml(file);
  yaml << "# mpcg launch's default: mpcg simulate's defaults on the lawnmower (4 survey legs, 3 "
          "turns)\n";
  yaml << "duration: " << scenario.duration << "\nwaypoints: [";
  for (std::size_t i = 0; i < scenario.waypoints.size(); ++i) {
    yaml << (i ? ", " : "") << "[" << scenario.waypoints[i].x << ", " << scenario.waypoints[i].y
         << "]";
  }
  yaml << "]\n";
  yaml << "turn-radius: " << scenario.turn_radius << "  # semicircles between the survey legs\n";
  return file.string();
}

constexpr double kProgressEvery = 5.0;  // s of wall time between progress lines

// The recorder's log.csv as it grows (it is written row by row), for the
// launch's progress lines: rows, the active line, legs done, solver health.
class LogProgress {
 public:
  explicit LogProgress(fs::path file) : file_(std::move(file)) {}

  void poll() {
    std::ifstream in(file_);
    if (!in) return;
    in.seekg(static_cast<std::streamoff>(offset_));
    std::string text;
    // A last line without its newline is still being written: read it later.
    while (std::getline(in, text) && !in.eof()) {
      offset_ += text.size() + 1;
      const std::vector<std::string> cells = split(text);
      if (columns_.empty()) {
        for (std::size_t i = 0; i < cells.size(); ++i) columns_[cells[i]] = i;
        continue;
      }
      take(cells);
    }
  }

  std::string line() const {
    char text[200];
    if (rows_ == 0) return "no rows yet";
    std::snprintf(text, sizeof text,
                  "t = %.1f s, %zu rows, line %s (%zu legs done), %zu solver failures", t_, rows_,
                  line_.c_str(), legs_done_, failures_);
    return text;
  }

 private:
  static std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream stream(text);
    while (std::getline(stream, cell, ',')) cells.push_back(cell);
    return cells;
  }

  std::string cell(const std::vector<std::string>& cells, const char* column) const {
    const auto found = columns_.find(column);
    return found != columns_.end() && found->second < cells.size() ? cells[found->second] : "";
  }

  void take(const std::vector<std::string>& cells) {
    ++rows_;
    t_ = std::atof(cell(cells, "t").c_str());
    const std::string line = cell(cells, "line");
    if (!line_.empty() && line != line_) ++legs_done_;
    line_ = line;
    if (cell(cells, "solver_status") == "failed") ++failures_;
  }

  fs::path file_;
  std::size_t offset_ = 0;
  std::map<std::string, std::size_t> columns_;
  std::size_t rows_ = 0;
  double t_ = 0.0;
  std::string line_;
  std::size_t legs_done_ = 0;
  std::size_t failures_ = 0;
};

class Launch {
 public:
  explicit Launch(const LaunchOptions& o) : o_(o) {}

  int run() {
    check_everything();
    // A run directory of its own: one holding a previous run's results is
    // refused (exit 2 naming --out), so they never sit beside this run's logs.
    simulation::prepare_run_directory(o_.out, "out");
    for (const char* name :
         {"mission", "guidance_server", "low_level_controller", "vehicle_sim", "recorder"}) {
      fs::remove(fs::path(o_.out) / (std::string(name) + ".log"));
    }
    config_ = o_.config.empty() ? write_default_scenario(o_.out) : o_.config;
    if (o_.process.ros2) {
      start_ros2();
    } else {
      start_native();
    }
    const int status = wait_for_recorder();
    stop_all();
    if (status != 0) return status;
    return print_legs();
  }

 private:
  void start_native() {
    const std::string mpcg = (bin_dir() / "mpcg").string();
    std::vector<std::string> mission{mpcg, "mission", "--config", config_, "--vehicle", o_.vehicle};
    with_preset(mission);
    start("mission", mission, o_.dds_mission);
    // Under --vehicle-partitions the controller serves the one vehicle, in
    // its partition; the server, a fleet one, opens a partition per vehicle.
    std::vector<std::string> controller{(bin_dir() / "low_level_controller").string(), "--config",
                                        config_};
    if (o_.process.vehicle_partitions)
      controller.insert(controller.end(), {"--vehicle", o_.vehicle});
    // Lock-step: the server answers only while the controller and the
    // recorder read its references, so a pair that matches late pauses the
    // run instead of leaving the record without them.
    std::vector<std::string> server{(bin_dir() / "guidance_server").string()};
    if (o_.process.lockstep) {
      server.insert(server.end(), {"--wait-readers", "2", "--wait-vehicle", o_.vehicle});
    }
    start("guidance_server", server, o_.dds_guidance);
    start("low_level_controller", controller, o_.dds_controller);
    start("recorder", record_argv({"--vehicle", o_.vehicle}), o_.dds_recorder);
    start("vehicle_sim",
          {(bin_dir() / "vehicle_sim").string(), "--config", config_, "--vehicle", o_.vehicle,
           "--wait-readers", "3"},
          o_.dds_vehicle);
  }

  // The same scenario file gives guidance_server what natively comes with
  // the Mission and the GuidanceConfig (a Path carries only the waypoints).
  void start_ros2() {
    const std::vector<std::string> ns{"--namespace", o_.ros2_namespace};
    std::vector<std::string> mission{(bin_dir() / "mpcg").string(), "mission", "--config", config_};
    mission.insert(mission.end(), ns.begin(), ns.end());
    with_preset(mission);
    start("mission", mission, o_.dds_mission);
    std::vector<std::string> server{(bin_dir() / "guidance_server").string(), "--config", config_};
    server.insert(server.end(), ns.begin(), ns.end());
    if (o_.config.empty()) {
      // The default lawnmower's surge and semicircles, as natively.
      const scenarios::Scenario lawnmower = default_lawnmower_scenario();
      server.insert(server.end(), {"--U", number(lawnmower.U), "--turn-radius",
                                   number(default_lawnmower_turn_radius())});
    }
    with_preset(server);
    start("guidance_server", server, o_.dds_guidance);
    start("recorder", record_argv(ns), o_.dds_recorder);
    std::vector<std::string> vehicle{(bin_dir() / "vehicle_sim").string(), "--config", config_,
                                     "--wait-readers", "2"};  // guidance_server and the recorder
    vehicle.insert(vehicle.end(), ns.begin(), ns.end());
    start("vehicle_sim", vehicle, o_.dds_vehicle);
  }

  static std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
  }

  std::vector<std::string> record_argv(const std::vector<std::string>& who) const {
    std::vector<std::string> record{
        (bin_dir() / "mpcg").string(), "record", "--config", config_, "--out", o_.out, "--timeout",
        std::to_string(o_.timeout)};
    record.insert(record.end(), who.begin(), who.end());
    with_preset(record);
    if (o_.duration > 0) {
      record.insert(record.end(), {"--duration", std::to_string(o_.duration)});
    } else {
      record.insert(record.end(), {"--until-complete", "--duration", "1e9"});
    }
    return record;
  }

  /// The guidance settings' preset, where one was asked for.
  void with_preset(std::vector<std::string>& argv) const {
    if (o_.preset.empty()) return;
    argv.push_back("--preset");
    argv.push_back(o_.preset);
  }

  void start(const std::string& name, std::vector<std::string> argv, const std::string& dds) {
    const std::string vendor = dds.empty() ? o_.process.dds : dds;
    argv.insert(argv.end(),
                {"--dds", vendor, "--domain", std::to_string(process::effective_domain(o_.process)),
                 "--log-level", o_.process.log_level});
    if (o_.process.lockstep) argv.push_back("--lockstep");
    if (o_.process.ros2) argv.push_back("--ros2");
    if (o_.process.vehicle_partitions) argv.push_back("--vehicle-partitions");
    // Between hosts: the children use the interface and peers checked here.
    if (!o_.process.interface.empty())
      argv.insert(argv.end(), {"--interface", o_.process.interface});
    if (!o_.process.peers.empty()) argv.insert(argv.end(), {"--peers", o_.process.peers});
    // Each child finds its own identity in the directory (its process name).
    if (!o_.process.secure.empty()) {
      argv.insert(argv.end(), {"--secure", fs::absolute(o_.process.secure).string()});
    }
    std::printf("mpcg launch: %s on %s\n", name.c_str(), vendor.c_str());
    children_.emplace_back(name, argv, (fs::path(o_.out) / (name + ".log")).string());
  }

  /// What each child would refuse at its start, refused here before any
  /// starts (InputError naming the flag, exit 2): the environment (the
  /// children get explicit --dds and --domain), every vendor, the security
  /// files, and the scenario as the mission client, the controller and the
  /// vehicle read it (its keys, waypoints, guidance law, preset).
  void check_everything() const {
    process::check_environment(o_.process);
    const std::pair<const char*, const std::string*> vendors[] = {
        {"dds-mission", &o_.dds_mission},
        {"dds-guidance", &o_.dds_guidance},
        {"dds-controller", &o_.dds_controller},
        {"dds-vehicle", &o_.dds_vehicle},
        {"dds-recorder", &o_.dds_recorder}};
    for (const auto& [flag, vendor] : vendors) {
      if (!vendor->empty()) dds::parse_vendor(*vendor, flag);
    }
    check_security();
    check_launch_mission(o_.config, o_.preset, o_.vehicle, o_.process.ros2);
  }

  /// A missing security file of any child is reported before anything starts
  /// (InputError "secure" naming the file).
  void check_security() const {
    if (o_.process.secure.empty()) return;
    const std::pair<const char*, const std::string*> children[] = {
        {"mission", &o_.dds_mission},
        {"guidance_server", &o_.dds_guidance},
        {"low_level_controller", &o_.dds_controller},
        {"record", &o_.dds_recorder},
        {"vehicle_sim", &o_.dds_vehicle}};
    for (const auto& [identity, dds] : children) {
      if (o_.process.ros2 && std::string(identity) == "low_level_controller") continue;
      const std::string vendor = dds->empty() ? o_.process.dds : *dds;
      dds::SecurityFiles::from_directory(o_.process.secure, identity,
                                         dds::parse_vendor(vendor, "dds"), "secure");
    }
  }

  int wait_for_recorder() {
    const double start = process::monotonic_seconds();
    double last_progress = start;
    LogProgress progress(fs::path(o_.out) / "log.csv");
    while (!process::stop_requested()) {
      if (process::monotonic_seconds() - last_progress >= kProgressEvery) {
        // On stderr, as mpcg tune's progress.
        last_progress = process::monotonic_seconds();
        progress.poll();
        std::fprintf(stderr, "mpcg launch: %.0f s: %s\n", last_progress - start,
                     progress.line().c_str());
      }
      for (process::ChildProcess& child : children_) {
        const std::optional<int> status = child.wait_for(0ms);
        if (!status) continue;
        if (child.name() == "recorder") return *status;
        if (child.name() != "vehicle_sim" || *status != 0) {
          std::fprintf(stderr, "mpcg launch: %s exited with %d (see %s/%s.log)\n",
                       child.name().c_str(), *status, o_.out.c_str(), child.name().c_str());
          return 1;
        }
      }
      if (process::monotonic_seconds() - start > o_.timeout + 30.0) {
        std::fprintf(stderr, "mpcg launch: timed out\n");
        return 1;
      }
      std::this_thread::sleep_for(20ms);
    }
    return 130;
  }

  // The vehicle first, so nothing downstream reports it as stale. A child
  // that does not exit cleanly is named (a sanitizer's report at exit, say).
  void stop_all() {
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) {
      const int status = it->stop();
      if (status != 0) {
        std::fprintf(stderr, "mpcg launch: %s ended with status %d (see %s/%s.log)\n",
                     it->name().c_str(), status, o_.out.c_str(), it->name().c_str());
      }
    }
  }

  int print_legs() const {
    std::ifstream file(fs::path(o_.out) / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(file);
    const std::size_t legs = summary["legs"].size();
    std::printf("mpcg launch: %s, mission %s, %zu %s, max |r_ref| = %.3f deg/s\n",
                o_.process.lockstep ? "lock-step" : "real time",
                summary.value("mission_complete", false) ? "complete" : "NOT complete", legs,
                legs == 1 ? "line" : "lines", summary.value("max_abs_r_ref_deg", 0.0));
    std::printf("%5s %9s %9s %9s %9s %9s %9s %9s\n", "line", "H_par", "H_perp", "A1", "A2", "H2",
                "t_s", "dr_mean");
    // An index a leg does not define is n/a, as mpcg evaluate prints it.
    auto cell = [](const nlohmann::json& leg, const char* key, const char* format) {
      if (!leg.contains(key) || !leg[key].is_number()) return std::string("n/a");
      char text[32];
      std::snprintf(text, sizeof text, format, leg[key].get<double>());
      return std::string(text);
    };
    for (const nlohmann::json& leg : summary["legs"]) {
      std::printf("%5d %9s %9s %9s %9s %9s %9s %9s\n", leg.value("line", -1),
                  cell(leg, "H_par", "%.3f").c_str(), cell(leg, "H_perp", "%.3f").c_str(),
                  cell(leg, "A1", "%.3f").c_str(), cell(leg, "A2", "%.3f").c_str(),
                  cell(leg, "H2", "%.3f").c_str(), cell(leg, "t_s", "%.2f").c_str(),
                  cell(leg, "dr_mean", "%.3f").c_str());
    }
    const nlohmann::json& solver = summary["solver"];
    std::printf(
        "solver: median %.3f ms, p99 %.3f ms, %d failures; wrote %s/log.csv, summary.json\n",
        solver.value("median_ms", 0.0), solver.value("p99_ms", 0.0), solver.value("failures", 0),
        o_.out.c_str());
    // A fixed-length run need not finish the mission.
    return summary.value("mission_complete", false) || o_.duration > 0 ? 0 : 1;
  }

  LaunchOptions o_;
  std::string config_;
  std::vector<process::ChildProcess> children_;
};

// Refused before any process starts (InputError naming the flag, exit 2).
void check_profile_flags(const CLI::App& command, LaunchOptions& o) {
  if (!o.process.ros2) {
    if (command.count("--namespace") > 0) throw InputError("namespace", "needs --ros2");
    return;
  }
  if (command.count("--vehicle") > 0) {
    throw InputError("vehicle", "with --ros2 the vehicle id is the --namespace");
  }
  if (command.count("--dds-controller") > 0) {
    throw InputError("dds-controller", "with --ros2 vehicle_sim runs the low-level controller");
  }
  o.ros2_namespace = ros2::normalize_namespace(o.ros2_namespace);
  // On loopback as natively, unless the environment says otherwise
  // (ROS_LOCALHOST_ONLY=0 for peers elsewhere, or MPCG_DDS_NETWORK).
  if (std::getenv("ROS_LOCALHOST_ONLY") == nullptr && std::getenv("MPCG_DDS_NETWORK") == nullptr) {
    setenv("ROS_LOCALHOST_ONLY", "1", 0);
  }
  process::ros2_environment();  // a bad ROS_DOMAIN_ID or ROS_LOCALHOST_ONLY, before any process
}

}  // namespace

CommandRunner add_launch_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "launch", "Run mission, guidance_server, low_level_controller, vehicle_sim and a recorder");
  auto o = std::make_shared<LaunchOptions>();
  process::add_process_flags(*command, o->process);
  process::add_ros2_flag(*command, o->process);
  command
      ->add_option("--namespace", o->ros2_namespace,
                   "--ros2: the vehicle's ROS 2 namespace (rt/NS/odom, ...), also its id")
      ->capture_default_str();
  command->add_option("--dds-mission", o->dds_mission, "vendor of the mission client");
  command->add_option("--dds-guidance", o->dds_guidance, "vendor of guidance_server");
  command->add_option("--dds-controller", o->dds_controller, "vendor of low_level_controller");
  command->add_option("--dds-vehicle", o->dds_vehicle, "vendor of vehicle_sim");
  command->add_option("--dds-recorder", o->dds_recorder, "vendor of the recorder");
  command->add_option("--vehicle", o->vehicle, "vehicle id")->capture_default_str();
  command
      ->add_option("--config", o->config,
                   "scenario YAML (default: simulate's defaults on the lawnmower of 4 survey legs "
                   "and 3 turns)")
      ->check(CLI::ExistingFile);
  command->add_option("--preset", o->preset,
                      "guidance settings to start from: mission (default) | paper (the paper's "
                      "OCP); overrides the config's preset");
  command->add_option("--out", o->out, "run directory: log.csv, summary.json, *.log")
      ->capture_default_str();
  add_plot_flag(*command, o->plot);
  command->add_option("--timeout", o->timeout, "s of wall time before giving up")
      ->capture_default_str();
  command->add_option("--duration", o->duration,
                      "record this many s of the run (simulated in lock-step), then stop, "
                      "complete or not (default: until the mission is complete)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    if (!o->preset.empty()) scenarios::parse_preset(o->preset, "preset");  // before any process
    require_positive("timeout", o->timeout);
    if (command->count("--duration") > 0) require_positive("duration", o->duration);
    check_profile_flags(*command, *o);
    process::install_stop_handlers();
    Launch launch(*o);
    const int status = launch.run();
    plot_if_asked(o->plot, std::filesystem::path(o->out) / "log.csv");
    return status;
  };
}

}  // namespace mpcg::cli
