// Issue 17 item 1 as a user meets it: `mpcg simulate` with a horizon, a
// duration or a sample time no run can afford, from YAML and from flags.
// Each is refused before anything runs, with exit status 2 and the key
// named, quickly (a hang or an allocation failure is what they did).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "support/run_mpcg.hpp"

namespace {

namespace fs = std::filesystem;

using mpcg::test::Outcome;

/// mpcg killed after 60 s (status -1 then), so a hang fails the test
/// instead of stalling the suite.
Outcome run_bounded(const std::string& arguments) {
  return mpcg::test::run_mpcg_with_environment("timeout -s KILL 60 ", arguments);
}

struct Case {
  std::string yaml;     ///< the config file's text
  std::string message;  ///< what mpcg must say
};

void PrintTo(const Case& value, std::ostream* out) {
  *out << "'" << value.yaml << "'";
}

class CliLimits : public ::testing::TestWithParam<Case> {};

TEST_P(CliLimits, SimulateWithTheYamlValueExitsTwoNamingTheKey) {
  // One per process: ctest runs the cases at once.
  const fs::path dir =
      fs::temp_directory_path() / ("mpcg_test_cli_limits_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "config.yaml";
  std::ofstream(file) << GetParam().yaml;
  const Outcome outcome =
      run_bounded("simulate --config " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find(GetParam().message), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written half-way";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Issue17, CliLimits,
    ::testing::Values(
        Case{"Tp: 1e300\n", "Tp: must be in [0.1, 300] s, got 1e+300"},
        // A horizon too short to hold a sample: the predicted horizon's
        // step Tp / Nsteps could not advance (a hang in the server).
        Case{"Tp: 1e-300\n", "Tp: must be in [0.1, 300] s, got 1e-300"},
        Case{"duration: 1e300\n", "duration: must be in (0, 86400] s, got 1e+300"},
        Case{"Ts: 1e-9\n", "Ts: must be in [0.001, 10] s, got 1e-09"},
        // Each within its range, together 8.64e7 samples: std::bad_alloc, exit 1.
        Case{"duration: 86400\nTs: 0.001\n",
             "duration: duration / Ts must be <= 1000000 samples, got 86400000"},
        Case{"max-solve-time: 3600\n", "max-solve-time: must be in (0, 10] s, got 3600"},
        Case{"Nsteps: 200\nelements-per-interval: 100\ncollocation-degree: 5\n",
             "elements-per-interval: Nsteps * elements_per_interval * collocation_degree must be "
             "<= 2000"}),
    [](const ::testing::TestParamInfo<Case>& tested) {
      return "Case" + std::to_string(tested.index);
    });

TEST(CliLimitsFlags, TheSameBoundsFromTheCommandLine) {
  for (const auto& [flags, message] : std::vector<std::pair<std::string, std::string>>{
           {"--Tp 1e-300", "Tp: must be in [0.1, 300] s, got 1e-300"},
           {"--duration 86400 --Ts 0.001", "duration: duration / Ts must be <= 1000000 samples"},
           {"--max-iter 1000000", "max-iter: must be in [1, 10000], got 1000000"}}) {
    const Outcome outcome = run_bounded("simulate --out /nonexistent/never " + flags);
    EXPECT_EQ(outcome.status, 2) << flags << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(message), std::string::npos) << flags << ": " << outcome.output;
  }
}

}  // namespace
