// Micro-benchmarks of the MPC (Google Benchmark): prints numbers, asserts
// nothing. Run: build/bin/bench_mpc
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mpcg/mpc/mpc_solver.hpp"
#include "mpcg/simulation/closed_loop.hpp"

namespace {

using mpcg::mpc::MpcSettings;
using mpcg::mpc::MpcSolution;
using mpcg::mpc::MpcSolver;
using mpcg::mpc::PathPreview;
using mpcg::mpc::PredictionModel;

// Adds the median and the 99th percentile of the solves' own times (us) and
// how many solves did not converge.
class SolveTimes {
 public:
  void add(const MpcSolution& solution) {
    ms_.push_back(solution.solve_ms);
    failed_ += mpcg::mpc::succeeded(solution.status) ? 0 : 1;
  }
  void report(benchmark::State& state) {
    if (ms_.empty()) return;
    std::sort(ms_.begin(), ms_.end());
    auto at = [&](double q) {
      return 1e3 * ms_[static_cast<size_t>(q * static_cast<double>(ms_.size() - 1))];
    };
    state.counters["median_us"] = at(0.5);
    state.counters["p99_us"] = at(0.99);
    state.counters["failed"] = failed_;
  }

 private:
  std::vector<double> ms_;
  int failed_ = 0;
};

MpcSettings bench_settings(int Nsteps, int64_t model) {
  MpcSettings settings;
  settings.Tp = 30.0;
  settings.Nsteps = Nsteps;
  settings.model = model == 0 ? PredictionModel::kLinear : PredictionModel::kSin;
  return settings;
}

// One warm solve per iteration, from a state drifting as on the settled line.
void BM_WarmSolve(benchmark::State& state) {
  MpcSolver solver(bench_settings(static_cast<int>(state.range(0)), state.range(1)));
  double d = 0.5;
  solver.solve({d, 0.2, 0.0});
  SolveTimes times;
  for (auto _ : state) {
    d *= 0.999;
    const MpcSolution solution = solver.solve({d, 0.2, 0.0});
    times.add(solution);
    benchmark::DoNotOptimize(solution);
  }
  times.report(state);
}
BENCHMARK(BM_WarmSolve)->ArgsProduct({{5, 10, 20}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The path model (Tp = 30 s, Nsteps = 10) in closed loop round a path that
// repeats every 40 m: 5 m of line, a 10 m-radius quarter arc, line again.
// One warm solve per iteration with the preview of the next 40 m.
void BM_PathWarmSolve(benchmark::State& state) {
  MpcSettings settings = bench_settings(10, state.range(0));
  settings.path_model = true;
  MpcSolver solver(settings);
  constexpr double kPeriod = 40.0, kArcStart = 5.0, kArcEnd = 5.0 + 0.5 * M_PI * 10.0, kKappa = 0.1;
  auto kappa_at = [&](double s) {
    const double local = std::fmod(s, kPeriod);
    return local >= kArcStart && local < kArcEnd ? kKappa : 0.0;
  };
  double s = 0.0;
  mpcg::mpc::ModelState x{0.3, 0.05, 0.0};
  PathPreview preview;
  preview.along_speed = settings.U;
  SolveTimes times;
  for (auto _ : state) {
    const double base = std::floor(s / kPeriod) * kPeriod;
    preview.curvature = {{0.0, kappa_at(s)}};
    for (double boundary : {kArcStart, kArcEnd, kPeriod, kPeriod + kArcStart, kPeriod + kArcEnd}) {
      if (base + boundary > s)
        preview.curvature.push_back({base + boundary - s, kappa_at(base + boundary)});
    }
    const MpcSolution solution = solver.solve(x, preview);
    times.add(solution);
    // The Serret-Frenet errors one sample on (Euler).
    const double kappa = kappa_at(s), s_dot = settings.U * std::cos(x.beta) / (1.0 - kappa * x.d);
    x = {x.d + settings.Ts * settings.U * std::sin(x.beta),
         x.beta + settings.Ts * (solution.r_ref - kappa * s_dot), x.d_int + settings.Ts * x.d};
    s += settings.Ts * s_dot;
  }
  times.report(state);
}
BENCHMARK(BM_PathWarmSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The paper's 120 s closed loop (960 solves), Tp = 30 s, Nsteps = 10.
void BM_PaperClosedLoop(benchmark::State& state) {
  mpcg::scenarios::Scenario scenario;
  scenario.mpc.model = state.range(0) == 0 ? PredictionModel::kLinear : PredictionModel::kSin;
  for (auto _ : state) benchmark::DoNotOptimize(mpcg::simulation::run_closed_loop(scenario));
}
BENCHMARK(BM_PaperClosedLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
