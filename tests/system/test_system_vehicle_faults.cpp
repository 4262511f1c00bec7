// The vehicle side failing, sensor noise, the solver limits of GuidanceConfig
// over DDS, and `mpcg monitor`. Fixed domains 172..176: outside tests/dds
// (100..171) and the hashed bases of the other system tests (10..89).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <regex>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

// Two legs and a cross segment; the full sin(beta) model, as GuidanceRestart
// (a blackout can leave the vehicle far off its line).
constexpr const char* kMission =
    "duration: 400\nbeta0: 0\nmodel: sin\nwaypoints: [[0, 0], [20, 0], [20, 5], [0, 5]]\n";
constexpr double kTs = 0.125;
constexpr double kPi = 3.14159265358979323846;

// Every process of a run, each ended when this goes away (also on failure).
class Processes {
 public:
  Processes(fs::path dir, int domain) : dir_(std::move(dir)), domain_(domain) {}

  void start(const std::string& name, std::vector<std::string> argv) {
    children_.emplace_back(name, with_dds(std::move(argv), domain_),
                           (dir_ / (name + ".log")).string());
  }
  ChildProcess& operator[](const std::string& name) {
    for (ChildProcess& child : children_) {
      if (child.name() == name) return child;
    }
    throw std::runtime_error("no child " + name);
  }
  std::string log(const std::string& name) const { return file_text(dir_ / (name + ".log")); }
  /// Ends every child, the last started first (before its files are removed).
  void stop_all() {
    for (auto it = children_.rbegin(); it != children_.rend(); ++it) it->stop();
  }

 private:
  fs::path dir_;
  int domain_;
  std::vector<ChildProcess> children_;
};

// What the test sees of a lock-step run: references and Status.
class Observer {
 public:
  explicit Observer(int domain) {
    dds::ParticipantOptions lockstep;
    lockstep.timing.deadline_periods = 0.0;  // lock-step writers offer no deadline
    participant_ = dds::make_participant(dds::Vendor::kCyclone, domain, lockstep);
    refs_ = participant_->create_reader<msg::YawRateReference>();
    statuses_ = participant_->create_reader<msg::Status>();
  }

  void pump() {
    refs_.wait_for_data(50ms);
    for (const auto& r : refs_.take()) {
      worst_ref = std::max(worst_ref, std::abs(r.r_ref));
      max_line = std::max(max_line, r.active_line);
      stale_refs += r.solver_status == msg::SolverStatus::kStaleNav ? 1 : 0;
      solved_refs += r.solver_status == msg::SolverStatus::kOk ? 1 : 0;
    }
    for (const auto& s : statuses_.take()) statuses_seen_[s.process + "/" + s.vehicle_id] = s;
  }

  /// Pumps until `done` or `timeout`; whether `done` came true.
  bool wait(const std::function<bool()>& done, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      pump();
      if (done()) return true;
    }
    return false;
  }

  /// Pumps until `child` exits (bounded); its status.
  std::optional<int> wait_exit(ChildProcess& child, std::chrono::seconds timeout) {
    std::optional<int> status;
    wait([&] { return (status = child.wait_for(0ms)).has_value(); }, timeout);
    return status;
  }

  std::optional<msg::Status> status(const std::string& process, const std::string& vehicle) const {
    const auto found = statuses_seen_.find(process + "/" + vehicle);
    if (found == statuses_seen_.end()) return std::nullopt;
    return found->second;
  }

  double worst_ref = 0.0;
  int max_line = -1;
  int stale_refs = 0;
  int solved_refs = 0;

 private:
  std::shared_ptr<dds::Participant> participant_;
  dds::Reader<msg::YawRateReference> refs_;
  dds::Reader<msg::Status> statuses_;
  std::map<std::string, msg::Status> statuses_seen_;
};

// mission, guidance_server, low_level_controller and the recorder of a
// lock-step run; the vehicle is the caller's.
void start_lockstep_system(Processes& p, const std::string& config, const fs::path& out,
                           const std::vector<std::string>& guidance_flags) {
  p.start("mission", {bin("mpcg"), "mission", "--config", config});
  std::vector<std::string> guidance = {bin("guidance_server"), "--lockstep"};
  guidance.insert(guidance.end(), guidance_flags.begin(), guidance_flags.end());
  p.start("guidance", guidance);
  p.start("controller", {bin("low_level_controller"), "--lockstep", "--config", config,
                         "--reference-timeout", "0.05"});
  p.start("recorder", {bin("mpcg"), "record", "--lockstep", "--config", config, "--out",
                       out.string(), "--until-complete", "--duration", "400", "--timeout", "200"});
}

TEST(VehicleRestart, GuidanceMarksNavStaleAndTheMissionResumes) {
  const int domain = 172;
  const fs::path dir = scratch("vehicle-restart");
  const std::string config = (dir / "scenario.yaml").string();
  write_file(config, kMission);
  Observer observer(domain);
  Processes p(dir, domain);
  start_lockstep_system(p, config, dir, {"--stale-after", "1.0"});
  const std::vector<std::string> vehicle = {
      bin("vehicle_sim"), "--lockstep", "--config",     config,
      "--wait-readers",   "3",          "--state-file", (dir / "vehicle.state").string()};
  p.start("vehicle", vehicle);

  ASSERT_TRUE(observer.wait([&] { return observer.max_line >= 1; }, 120s)) << p.log("guidance");
  p["vehicle"].kill_now();
  // guidance_server notices: safe stale-nav references, and its Status for
  // the vehicle counts the miss and says degraded.
  ASSERT_TRUE(observer.wait(
      [&] {
        const auto s = observer.status("guidance_server", "asv-1");
        return observer.stale_refs >= 3 && s && s->deadline_misses >= 1 &&
               s->state == msg::ProcessState::kDegraded;
      },
      30s))
      << p.log("guidance");
  const int solved_before = observer.solved_refs;
  p.start("vehicle2", vehicle);
  ASSERT_TRUE(observer.wait(
      [&] {
        const auto s = observer.status("guidance_server", "asv-1");
        return observer.solved_refs > solved_before + 10 && s &&
               s->state == msg::ProcessState::kRunning;
      },
      60s))
      << p.log("guidance");
  const std::optional<int> recorded = observer.wait_exit(p["recorder"], 200s);
  ASSERT_TRUE(recorded.has_value()) << "the recorder did not finish";
  ASSERT_EQ(*recorded, 0) << p.log("recorder");
  EXPECT_LE(observer.worst_ref, kRmax * (1 + 1e-12));
  EXPECT_NE(p.log("vehicle2").find("resumed at seq"), std::string::npos) << p.log("vehicle2");

  // The restarted vehicle went on from where it was: every seq once, in
  // order, and the active line never went back.
  const std::vector<Row> log = read_log(dir / "log.csv");
  ASSERT_GT(log.size(), 100u);
  int line = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    ASSERT_NEAR(number(log[i], "t"), static_cast<double>(i) * kTs, 1e-9) << "row " << i;
    EXPECT_LE(std::abs(number(log[i], "r_ref")), kRmax * (1 + 1e-12));
    EXPECT_GE(std::stoi(log[i].at("line")), line) << "row " << i;
    line = std::stoi(log[i].at("line"));
  }
  EXPECT_TRUE(read_json(dir / "summary.json")["mission_complete"].get<bool>());
  p.stop_all();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

std::uint64_t safe_samples(const msg::Status& status) {
  unsigned long long n = 0;
  return std::sscanf(status.text.c_str(), "ActuatorCommand stale: %llu", &n) == 1 ? n : 0;
}

TEST(ControllerRestart, TheVehicleGoesStraightOnAndTheMissionCompletes) {
  const int domain = 173;
  const fs::path dir = scratch("controller-restart");
  const std::string config = (dir / "scenario.yaml").string();
  write_file(config, kMission);
  Observer observer(domain);
  Processes p(dir, domain);
  start_lockstep_system(p, config, dir, {});
  p.start("vehicle", {bin("vehicle_sim"), "--lockstep", "--config", config, "--wait-readers", "3",
                      "--command-timeout", "0.2"});

  ASSERT_TRUE(observer.wait([&] { return observer.max_line >= 1; }, 120s)) << p.log("guidance");
  p["controller"].kill_now();
  // vehicle_sim holds the safe command sample after sample, and says so.
  ASSERT_TRUE(observer.wait(
      [&] {
        const auto s = observer.status("vehicle_sim", "asv-1");
        return s && s->deadline_misses >= 1 && s->state == msg::ProcessState::kDegraded &&
               safe_samples(*s) >= 5;
      },
      30s))
      << p.log("vehicle");
  p.start("controller2", {bin("low_level_controller"), "--lockstep", "--config", config,
                          "--reference-timeout", "0.05"});
  const std::optional<int> recorded = observer.wait_exit(p["recorder"], 200s);
  ASSERT_TRUE(recorded.has_value()) << "the recorder did not finish";
  ASSERT_EQ(*recorded, 0) << p.log("recorder");
  EXPECT_LE(observer.worst_ref, kRmax * (1 + 1e-12));
  EXPECT_EQ(p["vehicle"].stop(), 0);

  // A kinematic vehicle's yaw rate is the command it integrated: 0 after a
  // safe step however much the reference asked for, the surge held. Until
  // the crashed controller's reader is gone (its lease), the server paces
  // each answer to it too (up to 0.4 s, process::ReaderPacing), so some of those
  // references reach the recorder after vehicle_sim has moved on: their
  // rows are marked no_guidance (r_ref unknown) and count as safe steps if
  // the yaw rate after them is 0. The controller died on line 1, so rows
  // before it (line 0, the start's rows without guidance) are not counted,
  // and the count is vehicle_sim's own at most.
  const std::vector<Row> log = read_log(dir / "log.csv");
  ASSERT_GT(log.size(), 100u);
  std::size_t safe_steps = 0;
  for (std::size_t i = 0; i + 1 < log.size(); ++i) {
    EXPECT_LE(std::abs(number(log[i], "r_ref")), kRmax * (1 + 1e-12));
    const auto note = log[i].find("note");  // read_log leaves out an empty last cell
    const bool unguided =
        note != log[i].end() && note->second.find("no_guidance") != std::string::npos;
    const bool turn_asked_or_unknown = std::abs(number(log[i], "r_ref")) > 1e-6 || unguided;
    if (std::stoi(log[i].at("line")) >= 1 && number(log[i + 1], "r") == 0.0 &&
        turn_asked_or_unknown) {
      ++safe_steps;
      EXPECT_EQ(number(log[i + 1], "u"), number(log[i], "u")) << "row " << i;
    }
  }
  std::smatch held;
  const std::string vehicle_log = p.log("vehicle");
  ASSERT_TRUE(std::regex_search(vehicle_log, held,
                                std::regex(R"(stopped at .*, (\d+) samples on the safe command)")))
      << vehicle_log;
  std::printf("[ measured ] %zu safe steps in the log, vehicle_sim held %s samples\n", safe_steps,
              held[1].str().c_str());
  EXPECT_GE(safe_steps, 5u);
  EXPECT_LE(safe_steps, std::stoul(held[1].str())) << vehicle_log;
  EXPECT_TRUE(read_json(dir / "summary.json")["mission_complete"].get<bool>());
  p.stop_all();
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

int launch(const fs::path& out, int domain, const std::string& config) {
  return test::launch_lockstep(out, domain, {"--dds", "cyclone", "--config", config},
                               out.string() + ".out");
}

// Over the first `rows` rows (default: all both have).
double max_difference(const std::vector<Row>& a, const std::string& key_a,
                      const std::vector<Row>& b, const std::string& key_b,
                      std::size_t rows = std::numeric_limits<std::size_t>::max()) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min({a.size(), b.size(), rows}); ++i) {
    worst = std::max(worst, std::abs(number(a[i], key_a) - number(b[i], key_b)));
  }
  return worst;
}

TEST(SensorNoise, ALockstepRunCompletesRepeatsWithItsSeedAndMatchesSimulate) {
  const int domain = 174;
  const fs::path dir = scratch("noise");
  const std::string config = (dir / "noisy.yaml").string();
  write_file(config, std::string(kMission) +
                         "navigation: gps\nseed: 7\nposition-noise: 0.02\nheading-noise-deg: 1\n"
                         "yaw-rate-noise-deg: 0.5\nsurge-noise: 0.01\n");
  for (const char* run_name : {"a", "b"}) {
    ASSERT_EQ(launch(dir / run_name, domain, config), 0)
        << file_text(dir / (std::string(run_name) + ".out"));
    const nlohmann::json summary = read_json(dir / run_name / "summary.json");
    EXPECT_TRUE(summary["mission_complete"].get<bool>()) << run_name;
    EXPECT_LE(summary["max_abs_r_ref_deg"].get<double>(), 20.0 + 1e-9) << run_name;
  }
  ASSERT_EQ(run("simulate",
                {bin("mpcg"), "simulate", "--config", config, "--out", (dir / "sim").string()},
                dir / "simulate.out"),
            0);
  ASSERT_EQ(run("simulate-seed-8",
                {bin("mpcg"), "simulate", "--config", config, "--seed", "8", "--out",
                 (dir / "sim8").string()},
                dir / "simulate8.out"),
            0);
  const std::vector<Row> a = read_log(dir / "a" / "log.csv");
  const std::vector<Row> b = read_log(dir / "b" / "log.csv");
  const std::vector<Row> sim = read_log(dir / "sim" / "log.csv");
  const std::vector<Row> sim8 = read_log(dir / "sim8" / "log.csv");
  ASSERT_GT(a.size(), 100u);
  // The same seed: the same run, to the last digit.
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const char* key : {"x", "y", "psi", "u", "r", "r_ref", "line"}) {
      ASSERT_EQ(a[i].at(key), b[i].at(key)) << key << " row " << i;
    }
  }
  // The same noise as `mpcg simulate`: NavState carries what simulate's
  // guidance saw (x_nav, y_nav), so the references agree too.
  ASSERT_EQ(a.size(), sim.size());
  EXPECT_LE(max_difference(a, "x", sim, "x_nav"), 1e-6);
  EXPECT_LE(max_difference(a, "y", sim, "y_nav"), 1e-6);
  // (The last row is the one that completes the mission: the server answers
  // it with an idle reference, simulate logs what guidance computed.)
  EXPECT_LE(max_difference(a, "r_ref", sim, "r_ref", a.size() - 1), 1e-6);
  // ... and there is noise: the position and heading seen are not the truth,
  // and another seed steers differently.
  EXPECT_GT(max_difference(sim, "x_nav", sim, "x"), 0.02);
  EXPECT_GT(max_difference(a, "psi", sim, "psi"), 0.005);
  EXPECT_GT(max_difference(sim, "r_ref", sim8, "r_ref"), 1e-3);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(GuidanceConfigSolverLimits, BadToleranceRejectedMaxIterApplied) {
  const int domain = 175;
  const fs::path dir = scratch("solver-limits");
  GuidanceServerClient client(domain, dir);
  auto& [server, participant, missions, configs, navs, refs, statuses] = client;

  const msg::Mission mission = line_mission("cfg", {{0, 0}, {500, 0}});
  missions.write(mission);
  msg::GuidanceConfig config;
  config.vehicle_id = "cfg";
  config.config_id = 1;
  config.tol = -1e-6;
  configs.write(config);

  // The vehicle drives 3 m left of the line, heading across it and back.
  msg::NavState nav;
  nav.vehicle_id = "cfg";
  nav.u = 0.5;
  nav.y = 3.0;
  std::vector<msg::YawRateReference> got;
  std::optional<msg::Status> status;
  auto sample = [&] {
    nav.stamp = msg::Time::from_seconds(static_cast<double>(nav.seq) * kTs);
    nav.x = 0.05 * static_cast<double>(nav.seq);
    nav.psi = 0.4 * std::sin(0.3 * static_cast<double>(nav.seq));
    navs.write(nav);
    ++nav.seq;
    std::this_thread::sleep_for(50ms);
    for (const auto& r : refs.take()) {
      if (r.vehicle_id == "cfg" && r.solver_status != msg::SolverStatus::kStaleNav)
        got.push_back(r);
    }
    for (const auto& s : statuses.take()) {
      if (s.process == "guidance_server" && s.vehicle_id.empty()) status = s;
    }
  };
  const auto until = [&](const std::function<bool()>& done) {
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (!done() && std::chrono::steady_clock::now() < deadline) sample();
    return done();
  };
  ASSERT_TRUE(until([&] { return status && status->rejected_messages >= 1 && got.size() >= 10; }))
      << file_text(dir / "guidance.log");
  EXPECT_NE(file_text(dir / "guidance.log").find("GuidanceConfig.tol"), std::string::npos);
  int most_iterations = 0;
  for (const auto& r : got) most_iterations = std::max(most_iterations, r.iterations);
  EXPECT_GT(most_iterations, 1);  // the defaults: the cold first solve iterates

  config.config_id = 2;
  config.tol = 1e-6;
  config.max_iter = 1;
  configs.write(config);
  ASSERT_TRUE(until([&] {
    return file_text(dir / "guidance.log").find("configuration 2") != std::string::npos;
  })) << file_text(dir / "guidance.log");
  for (int i = 0; i < 10; ++i) sample();  // references solved before it was applied drain
  got.clear();
  ASSERT_TRUE(until([&] { return got.size() >= 20; }));
  for (const auto& r : got) {
    EXPECT_LE(r.iterations, 1) << "seq " << r.seq;
    EXPECT_LE(std::abs(r.r_ref), config.r_max * (1 + 1e-12));
  }
  ASSERT_TRUE(server.running()) << file_text(dir / "guidance.log");
  EXPECT_EQ(server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// One `mpcg monitor` line, text mode: "  t s  id  line L  d D m  beta B deg
// r_ref R deg/s  solve S ms  STATUS  deadline misses N|n/a  ...".
struct TextLine {
  double t, d, beta_deg, r_ref_deg, solve_ms;
  char vehicle[64], status[32], misses[32];
  int line;
};

std::optional<TextLine> parse_text_line(const std::string& text) {
  TextLine l{};
  const int n = std::sscanf(text.c_str(),
                            " %lf s %63s line %d d %lf m beta %lf deg r_ref %lf deg/s solve %lf "
                            "ms %31s deadline misses %31s",
                            &l.t, l.vehicle, &l.line, &l.d, &l.beta_deg, &l.r_ref_deg, &l.solve_ms,
                            l.status, l.misses);
  if (n != 9) return std::nullopt;
  return l;
}

TEST(Monitor, PrintsEachVehicleOfALockstepRun) {
  const int domain = 176;
  const fs::path dir = scratch("monitor");
  const std::string config = (dir / "scenario.yaml").string();
  write_file(config, kMission);
  ChildProcess json(
      "monitor-json",
      with_dds({bin("mpcg"), "monitor", "--lockstep", "--json", "--duration", "300"}, domain),
      (dir / "monitor-json.log").string());
  ChildProcess text("monitor-text",
                    with_dds({bin("mpcg"), "monitor", "--lockstep", "--duration", "300"}, domain),
                    (dir / "monitor-text.log").string());
  ASSERT_EQ(launch(dir / "run", domain, config), 0) << file_text(dir / "run.out");
  std::this_thread::sleep_for(2500ms);  // two more lines after the end
  EXPECT_EQ(json.stop(), 0);
  EXPECT_EQ(text.stop(), 0);

  std::size_t lines = 0, solving = 0, complete = 0;
  nlohmann::json last;
  std::stringstream json_out(file_text(dir / "monitor-json.log"));
  for (std::string line; std::getline(json_out, line);) {
    if (line.rfind('[', 0) == 0) continue;  // its log (stderr), not its output
    SCOPED_TRACE(line);
    const nlohmann::json l = nlohmann::json::parse(line);  // every line is JSON
    // DDS events, and a vehicle seen before its first reference (n/a).
    if (!l.contains("vehicle") || l.at("r_ref").is_null()) continue;
    ++lines;
    EXPECT_EQ(l.at("vehicle"), "asv-1");
    EXPECT_LE(std::abs(l.at("r_ref").get<double>()), kRmax * (1 + 1e-12));
    EXPECT_TRUE(std::isfinite(l.at("d").get<double>()));
    EXPECT_LE(std::abs(l.at("beta").get<double>()), 2 * kPi);
    EXPECT_GE(l.at("line").get<int>(), 0);
    EXPECT_LE(l.at("line").get<int>(), 2);
    EXPECT_GE(l.at("solve_time").get<double>(), 0.0);
    if (!l.at("deadline_misses").is_null()) {
      EXPECT_GE(l.at("deadline_misses").get<int>(), 0);
    }
    if (l.at("status") == "ok") {
      ++solving;
      EXPECT_GT(l.at("solve_time").get<double>(), 0.0);
      EXPECT_GE(l.at("iterations").get<int>(), 0);
    }
    complete += l.at("complete").get<bool>() ? 1 : 0;
    last = l;
  }
  // After the end the last reference is not shown as fresh: its age grows
  // past the 1 s bound and the vehicle is stale.
  EXPECT_EQ(last.value("state", ""), "stale") << last.dump();
  EXPECT_GT(last.value("age_reference", 0.0), 1.0) << last.dump();
  EXPECT_GE(lines, 2u);
  EXPECT_GE(solving, 1u) << "no line while the vehicle was under way";
  EXPECT_GE(complete, 1u) << "no line after the mission was complete";

  std::size_t text_lines = 0;
  std::stringstream text_out(file_text(dir / "monitor-text.log"));
  for (std::string line; std::getline(text_out, line);) {
    if (line.rfind('[', 0) == 0) continue;
    if (line.find("(no reference yet)") != std::string::npos) continue;
    // An event of the monitor's readers: the lock-step server's writers go
    // when its run ends, which the 0.2 s reference lease shows at once.
    if (line.find("liveliness lost on ") != std::string::npos ||
        line.find("incompatible QoS on ") != std::string::npos) {
      continue;
    }
    SCOPED_TRACE(line);
    const std::optional<TextLine> l = parse_text_line(line);
    ASSERT_TRUE(l.has_value());
    ++text_lines;
    EXPECT_STREQ(l->vehicle, "asv-1");
    EXPECT_LE(std::abs(l->r_ref_deg), 20.0 + 1e-9);
    EXPECT_GE(l->solve_ms, 0.0);
  }
  EXPECT_GE(text_lines, 2u);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
