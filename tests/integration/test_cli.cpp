// The mpcg command line as a user runs it: exit codes, messages and files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/fresh_directory.hpp"
#include "support/run_mpcg.hpp"

namespace {

namespace fs = std::filesystem;

using mpcg::test::Outcome;
using mpcg::test::run_mpcg;

fs::path fresh_directory(const std::string& name) {
  return mpcg::test::fresh_directory("mpcg_test_cli_", name);
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

TEST(Cli, SimulateWritesTheLogAndTheSummary) {
  const fs::path out = fresh_directory("simulate");
  // The paper's OCP: its U-turn does not settle within 20 s (the mission
  // preset's does), so t_s is null below.
  const Outcome outcome = run_mpcg("simulate --preset paper --duration 20 --out " + out.string());
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_NE(outcome.output.find("H_par"), std::string::npos);

  std::ifstream log(out / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t,x,y,psi,", 0), 0u) << header;
  for (const char* column :
       {"r", "r_ref", "s", "d", "beta", "d_int", "line", "solve_ms", "solver_status"}) {
    EXPECT_NE(("," + header + ",").find("," + std::string(column) + ","), std::string::npos)
        << column;
  }
  int rows = 0;
  for (std::string line; std::getline(log, line);) ++rows;
  EXPECT_EQ(rows, 161);  // 0 .. 20 s every 0.125 s

  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  for (const char* key :
       {"H_par", "H_perp", "A1", "A2", "chi_mean", "chi_max", "H2", "A3_star", "t_s", "dr_mean"}) {
    EXPECT_TRUE(summary["indices"].contains(key)) << key;
  }
  EXPECT_TRUE(summary["indices"]["t_s"].is_null());  // 20 s is too short to settle
  for (const char* key : {"median_ms", "p95_ms", "max_ms", "failures"}) {
    EXPECT_TRUE(summary["solver"].contains(key)) << key;
  }
  EXPECT_NEAR(summary["max_abs_r_ref_deg"].get<double>(), 20.0, 1e-9);

  // A second run into the same --out is refused before it runs, and the
  // first run's files stay as they were.
  const auto text_of = [](const fs::path& file) {
    std::ostringstream text;
    text << std::ifstream(file).rdbuf();
    return text.str();
  };
  const std::string before = text_of(out / "summary.json");
  const Outcome again = run_mpcg("simulate --duration 5 --out " + out.string());
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("out: "), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("holds a previous run"), std::string::npos) << again.output;
  EXPECT_EQ(text_of(out / "summary.json"), before);
}

TEST(Cli, ConfigFileTakesTheFlagKeysAndFlagsOverrideIt) {
  const fs::path dir = fresh_directory("config");
  write_file(dir / "scenario.yaml",
             "Tp: 10\nNsteps: 5\nmodel: sin\nno_dint: true\nrmax-deg: 12\nduration: 5\n");
  const Outcome outcome = run_mpcg("simulate --config " + (dir / "scenario.yaml").string() +
                                   " --Nsteps 4 --out " + dir.string());
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  const nlohmann::json scenario =
      nlohmann::json::parse(std::ifstream(dir / "summary.json"))["scenario"];
  EXPECT_EQ(scenario["Tp"].get<double>(), 10.0);
  EXPECT_EQ(scenario["Nsteps"].get<int>(), 4);
  EXPECT_EQ(scenario["model"].get<std::string>(), "sin");
  EXPECT_TRUE(scenario["no-dint"].get<bool>());
  EXPECT_NEAR(scenario["rmax-deg"].get<double>(), 12.0, 1e-12);
}

struct BadInput {
  std::string arguments;
  std::string named;  // what the message must name
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsWithStatusTwoNamingIt) {
  const Outcome outcome = run_mpcg(GetParam().arguments);
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find(GetParam().named), std::string::npos) << outcome.output;
}

INSTANTIATE_TEST_SUITE_P(
    Flags, CliBadInput,
    ::testing::Values(
        BadInput{"simulate --Tp 0", "Tp"}, BadInput{"simulate --Tp -3", "Tp"},
        BadInput{"simulate --Nsteps 0", "Nsteps"}, BadInput{"simulate --Nsteps 2.5", "Nsteps"},
        BadInput{"simulate --Kd -1", "Kd"}, BadInput{"simulate --Kdint abc", "Kdint"},
        BadInput{"simulate --rmax-deg 0", "rmax-deg"}, BadInput{"simulate --d0 nan", "d0"},
        BadInput{"simulate --model cubic", "model"},
        BadInput{"simulate --waypoints '1,1;1,1'", "waypoints"},
        BadInput{"simulate --no-such-flag 3", "no-such-flag"},
        BadInput{"simulate --duration", "duration"},
        BadInput{"simulate --turn-radius -1", "turn-radius"},
        BadInput{"simulate --turn-radius 1", "turn-radius"},
        BadInput{"simulate --waypoints '0,0;10,0;10,10' --turn-radius 11", "turn-radius"},
        BadInput{"mission --turn-radius -1", "turn-radius"},
        BadInput{"mission --turn-radius nan", "turn-radius"},
        BadInput{"mission --turn-radius 1", "turn-radius"},
        BadInput{"mission --waypoints '0,0;10,0;10,10' --turn-radius 11", "turn-radius"}));

// A bad MPCG_DDS_* variable is an input like a flag: it stops only what
// would use it, with status 2 naming it, and never aborts (issue 16, item 1).
TEST(Cli, BadDdsVariablesAreNamedOnlyWhereTheyMatter) {
  const fs::path dir = fresh_directory("bad_dds_variables");
  for (const char* domain : {"abc", "500"}) {
    const std::string env = std::string("MPCG_DDS_DOMAIN=") + domain + " ";
    const Outcome monitor = mpcg::test::run_mpcg_with_environment(env, "monitor --duration 0.1");
    EXPECT_EQ(monitor.status, 2) << monitor.output;
    EXPECT_NE(monitor.output.find("MPCG_DDS_DOMAIN"), std::string::npos) << monitor.output;
    const Outcome told =
        mpcg::test::run_mpcg_with_environment(env, "monitor --duration 0.1 --domain 3");
    EXPECT_EQ(told.status, 0) << told.output;
    const Outcome simulate = mpcg::test::run_mpcg_with_environment(
        env, "simulate --duration 1 --out " + (dir / ("simulate-" + std::string(domain))).string());
    EXPECT_EQ(simulate.status, 0) << simulate.output;
    const Outcome help = mpcg::test::run_mpcg_with_environment(env, "--help");
    EXPECT_EQ(help.status, 0) << help.output;
  }
  const Outcome launch = mpcg::test::run_mpcg_with_environment(
      "MPCG_DDS_VENDOR=rti ", "launch --lockstep --out " + (dir / "launch").string());
  EXPECT_EQ(launch.status, 2) << launch.output;
  EXPECT_NE(launch.output.find("MPCG_DDS_VENDOR"), std::string::npos) << launch.output;
  EXPECT_FALSE(fs::exists(dir / "launch" / "mission.log")) << "a child was started";
}

TEST(Cli, BadConfigValueExitsWithStatusTwoNamingTheKey) {
  const fs::path dir = fresh_directory("bad_config");
  write_file(dir / "bad.yaml", "Tp: 30\nKbeta: -0.5\n");
  Outcome outcome = run_mpcg("simulate --config " + (dir / "bad.yaml").string());
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.output.find("Kbeta"), std::string::npos) << outcome.output;

  write_file(dir / "unknown.yaml", "Tpp: 30\n");
  outcome = run_mpcg("simulate --config " + (dir / "unknown.yaml").string());
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.output.find("Tpp"), std::string::npos) << outcome.output;

  write_file(dir / "broken.yaml", "Tp: [30\n");
  outcome = run_mpcg("simulate --config " + (dir / "broken.yaml").string());
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.output.find("config"), std::string::npos) << outcome.output;
}

TEST(Cli, BenchPrintsTheGridAndWritesJson) {
  const fs::path dir = fresh_directory("bench");
  const Outcome outcome = run_mpcg(
      "bench --Tp-list 5 30 --Nsteps-list 5 --models linear --repeat 1 --duration 10 --json " +
      (dir / "bench.json").string());
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  const nlohmann::json bench = nlohmann::json::parse(std::ifstream(dir / "bench.json"));
  ASSERT_EQ(bench["cells"].size(), 2u);
  for (const auto& cell : bench["cells"]) {
    EXPECT_EQ(cell["samples"].get<int>(), 81);
    EXPECT_LE(cell["median_ms"].get<double>(), cell["p95_ms"].get<double>());
    EXPECT_LE(cell["p95_ms"].get<double>(), cell["max_ms"].get<double>());
  }
}

}  // namespace
