#include "mpcg/tuning/runner.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "mpcg/common/angles.hpp"

namespace mpcg::tuning {

indices::RunIndices RunOutcome::run_indices() const {
  indices::RunIndices run;
  run.values = values;
  run.converged = converged;
  run.constraint_violated = constraint_violated;
  return run;
}

bool operator==(const RunOutcome& a, const RunOutcome& b) {
  return a.status == b.status && a.values == b.values && a.converged == b.converged &&
         a.constraint_violated == b.constraint_violated && a.solver_failures == b.solver_failures &&
         a.max_abs_d == b.max_abs_d && a.max_abs_r_ref_deg == b.max_abs_r_ref_deg &&
         a.solve_median_ms == b.solve_median_ms && a.solve_p95_ms == b.solve_p95_ms &&
         a.solve_max_ms == b.solve_max_ms && a.wall_s == b.wall_s && a.error == b.error;
}

namespace {

double max_abs_d(const std::vector<simulation::LogRow>& log) {
  double worst = 0.0;
  for (const simulation::LogRow& row : log) {
    // A NaN must count as diverged, and std::max would drop it.
    if (!std::isfinite(row.d)) return INFINITY;
    worst = std::max(worst, std::abs(row.d));
  }
  return worst;
}

// Every index averaged over the legs where it is defined (none: undefined);
// converged only if every leg converged.
indices::RunIndices mission_indices(const std::vector<simulation::LegResult>& legs) {
  indices::RunIndices mission;
  mission.converged = !legs.empty();
  std::array<double, indices::kIndexCount> sum{};
  std::array<int, indices::kIndexCount> count{};
  for (const simulation::LegResult& leg : legs) {
    const indices::RunIndices run = indices::to_run(leg.indices);
    mission.converged = mission.converged && run.converged;
    for (std::size_t i = 0; i < indices::kIndexCount; ++i) {
      if (!run.values[i]) continue;
      sum[i] += *run.values[i];
      ++count[i];
    }
  }
  for (std::size_t i = 0; i < indices::kIndexCount; ++i) {
    if (count[i] > 0) mission.values[i] = sum[i] / count[i];
  }
  return mission;
}

// The first reason, in this order, that the run does not count.
std::string status_of(const RunOutcome& outcome, bool settled, const Limits& limits) {
  if (outcome.max_abs_d > limits.max_abs_d) return "diverged";
  if (outcome.solver_failures > limits.max_solver_failures) return "solver_failures";
  if (!settled) return "not_settled";
  if (outcome.constraint_violated) return "constraint_violated";
  return "ok";
}

}  // namespace

RunOutcome classify(const scenarios::Scenario& scenario, const simulation::RunResult& result,
                    const Limits& limits, Objective objective) {
  RunOutcome outcome;
  bool settled = false;
  if (objective == Objective::kMission) {
    const indices::RunIndices mission = mission_indices(result.legs);
    outcome.values = mission.values;
    settled = mission.converged && result.mission_complete;
  } else if (!result.legs.empty()) {
    const indices::RunIndices first = indices::to_run(result.legs.front().indices);
    outcome.values = first.values;
    settled = first.converged;
  }
  outcome.solver_failures = result.solver.failures;
  outcome.max_abs_d = max_abs_d(result.log);
  outcome.max_abs_r_ref_deg = rad_to_deg(result.max_abs_r_ref);
  // The MPC bounds r and the fallback law saturates, so only rounding can
  // put r_ref above r_max; the relative slack keeps that from counting.
  outcome.constraint_violated = result.max_abs_r_ref > scenario.r_max * (1.0 + 1e-9);
  outcome.solve_median_ms = result.solver.median_ms;
  outcome.solve_p95_ms = result.solver.p95_ms;
  outcome.solve_max_ms = result.solver.max_ms;
  outcome.wall_s = result.wall_s;
  outcome.status = status_of(outcome, settled, limits);
  outcome.converged = outcome.status == "ok" || outcome.status == "constraint_violated";
  return outcome;
}

RunOutcome failed_run(const std::string& message) {
  RunOutcome outcome;
  outcome.status = "error";
  outcome.converged = false;
  outcome.error = message;
  return outcome;
}

RunFunction closed_loop_runner(const Limits& limits, Objective objective) {
  return [limits, objective](const scenarios::Scenario& scenario) {
    return classify(scenario, simulation::run_closed_loop(scenario), limits, objective);
  };
}

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

// Progress of one run_all call, drawn by the pool's own process only.
class Progress {
 public:
  Progress(const RunnerOptions& options, std::size_t total)
      : options_(options),
        total_(total),
        tty_(options.progress && isatty(fileno(options.progress_stream)) == 1),
        start_(std::chrono::steady_clock::now()) {}

  void draw(std::size_t done) {
    if (!options_.progress || total_ == 0) return;
    const double elapsed = seconds();
    const double eta =
        done == 0 ? 0.0 : elapsed / static_cast<double>(done) * static_cast<double>(total_ - done);
    if (tty_) {
      draw_bar(done, elapsed, eta);
    } else if (done == total_ || done * 10 / total_ > last_decile_) {
      last_decile_ = done * 10 / total_;
      std::fprintf(options_.progress_stream, "%s: %zu/%zu runs (%zu %%), elapsed %s, ETA %s\n",
                   options_.label.c_str(), done, total_, done * 100 / total_,
                   clock_text(elapsed).c_str(), clock_text(eta).c_str());
    }
    std::fflush(options_.progress_stream);
  }

 private:
  void draw_bar(std::size_t done, double elapsed, double eta) {
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = done * kWidth / total_;
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    std::fprintf(options_.progress_stream, "\r%s [%s] %zu/%zu  elapsed %s  ETA %s ",
                 options_.label.c_str(), bar.c_str(), done, total_, clock_text(elapsed).c_str(),
                 done == 0 ? "?" : clock_text(eta).c_str());
    if (done == total_) std::fputc('\n', options_.progress_stream);
  }

  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  const RunnerOptions& options_;
  std::size_t total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::size_t last_decile_ = 0;
};

RunOutcome run_one(const IndexedRunFunction& run, std::size_t index,
                   const scenarios::Scenario& scenario) {
  try {
    return run(index, scenario);
  } catch (const std::exception& error) {
    return failed_run(error.what());
  } catch (...) {
    return failed_run("unknown exception");
  }
}

// --- the wire between the pool and a worker: length-prefixed messages ---

bool write_all(int fd, const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    // MSG_NOSIGNAL: a dead peer is an error return, not a SIGPIPE.
    const ssize_t sent = ::send(fd, bytes, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    bytes += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  char* bytes = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t got = ::read(fd, bytes, size);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;  // EOF: the peer is gone
    bytes += got;
    size -= static_cast<std::size_t>(got);
  }
  return true;
}

bool send_message(int fd, const std::string& text) {
  const std::uint64_t size = text.size();
  return write_all(fd, &size, sizeof size) && write_all(fd, text.data(), text.size());
}

std::optional<std::string> receive_message(int fd) {
  std::uint64_t size = 0;
  if (!read_all(fd, &size, sizeof size)) return std::nullopt;
  std::string text(size, '\0');
  if (!read_all(fd, text.data(), text.size())) return std::nullopt;
  return text;
}

// The worker's life: take an index, run it, answer; until the pool hangs up.
[[noreturn]] void worker_main(int fd, const std::vector<scenarios::Scenario>& scenarios,
                              const IndexedRunFunction& run) {
  std::uint64_t index = 0;
  while (read_all(fd, &index, sizeof index) && index < scenarios.size()) {
    const RunOutcome outcome = run_one(run, index, scenarios[index]);
    if (!send_message(fd, outcome_json(outcome).dump())) break;
  }
  // _exit: no atexit handlers or stdio flushes of the parent's copied state.
  std::_Exit(0);
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::optional<std::size_t> task;
};

class Pool {
 public:
  Pool(const std::vector<scenarios::Scenario>& scenarios, const IndexedRunFunction& run,
       std::vector<RunOutcome>& outcomes,
       const std::function<void(std::size_t, const RunOutcome&)>& on_finished)
      : scenarios_(scenarios), run_(run), outcomes_(outcomes), on_finished_(on_finished) {}
  ~Pool() {
    for (Worker& worker : workers_) stop(worker);
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  void start(int jobs) {
    workers_.resize(static_cast<std::size_t>(jobs));
    for (Worker& worker : workers_) {
      spawn(worker);
      assign(worker);
    }
  }

  std::size_t done() const { return done_; }

  // Waits up to `timeout_ms` for answers and handles those that came.
  void poll_once(int timeout_ms) {
    std::vector<pollfd> fds;
    for (const Worker& worker : workers_) fds.push_back({worker.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), timeout_ms) <= 0) return;
    for (std::size_t w = 0; w < workers_.size(); ++w) {
      if (fds[w].revents != 0) collect(workers_[w]);
    }
  }

 private:
  void spawn(Worker& worker) {
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, pair) != 0) {
      throw std::runtime_error(std::string("socketpair: ") + std::strerror(errno));
    }
    std::fflush(nullptr);  // or the child would flush the parent's buffered output again
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(pair[0]);
      for (const Worker& other : workers_) {
        if (other.fd >= 0) ::close(other.fd);
      }
      worker_main(pair[1], scenarios_, run_);
    }
    ::close(pair[1]);
    worker.pid = pid;
    worker.fd = pair[0];
    worker.task.reset();
  }

  void assign(Worker& worker) {
    if (next_ >= scenarios_.size()) return;
    worker.task = next_++;
    const std::uint64_t index = *worker.task;
    // A failed send shows up as EOF in collect(), which fails the task.
    write_all(worker.fd, &index, sizeof index);
  }

  void collect(Worker& worker) {
    if (!worker.task) {  // idle and hung up: nothing to lose
      stop(worker);
      return;
    }
    const std::size_t task = *worker.task;
    const std::optional<std::string> message = receive_message(worker.fd);
    if (message) {
      outcomes_[task] = outcome_from_json(nlohmann::json::parse(*message));
    } else {
      outcomes_[task] = failed_run(death_of(worker));
      if (next_ < scenarios_.size()) spawn(worker);
    }
    worker.task.reset();
    ++done_;
    if (on_finished_) on_finished_(task, outcomes_[task]);
    if (worker.fd >= 0) assign(worker);
    if (!worker.task) stop(worker);
  }

  // Reaps a worker whose socket closed mid-run and says how it ended.
  std::string death_of(Worker& worker) {
    ::close(worker.fd);
    worker.fd = -1;
    int status = 0;
    ::waitpid(worker.pid, &status, 0);
    worker.pid = -1;
    if (WIFSIGNALED(status)) {
      return "worker process died of signal " + std::to_string(WTERMSIG(status)) + " (" +
             strsignal(WTERMSIG(status)) + ")";
    }
    return "worker process exited with status " + std::to_string(WEXITSTATUS(status));
  }

  // Hangs up (the worker exits on EOF) and reaps it.
  void stop(Worker& worker) {
    if (worker.fd >= 0) ::close(worker.fd);
    if (worker.pid > 0) ::waitpid(worker.pid, nullptr, 0);
    worker.fd = -1;
    worker.pid = -1;
    // A stopped worker never polls readable again: poll ignores fd -1.
  }

  const std::vector<scenarios::Scenario>& scenarios_;
  const IndexedRunFunction& run_;
  std::vector<RunOutcome>& outcomes_;
  const std::function<void(std::size_t, const RunOutcome&)>& on_finished_;
  std::vector<Worker> workers_;
  std::size_t next_ = 0;
  std::size_t done_ = 0;
};

}  // namespace

std::vector<RunOutcome> run_all(const std::vector<scenarios::Scenario>& scenarios,
                                const RunFunction& run, const RunnerOptions& options) {
  return run_all_indexed(
      scenarios, [&run](std::size_t, const scenarios::Scenario& s) { return run(s); }, options);
}

std::vector<RunOutcome> run_all_indexed(const std::vector<scenarios::Scenario>& scenarios,
                                        const IndexedRunFunction& run,
                                        const RunnerOptions& options) {
  std::vector<RunOutcome> outcomes(scenarios.size());
  if (scenarios.empty()) return outcomes;
  Progress progress(options, scenarios.size());
  Pool pool(scenarios, run, outcomes, options.on_finished);
  pool.start(std::min(resolve_jobs(options.jobs), static_cast<int>(scenarios.size())));
  progress.draw(0);
  while (pool.done() < scenarios.size()) {
    // Wake on every answer, and once a second so elapsed/ETA tick.
    pool.poll_once(1000);
    progress.draw(pool.done());
  }
  return outcomes;
}

nlohmann::json outcome_json(const RunOutcome& o) {
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t j = 0; j < indices::kAllIndices.size(); ++j) {
    values[indices::key(indices::kAllIndices[j])] =
        o.values[j] ? nlohmann::json(*o.values[j]) : nlohmann::json(nullptr);
  }
  // JSON has no infinity; max_abs_d is infinite for a run whose d went NaN.
  const nlohmann::json max_abs_d =
      std::isfinite(o.max_abs_d) ? nlohmann::json(o.max_abs_d) : nlohmann::json(nullptr);
  return {{"status", o.status},
          {"converged", o.converged},
          {"constraint_violated", o.constraint_violated},
          {"values", values},
          {"solver_failures", o.solver_failures},
          {"max_abs_d", max_abs_d},
          {"max_abs_r_ref_deg", o.max_abs_r_ref_deg},
          {"solve_median_ms", o.solve_median_ms},
          {"solve_p95_ms", o.solve_p95_ms},
          {"solve_max_ms", o.solve_max_ms},
          {"wall_s", o.wall_s},
          {"error", o.error}};
}

RunOutcome outcome_from_json(const nlohmann::json& j) {
  RunOutcome o;
  for (std::size_t k = 0; k < indices::kAllIndices.size(); ++k) {
    const nlohmann::json& value = j.at("values").at(indices::key(indices::kAllIndices[k]));
    if (!value.is_null()) o.values[k] = value.get<double>();
  }
  o.status = j.at("status").get<std::string>();
  o.converged = j.at("converged").get<bool>();
  o.constraint_violated = j.at("constraint_violated").get<bool>();
  o.solver_failures = j.at("solver_failures").get<int>();
  o.max_abs_d = j.at("max_abs_d").is_null() ? INFINITY : j.at("max_abs_d").get<double>();
  o.max_abs_r_ref_deg = j.at("max_abs_r_ref_deg").get<double>();
  o.solve_median_ms = j.at("solve_median_ms").get<double>();
  o.solve_p95_ms = j.at("solve_p95_ms").get<double>();
  o.solve_max_ms = j.at("solve_max_ms").get<double>();
  o.wall_s = j.at("wall_s").get<double>();
  o.error = j.at("error").get<std::string>();
  return o;
}

}  // namespace mpcg::tuning
