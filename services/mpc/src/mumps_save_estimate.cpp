#include "mumps_save_estimate.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace mpcg::mpc::detail {
namespace {

// The routine's Fortran name as gfortran mangles a module procedure.
#define MPCG_MUMPS_SAVE_ESTIMATE_SYMBOL __dmumps_save_restore_MOD_dmumps_compute_memory_save
#define MPCG_STRINGIFY_(x) #x
#define MPCG_STRINGIFY(x) MPCG_STRINGIFY_(x)

// SUBROUTINE DMUMPS_COMPUTE_MEMORY_SAVE(id, TOTAL_FILE_SIZE, TOTAL_STRUC_SIZE)
// with TYPE(DMUMPS_STRUC) id and INTEGER(8) outputs: three addresses.
using EstimateFn = void (*)(void* instance, std::int64_t* file_size, std::int64_t* struc_size);

bool compute_from_environment() {
  const char* value = std::getenv("MPCG_MUMPS_SAVE_ESTIMATE");
  return value != nullptr && std::strcmp(value, "1") == 0;
}

std::atomic<bool>& compute_flag() {
  static std::atomic<bool> flag{compute_from_environment()};
  return flag;
}

std::atomic<std::uint64_t> skipped_calls{0};
std::atomic<std::uint64_t> forwarded_calls{0};

EstimateFn real_estimate() {
  static const EstimateFn real = reinterpret_cast<EstimateFn>(
      dlsym(RTLD_NEXT, MPCG_STRINGIFY(MPCG_MUMPS_SAVE_ESTIMATE_SYMBOL)));
  return real;
}

}  // namespace

void set_mumps_save_estimate(bool compute) {
  compute_flag().store(compute);
}

bool mumps_save_estimate() {
  return compute_flag().load();
}

MumpsSaveEstimateCalls mumps_save_estimate_calls() {
  return {skipped_calls.load(), forwarded_calls.load()};
}

}  // namespace mpcg::mpc::detail

extern "C" void MPCG_MUMPS_SAVE_ESTIMATE_SYMBOL(void* instance, std::int64_t* file_size,
                                                std::int64_t* struc_size) {
  using namespace mpcg::mpc::detail;
  if (mumps_save_estimate()) {
    if (const EstimateFn real = real_estimate()) {
      ++forwarded_calls;
      real(instance, file_size, struc_size);
      return;
    }
  }
  ++skipped_calls;
  *file_size = 0;
  *struc_size = 0;
}
