// Runs a list of closed-loop simulations in parallel on a pool of worker
// processes. Processes, not threads: MUMPS 5.5 (the sequential libdmumps_seq
// under Ipopt) keeps load-balancing state in Fortran module variables
// (dmumps_load), and two solver threads in one process crash in
// dmumps_load_update within the first run. Each worker is forked, runs one
// scenario at a time and sends its outcome back; results land in input order
// whatever the timing, and a worker that dies only fails its own run.
#pragma once

#include <array>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/indices/score.hpp"
#include "mpcg/simulation/closed_loop.hpp"
#include "mpcg/tuning/config.hpp"

namespace mpcg::tuning {

/// What the tuner keeps of one run (the log itself is dropped: 185 logs of
/// 961 rows would be most of the memory and nothing reads them).
struct RunOutcome {
  /// "ok", or why the run does not count as converged: "error" (it threw),
  /// "diverged", "solver_failures", "not_settled", "constraint_violated".
  std::string status = "ok";
  std::array<std::optional<double>, indices::kIndexCount>
      values{};                      ///< kAllIndices order, as the objective grades them
  bool converged = false;            ///< settled, not diverged, solver trusted, no error
  bool constraint_violated = false;  ///< |r_ref| above the bound
  int solver_failures = 0;
  double max_abs_d = 0.0;          ///< m, over the whole run
  double max_abs_r_ref_deg = 0.0;  ///< deg/s
  double solve_median_ms = 0.0;
  double solve_p95_ms = 0.0;
  double solve_max_ms = 0.0;
  double wall_s = 0.0;
  std::string error;  ///< the exception's message when status is "error"

  /// The run as the scorer sees it.
  indices::RunIndices run_indices() const;
};

/// Field by field, times included (a merge accepts a run twice only if both
/// copies are the same record).
bool operator==(const RunOutcome& a, const RunOutcome& b);
inline bool operator!=(const RunOutcome& a, const RunOutcome& b) {
  return !(a == b);
}

/// Grades a finished run: the indices `objective` names, its solve times,
/// and whether it converged under `limits`.
RunOutcome classify(const scenarios::Scenario& scenario, const simulation::RunResult& result,
                    const Limits& limits, Objective objective = Objective::kFirstLeg);

/// The outcome of a run that threw.
RunOutcome failed_run(const std::string& message);

/// Turns a scenario into an outcome. The real one is run_closed_loop +
/// classify; tests inject fakes.
using RunFunction = std::function<RunOutcome(const scenarios::Scenario&)>;

/// The same with the run's position in the list (e.g. to name its files).
using IndexedRunFunction = std::function<RunOutcome(std::size_t, const scenarios::Scenario&)>;

/// The real run function for `limits` and `objective`.
RunFunction closed_loop_runner(const Limits& limits, Objective objective = Objective::kFirstLeg);

struct RunnerOptions {
  int jobs = 0;          ///< worker processes; 0 = std::thread::hardware_concurrency()
  bool progress = true;  ///< report progress on `progress_stream`
  std::FILE* progress_stream = stderr;
  std::string label = "runs";  ///< shown before the progress
  /// Called in the calling process as each run finishes (in finishing
  /// order) with its position in the list: a tuning keeps each finished run
  /// on disk at once (docs/tuning.md, resuming).
  std::function<void(std::size_t, const RunOutcome&)> on_finished;
};

/// Runs `run` on every scenario in forked workers; element i of the result
/// belongs to scenarios[i]. A run that throws becomes failed_run(what()), a
/// worker that dies (signal, exit) failed_run("worker ... died ..."), never an
/// exception here. Must be called from a single-threaded process (fork). The
/// progress is a bar redrawn in place when the stream is a terminal, else one
/// line per ~10 % of the runs.
std::vector<RunOutcome> run_all(const std::vector<scenarios::Scenario>& scenarios,
                                const RunFunction& run, const RunnerOptions& options = {});

/// run_all with the index passed to the run function.
std::vector<RunOutcome> run_all_indexed(const std::vector<scenarios::Scenario>& scenarios,
                                        const IndexedRunFunction& run,
                                        const RunnerOptions& options = {});

/// The number of workers `jobs` asks for (0 = all cores, at least 1).
int resolve_jobs(int jobs);

/// An outcome as JSON and back, exact to the last bit (the workers' wire
/// format, and part of runs.json).
nlohmann::json outcome_json(const RunOutcome& outcome);
RunOutcome outcome_from_json(const nlohmann::json& json);

}  // namespace mpcg::tuning
