// Issue 17 items 1 and 7: every numeric field of GuidanceConfig and Mission
// has a physical range, checked before use, with the field named; and the
// bounds are the ones the command line and YAML use (mpcg::ranges, shown by
// the scenario table), not a second copy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/common/range.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "support/field_of.hpp"

namespace mpcg::checks {
namespace {

using test::field_of;

msg::GuidanceConfig config_for_a() {
  msg::GuidanceConfig c;
  c.vehicle_id = "a";
  return c;
}

msg::Mission mission_for_a() {
  msg::Mission m;
  m.vehicle_id = "a";
  m.waypoints = {{0, 0}, {500, 0}};
  m.surge_speed = 1.0;
  return m;
}

/// What the check says of `config`: "" if accepted, else the InputError's text.
std::string verdict(const msg::GuidanceConfig& config) {
  try {
    to_mpc_settings(config, mpc::MpcSettings{}, 1.0);
    to_estimator_settings(config);
    return "";
  } catch (const InputError& error) {
    return error.what();
  }
}

std::string verdict(const msg::Mission& mission) {
  try {
    check(mission);
    return "";
  } catch (const InputError& error) {
    return error.what();
  }
}

/// One numeric field of a message: its name on the wire, how to set it, and
/// the range it must keep (the one mpcg::ranges gives the same quantity).
template <class Message>
struct Field {
  std::string name;
  std::function<void(Message&, double)> set;
  Range range;
  bool integer = false;
};

template <class Message>
void expect_bounded(const Field<Message>& field, const Message& base) {
  SCOPED_TRACE(field.name);
  const double step = field.integer ? 1.0 : 0.0;
  // Just outside each end, and the values of the issue's attack.
  const double above_high =
      field.integer ? field.range.high + step : field.range.high * (1.0 + 1e-6) + 1e-9;
  const double below_low = field.integer ? field.range.low - step
                           : field.range.low_open
                               ? field.range.low
                               : field.range.low - 1e-6 * (1.0 + std::abs(field.range.low));
  for (const double bad : {above_high, below_low, 1e300, -1e300}) {
    Message m = base;
    field.set(m, bad);
    const std::string what = verdict(m);
    // Named by the field, with the range the command line has.
    EXPECT_EQ(what.rfind(field.name + ": ", 0), 0u) << bad << " -> '" << what << "'";
    EXPECT_NE(what.find(field.range.text()), std::string::npos) << bad << " -> '" << what << "'";
  }
  for (const double good :
       {field.range.high, field.range.low_open ? field.range.high / 2 : field.range.low}) {
    Message m = base;
    field.set(m, good);
    EXPECT_EQ(verdict(m), "") << good;
  }
}

#define SET(member) [](auto& m, double v) { m.member = static_cast<decltype(m.member)>(v); }

TEST(TopicRanges, EveryGuidanceConfigNumberIsBoundedAndNamed) {
  msg::GuidanceConfig base = config_for_a();
  // Small enough that every factor of the NLP's size may reach its own high.
  base.Nsteps = 2;
  base.collocation_degree = 1;
  base.elements_per_interval = 1;
  const std::vector<Field<msg::GuidanceConfig>> fields = {
      {"GuidanceConfig.Tp", SET(Tp), ranges::kHorizon},
      {"GuidanceConfig.Nsteps", SET(Nsteps), ranges::kIntervals, true},
      {"GuidanceConfig.Ts", SET(Ts), ranges::kSampleTime},
      {"GuidanceConfig.Kd", SET(Kd), ranges::kWeight},
      {"GuidanceConfig.Kbeta", SET(Kbeta), ranges::kWeight},
      {"GuidanceConfig.Kdint", SET(Kdint), ranges::kWeight},
      {"GuidanceConfig.r_max", SET(r_max), ranges::kYawRateBound},
      {"GuidanceConfig.beta_bound", SET(beta_bound), ranges::kHeadingErrorBound},
      {"GuidanceConfig.nu_hat", SET(nu_hat), ranges::kCurrentSpeed},
      {"GuidanceConfig.d_int_zone", SET(d_int_zone), ranges::kDintZone},
      {"GuidanceConfig.collocation_degree", SET(collocation_degree), ranges::kCollocationDegree,
       true},
      {"GuidanceConfig.elements_per_interval", SET(elements_per_interval),
       ranges::kElementsPerInterval, true},
      {"GuidanceConfig.max_solve_time", SET(max_solve_time), ranges::kSolveTime},
      {"GuidanceConfig.tol", SET(tol), ranges::kTolerance},
      {"GuidanceConfig.acceptable_tol", SET(acceptable_tol), ranges::kTolerance},
      {"GuidanceConfig.max_iter", SET(max_iter), ranges::kIterations, true},
  };
  for (const auto& field : fields) expect_bounded(field, base);
}

TEST(TopicRanges, EveryEstimatorNumberIsBoundedAndNamed) {
  msg::GuidanceConfig base = config_for_a();
  base.current_estimation = true;
  // The valid sigma may reach its own high only below a prior that high.
  base.current_estimator.initial_current_sigma = ranges::kCurrentSigma.high;
  const std::string p = "GuidanceConfig.current_estimator.";
  const std::vector<Field<msg::GuidanceConfig>> fields = {
      {p + "position_noise", SET(current_estimator.position_noise), ranges::kPositionNoise},
      {p + "current_noise", SET(current_estimator.current_noise), ranges::kCurrentNoise},
      {p + "gate", SET(current_estimator.gate), ranges::kGate},
      {p + "max_consecutive_rejections", SET(current_estimator.max_consecutive_rejections),
       ranges::kMaxRejections, true},
      {p + "fix_sigma", SET(current_estimator.fix_sigma), ranges::kFixSigma},
      {p + "max_gap", SET(current_estimator.max_gap), ranges::kMaxGap},
      {p + "min_samples", SET(current_estimator.min_samples), ranges::kMinSamples, true},
      {p + "valid_sigma", SET(current_estimator.valid_sigma), ranges::kCurrentSigma},
  };
  for (const auto& field : fields) expect_bounded(field, base);
  // The prior's own range, with a valid sigma below its low end.
  base.current_estimator.valid_sigma = 1e-6;
  expect_bounded<msg::GuidanceConfig>(
      {p + "initial_current_sigma", SET(current_estimator.initial_current_sigma),
       ranges::kCurrentSigma},
      base);
}

TEST(TopicRanges, EveryMissionNumberIsBoundedAndNamed) {
  const std::vector<Field<msg::Mission>> fields = {
      {"Mission.surge_speed", SET(surge_speed), ranges::kSurgeSpeed},
      {"Mission.switch_distance", SET(switch_distance), ranges::kSwitchDistance},
  };
  for (const auto& field : fields) expect_bounded(field, mission_for_a());
  // A radius needs legs long enough for its arcs: one square of 5 km sides.
  msg::Mission square = mission_for_a();
  square.waypoints = {{0, 0}, {5000, 0}, {5000, 5000}, {0, 5000}};
  expect_bounded<msg::Mission>({"Mission.turn_radius", SET(turn_radius), ranges::kTurnRadius},
                               square);
  expect_bounded<msg::Mission>({"Mission.waypoints[1].x", SET(waypoints[1].x), ranges::kPosition},
                               mission_for_a());
}

// The issue's attack values, one by one, with the messages an operator reads.
TEST(TopicRanges, TheIssuesValuesAreRefusedWithTheRangeInTheMessage) {
  msg::GuidanceConfig tp = config_for_a();
  tp.Tp = 1e300;
  EXPECT_EQ(verdict(tp), "GuidanceConfig.Tp: must be in [0.1, 300] s, got 1e+300");
  tp.Tp = 1e-300;
  EXPECT_EQ(verdict(tp), "GuidanceConfig.Tp: must be in [0.1, 300] s, got 1e-300");
  msg::GuidanceConfig r = config_for_a();
  r.r_max = 3.0;  // 172 deg/s: the server published 23.8 deg/s with it
  EXPECT_EQ(verdict(r), "GuidanceConfig.r_max: must be in (0, 1.570796327] rad/s, got 3");
  r.r_max = 1e300;
  EXPECT_EQ(verdict(r), "GuidanceConfig.r_max: must be in (0, 1.570796327] rad/s, got 1e+300");
  msg::Mission surge = mission_for_a();
  surge.surge_speed = 1e300;
  EXPECT_EQ(verdict(surge), "Mission.surge_speed: must be in (0, 10] m/s, got 1e+300");
  msg::Mission sw = mission_for_a();
  sw.switch_distance = 1e300;
  EXPECT_EQ(verdict(sw), "Mission.switch_distance: must be in [0, 1000] m, got 1e+300");
}

// The NLP's size is bounded as a whole: each factor within its range is not
// enough (200 intervals * 100 elements * 5 points = 100000 collocation points).
TEST(TopicRanges, TheNlpSizeIsBoundedAsAWhole) {
  msg::GuidanceConfig c = config_for_a();
  c.Nsteps = 200;
  c.elements_per_interval = 100;
  c.collocation_degree = 5;
  EXPECT_EQ(verdict(c).rfind("GuidanceConfig.elements_per_interval: ", 0), 0u) << verdict(c);
  EXPECT_NE(verdict(c).find("= 100000"), std::string::npos) << verdict(c);
  c.elements_per_interval = 2;  // 200 * 2 * 5 = 2000: the bound itself
  EXPECT_EQ(verdict(c), "");
  c.elements_per_interval = 3;  // 3000
  EXPECT_EQ(verdict(c).rfind("GuidanceConfig.elements_per_interval: ", 0), 0u) << verdict(c);
}

// One source: the command line's table shows, for each key a topic carries
// too, the very range the topic check applies (rmax-deg in degrees).
TEST(TopicRanges, TheScenarioTableShowsTheTopicsRanges) {
  const std::vector<std::pair<std::string, Range>> shared = {
      {"Tp", ranges::kHorizon},
      {"Nsteps", ranges::kIntervals},
      {"Ts", ranges::kSampleTime},
      {"Kd", ranges::kWeight},
      {"U", ranges::kSurgeSpeed},
      {"rmax-deg", ranges::kYawRateBound.degrees()},
      {"nu-hat", ranges::kCurrentSpeed},
      {"d-int-zone", ranges::kDintZone},
      {"collocation-degree", ranges::kCollocationDegree},
      {"elements-per-interval", ranges::kElementsPerInterval},
      {"tol", ranges::kTolerance},
      {"max-iter", ranges::kIterations},
      {"max-solve-time", ranges::kSolveTime},
      {"switch-distance", ranges::kSwitchDistance},
      {"turn-radius", ranges::kTurnRadius},
      {"duration", ranges::kDuration},
      {"current-estimator-fix-sigma", ranges::kFixSigma},
      {"current-estimator-gate", ranges::kGate},
      {"current-estimator-max-gap", ranges::kMaxGap},
      {"current-estimator-min-samples", ranges::kMinSamples},
      {"current-estimator-valid-sigma", ranges::kCurrentSigma},
  };
  for (const auto& [key, range] : shared) {
    SCOPED_TRACE(key);
    const scenarios::SettingSpec* spec = nullptr;
    for (const auto& s : scenarios::scenario_settings()) {
      if (s.key == key) spec = &s;
    }
    ASSERT_NE(spec, nullptr);
    ASSERT_TRUE(spec->range.has_value());
    EXPECT_EQ(spec->range->text(), range.text());
    EXPECT_NE(spec->help.find(range.text()), std::string::npos) << spec->help;
  }
  // A key given in degrees keeps its end exactly after the conversion.
  const auto& rmax =
      *std::find_if(scenarios::scenario_settings().begin(), scenarios::scenario_settings().end(),
                    [](const auto& s) { return s.key == "rmax-deg"; });
  scenarios::Scenario scenario = scenarios::preset_scenario();
  rmax.apply(scenario, "90");
  EXPECT_NO_THROW(scenarios::check_ranges(scenario));
  rmax.apply(scenario, "90.001");
  EXPECT_EQ(field_of([&] { scenarios::check_ranges(scenario); }), "rmax-deg");
}

#undef SET

}  // namespace
}  // namespace mpcg::checks
