// The Fast DDS 2.9 (C++ DDS API) implementation of the publish/subscribe
// interface.
#include <arpa/inet.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "dispatch.hpp"
#include "fastdds_convert.hpp"
#include "mpcg/dds/participant.hpp"
#include "vendor_factories.hpp"

namespace mpcg::dds::detail {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps;

using eprosima::fastrtps::types::ReturnCode_t;

/// Status counts are int32 or uint32 depending on the status; never negative.
template <class Count>
std::uint64_t count(Count value) {
  return value > 0 ? static_cast<std::uint64_t>(value) : 0u;
}

[[noreturn]] void fail(const std::string& what) {
  throw DdsError("Fast DDS: " + what);
}

/// Fast DDS's policy ids beyond the DDS specification's 22.
std::string policy_name(fdds::QosPolicyId_t id) {
  static_assert(fdds::RELIABILITY_QOS_POLICY_ID == 11 && fdds::DEADLINE_QOS_POLICY_ID == 4 &&
                    fdds::DURABILITYSERVICE_QOS_POLICY_ID == 22,
                "Fast DDS numbers the policies as the DDS specification does");
  switch (id) {
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "data_representation";
    case fdds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID:
      return "type_consistency_enforcement";
    case fdds::DISABLEPOSITIVEACKS_QOS_POLICY_ID:
      return "disable_positive_acks";
    default:
      return qos_policy_name(static_cast<std::uint32_t>(id));
  }
}

frtps::Duration_t to_duration(double seconds) {
  if (seconds <= 0.0) return frtps::c_TimeInfinite;
  // Rounded to whole ns, as the Cyclone side does (docs/dds.md: 2.4 * 0.125 s
  // must be the same duration on both, or the deadlines do not match).
  const long long ns = std::llround(seconds * 1e9);
  return frtps::Duration_t(static_cast<std::int32_t>(ns / 1000000000LL),
                           static_cast<std::uint32_t>(ns % 1000000000LL));
}

/// True if UDP `port` on `address` (network order) can be bound (nobody,
/// Cyclone or Fast DDS, in any process, holds it).
bool port_free(in_addr_t address, std::uint32_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;
  sockaddr_in socket_address{};
  socket_address.sin_family = AF_INET;
  socket_address.sin_port = htons(static_cast<std::uint16_t>(port));
  socket_address.sin_addr.s_addr = address;
  const bool free =
      ::bind(fd, reinterpret_cast<const sockaddr*>(&socket_address), sizeof(socket_address)) == 0;
  ::close(fd);
  return free;
}

/// Free on 127.0.0.1 and, if given, on the interface's address (a
/// participant bound there holds the port on that address only).
bool ports_free(const std::string& interface_address, std::uint32_t port) {
  in_addr address{};
  const bool on_interface =
      !interface_address.empty() && inet_pton(AF_INET, interface_address.c_str(), &address) == 1;
  for (const std::uint32_t p : {port, port + 1}) {
    if (!port_free(htonl(INADDR_LOOPBACK), p)) return false;
    if (on_interface && !port_free(address.s_addr, p)) return false;
  }
  return true;
}

/// The lowest participant index whose discovery and user ports are free, or
/// -1. Fast DDS's own choice counts up per process and never reuses an id,
/// so a long-lived process would leave the range that loopback discovery
/// probes after kMaxLocalParticipants participants.
int free_participant_index(int domain, const std::string& interface_address) {
  for (int index = 0; index < kMaxLocalParticipants; ++index) {
    if (ports_free(interface_address, discovery_unicast_port(domain, index))) return index;
  }
  return -1;
}

frtps::rtps::Locator_t udp_locator(const std::string& address, std::uint32_t port) {
  frtps::rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  frtps::rtps::IPLocator::setIPv4(locator, address);
  locator.port = port;
  return locator;
}

/// Unicast discovery to the discovery ports of the first
/// kMaxLocalParticipants participants on each of `hosts`, as Cyclone does.
void announce_to(const std::vector<std::string>& hosts, int domain,
                 fdds::DomainParticipantQos& qos) {
  auto& peers = qos.wire_protocol().builtin.initialPeersList;
  peers.clear();
  for (const std::string& host : hosts) {
    for (int index = 0; index < kMaxLocalParticipants; ++index) {
      peers.push_back(udp_locator(host, discovery_unicast_port(domain, index)));
    }
  }
}

/// UDPv4 only, on `interface_address` if given (the whitelist takes
/// addresses, not interface names, in 2.9): no built-in transports, so no
/// shared memory unless asked for (the container trap, docs/dds.md).
void use_udp(const std::string& interface_address, bool shared_memory,
             fdds::DomainParticipantQos& qos) {
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.clear();
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  if (!interface_address.empty()) udp->interfaceWhiteList.push_back(interface_address);
  qos.transport().user_transports.push_back(udp);
  if (shared_memory) {
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }
}

/// --interface and --peers: with peers, multicast off (discovery listens on
/// a unicast locator only and announces to the peers and to this host).
/// Needs the participant id, for the discovery port.
void apply_explicit_network(const ParticipantOptions& options, int domain,
                            fdds::DomainParticipantQos& qos) {
  if (options.peers.empty()) return;
  std::vector<std::string> hosts = options.peers;
  if (!options.interface_address.empty() &&
      std::find(hosts.begin(), hosts.end(), options.interface_address) == hosts.end()) {
    hosts.push_back(options.interface_address);
  }
  announce_to(hosts, domain, qos);
  const int index = qos.wire_protocol().participant_id;
  if (index < 0) fail("no free participant index on domain " + std::to_string(domain));
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.clear();
  const std::string listen =
      options.interface_address.empty() ? "0.0.0.0" : options.interface_address;
  builtin.metatrafficUnicastLocatorList.push_back(
      udp_locator(listen, discovery_unicast_port(domain, index)));
}

// --------------------------------------------------------------------- QoS

/// Settings shared by readers and writers; both vendors get the same ones.
template <class EndpointQos>
void apply_common(const QosProfile& profile, EndpointQos& qos) {
  qos.reliability().kind = profile.reliability == Reliability::kReliable
                               ? fdds::RELIABLE_RELIABILITY_QOS
                               : fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = to_duration(profile.max_blocking_time);
  qos.durability().kind = profile.durability == Durability::kTransientLocal
                              ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = profile.history_depth;
  qos.deadline().period = to_duration(profile.deadline);
  qos.ownership().kind = profile.ownership == Ownership::kExclusive ? fdds::EXCLUSIVE_OWNERSHIP_QOS
                                                                    : fdds::SHARED_OWNERSHIP_QOS;
  qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = to_duration(profile.liveliness_lease);
  // Must be below the lease; Fast DDS advises < 0.7 of it.
  qos.liveliness().announcement_period = profile.liveliness_lease > 0.0
                                             ? to_duration(0.4 * profile.liveliness_lease)
                                             : frtps::c_TimeInfinite;
  // The defaults (10 instances, 5000 samples) are too small for a fleet:
  // max_instances keys (0: unlimited, Fast DDS's <= 0; qos.hpp: why readers
  // take every key), keep-last depth each, and the samples they make.
  const bool unlimited = profile.max_instances <= 0;
  qos.resource_limits().max_instances = unlimited ? 0 : profile.max_instances;
  qos.resource_limits().max_samples_per_instance = profile.history_depth;
  qos.resource_limits().max_samples = unlimited ? 0 : profile.max_instances * profile.history_depth;
  qos.resource_limits().allocated_samples =
      unlimited ? 100 : std::min(100, qos.resource_limits().max_samples);
  // No zero-copy data sharing through /dev/shm: UDP only, as configured.
  qos.data_sharing().off();
  qos.endpoint().history_memory_policy = frtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}

fdds::DataWriterQos writer_qos(fdds::Publisher* publisher, const QosProfile& profile,
                               double heartbeat_period) {
  fdds::DataWriterQos qos = publisher->get_default_datawriter_qos();
  apply_common(profile, qos);
  // Deleting a writer unregisters its instances, it does not dispose them.
  qos.writer_data_lifecycle().autodispose_unregistered_instances = false;
  qos.ownership_strength().value = static_cast<std::uint32_t>(profile.ownership_strength);
  // Repair and late-joiner delivery at Cyclone's pace (100 ms), not 3 s.
  qos.reliable_writer_qos().times.heartbeatPeriod = to_duration(heartbeat_period);
  return qos;
}

fdds::DataReaderQos reader_qos(fdds::Subscriber* subscriber, const QosProfile& profile) {
  fdds::DataReaderQos qos = subscriber->get_default_datareader_qos();
  apply_common(profile, qos);
  // read() must see every instance, not the default first 32 samples.
  constexpr std::int32_t kUnlimitedRead = 1 << 20;
  qos.reader_resource_limits().max_samples_per_read =
      qos.resource_limits().max_samples > 0 ? qos.resource_limits().max_samples : kUnlimitedRead;
  return qos;
}

/// DDS Security through the builtin plugins' participant properties.
void apply_security(const SecurityFiles& security, fdds::DomainParticipantQos& qos) {
  auto uri = [](const std::string& path) {
    // Fast DDS 2.9 takes only file:// URIs (Cyclone takes file:PATH).
    return "file://" + std::filesystem::absolute(path).lexically_normal().string();
  };
  const std::pair<const char*, std::string> properties[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(security.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(security.identity_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(security.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(security.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(security.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(security.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : properties) {
    qos.properties().properties().emplace_back(name, value);
  }
  // $MPCG_FASTDDS_SECURITY_LOG: the security plugins' log (DDS_LogTopic) to
  // that file, every level.
  const char* log = std::getenv("MPCG_FASTDDS_SECURITY_LOG");
  if (log != nullptr && *log != '\0') {
    qos.properties().properties().emplace_back("dds.sec.log.plugin", "builtin.DDS_LogTopic");
    qos.properties().properties().emplace_back("dds.sec.log.builtin.DDS_LogTopic.logging_level",
                                               "DEBUG_LEVEL");
    qos.properties().properties().emplace_back("dds.sec.log.builtin.DDS_LogTopic.log_file", log);
  }
}

// ------------------------------------------------------------- participant

template <class Msg>
class FastDdsWriter;
template <class Msg>
class FastDdsReader;

class FastDdsParticipant final
    : public TypedParticipant<FastDdsParticipant, FastDdsWriter, FastDdsReader> {
 public:
  FastDdsParticipant(int domain_id, const ParticipantOptions& options)
      : TypedParticipant(domain_id, options) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    // The XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE) are read lazily, by
    // the first create_participant(): load them first, or the default QoS
    // copied here would silently lack the user's transports.
    factory->load_profiles();
    fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(options.name);
    if (options.explicit_network()) {
      use_udp(options.interface_address, false, qos);
    } else if (options.network == Network::kLoopback) {
      use_udp("127.0.0.1", options.fastdds_shared_memory, qos);
      announce_to({"127.0.0.1"}, domain_id, qos);
    }
    if (options.security.enabled()) apply_security(options.security, qos);
    // make_participant() makes one participant at a time, so no other
    // thread picks the same free index meanwhile. Under kVendorDefault too,
    // unless the XML profile fixes an id: Fast DDS's own choice does not see
    // the ports Cyclone participants hold, so a Fast DDS participant could
    // share a discovery port with a Cyclone one on the same host and neither
    // would hear the other.
    if (options.network == Network::kLoopback || options.explicit_network() ||
        qos.wire_protocol().participant_id < 0) {
      qos.wire_protocol().participant_id =
          free_participant_index(domain_id, options.interface_address);
    }
    if (options.explicit_network()) apply_explicit_network(options, domain_id, qos);
    // The listener only hears discovery (no status of any entity): the
    // other writers' ownership strengths (discovered_writers()), with and
    // without DDS Security.
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos,
                                               &discovery_, fdds::StatusMask::none());
    if (participant_ == nullptr) {
      fail("cannot create a participant on domain " + std::to_string(domain_id));
    }
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
      destroy();
      fail("cannot create the publisher and subscriber");
    }
  }

  ~FastDdsParticipant() override { destroy(); }

  Vendor vendor() const override { return Vendor::kFastDds; }
  /// The publisher (subscriber) of `partitions`: the default one for the
  /// default partition, else one per partition set, made on first use.
  fdds::Publisher* publisher(const std::vector<std::string>& partitions) {
    if (partitions.empty()) return publisher_;
    return publishers_.find_or_create(partitions, [&](const std::vector<std::string>& sorted) {
      fdds::PublisherQos qos = fdds::PUBLISHER_QOS_DEFAULT;
      for (const std::string& name : sorted) qos.partition().push_back(name.c_str());
      fdds::Publisher* made = participant_->create_publisher(qos);
      if (made == nullptr) fail("cannot create a publisher" + where(partitions));
      return made;
    });
  }
  fdds::Subscriber* subscriber(const std::vector<std::string>& partitions) {
    if (partitions.empty()) return subscriber_;
    return subscribers_.find_or_create(partitions, [&](const std::vector<std::string>& sorted) {
      fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
      for (const std::string& name : sorted) qos.partition().push_back(name.c_str());
      fdds::Subscriber* made = participant_->create_subscriber(qos);
      if (made == nullptr) fail("cannot create a subscriber" + where(partitions));
      return made;
    });
  }

  std::vector<DiscoveredWriter> discovered_writers(const std::string& topic) override {
    return discovery_.writers(topic, participant_->guid().guidPrefix);
  }

  template <class Msg>
  fdds::Topic* topic(const std::string& name) {
    constexpr MessageType type = MessageTraits<Msg>::kType;
    return topics_.find_or_create(name, type, [&] {
      if (registered_.count(type) == 0) {
        fdds::TypeSupport support(new typename FastDdsType<Msg>::PubSub());
        if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
          fail(std::string("cannot register type ") + type_name(type));
        }
        registered_.insert(type);
      }
      fdds::Topic* topic =
          participant_->create_topic(name, type_name(type), fdds::TOPIC_QOS_DEFAULT);
      if (topic == nullptr) fail("cannot create topic '" + name + "'");
      return topic;
    });
  }

 private:
  void destroy() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }

  /// The writers discovery reports, by GUID (on_publisher_discovery).
  class Discovery final : public fdds::DomainParticipantListener {
   public:
    void on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                                frtps::rtps::WriterDiscoveryInfo&& info) override {
      const auto& data = info.info;
      const std::string guid =
          hex_bytes(data.guid().guidPrefix.value, 12) + hex_bytes(data.guid().entityId.value, 4);
      std::lock_guard<std::mutex> lock(mutex_);
      if (info.status == frtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
        writers_.erase(guid);
        return;
      }
      Entry& entry = writers_[guid];
      entry.prefix = data.guid().guidPrefix;
      entry.writer.topic = data.topicName().to_string();
      entry.writer.exclusive = data.m_qos.m_ownership.kind == fdds::EXCLUSIVE_OWNERSHIP_QOS;
      entry.writer.strength = static_cast<long>(data.m_qos.m_ownershipStrength.value);
      entry.writer.participant = hex_bytes(data.guid().guidPrefix.value, 12);
    }

    std::vector<DiscoveredWriter> writers(const std::string& topic,
                                          const frtps::rtps::GuidPrefix_t& own) const {
      std::lock_guard<std::mutex> lock(mutex_);
      std::vector<DiscoveredWriter> out;
      for (const auto& [guid, entry] : writers_) {
        if (entry.writer.topic == topic && !(entry.prefix == own)) out.push_back(entry.writer);
      }
      return out;
    }

   private:
    struct Entry {
      frtps::rtps::GuidPrefix_t prefix;
      DiscoveredWriter writer;
    };
    mutable std::mutex mutex_;
    std::map<std::string, Entry> writers_;
  };

  Discovery discovery_;  // outlives participant_ (destroyed in destroy())
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  TopicTable<fdds::Topic*> topics_;
  PartitionTable<fdds::Publisher*> publishers_;
  PartitionTable<fdds::Subscriber*> subscribers_;
  std::set<MessageType> registered_;  // guarded by the topic table's lock
};

// ------------------------------------------------------------------ writer

template <class Msg>
class FastDdsWriter final : public WriterBackend {
 public:
  using Generated = typename FastDdsType<Msg>::Generated;

  FastDdsWriter(std::shared_ptr<FastDdsParticipant> participant, const std::string& topic,
                const QosProfile& profile)
      : WriterBackend(topic, participant->event_sink()),
        participant_(std::move(participant)),
        listener_(*this) {
    fdds::Topic* t = participant_->template topic<Msg>(topic);
    publisher_ = participant_->publisher(profile.partitions);
    writer_ = publisher_->create_datawriter(
        t, writer_qos(publisher_, profile, participant_->options().timing.heartbeat_period),
        &listener_);
    // Under DDS Security: also when the permissions do not grant the topic
    // in these partitions.
    if (writer_ == nullptr) fail("cannot create a writer on '" + topic + "'" + where(profile));
  }

  ~FastDdsWriter() override { publisher_->delete_datawriter(writer_); }

  void write(const void* sample) override {
    Generated generated;
    to_fast(*static_cast<const Msg*>(sample), generated);
    const ReturnCode_t rc = writer_->write(&generated, fdds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_OK) {
      fail("write on '" + topic() + "' failed (code " + std::to_string(rc()) + ")");
    }
    count_written();
  }

  void dispose(const void* sample) override {
    Generated generated;
    to_fast(*static_cast<const Msg*>(sample), generated);
    const ReturnCode_t rc = writer_->dispose(&generated, fdds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_OK) {
      fail("dispose on '" + topic() + "' failed (code " + std::to_string(rc()) + ")");
    }
  }

  void unregister(const void* sample) override {
    Generated generated;
    to_fast(*static_cast<const Msg*>(sample), generated);
    const ReturnCode_t rc = writer_->unregister_instance(&generated, fdds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_OK) {
      fail("unregister on '" + topic() + "' failed (code " + std::to_string(rc()) + ")");
    }
  }

  bool acknowledged() const override {
    return writer_->wait_for_acknowledgments(frtps::Duration_t(0, 0)) == ReturnCode_t::RETCODE_OK;
  }

 protected:
  WriterStatus middleware_status() const override {
    WriterStatus status;
    fdds::PublicationMatchedStatus matched;
    if (writer_->get_publication_matched_status(matched) == ReturnCode_t::RETCODE_OK) {
      status.matched_readers = static_cast<std::uint32_t>(count(matched.current_count));
    }
    fdds::OfferedDeadlineMissedStatus deadline;
    if (writer_->get_offered_deadline_missed_status(deadline) == ReturnCode_t::RETCODE_OK) {
      status.deadline_missed = count(deadline.total_count);
    }
    fdds::LivelinessLostStatus lost;
    if (writer_->get_liveliness_lost_status(lost) == ReturnCode_t::RETCODE_OK) {
      status.liveliness_lost = count(lost.total_count);
    }
    fdds::OfferedIncompatibleQosStatus incompatible;
    if (writer_->get_offered_incompatible_qos_status(incompatible) == ReturnCode_t::RETCODE_OK) {
      status.incompatible_qos = count(incompatible.total_count);
    }
    return status;
  }

 private:
  class Listener final : public fdds::DataWriterListener {
   public:
    explicit Listener(FastDdsWriter& owner) : owner_(owner) {}
    void on_offered_incompatible_qos(fdds::DataWriter* /*writer*/,
                                     const fdds::OfferedIncompatibleQosStatus& status) override {
      owner_.offered_incompatible_qos(policy_name(status.last_policy_id),
                                      count(status.total_count));
    }
    void on_liveliness_lost(fdds::DataWriter* /*writer*/,
                            const fdds::LivelinessLostStatus& status) override {
      owner_.liveliness_lost(count(status.total_count));
    }

   private:
    FastDdsWriter& owner_;
  };

  std::shared_ptr<FastDdsParticipant> participant_;
  Listener listener_;
  fdds::Publisher* publisher_ = nullptr;  // the participant's, of this writer's partitions
  fdds::DataWriter* writer_ = nullptr;
};

// ------------------------------------------------------------------ reader

template <class Msg>
class FastDdsReader final : public ReaderBackend {
 public:
  using Generated = typename FastDdsType<Msg>::Generated;

  FastDdsReader(std::shared_ptr<FastDdsParticipant> participant, const std::string& topic,
                const QosProfile& profile)
      : ReaderBackend(topic, participant->event_sink()),
        participant_(std::move(participant)),
        listener_(*this) {
    fdds::Topic* t = participant_->template topic<Msg>(topic);
    subscriber_ = participant_->subscriber(profile.partitions);
    reader_ = subscriber_->create_datareader(t, reader_qos(subscriber_, profile), &listener_);
    if (reader_ == nullptr) fail("cannot create a reader on '" + topic + "'" + where(profile));
  }

  ~FastDdsReader() override { subscriber_->delete_datareader(reader_); }

  void fetch(void* out, bool take) override {
    auto& samples = *static_cast<std::vector<Sample<Msg>>*>(out);
    for (;;) {
      fdds::LoanableSequence<Generated> data;
      fdds::SampleInfoSeq infos;
      const ReturnCode_t rc = take ? reader_->take(data, infos) : reader_->read(data, infos);
      if (rc == ReturnCode_t::RETCODE_NO_DATA) return;
      if (rc != ReturnCode_t::RETCODE_OK) {
        fail((take ? "take on '" : "read on '") + topic() + "' failed (code " +
             std::to_string(rc()) + ")");
      }
      const auto n = static_cast<std::size_t>(data.length());
      for (std::size_t i = 0; i < n; ++i) {
        const auto index = static_cast<fdds::LoanableCollection::size_type>(i);
        const fdds::SampleInfo& info = infos[index];
        if (!info.valid_data) continue;
        if (const char* reason = oversized(data[index])) {
          refuse(reason);
          continue;
        }
        Sample<Msg> sample;
        from_fast(data[index], sample.data);
        if (!admit(sample.data)) continue;
        sample.info.source_timestamp_ns = info.source_timestamp.to_ns();
        sample.info.instance_alive = info.instance_state == fdds::ALIVE_INSTANCE_STATE;
        samples.push_back(std::move(sample));
      }
      reader_->return_loan(data, infos);
      if (!take) return;
    }
  }

  bool has_unread() override { return reader_->get_unread_count() > 0; }

 protected:
  ReaderStatus middleware_status() const override {
    ReaderStatus status;
    fdds::SubscriptionMatchedStatus matched;
    if (reader_->get_subscription_matched_status(matched) == ReturnCode_t::RETCODE_OK) {
      status.matched_writers = static_cast<std::uint32_t>(count(matched.current_count));
    }
    fdds::RequestedDeadlineMissedStatus deadline;
    if (reader_->get_requested_deadline_missed_status(deadline) == ReturnCode_t::RETCODE_OK) {
      status.deadline_missed = count(deadline.total_count);
    }
    fdds::SampleLostStatus lost;
    if (reader_->get_sample_lost_status(lost) == ReturnCode_t::RETCODE_OK) {
      status.samples_lost = count(lost.total_count);
    }
    fdds::SampleRejectedStatus rejected;
    if (reader_->get_sample_rejected_status(rejected) == ReturnCode_t::RETCODE_OK) {
      status.samples_rejected = count(rejected.total_count);
    }
    fdds::RequestedIncompatibleQosStatus incompatible;
    if (reader_->get_requested_incompatible_qos_status(incompatible) == ReturnCode_t::RETCODE_OK) {
      status.incompatible_qos = count(incompatible.total_count);
    }
    return status;
  }

 private:
  class Listener final : public fdds::DataReaderListener {
   public:
    explicit Listener(FastDdsReader& owner) : owner_(owner) {}
    void on_data_available(fdds::DataReader* /*reader*/) override { owner_.notify_data(); }
    void on_liveliness_changed(fdds::DataReader* /*reader*/,
                               const fdds::LivelinessChangedStatus& status) override {
      owner_.liveliness_changed(static_cast<std::uint32_t>(std::max(0, status.alive_count)),
                                status.not_alive_count_change);
    }
    void on_requested_incompatible_qos(
        fdds::DataReader* /*reader*/, const fdds::RequestedIncompatibleQosStatus& status) override {
      owner_.requested_incompatible_qos(policy_name(status.last_policy_id),
                                        count(status.total_count));
    }

   private:
    FastDdsReader& owner_;
  };

  std::shared_ptr<FastDdsParticipant> participant_;
  Listener listener_;
  fdds::Subscriber* subscriber_ = nullptr;  // the participant's, of this reader's partitions
  fdds::DataReader* reader_ = nullptr;
};

}  // namespace

std::shared_ptr<Participant> make_fastdds_participant(int domain_id,
                                                      const ParticipantOptions& options) {
  return std::make_shared<FastDdsParticipant>(domain_id, options);
}

}  // namespace mpcg::dds::detail
