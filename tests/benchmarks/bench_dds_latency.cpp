// bench_dds_latency: end-to-end latency from a NavState write to the read of
// the YawRateReference of the same seq, through a real guidance_server
// process (real time, MPC), for each client x server vendor pair; the MPC
// solve time the reference carries is subtracted to show the transport
// part. The same for the ROS 2 profile (Odometry write -> Twist read,
// guidance_server --ros2), side by side; and both once more with the
// mission complete (idle answers, no solve), which is transport and adapter
// alone for both profiles. ddsperf (Cyclone) ping/pong on loopback runs in the same program for
// comparison. One NavState is in flight at a time: the next one is written
// as soon as the reference arrives.
//
//   bench_dds_latency [--samples N] [--ddsperf-seconds S] [--domain D] [--secure DIR]
//
// --secure DIR: DDS Security on the client (identity bench_client) and the
// server (docs/security.md; scripts/make-test-ca.sh DIR makes one). The
// "match" column is the time from creating the client participant to both
// its endpoints matching the server's (discovery, and the handshake).
// Domains D..D+4 (default 220..224; D..D+3 reused in turn by the servers). Prints a table; exits 0
// unless nothing could be measured.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/ros2/profile.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

struct PairResult {
  std::string profile, mode, client, server;
  std::size_t samples = 0, lost = 0;
  double p50 = 0, p99 = 0, solve_p50 = 0, solve_p99 = 0, net_p50 = 0, net_p99 = 0, max = 0;
  double match_ms = 0;
  std::string error;
};

/// What came back for one sample: when, the yaw rate, and the solve time
/// when the profile carries it (NaN for the ROS 2 profile's Twist).
struct Answer {
  double t = 0.0;
  double r_ref = 0.0;
  double solve_time = std::nan("");
};

// The vehicle's side of one profile: a mission, navigation out, references in.
class NativeClient {
 public:
  NativeClient(dds::Participant& participant, const std::string& vehicle)
      : vehicle_(vehicle),
        missions_(participant.create_writer<msg::Mission>()),
        navs_(participant.create_writer<msg::NavState>()),
        refs_(participant.create_reader<msg::YawRateReference>()) {
    missions_.write(bench::straight_mission(vehicle, 0.0));
  }
  bool matched(std::chrono::seconds timeout) {
    return navs_.wait_for_readers(1, timeout) && refs_.wait_for_writers(1, timeout);
  }
  void send(const msg::NavState& nav) { navs_.write(nav); }
  /// The reference answering `seq`.
  std::optional<Answer> await(std::uint64_t seq, std::chrono::milliseconds timeout) {
    const auto end = bench::Clock::now() + timeout;
    while (bench::Clock::now() < end) {
      if (!refs_.wait_for_data(
              std::chrono::duration_cast<std::chrono::milliseconds>(end - bench::Clock::now()))) {
        continue;
      }
      const double t = bench::now_s();
      for (const msg::YawRateReference& ref : refs_.take()) {
        if (ref.vehicle_id == vehicle_ && ref.seq == seq)
          return Answer{t, ref.r_ref, ref.solve_time};
      }
    }
    return std::nullopt;
  }
  void drain() {}

 private:
  std::string vehicle_;
  dds::Writer<msg::Mission> missions_;
  dds::Writer<msg::NavState> navs_;
  dds::Reader<msg::YawRateReference> refs_;
};

class Ros2Client {
 public:
  Ros2Client(dds::Participant& participant, const std::string& ns) {
    const ros2::VehicleTopics topics = ros2::vehicle_topics(ns);
    using process::Ros2Topic;
    missions_ = participant.create_writer<msg::ros2::Path>(
        topics.mission, process::ros2_qos(Ros2Topic::kMission, false));
    odometry_ = participant.create_writer<msg::ros2::Odometry>(
        topics.odom, process::ros2_qos(Ros2Topic::kOdometryOut, false));
    cmd_vel_ = participant.create_reader<msg::ros2::Twist>(
        topics.cmd_vel, process::ros2_qos(Ros2Topic::kCommand, false));
    const msg::Mission mission = bench::straight_mission(ns, 0.0);
    missions_.write(ros2::to_path(mission.waypoints, bench::wall_stamp()));
  }
  bool matched(std::chrono::seconds timeout) {
    return odometry_.wait_for_readers(1, timeout) && cmd_vel_.wait_for_writers(1, timeout);
  }
  void send(const msg::NavState& nav) { odometry_.write(ros2::to_odometry(nav)); }
  /// The next cmd_vel: Twist carries no seq, and one sample is in flight.
  std::optional<Answer> await(std::uint64_t /*seq*/, std::chrono::milliseconds timeout) {
    if (!cmd_vel_.wait_for_data(timeout)) return std::nullopt;
    const double t = bench::now_s();
    const std::vector<msg::ros2::Twist> twists = cmd_vel_.take();
    if (twists.empty()) return std::nullopt;
    return Answer{t, twists.back().angular.z, std::nan("")};
  }
  /// After the warm-up: the answers to repeated samples are not the next one's.
  void drain() {
    std::this_thread::sleep_for(300ms);
    cmd_vel_.take();
  }

 private:
  dds::Writer<msg::ros2::Path> missions_;
  dds::Writer<msg::ros2::Odometry> odometry_;
  dds::Reader<msg::ros2::Twist> cmd_vel_;
};

/// Solving: the boat starts 3 m off a 5 km line. Idle: it starts past the
/// line's end, so the mission is complete at once and every answer is an
/// idle reference without a solve: the latency is transport and adapter only.
template <class Client>
void measure(Client& client, bool idle, std::size_t samples, PairResult& result,
             const bench::fs::path& log) {
  bench::KinematicVehicle boat("bench", idle ? 5100.0 : 0.0, 3.0);
  double r_ref = 0.0;
  // Warm-up: republish until the server answers (volatile topics may lose
  // what is written before both sides matched), then 20 more.
  bool answered = false;
  for (int attempt = 0; attempt < 100 && !answered; ++attempt) {
    boat.nav.stamp = bench::wall_stamp();
    client.send(boat.nav);
    answered = client.await(boat.nav.seq, 200ms).has_value();
  }
  if (!answered) {
    result.error = "server never answered (see " + log.string() + ")";
    return;
  }
  client.drain();
  std::vector<double> latency, solve, net;
  for (std::size_t i = 0; i < samples + 20; ++i) {
    boat.step(r_ref, 0.125, bench::wall_stamp());
    const double sent = bench::now_s();
    client.send(boat.nav);
    const std::optional<Answer> got = client.await(boat.nav.seq, 2000ms);
    if (!got) {
      ++result.lost;
      continue;
    }
    r_ref = got->r_ref;
    if (i < 20) continue;
    const double l = got->t - sent;
    latency.push_back(l * 1e6);
    if (!std::isnan(got->solve_time)) {
      solve.push_back(got->solve_time * 1e6);
      net.push_back((l - got->solve_time) * 1e6);
    }
  }
  result.samples = latency.size();
  result.p50 = bench::percentile(latency, 50);
  result.p99 = bench::percentile(latency, 99);
  result.max = bench::percentile(latency, 100);
  result.solve_p50 = bench::percentile(solve, 50);
  result.solve_p99 = bench::percentile(solve, 99);
  result.net_p50 = bench::percentile(net, 50);
  result.net_p99 = bench::percentile(net, 99);
}

PairResult measure_pair(bool ros2_profile, bool idle, const std::string& client,
                        const std::string& server, int domain, std::size_t samples,
                        const bench::fs::path& logs, const std::string& secure) {
  PairResult result;
  result.profile = ros2_profile ? "ros2" : "native";
  result.mode = idle ? "idle" : "solving";
  result.client = client;
  result.server = server;
  const bench::fs::path log = logs / ("server-" + result.profile + "-" + result.mode + "-" +
                                      client + "-" + server + ".log");
  std::vector<std::string> extra;
  if (ros2_profile) extra = {"--ros2", "--namespace", "bench"};
  process::ChildProcess child = bench::start_server(server, domain, log, -1, secure, extra);
  const dds::Vendor vendor = dds::parse_vendor(client, "client");
  dds::ParticipantOptions options;
  if (!secure.empty()) {
    options.security = dds::SecurityFiles::from_directory(secure, "bench_client", vendor);
  }
  const double created = bench::now_s();
  auto participant = dds::make_participant(vendor, domain, options);
  auto run = [&](auto& profile_client) {
    if (!profile_client.matched(20s)) {
      result.error = "no match with the server (see " + log.string() + ")";
      return;
    }
    // Includes the server's own start-up (it was started just before).
    result.match_ms = (bench::now_s() - created) * 1e3;
    measure(profile_client, idle, samples, result, log);
  };
  if (ros2_profile) {
    Ros2Client profile_client(*participant, "bench");
    run(profile_client);
  } else {
    NativeClient profile_client(*participant, "bench");
    run(profile_client);
  }
  if (child.stop() != 0 && result.error.empty()) {
    result.error = "server exit status non-zero (see " + log.string() + ")";
  }
  return result;
}

struct DdsperfResult {
  std::size_t count = 0;
  double p50 = 0, p99 = 0, max = 0;  // us; p50/p99 count-weighted over 1 s intervals
  std::string error;
};

// ddsperf ping against a ddsperf pong child, Cyclone on 127.0.0.1 only.
DdsperfResult run_ddsperf(int domain, int seconds, const bench::fs::path& logs) {
  DdsperfResult result;
  const char* ddsperf = "/usr/bin/ddsperf";
  if (::access(ddsperf, X_OK) != 0) {
    result.error = "no /usr/bin/ddsperf";
    return result;
  }
  // The children inherit it; our own participants ignore CYCLONEDDS_URI
  // under the loopback network (they are configured the same way).
  ::setenv("CYCLONEDDS_URI", dds::cyclone_loopback_config().c_str(), 1);
  const bench::fs::path ping_log = logs / "ddsperf-ping.log";
  {
    process::ChildProcess pong("ddsperf-pong", {ddsperf, "-i", std::to_string(domain), "pong"},
                               (logs / "ddsperf-pong.log").string());
    process::ChildProcess ping(
        "ddsperf-ping",
        {ddsperf, "-i", std::to_string(domain), "-D", std::to_string(seconds), "ping"},
        ping_log.string());
    if (!ping.wait_for(std::chrono::seconds(seconds + 20))) ping.stop();
    pong.stop();
  }
  std::ifstream in(ping_log);
  double w50 = 0, w99 = 0;
  for (std::string line; std::getline(in, line);) {
    // "[pid] 2.010  host:pid size 12 mean 28.9us min 10.8us 50% 12.5us 90% 21.9us 99% 727us
    //  max 5306us cnt 17155"
    const auto field = [&line](const char* key) -> double {
      const std::size_t at = line.find(key);
      return at == std::string::npos ? -1.0 : std::atof(line.c_str() + at + std::strlen(key));
    };
    const double cnt = field(" cnt ");
    const double p50 = field(" 50% "), p99 = field(" 99% "), max = field(" max ");
    if (cnt <= 0 || p50 < 0 || p99 < 0) continue;
    result.count += static_cast<std::size_t>(cnt);
    w50 += p50 * cnt;
    w99 += p99 * cnt;
    result.max = std::max(result.max, max);
  }
  if (result.count == 0) {
    result.error = "no round trips (see " + ping_log.string() + ")";
    return result;
  }
  result.p50 = w50 / static_cast<double>(result.count);
  result.p99 = w99 / static_cast<double>(result.count);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t samples = 1000;
  int ddsperf_seconds = 5;
  int domain = 220;
  std::string secure;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--samples" && has_value) {
      samples = static_cast<std::size_t>(std::atol(argv[++i]));
    } else if (arg == "--ddsperf-seconds" && has_value) {
      ddsperf_seconds = std::atoi(argv[++i]);
    } else if (arg == "--domain" && has_value) {
      domain = std::atoi(argv[++i]);
    } else if (arg == "--secure" && has_value) {
      secure = argv[++i];
    } else if (arg == "--quick") {
      samples = 200;
      ddsperf_seconds = 3;
    } else {
      std::fprintf(stderr,
                   "usage: bench_dds_latency [--samples N] [--ddsperf-seconds S] [--domain D] "
                   "[--quick] [--secure DIR]\n");
      return 2;
    }
  }
  const bench::fs::path logs = bench::log_dir();
  std::printf("bench_dds_latency: %zu samples per pair, loopback%s, logs in %s\n", samples,
              secure.empty() ? "" : ", DDS Security", logs.string().c_str());
  std::printf("load average at start: %s (%u CPUs)\n", bench::load_average().c_str(),
              std::thread::hardware_concurrency());
  // The server's ROS 2 profile stays on 127.0.0.1 (docs/ros2.md).
  ::setenv("ROS_LOCALHOST_ONLY", "1", 1);
  std::vector<PairResult> results;
  int d = domain;
  for (const bool idle : {false, true}) {
    for (const bool ros2_profile : {false, true}) {
      if (ros2_profile && !secure.empty()) continue;  // the ROS 2 profile's grants are not made
      for (const char* client : {"cyclone", "fastdds"}) {
        for (const char* server : {"cyclone", "fastdds"}) {
          try {
            results.push_back(
                measure_pair(ros2_profile, idle, client, server, d, samples, logs, secure));
          } catch (const std::exception& error) {
            PairResult failed;
            failed.profile = ros2_profile ? "ros2" : "native";
            failed.mode = idle ? "idle" : "solving";
            failed.client = client;
            failed.server = server;
            failed.error = error.what();
            results.push_back(failed);
          }
          d = domain + (d + 1 - domain) % 4;  // four domains, reused once a server is gone
          std::fflush(stdout);
        }
      }
    }
  }
  DdsperfResult perf;
  try {
    perf = run_ddsperf(domain + 4, ddsperf_seconds, logs);
  } catch (const std::exception& error) {
    perf.error = error.what();
  }

  std::printf(
      "\nnavigation write -> reference read (us), via guidance_server (real time, MPC): "
      "native NavState -> YawRateReference, ros2 Odometry -> Twist\n");
  std::printf("%-7s %-8s %-8s %-8s %6s %4s %9s %9s %9s %10s %10s %10s %10s %9s\n", "profile",
              "mode", "client", "server", "n", "lost", "p50", "p99", "max", "solve p50",
              "solve p99", "-solve p50", "-solve p99", "match ms");
  bool any = false;
  for (const PairResult& r : results) {
    if (r.samples == 0) {
      std::printf("%-7s %-8s %-8s %-8s  failed: %s\n", r.profile.c_str(), r.mode.c_str(),
                  r.client.c_str(), r.server.c_str(), r.error.c_str());
      continue;
    }
    any = true;
    std::printf(
        "%-7s %-8s %-8s %-8s %6zu %4zu %9.0f %9.0f %9.0f %10.0f %10.0f %10.0f %10.0f %9.0f\n",
        r.profile.c_str(), r.mode.c_str(), r.client.c_str(), r.server.c_str(), r.samples, r.lost,
        r.p50, r.p99, r.max, r.solve_p50, r.solve_p99, r.net_p50, r.net_p99, r.match_ms);
    if (!r.error.empty()) std::printf("  note: %s\n", r.error.c_str());
  }
  std::printf(
      "(-solve: latency minus the reference's solve_time, per sample, then percentiles: "
      "transport + server overhead; the ROS 2 profile's Twist has no solve time (nan). idle: the "
      "mission is complete, no solve at all, so p50/p99 are transport + adapter for both "
      "profiles)\n");
  if (perf.count > 0) {
    std::printf(
        "\nddsperf ping/pong round trip (Cyclone, 127.0.0.1, 12-byte KS, %d s): "
        "n %zu  p50 %.1f us  p99 %.1f us  max %.0f us\n",
        ddsperf_seconds, perf.count, perf.p50, perf.p99, perf.max);
    std::printf("(ddsperf p50/p99: count-weighted means of its 1 s interval percentiles)\n");
  } else {
    std::printf("\nddsperf: %s\n", perf.error.c_str());
  }
  std::printf("load average at end: %s\n", bench::load_average().c_str());
  return any ? 0 : 1;
}
