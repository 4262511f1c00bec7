#include "mpcg/mpc/detail/quiet_cpu_timers.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>

namespace mpcg::mpc::detail {
namespace {
thread_local int quiet_depth = 0;
}  // namespace

QuietCpuTimers::QuietCpuTimers() {
  ++quiet_depth;
}
QuietCpuTimers::~QuietCpuTimers() {
  --quiet_depth;
}
bool QuietCpuTimers::active() {
  return quiet_depth > 0;
}

}  // namespace mpcg::mpc::detail

// Interposes the C library's getrusage for the executable and every shared
// library it loads (libipopt's calls resolve here first). Linked in with
// mpc_solver.cpp, which uses QuietCpuTimers, so no executable that solves an
// MPC can be without it.
extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  if (who == RUSAGE_SELF && mpcg::mpc::detail::QuietCpuTimers::active() && usage != nullptr) {
    std::memset(usage, 0, sizeof(*usage));
    return 0;
  }
  return static_cast<int>(::syscall(SYS_getrusage, who, usage));
}
