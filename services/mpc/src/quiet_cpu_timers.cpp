#include "quiet_cpu_timers.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace mpcg::mpc::detail {
namespace {
thread_local int quiet_depth = 0;
std::atomic<std::uint64_t> quieted_calls{0};
std::atomic<std::uint64_t> forwarded_calls{0};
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

GetrusageCalls getrusage_calls() {
  return {quieted_calls.load(), forwarded_calls.load()};
}

}  // namespace mpcg::mpc::detail

#if MPCG_IPOPT_INTERPOSERS
// Interposes the C library's getrusage for the executable and every shared
// library it loads (libipopt's calls resolve here first). Linked in with
// mpc_solver.cpp, which uses QuietCpuTimers, so no executable that solves an
// MPC can be without it. Without MPCG_IPOPT_INTERPOSERS the scope stays and
// changes nothing: every call goes to the C library's own getrusage.
extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  using namespace mpcg::mpc::detail;
  if (who == RUSAGE_SELF && QuietCpuTimers::active() && usage != nullptr) {
    quieted_calls.fetch_add(1, std::memory_order_relaxed);
    std::memset(usage, 0, sizeof(*usage));
    return 0;
  }
  forwarded_calls.fetch_add(1, std::memory_order_relaxed);
  return static_cast<int>(::syscall(SYS_getrusage, who, usage));
}
#endif
