// mpcg compare --suite as a user runs it: a 2-scenario mini suite end to end,
// and bad suites refused with the field named, exit 2 and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/fresh_directory.hpp"
#include "support/run_mpcg.hpp"

namespace {

namespace fs = std::filesystem;

using mpcg::test::Outcome;
using mpcg::test::run_mpcg;

fs::path fresh_directory(const std::string& name) {
  return mpcg::test::fresh_directory("mpcg_test_cli_survey_", name);
}

bool finite_number(const nlohmann::json& value) {
  return value.is_number() && std::isfinite(value.get<double>());
}

TEST(CliSurvey, MiniSuiteHasEverySchemeAndScenarioWithFiniteMetrics) {
  const fs::path out = fresh_directory("mini") / "out";
  const Outcome outcome =
      run_mpcg("compare --suite " MPCG_MINI_SUITE " --jobs 2 --no-plots --out " + out.string());
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("| mpc |"), std::string::npos) << outcome.output;
  const nlohmann::json survey = nlohmann::json::parse(std::ifstream(out / "survey.json"));
  ASSERT_EQ(survey["schemes"], nlohmann::json({"mpc", "ilos", "los", "lcf"}));
  ASSERT_EQ(survey["scenarios"].size(), 2u);
  EXPECT_EQ(survey["scenarios"][0]["name"], "c0");
  EXPECT_EQ(survey["scenarios"][1]["name"], "c0.2-45");
  for (const nlohmann::json& scenario : survey["scenarios"]) {
    for (const char* scheme : {"mpc", "ilos", "los", "lcf"}) {
      const nlohmann::json& run = scenario["runs"][scheme];
      SCOPED_TRACE(scenario["name"].get<std::string>() + " " + scheme);
      ASSERT_TRUE(run.contains("survey")) << run.dump();
      for (const char* key : {"settle_time_s", "max_abs_d_after_settle_m",
                              "mean_abs_d_after_settle_m", "worst_turn_overshoot_m"}) {
        EXPECT_TRUE(finite_number(run["survey"][key])) << key;
      }
      EXPECT_EQ(run["survey"]["turns"].size(), 1u);  // one semicircle
      EXPECT_EQ(run["survey_lines"].size(), 2u);
      EXPECT_TRUE(
          fs::is_regular_file(out / scenario["name"].get<std::string>() / scheme / "track.csv"));
    }
    // The MPC flies the whole mission inside its yaw-rate bound.
    const nlohmann::json& mpc = scenario["runs"]["mpc"];
    EXPECT_TRUE(mpc["mission_complete"].get<bool>());
    EXPECT_TRUE(finite_number(mpc["survey"]["completion_time_s"]));
    EXPECT_EQ(mpc["survey"]["samples_over_bound"].get<int>(), 0);
    EXPECT_LE(mpc["max_abs_r_deg"].get<double>(), 20.0 + 1e-9);
    // d is measured to the arcs: to the line before the semicircle it would
    // reach 10 m in the turn.
    EXPECT_LT(mpc["survey"]["worst_turn_overshoot_m"].get<double>(), 1.5);
  }
  const nlohmann::json& headline = survey["headline"]["mpc"];
  EXPECT_EQ(headline["missions_completed"].get<int>(), 2);
  EXPECT_TRUE(headline.contains("beats_every_baseline_on_mean_abs_d"));
  EXPECT_TRUE(fs::is_regular_file(out / "report.md"));

  // The same --out again: refused before any run, naming --out.
  const Outcome again =
      run_mpcg("compare --suite " MPCG_MINI_SUITE " --no-plots --out " + out.string());
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("out: "), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("survey.json"), std::string::npos) << again.output;
}

struct BadSuite {
  std::string name;
  std::string text;
  std::string named;  // the field the message must name
};

void PrintTo(const BadSuite& bad, std::ostream* os) {
  *os << bad.name;
}

class CliSurveyBadInput : public ::testing::TestWithParam<BadSuite> {};

TEST_P(CliSurveyBadInput, IsRefusedNamingTheFieldWithExit2AndNothingWritten) {
  const BadSuite& bad = GetParam();
  const fs::path dir = fresh_directory("bad_" + bad.name);
  std::ofstream(dir / "suite.yaml") << bad.text;
  const fs::path out = dir / "out";
  const Outcome outcome =
      run_mpcg("compare --suite " + (dir / "suite.yaml").string() + " --out " + out.string());
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find(bad.named), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(out)) << "wrote output for a bad suite";
}

const std::string kAxes = "axes:\n  current:\n    c0: {current-x: 0}\n";

INSTANTIATE_TEST_SUITE_P(
    Suites, CliSurveyBadInput,
    ::testing::Values(
        BadSuite{"unknown_key", "base: {U: 0.5}\nscenarios: 3\n" + kAxes, "scenarios"},
        BadSuite{"bad_axis_value", "axes:\n  current:\n    c0: {current-x: fast}\n",
                 "axes.current.c0.current-x"},
        BadSuite{"unknown_axis_key", "axes:\n  current:\n    c0: {currant-x: 0}\n",
                 "axes.current.c0.currant-x"},
        BadSuite{"bad_base_value", "base: {turn-radius: -1}\n" + kAxes, "turn-radius"},
        BadSuite{"bad_scheme", "schemes: [mpc, pid]\n" + kAxes, "schemes[1]"},
        BadSuite{"bad_label", "axes:\n  current:\n    c/0: {current-x: 0}\n", "axes.current.c/0"}),
    [](const ::testing::TestParamInfo<BadSuite>& param) { return param.param.name; });

TEST(CliSurvey, SuiteFlagsWithoutASuiteAndBothFormsAtOnceAreRefused) {
  const fs::path out = fresh_directory("flags") / "out";
  Outcome outcome = run_mpcg("compare surface --jobs 2 --out " + out.string());
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("jobs: only with --suite"), std::string::npos) << outcome.output;
  outcome = run_mpcg("compare surface --suite " MPCG_MINI_SUITE " --out " + out.string());
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("scenario:"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
