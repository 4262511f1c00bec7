// Counters of the DDS entities: matching, deadline, liveliness and
// incompatible-QoS events, and the events themselves as both vendors report
// them (no vendor type here).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace mpcg::dds {

struct WriterStatus {
  std::uint32_t matched_readers = 0;   ///< currently matched
  std::uint64_t deadline_missed = 0;   ///< offered deadline missed, total (per instance)
  std::uint64_t liveliness_lost = 0;   ///< times this writer failed its lease, total
  std::uint64_t incompatible_qos = 0;  ///< readers refused for QoS, total
  std::uint64_t written = 0;           ///< samples written through this writer
  /// The policy of the last refused reader ("reliability", "deadline", ...;
  /// qos_policy_name), "" if none.
  std::string last_incompatible_policy;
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
  /// The policy of the last refused writer, "" if none.
  std::string last_incompatible_policy;
};

/// The name of a DDS QoS policy id as the DDS specification numbers them
/// (1 user_data .. 22 durability_service; both vendors use these ids):
/// "reliability", "deadline", ...; "policy N" for another id.
std::string qos_policy_name(std::uint32_t standard_policy_id);

/// What a reader or writer reports as it happens (a middleware thread).
struct DdsEvent {
  enum class Kind {
    /// A writer this reader would match offers less than it requests.
    kRequestedIncompatibleQos,
    /// A reader this writer would match requests more than it offers.
    kOfferedIncompatibleQos,
    /// A matched writer of this reader stopped being alive (lease expired,
    /// process gone).
    kLivelinessLost,
    /// This writer failed to assert its own liveliness in time.
    kWriterLivelinessLost,
  };
  Kind kind = Kind::kRequestedIncompatibleQos;
  std::string topic;
  std::string policy;               ///< incompatible QoS: the policy (qos_policy_name)
  std::uint64_t total = 0;          ///< events of this kind on this entity so far
  std::uint32_t alive_writers = 0;  ///< kLivelinessLost: writers still alive
};

/// One line for a log: "incompatible QoS on mpcg/nav_state: a writer offers
/// less than this reader requests (policy reliability, 1 so far)".
std::string describe(const DdsEvent& event);

using DdsEventHandler = std::function<void(const DdsEvent&)>;

/// Another participant's writer, as this participant's discovery knows it.
struct DiscoveredWriter {
  std::string topic;
  bool exclusive = false;   ///< ownership kind EXCLUSIVE
  long strength = 0;        ///< ownership strength (meaningful when exclusive)
  std::string participant;  ///< its participant's GUID prefix, 24 hex digits
};

/// A participant's events so far, over all its readers and writers.
struct DdsEventTotals {
  std::uint64_t incompatible_qos = 0;  ///< requested and offered
  std::uint64_t liveliness_lost = 0;   ///< readers' writers and own writers
  std::string last_incompatible_topic;
  std::string last_incompatible_policy;
};

}  // namespace mpcg::dds
