// guidance_server's ROS 2 profile (docs/ros2.md) judged by ROS 2 nodes the
// project did not write: plain Cyclone DDS (C API, idlc types) and plain
// Fast DDS (fastddsgen types) participants, not mpcg::dds::Participant. The
// test plays the vehicle: it latches a nav_msgs/Path, simulates a kinematic
// boat in a cross current, publishes its nav_msgs/Odometry and flies it on
// the geometry_msgs/Twist it gets back on cmd_vel, in lock-step (one
// cmd_vel per odometry sample, simulated time, so a run is much faster than
// real time and repeats whatever the machine's load).
//
// Loopback only: the server gets ROS_LOCALHOST_ONLY=1, the test's
// participants are on 127.0.0.1 without multicast. Domains 150..159 (none of
// the other suites use them): 150-153 the flights (150 + 2 * client +
// server, 0 Cyclone, 1 Fast DDS), 154-155 the bad input (Cyclone client,
// Cyclone / Fast DDS server), 156-157 the harness's self-check.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "cyclone_node.hpp"
#include "fastdds_node.hpp"
#include "ros2_node.hpp"
#include "support/processes.hpp"

namespace mpcg::ros2_test {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTs = 0.125;                 // s, the server's sample time
constexpr double kU = 0.5;                    // m/s, the server's default surge speed U
constexpr double kRmax = 20.0 * kPi / 180.0;  // rad/s, the default yaw-rate bound
constexpr double kLineEnd = 60.0;             // m, the mission (0,0) -> (60,0)
constexpr double kOnLine = 0.3;               // m, |y| that counts as on the line
constexpr int kSettleSteps = 480;             // 60 s of simulated time
constexpr double kStartY = 3.0;               // m off the line
constexpr double kCurrent = 0.1;              // m/s across the line

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

enum class Vendor { kCyclone, kFastDds };

const char* name_of(Vendor v) {
  return v == Vendor::kCyclone ? "cyclone" : "fastdds";
}

// What gtest (and so ctest's test names) shows of a parameter.
void PrintTo(Vendor v, std::ostream* out) {
  *out << name_of(v);
}

std::unique_ptr<Node> make_node(Vendor v, int domain, const NodeOptions& options) {
  return v == Vendor::kCyclone ? make_cyclone_node(domain, options)
                               : make_fastdds_node(domain, options);
}

// ------------------------------------------------------------------ boat

/// x' = u cos psi + cx, y' = u sin psi + cy, psi' = r, integrated exactly
/// over one sample at constant u and r (ideal tracking of cmd_vel).
struct Boat {
  double x = 0.0, y = kStartY, psi = 0.0;
  double cx = 0.0, cy = 0.0;
  double u = kU, r = 0.0;  // what it last received

  void step(double dt) {
    if (std::abs(r) > 1e-12) {
      x += u / r * (std::sin(psi + r * dt) - std::sin(psi));
      y -= u / r * (std::cos(psi + r * dt) - std::cos(psi));
    } else {
      x += u * std::cos(psi) * dt;
      y += u * std::sin(psi) * dt;
    }
    x += cx * dt;
    y += cy * dt;
    psi = std::remainder(psi + r * dt, 2.0 * kPi);
  }
};

void set_stamp(OdomMsg& o, long long ns) {
  o.sec = static_cast<std::int32_t>(ns / 1000000000LL);
  o.nanosec = static_cast<std::uint32_t>(ns % 1000000000LL);
}

/// Sample k's Odometry: stamp k * Ts exactly (integer nanoseconds), yaw as a
/// unit quaternion about z, the body-frame twist.
OdomMsg odom_of(const Boat& b, long k) {
  OdomMsg o;
  set_stamp(o, static_cast<long long>(k) * 125000000LL);
  o.px = b.x;
  o.py = b.y;
  o.qz = std::sin(b.psi / 2.0);
  o.qw = std::cos(b.psi / 2.0);
  o.u = b.u;
  o.r = b.r;
  return o;
}

PathMsg line_path() {
  PathMsg p;
  p.points = {{0.0, 0.0}, {kLineEnd, 0.0}};
  return p;
}

// ---------------------------------------------------------- the server

/// guidance_server --ros2 as a child process (ended with the object), its
/// stdout and stderr in `log`.
struct Server {
  Server(Vendor v, int domain, const fs::path& log_file)
      : log(log_file),
        process("guidance_server",
                {test::bin("guidance_server"), "--ros2", "--namespace", "asv1", "--dds", name_of(v),
                 "--domain", std::to_string(domain)},
                log_file.string()) {}
  fs::path log;
  process::ChildProcess process;
};

/// The environment a ROS 2 launch would give it: localhost only. No
/// MPCG_DDS_NETWORK, so ROS_LOCALHOST_ONLY is what keeps it on 127.0.0.1.
void ros2_environment() {
  ::setenv("ROS_LOCALHOST_ONLY", "1", 1);
  ::unsetenv("MPCG_DDS_NETWORK");
  ::unsetenv("ROS_DOMAIN_ID");
}

// ---------------------------------------------------------- the flight

/// The per-vehicle status of guidance_server on /diagnostics.
constexpr const char* kVehicleStatus = "guidance_server: asv1";

struct DiagRecord {
  double wall = 0.0;  // s since the flight started
  DiagStatus status;
};

struct Flight {
  std::vector<double> x, y, psi;   // state k (k = 0 the start)
  std::vector<double> answered_x;  // x of the odometry each cmd answered
  std::vector<TwistMsg> cmds;      // cmds[k]: the answer to odometry k, flown over [k, k+1]
  std::vector<DiagRecord> diagnostics;
  int discovery_odoms = 0;           // odometry 0 repeats until the first cmd_vel
  int drained = 0;                   // cmd_vel answers to those repeats
  int resent = 0;                    // odometry samples sent again for want of an answer
  int extra = 0;                     // cmd_vel beyond one per odometry, none sent again
  int repeat_answers = 0;            // cmd_vel answering an odometry sent again
  double max_wait = 0.0;             // s, the longest wait for an answer
  long max_wait_k = 0;               // at odometry sample
  double wall = 0.0;                 // s of the whole flight
  bool failed = false;               // a wait timed out (reported with ADD_FAILURE)
  std::optional<TwistMsg> past_end;  // the answer to the first odometry past the line's end
};

/// Takes /diagnostics into `flight` (only the vehicle's status).
void collect_diagnostics(Node& node, Flight& flight, Clock::time_point start) {
  for (const DiagArray& array : node.take_diagnostics()) {
    for (const DiagStatus& s : array) {
      if (s.name == kVehicleStatus) flight.diagnostics.push_back({seconds_since(start), s});
    }
  }
}

/// Called before odometry k (k >= 1) is published, with the flight so far;
/// may write bad input.
using Hook = std::function<void(long k, Node& node, const Boat& boat, const Flight& flight)>;

/// Flies `boat` on `node` against `server` for up to `steps` samples or to
/// the end of the line. The mission Path must be published already.
Flight fly(Node& node, Server& server, Boat boat, int steps, const Hook& hook = {}) {
  Flight f;
  const Clock::time_point start = Clock::now();
  auto fail = [&](const std::string& what) {
    ADD_FAILURE() << what << " (server running: " << server.process.running() << "); log:\n"
                  << test::file_text(server.log);
    f.failed = true;
    f.wall = seconds_since(start);
    return f;
  };

  // Discovery: odometry 0 every 100 ms until the first cmd_vel.
  const OdomMsg odom0 = odom_of(boat, 0);
  std::vector<TwistMsg> got;
  while (got.empty()) {
    if (seconds_since(start) > 30.0) return fail("no cmd_vel within 30 s of discovery");
    if (!server.process.running()) return fail("guidance_server ended");
    node.publish_odom(odom0);
    ++f.discovery_odoms;
    if (node.wait_cmd_vel(0.1)) got = node.take_cmd_vel();
    collect_diagnostics(node, f, start);
  }
  // Every answer to a repeat of odometry 0 is the same reference; take them
  // all now, so none is taken for the answer to odometry 1 (cmd_vel has no
  // stamp). The last one is the answer odometry 0 flies on. 0.3 s stays
  // below the server's staleness (0.5 s without odometry).
  const Clock::time_point drain = Clock::now();
  while (seconds_since(drain) < 0.3) {
    if (node.wait_cmd_vel(0.3 - seconds_since(drain))) {
      for (const TwistMsg& t : node.take_cmd_vel()) got.push_back(t);
    }
  }
  f.drained = static_cast<int>(got.size()) - 1;
  f.x.push_back(boat.x);
  f.y.push_back(boat.y);
  f.psi.push_back(boat.psi);
  f.answered_x.push_back(boat.x);
  f.cmds.push_back(got.back());

  for (long k = 1; k <= steps; ++k) {
    boat.u = f.cmds.back().lx;
    boat.r = f.cmds.back().az;
    boat.step(kTs);
    f.x.push_back(boat.x);
    f.y.push_back(boat.y);
    f.psi.push_back(boat.psi);
    if (boat.x >= kLineEnd) {
      // The mission is flown: what the server says to a vehicle past its end
      // is reported, not judged (docs/ros2.md leaves it open).
      node.publish_odom(odom_of(boat, k));
      if (node.wait_cmd_vel(1.0)) {
        const std::vector<TwistMsg> last = node.take_cmd_vel();
        if (!last.empty()) f.past_end = last.back();
      }
      break;
    }
    if (hook) hook(k, node, boat, f);
    const OdomMsg odom = odom_of(boat, k);
    node.publish_odom(odom);
    // The answer, with odometry k sent again every 0.25 s (a best-effort
    // sample lost on the way), before the server's 0.5 s staleness would
    // send safe references that are not an answer.
    const Clock::time_point sent = Clock::now();
    std::vector<TwistMsg> answer;
    bool resent = false;
    while (answer.empty()) {
      if (seconds_since(sent) > 5.0) {
        return fail("no cmd_vel within 5 s for odometry " + std::to_string(k));
      }
      if (node.wait_cmd_vel(0.25)) {
        answer = node.take_cmd_vel();
      } else {
        node.publish_odom(odom);
        ++f.resent;
        resent = true;
      }
    }
    if (seconds_since(sent) > f.max_wait) {
      f.max_wait = seconds_since(sent);
      f.max_wait_k = k;
    }
    if (resent) {
      // The repeat is answered too (the same reference, docs/ros2.md): take
      // that answer now, not for the next sample's. 0.2 s, below the
      // staleness counted from the repeat.
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      for (const TwistMsg& t : node.take_cmd_vel()) answer.push_back(t);
      f.repeat_answers += static_cast<int>(answer.size()) - 1;
    } else {
      f.extra += static_cast<int>(answer.size()) - 1;
    }
    f.cmds.push_back(answer.back());
    f.answered_x.push_back(boat.x);
    collect_diagnostics(node, f, start);
  }
  f.wall = seconds_since(start);
  return f;
}

/// The flight as CSV (t, x, y, psi, and the cmd_vel flown from there), next
/// to the server's log, for a look at a failed run.
void write_csv(const Flight& f, const fs::path& file) {
  std::ofstream out(file);
  out << "k,t,x,y,psi,linear_x,angular_z\n";
  for (std::size_t k = 0; k < f.y.size(); ++k) {
    out << k << ',' << static_cast<double>(k) * kTs << ',' << f.x[k] << ',' << f.y[k] << ','
        << f.psi[k];
    if (k < f.cmds.size()) out << ',' << f.cmds[k].lx << ',' << f.cmds[k].az;
    out << '\n';
  }
}

/// What the flight's numbers say, for the assertions and the report.
struct Judgement {
  std::optional<std::size_t> settled;  // first k with |y| <= kOnLine
  double max_y_after = 0.0;            // max |y| from `settled` to the end
  double final_y = 0.0;
  double max_r = 0.0;        // max |angular.z|
  double max_u_error = 0.0;  // max |linear.x - U| while the mission runs
  double max_other = 0.0;    // max |other Twist fields|
};

Judgement judge(const Flight& f) {
  Judgement j;
  for (std::size_t k = 0; k < f.y.size(); ++k) {
    if (!j.settled && std::abs(f.y[k]) <= kOnLine) j.settled = k;
    if (j.settled) j.max_y_after = std::max(j.max_y_after, std::abs(f.y[k]));
  }
  j.final_y = f.y.empty() ? 0.0 : f.y.back();
  for (std::size_t k = 0; k < f.cmds.size(); ++k) {
    const TwistMsg& t = f.cmds[k];
    j.max_r = std::max(j.max_r, std::abs(t.az));
    // The last half metre left out: the server may complete the mission
    // (and stop commanding U) on reaching the end by its own test.
    if (f.answered_x[k] < kLineEnd - 0.5)
      j.max_u_error = std::max(j.max_u_error, std::abs(t.lx - kU));
    for (double v : {t.ly, t.lz, t.ax, t.ay}) j.max_other = std::max(j.max_other, std::abs(v));
  }
  return j;
}

void expect_flown(const Flight& f, const Judgement& j, const std::string& label) {
  std::printf(
      "[ros2] %s: %zu samples (%.1f s simulated) in %.1f s wall; settled |y| <= %.1f m at "
      "%.3f s; max |y| after %.3f m; final y %.4f m, x %.2f m; max |angular.z| %.3f deg/s; "
      "max |linear.x - U| %.2e; discovery odoms %d, drained %d, resent %d (answered again %d), "
      "extra %d, longest wait for cmd_vel %.0f ms (sample %ld)\n",
      label.c_str(), f.y.size() - 1, static_cast<double>(f.y.size() - 1) * kTs, f.wall, kOnLine,
      j.settled ? static_cast<double>(*j.settled) * kTs : -1.0, j.max_y_after, j.final_y,
      f.x.empty() ? 0.0 : f.x.back(), j.max_r * 180.0 / kPi, j.max_u_error, f.discovery_odoms,
      f.drained, f.resent, f.repeat_answers, f.extra, f.max_wait * 1e3, f.max_wait_k);
  if (f.past_end) {
    std::printf("[ros2] %s: past the end of the line cmd_vel linear.x %.3f, angular.z %.4f\n",
                label.c_str(), f.past_end->lx, f.past_end->az);
  }
  ASSERT_FALSE(f.failed);
  ASSERT_TRUE(j.settled.has_value()) << "never within " << kOnLine << " m of the line";
  EXPECT_LE(*j.settled, static_cast<std::size_t>(kSettleSteps));
  EXPECT_LE(j.max_y_after, kOnLine) << "left the line after reaching it";
  EXPECT_LE(j.max_r, kRmax + 1e-9);
  EXPECT_LE(j.max_u_error, 1e-9);
  EXPECT_EQ(j.max_other, 0.0) << "cmd_vel: every field but linear.x and angular.z is 0";
  EXPECT_EQ(f.extra, 0) << "more than one cmd_vel for one odometry sample";
}

/// Waits up to `timeout` s for the Path and Odometry writers to match the
/// server's readers (so the latched mission is on its way before odometry).
bool matched(Node& node, double timeout) {
  const Clock::time_point start = Clock::now();
  while (seconds_since(start) < timeout) {
    if (node.path_readers() > 0 && node.odom_readers() > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// ------------------------------------------------------- the flights

struct Pair {
  Vendor client;
  Vendor server;
  bool odom_reliable;
  double cy;  // the current across the line
};

void PrintTo(const Pair& p, std::ostream* out) {
  *out << name_of(p.client) << " client, " << name_of(p.server) << " server";
}

std::string pair_name(const testing::TestParamInfo<Pair>& info) {
  return std::string(name_of(info.param.client)) + "_client_" + name_of(info.param.server) +
         "_server";
}

class Ros2NodeFlight : public testing::TestWithParam<Pair> {};

// The whole line (60 m, about 120 s simulated): the boat settles within
// 60 s and stays on the line to its end.
TEST_P(Ros2NodeFlight, FliesTheBoatOntoTheLineInACrossCurrent) {
  const Pair p = GetParam();
  const int domain = 150 + 2 * static_cast<int>(p.client) + static_cast<int>(p.server);
  ros2_environment();
  const fs::path dir =
      test::scratch(std::string("ros2-flight-") + name_of(p.client) + "-" + name_of(p.server));
  Server server(p.server, domain, dir / "guidance.log");
  NodeOptions options;
  options.odom_reliable = p.odom_reliable;
  std::unique_ptr<Node> node = make_node(p.client, domain, options);
  node->publish_path(line_path(), 0);
  ASSERT_TRUE(matched(*node, 20.0)) << "no match with guidance_server; log:\n"
                                    << test::file_text(server.log);
  Boat boat;
  boat.cy = p.cy;
  const Flight f = fly(*node, server, boat, 1200);
  write_csv(f, dir / "flight.csv");
  const Judgement j = judge(f);
  expect_flown(f, j,
               pair_name({p, 0}) + (p.odom_reliable ? " (reliable odom" : " (best-effort odom") +
                   ", cy " + std::to_string(p.cy) + ")");
  EXPECT_GE(f.x.back(), kLineEnd - 1.0) << "did not fly to the end of the line";
  node.reset();
  EXPECT_EQ(server.process.stop(), 0) << test::file_text(server.log);
}

// Cyclone clients write odometry reliably, Fast DDS ones best-effort (the
// server's sensor-data reader takes both); the current pushes toward the
// line for one client and away from it for the other.
INSTANTIATE_TEST_SUITE_P(Ros2Node, Ros2NodeFlight,
                         testing::Values(Pair{Vendor::kCyclone, Vendor::kCyclone, true, -kCurrent},
                                         Pair{Vendor::kCyclone, Vendor::kFastDds, true, -kCurrent},
                                         Pair{Vendor::kFastDds, Vendor::kCyclone, false, kCurrent},
                                         Pair{Vendor::kFastDds, Vendor::kFastDds, false, kCurrent}),
                         pair_name);

// ------------------------------------------------------ the bad input

/// The value of `key` in the last vehicle status received, or "".
std::string last_value(const std::vector<DiagRecord>& records, const std::string& key) {
  for (auto it = records.rbegin(); it != records.rend(); ++it) {
    const auto v = it->status.values.find(key);
    if (v != it->status.values.end()) return v->second;
  }
  return "";
}

long count_of(const std::string& text, const std::string& word) {
  long n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    ++n;
  }
  return n;
}

std::string server_name(const testing::TestParamInfo<Vendor>& param) {
  return std::string(name_of(param.param)) + "_server";
}

std::string vehicle_name(const testing::TestParamInfo<Vendor>& param) {
  return std::string(name_of(param.param)) + "_vehicle";
}

class Ros2NodeBadInput : public testing::TestWithParam<Vendor> {};

// While the boat flies the valid Path: an Odometry with a NaN position, one
// with a non-unit quaternion, an empty Path, a Path of 100000 poses and a
// Path in the odom frame. Each is refused naming the field, counted in
// rejected_messages, and the vehicle keeps flying mission 1.
TEST_P(Ros2NodeBadInput, RefusesEachNamingTheFieldAndKeepsTheMission) {
  const Vendor server_vendor = GetParam();
  const int domain = 154 + static_cast<int>(server_vendor);
  ros2_environment();
  const fs::path dir = test::scratch(std::string("ros2-bad-") + name_of(server_vendor));
  Server server(server_vendor, domain, dir / "guidance.log");
  std::unique_ptr<Node> node = make_node(Vendor::kCyclone, domain, NodeOptions{});
  node->publish_path(line_path(), 0);
  ASSERT_TRUE(matched(*node, 20.0)) << test::file_text(server.log);

  // The bad messages from sample 40 on, once the server's first status is
  // in (the baseline of its counter), at least 16 samples and 0.3 s of wall
  // time apart, and a bad Path only once the one before is acknowledged, so
  // that the server's keep-last-1 Path reader cannot replace one unseen by
  // the next. Lock-step runs at about 1 ms a sample: while a condition is
  // not met the hook slows the flight down (20 ms a sample) rather than
  // let the boat reach the end of the line first.
  enum Bad { kNanPosition, kNonUnitQuaternion, kEmptyPath, kHugePath, kOdomFramePath, kDone };
  int next = kNanPosition;
  long next_at = 40;
  Clock::time_point last_sent;
  long baseline = 0;  // rejected_messages in the last status before the first
  int answers_to_bad_odometry = 0;
  double huge_path_ack_wait = 0.0;  // s until the 100000-pose Path was acknowledged
  const Hook hook = [&](long k, Node& n, const Boat& boat, const Flight& so_far) {
    if (next == kDone || k < next_at) return;
    const bool path_pending = next == kHugePath || next == kOdomFramePath;
    const bool acked = !path_pending || n.path_acknowledged(1);
    if (next == kOdomFramePath) huge_path_ack_wait = seconds_since(last_sent);
    // Given up on after 15 s (then reported as a failure below).
    const bool ack_given_up = next == kOdomFramePath && seconds_since(last_sent) > 15.0;
    const bool ready = next == kNanPosition
                           ? !so_far.diagnostics.empty()
                           : seconds_since(last_sent) >= 0.3 && (acked || ack_given_up);
    if (!ready) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      return;
    }
    if (next == kNanPosition) {
      const std::string value = last_value(so_far.diagnostics, "rejected_messages");
      baseline = value.empty() ? 0 : std::stol(value);
    }
    if (next == kNanPosition || next == kNonUnitQuaternion) {
      // Stamped between samples k-1 and k: newer than the last one answered
      // (so not dropped as late), older than the next valid one.
      OdomMsg bad = odom_of(boat, k);
      set_stamp(bad, static_cast<long long>(k) * 125000000LL - 62500000LL);
      if (next == kNanPosition) {
        bad.px = std::nan("");
      } else {
        bad.qx = bad.qy = bad.qz = 0.0;
        bad.qw = 0.5;
      }
      n.publish_odom(bad);
      // A refused sample must not be answered.
      if (n.wait_cmd_vel(0.05))
        answers_to_bad_odometry += static_cast<int>(n.take_cmd_vel().size());
    } else {
      PathMsg bad = line_path();
      if (next == kEmptyPath) bad.points.clear();
      if (next == kHugePath) {
        bad.points.resize(100000);
        for (std::size_t i = 0; i < bad.points.size(); ++i) {
          bad.points[i] = {0.0006 * static_cast<double>(i), 0.0};
        }
      }
      if (next == kOdomFramePath) bad.frame_id = "odom";
      n.publish_path(bad, 1);
    }
    static const char* const kNames[] = {"NaN position", "non-unit quaternion", "empty Path",
                                         "100000-pose Path", "Path in frame odom"};
    std::printf("[ros2] bad input: %s before odometry %ld\n", kNames[next], k);
    ++next;
    next_at = k + 16;
    last_sent = Clock::now();
  };
  Boat boat;
  boat.cy = -kCurrent;
  Flight f = fly(*node, server, boat, 1200, hook);
  write_csv(f, dir / "flight.csv");
  ASSERT_FALSE(f.failed);
  EXPECT_EQ(next, kDone) << "not every bad message was sent";
  EXPECT_EQ(answers_to_bad_odometry, 0);
  EXPECT_LT(huge_path_ack_wait, 15.0) << "the 100000-pose Path was never acknowledged";

  // Statuses from after the last sample (about one a second): without
  // odometry the vehicle goes stale, which changes its level, not its
  // counters or its mission.
  const Clock::time_point end = Clock::now();
  const std::size_t had = f.diagnostics.size();
  while (seconds_since(end) < 3.0 && f.diagnostics.size() < had + 2) {
    collect_diagnostics(*node, f, end);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(f.diagnostics.empty()) << "no /diagnostics with status '" << kVehicleStatus << "'";
  const std::string rejected = last_value(f.diagnostics, "rejected_messages");
  const std::string mission = last_value(f.diagnostics, "mission_id");
  const std::string problem = last_value(f.diagnostics, "last_problem");
  std::printf(
      "[ros2] bad input, %s server: %zu statuses; rejected_messages %ld -> %s, "
      "mission_id %s, last_problem '%s'\n",
      name_of(server_vendor), f.diagnostics.size(), baseline, rejected.c_str(), mission.c_str(),
      problem.c_str());
  ASSERT_FALSE(rejected.empty()) << "no rejected_messages key";
  EXPECT_GE(std::stol(rejected) - baseline, 5L) << "baseline " << baseline;
  EXPECT_EQ(mission, "1") << "a bad Path replaced the mission";

  const Judgement j = judge(f);
  expect_flown(f, j,
               std::string("bad input, cyclone client, ") + name_of(server_vendor) + " server");
  EXPECT_LE(std::abs(j.final_y), kOnLine);

  node.reset();
  EXPECT_EQ(server.process.stop(), 0);
  const std::string log = test::file_text(server.log);
  EXPECT_GE(count_of(log, "Odometry.pose.pose.position.x"), 1) << log;
  EXPECT_GE(count_of(log, "Odometry.pose.pose.orientation"), 1) << log;
  EXPECT_GE(count_of(log, "Path.poses"), 2) << "the empty and the 100000-pose Path\n" << log;
  EXPECT_GE(count_of(log, "Path.header.frame_id"), 1) << log;
}

INSTANTIATE_TEST_SUITE_P(Ros2Node, Ros2NodeBadInput,
                         testing::Values(Vendor::kCyclone, Vendor::kFastDds), server_name);

// ------------------------------------------------- the harness itself

class Ros2NodeHarness : public testing::TestWithParam<Vendor> {};

// The two plain participants talk to each other across vendors with the
// server's QoS on the other side: the latched Path to a late joiner, best-
// effort odometry, cmd_vel and /diagnostics, every field intact. Proves the
// types and QoS of the harness apart from guidance_server.
TEST_P(Ros2NodeHarness, PlainParticipantsTalkAcrossVendors) {
  const Vendor vehicle_vendor = GetParam();
  const Vendor server_vendor =
      vehicle_vendor == Vendor::kCyclone ? Vendor::kFastDds : Vendor::kCyclone;
  const int domain = 156 + static_cast<int>(vehicle_vendor);
  NodeOptions vehicle_options;
  vehicle_options.odom_reliable = vehicle_vendor == Vendor::kCyclone;
  std::unique_ptr<Node> vehicle = make_node(vehicle_vendor, domain, vehicle_options);
  PathMsg path = line_path();
  path.sec = 7;
  path.nanosec = 125;
  vehicle->publish_path(path, 0);
  NodeOptions stand_in_options;
  stand_in_options.vehicle = false;
  stand_in_options.server_stand_in = true;
  std::unique_ptr<Node> stand_in = make_node(server_vendor, domain, stand_in_options);

  const Clock::time_point start = Clock::now();
  std::vector<PathMsg> paths;
  std::vector<OdomMsg> odoms;
  Boat boat;
  boat.psi = 0.75;
  const OdomMsg odom = odom_of(boat, 13);
  while ((paths.empty() || odoms.empty()) && seconds_since(start) < 15.0) {
    vehicle->publish_odom(odom);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (PathMsg& p : stand_in->take_paths()) paths.push_back(std::move(p));
    for (OdomMsg& o : stand_in->take_odoms()) odoms.push_back(std::move(o));
  }
  ASSERT_FALSE(paths.empty()) << "the latched Path did not reach the late joiner";
  ASSERT_FALSE(odoms.empty());
  EXPECT_EQ(paths.back().frame_id, "map");
  EXPECT_EQ(paths.back().sec, 7);
  EXPECT_EQ(paths.back().nanosec, 125u);
  ASSERT_EQ(paths.back().points.size(), 2u);
  EXPECT_EQ(paths.back().points[1][0], kLineEnd);
  const OdomMsg& o = odoms.back();
  EXPECT_EQ(o.sec, 1);
  EXPECT_EQ(o.nanosec, 625000000u);
  EXPECT_EQ(o.frame_id, "map");
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_EQ(o.py, kStartY);
  EXPECT_NEAR(std::atan2(2.0 * o.qw * o.qz, 1.0 - 2.0 * o.qz * o.qz), 0.75, 1e-12);
  EXPECT_EQ(o.u, kU);

  std::vector<TwistMsg> twists;
  std::vector<DiagArray> arrays;
  const DiagArray sent = {
      {0, "guidance_server", "", "", {{"published", "3"}}},
      {1, kVehicleStatus, "stale", "asv1", {{"mission_id", "1"}, {"rejected_messages", "5"}}}};
  while ((twists.empty() || arrays.empty()) && seconds_since(start) < 30.0) {
    stand_in->publish_cmd_vel({kU, 0.0, 0.0, 0.0, 0.0, -0.25});
    stand_in->publish_diagnostics(sent);
    vehicle->wait_cmd_vel(0.05);
    for (const TwistMsg& t : vehicle->take_cmd_vel()) twists.push_back(t);
    for (DiagArray& a : vehicle->take_diagnostics()) arrays.push_back(std::move(a));
  }
  ASSERT_FALSE(twists.empty());
  ASSERT_FALSE(arrays.empty());
  EXPECT_EQ(twists.back().lx, kU);
  EXPECT_EQ(twists.back().az, -0.25);
  ASSERT_EQ(arrays.back().size(), 2u);
  EXPECT_EQ(arrays.back()[1].name, kVehicleStatus);
  EXPECT_EQ(arrays.back()[1].level, 1);
  EXPECT_EQ(arrays.back()[1].hardware_id, "asv1");
  EXPECT_EQ(arrays.back()[1].values.at("rejected_messages"), "5");
  EXPECT_EQ(vehicle->cmd_vel_writers(), 1);
  std::printf("[ros2] harness %s vehicle -> %s stand-in: talking after %.2f s\n",
              name_of(vehicle_vendor), name_of(server_vendor), seconds_since(start));
}

INSTANTIATE_TEST_SUITE_P(Ros2Node, Ros2NodeHarness,
                         testing::Values(Vendor::kCyclone, Vendor::kFastDds), vehicle_name);

}  // namespace
}  // namespace mpcg::ros2_test
