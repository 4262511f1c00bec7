// Issue 16, items 7 and 8, as a user meets them: the binaries' exit
// statuses and messages for values out of range, duplicate YAML keys,
// mistyped subcommands and flags, --version and --help.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/run_mpcg.hpp"

namespace {

namespace fs = std::filesystem;

using mpcg::test::Outcome;
using mpcg::test::run_mpcg;

/// Another binary of the build (guidance_server, ...), beside mpcg.
Outcome run_binary(const std::string& name, const std::string& arguments) {
  const std::string path = (fs::path(MPCG_BINARY).parent_path() / name).string();
  return mpcg::test::run_binary_with_environment(path, "", arguments);
}

bool contains(const Outcome& outcome, const std::string& text) {
  return outcome.output.find(text) != std::string::npos;
}

TEST(CliInputs, SimulateRefusesValuesOutOfTheirRange) {
  // Each ran before, its solves failing, and exited 0.
  for (const auto& [flag, value, message] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"--rmax-deg", "1e9", "rmax-deg: must be in (0, 90] deg/s, got 1000000000"},
           {"--U", "1000", "U: must be in (0, 10] m/s, got 1000"},
           {"--d0", "1e9", "d0: must be in [-1000, 1000] m, got 1000000000"},
           {"--Tp", "1e6", "Tp: must be in [0.1, 300] s, got 1000000"}}) {
    const Outcome outcome =
        run_mpcg("simulate --duration 1 --out /nonexistent/never " + flag + " " + value);
    EXPECT_EQ(outcome.status, 2) << flag << ": " << outcome.output;
    EXPECT_TRUE(contains(outcome, message)) << outcome.output;
  }
}

TEST(CliInputs, MessagesNameTheFlagNotTheInternalKey) {
  const Outcome outcome = run_mpcg("simulate --collocation-degree 9 --out /nonexistent/never");
  EXPECT_EQ(outcome.status, 2);
  EXPECT_TRUE(contains(outcome, "collocation-degree: must be in [1, 5], got 9")) << outcome.output;
  EXPECT_FALSE(contains(outcome, "collocation_degree")) << outcome.output;
}

TEST(CliInputs, ADuplicateYamlKeyIsRefused) {
  const fs::path file =
      fs::temp_directory_path() / ("mpcg_test_cli_inputs_duplicate_" + std::to_string(::getpid()));
  std::ofstream(file) << "Tp: 10\nNsteps: 5\nTp: 20\n";
  const Outcome outcome = run_mpcg("simulate --out /nonexistent/never --config " + file.string());
  EXPECT_EQ(outcome.status, 2);
  EXPECT_TRUE(contains(outcome, "Tp: given twice in " + file.string() + " (lines 1 and 3)"))
      << outcome.output;
  fs::remove(file);
}

TEST(CliInputs, AMistypedYamlKeyGetsASuggestion) {
  const fs::path file =
      fs::temp_directory_path() / ("mpcg_test_cli_inputs_typo_" + std::to_string(::getpid()));
  std::ofstream(file) << "Nsteps: 5\nd_int_zne: 1\n";
  const Outcome outcome = run_mpcg("simulate --out /nonexistent/never --config " + file.string());
  EXPECT_EQ(outcome.status, 2);
  EXPECT_TRUE(contains(outcome, "d-int-zne: unknown setting 'd-int-zne' in " + file.string() +
                                    "; did you mean d-int-zone?"))
      << outcome.output;
  fs::remove(file);
}

TEST(CliInputs, ARepeatedWaypointIsRefused) {
  const Outcome outcome =
      run_mpcg("simulate --out /nonexistent/never --waypoints '0,0;20,0;20,0;20,20'");
  EXPECT_EQ(outcome.status, 2);
  EXPECT_TRUE(contains(outcome, "waypoints: waypoints[2] repeats waypoints[1]")) << outcome.output;
}

TEST(CliInputs, SimulateOutNamingAFileIsRefusedByTheFlag) {
  const fs::path file =
      fs::temp_directory_path() / ("mpcg_test_cli_inputs_out_file_" + std::to_string(::getpid()));
  std::ofstream(file) << "not a directory\n";
  const Outcome outcome = run_mpcg("simulate --duration 1 --out " + file.string());
  EXPECT_EQ(outcome.status, 2);
  EXPECT_TRUE(contains(outcome, "out: '" + file.string() + "' is a file, not a directory"))
      << outcome.output;
  fs::remove(file);
}

TEST(CliInputs, GuidanceServerRefusesANegativeStaleAfter) {
  const Outcome outcome = run_binary("guidance_server", "--stale-after -1");
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_TRUE(contains(outcome, "--stale-after: must be in (0, 3600] s, got -1")) << outcome.output;
}

// --peer-wait holds first answers on the native topics only; 0 to 10 s.
TEST(CliInputs, GuidanceServerChecksPeerWait) {
  const Outcome negative = run_binary("guidance_server", "--peer-wait -1");
  EXPECT_EQ(negative.status, 2) << negative.output;
  EXPECT_TRUE(contains(negative, "--peer-wait: must be in [0, 10] s, got -1")) << negative.output;
  const Outcome ros2 =
      run_binary("guidance_server", "--ros2 --namespace asv1 --peer-wait 2 --domain 1");
  EXPECT_EQ(ros2.status, 2) << ros2.output;
  EXPECT_TRUE(contains(ros2, "peer-wait: is for the native topics")) << ros2.output;
}

TEST(CliInputs, AMistypedSubcommandOrFlagGetsASuggestion) {
  const Outcome subcommand = run_mpcg("simulat");
  EXPECT_EQ(subcommand.status, 2);
  EXPECT_TRUE(contains(subcommand, "simulat: did you mean simulate?")) << subcommand.output;
  const Outcome flag = run_mpcg("simulate --Tpp 30");
  EXPECT_EQ(flag.status, 2);
  EXPECT_TRUE(contains(flag, "--Tpp: did you mean --Tp?")) << flag.output;
  const Outcome server = run_binary("guidance_server", "--stale-aftr 1");
  EXPECT_EQ(server.status, 2);
  EXPECT_TRUE(contains(server, "--stale-aftr: did you mean --stale-after?")) << server.output;
}

TEST(CliInputs, EveryBinaryPrintsItsVersion) {
  for (const std::string name :
       {"mpcg", "guidance_server", "low_level_controller", "vehicle_sim"}) {
    const Outcome outcome = run_binary(name, "--version");
    EXPECT_EQ(outcome.status, 0) << name << ": " << outcome.output;
    EXPECT_EQ(outcome.output, name + " " + MPCG_VERSION + "\n");
  }
}

TEST(CliInputs, HelpShowsNumbersWithTheirDefaultsAndUnits) {
  const Outcome outcome = run_mpcg("simulate --help");
  EXPECT_EQ(outcome.status, 0);
  EXPECT_TRUE(contains(outcome, "--Tp NUMBER=15")) << outcome.output;
  EXPECT_TRUE(contains(outcome, "--U NUMBER=0.5")) << outcome.output;
  EXPECT_TRUE(contains(outcome, "surge speed through the water [m/s], in (0, 10]"));
  EXPECT_FALSE(contains(outcome, "--Tp TEXT")) << outcome.output;
  EXPECT_FALSE(contains(outcome, "--d0 TEXT")) << outcome.output;
}

// Item 9: a number the README's synopses show ("[--repeat 10]") is the
// program's default (before: "[--Tp 30] [--Kd 1]" under a Tp 15, Kd 2 preset,
// "evaluate [--rmax-deg 12]" with a default of 0, and no default in --help).
TEST(CliInputs, ReadmeSynopsisNumbersAreTheDefaults) {
  std::ifstream file(std::string(MPCG_SOURCE_DIR) + "/README.md");
  const std::regex synopsis(R"(^    build/bin/mpcg (\w+)(.*)$)");
  const std::regex example(R"(\[--([A-Za-z-]+) ([0-9.]+)\])");
  int checked = 0;
  for (std::string line; std::getline(file, line);) {
    std::smatch command;
    if (!std::regex_match(line, command, synopsis)) continue;
    const std::string rest = command[2];
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), example);
         it != std::sregex_iterator(); ++it) {
      const std::string flag = (*it)[1];
      const std::string value = (*it)[2];
      const Outcome help = run_mpcg(command[1].str() + " --help");
      // "--repeat INT=10", "--port INT:INT in [0 - 65535]=8080".
      const std::regex shown("--" + flag + R"( [A-Z][^=\n]*=)" + value + R"(\b)");
      EXPECT_TRUE(std::regex_search(help.output, shown))
          << "README: mpcg " << command[1] << " [--" << flag << " " << value << "]";
      ++checked;
    }
  }
  EXPECT_GE(checked, 1);
}

TEST(CliInputs, MissionTakesEveryGuidanceLawTheReadmeNames) {
  const Outcome help = run_mpcg("mission --help");
  EXPECT_TRUE(contains(help, "mpc | lcf | ilos | los")) << help.output;
  // The default mission as the README says it: survey legs and turns.
  EXPECT_TRUE(contains(help, "4 survey legs joined by 3 semicircle turns")) << help.output;
}

}  // namespace
