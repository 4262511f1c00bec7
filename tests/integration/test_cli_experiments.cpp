// mpcg evaluate and mpcg compare as a user runs them.
#include <gtest/gtest.h>

#include <cstdio>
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
  return mpcg::test::fresh_directory("mpcg_test_cli_exp_", name);
}

nlohmann::json read_json(const fs::path& file) {
  return nlohmann::json::parse(std::ifstream(file));
}

// Every per-line value of `mpcg evaluate` equals the one in the summary.json
// of the `mpcg simulate` run that wrote the log: log.csv keeps doubles
// exact (%.17g) and both go through the same evaluation.
void expect_same_legs(const nlohmann::json& summary, const nlohmann::json& evaluated) {
  ASSERT_EQ(summary["legs"].size(), evaluated["legs"].size());
  for (std::size_t i = 0; i < summary["legs"].size(); ++i) {
    const nlohmann::json& a = summary["legs"][i];
    const nlohmann::json& b = evaluated["legs"][i];
    EXPECT_EQ(a.size(), b.size());
    for (const auto& [key, value] : a.items())
      EXPECT_EQ(value, b[key]) << "line " << i << " " << key;
  }
  EXPECT_EQ(summary["indices"], evaluated["indices"]);
}

TEST(Evaluate, GivesTheSimulationsOwnIndices) {
  const fs::path dir = fresh_directory("evaluate");
  // Three lines with the dynamic vehicle and GPS navigation: every column
  // of the log is exercised, and each line is its own episode.
  const Outcome sim = run_mpcg(
      "simulate --waypoints '0,0;20,0;20,5;0,5' --beta0 0 --d0 -1 --U 0.3 --current-x 0 "
      "--rmax-deg 12 --vehicle dynamic --navigation gps --duration 200 --out " +
      dir.string());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const Outcome eval = run_mpcg("evaluate " + (dir / "log.csv").string() +
                                " --rmax-deg 12 --json " + (dir / "evaluate.json").string());
  ASSERT_EQ(eval.status, 0) << eval.output;
  EXPECT_NE(eval.output.find("H_perp"), std::string::npos);
  const nlohmann::json summary = read_json(dir / "summary.json");
  EXPECT_EQ(summary["legs"].size(), 3u);
  expect_same_legs(summary, read_json(dir / "evaluate.json"));
}

TEST(Evaluate, TheMinimalColumnsAreEnough) {
  const fs::path dir = fresh_directory("minimal");
  std::ofstream(dir / "log.csv") << "line,t,d,s,r,r_ref\n"
                                    "0,0,1,0,0,0\n0,1,0.5,1,0,0\n0,2,0.05,2,0,0\n0,3,0.01,3,0,0\n";
  const Outcome eval =
      run_mpcg("evaluate " + (dir / "log.csv").string() + " --json " + (dir / "e.json").string());
  ASSERT_EQ(eval.status, 0) << eval.output;
  const nlohmann::json e = read_json(dir / "e.json");
  EXPECT_DOUBLE_EQ(e["legs"][0]["t_s"].get<double>(), 2.0);
}

TEST(Evaluate, AMissingOrBadColumnExitsWithStatusTwoNamingIt) {
  const fs::path dir = fresh_directory("bad");
  std::ofstream(dir / "no_d.csv") << "t,s,r_ref,r,line\n0,0,0,0,0\n1,1,0,0,0\n";
  Outcome out = run_mpcg("evaluate " + (dir / "no_d.csv").string());
  EXPECT_EQ(out.status, 2) << out.output;
  EXPECT_NE(out.output.find("column 'd'"), std::string::npos) << out.output;

  std::ofstream(dir / "bad_r.csv") << "t,s,d,r_ref,r,line\n0,0,0,0,0,0\n1,1,0,0,fast,0\n";
  out = run_mpcg("evaluate " + (dir / "bad_r.csv").string());
  EXPECT_EQ(out.status, 2) << out.output;
  EXPECT_NE(out.output.find("row 2, column 'r'"), std::string::npos) << out.output;
}

TEST(Compare, WritesTheReportTheJsonAndOneLogPerScheme) {
  const fs::path dir = fresh_directory("compare");
  const Outcome out = run_mpcg("compare surface --duration 150 --no-plots --out " + dir.string());
  ASSERT_EQ(out.status, 0) << out.output;
  const nlohmann::json compare = read_json(dir / "compare.json");
  EXPECT_EQ(compare["bound_deg"].get<double>(), 12.0);
  for (const char* scheme : {"mpc", "lcf", "ilos"}) {
    const nlohmann::json& s = compare["schemes"][scheme];
    for (const char* key : {"max_abs_r_deg", "frac_over_bound", "legs_completed", "legs"})
      EXPECT_TRUE(s.contains(key)) << scheme << " " << key;
    EXPECT_TRUE(fs::exists(dir / scheme / "log.csv")) << scheme;
    EXPECT_GE(s["legs_completed"].get<int>(), 1) << scheme;  // 150 s: past the first leg
  }
  EXPECT_LE(compare["schemes"]["mpc"]["max_abs_r_deg"].get<double>(), 12.5);
  EXPECT_GT(compare["schemes"]["lcf"]["frac_over_bound"].get<double>(), 0.0);
  std::ifstream report(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), {});
  EXPECT_NE(text.find("| lcf |"), std::string::npos) << text;
}

TEST(Compare, AnUnknownScenarioNameExitsWithStatusTwo) {
  const Outcome out = run_mpcg("compare lake --out " + fresh_directory("lake").string());
  EXPECT_EQ(out.status, 2) << out.output;
  EXPECT_NE(out.output.find("scenario"), std::string::npos) << out.output;
}

}  // namespace
