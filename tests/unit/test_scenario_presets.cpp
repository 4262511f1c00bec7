// Presets: where a scenario's guidance settings start from, and in which
// order a preset, a config file and the flags apply.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "support/field_of.hpp"
#include "support/scenario_flags.hpp"

namespace mpcg::scenarios {
namespace {

using test::field_of;

Scenario from_yaml(const std::string& text) {
  Scenario scenario = preset_scenario();
  apply_yaml_node(scenario, YAML::Load(text), "test.yaml");
  return scenario;
}

class TempYaml {
 public:
  explicit TempYaml(const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("mpcg-test-preset-" + std::to_string(::getpid()) + ".yaml")) {
    std::ofstream(path_) << text;
  }
  ~TempYaml() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(Preset, ThePaperPresetIsTheDefaultConstructedScenario) {
  const Scenario paper = preset_scenario(Preset::kPaper);
  const Scenario plain;
  EXPECT_EQ(paper.preset, Preset::kPaper);
  EXPECT_EQ(paper.mpc.Tp, plain.mpc.Tp);
  EXPECT_EQ(paper.mpc.Nsteps, plain.mpc.Nsteps);
  EXPECT_EQ(paper.mpc.Kd, plain.mpc.Kd);
  EXPECT_EQ(paper.mpc.Kbeta, plain.mpc.Kbeta);
  EXPECT_EQ(paper.mpc.Kdint, plain.mpc.Kdint);
  EXPECT_EQ(paper.mpc.model, plain.mpc.model);
  EXPECT_EQ(paper.mpc.d_int_zone, 0.0);  // no anti-windup
  EXPECT_FALSE(paper.mpc.path_model);
  EXPECT_FALSE(paper.current_estimation);
  EXPECT_EQ(paper.turn_radius, 0.0);
}

TEST(Preset, TheMissionPresetIsWhatACommandStartsFrom) {
  const Scenario mission = test::scenario_from_flags({});
  EXPECT_EQ(mission.preset, Preset::kMission);
  EXPECT_TRUE(mission.mpc.path_model);
  EXPECT_TRUE(mission.current_estimation);
  EXPECT_GT(mission.mpc.d_int_zone, 0.0);  // anti-windup on
  // The environment is the paper's scenario either way.
  EXPECT_EQ(mission.current.x, Scenario{}.current.x);
  EXPECT_EQ(mission.d0, Scenario{}.d0);
}

TEST(Preset, APresetKeyAppliesFirstWhateverItsPlaceInTheFile) {
  const Scenario s = from_yaml("Kd: 3\npreset: paper\nturn-radius: 0\n");
  EXPECT_EQ(s.preset, Preset::kPaper);
  EXPECT_EQ(s.mpc.Kd, 3.0);  // not reset by the preset after it
  EXPECT_FALSE(s.current_estimation);
}

TEST(Preset, TheFlagOverridesTheFilesPresetAndTheFilesOtherKeysStillApply) {
  const TempYaml file("preset: mission\nKbeta: 0.5\n");
  const Scenario s =
      test::scenario_from_flags({"--config", file.path(), "--preset", "paper", "--Kd", "2"});
  EXPECT_EQ(s.preset, Preset::kPaper);
  EXPECT_FALSE(s.current_estimation);
  EXPECT_EQ(s.mpc.Kbeta, 0.5);
  EXPECT_EQ(s.mpc.Kd, 2.0);
  const Scenario from_file = test::scenario_from_flags({"--config", file.path()});
  EXPECT_EQ(from_file.preset, Preset::kMission);
}

TEST(Preset, BadPresetsAndEstimatorSettingsAreNamed) {
  EXPECT_EQ(field_of([] { from_yaml("preset: fast\n"); }), "preset");
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--preset", "best"}); }), "preset");
  const auto bad = [](const std::string& key, const std::string& value) {
    return field_of([&] { test::scenario_from_flags({"--" + key, value}); });
  };
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"current-estimator-fix-sigma", "0"},
           {"current-estimator-fix-sigma", "1e9"},
           {"current-estimator-fix-sigma", "1e-200"},
           {"current-estimator-current-noise", "-1"},
           {"current-estimator-initial-current-sigma", "50"},
           {"current-estimator-gate", "0"},
           {"current-estimator-max-gap", "nan"},
           {"current-estimator-min-samples", "1"},
           {"current-estimator-valid-sigma", "2"}}) {
    EXPECT_EQ(bad(key, value), key) << key << " = " << value;
  }
  // Refused with estimation off too: a bad key is never kept.
  EXPECT_EQ(field_of([] {
              test::scenario_from_flags(
                  {"--current-estimation", "off", "--current-estimator-min-samples", "0"});
            }),
            "current-estimator-min-samples");
}

}  // namespace

TEST(Preset, ChangedSettingsNameWhatDiffersAsFlags) {
  const Scenario mission = preset_scenario();
  EXPECT_EQ(changed_settings(mission, mission), "");
  Scenario other = mission;
  other.mpc.Tp = 30.0;
  other.r_max = deg_to_rad(12.0);
  other.waypoints = {{0.0, 0.0}, {20.0, 0.0}};
  EXPECT_EQ(changed_settings(mission, other), "--Tp 30 --rmax-deg 12 --waypoints 0,0;20,0");
}

}  // namespace mpcg::scenarios
