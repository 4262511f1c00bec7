// Ipopt 3.11 times every phase of every iteration with getrusage(RUSAGE_SELF)
// and has no option to stop it; on a virtual machine each call is a system
// call that walks every thread of the process (DDS runs a dozen), a large
// share of a warm solve's CPU time (figures: docs/mpc.md). mpcg never reads
// Ipopt's CPU times: the solve budget is a wall-clock check in
// MpcNlp::intermediate_callback and solve_ms comes from
// std::chrono::steady_clock.
//
// So quiet_cpu_timers.cpp defines getrusage() for the whole executable. It
// forwards every call to the kernel, except RUSAGE_SELF calls made on a
// thread inside a QuietCpuTimers scope, which get an all-zero rusage at no
// cost. Ipopt's statistics then report 0 s of CPU (and max_cpu_time can never
// trigger); any other caller, on any thread or outside a solve, sees the real
// figures.
//
// Written for Ipopt 3.11: built only with MPCG_IPOPT_INTERPOSERS, which is on
// by default only for that version (services/mpc/CMakeLists.txt). Private to
// mpcg_mpc (its tests reach it through a private include directory).
#pragma once

#include <cstdint>

namespace mpcg::mpc::detail {

/// While an instance lives, RUSAGE_SELF queries on this thread return zeros.
/// Nestable; not movable.
class QuietCpuTimers {
 public:
  QuietCpuTimers();
  ~QuietCpuTimers();
  QuietCpuTimers(const QuietCpuTimers&) = delete;
  QuietCpuTimers& operator=(const QuietCpuTimers&) = delete;

  /// True on a thread inside a scope (for tests).
  static bool active();
};

/// Calls that reached the getrusage replacement so far, on every thread:
/// answered with zeros, and passed on to the kernel (for tests).
struct GetrusageCalls {
  std::uint64_t quieted = 0;
  std::uint64_t forwarded = 0;
};
GetrusageCalls getrusage_calls();

}  // namespace mpcg::mpc::detail
