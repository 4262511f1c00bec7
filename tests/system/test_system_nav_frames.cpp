// guidance_server with a navigation that reports latitude/longitude and
// compass headings (--nav-frame geodetic --heading compass --datum ...)
// steers like one fed the same states in the local frame: the same
// cross-track error and heading error, and the yaw-rate reference with the
// compass's sign (clockwise positive). Fixed DDS domains 227 and 231.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "mpcg/common/angles.hpp"
#include "mpcg/process/process_options.hpp"
#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

using namespace std::chrono_literals;

constexpr double kA = 6378137.0;            // WGS84 semi-major axis, m
constexpr double kF = 1.0 / 298.257223563;  // flattening
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kLat0 = 45.0, kLon0 = 13.0;

/// A Cyclone guidance_server in lock-step on `domain` with `flags`, and a
/// client on `vendor` that sends one NavState at a time and waits for its
/// reference (as vehicle_sim does in lock-step). (Two Fast DDS participants
/// of one process on two domains would get the same participant id.)
struct Server {
  Server(int domain, const fs::path& dir, const std::string& name, dds::Vendor vendor,
         const std::vector<std::string>& flags)
      : process(name, with_dds(args(flags), domain), (dir / (name + ".log")).string()),
        participant(dds::make_participant(vendor, domain, lockstep_options())),
        missions(participant->create_writer<msg::Mission>()),
        navs(participant->create_writer<msg::NavState>(
            process::stream_qos(*participant, dds::MessageType::kNavState, true))),
        refs(participant->create_reader<msg::YawRateReference>(
            process::stream_qos(*participant, dds::MessageType::kYawRateReference, true))) {
    missions.write(line_mission("asv-1", {{0, 0}, {50, 0}}));
  }

  /// As the lock-step processes: no deadlines (the server offers none).
  static dds::ParticipantOptions lockstep_options() {
    dds::ParticipantOptions options;
    options.timing.deadline_periods = 0.0;
    return options;
  }

  static std::vector<std::string> args(const std::vector<std::string>& flags) {
    std::vector<std::string> argv{bin("guidance_server"), "--lockstep"};
    argv.insert(argv.end(), flags.begin(), flags.end());
    return argv;
  }

  /// The reference of mission 1 answering `nav` (resent until it comes).
  std::optional<msg::YawRateReference> answer(const msg::NavState& nav) {
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline) {
      navs.write(nav);
      if (refs.wait_for_data(50ms)) {
        for (const msg::YawRateReference& ref : refs.take()) {
          if (ref.seq == nav.seq && ref.mission_id == 1) return ref;
        }
      }
    }
    return std::nullopt;
  }

  process::ChildProcess process;
  std::shared_ptr<dds::Participant> participant;
  dds::Writer<msg::Mission> missions;
  dds::Writer<msg::NavState> navs;
  dds::Reader<msg::YawRateReference> refs;
};

/// Local (east, north) as latitude and longitude by the radii of curvature
/// at the datum (the small-offset formula: within micrometres at 3 m).
std::pair<double, double> to_geodetic(double east, double north) {
  const double s = std::sin(deg_to_rad(kLat0));
  const double m = kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);
  return {kLat0 + rad_to_deg(north / m),
          kLon0 + rad_to_deg(east / (n * std::cos(deg_to_rad(kLat0))))};
}

TEST(NavFramesOverDds, GeodeticPositionsAndCompassHeadingsSteerLikeTheLocalFrame) {
  const fs::path dir = scratch("nav-frames");
  Server local(227, dir, "local", dds::Vendor::kCyclone, {});
  Server geo(231, dir, "geodetic", dds::Vendor::kFastDds,
             {"--nav-frame", "geodetic", "--heading", "compass", "--datum", "45,13"});
  double largest = 0.0, worst_d = 0.0, worst_r = 0.0;
  int inside_bound = 0;  // references the bound did not clamp: they carry the states' numbers
  for (std::uint64_t k = 0; k < 12; ++k) {
    // 0.4 m left of the line along east and closing, heading a little
    // right of it, turning right at 0.08 rad/s: the MPC's references run
    // from the bound through zero to the other side.
    msg::NavState nav;
    nav.vehicle_id = "asv-1";
    nav.seq = k;
    nav.stamp = {static_cast<std::int64_t>(100 + k / 8),
                 static_cast<std::uint32_t>(k % 8) * 125000000u};
    nav.x = 1.0 + 0.06 * static_cast<double>(k);
    nav.y = 0.4 - 0.02 * static_cast<double>(k);
    nav.psi = -0.05 - 0.01 * static_cast<double>(k);
    nav.r = -0.08;
    nav.u = 0.5;
    msg::NavState geodetic = nav;
    std::tie(geodetic.x, geodetic.y) = to_geodetic(nav.x, nav.y);
    geodetic.psi = kPi / 2 - nav.psi;  // clockwise from north
    geodetic.r = -nav.r;               // clockwise positive

    const auto a = local.answer(nav);
    const auto b = geo.answer(geodetic);
    ASSERT_TRUE(a && b) << "seq " << k << file_text(dir / "local.log")
                        << file_text(dir / "geodetic.log");
    EXPECT_NEAR(b->d, a->d, 1e-4) << "seq " << k;
    EXPECT_NEAR(b->beta, a->beta, 1e-4) << "seq " << k;
    EXPECT_NEAR(b->r_ref, -a->r_ref, 1e-4) << "seq " << k;
    EXPECT_EQ(b->solver_status, a->solver_status) << "seq " << k;
    if (std::abs(a->r_ref) > 0.01 && std::abs(a->r_ref) < 0.9 * kRmax) ++inside_bound;
    largest = std::max(largest, std::abs(a->r_ref));
    worst_d = std::max(worst_d, std::abs(b->d - a->d));
    worst_r = std::max(worst_r, std::abs(b->r_ref + a->r_ref));
  }
  std::printf("largest |r_ref| %.4f rad/s; worst |d difference| %.2e m, |r_ref sum| %.2e rad/s\n",
              largest, worst_d, worst_r);
  // The references are real steering, not zeros that any sign would match.
  EXPECT_GT(largest, 0.05);
  EXPECT_GE(inside_bound, 6);
  EXPECT_EQ(local.process.stop(), 0);
  EXPECT_EQ(geo.process.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(NavFramesOverDds, GeodeticWithoutADatumExitsTwoNamingIt) {
  const fs::path dir = scratch("nav-frames-refused");
  const int status =
      run("refused", {bin("guidance_server"), "--domain", "227", "--nav-frame", "geodetic"},
          dir / "refused.log", std::chrono::seconds(30));
  EXPECT_EQ(status, 2);
  EXPECT_NE(file_text(dir / "refused.log").find("datum: geodetic positions need"),
            std::string::npos)
      << file_text(dir / "refused.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
