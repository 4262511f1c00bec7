// MUMPS 5.5 (Debian 12's libmumps-seq) ends every call of its driver, the
// analysis, each factorization and each solve, by estimating how large a
// save file of its whole instance would be (DMUMPS_COMPUTE_MEMORY_SAVE, for
// its JOB=7 save/restore feature). The estimate walks every member of the
// instance with Fortran string comparisons and costs more than the
// factorization of mpcg's small KKT systems (figures: docs/mpc.md). Ipopt
// never saves a MUMPS instance and nothing reads the estimate (it only fills
// KEEP8(55:58), RINFO(7:8) and RINFOG(17:18), informational sizes), so the
// solution is bit for bit the same without it (tested:
// MumpsSaveEstimate.SkippingChangesNoSolution).
//
// So mumps_save_estimate.cpp defines that routine for the executable
// (exported with --export-dynamic-symbol, so libdmumps' calls through its PLT
// resolve here) and returns size 0 at no cost. MPCG_MUMPS_SAVE_ESTIMATE=1 in
// the environment, or set_mumps_save_estimate(true), forwards to the real
// routine instead. A MUMPS without the routine never calls it: harmless.
//
// Written for MUMPS 5.5: built only with MPCG_IPOPT_INTERPOSERS, which is on
// by default only for that version (services/mpc/CMakeLists.txt). Private to
// mpcg_mpc (its tests reach it through a private include directory).
#pragma once

#include <cstdint>

namespace mpcg::mpc::detail {

/// true: forward to MUMPS's own estimate; false (default unless
/// MPCG_MUMPS_SAVE_ESTIMATE=1): report size 0 without computing it.
void set_mumps_save_estimate(bool compute);
bool mumps_save_estimate();

/// Calls MUMPS made to the estimate so far, skipped and forwarded (for tests).
struct MumpsSaveEstimateCalls {
  std::uint64_t skipped = 0;
  std::uint64_t forwarded = 0;
};
MumpsSaveEstimateCalls mumps_save_estimate_calls();

}  // namespace mpcg::mpc::detail
