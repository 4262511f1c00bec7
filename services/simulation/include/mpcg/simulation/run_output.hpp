// The files a run writes: log.csv (one row per Ts) and summary.json.
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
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

/// log.csv written row by row (a recorder's): the header at once, each row
/// as it comes, flush() to put what was written on disk. `estimates` adds
/// estimate_log_columns(), `notes` a last column "note" (LogRow::note).
class LogCsvWriter {
 public:
  LogCsvWriter(const std::filesystem::path& file, bool estimates, bool notes);
  void write(const LogRow& row);
  void flush();
  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  bool estimates_;
  bool notes_;
  std::size_t rows_ = 0;
};

/// How many rows usable_rows left out, and why.
struct SkippedRows {
  std::size_t no_guidance = 0;  ///< marked no_guidance: no reference and no command
  std::size_t time_back = 0;    ///< t not after the row kept before it
  std::size_t total() const { return no_guidance + time_back; }
};

/// The rows the indices are computed from: all but those marked no_guidance
/// and those whose t is not after the last row kept (a recorder marks them
/// time_back; a foreign log's are found the same way), so a log with a
/// repeated or late row is graded, not refused.
std::vector<LogRow> usable_rows(std::vector<LogRow> log, SkippedRows* skipped = nullptr);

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

/// The files that mark a directory as holding a run's results.
const std::vector<std::string>& run_result_files();

/// A run directory made ready before anything runs (docs/reliability.md):
/// created if missing; refused with mpcg::InputError naming `flag` (e.g.
/// "out") if it names a file, cannot be created, or already holds any of
/// `results` (a previous run's), so a new run never leaves its files beside
/// an older one's.
void prepare_run_directory(const std::filesystem::path& directory, const std::string& flag,
                           const std::vector<std::string>& results = run_result_files());

/// Writes log.csv and summary.json into `directory` (created if needed).
void write_run(const std::filesystem::path& directory, const scenarios::Scenario& scenario,
               const RunResult& result);

}  // namespace mpcg::simulation
