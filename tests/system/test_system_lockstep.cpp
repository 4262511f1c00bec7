// The multi-process system in lock-step: it repeats `mpcg simulate` of the
// same scenario on each vendor, and completes the lawnmower with the
// processes on mixed vendors, also from the vendors' XML files. Domains
// base + 0..4 (see CMakeLists.txt).
#include <cmath>
#include <cstdlib>
#include <optional>
#include <utility>

#include "system_test_util.hpp"

namespace mpcg::system_test {
namespace {

struct LaunchCase {
  const char* name;
  int domain;
  std::vector<std::string> vendors;
};

int launch(const fs::path& dir, int domain, const std::vector<std::string>& vendor_flags) {
  return test::launch_lockstep(dir, domain, vendor_flags, dir / "launch.out");
}

/// The recorder's summary of a default 4-leg lawnmower run in `dir`: the
/// mission complete, every line visited, the bound held. Removes `dir` if so.
void expect_lawnmower_completed(const fs::path& dir) {
  test::expect_lawnmower_summary(dir);
  EXPECT_LE(read_json(dir / "summary.json")["max_abs_r_ref_deg"].get<double>(), 20.0 + 1e-9);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

void PrintTo(const LaunchCase& c, std::ostream* out) {
  *out << c.name << " on domain " << c.domain;
}

std::string case_name(const ::testing::TestParamInfo<LaunchCase>& param) {
  return param.param.name;
}

class SameAsSimulate : public ::testing::TestWithParam<LaunchCase> {};

TEST_P(SameAsSimulate, TrajectoryMatchesTheInProcessRun) {
  const LaunchCase& c = GetParam();
  const fs::path dir = scratch(c.name);
  ASSERT_EQ(launch(dir, c.domain, c.vendors), 0) << file_text(dir / "launch.out");
  ASSERT_EQ(run("simulate",
                {bin("mpcg"), "simulate", "--config", (dir / "scenario.yaml").string(), "--out",
                 (dir / "sim").string()},
                dir / "simulate.out"),
            0);
  const std::vector<Row> system = read_log(dir / "log.csv");
  const std::vector<Row> simulated = read_log(dir / "sim" / "log.csv");
  ASSERT_EQ(system.size(), simulated.size());
  ASSERT_GT(system.size(), 1000u);
  double worst = 0.0;
  for (std::size_t i = 0; i < system.size(); ++i) {
    for (const char* key : {"t", "x", "y", "psi", "d", "beta"}) {
      worst = std::max(worst, std::abs(number(system[i], key) - number(simulated[i], key)));
    }
    EXPECT_EQ(system[i].at("line"), simulated[i].at("line")) << "row " << i;
  }
  EXPECT_LE(worst, 1e-6);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Vendors, SameAsSimulate,
    ::testing::Values(LaunchCase{"cyclone", MPCG_TEST_DOMAIN_BASE + 1, {"--dds", "cyclone"}},
                      LaunchCase{"fastdds", MPCG_TEST_DOMAIN_BASE + 2, {"--dds", "fastdds"}}),
    case_name);

class MixedVendors : public ::testing::TestWithParam<LaunchCase> {};

TEST_P(MixedVendors, CompleteTheLawnmower) {
  const LaunchCase& c = GetParam();
  const fs::path dir = scratch(c.name);
  ASSERT_EQ(launch(dir, c.domain, c.vendors), 0) << file_text(dir / "launch.out");
  expect_lawnmower_completed(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Pairs, MixedVendors,
    ::testing::Values(LaunchCase{"guidance_cyclone",
                                 MPCG_TEST_DOMAIN_BASE + 3,
                                 {"--dds", "fastdds", "--dds-guidance", "cyclone"}},
                      LaunchCase{"guidance_fastdds",
                                 MPCG_TEST_DOMAIN_BASE + 4,
                                 {"--dds", "cyclone", "--dds-guidance", "fastdds"}}),
    case_name);

// The vendors' own configuration files, as the containers use them
// (MPCG_DDS_NETWORK=default with docker/cyclonedds.xml and docker/fastdds.xml):
// every hop of the loop crosses vendors. Domain base + 0.
class EnvironmentOverride {
 public:
  void set(const char* name, const std::string& value) {
    const char* old = std::getenv(name);
    saved_.emplace_back(name, old ? std::optional<std::string>(old) : std::nullopt);
    ::setenv(name, value.c_str(), 1);
  }
  ~EnvironmentOverride() {
    for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
      if (it->second) {
        ::setenv(it->first.c_str(), it->second->c_str(), 1);
      } else {
        ::unsetenv(it->first.c_str());
      }
    }
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

TEST(VendorConfigurationFiles, MixedVendorsCompleteTheLawnmower) {
  const fs::path docker = fs::path(MPCG_SOURCE_DIR) / "docker";
  EnvironmentOverride environment;  // inherited by launch and its children
  environment.set("MPCG_DDS_NETWORK", "default");
  environment.set("CYCLONEDDS_URI", "file://" + (docker / "cyclonedds.xml").string());
  environment.set("FASTRTPS_DEFAULT_PROFILES_FILE", (docker / "fastdds.xml").string());
  const fs::path dir = scratch("vendor_files");
  ASSERT_EQ(launch(dir, MPCG_TEST_DOMAIN_BASE + 0,
                   {"--dds", "cyclone", "--dds-guidance", "fastdds", "--dds-vehicle", "fastdds"}),
            0)
      << file_text(dir / "launch.out");
  expect_lawnmower_completed(dir);
}

}  // namespace
}  // namespace mpcg::system_test

namespace mpcg::system_test {
namespace {

// The baselines are served over DDS too: a lock-step LCF and an ILOS mission
// repeat `mpcg simulate --guidance ...` of the same scenario, the low-level
// controller tracking the heading reference. One domain, run in turn.
TEST(BaselinesOverDds, RepeatTheInProcessRun) {
  for (const char* law : {"lcf", "ilos"}) {
    SCOPED_TRACE(law);
    const fs::path dir = scratch(std::string("baseline-") + law);
    const fs::path config = dir / "baseline.yaml";
    write_file(config.string(),
               std::string("guidance: ") + law +
                   "\nduration: 400\nwaypoints: [[0, 0], [20, 0], [20, 5], [0, 5], [0, 10], "
                   "[20, 10]]\n");
    ASSERT_EQ(run("launch",
                  {bin("mpcg"), "launch", "--lockstep", "--dds", "cyclone", "--domain",
                   std::to_string(MPCG_TEST_DOMAIN_BASE + 9), "--config", config.string(), "--out",
                   dir.string(), "--timeout", "200"},
                  dir / "launch.out"),
              0)
        << file_text(dir / "launch.out");
    ASSERT_EQ(
        run("simulate",
            {bin("mpcg"), "simulate", "--config", config.string(), "--out", (dir / "sim").string()},
            dir / "simulate.out"),
        0);
    const std::vector<Row> system = read_log(dir / "log.csv");
    const std::vector<Row> simulated = read_log(dir / "sim" / "log.csv");
    ASSERT_EQ(system.size(), simulated.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < system.size(); ++i) {
      for (const char* key : {"x", "y", "psi", "d"}) {
        worst = std::max(worst, std::abs(number(system[i], key) - number(simulated[i], key)));
      }
    }
    EXPECT_LE(worst, 1e-6);
    EXPECT_TRUE(read_json(dir / "summary.json")["mission_complete"].get<bool>());
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace mpcg::system_test
