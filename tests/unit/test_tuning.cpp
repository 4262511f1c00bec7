// The two-stage tuner (services/tuning): config parsing and its errors, the
// run list, run grading, the worker pool, the pick on a synthetic grid whose
// best set is known, shard + merge = unsharded, and a small real tuning end
// to end with best.yaml read back by the scenario loader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "mpcg/tuning/figures.hpp"
#include "mpcg/tuning/output.hpp"
#include "mpcg/tuning/tuner.hpp"
#include "support/field_of.hpp"

namespace mpcg::tuning {
namespace {

namespace fs = std::filesystem;
using scenarios::Scenario;

TuningConfig parse(const std::string& yaml) {
  return parse_tuning_yaml(yaml, "test.yaml", [](Scenario& s, const YAML::Node& node) {
    scenarios::apply_yaml_node(s, node, "test.yaml (scenario)");
  });
}

using test::field_of;

std::string config_field(const std::string& yaml) {
  return field_of([&] { parse(yaml); });
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh scratch directory, removed when the test ends.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("mpcg-test-tuning-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TuneOptions quiet(StageSelection stages = StageSelection::kBoth, Shard shard = {}) {
  TuneOptions options;
  options.stages = stages;
  options.shard = shard;
  options.runner.progress = false;
  options.runner.jobs = 2;
  return options;
}

// ---------------------------------------------------------------- config

constexpr const char* kConfig = R"(
scenario:
  duration: 60
  current_x: 0.3
stage1:
  Tp: [5, 20]
  Nsteps: [5, 10, 20]
  initial_conditions: [{d0: 0, beta0: 3.141592653589793}, {d0: 5}]
stage2:
  Kd: [1, 2]
  Kbeta: [0.001]
  Kdint: [0.01, 0.1]
  Tp: 30
  Nsteps: 10
weights: {H2: 2}
limits: {max_abs_d: 50, max_solver_failures: 3}
)";

TEST(TuningConfig, ParsesEverySection) {
  const TuningConfig config = parse(kConfig);
  EXPECT_DOUBLE_EQ(config.base.duration, 60.0);
  EXPECT_DOUBLE_EQ(config.base.current.x, 0.3);  // '_' stands for '-', as in --config
  ASSERT_TRUE(config.stage1 && config.stage2);
  EXPECT_EQ(config.stage1->Tp, (std::vector<double>{5, 20}));
  EXPECT_EQ(config.stage1->Nsteps, (std::vector<int>{5, 10, 20}));
  ASSERT_EQ(config.stage1->initial_conditions.size(), 2u);
  EXPECT_DOUBLE_EQ(config.stage1->initial_conditions[1].d0, 5.0);
  EXPECT_DOUBLE_EQ(config.stage1->initial_conditions[1].beta0, kPi);  // the base's
  EXPECT_EQ(config.stage2->Kdint, (std::vector<double>{0.01, 0.1}));
  ASSERT_EQ(config.stage2->initial_conditions.size(), 1u);  // default: the base's
  EXPECT_EQ(config.stage2->Tp, 30.0);
  EXPECT_EQ(config.stage2->Nsteps, 10);
  EXPECT_DOUBLE_EQ(config.weights[6], 2.0);  // H2
  EXPECT_DOUBLE_EQ(config.weights[0], 1.0);
  EXPECT_DOUBLE_EQ(config.limits.max_abs_d, 50.0);
  EXPECT_EQ(config.limits.max_solver_failures, 3);
}

TEST(TuningConfig, TheShippedPaperConfigHasThePapersGrids) {
  // tests/unit/ -> the repository root; CMake compiles with absolute paths.
  const fs::path root = fs::path(__FILE__).parent_path().parent_path().parent_path();
  const std::string text = read_file(root / "config/paper-tuning.yaml");
  ASSERT_FALSE(text.empty());
  const TuningConfig config = parse(text);
  const StagePlan one = plan_stage1(config);
  EXPECT_EQ(one.runs.size(), 60u);
  EXPECT_EQ(one.candidates, 30u);
  EXPECT_EQ(plan_stage2(config, 30, 10).runs.size(), 125u);
  EXPECT_DOUBLE_EQ(config.base.duration, 120.0);
  EXPECT_DOUBLE_EQ(config.base.mpc.Kbeta, 0.001);
}

TEST(TuningConfig, ErrorsNameTheKey) {
  const std::string stage2 = "stage2: {Kd: [1], Kbeta: [1], Kdint: [1]}\n";
  EXPECT_EQ(config_field("stage1: {Tp: [1, 5, -2], Nsteps: [1]}"), "stage1.Tp[2]");
  EXPECT_EQ(config_field("stage1: {Tp: [1, 5, x], Nsteps: [1]}"), "stage1.Tp[2]");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [1, 2.5]}"), "stage1.Nsteps[1]");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [0]}"), "stage1.Nsteps[0]");
  EXPECT_EQ(config_field("stage1: {Tp: [1, 1], Nsteps: [1]}"), "stage1.Tp[1]");
  EXPECT_EQ(config_field("stage1: {Tp: [], Nsteps: [1]}"), "stage1.Tp");
  EXPECT_EQ(config_field("stage1: {Tp: 5, Nsteps: [1]}"), "stage1.Tp");
  EXPECT_EQ(config_field("stage1: {Nsteps: [1]}"), "stage1.Tp");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [1], NSteps: [2]}"), "stage1.NSteps");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [1], initial_conditions: [{d0: a}]}"),
            "stage1.initial_conditions[0].d0");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [1], initial_conditions: [{psi0: 1}]}"),
            "stage1.initial_conditions[0].psi0");
  EXPECT_EQ(config_field("stage2: {Kd: [1], Kbeta: [-1], Kdint: [1]}"), "stage2.Kbeta[0]");
  EXPECT_EQ(config_field("stage2: {Kd: [1], Kbeta: [1]}"), "stage2.Kdint");
  EXPECT_EQ(config_field("stage2: {Kd: [1], Kbeta: [1], Kdint: [1], Nsteps: 0}"), "stage2.Nsteps");
  EXPECT_EQ(config_field(stage2 + "scenario: {Tp: -1}"), "scenario.Tp");
  EXPECT_EQ(config_field(stage2 + "scenario: {Tpp: 1}"), "scenario.Tpp");
  EXPECT_EQ(config_field(stage2 + "scenario: [1]"), "scenario");
  EXPECT_EQ(config_field(stage2 + "weights: {H3: 1}"), "weights.H3");
  EXPECT_EQ(config_field(stage2 + "weights: {H2: -1}"), "weights.H2");
  EXPECT_EQ(config_field(stage2 + "limits: {max_abs_d: 0}"), "limits.max_abs_d");
  EXPECT_EQ(config_field(stage2 + "stage3: {}"), "stage3");
  EXPECT_EQ(config_field("scenario: {Tp: 1}"), "stage1");  // no stage at all
  EXPECT_EQ(config_field("[1, 2]"), "config");
  EXPECT_EQ(config_field("stage1: {Tp: [1"), "config");  // YAML syntax
}

// Found by fuzz_tuning_config and fuzz_scenario_config: a complex key or a
// non-scalar waypoint coordinate escaped as yaml-cpp's BadConversion.
TEST(TuningConfig, ComplexKeysAndNonScalarCoordinatesNameTheField) {
  const std::string stage2 = "stage2: {Kd: [1], Kbeta: [1], Kdint: [1]}\n";
  EXPECT_EQ(config_field("? [a]: 1\n" + stage2), "config");
  EXPECT_EQ(config_field("stage1:\n  Tp: [1]\n  Nsteps: [1]\n  ? {x: 1}: 2\n"), "stage1");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [1], initial_conditions: [{? [d0]: 1}]}"),
            "stage1.initial_conditions[0]");
  EXPECT_EQ(config_field(stage2 + "weights: {? [H2]: 1}"), "weights");
  EXPECT_EQ(config_field(stage2 + "scenario: {? [Tp]: 1}"), "scenario.config");
  EXPECT_EQ(config_field(stage2 + "scenario: {waypoints: [[0, 0], [0, {y: 15}]]}"),
            "scenario.waypoints[1].y");
  EXPECT_EQ(config_field(stage2 + "scenario: {waypoints: [[[0], 0], [0, 15]]}"),
            "scenario.waypoints[0].x");
}

// Found by fuzz_tuning_config: an empty key gave an InputError with an empty field.
TEST(TuningConfig, AnEmptyKeyIsNamedUnderItsMapping) {
  const std::string stage2 = "stage2: {Kd: [1], Kbeta: [1], Kdint: [1]}\n";
  EXPECT_EQ(config_field("\"\": 1\n" + stage2), "config");
  EXPECT_EQ(config_field("stage1: {Tp: [1], Nsteps: [1], \"\": 2}"), "stage1");
  EXPECT_EQ(config_field(stage2 + "scenario: {\"\": 1}"), "scenario.config");
}

TEST(TuningConfig, ShardAndStageSelection) {
  const Shard shard = parse_shard("2/3");
  EXPECT_EQ(shard.k, 2);
  EXPECT_EQ(shard.n, 3);
  EXPECT_TRUE(shard.contains(1));
  EXPECT_TRUE(shard.contains(4));
  EXPECT_FALSE(shard.contains(2));
  for (const char* bad : {"0/3", "4/3", "3", "1/0", "a/b", "1/2x", "/2", "-1/2"}) {
    EXPECT_EQ(field_of([&] { parse_shard(bad); }), "shard") << bad;
  }
  EXPECT_EQ(parse_stage_selection("both"), StageSelection::kBoth);
  EXPECT_EQ(parse_stage_selection("2"), StageSelection::kStage2);
  EXPECT_EQ(field_of([] { parse_stage_selection("3"); }), "stage");
}

// ---------------------------------------------------------------- plan

TEST(TuningPlan, FixedOrderCandidateMajorInitialConditionMinor) {
  const TuningConfig config = parse(kConfig);
  const StagePlan plan = plan_stage1(config);
  ASSERT_EQ(plan.runs.size(), 12u);  // 2 Tp x 3 Nsteps x 2 ICs
  EXPECT_EQ(plan.candidates, 6u);
  // index = candidate * ICs + ic; Tp outer, Nsteps inner.
  const RunSpec& run = plan.runs[7];
  EXPECT_EQ(run.index, 7u);
  EXPECT_EQ(run.candidate, 3u);
  EXPECT_EQ(run.ic, 1u);
  EXPECT_DOUBLE_EQ(run.scenario.mpc.Tp, 20.0);
  EXPECT_EQ(run.scenario.mpc.Nsteps, 5);
  EXPECT_DOUBLE_EQ(run.scenario.d0, 5.0);
  EXPECT_DOUBLE_EQ(run.scenario.duration, 60.0);  // the base scenario carries over

  const StagePlan two = plan_stage2(config, 30.0, 10);
  ASSERT_EQ(two.runs.size(), 4u);
  EXPECT_DOUBLE_EQ(two.runs[3].scenario.mpc.Kd, 2.0);
  EXPECT_DOUBLE_EQ(two.runs[3].scenario.mpc.Kdint, 0.1);
  EXPECT_DOUBLE_EQ(two.runs[3].scenario.mpc.Tp, 30.0);

  double tp = 0;
  int nsteps = 0;
  fixed_stage2_horizon(config, tp, nsteps);
  EXPECT_DOUBLE_EQ(tp, 30.0);
  EXPECT_EQ(nsteps, 10);
  EXPECT_EQ(shard_indices(plan, parse_shard("3/5")), (std::vector<std::size_t>{2, 7}));
}

// ---------------------------------------------------------------- grading

simulation::RunResult finished_run(bool settled, double max_d, int failures, double r_ref) {
  simulation::RunResult result;
  simulation::LogRow row;
  row.d = max_d;
  result.log.push_back(row);
  simulation::LegResult leg;
  leg.indices.A2 = 3.0;
  leg.indices.entered_zone = true;
  leg.indices.settled = settled;
  if (settled) leg.indices.t_s = 30.0;
  result.legs.push_back(leg);
  result.solver.failures = failures;
  result.max_abs_r_ref = r_ref;
  return result;
}

TEST(TuningGrading, StatusOfAFinishedRun) {
  const Scenario scenario;
  const Limits limits;  // 100 m, no failed solve
  const double bound = scenario.r_max;
  RunOutcome ok = classify(scenario, finished_run(true, 1.0, 0, bound), limits);
  EXPECT_EQ(ok.status, "ok");
  EXPECT_TRUE(ok.converged);
  EXPECT_FALSE(ok.constraint_violated);  // at the bound is within it
  EXPECT_EQ(ok.values[3], 3.0);          // A2
  EXPECT_EQ(classify(scenario, finished_run(true, 150.0, 0, bound), limits).status, "diverged");
  EXPECT_EQ(classify(scenario, finished_run(true, NAN, 0, bound), limits).status, "diverged");
  EXPECT_EQ(classify(scenario, finished_run(true, 1.0, 1, bound), limits).status,
            "solver_failures");
  EXPECT_EQ(classify(scenario, finished_run(true, 1.0, 1, bound), {100.0, 1}).status, "ok");
  const RunOutcome unsettled = classify(scenario, finished_run(false, 1.0, 0, bound), limits);
  EXPECT_EQ(unsettled.status, "not_settled");
  EXPECT_FALSE(unsettled.converged);
  const RunOutcome over = classify(scenario, finished_run(true, 1.0, 0, 1.01 * bound), limits);
  EXPECT_EQ(over.status, "constraint_violated");
  EXPECT_TRUE(over.converged);
  EXPECT_TRUE(over.run_indices().constraint_violated);
}

// Two legs with A2 = 3 and 5 m^2 s, t_s only on the second: the mission
// objective averages each index over the legs where it is defined.
simulation::RunResult two_leg_run(bool second_settled, bool complete) {
  simulation::RunResult result = finished_run(true, 1.0, 0, 0.1);
  simulation::LegResult second;
  second.indices.A2 = 5.0;
  second.indices.entered_zone = true;
  second.indices.settled = second_settled;
  if (second_settled) second.indices.t_s = 10.0;
  result.legs.push_back(second);
  result.mission_complete = complete;
  return result;
}

TEST(TuningGrading, TheMissionObjectiveAveragesEveryIndexOverTheLegs) {
  const Scenario scenario;
  const RunOutcome first = classify(scenario, two_leg_run(true, true), {}, Objective::kFirstLeg);
  EXPECT_EQ(first.values[3], 3.0);   // A2 of the first leg
  EXPECT_EQ(first.values[8], 30.0);  // t_s
  const RunOutcome mission = classify(scenario, two_leg_run(true, true), {}, Objective::kMission);
  EXPECT_EQ(mission.status, "ok");
  EXPECT_EQ(mission.values[3], 4.0);            // (3 + 5) / 2
  EXPECT_EQ(mission.values[8], 20.0);           // (30 + 10) / 2
  EXPECT_FALSE(mission.values[0].has_value());  // H_par: on no leg
  // A leg that never settles, or a mission not completed, fails the run.
  EXPECT_EQ(classify(scenario, two_leg_run(false, true), {}, Objective::kMission).status,
            "not_settled");
  EXPECT_EQ(classify(scenario, two_leg_run(true, false), {}, Objective::kMission).status,
            "not_settled");
}

TEST(TuningConfigParse, MissionScenariosOverlayTheBaseAndKeepTheTunedSettings) {
  const TuningConfig config = parse(R"(
objective: mission
scenario: {waypoints: [[0, 0], [50, 0], [50, 10], [0, 10]], turn-radius: 5, d0: 0, beta0: 0,
           Kd: 7}
stage2:
  Kd: [1, 2]
  Kbeta: [0.1]
  Kdint: [0.01]
  Tp: 10
  Nsteps: 10
  scenarios:
    - {current-x: 0.1}
    - {navigation: gps, seed: 3, Kd: 99}
)");
  EXPECT_EQ(config.objective, Objective::kMission);
  const StagePlan plan = plan_stage2(config, 10.0, 10);
  ASSERT_EQ(plan.runs.size(), 4u);  // 2 candidates x 2 missions
  EXPECT_EQ(plan.run(0, 0).scenario.current.x, 0.1);
  EXPECT_EQ(plan.run(0, 1).scenario.navigation.sensor, navigation::SensorKind::kGps);
  EXPECT_EQ(plan.run(0, 1).scenario.current.x, config.base.current.x);
  EXPECT_EQ(plan.run(1, 1).scenario.mpc.Kd, 2.0);  // the candidate's, not the mission's 99
  EXPECT_EQ(plan.run(1, 1).scenario.mpc.Tp, 10.0);
  EXPECT_EQ(plan.run(0, 0).scenario.turn_radius, 5.0);
  EXPECT_TRUE(plan.run(0, 0).scenario.current_estimation);  // the mission preset by default
}

TEST(TuningConfigParse, BadMissionScenariosAreNamed) {
  const std::string head = "stage2: {Kd: [1], Kbeta: [1], Kdint: [1], ";
  EXPECT_EQ(config_field(head + "scenarios: [{current-x: x}]}"), "stage2.scenarios[0].current-x");
  EXPECT_EQ(config_field(head + "scenarios: [{}, {bogus: 1}]}"), "stage2.scenarios[1].bogus");
  EXPECT_EQ(config_field(head + "scenarios: []}"), "stage2.scenarios");
  EXPECT_EQ(config_field(head + "scenarios: [{}], initial_conditions: [{d0: 0}]}"),
            "stage2.scenarios");
  EXPECT_EQ(config_field("objective: best\n" + head + "}"), "objective");
}

TEST(TuningGrading, OutcomeJsonIsExact) {
  RunOutcome o = classify(Scenario{}, finished_run(true, 1.0 / 3.0, 0, 0.1), Limits{});
  o.values[4] = 0.1 + 0.2;
  o.wall_s = std::nextafter(1.0, 2.0);
  o.error = "a \"quoted\", error";
  EXPECT_EQ(outcome_from_json(nlohmann::json::parse(outcome_json(o).dump())), o);
  o.max_abs_d = INFINITY;  // JSON has no infinity: null stands for it
  EXPECT_EQ(outcome_from_json(nlohmann::json::parse(outcome_json(o).dump())), o);
}

// ---------------------------------------------------------------- runner

RunOutcome tagged(const Scenario& s) {
  RunOutcome o;
  o.converged = true;
  o.values[0] = s.mpc.Tp;
  return o;
}

TEST(TuningRunner, ResultsInInputOrderWhateverTheTiming) {
  std::vector<Scenario> scenarios(8);
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    scenarios[i].mpc.Tp = 1.0 + static_cast<double>(i);
  // The early runs take longest, so they finish last.
  const RunFunction slow_first = [](const Scenario& s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(90 - 10 * s.mpc.Tp)));
    return tagged(s);
  };
  RunnerOptions options;
  options.jobs = 3;
  options.progress = false;
  const std::vector<RunOutcome> outcomes = run_all(scenarios, slow_first, options);
  ASSERT_EQ(outcomes.size(), scenarios.size());
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    EXPECT_EQ(outcomes[i].values[0], 1.0 + static_cast<double>(i));
}

TEST(TuningRunner, AThrowingOrCrashingRunFailsOnlyItself) {
  std::vector<Scenario> scenarios(6);
  for (std::size_t i = 0; i < scenarios.size(); ++i) scenarios[i].mpc.Tp = static_cast<double>(i);
  const RunFunction run = [](const Scenario& s) {
    if (s.mpc.Tp == 1.0) throw std::runtime_error("solver exploded");
    if (s.mpc.Tp == 3.0) std::abort();  // the worker process dies
    return tagged(s);
  };
  RunnerOptions options;
  options.jobs = 2;
  options.progress = false;
  const std::vector<RunOutcome> outcomes = run_all(scenarios, run, options);
  EXPECT_EQ(outcomes[1].status, "error");
  EXPECT_EQ(outcomes[1].error, "solver exploded");
  EXPECT_FALSE(outcomes[1].converged);
  EXPECT_EQ(outcomes[3].status, "error");
  EXPECT_NE(outcomes[3].error.find("signal 6"), std::string::npos) << outcomes[3].error;
  for (std::size_t i : {0u, 2u, 4u, 5u}) EXPECT_EQ(outcomes[i].values[0], static_cast<double>(i));
}

TEST(TuningRunner, ProgressLinesWhenNotATerminal) {
  std::vector<Scenario> scenarios(10);
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  RunnerOptions options;
  options.jobs = 2;
  options.progress_stream = stream;
  options.label = "stage 9";
  run_all(scenarios, tagged, options);
  std::rewind(stream);
  std::string text;
  for (int c = std::fgetc(stream); c != EOF; c = std::fgetc(stream)) text += static_cast<char>(c);
  std::fclose(stream);
  // One line per decile reached; two answers in one wake-up share a line.
  const auto lines = std::count(text.begin(), text.end(), '\n');
  EXPECT_GE(lines, 1);
  EXPECT_LE(lines, 10);
  EXPECT_EQ(text.rfind("stage 9: ", 0), 0u) << text;
  EXPECT_NE(text.find("stage 9: 10/10 runs (100 %), elapsed"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);  // no bar redrawing into a file
}

// ---------------------------------------------------------------- synthetic tuning

// A response that is best at Tp = 20, Nsteps = 10 (stage 1) and at Kd = 2,
// Kbeta = 2, Kdint = 0.1 (stage 2), a little worse from d0 = 5. Tp = 60 has
// the best values of all but never settles, so it must not be picked; one
// candidate throws. Times are fixed so whole files compare equal.
RunOutcome synthetic(const Scenario& s) {
  const mpc::MpcSettings& m = s.mpc;
  if (m.Tp == 5.0 && m.Nsteps == 20) throw std::runtime_error("synthetic failure");
  const double miss = std::abs(std::log(m.Tp / 20.0)) + std::abs(m.Nsteps - 10) / 10.0 +
                      std::abs(std::log(m.Kd / 2.0)) + std::abs(std::log(m.Kbeta / 2.0)) +
                      std::abs(std::log(m.Kdint / 0.1)) + 0.1 * s.d0;
  RunOutcome o;
  o.converged = m.Tp != 60.0;
  o.status = o.converged ? "ok" : "not_settled";
  for (std::size_t j = 0; j < indices::kAllIndices.size(); ++j) {
    const bool larger = indices::larger_is_better(indices::kAllIndices[j]);
    const double value = larger ? 1.0 / (1.0 + miss) : 1.0 + miss;
    o.values[j] = o.converged ? value : (larger ? 2.0 : 0.5);
  }
  o.solve_median_ms = 0.1 * m.Nsteps;
  o.solve_p95_ms = 0.2 * m.Nsteps;
  o.solve_max_ms = 0.3 * m.Nsteps;
  o.wall_s = 0.01 * m.Tp;
  return o;
}

constexpr const char* kSyntheticConfig = R"(
scenario: {duration: 30}
stage1:
  Tp: [5, 20, 60]
  Nsteps: [5, 10, 20]
  initial_conditions: [{d0: 0}, {d0: 5}]
stage2:
  Kd: [1, 2, 5]
  Kbeta: [0.1, 2]
  Kdint: [0.01, 0.1]
)";

TEST(TuningSynthetic, PicksTheKnownBestSetAndRanksFailuresLast) {
  const TuningConfig config = parse(kSyntheticConfig);
  const TuningResults results = tune(config, quiet(), synthetic);
  ASSERT_TRUE(results.stage1 && results.stage2);
  ASSERT_TRUE(results.stage1->complete() && results.stage2->complete());
  // Stage 2 ran at the stage-1 pick.
  EXPECT_DOUBLE_EQ(results.stage2->plan.Tp, 20.0);
  EXPECT_EQ(results.stage2->plan.Nsteps, 10);
  const Scenario chosen = chosen_scenario(config, results);
  EXPECT_DOUBLE_EQ(chosen.mpc.Tp, 20.0);
  EXPECT_EQ(chosen.mpc.Nsteps, 10);
  EXPECT_DOUBLE_EQ(chosen.mpc.Kd, 2.0);
  EXPECT_DOUBLE_EQ(chosen.mpc.Kbeta, 2.0);
  EXPECT_DOUBLE_EQ(chosen.mpc.Kdint, 0.1);
  EXPECT_DOUBLE_EQ(chosen.d0, 0.0);  // the base's initial condition, not an IC of the grid

  const StageScores scores =
      score_stage(results.stage1->plan, results.stage1->all(), config.weights);
  EXPECT_EQ(scores.candidates[4].rank, 1);  // Tp 20, Nsteps 10
  EXPECT_TRUE(scores.candidates[4].eligible);
  // The three Tp = 60 candidates score best of all but did not converge; the
  // failed Tp = 5, Nsteps = 20 one has no values at all: the last four.
  for (std::size_t c : {2u, 6u, 7u, 8u}) {
    EXPECT_FALSE(scores.candidates[c].eligible);
    EXPECT_GT(scores.candidates[c].rank, 5);
  }
  EXPECT_EQ(results.stage1->outcomes[5]->status, "error");  // candidate 2, d0 = 5
  EXPECT_EQ(results.stage1->outcomes[5]->error, "synthetic failure");
  EXPECT_NEAR(scores.candidates[6].sigma, 100.0, 1e-9);
}

TEST(TuningSynthetic, StageTwoAloneUsesTheFixedHorizonAndStageOneFrom) {
  TuningConfig config = parse(kSyntheticConfig);
  config.stage2->Tp = 60.0;
  config.stage2->Nsteps = 5;
  TuningResults alone = tune(config, quiet(StageSelection::kStage2), synthetic);
  EXPECT_FALSE(alone.stage1);
  EXPECT_DOUBLE_EQ(alone.stage2->plan.Tp, 60.0);
  EXPECT_EQ(chosen_scenario(config, alone).mpc.Nsteps, 5);

  TuneOptions from = quiet(StageSelection::kStage2);
  from.stage1_from = tune(config, quiet(StageSelection::kStage1), synthetic).stage1;
  const TuningResults picked = tune(config, from, synthetic);
  EXPECT_DOUBLE_EQ(picked.stage2->plan.Tp, 20.0);
  EXPECT_TRUE(picked.stage1);  // carried into the results, for the report
}

TEST(TuningSynthetic, ErrorsOfTheStageSelection) {
  const TuningConfig config = parse(kSyntheticConfig);
  EXPECT_EQ(field_of([&] {
              tune(config, quiet(StageSelection::kBoth, {1, 3}), synthetic);
            }),
            "shard");
  const TuningConfig only_two = parse("stage2: {Kd: [1], Kbeta: [1], Kdint: [1]}");
  EXPECT_EQ(field_of([&] { tune(only_two, quiet(), synthetic); }), "stage1");
}

TEST(TuningSynthetic, FigureRunsAreTheBestPerTpAndTheBestSix) {
  const TuningConfig config = parse(kSyntheticConfig);
  const TuningResults results = tune(config, quiet(), synthetic);
  const std::vector<FigureRun> runs = figure_runs(config, results);
  ASSERT_EQ(runs.size(), 3u * 2u + 6u);  // 3 Tp x 2 ICs (Fig. 2a/2b), best 6 of stage 2 (Fig. 3)
  EXPECT_EQ(runs[1].group, "stage1-ic0");
  EXPECT_EQ(runs[1].spec.candidate, 4u);  // Tp 20's best is Nsteps 10
  EXPECT_EQ(runs[1].label, "Tp = 20 s, Nsteps = 10");
  EXPECT_EQ(runs[4].group, "stage1-ic1");
  EXPECT_EQ(runs[4].spec.ic, 1u);
  EXPECT_EQ(runs[6].group, "stage2");
  EXPECT_EQ(runs[6].label, "#1: Kd = 2, Kbeta = 2, Kdint = 0.1");
  EXPECT_EQ(runs[6].spec.stage, 2);
}

std::vector<std::string> output_files() {
  return {"stage1.csv", "stage2.csv", "report.md", "best.yaml", "runs.json"};
}

// Sharded N = 3, run by run through the files a shard writes, then merged:
// every output file equals the unsharded run's, byte for byte.
TEST(TuningSynthetic, ShardedThenMergedEqualsUnsharded) {
  const TuningConfig config = parse(kSyntheticConfig);
  ScratchDir dir("shards");
  write_outputs(dir.path() / "whole", config, kSyntheticConfig, tune(config, quiet(), synthetic));

  // Stage 1 in three shards, merged; stage 2 from the merged pick in three
  // shards; then everything merged, as a Slurm array would do it.
  std::vector<TuningResults> stage1_parts;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir.path() / ("s1-" + std::to_string(k));
    write_outputs(out, config, kSyntheticConfig,
                  tune(config, quiet(StageSelection::kStage1, {k, 3}), synthetic));
    EXPECT_FALSE(fs::exists(out / "stage1.csv"));  // a shard alone cannot be scaled
    stage1_parts.push_back(read_results(out, config));
  }
  const TuningResults stage1 = merge_results(stage1_parts);
  std::vector<TuningResults> all_parts = {stage1};
  for (int k = 1; k <= 3; ++k) {
    TuneOptions options = quiet(StageSelection::kStage2, {k, 3});
    options.stage1_from = stage1.stage1;
    const fs::path out = dir.path() / ("s2-" + std::to_string(k));
    write_outputs(out, config, kSyntheticConfig, tune(config, options, synthetic));
    all_parts.push_back(read_results(out, config));
  }
  write_outputs(dir.path() / "merged", config, kSyntheticConfig, merge_results(all_parts));
  for (const std::string& file : output_files()) {
    const std::string whole = read_file(dir.path() / "whole" / file);
    EXPECT_FALSE(whole.empty()) << file;
    EXPECT_EQ(read_file(dir.path() / "merged" / file), whole) << file;
  }
}

TEST(TuningSynthetic, MergeRejectsMissingAndConflictingRuns) {
  const TuningConfig config = parse(kSyntheticConfig);
  const TuningResults one = tune(config, quiet(StageSelection::kStage1, {1, 2}), synthetic);
  EXPECT_EQ(field_of([&] { merge_results({one}); }), "merge");  // shard 2/2 missing
  TuningResults two = tune(config, quiet(StageSelection::kStage1, {2, 2}), synthetic);
  EXPECT_NO_THROW(merge_results({one, two, one}));  // the same record twice is fine
  TuningResults changed = one;
  changed.stage1->outcomes[0]->wall_s += 1.0;
  EXPECT_EQ(field_of([&] { merge_results({one, two, changed}); }), "merge");
}

TEST(TuningSynthetic, RunsJsonFromAnotherConfigIsRejected) {
  const TuningConfig config = parse(kSyntheticConfig);
  const nlohmann::json json = results_json(tune(config, quiet(StageSelection::kStage1), synthetic));
  std::string other = kSyntheticConfig;
  other.replace(other.find("[5, 20, 60]"), 11, "[5, 30, 60]");
  EXPECT_EQ(field_of([&] { results_from_json(json, parse(other)); }), "runs.json");
}

// ---------------------------------------------------------------- real runs

// A CSV with the timing columns blanked: everything else of a real run is
// deterministic (the solve budget is far above any solve).
std::string without_times(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::vector<std::size_t> timing;
  std::string out;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].find("_ms") != std::string::npos || cells[i] == "wall_s") timing.push_back(i);
      }
      header = false;
    }
    for (std::size_t i : timing) {
      if (i < cells.size()) cells[i].clear();
    }
    for (const std::string& cell : cells) out += cell + ",";
    out += "\n";
  }
  return out;
}

constexpr const char* kRealShardConfig = R"(
scenario: {duration: 30}
stage1:
  Tp: [10, 30]
  Nsteps: [10]
  initial_conditions: [{d0: 0}, {d0: 5}]
)";

// Real closed loops: two worker processes unsharded, against two shards run
// one worker each: the same table apart from the times. This is also the
// check that parallel runs do not disturb each other.
TEST(TuningReal, ShardedThenMergedEqualsUnsharded) {
  const TuningConfig config = parse(kRealShardConfig);
  const RunFunction run = closed_loop_runner(config.limits);
  ScratchDir dir("real-shards");
  write_outputs(dir.path() / "whole", config, kRealShardConfig,
                tune(config, quiet(StageSelection::kStage1), run));
  std::vector<TuningResults> parts;
  for (int k = 1; k <= 2; ++k) {
    TuneOptions options = quiet(StageSelection::kStage1, {k, 2});
    options.runner.jobs = 1;
    parts.push_back(tune(config, options, run));
  }
  write_outputs(dir.path() / "merged", config, kRealShardConfig, merge_results(parts));
  const std::string whole = read_file(dir.path() / "whole" / "stage1.csv");
  EXPECT_EQ(std::count(whole.begin(), whole.end(), '\n'), 5);
  EXPECT_EQ(without_times(read_file(dir.path() / "merged" / "stage1.csv")), without_times(whole));
  EXPECT_EQ(read_file(dir.path() / "merged" / "best.yaml"),
            read_file(dir.path() / "whole" / "best.yaml"));
}

constexpr const char* kRealConfig = R"(
scenario: {duration: 60}
stage1:
  Tp: [10, 30]
  Nsteps: [5, 10]
stage2:
  Kd: [1, 2]
  Kbeta: [0.001, 2]
  Kdint: [0.1]
)";

TEST(TuningReal, SmallTwoStageTuningEndToEnd) {
  const TuningConfig config = parse(kRealConfig);
  ScratchDir dir("real");
  const TuningResults results = tune(config, quiet(), closed_loop_runner(config.limits));
  write_outputs(dir.path(), config, kRealConfig, results);
  for (const std::string& file : output_files()) EXPECT_TRUE(fs::exists(dir.path() / file)) << file;
  EXPECT_EQ(read_file(dir.path() / "config.yaml"), kRealConfig);

  const std::string report = read_file(dir.path() / "report.md");
  EXPECT_NE(report.find("analog of Table I"), std::string::npos);
  EXPECT_NE(report.find("analog of Table II"), std::string::npos);
  EXPECT_NE(report.find("paper #5"), std::string::npos);  // Tp = 30 beside the paper's row
  EXPECT_NE(report.find("## Chosen parameters"), std::string::npos);

  const std::string stage1 = read_file(dir.path() / "stage1.csv");
  EXPECT_EQ(std::count(stage1.begin(), stage1.end(), '\n'), 5);  // header + 2 x 2
  EXPECT_EQ(stage1.rfind("stage,run,candidate,ic,Tp,Nsteps,", 0), 0u);

  // best.yaml is what `mpcg simulate --config` reads, and it gives back the
  // chosen scenario.
  const Scenario chosen = chosen_scenario(config, results);
  Scenario loaded;
  loaded.mpc.Tp = 1.0;  // anything it does not overwrite would show
  scenarios::apply_yaml_file(loaded, dir.path() / "best.yaml");
  scenarios::validate(loaded);
  EXPECT_EQ(simulation::scenario_json(loaded), simulation::scenario_json(chosen));
  EXPECT_EQ(scenario_yaml(loaded, ""), scenario_yaml(chosen, ""));
  const std::string best = read_file(dir.path() / "best.yaml");
  for (const scenarios::SettingSpec& spec : scenarios::scenario_settings()) {
    EXPECT_NE(best.find("\n" + spec.key + ": "), std::string::npos) << spec.key;
  }
}

}  // namespace
}  // namespace mpcg::tuning
