// Turns on arcs and the current estimate over DDS (issue 13): a lock-step
// Mission with a turn radius flown through its semicircle as `mpcg simulate`
// flies it, the CurrentEstimate topic converging to the simulated current and
// recorded in log.csv and summary.json (and absent with estimation off), and
// bad turn radii and estimator settings refused on the wire, counted, the
// last valid mission kept. Domains 177..179 (see CMakeLists.txt).
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

#include "mpcg/process/process_options.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;

// Two legs 10 m apart joined by a semicircle of 5 m (two quarter circles),
// in 0.2 m/s of current at 45 degrees, starting on the first leg.
constexpr const char* kArcsScenario =
    "waypoints: [[0, 0], [20, 0], [20, 10], [0, 10]]\n"
    "turn-radius: 5\n"
    "path-model: true\n"
    "d0: 0\n"
    "beta0: 0\n"
    "current-x: 0.1\n"
    "current-y: 0.1\n"
    "duration: 200\n";

// The header of log.csv without estimation: today's, column for column.
constexpr const char* kPlainHeader =
    "t,x,y,psi,u,r,r_ref,s,d,beta,d_int,line,solve_ms,solver_status,iterations,"
    "reference_source,psi_ref,x_nav,y_nav,fix,fix_x,fix_y";

struct Flown {
  std::vector<Row> system, simulated;
  nlohmann::json summary;
  std::string header;
};

/// The scenario in lock-step through every process, and `mpcg simulate` of it.
Flown fly(const fs::path& dir, int domain, const std::string& scenario) {
  const fs::path config = dir / "scenario.yaml";
  write_file(config, scenario);
  Flown flown;
  const int launched = run(
      "launch",
      {bin("mpcg"), "launch", "--lockstep", "--dds", "cyclone", "--domain", std::to_string(domain),
       "--config", config.string(), "--out", dir.string(), "--timeout", "120"},
      dir / "launch.out");
  EXPECT_EQ(launched, 0) << file_text(dir / "launch.out");
  const int simulated =
      run("simulate",
          {bin("mpcg"), "simulate", "--config", config.string(), "--out", (dir / "sim").string()},
          dir / "simulate.out");
  EXPECT_EQ(simulated, 0) << file_text(dir / "simulate.out");
  if (launched != 0 || simulated != 0) return flown;
  flown.system = read_log(dir / "log.csv");
  flown.simulated = read_log(dir / "sim" / "log.csv");
  flown.summary = read_json(dir / "summary.json");
  const std::string text = file_text(dir / "log.csv");
  flown.header = text.substr(0, text.find('\n'));
  return flown;
}

/// The largest difference of `keys` between the system's rows and simulate's.
double worst_difference(const Flown& flown, const std::vector<const char*>& keys) {
  double worst = 0.0;
  for (std::size_t i = 0; i < flown.system.size() && i < flown.simulated.size(); ++i) {
    for (const char* key : keys) {
      worst =
          std::max(worst, std::abs(number(flown.system[i], key) - number(flown.simulated[i], key)));
    }
  }
  return worst;
}

double max_abs_d_on(const std::vector<Row>& rows, int segment) {
  double worst = 0.0;
  for (const Row& row : rows) {
    if (std::stoi(row.at("line")) == segment) worst = std::max(worst, std::abs(number(row, "d")));
  }
  return worst;
}

TEST(ArcsOverDds, TheSemicircleIsFlownAndTheCurrentEstimated) {
  const fs::path dir = scratch("arcs-estimation");
  const Flown flown = fly(dir, 177, std::string(kArcsScenario) + "current-estimation: on\n");
  ASSERT_FALSE(flown.system.empty());
  ASSERT_EQ(flown.system.size(), flown.simulated.size());
  EXPECT_LE(worst_difference(flown, {"t", "x", "y", "psi", "d", "beta", "nu_x_hat", "nu_y_hat",
                                     "nu_x_sigma", "nu_y_sigma"}),
            1e-6);
  EXPECT_TRUE(flown.summary["mission_complete"].get<bool>());
  // Leg, quarter circle, quarter circle, leg: measured max |d| 0.112 and
  // 0.077 m on the arcs (0.48 m without estimation), 0.031 m on the last leg.
  EXPECT_EQ(flown.summary["legs"].size(), 4u);
  EXPECT_LE(max_abs_d_on(flown.system, 1), 0.2);
  EXPECT_LE(max_abs_d_on(flown.system, 2), 0.2);
  EXPECT_LE(max_abs_d_on(flown.system, 3), 0.1);
  EXPECT_LE(flown.summary["max_abs_r_ref_deg"].get<double>(), 20.0 + 1e-9);
  // The estimate: within 0.03 m/s of (0.1, 0.1) from 0.9 s on (measured),
  // asserted from 5 s; valid at 5.5 s (measured), asserted by 10 s.
  EXPECT_NE(flown.header.find(",nu_x_hat,nu_y_hat,nu_x_sigma,nu_y_sigma,nu_valid,nu_samples"),
            std::string::npos)
      << flown.header;
  for (const Row& row : flown.system) {
    if (number(row, "t") < 5.0) continue;
    EXPECT_NEAR(number(row, "nu_x_hat"), 0.1, 0.03) << "t = " << row.at("t");
    EXPECT_NEAR(number(row, "nu_y_hat"), 0.1, 0.03) << "t = " << row.at("t");
  }
  const nlohmann::json& estimate = flown.summary["current_estimate"];
  ASSERT_TRUE(estimate.is_object()) << flown.summary.dump(2);
  EXPECT_TRUE(estimate["valid"].get<bool>());
  EXPECT_NEAR(estimate["nu_x"].get<double>(), 0.1, 0.01);
  EXPECT_NEAR(estimate["nu_y"].get<double>(), 0.1, 0.01);
  EXPECT_LE(estimate["first_valid_t"].get<double>(), 10.0);
  EXPECT_LT(estimate["sigma_x"].get<double>(), 0.03);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(ArcsOverDds, WithoutEstimationTheLogKeepsTodaysColumns) {
  const fs::path dir = scratch("arcs-plain");
  const Flown flown = fly(dir, 178, std::string(kArcsScenario) + "current-estimation: off\n");
  ASSERT_FALSE(flown.system.empty());
  ASSERT_EQ(flown.system.size(), flown.simulated.size());
  EXPECT_LE(worst_difference(flown, {"t", "x", "y", "psi", "d", "beta"}), 1e-6);
  // The recorder adds its marks' column (docs/reliability.md, section 5).
  EXPECT_EQ(flown.header, std::string(kPlainHeader) + ",note");
  const std::string simulated = file_text(dir / "sim" / "log.csv");
  EXPECT_EQ(simulated.substr(0, simulated.find('\n')), kPlainHeader);
  EXPECT_FALSE(flown.summary.contains("current_estimate"));
  EXPECT_FALSE(read_json(dir / "sim" / "summary.json").contains("current_estimate"));
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// ------------------------------------------------------ refusals on the wire

/// Feeds NavState at 20 Hz (real time) and collects what the server says.
class WireSession {
 public:
  explicit WireSession(GuidanceServerClient& client) : client_(client) {
    estimates = client_.participant->create_reader<msg::CurrentEstimate>();
    nav_.vehicle_id = "asv-1";
    nav_.u = 0.5;
    nav_.x = 1.0;
  }

  /// Runs until `done()` or 20 s; false on timeout.
  template <class Done>
  bool until(Done&& done) {
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline) {
      nav_.stamp = process::wall_time();
      client_.navs.write(nav_);
      ++nav_.seq;
      std::this_thread::sleep_for(50ms);
      for (const auto& r : client_.refs.take()) reference = r;
      for (const auto& s : client_.statuses.take()) {
        if (s.process == "guidance_server" && s.vehicle_id == "asv-1") status = s;
      }
      for (const auto& e : estimates.take()) estimate = e;
      if (done()) return true;
    }
    return false;
  }

  /// Sends `mission` and waits for the vehicle's Status to count one more
  /// rejection; the Status text then.
  std::string refused(const msg::Mission& mission) {
    return counted_rejection([&] { client_.missions.write(mission); });
  }
  std::string refused(const msg::GuidanceConfig& config) {
    return counted_rejection([&] { client_.configs.write(config); });
  }

  std::optional<msg::YawRateReference> reference;
  std::optional<msg::Status> status;
  std::optional<msg::CurrentEstimate> estimate;
  dds::Reader<msg::CurrentEstimate> estimates;

 private:
  template <class Send>
  std::string counted_rejection(Send&& send) {
    const std::uint64_t before = status ? status->rejected_messages : 0;
    send();
    const bool counted = until([&] { return status && status->rejected_messages > before; });
    EXPECT_TRUE(counted) << "no rejection counted";
    return counted ? status->text : "";
  }

  GuidanceServerClient& client_;
  msg::NavState nav_;
};

TEST(ArcsOverDds, BadTurnRadiiAndEstimatorSettingsAreRefusedCountedAndHarmless) {
  const fs::path dir = scratch("arcs-refusals");
  GuidanceServerClient client(179, dir);
  WireSession session(client);
  // An L of 30 m legs turning on a 5 m arc; the vehicle keeps this mission.
  msg::Mission good = line_mission("asv-1", {{0, 0}, {30, 0}, {30, 30}});
  good.turn_radius = 5.0;
  client.missions.write(good);
  ASSERT_TRUE(session.until([&] { return session.reference && session.status; }))
      << file_text(dir / "guidance.log");
  EXPECT_EQ(session.reference->mission_id, 1u);

  struct Bad {
    double turn_radius;
    const char* why;
  };
  // 1 m needs 0.5 / 1 = 0.5 rad/s > r_max = 0.349; 40 m needs 40 m of each leg.
  const Bad bad[] = {{-1.0, "must be in [0, 1000] m, got -1"},
                     {std::numeric_limits<double>::quiet_NaN(), "must be in [0, 1000] m, got nan"},
                     {1.0, "yaw rate"},
                     {40.0, "waypoint leg"}};
  std::uint32_t id = 2;
  for (const Bad& b : bad) {
    msg::Mission mission = good;
    mission.mission_id = id++;
    mission.turn_radius = b.turn_radius;
    const std::string text = session.refused(mission);
    EXPECT_NE(text.find("Mission.turn_radius"), std::string::npos) << text;
    EXPECT_NE(text.find(b.why), std::string::npos) << text;
  }
  EXPECT_EQ(session.status->rejected_messages, 4u);

  msg::GuidanceConfig config;
  config.vehicle_id = "asv-1";
  config.config_id = 1;
  config.current_estimation = true;
  config.current_estimator.gate = -1.0;
  std::string text = session.refused(config);
  EXPECT_NE(text.find("GuidanceConfig.current_estimator.gate"), std::string::npos) << text;
  config.config_id = 2;
  config.current_estimator = {};
  config.r_max = 0.05;  // 0.5 m/s on 5 m arcs needs 0.1 rad/s
  text = session.refused(config);
  EXPECT_NE(text.find("GuidanceConfig.r_max"), std::string::npos) << text;
  EXPECT_EQ(session.status->rejected_messages, 6u);

  // Still on mission 1, and a valid configuration with estimation publishes
  // the estimate, read here by a Fast DDS participant from the Cyclone server.
  config.config_id = 3;
  config.r_max = msg::GuidanceConfig{}.r_max;
  client.configs.write(config);
  ASSERT_TRUE(session.until([&] { return session.estimate && session.estimate->samples > 5; }))
      << file_text(dir / "guidance.log");
  EXPECT_EQ(session.reference->mission_id, 1u);
  EXPECT_EQ(session.estimate->mission_id, 1u);
  EXPECT_EQ(session.estimate->vehicle_id, "asv-1");
  EXPECT_TRUE(std::isfinite(session.estimate->nu_x) && std::isfinite(session.estimate->sigma_x));
  EXPECT_EQ(session.status->rejected_messages, 6u);
  EXPECT_TRUE(client.server.running());
  EXPECT_EQ(client.server.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
