// Ipopt 3.11 times every phase of every iteration with getrusage(RUSAGE_SELF),
// about 120 calls per warm MPC solve, and has no option to stop it. On the
// virtual machines mpcg runs on, one such call costs 2-4 us (a system call
// that walks every thread of the process: DDS has a dozen), which is a
// quarter of a warm solve's CPU time (measured with bench_mpc: 874 -> 661 us
// per solve). mpcg never reads Ipopt's CPU times: the solve budget is a
// wall-clock check in MpcNlp::intermediate_callback and solve_ms comes from
// std::chrono::steady_clock.
//
// So this file defines getrusage() for the whole executable. It forwards
// every call to the kernel, except RUSAGE_SELF calls made on a thread inside
// a QuietCpuTimers scope, which get an all-zero rusage at no cost. Ipopt's
// statistics then report 0 s of CPU (and max_cpu_time can never trigger);
// any other caller, on any thread or outside a solve, sees the real figures.
#pragma once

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

}  // namespace mpcg::mpc::detail
