// Vendor-neutral QoS: the few policies mpcg uses, set explicitly on both the
// writer and the reader side (the vendors' defaults differ: Fast DDS writers
// default to reliable transient-local, readers to best-effort volatile).
#pragma once

#include <string>
#include <vector>

#include "mpcg/dds/topics.hpp"

namespace mpcg::dds {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
/// Shared: a reader takes every writer's samples. Exclusive: per instance
/// (key), only the samples of the strongest alive writer (DDS's tie rule
/// picks one of equal strength); readers and writers must agree, or they do
/// not match (policy "ownership").
enum class Ownership { kShared, kExclusive };

/// Largest ownership strength: both vendors' range (Cyclone int32, Fast DDS
/// uint32).
inline constexpr long kMaxOwnershipStrength = 2147483647L;

/// Matching rules (DDS request/offer): a reader matches a writer only if the
/// writer's reliability and durability are at least the reader's, the
/// writer's deadline is <= the reader's and its liveliness lease <= the
/// reader's. The per-topic profiles below are the same on both sides.
struct QosProfile {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int history_depth = 1;           ///< keep-last depth, per instance (key)
  double deadline = 0.0;           ///< s, per instance; 0 = none (infinite)
  double liveliness_lease = 0.0;   ///< s, automatic liveliness; 0 = infinite
  double max_blocking_time = 0.1;  ///< s, reliable writers
  /// Keys (vehicle ids) a writer or reader holds; 0 = unlimited, the
  /// default. A reliable reader at its instance limit does not drop a sample
  /// of one more key, it refuses it and the writer repeats it, and Cyclone
  /// retries it on the thread that delivers every other writer's data too:
  /// one peer writing more keys than the limit blinds the reader for all
  /// (issue 17). So readers take every key and the services bound what
  /// they keep (guidance_server --max-vehicles, docs/reliability.md).
  int max_instances = 0;
  Ownership ownership = Ownership::kShared;
  /// Writers with exclusive ownership: 0..kMaxOwnershipStrength, highest wins.
  long ownership_strength = 0;
  /// DDS partitions (a Publisher/Subscriber policy; each backend keeps one
  /// publisher and subscriber per partition set). Empty: the default
  /// partition. A reader and a writer match only if they share a partition;
  /// "*" and "?" are wildcards (fnmatch) on one side. Under DDS Security the
  /// permissions may grant an identity some partitions only: --vehicle-
  /// partitions puts each vehicle's traffic in a partition named after it
  /// (docs/security.md).
  std::vector<std::string> partitions;
};

/// The longest partition name accepted (the vendors take any length; a
/// bound keeps a discovery message small).
inline constexpr std::size_t kMaxPartitionLength = 64;

/// The timing the default profiles are derived from.
struct QosTiming {
  double ts = 0.125;  ///< s, sampling time of the loop
  /// Deadline of NavState, YawRateReference and ActuatorCommand in units of
  /// ts; 0 disables the deadline (e.g. for lock-step runs).
  double deadline_periods = 4.0;
  double liveliness_lease = 1.0;  ///< s, of the streaming topics and Status; 0 = infinite
  double status_deadline = 3.0;   ///< s, of the Status heartbeat; 0 = none
  /// The YawRateReference must hand over to a standby within 2 samples
  /// when the primary dies: Cyclone readers notice by the liveliness lease,
  /// Fast DDS readers only by the deadline (docs/reliability.md, section 11).
  /// Its deadline in units of ts, at most deadline_periods (so 0 = none).
  double reference_deadline_periods = 2.4;
  /// s, the liveliness lease of the YawRateReference and CurrentEstimate;
  /// 0 = infinite.
  double reference_lease = 0.2;
  /// s, how often a reliable writer with unacknowledged samples sends a
  /// heartbeat (the readers acknowledge and ask for repairs on it): Fast
  /// DDS per writer, Cyclone per domain (Internal/HeartbeatInterval).
  /// Lock-step runs use less, as they wait for acknowledgments
  /// (process::ReaderPacing).
  double heartbeat_period = 0.1;
};

/// The per-topic profiles (docs/dds.md):
/// - NavState, ActuatorCommand: reliable, volatile, keep-last 1,
///   deadline = deadline_periods * ts, liveliness lease;
/// - YawRateReference: as NavState but exclusive ownership (hot standby,
///   docs/reliability.md), deadline min(deadline_periods,
///   reference_deadline_periods) * ts and the reference_lease;
/// - Mission, GuidanceConfig: reliable, transient-local, keep-last 1 per key,
///   no deadline, infinite liveliness;
/// - Status: reliable, volatile, keep-last 1, status_deadline, lease;
/// - CurrentEstimate: reliable, volatile, keep-last 1, no deadline,
///   exclusive ownership, reference_lease.
/// Throws mpcg::InputError for a bad timing.
QosProfile default_qos(MessageType type, const QosTiming& timing = {});

/// Throws mpcg::InputError naming the bad field ("qos.history_depth", ...).
/// Partitions: each non-empty, at most kMaxPartitionLength characters,
/// printable ASCII without spaces or the escape character '\\', no duplicates.
void validate(const QosProfile& qos);
/// The check of one partition name; InputError(field).
void validate_partition(const std::string& name, const std::string& field = "qos.partitions");
void validate(const QosTiming& timing);

}  // namespace mpcg::dds
