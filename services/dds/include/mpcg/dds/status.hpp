// Counters of the DDS entities: matching, deadline and liveliness events.
#pragma once

#include <cstdint>
#include <string>

namespace mpcg::dds {

struct WriterStatus {
  std::uint32_t matched_readers = 0;   ///< currently matched
  std::uint64_t deadline_missed = 0;   ///< offered deadline missed, total (per instance)
  std::uint64_t liveliness_lost = 0;   ///< times this writer failed its lease, total
  std::uint64_t incompatible_qos = 0;  ///< readers refused for QoS, total
  std::uint64_t written = 0;           ///< samples written through this writer
};

struct ReaderStatus {
  std::uint32_t matched_writers = 0;   ///< currently matched
  std::uint32_t alive_writers = 0;     ///< matched writers currently alive
  std::uint64_t deadline_missed = 0;   ///< requested deadline missed, total (per instance)
  std::uint64_t liveliness_lost = 0;   ///< times a writer went alive -> not alive, total
  std::uint64_t samples_lost = 0;      ///< reported by the middleware, total
  std::uint64_t samples_rejected = 0;  ///< by the middleware (resource limits), total
  std::uint64_t incompatible_qos = 0;  ///< writers refused for QoS, total
  std::uint64_t invalid_samples = 0;   ///< dropped by us: bounds or enum out of range
  std::uint64_t received = 0;          ///< valid samples handed out by read/take
  std::string last_invalid_reason;     ///< why the last invalid sample was dropped
};

}  // namespace mpcg::dds
