// mpcg plot as a user runs it: the figures of a simulated run, what they
// drew (plot.json: rows, the path's segments, the bound), and bad input.
#include <gtest/gtest.h>
#include <unistd.h>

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

// One per process: ctest runs this suite's tests as parallel processes,
// each simulating the suite's run into its own directory.
fs::path fresh_directory(const std::string& name) {
  return mpcg::test::fresh_directory("mpcg_test_cli_plot_", name);
}

// An L of two legs joined by an arc of 5 m: three segments; 30 s at Ts =
// 0.125 s: 241 rows; the bound 15 deg/s.
class PlotOfARun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = fresh_directory("run");
    const Outcome simulated = run_mpcg(
        "simulate --waypoints '0,0;30,0;30,30' --turn-radius 5 --rmax-deg 15 --duration 30 "
        "--d0 2 --out " +
        run_.string());
    ASSERT_EQ(simulated.status, 0) << simulated.output;
  }
  static void TearDownTestSuite() { fs::remove_all(run_); }
  static fs::path run_;
};
fs::path PlotOfARun::run_;

TEST_F(PlotOfARun, DrawsThePathTheErrorsTheYawRateAgainstItsBoundAndTheSolver) {
  const fs::path out = fresh_directory("figures");
  const Outcome plotted = run_mpcg("plot " + run_.string() + " --out " + out.string());
  ASSERT_EQ(plotted.status, 0) << plotted.output;
  for (const char* figure : {"path.png", "errors.png", "yaw_rate.png", "solver.png"}) {
    ASSERT_TRUE(fs::is_regular_file(out / figure)) << figure;
    EXPECT_GT(fs::file_size(out / figure), 10000u) << figure;  // a drawn figure, not an empty one
  }
  const nlohmann::json drawn = nlohmann::json::parse(std::ifstream(out / "plot.json"));
  EXPECT_EQ(drawn["rows"], 241);
  EXPECT_EQ(drawn["figures"]["path.png"]["segments"], 3);  // line, arc, line
  EXPECT_EQ(drawn["figures"]["path.png"]["vehicle"], 241);
  EXPECT_DOUBLE_EQ(drawn["figures"]["yaw_rate.png"]["bound_deg"][0].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(drawn["figures"]["yaw_rate.png"]["bound_deg"][1].get<double>(), -15.0);
  EXPECT_EQ(drawn["figures"]["yaw_rate.png"]["r_ref"], 241);
}

TEST_F(PlotOfARun, ALogFileAndNoOutGoBesideTheLog) {
  const fs::path copy = fresh_directory("beside");
  fs::copy_file(run_ / "log.csv", copy / "log.csv");
  const Outcome plotted = run_mpcg("plot " + (copy / "log.csv").string());
  ASSERT_EQ(plotted.status, 0) << plotted.output;
  EXPECT_TRUE(fs::is_regular_file(copy / "yaw_rate.png"));
  // No summary.json beside it: no path, the default bound (20 deg/s).
  const nlohmann::json drawn = nlohmann::json::parse(std::ifstream(copy / "plot.json"));
  EXPECT_EQ(drawn["figures"]["path.png"]["segments"], 0);
  EXPECT_DOUBLE_EQ(drawn["figures"]["yaw_rate.png"]["bound_deg"][0].get<double>(), 20.0);
}

// --plot on the commands that write or read a run: the same figures.
TEST_F(PlotOfARun, SimulateAndEvaluateDrawTheFiguresWithPlot) {
  const fs::path out = fresh_directory("simulate_plot");
  const Outcome simulated = run_mpcg("simulate --duration 5 --plot --out " + out.string());
  ASSERT_EQ(simulated.status, 0) << simulated.output;
  const nlohmann::json drawn = nlohmann::json::parse(std::ifstream(out / "plot.json"));
  EXPECT_EQ(drawn["rows"], 41);  // 0 .. 5 s every 0.125 s
  EXPECT_GT(fs::file_size(out / "path.png"), 10000u);

  const fs::path copy = fresh_directory("evaluate_plot");
  fs::copy_file(run_ / "log.csv", copy / "log.csv");
  const Outcome evaluated = run_mpcg("evaluate --plot " + (copy / "log.csv").string());
  ASSERT_EQ(evaluated.status, 0) << evaluated.output;
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(copy / "plot.json"))["rows"], 241);
  EXPECT_TRUE(fs::is_regular_file(copy / "solver.png"));
}

TEST_F(PlotOfARun, BadInputIsRefusedNamingItAndWritesNothing) {
  const fs::path dir = fresh_directory("bad");
  std::ofstream(dir / "notes.md") << "# not a log\n";
  const Outcome not_a_log = run_mpcg("plot " + (dir / "notes.md").string());
  EXPECT_EQ(not_a_log.status, 2) << not_a_log.output;
  EXPECT_NE(not_a_log.output.find("run"), std::string::npos) << not_a_log.output;
  EXPECT_NE(not_a_log.output.find("not a log.csv"), std::string::npos) << not_a_log.output;

  const Outcome missing = run_mpcg("plot " + (dir / "nothing").string());
  EXPECT_EQ(missing.status, 2) << missing.output;

  std::ofstream(dir / "a-file") << "x";
  const Outcome out_is_file =
      run_mpcg("plot " + run_.string() + " --out " + (dir / "a-file").string());
  EXPECT_EQ(out_is_file.status, 2) << out_is_file.output;
  EXPECT_NE(out_is_file.output.find("--out"), std::string::npos) << out_is_file.output;
  EXPECT_FALSE(fs::exists(dir / "path.png"));
}

}  // namespace
