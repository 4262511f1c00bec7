// The turn radius and the current estimate from the wire to the files,
// without DDS: the checks of Mission.turn_radius and of the estimator
// settings a GuidanceConfig carries, the guidance service refusing them and
// keeping its mission, the estimate it hands the CurrentEstimate topic, and
// log.csv / summary.json with and without the estimate's columns.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "mpcg/checks/message_checks.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "support/fresh_directory.hpp"
#include "support/missions.hpp"

namespace mpcg {
namespace {

namespace fs = std::filesystem;

/// The field an InputError names, or "" if `f` does not throw one.
template <class F>
std::string field_refused(F&& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.field();
  }
  return "";
}

msg::Mission corner_mission(double turn_radius) {
  msg::Mission mission = test::line_mission("asv-1", {{0, 0}, {30, 0}, {30, 30}});
  mission.turn_radius = turn_radius;
  return mission;
}

TEST(MissionTurnRadius, BuildsTheArcsScenariosBuild) {
  const path::Path path = checks::mission_path(corner_mission(5.0));
  ASSERT_EQ(path.segments().size(), 3u);  // line, quarter circle, line
  EXPECT_TRUE(path.segments()[1].geometry.is_arc());
  EXPECT_DOUBLE_EQ(path.segments()[1].geometry.curvature(), 0.2);
  EXPECT_DOUBLE_EQ(path.length(), 25.0 + 0.5 * kPi * 5.0 + 25.0);
  EXPECT_EQ(checks::mission_path(corner_mission(0.0)).segments().size(), 2u);
}

TEST(MissionTurnRadius, BadRadiiNameTheField) {
  for (double radius : {-1.0, std::nan(""), std::numeric_limits<double>::infinity(), 31.0}) {
    EXPECT_EQ(field_refused([&] { checks::check(corner_mission(radius)); }), "Mission.turn_radius")
        << radius;
  }
  // 0.5 m/s + 0.2 m/s of current on 2 m arcs needs 0.35 rad/s.
  EXPECT_EQ(field_refused([] { path::require_flyable_turns("f", 2.0, 0.7, 0.3); }), "f");
  EXPECT_EQ(field_refused([] { path::require_flyable_turns("f", 2.0, 0.7, 0.35); }), "");
  EXPECT_EQ(field_refused([] { path::require_flyable_turns("f", 0.0, 0.7, 0.01); }), "");
}

TEST(EstimatorSettings, DefaultsAreTheNavigationDefaults) {
  msg::GuidanceConfig config;
  config.current_estimation = true;
  const navigation::CurrentEstimatorSettings settings = *checks::to_estimator_settings(config);
  const navigation::CurrentEstimatorSettings defaults;
  EXPECT_EQ(settings.filter.position_noise, defaults.filter.position_noise);
  EXPECT_EQ(settings.filter.current_noise, defaults.filter.current_noise);
  EXPECT_EQ(settings.filter.initial_current_sigma, defaults.filter.initial_current_sigma);
  EXPECT_EQ(settings.filter.gate, defaults.filter.gate);
  EXPECT_EQ(settings.filter.max_consecutive_rejections, defaults.filter.max_consecutive_rejections);
  EXPECT_EQ(settings.fix_sigma, defaults.fix_sigma);
  EXPECT_EQ(settings.max_gap, defaults.max_gap);
  EXPECT_EQ(settings.min_samples, defaults.min_samples);
  EXPECT_EQ(settings.valid_sigma, defaults.valid_sigma);
  config.current_estimation = false;
  EXPECT_FALSE(checks::to_estimator_settings(config).has_value());
}

TEST(EstimatorSettings, OutOfRangeNamesTheMessageField) {
  const auto refused = [](auto change) {
    msg::GuidanceConfig config;
    config.current_estimation = true;
    change(config.current_estimator);
    return field_refused([&] { checks::to_estimator_settings(config); });
  };
  using Config = msg::CurrentEstimatorConfig;
  EXPECT_EQ(refused([](Config& c) { c.gate = -1.0; }), "GuidanceConfig.current_estimator.gate");
  EXPECT_EQ(refused([](Config& c) { c.fix_sigma = 1e3; }),
            "GuidanceConfig.current_estimator.fix_sigma");
  EXPECT_EQ(refused([](Config& c) { c.max_gap = std::nan(""); }),
            "GuidanceConfig.current_estimator.max_gap");
  EXPECT_EQ(refused([](Config& c) { c.min_samples = 1; }),
            "GuidanceConfig.current_estimator.min_samples");
  EXPECT_EQ(refused([](Config& c) { c.valid_sigma = 0.9; }),
            "GuidanceConfig.current_estimator.valid_sigma");
}

msg::NavState nav_at(std::uint64_t seq, double x) {
  msg::NavState nav;
  nav.vehicle_id = "asv-1";
  nav.seq = seq;
  nav.stamp = msg::Time::from_seconds(0.125 * static_cast<double>(seq));
  nav.x = x;
  nav.u = 0.5;
  return nav;
}

TEST(GuidanceServiceArcs, RefusesAndCountsBadRadiiAndKeepsTheMission) {
  guidance_service::GuidanceService service;
  ASSERT_TRUE(service.on_mission(corner_mission(5.0)));
  for (double radius : {-1.0, 1.0, 40.0}) {
    msg::Mission bad = corner_mission(radius);
    bad.mission_id = 2;
    EXPECT_FALSE(service.on_mission(bad)) << radius;
  }
  EXPECT_EQ(service.vehicle_counters("asv-1").rejected, 3u);
  EXPECT_NE(service.counters().last_problem.find("Mission.turn_radius"), std::string::npos);
  const auto ref = service.on_nav_state(nav_at(0, 1.0), 0.0);
  ASSERT_TRUE(ref.has_value());
  EXPECT_EQ(ref->mission_id, 1u);
  EXPECT_EQ(ref->active_line, 0);
  // No estimation configured: no estimate to publish.
  EXPECT_FALSE(service.current_estimate("asv-1").has_value());
}

TEST(GuidanceServiceArcs, ResumesOnTheSegmentNearestTheVehicle) {
  // Line (0,0)-(25,0), the arc about (25,5), line (30,5)-(30,30).
  const std::pair<path::Point, std::int32_t> cases[] = {
      {{10.0, 0.5}, 0}, {{28.5, 1.5}, 1}, {{30.2, 20.0}, 2}};
  for (const auto& [position, segment] : cases) {
    guidance_service::GuidanceService service;
    ASSERT_TRUE(service.on_mission(corner_mission(5.0)));
    msg::NavState nav = nav_at(0, position.x);
    nav.y = position.y;
    nav.psi = segment == 2 ? 0.5 * kPi : 0.0;
    const auto ref = service.on_nav_state(nav, 0.0);
    ASSERT_TRUE(ref.has_value());
    EXPECT_EQ(ref->active_line, segment) << position.x << ", " << position.y;
  }
}

TEST(GuidanceServiceArcs, EstimatesTheCurrentWhenConfigured) {
  guidance_service::GuidanceService service;
  ASSERT_TRUE(service.on_mission(corner_mission(5.0)));
  msg::GuidanceConfig config;
  config.vehicle_id = "asv-1";
  config.current_estimation = true;
  config.current_estimator.gate = -1.0;
  EXPECT_FALSE(service.on_config(config));
  config.current_estimator = {};
  ASSERT_TRUE(service.on_config(config));
  // Heading along x at 0.5 m/s through the water, 0.55 m/s over the ground.
  for (std::uint64_t k = 0; k < 80; ++k) {
    ASSERT_TRUE(service.on_nav_state(nav_at(k, 1.0 + 0.55 * 0.125 * static_cast<double>(k)),
                                     0.125 * static_cast<double>(k)));
  }
  const auto estimate = service.current_estimate("asv-1");
  ASSERT_TRUE(estimate.has_value());
  EXPECT_EQ(estimate->seq, 79u);
  EXPECT_EQ(estimate->mission_id, 1u);
  EXPECT_NEAR(estimate->nu_x, 0.05, 0.01);
  EXPECT_NEAR(estimate->nu_y, 0.0, 0.01);
  EXPECT_EQ(estimate->samples, 80);
  EXPECT_TRUE(estimate->valid);
}

simulation::LogRow row_at(double t, std::optional<simulation::EstimateColumns> estimate) {
  simulation::LogRow row;
  row.t = t;
  row.solver_status = "solved";
  row.reference_source = "optimal";
  row.fix_x = row.fix_y = std::nan("");
  row.estimate = estimate;
  return row;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(EstimateLog, ColumnsOnlyWithAnEstimateAndReadBack) {
  const fs::path dir = test::fresh_directory("mpcg-estimate-log", "");
  simulation::RunResult plain;
  plain.log = {row_at(0.0, std::nullopt), row_at(0.125, std::nullopt)};
  simulation::write_log_csv(dir / "plain.csv", plain.log);
  std::string header;
  for (const char* column : simulation::log_columns())
    header += (header.empty() ? "" : ",") + std::string(column);
  EXPECT_EQ(first_line(dir / "plain.csv"), header);
  EXPECT_FALSE(simulation::summary_json({}, plain).contains("current_estimate"));
  EXPECT_FALSE(simulation::read_log_csv(dir / "plain.csv")[0].estimate.has_value());

  simulation::RunResult estimated;
  estimated.log = {row_at(0.0, std::nullopt),
                   row_at(0.125, simulation::EstimateColumns{0.1, -0.05, 0.04, 0.05, false, 2}),
                   row_at(0.25, simulation::EstimateColumns{0.11, -0.06, 0.02, 0.025, true, 3})};
  simulation::write_log_csv(dir / "estimated.csv", estimated.log);
  EXPECT_EQ(first_line(dir / "estimated.csv"),
            header + ",nu_x_hat,nu_y_hat,nu_x_sigma,nu_y_sigma,nu_valid,nu_samples");
  const std::vector<simulation::LogRow> back = simulation::read_log_csv(dir / "estimated.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_TRUE(std::isnan(back[0].estimate->nu_x));  // before the first estimate
  EXPECT_EQ(back[2].estimate->nu_y, -0.06);
  EXPECT_EQ(back[2].estimate->sigma_y, 0.025);
  EXPECT_TRUE(back[2].estimate->valid);
  EXPECT_EQ(back[2].estimate->samples, 3);
  const nlohmann::json summary = simulation::summary_json({}, estimated)["current_estimate"];
  EXPECT_EQ(summary["nu_x"].get<double>(), 0.11);
  EXPECT_EQ(summary["sigma_x"].get<double>(), 0.02);
  EXPECT_EQ(summary["first_valid_t"].get<double>(), 0.25);
  EXPECT_TRUE(summary["valid"].get<bool>());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mpcg
