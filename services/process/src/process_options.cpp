#include "mpcg/process/process_options.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>

#include "mpcg/common/input_error.hpp"
#include "mpcg/process/match_watch.hpp"

namespace mpcg::process {

namespace {

/// The environment's defaults, or the reason they are bad.
void read_environment_defaults(ProcessOptions& options) {
  try {
    options.dds = dds::to_string(dds::default_vendor());
  } catch (const InputError& error) {
    options.vendor_error = error;
  }
  try {
    options.domain = dds::default_domain();
  } catch (const InputError& error) {
    options.domain_error = error;
  }
}

const char* env_or_empty(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

/// --interface and --peers, with their variables as the defaults.
void add_network_flags(CLI::App& app, ProcessOptions& options) {
  options.interface = env_or_empty("MPCG_DDS_INTERFACE");
  options.peers = env_or_empty("MPCG_DDS_PEERS");
  app.add_option("--interface", options.interface,
                 "NAME|ADDRESS: the network interface of DDS traffic between hosts, e.g. eth0 "
                 "or 192.168.1.20 (default $MPCG_DDS_INTERFACE; none: loopback, "
                 "docs/integration.md)")
      ->each([&options](const std::string&) { options.interface_given = true; });
  app.add_option("--peers", options.peers,
                 "HOST[,HOST...]: discover these hosts by unicast, multicast off (default "
                 "$MPCG_DDS_PEERS)")
      ->each([&options](const std::string&) { options.peers_given = true; });
}

}  // namespace

void apply_network(const ProcessOptions& options, dds::ParticipantOptions& participant) {
  if (!options.interface.empty()) {
    participant.interface_address =
        dds::resolve_interface(options.interface,
                               options.interface_given ? "interface" : "MPCG_DDS_INTERFACE")
            .address;
  }
  if (!options.peers.empty()) {
    participant.peers =
        dds::resolve_peers(options.peers, options.peers_given ? "peers" : "MPCG_DDS_PEERS");
  }
}

void add_process_flags(CLI::App& app, ProcessOptions& options) {
  read_environment_defaults(options);
  app.add_option("--dds", options.dds, "DDS vendor: cyclone | fastdds (default $MPCG_DDS_VENDOR)")
      ->capture_default_str()
      ->each([&options](const std::string&) { options.dds_given = true; });
  app.add_option("--domain", options.domain, "DDS domain 0-232 (default $MPCG_DDS_DOMAIN or 0)")
      ->capture_default_str()
      ->each([&options](const std::string&) { options.domain_given = true; });
  app.add_flag("--lockstep", options.lockstep,
               "simulated time: each sample waits for the answer to the previous one");
  app.add_option("--log-level", options.log_level, "trace|debug|info|warn|error|off")
      ->capture_default_str();
  app.add_option("--secure", options.secure,
                 "DDS Security: directory with identity_ca.pem, permissions_ca.pem, "
                 "governance.p7s, <identity>.{cert,key}, permissions-<identity>.p7s "
                 "(default $MPCG_DDS_SECURITY; docs/security.md)");
  app.add_flag("--vehicle-partitions", options.vehicle_partitions,
               "each vehicle's traffic in the DDS partition of its id (a process of one "
               "--vehicle in that one, the others read every one), so that DDS Security "
               "permissions can grant an identity one vehicle (docs/security.md)");
  app.add_option("--secure-identity", options.secure_identity,
                 "identity in the --secure directory (default: this process's name)");
  add_network_flags(app, options);
}

void add_ros2_flag(CLI::App& app, ProcessOptions& options) {
  app.add_flag("--ros2", options.ros2,
               "speak the ROS 2 profile (rt/NS/odom, cmd_vel, ...; docs/ros2.md) instead of the "
               "native topics; honours ROS_DOMAIN_ID and ROS_LOCALHOST_ONLY");
}

Ros2Environment ros2_environment() {
  Ros2Environment env;
  const char* domain = std::getenv("ROS_DOMAIN_ID");
  if (domain != nullptr && *domain != '\0') env.domain = dds::parse_domain(domain, "ROS_DOMAIN_ID");
  const char* localhost = std::getenv("ROS_LOCALHOST_ONLY");
  if (localhost != nullptr && *localhost != '\0') {
    const std::string value = localhost;
    if (value != "0" && value != "1") {
      throw InputError("ROS_LOCALHOST_ONLY", "must be 0 or 1, got '" + value + "'");
    }
    env.localhost_only = value == "1";
  }
  return env;
}

int effective_domain(const ProcessOptions& options) {
  if (options.domain_given || !options.ros2) return options.domain;
  const char* native = std::getenv("MPCG_DDS_DOMAIN");
  if (native != nullptr && *native != '\0') return options.domain;
  return ros2_environment().domain.value_or(options.domain);
}

void check_environment(const ProcessOptions& options) {
  if (options.vendor_error && !options.dds_given) throw *options.vendor_error;
  if (options.domain_error && !options.domain_given) throw *options.domain_error;
  if (options.ros2) ros2_environment();
  dds::ParticipantOptions network;
  apply_network(options, network);
}

std::string ProcessOptions::default_security_dir() {
  const char* value = std::getenv("MPCG_DDS_SECURITY");
  return value != nullptr ? value : "";
}

std::string identity_name(const std::string& participant_name) {
  const std::string prefix = "mpcg-";
  return participant_name.rfind(prefix, 0) == 0 ? participant_name.substr(prefix.size())
                                                : participant_name;
}

std::vector<std::string> vehicle_partitions(const ProcessOptions& options,
                                            const std::string& vehicle) {
  if (!options.vehicle_partitions || vehicle.empty()) return {};
  dds::validate_partition(vehicle, "vehicle");
  return {vehicle};
}

std::shared_ptr<dds::Participant> make_participant(const ProcessOptions& options,
                                                   const std::string& name,
                                                   const std::string& vehicle) {
  spdlog::set_level(spdlog::level::from_str(options.log_level));
  check_environment(options);
  const dds::Vendor vendor = dds::parse_vendor(options.dds, "dds");
  if (options.domain < 0 || options.domain > dds::kMaxDomainId) {
    dds::parse_domain(std::to_string(options.domain));  // throws InputError("domain")
  }
  const int domain = effective_domain(options);
  dds::ParticipantOptions participant = dds::ParticipantOptions::from_environment();
  participant.name = name;
  const char* native_network = std::getenv("MPCG_DDS_NETWORK");
  if (options.ros2 && (native_network == nullptr || *native_network == '\0')) {
    participant.network =
        ros2_environment().localhost_only ? dds::Network::kLoopback : dds::Network::kVendorDefault;
  }
  apply_network(options, participant);
  if (options.lockstep) {
    participant.timing.deadline_periods = 0.0;
    participant.timing.heartbeat_period = kLockstepHeartbeatPeriod;
  }
  if (!options.secure.empty()) {
    const std::string identity =
        options.secure_identity.empty() ? identity_name(name) : options.secure_identity;
    participant.security =
        dds::SecurityFiles::from_directory(options.secure, identity, vendor, "secure");
  }
  participant.partitions = vehicle_partitions(options, vehicle);
  if (participant.security.enabled()) participant.peer_watch = stalled_peer_watch(name);
  auto made = dds::make_participant(vendor, domain, participant);
  for (const dds::PortCollision& moved : made->port_collisions()) {
    spdlog::warn(
        "{}: DDS had bound a socket to UDP port {}, {}: made domain {} again on other ports, "
        "so that participants of domain {} cannot join it (docs/dds.md)",
        name, moved.port, dds::describe(moved.owner), domain, moved.owner.domain);
  }
  made->set_event_handler(log_dds_event(name));
  return made;
}

dds::PeerWatch stalled_peer_watch(const std::string& name, double bound_seconds) {
  auto watch = std::make_shared<MatchWatch>(bound_seconds);
  return [name, watch](const std::vector<dds::DiscoveredPeer>& peers) {
    // Every mpcg participant has endpoints; discovery shows them within
    // about a second of the handshake (docs/security.md, Measured).
    std::vector<PeerSeen> seen;
    for (const dds::DiscoveredPeer& peer : peers) {
      seen.push_back({peer.key, peer.name, peer.endpoints});
    }
    const std::vector<std::string> due =
        watch->due(monotonic_seconds(), unmatched_peers(seen, name));
    for (const std::string& key : due) {
      auto peer = std::find_if(peers.begin(), peers.end(),
                               [&](const dds::DiscoveredPeer& p) { return p.key == key; });
      spdlog::warn(
          "{}: peer participant '{}' ({}) known for {:.0f} s with none of its endpoints "
          "(the secure cross-vendor stall, docs/security.md): recreating this participant "
          "(recovery {})",
          name, peer->name, key, watch->bound(), watch->recoveries());
    }
    return !due.empty();
  };
}

dds::DdsEventHandler log_dds_event(const std::string& name) {
  return [name](const dds::DdsEvent& event) {
    // Incompatible QoS means no data will flow: a warning. Liveliness
    // loss is a peer leaving, also the normal end of a run.
    const bool incompatible = event.kind == dds::DdsEvent::Kind::kRequestedIncompatibleQos ||
                              event.kind == dds::DdsEvent::Kind::kOfferedIncompatibleQos;
    spdlog::log(incompatible ? spdlog::level::warn : spdlog::level::info, "{}: {}", name,
                dds::describe(event));
  };
}

dds::QosProfile stream_qos(const dds::Participant& participant, dds::MessageType type,
                           bool keep_every_sample) {
  dds::QosProfile qos = participant.default_qos(type);
  if (keep_every_sample) {
    qos.history_depth = 256;
  }
  return qos;
}

dds::QosProfile ros2_qos(Ros2Topic topic, bool keep_every_sample) {
  dds::QosProfile qos;
  qos.reliability = dds::Reliability::kReliable;
  qos.durability = dds::Durability::kVolatile;
  qos.history_depth = 10;
  qos.deadline = 0.0;
  qos.liveliness_lease = 0.0;
  qos.max_instances = 1;  // keyless
  switch (topic) {
    case Ros2Topic::kOdometryIn:
      qos.reliability = dds::Reliability::kBestEffort;
      qos.history_depth = 5;
      break;
    case Ros2Topic::kMission:
      qos.durability = dds::Durability::kTransientLocal;
      qos.history_depth = 1;
      return qos;
    case Ros2Topic::kOdometryOut:
    case Ros2Topic::kCommand:
    case Ros2Topic::kPredictedPath:
    case Ros2Topic::kDiagnostics:
      break;
  }
  const bool stream = topic == Ros2Topic::kOdometryIn || topic == Ros2Topic::kOdometryOut ||
                      topic == Ros2Topic::kCommand;
  if (keep_every_sample && stream) {
    qos.reliability = dds::Reliability::kReliable;
    qos.history_depth = 256;
  }
  return qos;
}

void warn_topic_unavailable(const std::string& topic, const std::exception& error) {
  spdlog::warn("{}: not available, carrying on without it: {}", topic, error.what());
}

msg::Time wall_time() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  return {ns / 1000000000, static_cast<std::uint32_t>(ns % 1000000000)};
}

StatusPublisher::StatusPublisher(dds::Participant& participant, std::string process)
    : participant_(participant),
      writer_(participant.create_writer<msg::Status>()),
      process_(std::move(process)) {}

bool StatusPublisher::due() const {
  return monotonic_seconds() - last_ >= 1.0;
}

void StatusPublisher::unregister(const std::string& vehicle_id) {
  msg::Status key;
  key.vehicle_id = vehicle_id;
  key.process = process_;
  try {
    writer_.unregister(key);
  } catch (const std::exception& error) {
    spdlog::warn("{}: Status of '{}' not unregistered: {}", process_, vehicle_id, error.what());
  }
}

void StatusPublisher::mark_published() {
  last_ = monotonic_seconds();
}

void StatusPublisher::publish(const std::string& vehicle_id, const service::Counters& counters,
                              msg::ProcessState state, bool force) {
  if (!force && !due()) return;
  msg::Status status;
  status.vehicle_id = vehicle_id;
  status.process = process_;
  status.stamp = wall_time();
  status.state = state;
  status.rejected_messages = counters.rejected;
  status.deadline_misses = counters.deadline_misses;
  status.solver_failures = counters.solver_failures;
  status.published = counters.published;
  status.received = counters.received;
  status.text = counters.last_problem.substr(0, msg::kStatusTextMax);
  const dds::DdsEventTotals events = participant_.event_totals();
  status.incompatible_qos = events.incompatible_qos;
  status.incompatible_qos_last =
      events.incompatible_qos == 0
          ? ""
          : (events.last_incompatible_topic + " " + events.last_incompatible_policy)
                .substr(0, msg::kStatusQosLastMax);
  status.liveliness_lost = events.liveliness_lost;
  status.dds_recoveries = participant_.recreations();
  try {
    writer_.write(status);
  } catch (const std::exception& error) {
    spdlog::warn("{}: status not published: {}", process_, error.what());
  }
}

}  // namespace mpcg::process
