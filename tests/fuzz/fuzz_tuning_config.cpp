// A tuning config as `mpcg tune` reads it (parse_tuning_yaml with the
// command line's scenario key table), then expanded into its run lists. A
// bad config must be an InputError naming the key; an accepted one must
// hold what parse_tuning_config promises (non-empty grids of finite values,
// a valid base scenario).
#include <cmath>
#include <string>

#include "fuzz_util.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/tuning/config.hpp"
#include "mpcg/tuning/plan.hpp"

namespace {

using namespace mpcg;
using fuzz::accepts;
using fuzz::expect;

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

void check_config(const tuning::TuningConfig& config) {
  expect(config.stage1 || config.stage2, "accepted a config without stages");
  expect(accepts("validate(base)", [&] { scenarios::validate(config.base); }),
         "accepted a config whose base scenario is invalid");
  if (config.stage1) {
    expect(!config.stage1->Tp.empty() && !config.stage1->Nsteps.empty() &&
               !config.stage1->initial_conditions.empty(),
           "accepted an empty stage-1 grid");
    for (double tp : config.stage1->Tp) expect(positive(tp), "accepted a bad stage1.Tp");
    for (int n : config.stage1->Nsteps) expect(n >= 1, "accepted a bad stage1.Nsteps");
  }
  if (config.stage2) {
    for (const auto* list : {&config.stage2->Kd, &config.stage2->Kbeta, &config.stage2->Kdint}) {
      expect(!list->empty(), "accepted an empty stage-2 list");
      for (double k : *list) expect(non_negative(k), "accepted a bad stage-2 weight");
    }
  }
  for (double w : config.weights) expect(non_negative(w), "accepted a bad weight");
  expect(positive(config.limits.max_abs_d) && config.limits.max_solver_failures >= 0,
         "accepted bad limits");
}

// The run lists, unless the grids multiply out beyond what a test should hold.
void expand(const tuning::TuningConfig& config) {
  constexpr std::size_t kMaxRuns = 20000;
  if (config.stage1) {
    const auto& g = *config.stage1;
    if (g.Tp.size() * g.Nsteps.size() * g.initial_conditions.size() <= kMaxRuns) {
      tuning::StagePlan plan;
      expect(accepts("plan_stage1", [&] { plan = tuning::plan_stage1(config); }),
             "plan_stage1 rejected an accepted config");
      expect(plan.runs.size() == plan.candidates * plan.initial_conditions,
             "stage-1 plan size mismatch");
    }
  }
  if (config.stage2) {
    const auto& g = *config.stage2;
    if (g.Kd.size() * g.Kbeta.size() * g.Kdint.size() * g.initial_conditions.size() <= kMaxRuns) {
      double Tp = 0.0;
      int Nsteps = 0;
      tuning::fixed_stage2_horizon(config, Tp, Nsteps);
      tuning::StagePlan plan;
      expect(accepts("plan_stage2", [&] { plan = tuning::plan_stage2(config, Tp, Nsteps); }),
             "plan_stage2 rejected an accepted config");
      expect(plan.runs.size() == plan.candidates * plan.initial_conditions,
             "stage-2 plan size mismatch");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tuning::TuningConfig config;
  // As tune_command.cpp's parse_config: the scenario through the CLI table.
  const auto loader = [](scenarios::Scenario& scenario, const YAML::Node& settings) {
    scenarios::apply_yaml_node(scenario, settings, "fuzz.yaml (scenario)");
  };
  if (!accepts("parse_tuning_yaml",
               [&] { config = tuning::parse_tuning_yaml(text, "fuzz.yaml", loader); }))
    return 0;
  check_config(config);
  expand(config);
  return 0;
}
