// Issue 16, items 7 and 8, below the binaries: the one table of scenario
// ranges (flags, YAML and presets alike), duplicate YAML keys, repeated
// waypoints, flag names in messages, defaults in --help and the
// suggestions for a mistyped subcommand or flag.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "mpcg/common/input_error.hpp"
#include "mpcg/common/suggest.hpp"
#include "mpcg/process/command_line.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "support/field_of.hpp"
#include "support/scenario_flags.hpp"

namespace mpcg::scenarios {
namespace {

using test::field_of;

Scenario from_yaml(const std::string& text) {
  Scenario scenario = preset_scenario();
  apply_yaml_node(scenario, YAML::Load(text), "test.yaml");
  validate(scenario);
  return scenario;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "<no exception>";
}

TEST(ScenarioRanges, EveryPresetAndExperimentIsInRange) {
  EXPECT_NO_THROW(validate(preset_scenario(Preset::kMission)));
  EXPECT_NO_THROW(validate(preset_scenario(Preset::kPaper)));
  EXPECT_NO_THROW(validate(experiment_scenario("surface")));
  EXPECT_NO_THROW(validate(experiment_scenario("underwater")));
}

// The values of the issue: each was accepted before (9 of 9 solves failing).
TEST(ScenarioRanges, OutOfRangeFlagsAreRefusedNamingTheKey) {
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--rmax-deg", "1e9"}); }), "rmax-deg");
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--U", "1000"}); }), "U");
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--d0", "1e9"}); }), "d0");
  EXPECT_EQ(field_of([] {
              test::scenario_from_flags({"--Tp", "1000"});
            }),
            "Tp");  // <= 3600 passed before
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--current-x", "50"}); }), "current-x");
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--Ts", "100"}); }), "Ts");
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--duration", "1e7"}); }), "duration");
  EXPECT_EQ(field_of([] { test::scenario_from_flags({"--max-iter", "1000000"}); }), "max-iter");
  EXPECT_EQ(message_of([] {
              test::scenario_from_flags({"--U", "1000"});
            }),
            "U: must be in (0, 10] m/s, got 1000");
  EXPECT_EQ(message_of([] {
              test::scenario_from_flags({"--rmax-deg", "1e9"});
            }),
            "rmax-deg: must be in (0, 90] deg/s, got 1000000000");
}

TEST(ScenarioRanges, TheSameRangesHoldInYaml) {
  EXPECT_EQ(message_of([] { from_yaml("U: 1000\n"); }), "U: must be in (0, 10] m/s, got 1000");
  EXPECT_EQ(field_of([] { from_yaml("rmax_deg: 1e9\n"); }), "rmax-deg");
  EXPECT_EQ(field_of([] { from_yaml("Tp: 1000\n"); }), "Tp");
  // The edges: a closed end is in, an open one out.
  EXPECT_NO_THROW(from_yaml("Tp: 300\nU: 10\nd0: -1000\n"));
  EXPECT_EQ(field_of([] { from_yaml("Ts: 0.0009\n"); }), "Ts");
}

TEST(ScenarioRanges, MessagesUseTheKeyNotTheMpcField) {
  EXPECT_EQ(message_of([] {
              test::scenario_from_flags({"--collocation-degree", "9"});
            }),
            "collocation-degree: must be in [1, 5], got 9");
  // The product check is mpc::validate's; its field is renamed to the key.
  EXPECT_EQ(field_of([] {
              test::scenario_from_flags({"--Nsteps", "200", "--elements-per-interval", "10"});
            }),
            "elements-per-interval");
}

TEST(ScenarioRanges, DocsTableIsTheCodeTable) {
  std::ifstream file(std::string(MPCG_SOURCE_DIR) + "/docs/scenarios.md");
  std::stringstream docs;
  docs << file.rdbuf();
  int rows = 0;
  for (const SettingSpec& spec : scenario_settings()) {
    if (!spec.range) continue;
    const std::string row = "| `" + spec.key + "` | " + (spec.unit.empty() ? "-" : spec.unit) +
                            " | " + spec.range->text() + " |";
    EXPECT_NE(docs.str().find(row), std::string::npos) << row;
    ++rows;
  }
  EXPECT_EQ(rows, 41);
}

TEST(ScenarioYaml, ADuplicateKeyIsRefusedNamingIt) {
  EXPECT_EQ(message_of([] { from_yaml("Tp: 10\nNsteps: 3\nTp: 20\n"); }),
            "Tp: given twice in test.yaml (lines 1 and 3)");
  // '_' stands for '-': the same key.
  EXPECT_EQ(field_of([] { from_yaml("no_dint: true\nno-dint: false\n"); }), "no-dint");
}

TEST(ScenarioWaypoints, ARepeatedWaypointIsRefused) {
  EXPECT_EQ(field_of([] {
              test::scenario_from_flags({"--waypoints", "0,0;10,0;10,0;20,0"});
            }),
            "waypoints");
  EXPECT_NE(message_of([] {
              from_yaml("waypoints: [[0, 0], [0, 0], [0, 50]]\n");
            }).find("waypoints[1] repeats waypoints[0]"),
            std::string::npos);
  // Equal but not consecutive: a closed loop is a mission.
  EXPECT_NO_THROW(test::scenario_from_flags({"--waypoints", "0,0;50,0;50,20;0,0"}));
}

TEST(CommandLineHelp, NumbersShowTheirTypeDefaultUnitAndRange) {
  CLI::App app;
  process::prepare_command_line(app, "test");
  ScenarioOptions options;
  options.add_to(app);
  const std::string help = app.help();
  EXPECT_NE(help.find("--Tp NUMBER=15"), std::string::npos) << help;
  EXPECT_NE(help.find("--Nsteps INT=10"), std::string::npos);
  EXPECT_NE(help.find("--rmax-deg NUMBER=20"), std::string::npos);
  EXPECT_NE(help.find("prediction horizon [s], in [0.1, 300]"), std::string::npos);
  EXPECT_EQ(help.find("--Tp TEXT"), std::string::npos);
}

}  // namespace
}  // namespace mpcg::scenarios

namespace mpcg::process {
namespace {

TEST(CommandLineSuggestions, EditDistance) {
  EXPECT_EQ(edit_distance("simulat", "simulate"), 1);
  EXPECT_EQ(edit_distance("--Tpp", "--Tp"), 1);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
}

TEST(CommandLineSuggestions, ClosestMatchOnlyForATypo) {
  EXPECT_EQ(closest_match("--Tpp", {"--Ts", "--Tp", "--Kd"}), "--Tp");
  EXPECT_EQ(closest_match("simulat", {"simulate", "survey", "launch"}), "simulate");
  EXPECT_EQ(closest_match("xyz", {"simulate", "launch"}), "");
}

std::string parse_failure(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& error) {
    return parse_error_message(app, error);
  }
  return "<parsed>";
}

TEST(CommandLineSuggestions, ForASubcommandAndAFlagOfIt) {
  CLI::App app;
  prepare_command_line(app, "test");
  app.require_subcommand(1);
  double tp = 0;
  CLI::App* simulate = app.add_subcommand("simulate");
  simulate->add_option("--Tp", tp);
  app.add_subcommand("launch");
  EXPECT_NE(parse_failure(app, {"simulat"}).find("simulat: did you mean simulate?"),
            std::string::npos);
  CLI::App again;
  prepare_command_line(again, "test");
  CLI::App* sub = again.add_subcommand("simulate");
  sub->add_option("--Tp", tp);
  EXPECT_NE(parse_failure(again, {"simulate", "--Tpp", "30"}).find("--Tpp: did you mean --Tp?"),
            std::string::npos);
}

TEST(CommandLineRanges, AFlagOutsideItsRangeNamesTheFlag) {
  CLI::App app;
  double stale = 0.5;
  app.add_option("--stale-after", stale)->check(in_range(0.0, 3600.0, "s", true));
  const std::vector<std::string> args = {"-1", "--stale-after"};
  try {
    app.parse(std::vector<std::string>(args));
    FAIL() << "parsed";
  } catch (const CLI::ParseError& error) {
    EXPECT_NE(std::string(error.what()).find("--stale-after"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("must be in (0, 3600] s, got -1"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace mpcg::process
