// Faults under load over DDS (label system): the processes in real time
// with fault_proxy between the vehicle's domain and the guidance's, 30 %
// of NavState dropped (and some delayed, duplicated, held back, and the
// clock stepped) for a window, then clean. Every reference guidance_server
// published must be within the bound, and after the window the vehicle must
// get back within 0.5 m of its line and finish the mission. Domains 215-216
// (this worktree's range). Prints its figures.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "mpcg/dds/participant.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;
using process::ChildProcess;

constexpr double kRmax = 20.0 * 3.14159265358979323846 / 180.0;
constexpr double kFaultsFrom = 5.0, kFaultsUntil = 35.0;  // s after the first NavState

std::vector<std::string> on(std::vector<std::string> argv, int domain) {
  argv.insert(argv.end(), {"--dds", "cyclone", "--domain", std::to_string(domain)});
  return argv;
}

// Seconds after the faults until |d| stays below 0.5 m for 5 s (or to the
// end of the log); NaN if never.
double recovery_time(const std::vector<Row>& log) {
  std::size_t since = log.size();
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (number(log[i], "t") < kFaultsUntil) continue;
    if (std::abs(number(log[i], "d")) >= 0.5) {
      since = log.size();
      continue;
    }
    if (since == log.size()) since = i;
    if (number(log[i], "t") - number(log[since], "t") >= 5.0) break;
  }
  return since == log.size() ? std::nan("") : number(log[since], "t") - kFaultsUntil;
}

TEST(FaultProxy, ThirtyPercentDropThenCleanKeepsTheBoundAndRecovers) {
  const int vehicle_domain = 215, guidance_domain = 216;
  const fs::path dir = scratch("fault-proxy");
  const std::string config = (dir / "scenario.yaml").string();
  // Two legs of 15 m, 5 m apart, starting along the first one: about 80 s.
  write_file(config, "duration: 150\nbeta0: 0\nwaypoints: [[0, 0], [15, 0], [15, 5], [0, 5]]\n");
  auto guidance_side = dds::make_participant(dds::Vendor::kCyclone, guidance_domain);
  auto refs = guidance_side->create_reader<msg::YawRateReference>();
  auto statuses = guidance_side->create_reader<msg::Status>();

  std::vector<ChildProcess> children;
  auto start = [&](const std::string& name, std::vector<std::string> argv, int domain) {
    children.emplace_back(name, on(std::move(argv), domain), (dir / (name + ".log")).string());
  };
  start("guidance", {bin("guidance_server")}, guidance_domain);
  start("proxy",
        {bin("fault_proxy"),
         "--to-domain",
         std::to_string(guidance_domain),
         "--drop",
         "0.3",
         "--delay-probability",
         "0.2",
         "--delay-max",
         "0.3",
         "--duplicate",
         "0.1",
         "--reorder-probability",
         "0.1",
         "--reorder-window",
         "3",
         "--faults-from",
         std::to_string(kFaultsFrom),
         "--faults-until",
         std::to_string(kFaultsUntil),
         "--clock-jumps",
         "15:+30,25:-40",
         "--seed",
         "7",
         "--summary",
         (dir / "proxy.json").string()},
        vehicle_domain);
  start("mission", {bin("mpcg"), "mission", "--config", config}, vehicle_domain);
  start("controller", {bin("low_level_controller"), "--config", config}, vehicle_domain);
  start("recorder",
        {bin("mpcg"), "record", "--config", config, "--out", dir.string(), "--until-complete",
         "--duration", "150", "--timeout", "150"},
        vehicle_domain);
  // The guidance side is up once the server has its mission (through the
  // proxy) and reports it: only then does the vehicle start.
  bool ready = false;
  for (auto until = std::chrono::steady_clock::now() + 30s;
       !ready && std::chrono::steady_clock::now() < until;) {
    statuses.wait_for_data(100ms);
    for (const msg::Status& s : statuses.take()) ready = ready || s.vehicle_id == "asv-1";
  }
  ASSERT_TRUE(ready) << file_text(dir / "guidance.log") << file_text(dir / "proxy.log");
  start("vehicle", {bin("vehicle_sim"), "--config", config}, vehicle_domain);

  std::uint64_t references = 0, stale = 0, out_of_bound = 0;
  double worst = 0.0;
  auto drain = [&] {
    for (const msg::YawRateReference& r : refs.take()) {
      ++references;
      stale += r.solver_status == msg::SolverStatus::kStaleNav ? 1 : 0;
      worst = std::max(worst, std::abs(r.r_ref));
      out_of_bound += std::abs(r.r_ref) <= kRmax * (1 + 1e-12) ? 0 : 1;
    }
  };
  std::optional<int> recorded;
  for (auto until = std::chrono::steady_clock::now() + 160s;
       !recorded && std::chrono::steady_clock::now() < until;) {
    refs.wait_for_data(50ms);
    drain();
    recorded = children[4].wait_for(0ms);
  }
  drain();
  ASSERT_TRUE(recorded.has_value()) << "the recorder did not finish";
  ASSERT_EQ(*recorded, 0) << file_text(dir / "recorder.log");
  for (auto it = children.rbegin(); it != children.rend(); ++it) it->stop();

  const nlohmann::json proxy = read_json(dir / "proxy.json");
  const nlohmann::json summary = read_json(dir / "summary.json");
  const std::vector<Row> log = read_log(dir / "log.csv");
  ASSERT_FALSE(log.empty());
  double worst_logged = 0.0;
  for (const Row& row : log) worst_logged = std::max(worst_logged, std::abs(number(row, "r_ref")));
  const double recovered = recovery_time(log);
  std::printf(
      "[faults] DDS proxy: sent %llu, dropped %llu, delayed %llu, duplicated %llu, held %llu, "
      "out of order %llu, clock jumps %llu, max delay %.3f s; references %llu (%llu stale-nav), "
      "max |r_ref| %.3f deg/s (log %.3f) of 20, %llu out of bound; mission %s at %.1f s; "
      "recovered %.1f s after the faults\n",
      proxy["sent"].get<unsigned long long>(), proxy["dropped"].get<unsigned long long>(),
      proxy["delayed"].get<unsigned long long>(), proxy["duplicated"].get<unsigned long long>(),
      proxy["held"].get<unsigned long long>(), proxy["out_of_order"].get<unsigned long long>(),
      proxy["clock_jumps"].get<unsigned long long>(), proxy["max_delay_s"].get<double>(),
      static_cast<unsigned long long>(references), static_cast<unsigned long long>(stale),
      worst * 180.0 / 3.14159265358979323846, worst_logged * 180.0 / 3.14159265358979323846,
      static_cast<unsigned long long>(out_of_bound),
      summary["mission_complete"].get<bool>() ? "complete" : "NOT complete",
      number(log.back(), "t"), recovered);

  // The faults really happened: 30 % of about 240 NavStates in the window.
  EXPECT_GT(proxy["dropped"].get<std::uint64_t>(), 40u);
  EXPECT_GT(proxy["duplicated"].get<std::uint64_t>(), 5u);
  EXPECT_EQ(proxy["clock_jumps"].get<std::uint64_t>(), 2u);
  EXPECT_GT(references, 300u);
  EXPECT_EQ(out_of_bound, 0u);
  EXPECT_LE(worst_logged, kRmax * (1 + 1e-12));
  EXPECT_TRUE(summary["mission_complete"].get<bool>());
  EXPECT_TRUE(std::isfinite(recovered)) << "never back within 0.5 m of the line for 5 s";
  EXPECT_LT(recovered, 30.0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
