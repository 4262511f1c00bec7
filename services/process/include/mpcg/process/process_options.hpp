// What every mpcg DDS process and client shares: the --dds, --domain,
// --lockstep and --log-level flags, the participant they give, the streaming
// QoS, message time and the Status heartbeat. What needs no DDS (stop flag,
// monotonic clock, child processes) is in mpcg_process_runtime.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/dds/participant.hpp"
#include "mpcg/process/runtime.hpp"
#include "mpcg/service/counters.hpp"

namespace mpcg::process {

struct ProcessOptions {
  /// cyclone | fastdds; add_process_flags sets $MPCG_DDS_VENDOR's, if valid.
  std::string dds = dds::to_string(dds::Vendor::kCyclone);
  /// add_process_flags sets $MPCG_DDS_DOMAIN's, if valid.
  int domain = 0;
  bool lockstep = false;  ///< simulated time: answer each seq, no wall-clock deadlines
  std::string log_level = "info";
  /// DDS Security directory (dds::SecurityFiles::from_directory's layout);
  /// empty: security off. Default $MPCG_DDS_SECURITY.
  std::string secure = default_security_dir();
  /// The identity in `secure` (its certificate, key, permissions); empty:
  /// the process's own (identity_name()).
  std::string secure_identity;
  /// The ROS 2 profile (docs/ros2.md) instead of the native topics: the
  /// domain then defaults to $ROS_DOMAIN_ID and the network to loopback
  /// under ROS_LOCALHOST_ONLY=1, else the vendor's own configuration.
  bool ros2 = false;
  /// --vehicle-partitions: each vehicle's traffic in the DDS partition of
  /// its id, so that DDS Security permissions can grant an identity one
  /// vehicle (docs/security.md). Off: the default partition, as always.
  bool vehicle_partitions = false;
  /// --interface NAME|ADDRESS, default $MPCG_DDS_INTERFACE: the network
  /// interface between hosts (docs/integration.md); empty: MPCG_DDS_NETWORK's.
  std::string interface;
  /// --peers HOST[,HOST...], default $MPCG_DDS_PEERS: unicast discovery of
  /// these hosts, multicast off; empty: none.
  std::string peers;
  bool interface_given = false;  ///< --interface was on the command line
  bool peers_given = false;      ///< --peers was on the command line
  bool domain_given = false;     ///< --domain was on the command line
  bool dds_given = false;        ///< --dds was on the command line
  /// A bad $MPCG_DDS_VENDOR or $MPCG_DDS_DOMAIN, thrown by make_participant
  /// unless the flag it stands for was given: a bad variable must not stop
  /// --help, a command without DDS, or a process told otherwise.
  std::optional<InputError> vendor_error;
  std::optional<InputError> domain_error;

  static std::string default_security_dir();
};

/// Registers --dds, --domain, --lockstep, --log-level, --secure,
/// --secure-identity, --interface and --peers on `app`, with
/// $MPCG_DDS_VENDOR and $MPCG_DDS_DOMAIN as the defaults (a bad one is kept
/// in vendor_error / domain_error), $MPCG_DDS_INTERFACE and $MPCG_DDS_PEERS
/// (checked where a participant would use them).
void add_process_flags(CLI::App& app, ProcessOptions& options);

/// Resolves --interface and --peers (or their variables) into `participant`:
/// InputError naming the flag, or the variable when the flag was not given,
/// for an interface this host lacks or a bad peer.
void apply_network(const ProcessOptions& options, dds::ParticipantOptions& participant);

/// Registers --ros2 (for the processes and clients that speak the ROS 2
/// profile).
void add_ros2_flag(CLI::App& app, ProcessOptions& options);

/// The ROS 2 environment as rmw reads it.
struct Ros2Environment {
  std::optional<int> domain;    ///< ROS_DOMAIN_ID (0..232); empty when unset or empty
  bool localhost_only = false;  ///< ROS_LOCALHOST_ONLY=1
};
/// Throws InputError naming the variable for a bad value.
Ros2Environment ros2_environment();

/// Throws the InputError of a bad $MPCG_DDS_VENDOR or $MPCG_DDS_DOMAIN
/// whose flag was not given, of a bad --interface or --peers (apply_network),
/// and (--ros2) of a bad ROS_DOMAIN_ID or
/// ROS_LOCALHOST_ONLY. make_participant calls it; a launcher that only
/// forwards the options calls it itself.
void check_environment(const ProcessOptions& options);

/// The domain the options mean: --domain, else $MPCG_DDS_DOMAIN, else (with
/// --ros2) $ROS_DOMAIN_ID, else 0.
int effective_domain(const ProcessOptions& options);

/// The ROS 2 profile's topics, for their QoS (docs/ros2.md).
enum class Ros2Topic {
  kOdometryIn,     ///< best-effort reader, keep last 5: matches any publisher
  kOdometryOut,    ///< reliable writer, keep last 10
  kMission,        ///< reliable, transient local, keep last 1 (latched)
  kCommand,        ///< cmd_vel: reliable, volatile, keep last 10 (ROS 2's default)
  kPredictedPath,  ///< reliable, volatile, keep last 10
  kDiagnostics,    ///< reliable, volatile, keep last 10
};
/// The QoS of `topic`: no deadline, automatic liveliness with an infinite
/// lease (ROS 2's defaults). Lock-step, and `keep_every_sample` (the
/// recorder), make the streams (odometry, cmd_vel) reliable with keep last
/// 256, as stream_qos does for the native ones, so a lock-step run loses
/// nothing to a slower subscriber.
dds::QosProfile ros2_qos(Ros2Topic topic, bool keep_every_sample);

/// The security identity of a participant name: "mpcg-mission" -> "mission",
/// "guidance_server" -> "guidance_server".
std::string identity_name(const std::string& participant_name);

/// Applies --log-level and returns the participant the options ask for.
/// Lock-step switches the wall-clock deadlines off (QosTiming); --secure
/// turns DDS Security on (InputError("secure") naming a missing file).
/// Its DDS events are logged (log_dds_event(name)).
/// `vehicle`: the one vehicle the process serves ("" for a fleet, "*" for a
/// client that reads every vehicle). Under --vehicle-partitions the
/// participant's default profiles are in the partition `vehicle`
/// (InputError("vehicle") for a bad name); a fleet process ("") stays in
/// the default partition and makes its per-vehicle entities itself.
std::shared_ptr<dds::Participant> make_participant(const ProcessOptions& options,
                                                   const std::string& name,
                                                   const std::string& vehicle = "");

/// The partitions of a process serving `vehicle` under `options`.
std::vector<std::string> vehicle_partitions(const ProcessOptions& options,
                                            const std::string& vehicle);

/// The reliable writers' heartbeat period in lock-step (dds::QosTiming):
/// acknowledgments, which the loop waits for now and then
/// (process::ReaderPacing), come within about this.
inline constexpr double kLockstepHeartbeatPeriod = 0.01;

/// How long a peer participant may be known without any of its endpoints
/// before make_participant's watch recreates the participant (secure runs).
inline constexpr double kStalledPeerBound = 5.0;

/// The watch make_participant gives a secure participant: a peer that
/// discovery shows for `bound_seconds` with none of its endpoints (the
/// secure cross-vendor stall, docs/security.md) gets the participant
/// recreated, logged as a warning naming the peer; MatchWatch's back-off
/// applies while it lasts.
dds::PeerWatch stalled_peer_watch(const std::string& name,
                                  double bound_seconds = kStalledPeerBound);

/// The handler that logs each DDS event in one line, "NAME: incompatible
/// QoS on TOPIC: ... (policy P, N so far)" (a warning), liveliness losses
/// at info. A client that shows the events itself replaces it
/// (Participant::set_event_handler), as mpcg monitor does.
dds::DdsEventHandler log_dds_event(const std::string& name);

/// The profile of a streaming topic (NavState, YawRateReference,
/// ActuatorCommand) for writers, and for readers that must see every sample
/// (the recorder): keep-last 256 per key in lock-step, so a fast lock-step
/// run loses nothing to a slower subscriber. Matching ignores the depth.
dds::QosProfile stream_qos(const dds::Participant& participant, dds::MessageType type,
                           bool keep_every_sample);

/// Logs that an optional topic is not available (optional_entity).
void warn_topic_unavailable(const std::string& topic, const std::exception& error);

/// A writer or reader, made by `make`, of a topic the process can do without
/// (the CurrentEstimate): empty, with a warning, when the middleware refuses
/// it, e.g. under DDS Security permissions that do not grant the topic.
template <class Make>
auto optional_entity(const std::string& topic, Make&& make) -> decltype(make()) {
  try {
    return make();
  } catch (const dds::DdsError& error) {
    warn_topic_unavailable(topic, error);
    return {};
  }
}

/// The wall clock as a message time (real-time stamps).
msg::Time wall_time();

/// Publishes a Status about once a second, with the participant's DDS
/// event totals (incompatible QoS, liveliness lost).
class StatusPublisher {
 public:
  StatusPublisher(dds::Participant& participant, std::string process);
  /// Writes if a second has passed since the last write (or `force`).
  void publish(const std::string& vehicle_id, const service::Counters& counters,
               msg::ProcessState state, bool force = false);
  /// True once per second: call publish() for each key then.
  bool due() const;
  /// A vehicle no longer reported (its session closed): its Status
  /// instance unregistered, so neither side keeps it.
  void unregister(const std::string& vehicle_id);
  void mark_published();

 private:
  dds::Participant& participant_;  // outlives this: the writer keeps it alive
  dds::Writer<msg::Status> writer_;
  std::string process_;
  double last_ = -1e9;
};

}  // namespace mpcg::process
