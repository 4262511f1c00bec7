#include "mpcg/tuning/config.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mpcg/common/input_error.hpp"

namespace mpcg::tuning {

namespace {

std::string indexed(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

// A mapping's key as text. yaml-cpp's as<std::string>() throws its own
// BadConversion for a complex key (`? [a]: 1`); this names the mapping.
std::string key_text(const YAML::Node& key, const std::string& field) {
  if (!key.IsScalar())
    throw InputError(field.empty() ? "config" : field, "keys must be plain text");
  return key.Scalar();
}

void require_map(const YAML::Node& node, const std::string& field) {
  if (!node.IsMap()) throw InputError(field, "expected a mapping");
}

// Rejects keys outside `allowed`, so a typo ("stage1.NSteps") is an error
// rather than a silently ignored setting.
void require_known_keys(const YAML::Node& map, const std::string& field,
                        const std::vector<std::string>& allowed) {
  for (const auto& entry : map) {
    const std::string key = key_text(entry.first, field);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      // An empty key (`"": 1`) is reported under its mapping.
      const std::string mapping = field.empty() ? "config" : field;
      const std::string name = key.empty() ? mapping : field.empty() ? key : field + "." + key;
      throw InputError(name, "unknown key '" + key + "'");
    }
  }
}

double number_at(const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(field, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(field, "expected a number, got '" + node.as<std::string>() + "'");
  }
  require_finite(field, value);
  return value;
}

int integer_at(const YAML::Node& node, const std::string& field) {
  const double value = number_at(node, field);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    throw InputError(field, "expected a whole number");
  }
  return static_cast<int>(value);
}

// A non-empty list of numbers, each checked by `check`, without repeats (a
// repeated grid value would run the same candidate twice and tie with itself).
template <typename T, typename Read, typename Check>
std::vector<T> list_at(const YAML::Node& node, const std::string& field, Read read, Check check) {
  if (!node) throw InputError(field, "missing");
  if (!node.IsSequence() || node.size() == 0) throw InputError(field, "expected a non-empty list");
  std::vector<T> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const T value = read(node[i], indexed(field, i));
    check(indexed(field, i), value);
    if (std::find(values.begin(), values.end(), value) != values.end()) {
      throw InputError(indexed(field, i), "repeats an earlier value");
    }
    values.push_back(value);
  }
  return values;
}

std::vector<double> positive_list(const YAML::Node& node, const std::string& field) {
  return list_at<double>(node, field, number_at,
                         [](const std::string& f, double v) { require_positive(f, v); });
}

std::vector<double> weight_list(const YAML::Node& node, const std::string& field) {
  return list_at<double>(node, field, number_at,
                         [](const std::string& f, double v) { require_non_negative(f, v); });
}

std::vector<int> nsteps_list(const YAML::Node& node, const std::string& field) {
  return list_at<int>(node, field, integer_at, [](const std::string& f, int v) {
    if (v < 1) throw InputError(f, "must be >= 1");
  });
}

// `scenarios:` entries: the base scenario with each entry's keys, validated
// and reported under "stage2.scenarios[1].<key>".
std::vector<InitialCondition> mission_cases(const YAML::Node& node, const std::string& field,
                                            const scenarios::Scenario& base,
                                            const ScenarioLoader& load_scenario) {
  if (!node.IsSequence() || node.size() == 0) throw InputError(field, "expected a non-empty list");
  std::vector<InitialCondition> list;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = indexed(field, i);
    require_map(node[i], item);
    scenarios::Scenario mission = base;
    try {
      load_scenario(mission, node[i]);
      scenarios::validate(mission);
    } catch (const InputError& error) {
      throw InputError(item + "." + error.field(), error.reason());
    }
    list.push_back({mission.d0, mission.beta0, mission});
  }
  return list;
}

std::vector<InitialCondition> initial_conditions(const YAML::Node& node, const std::string& field,
                                                 const scenarios::Scenario& base) {
  if (!node) return {{base.d0, base.beta0, std::nullopt}};
  if (!node.IsSequence() || node.size() == 0) throw InputError(field, "expected a non-empty list");
  std::vector<InitialCondition> list;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = indexed(field, i);
    require_map(node[i], item);
    require_known_keys(node[i], item, {"d0", "beta0"});
    InitialCondition ic{base.d0, base.beta0, std::nullopt};
    if (node[i]["d0"]) ic.d0 = number_at(node[i]["d0"], item + ".d0");
    if (node[i]["beta0"]) ic.beta0 = number_at(node[i]["beta0"], item + ".beta0");
    list.push_back(ic);
  }
  return list;
}

// A stage's runs per candidate: its initial conditions or its missions.
std::vector<InitialCondition> stage_cases(const YAML::Node& stage, const std::string& name,
                                          const scenarios::Scenario& base,
                                          const ScenarioLoader& load_scenario) {
  if (stage["scenarios"] && stage["initial_conditions"]) {
    throw InputError(name + ".scenarios", "give either scenarios or initial_conditions");
  }
  if (stage["scenarios"]) {
    return mission_cases(stage["scenarios"], name + ".scenarios", base, load_scenario);
  }
  return initial_conditions(stage["initial_conditions"], name + ".initial_conditions", base);
}

Stage1Grid parse_stage1(const YAML::Node& node, const scenarios::Scenario& base,
                        const ScenarioLoader& load_scenario) {
  require_map(node, "stage1");
  require_known_keys(node, "stage1", {"Tp", "Nsteps", "initial_conditions", "scenarios"});
  return {positive_list(node["Tp"], "stage1.Tp"), nsteps_list(node["Nsteps"], "stage1.Nsteps"),
          stage_cases(node, "stage1", base, load_scenario)};
}

Stage2Grid parse_stage2(const YAML::Node& node, const scenarios::Scenario& base,
                        const ScenarioLoader& load_scenario) {
  require_map(node, "stage2");
  require_known_keys(node, "stage2",
                     {"Kd", "Kbeta", "Kdint", "initial_conditions", "scenarios", "Tp", "Nsteps"});
  Stage2Grid grid;
  grid.Kd = weight_list(node["Kd"], "stage2.Kd");
  grid.Kbeta = weight_list(node["Kbeta"], "stage2.Kbeta");
  grid.Kdint = weight_list(node["Kdint"], "stage2.Kdint");
  grid.initial_conditions = stage_cases(node, "stage2", base, load_scenario);
  if (node["Tp"]) {
    grid.Tp = number_at(node["Tp"], "stage2.Tp");
    require_positive("stage2.Tp", *grid.Tp);
  }
  if (node["Nsteps"]) {
    grid.Nsteps = integer_at(node["Nsteps"], "stage2.Nsteps");
    if (*grid.Nsteps < 1) throw InputError("stage2.Nsteps", "must be >= 1");
  }
  return grid;
}

void parse_weights(const YAML::Node& node, std::array<double, indices::kIndexCount>& weights) {
  require_map(node, "weights");
  for (const auto& entry : node) {
    const std::string key = key_text(entry.first, "weights");
    const auto& all = indices::kAllIndices;
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](indices::Index index) { return key == indices::key(index); });
    if (it == all.end()) throw InputError("weights." + key, "not an index key");
    weights[static_cast<std::size_t>(it - all.begin())] = number_at(entry.second, "weights." + key);
    require_non_negative("weights." + key, weights[static_cast<std::size_t>(it - all.begin())]);
  }
}

Limits parse_limits(const YAML::Node& node) {
  require_map(node, "limits");
  require_known_keys(node, "limits", {"max_abs_d", "max_solver_failures"});
  Limits limits;
  if (node["max_abs_d"]) {
    limits.max_abs_d = number_at(node["max_abs_d"], "limits.max_abs_d");
    require_positive("limits.max_abs_d", limits.max_abs_d);
  }
  if (node["max_solver_failures"]) {
    limits.max_solver_failures =
        integer_at(node["max_solver_failures"], "limits.max_solver_failures");
    if (limits.max_solver_failures < 0) {
      throw InputError("limits.max_solver_failures", "must be >= 0");
    }
  }
  return limits;
}

Objective parse_objective(const YAML::Node& node) {
  const std::string text = node.IsScalar() ? node.Scalar() : std::string();
  if (text == "first-leg") return Objective::kFirstLeg;
  if (text == "mission") return Objective::kMission;
  throw InputError("objective", "must be 'first-leg' or 'mission', got '" + text + "'");
}

// The `scenario:` mapping through the command line's key table; its errors
// are re-reported under "scenario.<key>".
scenarios::Scenario parse_scenario(const YAML::Node& node, const ScenarioLoader& load_scenario) {
  // What `mpcg simulate` starts from; the paper's configs say `preset: paper`.
  scenarios::Scenario scenario = scenarios::preset_scenario();
  const bool given = node && !node.IsNull();
  if (given) require_map(node, "scenario");
  try {
    if (given) load_scenario(scenario, node);
    scenarios::validate(scenario);
  } catch (const InputError& error) {
    throw InputError("scenario." + error.field(), error.reason());
  }
  return scenario;
}

}  // namespace

TuningConfig parse_tuning_config(const YAML::Node& root, const ScenarioLoader& load_scenario) {
  if (!root.IsMap()) throw InputError("config", "expected a mapping with stage1 and/or stage2");
  require_known_keys(root, "", {"scenario", "stage1", "stage2", "weights", "limits", "objective"});
  TuningConfig config;
  config.base = parse_scenario(root["scenario"], load_scenario);
  if (root["stage1"]) config.stage1 = parse_stage1(root["stage1"], config.base, load_scenario);
  if (root["stage2"]) config.stage2 = parse_stage2(root["stage2"], config.base, load_scenario);
  if (root["objective"]) config.objective = parse_objective(root["objective"]);
  if (!config.stage1 && !config.stage2) throw InputError("stage1", "missing (and no stage2)");
  if (root["weights"]) parse_weights(root["weights"], config.weights);
  if (root["limits"]) config.limits = parse_limits(root["limits"]);
  return config;
}

TuningConfig parse_tuning_yaml(const std::string& text, const std::string& source,
                               const ScenarioLoader& load_scenario) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError("config", source + ": " + error.what());
  }
  return parse_tuning_config(root, load_scenario);
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used_k = 0;
    std::size_t used_n = 0;
    shard.k = std::stoi(text.substr(0, slash), &used_k);
    shard.n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    throw InputError("shard", "expected K/N, got '" + text + "'");
  }
  if (shard.n < 1 || shard.k < 1 || shard.k > shard.n) {
    throw InputError("shard", "needs 1 <= K <= N, got '" + text + "'");
  }
  return shard;
}

}  // namespace mpcg::tuning
