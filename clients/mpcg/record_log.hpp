// The log a recorder streams to disk (crash-safe recording,
// docs/reliability.md section 5), shared by `mpcg record` and
// `mpcg record --ros2`: rows go to log.csv as they are decided, each
// flushed, with the marks every recorder gives (time_back, no_guidance; the
// native one adds its seq marks); summary.json is computed at the end from
// log.csv read back, as `mpcg evaluate` reads it, and written atomically.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mpcg/process/runtime.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/scenario/scenario.hpp"
#include "mpcg/simulation/run_output.hpp"

namespace mpcg::cli {

class RecordLog {
 public:
  explicit RecordLog(std::filesystem::path out_dir);

  /// Whether log.csv has been begun (its header written).
  bool begun() const { return writer_.has_value(); }
  /// Begins log.csv, with the current estimate's columns or without.
  void begin(bool estimate_columns);
  bool estimate_columns() const { return estimate_columns_; }

  /// Writes `row` with `marks` (the recorder's own, '+'-joined, may be "")
  /// and the shared ones: time_back when its t is not after the latest
  /// written, no_guidance when `guided` is false. Begins log.csv without
  /// estimate columns if not begun.
  void write(simulation::LogRow row, std::string marks, bool guided);
  /// Makes what was written durable on disk (call once per batch).
  void flush();

  /// Rows written so far (while recording; finish() reports the total).
  std::size_t rows() const { return writer_ ? writer_->rows() : 0; }
  std::size_t marked_rows() const { return marked_rows_; }
  /// t of the latest row written (run time), if any.
  std::optional<double> last_t() const { return last_t_; }

  /// What finish() computed, for the recorder's closing line.
  struct Outcome {
    simulation::RunResult result;
    simulation::SkippedRows skipped;
    std::size_t written = 0;
  };

  /// Closes log.csv and writes summary.json from it: the run's indices
  /// against `scenario`, "rows" (written, used, skipped, `resent`, marks),
  /// "processes" and their "deadline_misses_total".
  Outcome finish(const scenarios::Scenario& scenario, bool mission_complete, double wall_s,
                 std::size_t resent, const nlohmann::json& processes,
                 std::uint64_t deadline_misses_total);

  std::filesystem::path log_file() const { return out_dir_ / "log.csv"; }

 private:
  void count_marks(const std::string& note);

  std::filesystem::path out_dir_;
  std::optional<simulation::LogCsvWriter> writer_;
  bool estimate_columns_ = false;
  std::optional<double> last_t_;
  std::map<std::string, std::size_t> marked_;  // rows per mark
  std::size_t marked_rows_ = 0;
};

/// The loop of both recorders: until the recorder is finished, a stop is
/// asked for or `timeout` s pass, wait for data (20 ms at most), take it,
/// write the rows that are ready and report progress; then write whatever
/// is left (stopped or timed out: what came is kept) and finish. The
/// recorder gives drain(), write_ready(bool everything), progress(),
/// finished() and finish(wall_s) (its exit status).
template <class Recorder>
int run_recording(Recorder& recorder, process::Wakeup& wakeup, double timeout) {
  using namespace std::chrono_literals;
  const double start = process::monotonic_seconds();
  while (!process::stop_requested() && !recorder.finished()) {
    if (process::monotonic_seconds() - start > timeout) {
      spdlog::error("mpcg record: timed out after {} s", timeout);
      break;
    }
    wakeup.wait(20ms);
    recorder.drain();
    recorder.write_ready(false);
    recorder.progress();
  }
  if (!recorder.finished()) {
    recorder.drain();
    recorder.write_ready(true);
  }
  return recorder.finish(process::monotonic_seconds() - start);
}

}  // namespace mpcg::cli
