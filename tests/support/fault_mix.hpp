// Test helper: the mix of network faults the fault tests run under.
#pragma once

#include <cstdint>

#include "mpcg/faults/fault_channel.hpp"

namespace mpcg::test {

/// Drops 30 % and delays 30 % of the messages (by up to `delay_max` s), and
/// holds back the fraction `reorder` of them behind up to `reorder_window`
/// later ones; from `seed`, over the whole run unless the caller sets the
/// window (start, stop).
inline faults::FaultSettings lossy_mix(std::uint64_t seed, double delay_max, double reorder,
                                       int reorder_window) {
  faults::FaultSettings f;
  f.seed = seed;
  f.drop = 0.3;
  f.delay_probability = 0.3;
  f.delay_max = delay_max;
  f.reorder_probability = reorder;
  f.reorder_window = reorder_window;
  return f;
}

}  // namespace mpcg::test
