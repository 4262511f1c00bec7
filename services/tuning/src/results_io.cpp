// runs.json: the raw outcomes, the one input a merge needs besides the config.
// nlohmann writes doubles so that they read back bit for bit, which is what
// makes a merge score exactly as the unsharded run did.
#include <fstream>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/tuning/output.hpp"

namespace mpcg::tuning {

namespace {

constexpr const char* kFormat = "mpcg-tune-runs/1";

using nlohmann::json;

// A run's record: where it sits in the plan and what its parameters were
// (for people reading the file, and to check it against the config on
// reading), then the outcome.
json run_record(const RunSpec& spec, const RunOutcome& outcome) {
  const mpc::MpcSettings& mpc = spec.scenario.mpc;
  json record = {{"index", spec.index},    {"candidate", spec.candidate},
                 {"ic", spec.ic},          {"Tp", mpc.Tp},
                 {"Nsteps", mpc.Nsteps},   {"Kd", mpc.Kd},
                 {"Kbeta", mpc.Kbeta},     {"Kdint", mpc.Kdint},
                 {"d0", spec.scenario.d0}, {"beta0", spec.scenario.beta0}};
  record["outcome"] = outcome_json(outcome);
  return record;
}

json stage_json(const StageData& data) {
  json runs = json::array();
  for (std::size_t i = 0; i < data.outcomes.size(); ++i) {
    if (data.outcomes[i]) runs.push_back(run_record(data.plan.runs[i], *data.outcomes[i]));
  }
  return {{"stage", data.plan.stage},
          {"Tp", data.plan.Tp},
          {"Nsteps", data.plan.Nsteps},
          {"total", data.plan.runs.size()},
          {"shard", std::to_string(data.shard.k) + "/" + std::to_string(data.shard.n)},
          {"runs", runs}};
}

// The record must describe the run the config puts at its index; anything
// else means the runs.json came from another config.
void check_fits(const json& record, const RunSpec& spec) {
  const mpc::MpcSettings& mpc = spec.scenario.mpc;
  const bool fits =
      record.at("Tp").get<double>() == mpc.Tp && record.at("Nsteps").get<int>() == mpc.Nsteps &&
      record.at("Kd").get<double>() == mpc.Kd && record.at("Kbeta").get<double>() == mpc.Kbeta &&
      record.at("Kdint").get<double>() == mpc.Kdint &&
      record.at("d0").get<double>() == spec.scenario.d0 &&
      record.at("beta0").get<double>() == spec.scenario.beta0;
  if (!fits) {
    throw InputError("runs.json", "stage " + std::to_string(spec.stage) + " run " +
                                      std::to_string(spec.index) + " does not fit the config");
  }
}

StageData stage_from_json(const json& j, const TuningConfig& config) {
  const int stage = j.at("stage").get<int>();
  if (stage != 1 && stage != 2) throw InputError("runs.json", "unknown stage");
  StageData data;
  data.plan = stage == 1 ? plan_stage1(config)
                         : plan_stage2(config, j.at("Tp").get<double>(), j.at("Nsteps").get<int>());
  if (j.at("total").get<std::size_t>() != data.plan.runs.size()) {
    throw InputError("runs.json", "stage " + std::to_string(stage) + " has another run count");
  }
  data.shard = parse_shard(j.at("shard").get<std::string>());
  data.outcomes.resize(data.plan.runs.size());
  for (const json& record : j.at("runs")) {
    const std::size_t index = record.at("index").get<std::size_t>();
    if (index >= data.outcomes.size()) throw InputError("runs.json", "run index out of range");
    check_fits(record, data.plan.runs[index]);
    data.outcomes[index] = outcome_from_json(record.at("outcome"));
  }
  return data;
}

}  // namespace

nlohmann::json results_json(const TuningResults& results) {
  json stages = json::array();
  if (results.stage1) stages.push_back(stage_json(*results.stage1));
  if (results.stage2) stages.push_back(stage_json(*results.stage2));
  return {{"format", kFormat}, {"stages", stages}};
}

TuningResults results_from_json(const nlohmann::json& json, const TuningConfig& config) {
  TuningResults results;
  try {
    if (json.at("format").get<std::string>() != kFormat) {
      throw InputError("runs.json", "not a " + std::string(kFormat) + " file");
    }
    for (const nlohmann::json& stage : json.at("stages")) {
      StageData data = stage_from_json(stage, config);
      (data.plan.stage == 1 ? results.stage1 : results.stage2) = std::move(data);
    }
  } catch (const nlohmann::json::exception& error) {
    throw InputError("runs.json", error.what());
  }
  return results;
}

std::string journal_line(const StageData& stage, std::size_t run, const RunOutcome& outcome) {
  const json line = {{"stage", stage.plan.stage},
                     {"Tp", stage.plan.Tp},
                     {"Nsteps", stage.plan.Nsteps},
                     {"total", stage.plan.runs.size()},
                     {"run", run_record(stage.plan.runs.at(run), outcome)}};
  return line.dump() + "\n";
}

TuningResults read_journal(const std::filesystem::path& file, const TuningConfig& config) {
  TuningResults results;
  std::ifstream in(file, std::ios::binary);
  if (!in) return results;  // nothing finished yet
  std::string text;
  for (std::size_t number = 1; std::getline(in, text); ++number) {
    // The last line of a tuning killed while writing it has no newline.
    if (in.eof()) break;
    const std::string where = file.string() + " line " + std::to_string(number);
    try {
      const json line = json::parse(text);
      const int stage = line.at("stage").get<int>();
      if (stage != 1 && stage != 2) throw InputError("resume", where + ": unknown stage");
      std::optional<StageData>& data = stage == 1 ? results.stage1 : results.stage2;
      const double tp = line.at("Tp").get<double>();
      const int nsteps = line.at("Nsteps").get<int>();
      if (!data || data->plan.Tp != tp || data->plan.Nsteps != nsteps) {
        // Stage 2 at another horizon is another plan: the newest counts.
        data.emplace();
        data->plan = stage == 1 ? plan_stage1(config) : plan_stage2(config, tp, nsteps);
        data->outcomes.resize(data->plan.runs.size());
      }
      const json& record = line.at("run");
      const std::size_t index = record.at("index").get<std::size_t>();
      if (line.at("total").get<std::size_t>() != data->plan.runs.size() ||
          index >= data->outcomes.size()) {
        throw InputError("resume", where + ": does not fit the config");
      }
      check_fits(record, data->plan.runs[index]);
      data->outcomes[index] = outcome_from_json(record.at("outcome"));
    } catch (const json::exception& error) {
      throw InputError("resume", where + ": " + error.what());
    } catch (const InputError& error) {
      throw InputError("resume", where + ": " + error.reason());
    }
  }
  return results;
}

}  // namespace mpcg::tuning
