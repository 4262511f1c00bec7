// mpcg launch: the whole loop on loopback, one process each (posix_spawn):
// mission client, guidance_server, low_level_controller, recorder and
// vehicle_sim, each on the vendor asked for, in real time or lock-step.
// Waits for the recorder to finish the mission (or, with --duration, to have
// recorded that much of the run), stops every child (also on error or
// Ctrl-C), and prints the indices per leg from summary.json.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "mpcg/process/child_process.hpp"
#include "mpcg/process/process_options.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct LaunchOptions {
  process::ProcessOptions process;
  std::string dds_mission, dds_guidance, dds_controller, dds_vehicle, dds_recorder;
  std::string vehicle = "asv-1";
  std::string config;
  std::string preset;  // passed to the mission and the recorder; "" keeps the config's
  std::string out = "runs/launch";
  double timeout = 900.0;  // s of wall time
  double duration = -1.0;  // s of the run to record; < 0: until the mission is complete
};

fs::path bin_dir() {
  return fs::read_symlink("/proc/self/exe").parent_path();
}

std::string write_default_scenario(const fs::path& out) {
  const scenarios::Scenario scenario = default_lawnmower_scenario();
  const fs::path file = out / "scenario.yaml";
  std::ofstream yaml(file);
  yaml << "# mpcg launch's default: mpcg simulate's defaults on the 4-leg lawnmower\n";
  yaml << "duration: " << scenario.duration << "\nwaypoints: [";
  for (std::size_t i = 0; i < scenario.waypoints.size(); ++i) {
    yaml << (i ? ", " : "") << "[" << scenario.waypoints[i].x << ", " << scenario.waypoints[i].y
         << "]";
  }
  yaml << "]\n";
  yaml << "turn-radius: " << scenario.turn_radius << "  # semicircles between the survey legs\n";
  return file.string();
}

class Launch {
 public:
  explicit Launch(const LaunchOptions& o) : o_(o) {}

  int run() {
    fs::create_directories(o_.out);
    for (const char* name :
         {"mission", "guidance_server", "low_level_controller", "vehicle_sim", "recorder"}) {
      fs::remove(fs::path(o_.out) / (std::string(name) + ".log"));
    }
    check_security();
    config_ = o_.config.empty() ? write_default_scenario(o_.out) : o_.config;
    const std::string mpcg = (bin_dir() / "mpcg").string();
    std::vector<std::string> mission{mpcg, "mission", "--config", config_, "--vehicle", o_.vehicle};
    with_preset(mission);
    start("mission", mission, o_.dds_mission);
    start("guidance_server", {(bin_dir() / "guidance_server").string()}, o_.dds_guidance);
    start("low_level_controller",
          {(bin_dir() / "low_level_controller").string(), "--config", config_}, o_.dds_controller);
    std::vector<std::string> record{
        mpcg,       "record", "--config", config_,     "--vehicle",
        o_.vehicle, "--out",  o_.out,     "--timeout", std::to_string(o_.timeout)};
    with_preset(record);
    if (o_.duration > 0) {
      record.insert(record.end(), {"--duration", std::to_string(o_.duration)});
    } else {
      record.insert(record.end(), {"--until-complete", "--duration", "1e9"});
    }
    start("recorder", record, o_.dds_recorder);
    start("vehicle_sim",
          {(bin_dir() / "vehicle_sim").string(), "--config", config_, "--vehicle", o_.vehicle,
           "--wait-readers", "3"},
          o_.dds_vehicle);
    const int status = wait_for_recorder();
    stop_all();
    if (status != 0) return status;
    return print_legs();
  }

 private:
  /// The guidance settings' preset, where one was asked for.
  void with_preset(std::vector<std::string>& argv) const {
    if (o_.preset.empty()) return;
    argv.push_back("--preset");
    argv.push_back(o_.preset);
  }

  void start(const std::string& name, std::vector<std::string> argv, const std::string& dds) {
    const std::string vendor = dds.empty() ? o_.process.dds : dds;
    argv.insert(argv.end(), {"--dds", vendor, "--domain", std::to_string(o_.process.domain),
                             "--log-level", o_.process.log_level});
    if (o_.process.lockstep) argv.push_back("--lockstep");
    // Each child finds its own identity in the directory (its process name).
    if (!o_.process.secure.empty()) {
      argv.insert(argv.end(), {"--secure", fs::absolute(o_.process.secure).string()});
    }
    std::printf("mpcg launch: %s on %s\n", name.c_str(), vendor.c_str());
    children_.emplace_back(name, argv, (fs::path(o_.out) / (name + ".log")).string());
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
      const std::string vendor = dds->empty() ? o_.process.dds : *dds;
      dds::SecurityFiles::from_directory(o_.process.secure, identity,
                                         dds::parse_vendor(vendor, "dds"), "secure");
    }
  }

  int wait_for_recorder() {
    const double start = process::monotonic_seconds();
    while (!process::stop_requested()) {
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
    std::printf("mpcg launch: %s, mission %s, %zu legs, max |r_ref| = %.3f deg/s\n",
                o_.process.lockstep ? "lock-step" : "real time",
                summary.value("mission_complete", false) ? "complete" : "NOT complete",
                summary["legs"].size(), summary.value("max_abs_r_ref_deg", 0.0));
    std::printf("%5s %9s %9s %9s %9s %9s %9s %9s\n", "line", "H_par", "H_perp", "A1", "A2", "H2",
                "t_s", "dr_mean");
    auto cell = [](const nlohmann::json& leg, const char* key) {
      return leg.contains(key) && leg[key].is_number() ? leg[key].get<double>() : std::nan("");
    };
    for (const nlohmann::json& leg : summary["legs"]) {
      std::printf("%5d %9.3f %9.3f %9.3f %9.3f %9.3f %9.2f %9.3f\n", leg.value("line", -1),
                  cell(leg, "H_par"), cell(leg, "H_perp"), cell(leg, "A1"), cell(leg, "A2"),
                  cell(leg, "H2"), cell(leg, "t_s"), cell(leg, "dr_mean"));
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

}  // namespace

CommandRunner add_launch_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "launch", "Run mission, guidance_server, low_level_controller, vehicle_sim and a recorder");
  auto o = std::make_shared<LaunchOptions>();
  process::add_process_flags(*command, o->process);
  command->add_option("--dds-mission", o->dds_mission, "vendor of the mission client");
  command->add_option("--dds-guidance", o->dds_guidance, "vendor of guidance_server");
  command->add_option("--dds-controller", o->dds_controller, "vendor of low_level_controller");
  command->add_option("--dds-vehicle", o->dds_vehicle, "vendor of vehicle_sim");
  command->add_option("--dds-recorder", o->dds_recorder, "vendor of the recorder");
  command->add_option("--vehicle", o->vehicle, "vehicle id")->capture_default_str();
  command
      ->add_option("--config", o->config,
                   "scenario YAML (default: simulate's defaults on the 4-leg lawnmower)")
      ->check(CLI::ExistingFile);
  command->add_option("--preset", o->preset,
                      "guidance settings to start from: mission (default) | paper (the paper's "
                      "OCP); overrides the config's preset");
  command->add_option("--out", o->out, "run directory: log.csv, summary.json, *.log")
      ->capture_default_str();
  command->add_option("--timeout", o->timeout, "s of wall time before giving up")
      ->capture_default_str();
  command->add_option("--duration", o->duration,
                      "record this many s of the run (simulated in lock-step), then stop, "
                      "complete or not (default: until the mission is complete)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    if (!o->preset.empty()) scenarios::parse_preset(o->preset, "preset");  // before any process
    process::install_stop_handlers();
    Launch launch(*o);
    return launch.run();
  };
}

}  // namespace mpcg::cli
