// stageN.csv, best.yaml and the writing and reading of a tuning directory.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "format.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "mpcg/tuning/output.hpp"

namespace mpcg::tuning {

namespace {

std::string number(double value) {
  return format("%.10g", value);
}

std::string optional_number(const std::optional<double>& value) {
  return value ? number(*value) : "";
}

std::string boolean(bool value) {
  return value ? "true" : "false";
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_header() {
  std::string header =
      "stage,run,candidate,ic,Tp,Nsteps,Kd,Kbeta,Kdint,d0,beta0,status,converged,"
      "constraint_violated,candidate_eligible,candidate_rank,candidate_sigma,rank_in_ic,sigma,"
      "sigma_scaled";
  for (indices::Index index : indices::kAllIndices)
    header += std::string(",") + indices::key(index);
  for (indices::Index index : indices::kAllIndices) {
    header += std::string(",") + indices::key(index) + "_s";
  }
  return header +
         ",solver_failures,max_abs_d,max_abs_r_ref_deg,solve_median_ms,solve_p95_ms,"
         "solve_max_ms,wall_s,error\n";
}

std::string csv_row(const RunSpec& run, const RunOutcome& o, const indices::ScoredRun& scored,
                    const CandidateScore& candidate) {
  const mpc::MpcSettings& mpc = run.scenario.mpc;
  std::ostringstream row;
  row << run.stage << ',' << run.index << ',' << run.candidate << ',' << run.ic << ','
      << number(mpc.Tp) << ',' << mpc.Nsteps << ',' << number(mpc.Kd) << ',' << number(mpc.Kbeta)
      << ',' << number(mpc.Kdint) << ',' << number(run.scenario.d0) << ','
      << number(run.scenario.beta0) << ',' << o.status << ',' << boolean(o.converged) << ','
      << boolean(o.constraint_violated) << ',' << boolean(candidate.eligible) << ','
      << candidate.rank << ',' << number(candidate.sigma) << ',' << scored.rank << ','
      << number(scored.sigma) << ',' << number(scored.sigma_scaled);
  for (const auto& value : o.values) row << ',' << optional_number(value);
  for (double value : scored.scaled) row << ',' << number(value);
  row << ',' << o.solver_failures << ',' << number(o.max_abs_d) << ','
      << number(o.max_abs_r_ref_deg) << ',' << number(o.solve_median_ms) << ','
      << number(o.solve_p95_ms) << ',' << number(o.solve_max_ms) << ',' << number(o.wall_s) << ','
      << quoted(o.error) << '\n';
  return row.str();
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

std::string stage_csv(const StageData& stage, const StageScores& scores) {
  const std::vector<RunOutcome> outcomes = stage.all();
  std::string csv = csv_header();
  for (const RunSpec& run : stage.plan.runs) {
    csv +=
        csv_row(run, outcomes[run.index], scores.runs[run.index], scores.candidates[run.candidate]);
  }
  return csv;
}

std::string scenario_yaml(const scenarios::Scenario& s, const std::string& comment) {
  // scenario_json is the simulation's own list of the settings `--config`
  // reads, so settings added there reach best.yaml without a change here;
  // it leaves out a few solver and run details, added below.
  nlohmann::json settings = simulation::scenario_json(s);
  const mpc::MpcSettings& m = s.mpc;
  const std::vector<std::pair<const char*, nlohmann::json>> details = {
      {"elements-per-interval", m.elements_per_interval},
      {"tol", m.ipopt.tol},
      {"max-iter", m.ipopt.max_iter},
      {"max-solve-time", m.ipopt.max_solve_time},
      {"s0", s.s0},
      {"switch-distance", s.switch_distance},
      {"rk4-substeps", s.rk4_substeps}};
  for (const auto& [key, value] : details) {
    if (!settings.contains(key)) settings[key] = value;
  }
  // The tuned settings first, then the rest by name. JSON values are YAML
  // flow values, and nlohmann writes doubles that read back bit for bit.
  std::ostringstream y;
  y << comment;
  const std::vector<std::string> first = {"Tp",    "Nsteps", "horizon-mode", "Kd",
                                          "Kbeta", "Kdint",  "model"};
  for (const std::string& key : first) {
    if (settings.contains(key)) y << key << ": " << settings[key].dump() << "\n";
  }
  for (const auto& [key, value] : settings.items()) {
    if (std::find(first.begin(), first.end(), key) == first.end()) {
      y << key << ": " << value.dump() << "\n";
    }
  }
  return y.str();
}

std::vector<std::filesystem::path> write_outputs(const std::filesystem::path& directory,
                                                 const TuningConfig& config,
                                                 const std::string& config_text,
                                                 const TuningResults& results) {
  std::filesystem::create_directories(directory);
  std::vector<std::filesystem::path> written = {directory / "config.yaml", directory / "runs.json"};
  write_text(written[0], config_text);
  write_text(written[1], results_json(results).dump(1) + "\n");
  bool all_complete = true;
  for (const auto* stage : {&results.stage1, &results.stage2}) {
    if (!*stage) continue;
    if (!(*stage)->complete()) {
      all_complete = false;
      continue;
    }
    const StageScores scores = score_stage((*stage)->plan, (*stage)->all(), config.weights);
    written.push_back(directory / ("stage" + std::to_string((*stage)->plan.stage) + ".csv"));
    write_text(written.back(), stage_csv(**stage, scores));
  }
  if (!all_complete) return written;
  written.push_back(directory / "report.md");
  write_text(written.back(), report_markdown(config, results));
  written.push_back(directory / "best.yaml");
  write_text(written.back(),
             scenario_yaml(chosen_scenario(config, results),
                           "# mpcg tune: the chosen scenario (report.md says how it was chosen).\n"
                           "# Run it with: mpcg simulate --config best.yaml\n"));
  return written;
}

TuningResults read_results(const std::filesystem::path& directory, const TuningConfig& config) {
  const std::filesystem::path file = directory / "runs.json";
  std::ifstream in(file);
  if (!in) throw InputError("runs.json", "cannot read " + file.string());
  nlohmann::json json;
  try {
    in >> json;
  } catch (const nlohmann::json::exception& error) {
    throw InputError("runs.json", file.string() + ": " + error.what());
  }
  return results_from_json(json, config);
}

}  // namespace mpcg::tuning
