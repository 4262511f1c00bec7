// Micro-benchmarks of the MPC (Google Benchmark): prints numbers, asserts
// nothing. Run: build/bin/bench_mpc
#include <benchmark/benchmark.h>

#include "mpcg/mpc/mpc_solver.hpp"
#include "mpcg/simulation/closed_loop.hpp"

namespace {

using mpcg::mpc::MpcSettings;
using mpcg::mpc::MpcSolver;
using mpcg::mpc::PredictionModel;

// One warm solve per iteration, from a state drifting as on the settled line.
void BM_WarmSolve(benchmark::State& state) {
  MpcSettings settings;
  settings.Tp = 30.0;
  settings.Nsteps = static_cast<int>(state.range(0));
  settings.model = state.range(1) == 0 ? PredictionModel::kLinear : PredictionModel::kSin;
  MpcSolver solver(settings);
  double d = 0.5;
  solver.solve({d, 0.2, 0.0});
  for (auto _ : state) {
    d *= 0.999;
    benchmark::DoNotOptimize(solver.solve({d, 0.2, 0.0}));
  }
}
BENCHMARK(BM_WarmSolve)->ArgsProduct({{5, 10, 20}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The paper's 120 s closed loop (960 solves), Tp = 30 s, Nsteps = 10.
void BM_PaperClosedLoop(benchmark::State& state) {
  mpcg::scenarios::Scenario scenario;
  scenario.mpc.model = state.range(0) == 0 ? PredictionModel::kLinear : PredictionModel::kSin;
  for (auto _ : state) benchmark::DoNotOptimize(mpcg::simulation::run_closed_loop(scenario));
}
BENCHMARK(BM_PaperClosedLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
