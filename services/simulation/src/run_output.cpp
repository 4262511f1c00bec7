#include "mpcg/simulation/run_output.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"

namespace mpcg::simulation {

namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::ofstream open_for_writing(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return out;
}

bool has_estimates(const std::vector<LogRow>& log) {
  return std::any_of(log.begin(), log.end(), [](const LogRow& row) { return row.estimate; });
}

/// The estimate's cells after a row's others (NaN before the first estimate).
void write_estimate_cells(std::ostream& out, const std::optional<EstimateColumns>& estimate) {
  char buffer[160];
  if (estimate) {
    std::snprintf(buffer, sizeof buffer, ",%.17g,%.17g,%.17g,%.17g,%d,%d", estimate->nu_x,
                  estimate->nu_y, estimate->sigma_x, estimate->sigma_y, estimate->valid ? 1 : 0,
                  estimate->samples);
  } else {
    std::snprintf(buffer, sizeof buffer, ",nan,nan,nan,nan,0,0");
  }
  out << buffer;
}

}  // namespace

const std::vector<const char*>& estimate_log_columns() {
  static const std::vector<const char*> columns = {"nu_x_hat",   "nu_y_hat", "nu_x_sigma",
                                                   "nu_y_sigma", "nu_valid", "nu_samples"};
  return columns;
}

const std::vector<const char*>& log_columns() {
  static const std::vector<const char*> columns = {"t",          "x",
                                                   "y",          "psi",
                                                   "u",          "r",
                                                   "r_ref",      "s",
                                                   "d",          "beta",
                                                   "d_int",      "line",
                                                   "solve_ms",   "solver_status",
                                                   "iterations", "reference_source",
                                                   "psi_ref",    "x_nav",
                                                   "y_nav",      "fix",
                                                   "fix_x",      "fix_y"};
  return columns;
}

void write_log_csv(const std::filesystem::path& file, const std::vector<LogRow>& log) {
  LogCsvWriter writer(file, has_estimates(log), false);
  for (const LogRow& row : log) writer.write(row);
  writer.flush();
}

LogCsvWriter::LogCsvWriter(const std::filesystem::path& file, bool estimates, bool notes)
    : file_(file), out_(open_for_writing(file)), estimates_(estimates), notes_(notes) {
  const auto& columns = log_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  if (estimates_) {
    for (const char* column : estimate_log_columns()) out_ << ',' << column;
  }
  if (notes_) out_ << ",note";
  out_ << '\n';
}

void LogCsvWriter::write(const LogRow& row) {
  char buffer[512];
  // %.17g keeps every double exact, so a log re-read gives the same indices.
  std::snprintf(
      buffer, sizeof buffer,
      "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.6f,%s,%d,%s,"
      "%.17g,%.17g,%.17g,%d,%.17g,%.17g",
      row.t, row.x, row.y, row.psi, row.u, row.r, row.r_ref, row.s, row.d, row.beta, row.d_int,
      row.line, row.solve_ms, row.solver_status.c_str(), row.iterations,
      row.reference_source.c_str(), row.psi_ref, row.x_nav, row.y_nav, row.fix, row.fix_x,
      row.fix_y);
  out_ << buffer;
  if (estimates_) write_estimate_cells(out_, row.estimate);
  if (notes_) out_ << ',' << row.note;
  out_ << '\n';
  ++rows_;
}

void LogCsvWriter::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error("error writing " + file_.string());
}

std::vector<LogRow> usable_rows(std::vector<LogRow> log, SkippedRows* skipped) {
  SkippedRows counts;
  std::vector<LogRow> kept;
  kept.reserve(log.size());
  for (LogRow& row : log) {
    if (row.note.find("no_guidance") != std::string::npos) {
      ++counts.no_guidance;
    } else if (!kept.empty() && !(row.t > kept.back().t)) {
      ++counts.time_back;
    } else {
      kept.push_back(std::move(row));
    }
  }
  if (skipped != nullptr) *skipped = counts;
  return kept;
}

nlohmann::json indices_json(const indices::EpisodeIndices& e) {
  nlohmann::json j;
  for (indices::Index index : indices::kAllIndices)
    j[indices::key(index)] = optional_json(e.get(index));
  return j;
}

nlohmann::json scenario_json(const scenarios::Scenario& s) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (const path::Point& p : s.waypoints) waypoints.push_back({p.x, p.y});
  return {
      {"preset", scenarios::to_string(s.preset)},
      {"Tp", s.mpc.Tp},
      {"Nsteps", s.mpc.Nsteps},
      {"horizon-mode", mpc::to_string(s.mpc.horizon_mode)},
      {"Kd", s.mpc.Kd},
      {"Kbeta", s.mpc.Kbeta},
      {"Kdint", s.mpc.Kdint},
      {"model", mpc::to_string(s.mpc.model)},
      {"no-dint", !s.mpc.use_dint},
      {"nu-hat", s.mpc.nu_hat},
      {"d-int-zone", s.mpc.d_int_zone},
      {"collocation-degree", s.mpc.collocation_degree},
      {"d0", s.d0},
      {"beta0", s.beta0},
      {"U", s.U},
      {"current-x", s.current.x},
      {"current-y", s.current.y},
      {"rmax-deg", rad_to_deg(s.r_max)},
      {"Ts", s.Ts},
      {"duration", s.duration},
      {"epsilon", s.epsilon},
      {"vehicle", scenarios::to_string(s.vehicle)},
      {"waypoints", waypoints},
      {"turn-radius", s.turn_radius},
      {"path-model", s.mpc.path_model},
      {"current-estimation", s.current_estimation ? "on" : "off"},
      {"current-estimator-fix-sigma", s.current_estimator.fix_sigma},
      {"current-estimator-current-noise", s.current_estimator.filter.current_noise},
      {"current-estimator-initial-current-sigma", s.current_estimator.filter.initial_current_sigma},
      {"current-estimator-gate", s.current_estimator.filter.gate},
      {"current-estimator-max-gap", s.current_estimator.max_gap},
      {"current-estimator-min-samples", s.current_estimator.min_samples},
      {"current-estimator-valid-sigma", s.current_estimator.valid_sigma},
      {"guidance", guidance::to_string(s.guidance)},
      {"lcf-approach-angle-deg", rad_to_deg(s.lcf.approach_angle)},
      {"lcf-k-delta", s.lcf.k_delta},
      {"lcf-k-target", s.lcf.k_target},
      {"los-lookahead", s.ilos.lookahead},
      {"ilos-sigma", s.ilos.sigma},
      {"navigation", navigation::to_string(s.navigation.sensor)},
      {"seed", s.navigation.seed},
      {"position-noise", s.navigation.position_sigma},
      {"heading-noise-deg", rad_to_deg(s.navigation.heading_sigma)},
      {"yaw-rate-noise-deg", rad_to_deg(s.navigation.yaw_rate_sigma)},
      {"surge-noise", s.navigation.surge_sigma}};
}

nlohmann::json legs_json(const std::vector<LegResult>& legs) {
  nlohmann::json out = nlohmann::json::array();
  for (const LegResult& leg : legs) {
    nlohmann::json entry = indices_json(leg.indices);
    entry["line"] = leg.line;
    entry["entered_zone"] = leg.indices.entered_zone;
    entry["settled"] = leg.indices.settled;
    entry["max_abs_r_deg"] = leg.indices.max_abs_r_deg;
    entry["frac_over_bound"] = leg.indices.frac_over_bound;
    out.push_back(entry);
  }
  return out;
}

nlohmann::json navigation_json(const navigation::NavigationStatistics& n) {
  return {{"fixes", n.fixes},           {"rejected", n.rejected},
          {"outliers", n.outliers},     {"outliers_rejected", n.outliers_rejected},
          {"max_error_m", n.max_error}, {"rms_error_m", n.rms_error}};
}

namespace {

nlohmann::json current_estimate_json(const std::vector<LogRow>& log) {
  nlohmann::json first_valid_t = nullptr;
  const LogRow* last = nullptr;
  for (const LogRow& row : log) {
    if (!row.estimate) continue;
    if (row.estimate->valid && first_valid_t.is_null()) first_valid_t = row.t;
    last = &row;
  }
  if (last == nullptr) return nullptr;
  const EstimateColumns& e = *last->estimate;
  return {{"nu_x", e.nu_x},       {"nu_y", e.nu_y},
          {"sigma_x", e.sigma_x}, {"sigma_y", e.sigma_y},
          {"valid", e.valid},     {"samples", e.samples},
          {"t", last->t},         {"first_valid_t", first_valid_t}};
}

}  // namespace

nlohmann::json summary_json(const scenarios::Scenario& scenario, const RunResult& result) {
  const nlohmann::json legs = legs_json(result.legs);
  const SolverStatistics& solver = result.solver;
  nlohmann::json summary = {
      {"indices",
       result.legs.empty() ? nlohmann::json(nullptr) : indices_json(result.legs.front().indices)},
      {"legs", legs},
      {"solver",
       {{"median_ms", solver.median_ms},
        {"p95_ms", solver.p95_ms},
        {"p99_ms", solver.p99_ms},
        {"max_ms", solver.max_ms},
        {"failures", solver.failures},
        {"samples", solver.samples},
        {"mean_iterations", solver.mean_iterations}}},
      {"max_abs_r_ref_deg", rad_to_deg(result.max_abs_r_ref)},
      {"mission_complete", result.mission_complete},
      {"lines_completed", lines_completed(result)},
      {"navigation", navigation_json(result.navigation)},
      {"wall_s", result.wall_s},
      {"scenario", scenario_json(scenario)}};
  // Only with an estimate: a run without one keeps today's summary.
  if (has_estimates(result.log)) summary["current_estimate"] = current_estimate_json(result.log);
  return summary;
}

const std::vector<std::string>& run_result_files() {
  static const std::vector<std::string> files = {"log.csv", "summary.json"};
  return files;
}

void prepare_run_directory(const std::filesystem::path& directory, const std::string& flag,
                           const std::vector<std::string>& results) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(directory, error) && !fs::is_directory(directory, error)) {
    throw InputError(flag, "'" + directory.string() + "' is a file, not a directory");
  }
  std::string found;
  for (const std::string& name : results) {
    if (fs::exists(directory / name, error)) found += (found.empty() ? "" : ", ") + name;
  }
  if (!found.empty()) {
    throw InputError(flag, "'" + directory.string() + "' holds a previous run (" + found +
                               "): give a new directory or remove it");
  }
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw InputError(flag, "cannot create '" + directory.string() +
                               "': " + (error ? error.message() : "not a directory"));
  }
}

void write_run(const std::filesystem::path& directory, const scenarios::Scenario& scenario,
               const RunResult& result) {
  std::filesystem::create_directories(directory);
  write_log_csv(directory / "log.csv", result.log);
  std::ofstream out = open_for_writing(directory / "summary.json");
  out << summary_json(scenario, result).dump(2) << '\n';
}

}  // namespace mpcg::simulation
