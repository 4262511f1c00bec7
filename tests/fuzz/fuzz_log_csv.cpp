// A recorded log.csv as `mpcg evaluate` reads and grades it: read_log_csv,
// then the indices per line and the solver statistics. A bad log must be an
// InputError naming the row and column; any log that reads must grade
// without undefined behaviour.
#include <string>

#include "fuzz_util.hpp"
#include "mpcg/common/angles.hpp"
#include "mpcg/simulation/closed_loop.hpp"
#include "mpcg/simulation/run_output.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mpcg;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string file = fuzz::scratch_file(text, ".csv");
  std::vector<simulation::LogRow> log;
  if (!fuzz::accepts("read_log_csv", [&] { log = simulation::read_log_csv(file); })) return 0;
  if (log.size() < 2) return 0;  // evaluate refuses these before grading
  fuzz::accepts("evaluate_legs", [&] { simulation::evaluate_legs(log, {0.1, deg_to_rad(20.0)}); });
  fuzz::accepts("solver_statistics", [&] { simulation::solver_statistics(log); });
  return 0;
}
