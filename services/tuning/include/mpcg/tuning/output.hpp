// The files of a tuning directory:
//   config.yaml  the config, verbatim (a merge checks every part has the same)
//   runs.json    every run's raw outcome, complete stages or one shard's runs
//   stage1.csv, stage2.csv   one row per run, for each complete stage
//   report.md    Table I/II analogs beside the paper's, when all stages present are complete
//   best.yaml    the chosen scenario, in `mpcg simulate --config` keys, likewise
// Scaled values depend on the whole set, so a shard writes only config.yaml
// and runs.json; `merge` re-scores the union exactly as an unsharded run.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mpcg/tuning/tuner.hpp"

namespace mpcg::tuning {

/// runs.json's content.
nlohmann::json results_json(const TuningResults& results);

/// Reads runs.json's content back, re-planning each stage from `config`.
/// Throws mpcg::InputError ("runs.json") if it does not fit the config.
TuningResults results_from_json(const nlohmann::json& json, const TuningConfig& config);

/// One CSV row per run of a complete stage, in run order.
std::string stage_csv(const StageData& stage, const StageScores& scores);

/// report.md for complete stages.
std::string report_markdown(const TuningConfig& config, const TuningResults& results);

/// The scenario as YAML in the keys of `mpcg simulate --config`: all of
/// simulation::scenario_json plus the solver and run details it leaves out,
/// numbers exact to the last bit.
std::string scenario_yaml(const scenarios::Scenario& scenario, const std::string& comment);

/// Writes the files above into `directory` (created) and returns their paths.
std::vector<std::filesystem::path> write_outputs(const std::filesystem::path& directory,
                                                 const TuningConfig& config,
                                                 const std::string& config_text,
                                                 const TuningResults& results);

/// The journal of a tuning in progress (DIR/journal.jsonl): one line per
/// finished run, appended and flushed as it finishes, so an interrupted
/// tuning keeps its runs and `mpcg tune --resume DIR` runs only the others.
inline constexpr const char* kJournalFile = "journal.jsonl";

/// One journal line (with its newline) for run `run` of `stage`.
std::string journal_line(const StageData& stage, std::size_t run, const RunOutcome& outcome);

/// The runs a journal holds (none if the file is missing), each checked
/// against `config`'s plan; a last line cut short by a kill is ignored.
/// Throws mpcg::InputError ("resume") naming the line otherwise.
TuningResults read_journal(const std::filesystem::path& file, const TuningConfig& config);

/// Reads directory/runs.json (InputError "runs.json" if missing or broken).
TuningResults read_results(const std::filesystem::path& directory, const TuningConfig& config);

}  // namespace mpcg::tuning
