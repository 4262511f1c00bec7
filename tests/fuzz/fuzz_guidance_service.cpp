// The guidance_server's message handling (GuidanceService) fed a fuzzed
// sequence of missions, configurations, NavStates and clock ticks, as the
// process's DDS loop would. The handlers must never throw (an exception
// would end the process), and every reference they return must be one the
// low-level controller accepts: finite, |r_ref| <= the vehicle's r_max,
// within the IDL bounds, answering the NavState it was asked for.
#include <cmath>
#include <map>
#include <string>

#include "fuzz_util.hpp"
#include "mpcg/checks/message_checks.hpp"
#include "mpcg/dds/validate.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"

namespace {

using namespace mpcg;
using fuzz::expect;

// How far inputs get (MPCG_FUZZ_STATS=1 prints them at exit): references
// by solver status, so a run shows it reaches the MPC and not only rejections.
struct Stats {
  std::map<std::string, long> counts;
  ~Stats() {
    if (std::getenv("MPCG_FUZZ_STATS") == nullptr) return;
    for (const auto& [what, n] : counts) std::fprintf(stderr, "stats: %s %ld\n", what.c_str(), n);
  }
} stats;

struct Harness {
  guidance_service::GuidanceService& service;
  guidance_service::GuidanceServiceOptions options;
  std::map<std::string, double> r_max;  // per vehicle, from its accepted configuration

  double bound(const std::string& id) const {
    const auto found = r_max.find(id);
    return found == r_max.end() ? options.mpc_defaults.r_max : found->second;
  }

  void check_reference(const msg::YawRateReference& ref) const {
    ++stats.counts[std::string("reference ") + msg::to_string(ref.solver_status) + " " +
                   guidance::to_string(ref.guidance_law)];
    const double limit = bound(ref.vehicle_id);
    expect(std::isfinite(ref.r_ref), "reference with r_ref " + std::to_string(ref.r_ref));
    expect(std::abs(ref.r_ref) <= limit,
           "reference |r_ref| = " + std::to_string(std::abs(ref.r_ref)) + " > r_max " +
               std::to_string(limit));
    expect(fuzz::accepts("validate_bounds(reference)", [&] { dds::validate_bounds(ref); }),
           "the service produced a reference the DDS bounds reject");
    expect(fuzz::accepts("check(reference)", [&] { checks::check(ref, limit); }),
           "the service produced a reference check(YawRateReference) rejects");
  }

  void mission(FuzzedDataProvider& in) {
    const msg::Mission m = fuzz::mission(in);
    if (!fuzz::delivered(m, [](const auto& x) { dds::validate_bounds(x); })) return;
    bool accepted = false;
    fuzz::no_throw("on_mission", [&] { accepted = service.on_mission(m); });
    const bool valid = fuzz::accepts("mission_waypoints", [&] { checks::mission_waypoints(m); });
    expect(accepted == valid, "on_mission and mission_waypoints disagree");
    ++stats.counts[accepted ? "mission accepted" : "mission rejected"];
  }

  void config(FuzzedDataProvider& in) {
    const msg::GuidanceConfig c = fuzz::guidance_config(in);
    if (!fuzz::delivered(c, [](const auto& x) { dds::validate_bounds(x); })) return;
    bool accepted = false;
    fuzz::no_throw("on_config", [&] { accepted = service.on_config(c); });
    if (accepted) r_max[c.vehicle_id] = c.r_max;
    ++stats.counts[accepted ? "config accepted" : "config rejected"];
  }

  void nav(FuzzedDataProvider& in, double now) {
    const msg::NavState nav = fuzz::nav_state(in);
    if (!fuzz::delivered(nav, [](const auto& x) { dds::validate_bounds(x); })) return;
    std::optional<msg::YawRateReference> ref;
    fuzz::no_throw("on_nav_state", [&] { ref = service.on_nav_state(nav, now); });
    if (!ref) return;
    expect(fuzz::accepts("check(NavState)", [&] { checks::check(nav, options.nav_limits); }),
           "the service answered a NavState check() rejects");
    expect(ref->vehicle_id == nav.vehicle_id && ref->seq == nav.seq && ref->stamp == nav.stamp,
           "the reference does not answer its NavState");
    check_reference(*ref);
  }

  void tick(double now) {
    std::vector<msg::YawRateReference> refs;
    fuzz::no_throw("stale_references", [&] { refs = service.stale_references(now); });
    for (const msg::YawRateReference& ref : refs) {
      expect(ref.r_ref == 0.0, "a stale reference must have r_ref = 0");
      check_reference(ref);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  guidance_service::GuidanceServiceOptions options;
  options.detect_stale = in.ConsumeBool();
  // Lock-step's budget: the same solves however slow the sanitised build is.
  if (in.ConsumeBool()) options.mpc_defaults.ipopt.max_solve_time = 2.0;
  guidance_service::GuidanceService service(options);
  Harness harness{service, options, {}};
  // Usually start with a valid mission for asv-1 (the 4-leg lawnmower), so
  // that most NavStates reach the guidance law instead of "no mission".
  if (in.ConsumeIntegralInRange<int>(0, 3) != 0) {
    msg::Mission m;
    m.vehicle_id = "asv-1";
    m.kind = msg::MissionKind::kLawnmower;
    m.lawnmower = {{0.0, 0.0}, 0.0, 20.0, 5.0, 4};
    m.surge_speed = 0.5;
    m.guidance_law = fuzz::enum_value(in, msg::GuidanceLaw::kLos);
    fuzz::expect(m.guidance_law > msg::GuidanceLaw::kLos || service.on_mission(m),
                 "the default lawnmower mission is rejected");
  }
  double now = 0.0;
  for (int op = 0; op < 24 && in.remaining_bytes() > 0; ++op) {
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
      case 0:
        harness.mission(in);
        break;
      case 1:
        harness.config(in);
        break;
      case 2:
        harness.nav(in, now);
        break;
      default:
        now += in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
        harness.tick(now);
    }
  }
  return 0;
}
