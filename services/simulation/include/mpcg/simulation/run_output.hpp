// The files a run writes: log.csv (one row per Ts) and summary.json.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "mpcg/simulation/closed_loop.hpp"

namespace mpcg::simulation {

/// The header of log.csv, in column order.
const std::vector<const char*>& log_columns();
/// The columns after them when any row has a current estimate (LogRow::estimate):
/// nu_x_hat, nu_y_hat, nu_x_sigma, nu_y_sigma (m/s), nu_valid (0/1), nu_samples.
/// Rows before the first estimate have NaN there.
const std::vector<const char*>& estimate_log_columns();

void write_log_csv(const std::filesystem::path& file, const std::vector<LogRow>& log);

/// The indices of one episode as JSON; undefined indices are null.
nlohmann::json indices_json(const indices::EpisodeIndices& indices);

/// The per-line entries of summary.json's "legs" (mpcg evaluate writes the same).
nlohmann::json legs_json(const std::vector<LegResult>& legs);

/// summary.json: "indices" (the first leg), "legs", "solver",
/// "max_abs_r_ref_deg", "mission_complete", "wall_s" and the "scenario"; with
/// a current estimate in the log, "current_estimate": the last one (nu_x,
/// nu_y, sigma_x, sigma_y, valid, samples, t) and "first_valid_t" (s, null
/// if it never became valid).
nlohmann::json summary_json(const scenarios::Scenario& scenario, const RunResult& result);

/// The scenario as the flat key/value map that `mpcg simulate --config` reads.
nlohmann::json scenario_json(const scenarios::Scenario& scenario);

/// Reads a log.csv back (ours, or a real vehicle's). Needs the columns
/// t, s, d, r_ref, r and line, in any order; the other LogRow columns are
/// read when present. Throws mpcg::InputError naming the missing column
/// ("column 'd'") or the bad cell ("row 12, column 'd'").
std::vector<LogRow> read_log_csv(const std::filesystem::path& file);

/// The columns read_log_csv needs.
const std::vector<const char*>& required_log_columns();

/// Writes log.csv and summary.json into `directory` (created if needed).
void write_run(const std::filesystem::path& directory, const scenarios::Scenario& scenario,
               const RunResult& result);

}  // namespace mpcg::simulation
