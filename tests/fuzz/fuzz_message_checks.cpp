// Every incoming message type through the bound checks of services/dds and
// the semantic checks of services/checks. A rejection must be an InputError
// naming a field; what passes must be what the checks promise (finite,
// within the limits, a mission with a usable path, settings mpc::validate
// accepts and that convert back unchanged).
#include <cmath>
#include <string>

#include "fuzz_util.hpp"
#include "mpcg/checks/message_checks.hpp"
#include "mpcg/dds/validate.hpp"
#include "mpcg/path/line.hpp"

namespace {

using namespace mpcg;
using fuzz::accepts;
using fuzz::expect;

bool finite_within(double value, double limit) {
  return std::isfinite(value) && std::abs(value) <= limit;
}

void nav_state(FuzzedDataProvider& in) {
  const msg::NavState nav = fuzz::nav_state(in);
  accepts("validate_bounds(NavState)", [&] { dds::validate_bounds(nav); });
  const checks::NavLimits limits;
  if (!accepts("check(NavState)", [&] { checks::check(nav, limits); })) return;
  expect(!nav.vehicle_id.empty(), "accepted NavState without vehicle_id");
  expect(finite_within(nav.x, limits.max_abs_position) &&
             finite_within(nav.y, limits.max_abs_position) &&
             finite_within(nav.psi, limits.max_abs_heading) &&
             finite_within(nav.u, limits.max_abs_surge) &&
             finite_within(nav.r, limits.max_abs_yaw_rate) &&
             finite_within(nav.depth, limits.max_depth),
         "accepted NavState with a field out of its limits");
  expect(nav.quality > 0.0 && nav.quality <= 1.0, "accepted NavState with quality outside (0, 1]");
}

void mission(FuzzedDataProvider& in) {
  const msg::Mission m = fuzz::mission(in);
  accepts("validate_bounds(Mission)", [&] { dds::validate_bounds(m); });
  const bool checked = accepts("check(Mission)", [&] { checks::check(m); });
  std::vector<path::Point> points;
  const bool converted =
      accepts("mission_waypoints", [&] { points = checks::mission_waypoints(m); });
  expect(checked == converted, "check(Mission) and mission_waypoints disagree");
  if (!converted) return;
  expect(m.surge_speed > 0.0 && std::isfinite(m.surge_speed), "accepted a bad surge_speed");
  expect(points.size() >= 2, "accepted a mission with fewer than two waypoints");
  for (const path::Point& p : points)
    expect(std::isfinite(p.x) && std::isfinite(p.y), "accepted a non-finite waypoint");
  std::vector<path::Line> lines;
  expect(accepts("lines_from_waypoints", [&] { lines = path::lines_from_waypoints(points); }),
         "accepted mission's waypoints make no lines");
  for (const path::Line& line : lines) {
    // What guidance divides by and measures along: must be a real segment.
    expect(std::isfinite(line.length()) && line.length() > 0.0 && std::isfinite(line.heading()),
           "accepted mission has a line of length " + std::to_string(line.length()));
  }
}

void guidance_config(FuzzedDataProvider& in) {
  const msg::GuidanceConfig c = fuzz::guidance_config(in);
  const double U = fuzz::positive_number(in, 2.0);
  accepts("validate_bounds(GuidanceConfig)", [&] { dds::validate_bounds(c); });
  mpc::MpcSettings settings;
  if (!accepts("to_mpc_settings", [&] { settings = checks::to_mpc_settings(c, {}, U); })) return;
  expect(accepts("mpc::validate", [&] { mpc::validate(settings); }),
         "to_mpc_settings returned settings mpc::validate rejects");
  msg::GuidanceConfig back = checks::to_guidance_config(settings);
  back.vehicle_id = c.vehicle_id;
  back.config_id = c.config_id;
  // Enums out of range map to a valid value on the way in; compare the rest.
  back.horizon_mode = c.horizon_mode;
  back.model = c.model;
  expect(back == c, "to_guidance_config(to_mpc_settings(c)) differs from c");
}

void yaw_rate_reference(FuzzedDataProvider& in) {
  const msg::YawRateReference r = fuzz::yaw_rate_reference(in);
  const double r_max = in.ConsumeBool() ? 0.0 : fuzz::positive_number(in, 1.0);
  accepts("validate_bounds(YawRateReference)", [&] { dds::validate_bounds(r); });
  if (!accepts("check(YawRateReference)", [&] { checks::check(r, r_max); })) return;
  expect(std::isfinite(r.r_ref) && std::isfinite(r.psi_ref), "accepted a non-finite reference");
  expect(std::isfinite(r.u_ref) && r.u_ref >= 0.0, "accepted a bad u_ref");
  if (r_max > 0.0 && std::isfinite(r_max))
    expect(std::abs(r.r_ref) <= r_max * (1.0 + 1e-9), "accepted |r_ref| > r_max");
}

void actuator_command(FuzzedDataProvider& in) {
  const msg::ActuatorCommand c = fuzz::actuator_command(in);
  accepts("validate_bounds(ActuatorCommand)", [&] { dds::validate_bounds(c); });
  if (!accepts("check(ActuatorCommand)", [&] { checks::check(c); })) return;
  expect(std::isfinite(c.surge_speed) && std::isfinite(c.yaw_rate) &&
             std::isfinite(c.surge_force) && std::isfinite(c.yaw_torque),
         "accepted a non-finite ActuatorCommand");
}

void status(FuzzedDataProvider& in) {
  const msg::Status s = fuzz::status(in);
  accepts("validate_bounds(Status)", [&] { dds::validate_bounds(s); });
}

// Time::from_seconds, which the processes use on every stamp they write.
void time_conversion(FuzzedDataProvider& in) {
  const double seconds = in.ConsumeFloatingPointInRange<double>(-1e9, 1e9);
  const msg::Time t = msg::Time::from_seconds(seconds);
  expect(t.nanosec < 1000000000u, "from_seconds gave nanosec >= 1e9");
  expect(std::abs(t.seconds() - seconds) <= 1e-6, "from_seconds does not round-trip");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange<int>(0, 6)) {
    case 0:
      nav_state(in);
      break;
    case 1:
      mission(in);
      break;
    case 2:
      guidance_config(in);
      break;
    case 3:
      yaw_rate_reference(in);
      break;
    case 4:
      actuator_command(in);
      break;
    case 5:
      status(in);
      break;
    default:
      time_conversion(in);
  }
  return 0;
}
