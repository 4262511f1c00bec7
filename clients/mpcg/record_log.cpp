#include "record_log.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mpcg/common/files.hpp"

namespace mpcg::cli {

RecordLog::RecordLog(std::filesystem::path out_dir) : out_dir_(std::move(out_dir)) {}

void RecordLog::begin(bool estimate_columns) {
  estimate_columns_ = estimate_columns;
  std::filesystem::create_directories(out_dir_);
  writer_.emplace(log_file(), estimate_columns_, true);
}

void RecordLog::write(simulation::LogRow row, std::string marks, bool guided) {
  if (!writer_) begin(false);
  const auto add = [&marks](const char* mark) {
    marks += (marks.empty() ? "" : "+") + std::string(mark);
  };
  if (last_t_ && !(row.t > *last_t_)) add("time_back");
  if (!guided) add("no_guidance");
  count_marks(marks);
  last_t_ = last_t_ ? std::max(*last_t_, row.t) : row.t;
  row.note = std::move(marks);
  writer_->write(row);
}

void RecordLog::flush() {
  if (writer_) writer_->flush();
}

void RecordLog::count_marks(const std::string& note) {
  if (note.empty()) return;
  ++marked_rows_;
  std::size_t begin = 0;
  while (begin < note.size()) {
    const std::size_t end = std::min(note.find('+', begin), note.size());
    ++marked_[note.substr(begin, end - begin)];
    begin = end + 1;
  }
}

RecordLog::Outcome RecordLog::finish(const scenarios::Scenario& scenario, bool mission_complete,
                                     double wall_s, std::size_t resent,
                                     const nlohmann::json& processes,
                                     std::uint64_t deadline_misses_total) {
  if (!writer_) begin(false);  // no row: a log.csv of its header
  writer_->flush();
  Outcome outcome;
  outcome.written = writer_->rows();
  writer_.reset();

  simulation::RunResult& result = outcome.result;
  result.log = simulation::usable_rows(simulation::read_log_csv(log_file()), &outcome.skipped);
  for (const simulation::LogRow& r : result.log) {
    result.max_abs_r_ref = std::max(result.max_abs_r_ref, std::abs(r.r_ref));
  }
  result.mission_complete = mission_complete;
  result.legs = simulation::evaluate_legs(result.log, {scenario.epsilon, scenario.r_max});
  result.solver = simulation::solver_statistics(result.log);
  result.wall_s = wall_s;

  nlohmann::json summary = simulation::summary_json(scenario, result);
  nlohmann::json marked = nlohmann::json::object();
  for (const auto& [mark, count] : marked_) marked[mark] = count;
  summary["rows"] = {{"written", outcome.written},
                     {"used", result.log.size()},
                     {"skipped_no_guidance", outcome.skipped.no_guidance},
                     {"skipped_time_back", outcome.skipped.time_back},
                     {"resent", resent},
                     {"marked", marked}};
  summary["processes"] = processes;
  summary["deadline_misses_total"] = deadline_misses_total;
  mpcg::write_file_atomically(out_dir_ / "summary.json", summary.dump(2) + "\n");
  return outcome;
}

}  // namespace mpcg::cli
