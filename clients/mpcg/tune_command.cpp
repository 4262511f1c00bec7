// mpcg tune: the paper's two-stage automatic MPC tuning (section IV.B-C),
// mpcg tune merge: one result from the directories of sharded runs, and
// mpcg tune plot: the figures of a tuning directory.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "mpcg/common/files.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/scenario/scenario_config.hpp"
#include "mpcg/simulation/run_output.hpp"
#include "mpcg/tuning/figures.hpp"
#include "mpcg/tuning/output.hpp"
#include "mpcg/tuning/tuner.hpp"

namespace mpcg::cli {

namespace {

struct TuneOptions {
  std::string config_file;
  std::string out;
  int jobs = 0;
  std::string stage = "both";
  std::string shard = "1/1";
  std::string stage1_from;
  bool no_progress = false;
  bool no_plot = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string plot_dir;
  std::string bench_file;
  std::string resume;  ///< an interrupted tuning's directory to continue
};

/// The files of a tuning directory: a new tuning refuses an --out holding any.
const std::vector<std::string>& tuning_files() {
  static const std::vector<std::string> files = {"config.yaml", "runs.json", "stage1.csv",
                                                 "stage2.csv", tuning::kJournalFile};
  return files;
}

// Each finished run goes to DIR/journal.jsonl at once (with config.yaml,
// written at the first), so a killed tuning resumes with --resume DIR.
class Journal {
 public:
  Journal(std::filesystem::path dir, std::string config_text)
      : dir_(std::move(dir)), config_text_(std::move(config_text)) {}

  void add(const tuning::StageData& stage, std::size_t run, const tuning::RunOutcome& outcome) {
    if (!out_.is_open()) {
      if (!std::filesystem::exists(dir_ / "config.yaml")) {
        mpcg::write_file_atomically(dir_ / "config.yaml", config_text_);
      }
      out_.open(dir_ / tuning::kJournalFile, std::ios::app | std::ios::binary);
    }
    out_ << tuning::journal_line(stage, run, outcome);
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write " + (dir_ / tuning::kJournalFile).string());
  }

 private:
  std::filesystem::path dir_;
  std::string config_text_;
  std::ofstream out_;
};

#ifndef MPCG_TUNE_PLOT_SCRIPT
#define MPCG_TUNE_PLOT_SCRIPT "clients/plot/tune_plots.py"
#endif

std::string read_text(const std::filesystem::path& file, const std::string& field) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(field, "cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The `scenario:` mapping goes through the same key table as --config.
tuning::TuningConfig parse_config(const std::string& text, const std::string& source) {
  return tuning::parse_tuning_yaml(
      text, source, [source](scenarios::Scenario& scenario, const YAML::Node& settings) {
        scenarios::apply_yaml_node(scenario, settings, source + " (scenario)");
      });
}

// A directory written by an earlier tune must come from the same config, or
// its run indices mean other runs.
tuning::TuningResults read_part(const std::filesystem::path& dir, const std::string& config_text,
                                const tuning::TuningConfig& config, const std::string& field) {
  if (read_text(dir / "config.yaml", field) != config_text) {
    throw InputError(field, (dir / "config.yaml").string() + " is another config");
  }
  return tuning::read_results(dir, config);
}

std::string counts(const tuning::StageData& stage) {
  std::size_t done = 0;
  std::size_t converged = 0;
  for (const auto& outcome : stage.outcomes) {
    if (!outcome) continue;
    ++done;
    converged += outcome->converged && !outcome->constraint_violated ? 1 : 0;
  }
  return "stage " + std::to_string(stage.plan.stage) + ": " + std::to_string(done) + " runs (" +
         std::to_string(converged) + " converged)";
}

void print_summary(const tuning::TuningConfig& config, const tuning::TuningResults& results,
                   const std::vector<std::filesystem::path>& files) {
  bool complete = true;
  for (const auto* stage : {&results.stage1, &results.stage2}) {
    if (!*stage) continue;
    std::printf("%s\n", counts(**stage).c_str());
    complete = complete && (*stage)->complete();
  }
  if (complete) {
    const scenarios::Scenario chosen = tuning::chosen_scenario(config, results);
    std::printf("chosen: Tp = %g s, Nsteps = %d, Kd = %g, Kbeta = %g, Kdint = %g\n", chosen.mpc.Tp,
                chosen.mpc.Nsteps, chosen.mpc.Kd, chosen.mpc.Kbeta, chosen.mpc.Kdint);
  } else {
    std::printf(
        "one shard only: combine the shard directories with "
        "`mpcg tune merge DIR... --out DIR`\n");
  }
  for (const auto& file : files) std::printf("wrote %s\n", file.c_str());
}

// Runs `args` (no shell, so no quoting trouble); its exit status, or -1.
// `quiet` sends its output to /dev/null.
int spawn_and_wait(std::vector<std::string> args, bool quiet = false) {
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  if (quiet) {
    ::posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    ::posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  std::fflush(nullptr);
  pid_t pid = 0;
  const int started = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The first python3 that has matplotlib: one on PATH (pyenv, a venv) may
// lack it while Debian's (python3-matplotlib) has it. MPCG_PYTHON overrides.
std::string python_with_matplotlib() {
  if (const char* chosen = std::getenv("MPCG_PYTHON")) return chosen;
  for (const char* candidate : {"python3", "/usr/bin/python3"}) {
    if (spawn_and_wait({candidate, "-c", "import matplotlib, numpy"}, true) == 0) return candidate;
  }
  throw std::runtime_error("python3 with matplotlib and numpy not found (python3-matplotlib)");
}

// The logs of the runs the figures show (run again: the tuner keeps no logs),
// then the PNGs from clients/plot/tune_plots.py.
void make_figures(const std::filesystem::path& dir, const tuning::TuningConfig& config,
                  const tuning::TuningResults& results, const tuning::RunnerOptions& runner,
                  const std::string& bench) {
  const std::string python = python_with_matplotlib();
  tuning::write_figure_runs(dir, config, results, runner);
  std::vector<std::string> args = {python, MPCG_TUNE_PLOT_SCRIPT, dir.string()};
  if (!bench.empty()) args.insert(args.end(), {"--bench", bench});
  if (spawn_and_wait(args) != 0)
    throw std::runtime_error(std::string(MPCG_TUNE_PLOT_SCRIPT) + " failed");
}

bool complete(const tuning::TuningResults& results) {
  return (!results.stage1 || results.stage1->complete()) &&
         (!results.stage2 || results.stage2->complete());
}

/// --resume DIR: the directory's config (the one given must be the same)
/// and its journal; the output goes back into DIR.
std::string resumed_config(TuneOptions& o) {
  const std::filesystem::path dir = o.resume;
  const std::string text = read_text(dir / "config.yaml", "resume");
  if (!o.config_file.empty() && read_text(o.config_file, "config") != text) {
    throw InputError("config", o.config_file + " is not the config of " + o.resume);
  }
  if (!o.out.empty() && std::filesystem::path(o.out) != dir) {
    throw InputError("out", "with --resume DIR the output goes to DIR");
  }
  o.out = o.resume;
  o.config_file = (dir / "config.yaml").string();
  return text;
}

int run_tune(TuneOptions o) {
  std::string text;
  if (!o.resume.empty()) {
    text = resumed_config(o);
  } else {
    if (o.config_file.empty())
      throw InputError("config", "missing: mpcg tune CONFIG.yaml --out DIR");
    if (o.out.empty()) throw InputError("out", "missing: mpcg tune CONFIG.yaml --out DIR");
    text = read_text(o.config_file, "config");
  }
  if (o.jobs < 0) throw InputError("jobs", "must be >= 0 (0: all cores)");
  const tuning::TuningConfig config = parse_config(text, o.config_file);
  tuning::TuneOptions options;
  options.stages = tuning::parse_stage_selection(o.stage);
  options.shard = tuning::parse_shard(o.shard);
  options.runner.jobs = o.jobs;
  options.runner.progress = !o.no_progress;
  if (!o.stage1_from.empty()) {
    if (options.stages != tuning::StageSelection::kStage2) {
      throw InputError("stage1-from", "only with --stage 2");
    }
    options.stage1_from = read_part(o.stage1_from, text, config, "stage1-from").stage1;
    if (!options.stage1_from) throw InputError("stage1-from", o.stage1_from + " has no stage 1");
  }
  if (!o.resume.empty()) {
    options.done =
        tuning::read_journal(std::filesystem::path(o.out) / tuning::kJournalFile, config);
  } else {
    try {
      simulation::prepare_run_directory(o.out, "out", tuning_files());
    } catch (const InputError& error) {
      throw InputError("out", error.reason() + " (or continue it: --resume " + o.out + ")");
    }
  }
  Journal journal(o.out, text);
  options.on_run = [&journal](const tuning::StageData& stage, std::size_t run,
                              const tuning::RunOutcome& outcome) {
    journal.add(stage, run, outcome);
  };
  const auto start = std::chrono::steady_clock::now();
  const tuning::TuningResults results =
      tuning::tune(config, options, tuning::closed_loop_runner(config.limits, config.objective));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto files = tuning::write_outputs(o.out, config, text, results);
  std::printf("mpcg tune: %.1f s wall with %d worker processes\n", wall,
              tuning::resolve_jobs(o.jobs));
  print_summary(config, results, files);
  if (o.no_plot || !complete(results)) return 0;
  try {
    make_figures(o.out, config, results, options.runner, "");
  } catch (const std::exception& error) {
    // The tables are the product; a missing plotting stack must not undo them.
    std::fprintf(stderr, "mpcg tune: no figures: %s\n", error.what());
  }
  return 0;
}

int run_plot(const TuneOptions& o) {
  const std::filesystem::path dir = o.plot_dir;
  const std::string text = read_text(dir / "config.yaml", "plot");
  const tuning::TuningConfig config = parse_config(text, (dir / "config.yaml").string());
  const tuning::TuningResults results = tuning::read_results(dir, config);
  if (!complete(results)) throw InputError("plot", o.plot_dir + " holds a shard: merge first");
  tuning::RunnerOptions runner;
  runner.jobs = o.jobs;
  runner.progress = !o.no_progress;
  make_figures(dir, config, results, runner, o.bench_file);
  return 0;
}

int run_merge(const TuneOptions& o) {
  const std::filesystem::path first = o.merge_dirs.front();
  const std::string text = read_text(first / "config.yaml", "merge");
  const tuning::TuningConfig config = parse_config(text, (first / "config.yaml").string());
  std::vector<tuning::TuningResults> parts;
  for (const std::string& dir : o.merge_dirs)
    parts.push_back(read_part(dir, text, config, "merge"));
  const tuning::TuningResults merged = tuning::merge_results(parts);
  simulation::prepare_run_directory(o.merge_out, "out", tuning_files());
  const auto files = tuning::write_outputs(o.merge_out, config, text, merged);
  std::printf("mpcg tune merge: %zu directories\n", o.merge_dirs.size());
  print_summary(config, merged, files);
  return 0;
}

}  // namespace

CommandRunner add_tune_command(CLI::App& app) {
  CLI::App* tune = app.add_subcommand(
      "tune", "Two-stage MPC tuning: Tp x Nsteps, then Kd x Kbeta x Kdint (paper IV.B-C)");
  auto o = std::make_shared<TuneOptions>();
  tune->add_option("config", o->config_file, "tuning config (YAML; e.g. config/paper-tuning.yaml)")
      ->check(CLI::ExistingFile);
  tune->add_option("--out", o->out,
                   "output directory (stage1.csv, stage2.csv, report.md, best.yaml)");
  tune->add_option("--jobs", o->jobs, "parallel runs; 0 = all cores")->capture_default_str();
  tune->add_option("--stage", o->stage, "1, 2 or both")->capture_default_str();
  tune->add_option("--shard", o->shard,
                   "K/N: only the runs whose index % N == K-1 (combine with `tune merge`)")
      ->capture_default_str();
  tune->add_option("--stage1-from", o->stage1_from,
                   "with --stage 2: start from the pick of this directory's complete stage 1")
      ->check(CLI::ExistingDirectory);
  tune->add_option("--resume", o->resume,
                   "continue the interrupted tuning in this directory (its config.yaml and "
                   "journal.jsonl): only the runs not yet finished run")
      ->check(CLI::ExistingDirectory);
  tune->add_flag("--no-progress", o->no_progress, "no progress on stderr");
  tune->add_flag("--no-plot", o->no_plot,
                 "no figures (DIR/figures/*.png; need python3-matplotlib)");
  CLI::App* merge = tune->add_subcommand(
      "merge", "Combine the directories of sharded tune runs into one unsharded result");
  merge->add_option("dirs", o->merge_dirs, "shard output directories")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", o->merge_out, "output directory")->required();
  CLI::App* plot = tune->add_subcommand(
      "plot", "Figures of a tuning directory (paper Fig. 2a-d, 3) into DIR/figures/*.png");
  plot->add_option("dir", o->plot_dir, "a complete tuning directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  plot->add_option("--bench", o->bench_file, "`mpcg bench --json` output, for Fig. 2d")
      ->check(CLI::ExistingFile);
  plot->add_option("--jobs", o->jobs, "parallel runs; 0 = all cores")->capture_default_str();
  plot->add_flag("--no-progress", o->no_progress, "no progress on stderr");
  return [tune, merge, plot, o]() {
    if (!tune->parsed()) return -1;
    if (merge->parsed()) return run_merge(*o);
    return plot->parsed() ? run_plot(*o) : run_tune(*o);
  };
}

}  // namespace mpcg::cli
