// What a service counts, as the Status heartbeat reports it.
#pragma once

#include <cstdint>
#include <string>

namespace mpcg::service {

struct Counters {
  std::uint64_t received = 0;         ///< messages accepted
  std::uint64_t rejected = 0;         ///< messages refused (bad field, unknown vehicle, ...)
  std::uint64_t deadline_misses = 0;  ///< times the input went stale
  std::uint64_t solver_failures = 0;  ///< references from a fallback, or none at all
  std::uint64_t published = 0;        ///< outputs produced
  // Not in Status (the IDL has no field for them); in-process callers read them.
  std::uint64_t late = 0;         ///< inputs older than one answered already (also in rejected)
  std::uint64_t clock_steps = 0;  ///< times an input's stamps jumped against its seq
  std::string last_problem;       ///< the latest rejection or fault, for Status.text
};

}  // namespace mpcg::service
