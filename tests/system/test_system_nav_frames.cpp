// guidance_server with a navigation that reports latitude/longitude and
// compass headings (--nav-frame geodetic --heading compass --datum ...)
// steers like one fed the same states in the local frame: the same
// cross-track error and heading error, and the yaw-rate reference with the
// compass's sign (clockwise positive). Fixed DDS domains 78 and 79.
#include <chrono>
#include <cmath>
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
/// Fast DDS client that sends one NavState at a time and waits for its
/// reference (as vehicle_sim does in lock-step).
struct Server {
  Server(int domain, const fs::path& dir, const std::string& name,
         const std::vector<std::string>& flags)
      : process(name, with_dds(args(flags), domain), (dir / (name + ".log")).string()),
        participant(dds::make_participant(dds::Vendor::kFastDds, domain)),
        missions(participant->create_writer<msg::Mission>()),
        navs(participant->create_writer<msg::NavState>(
            process::stream_qos(*participant, dds::MessageType::kNavState, true))),
        refs(participant->create_reader<msg::YawRateReference>(
            process::stream_qos(*participant, dds::MessageType::kYawRateReference, true))) {
    missions.write(line_mission("asv-1", {{0, 0}, {50, 0}}));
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
  Server local(78, dir, "local", {});
  Server geo(79, dir, "geodetic",
             {"--nav-frame", "geodetic", "--heading", "compass", "--datum", "45,13"});
  double largest = 0.0;
  for (std::uint64_t k = 0; k < 12; ++k) {
    // 3 m left of the line along east, heading 0.3 rad left of it, turning
    // right at 0.08 rad/s: the MPC steers back.
    msg::NavState nav;
    nav.vehicle_id = "asv-1";
    nav.seq = k;
    nav.stamp = {static_cast<std::int64_t>(100 + k / 8),
                 static_cast<std::uint32_t>(k % 8) * 125000000u};
    nav.x = 1.0 + 0.06 * static_cast<double>(k);
    nav.y = 3.0 - 0.02 * static_cast<double>(k);
    nav.psi = 0.3 - 0.01 * static_cast<double>(k);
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
    largest = std::max(largest, std::abs(a->r_ref));
  }
  // The references are real steering, not zeros that any sign would match.
  EXPECT_GT(largest, 0.05);
  EXPECT_EQ(local.process.stop(), 0);
  EXPECT_EQ(geo.process.stop(), 0);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(NavFramesOverDds, GeodeticWithoutADatumExitsTwoNamingIt) {
  const fs::path dir = scratch("nav-frames-refused");
  const int status =
      run("refused", {bin("guidance_server"), "--domain", "78", "--nav-frame", "geodetic"},
          dir / "refused.log", std::chrono::seconds(30));
  EXPECT_EQ(status, 2);
  EXPECT_NE(file_text(dir / "refused.log").find("datum: geodetic positions need"),
            std::string::npos)
      << file_text(dir / "refused.log");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg::system_test
