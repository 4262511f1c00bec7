// The Cyclone DDS (C API) implementation of the publish/subscribe interface.
#include <dds/dds.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <shared_mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cyclone_convert.hpp"
#include "dispatch.hpp"
#include "local_udp_sockets.hpp"
#include "mpcg/dds/participant.hpp"
#include "vendor_factories.hpp"

namespace mpcg::dds::detail {
namespace {

std::string describe(dds_return_t rc) {
  return dds_strretcode(rc < 0 ? -rc : rc);
}

[[noreturn]] void fail(const std::string& what, dds_return_t rc) {
  throw DdsError("Cyclone DDS: " + what + ": " + describe(rc));
}

/// Cyclone's policy ids beyond the DDS specification's 22.
std::string policy_name(std::uint32_t id) {
  static_assert(DDS_RELIABILITY_QOS_POLICY_ID == 11 && DDS_DEADLINE_QOS_POLICY_ID == 4 &&
                    DDS_DURABILITYSERVICE_QOS_POLICY_ID == 22,
                "Cyclone numbers the policies as the DDS specification does");
  switch (static_cast<dds_qos_policy_id_t>(id)) {
    case DDS_PROPERTY_QOS_POLICY_ID:
      return "property";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "type_consistency_enforcement";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "data_representation";
    default:
      return qos_policy_name(id);
  }
}

/// Cyclone reports a reader and a writer in different partitions as an
/// incompatible QoS (policy partition); Fast DDS does not, and it is no
/// mismatch of QoS but the partitions doing their job (--vehicle-partitions:
/// every vehicle's entities meet every other's). Those are counted apart
/// and left out of the events and the incompatible_qos counts.
bool is_partition(std::uint32_t policy_id) {
  return policy_id == DDS_PARTITION_QOS_POLICY_ID;
}

dds_duration_t to_duration(double seconds) {
  if (seconds <= 0.0) return DDS_INFINITY;
  // Rounded to whole ns, as the Fast DDS side does: 2.4 * 0.125 s must be
  // the same duration on both, or the deadlines do not match.
  return static_cast<dds_duration_t>(std::llround(seconds * 1e9));
}

// ------------------------------------------------------------------ domains

/// The sockets opened since `before` that sit on a discovery port of a
/// domain other than `domain_id`: where that domain's participants send
/// their announcements. (Its data ports see traffic only after discovery.)
std::vector<PortCollision> sockets_on_other_domains(int domain_id,
                                                    const std::set<std::uint64_t>& before) {
  std::set<std::uint64_t> opened;
  for (std::uint64_t inode : own_socket_inodes()) {
    if (before.count(inode) == 0) opened.insert(inode);
  }
  std::vector<PortCollision> found;
  for (const auto& [inode, port] : udp_ports(opened)) {
    const std::optional<WellKnownPort> owner = well_known_port_owner(port);
    if (owner && owner->discovery && owner->domain != domain_id) found.push_back({port, *owner});
  }
  return found;
}

std::string describe(const std::vector<PortCollision>& collisions) {
  std::string text;
  for (const PortCollision& collision : collisions) {
    text += (text.empty() ? "" : "; ") + std::string("UDP port ") + std::to_string(collision.port) +
            ", " + describe(collision.owner);
  }
  return text;
}

/// dds_create_domain, made again for as long as one of its sockets sits on
/// another domain's discovery port. Cyclone 0.10 binds its transmit socket
/// to an ephemeral port, reads it, and takes a participant announcement
/// without a domain id (Fast DDS 2.9 sends none) as one of its own domain:
/// a participant of the other domain probing that port would join this
/// one. Each such port is held until the domain is clear, so that the
/// kernel cannot hand it out again. 0: the domain existed already.
dds_entity_t create_domain_clear_of_others(int domain_id, const std::string& config,
                                           std::vector<PortCollision>& collisions) {
  // About one port in eight is some domain's discovery port, and without
  // ParticipantIndex=auto Cyclone binds three sockets to ephemeral ports:
  // two attempts in three are clean, and 32 fail together about once in
  // 10^15.
  constexpr int kAttempts = 32;
  std::vector<PortHold> holds;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::set<std::uint64_t> before = own_socket_inodes();
    const dds_entity_t domain =
        dds_create_domain(static_cast<dds_domainid_t>(domain_id), config.c_str());
    // PRECONDITION_NOT_MET: the domain exists already (created implicitly by
    // a participant outside this registry); share it, do not delete it.
    if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) return 0;
    if (domain < 0) {
      fail("cannot create domain " + std::to_string(domain_id) +
               (collisions.empty() ? ""
                                   : " after moving its sockets off other domains' ports (" +
                                         describe(collisions) + "); no other port was free?"),
           domain);
    }
    const std::vector<PortCollision> found = sockets_on_other_domains(domain_id, before);
    if (found.empty()) return domain;
    dds_delete(domain);
    for (const PortCollision& collision : found) {
      holds.emplace_back(collision.port);
      collisions.push_back(collision);
    }
  }
  throw DdsError("Cyclone DDS: cannot create domain " + std::to_string(domain_id) +
                 " without a socket on another domain's discovery port in " +
                 std::to_string(kAttempts) + " attempts (" + describe(collisions) + ")");
}

/// Cyclone keeps one domain (configuration, sockets, threads) per domain id
/// and process. The configuration is installed with dds_create_domain()
/// before the first participant; the domain is deleted when the last
/// participant created through it goes.
class DomainRegistry {
 public:
  static DomainRegistry& instance() {
    static DomainRegistry registry;
    return registry;
  }

  /// The sockets moved off other domains' ports if this made the domain.
  std::vector<PortCollision> acquire(int domain_id, const std::string& config) {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& entry = domains_[domain_id];
    if (entry.refs++ > 0) return {};
    std::vector<PortCollision> collisions;
    try {
      entry.handle = create_domain_clear_of_others(domain_id, config, collisions);
    } catch (...) {
      domains_.erase(domain_id);
      throw;
    }
    return collisions;
  }

  void release(int domain_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = domains_.find(domain_id);
    if (it == domains_.end() || --it->second.refs > 0) return;
    if (it->second.handle > 0) dds_delete(it->second.handle);
    domains_.erase(it);
  }

 private:
  struct Entry {
    int refs = 0;
    dds_entity_t handle = 0;
  };
  std::mutex mutex_;
  std::map<int, Entry> domains_;
};

/// A heartbeat period other than Cyclone's own (100 ms) merged after
/// `config`: Internal/HeartbeatInterval, and its minsched (the shortest
/// period of heartbeats not sent with a sample) no longer than it.
std::string with_heartbeat(const std::string& config, double period) {
  constexpr double kCycloneDefault = 0.1;
  if (std::abs(period - kCycloneDefault) < 1e-9) return config;
  const std::string ms = std::to_string(std::max(1L, std::lround(period * 1e3))) + "ms";
  const std::string heartbeat =
      "<CycloneDDS><Domain id=\"any\"><Internal><HeartbeatInterval min=\"" + ms + "\" minsched=\"" +
      ms + "\">" + ms + "</HeartbeatInterval></Internal></Domain></CycloneDDS>";
  return config.empty() ? heartbeat : config + "," + heartbeat;
}

/// $MPCG_CYCLONE_TRACE (Cyclone tracing categories, e.g.
/// "security,discovery") merged after `config`, written to
/// $MPCG_CYCLONE_TRACE_FILE (default /tmp/cyclone-trace-<pid>.log).
std::string with_trace(const std::string& config) {
  const char* categories = std::getenv("MPCG_CYCLONE_TRACE");
  if (categories == nullptr || *categories == '\0') return config;
  const char* file = std::getenv("MPCG_CYCLONE_TRACE_FILE");
  const std::string trace =
      std::string("<CycloneDDS><Domain id=\"any\"><Tracing><Category>") + categories +
      "</Category><OutputFile>" +
      (file != nullptr && *file != '\0' ? file : "/tmp/cyclone-trace-${CYCLONEDDS_PID}.log") +
      "</OutputFile></Tracing></Domain></CycloneDDS>";
  return config.empty() ? trace : config + "," + trace;
}

/// The configuration for dds_create_domain: the given one, else that of the
/// interface and peers (explicit_network), else the loopback one
/// (kLoopback) or CYCLONEDDS_URI (kVendorDefault), and the
/// <Security> block after it (Cyclone merges comma-separated sources).
/// Empty: Cyclone's own defaults (kVendorDefault without CYCLONEDDS_URI).
std::string domain_config(const ParticipantOptions& options) {
  std::string config = options.cyclone_config;
  if (config.empty() && options.explicit_network()) {
    config = cyclone_network_config(options.interface_address, options.peers);
  } else if (config.empty() && options.network == Network::kLoopback) {
    config = cyclone_loopback_config();
  } else if (config.empty()) {
    const char* uri = std::getenv("CYCLONEDDS_URI");
    if (uri != nullptr) config = uri;
  }
  config = with_heartbeat(config, options.timing.heartbeat_period);
  config = with_trace(config);
  if (!options.security.enabled()) return config;
  const std::string security = cyclone_security_config(options.security);
  return config.empty() ? security : config + "," + security;
}

// --------------------------------------------------------------------- QoS

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(const QosProfile& profile, bool writer) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(),
                       profile.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                     : DDS_RELIABILITY_BEST_EFFORT,
                       to_duration(profile.max_blocking_time));
  dds_qset_durability(qos.get(), profile.durability == Durability::kTransientLocal
                                     ? DDS_DURABILITY_TRANSIENT_LOCAL
                                     : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, profile.history_depth);
  dds_qset_deadline(qos.get(), to_duration(profile.deadline));
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, to_duration(profile.liveliness_lease));
  dds_qset_ownership(qos.get(), profile.ownership == Ownership::kExclusive ? DDS_OWNERSHIP_EXCLUSIVE
                                                                           : DDS_OWNERSHIP_SHARED);
  // Plain CDR (XCDR1): the only encoding Fast DDS 2.9 speaks.
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  // Explicit, on both sides: keep-last depth per key, max_instances keys
  // (0: unlimited) and the samples they make (qos.hpp: why readers take
  // every key).
  const std::int32_t instances =
      profile.max_instances > 0 ? profile.max_instances : DDS_LENGTH_UNLIMITED;
  const std::int32_t samples = profile.max_instances > 0
                                   ? profile.max_instances * profile.history_depth
                                   : DDS_LENGTH_UNLIMITED;
  dds_qset_resource_limits(qos.get(), samples, instances, profile.history_depth);
  if (writer) {
    // Deleting a writer unregisters its instances, it does not dispose them
    // (Cyclone's default would), the same as the Fast DDS writers here.
    dds_qset_writer_data_lifecycle(qos.get(), false);
    dds_qset_ownership_strength(qos.get(), static_cast<int32_t>(profile.ownership_strength));
  }
  return qos;
}

// ------------------------------------------------------------- participant

template <class Msg>
class CycloneWriter;
template <class Msg>
class CycloneReader;

/// A reader or writer whose Cyclone handle is deleted and made again when
/// its participant is recreated (CycloneParticipant::recreate).
class CycloneEntity {
 public:
  virtual ~CycloneEntity() = default;
  virtual void detach() = 0;  ///< deletes the handle
  virtual void attach() = 0;  ///< makes it again, on the participant's new handle
};

class CycloneParticipant final
    : public TypedParticipant<CycloneParticipant, CycloneWriter, CycloneReader> {
 public:
  CycloneParticipant(int domain_id, const ParticipantOptions& options)
      : TypedParticipant(domain_id, options) {
    collisions_ = DomainRegistry::instance().acquire(domain_id, domain_config(options));
    participant_ = create_first();
    if (participant_ < 0) {
      DomainRegistry::instance().release(domain_id);
      // With DDS Security, Cyclone logs the plugin's reason (a bad
      // signature, no grant for the subject, ...) and returns only "Error".
      fail("cannot create a participant on domain " + std::to_string(domain_id) +
               (options.security.enabled() ? " (DDS Security refused it, see the log above)" : ""),
           participant_);
    }
    if (options.peer_watch) watch_ = std::thread([this] { watch_peers(); });
  }

  ~CycloneParticipant() override {
    if (watch_.joinable()) {
      {
        std::lock_guard<std::mutex> lock(watch_mutex_);
        stop_ = true;
      }
      watch_cv_.notify_all();
      watch_.join();
    }
    dds_delete(participant_);
    DomainRegistry::instance().release(domain_id());
  }

  Vendor vendor() const override { return Vendor::kCyclone; }
  dds_entity_t handle() const { return participant_; }
  /// Shared by every use of a handle of this participant's entities,
  /// exclusive while recreate() replaces them.
  std::shared_mutex& handles_mutex() { return handles_mutex_; }
  void add(CycloneEntity* entity) {
    std::lock_guard<std::mutex> lock(entities_mutex_);
    entities_.insert(entity);
  }
  void remove(CycloneEntity* entity) {
    std::lock_guard<std::mutex> lock(entities_mutex_);
    entities_.erase(entity);
  }

  std::uint64_t recreations() const override { return recreations_.load(); }
  std::vector<PortCollision> port_collisions() const override { return collisions_; }

  std::vector<DiscoveredWriter> discovered_writers(const std::string& topic) override {
    std::shared_lock<std::shared_mutex> handles(handles_mutex_);
    std::lock_guard<std::mutex> lock(discovery_mutex_);
    const dds_guid_t own = own_guid();
    std::vector<DiscoveredWriter> out;
    for_each_endpoint(
        builtin(publications_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION),
        [&](const dds_builtintopic_endpoint_t& endpoint) {
          if (topic != endpoint.topic_name) return;
          if (std::equal(own.v, own.v + 12, endpoint.participant_key.v)) return;
          dds_ownership_kind_t kind = DDS_OWNERSHIP_SHARED;
          int32_t strength = 0;
          dds_qget_ownership(endpoint.qos, &kind);
          dds_qget_ownership_strength(endpoint.qos, &strength);
          out.push_back(DiscoveredWriter{topic, kind == DDS_OWNERSHIP_EXCLUSIVE, strength,
                                         hex_bytes(endpoint.participant_key.v, 12)});
        });
    return out;
  }

  /// The parent of a writer (publisher) or reader (subscriber) in
  /// `partitions`: the participant itself for the default partition (its
  /// implicit publisher and subscriber, as before partitions), else one
  /// publisher or subscriber per partition set.
  dds_entity_t parent(const std::vector<std::string>& partitions, bool writer) {
    if (partitions.empty()) return participant_;
    auto create = [&](const std::vector<std::string>& sorted) {
      QosPtr qos(dds_create_qos());
      std::vector<const char*> names;
      for (const std::string& name : sorted) names.push_back(name.c_str());
      dds_qset_partition(qos.get(), static_cast<uint32_t>(names.size()), names.data());
      const dds_entity_t entity = writer ? dds_create_publisher(participant_, qos.get(), nullptr)
                                         : dds_create_subscriber(participant_, qos.get(), nullptr);
      if (entity < 0)
        fail(writer ? "cannot create a publisher" : "cannot create a subscriber", entity);
      return entity;
    };
    return writer ? publishers_.find_or_create(partitions, create)
                  : subscribers_.find_or_create(partitions, create);
  }

  std::vector<DiscoveredPeer> discovered_peers() override {
    std::shared_lock<std::shared_mutex> handles(handles_mutex_);
    std::lock_guard<std::mutex> lock(discovery_mutex_);
    const dds_guid_t own = own_guid();
    std::map<std::string, DiscoveredPeer> peers;
    read_alive(builtin(participants_, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT), [&](const void* sample) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(sample);
      if (std::equal(own.v, own.v + 12, p->key.v)) return;
      DiscoveredPeer peer;
      peer.key = hex_bytes(p->key.v, 12);
      char* name = nullptr;
      if (dds_qget_entity_name(p->qos, &name) && name != nullptr) {
        peer.name = name;
        dds_free(name);
      }
      peers[peer.key] = peer;
    });
    auto count = [&](const dds_builtintopic_endpoint_t& endpoint) {
      auto it = peers.find(hex_bytes(endpoint.participant_key.v, 12));
      if (it != peers.end()) ++it->second.endpoints;
    };
    for_each_endpoint(builtin(publications_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION), count);
    for_each_endpoint(builtin(subscriptions_, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION), count);
    std::vector<DiscoveredPeer> out;
    for (auto& [key, peer] : peers) out.push_back(std::move(peer));
    return out;
  }

  /// A new participant in place of this one's (new GUID, so every peer
  /// authenticates it afresh), with every reader and writer made again on
  /// it. Throws DdsError if Cyclone refuses the new one.
  void recreate() {
    std::unique_lock<std::shared_mutex> handles(handles_mutex_);
    std::lock_guard<std::mutex> entities(entities_mutex_);
    const dds_guid_t old_guid = own_guid();
    for (CycloneEntity* entity : entities_) entity->detach();
    {
      std::lock_guard<std::mutex> lock(discovery_mutex_);
      participants_ = publications_ = subscriptions_ = 0;  // deleted with the participant
    }
    dds_delete(participant_);
    topics_.clear();
    publishers_.clear();  // deleted with the participant, as the topics
    subscribers_.clear();
    participant_ = create_successor(old_guid);
    for (CycloneEntity* entity : entities_) entity->attach();
    recreations_.fetch_add(1);
  }

  dds_entity_t topic(MessageType type, const std::string& name,
                     const dds_topic_descriptor_t* descriptor) {
    return topics_.find_or_create(name, type, [&] {
      const dds_entity_t topic =
          dds_create_topic(participant_, descriptor, name.c_str(), nullptr, nullptr);
      if (topic < 0) fail("cannot create topic '" + name + "'", topic);
      return topic;
    });
  }

 private:
  dds_entity_t create_participant() const {
    QosPtr qos(dds_create_qos());
    dds_qset_entity_name(qos.get(), options().name.c_str());
    return dds_create_participant(static_cast<dds_domainid_t>(domain_id()), qos.get(), nullptr);
  }

  static dds_guid_t guid_of(dds_entity_t participant) {
    dds_guid_t guid{};
    if (dds_get_guid(participant, &guid) != DDS_RETCODE_OK) fail("no participant GUID", -1);
    return guid;
  }
  dds_guid_t own_guid() const { return guid_of(participant_); }

  /// Why the GUIDs are drawn: a Fast DDS 2.9 reader keeps a deleted Cyclone
  /// writer until the participant's lease ends (docs/dds.md), and of two
  /// exclusive writers of one strength it takes the one with the smaller
  /// GUID only. So a recreated writer whose GUID is above its ghost's goes
  /// unheard there until the lease ends (lock-step runs have no deadline
  /// to pass the instance on). Cyclone draws a participant's GUID at random
  /// (bytes 0-1 are the vendor id, 2-3 the same for every participant of a
  /// domain, 4-11 random; under DDS Security bytes 0-5 are a hash of the
  /// identity's subject and 6-11 random); a participant that may be
  /// recreated (a peer watch) starts with one in the upper half (its first
  /// random byte, in the order GUIDs compare, at 0x80 or more), and its
  /// successor is the first draw below it. One participant at a time: with two secure ones of
  /// one identity side by side, Cyclone 0.10 crashed (docs/security.md).
  static bool below(const dds_guid_t& a, const dds_guid_t& b) {
    return std::memcmp(a.v, b.v, sizeof a.v) < 0;  // as RTPS orders GUIDs
  }

  dds_entity_t create_first() const {
    if (!options().peer_watch) return create_participant();
    for (int draw = 1;; ++draw) {
      const dds_entity_t made = create_participant();
      if (made < 0 || draw == kFirstDraws || guid_of(made).v[first_random_byte()] >= 0x80) {
        return made;
      }
      dds_delete(made);
    }
  }

  /// The first of kSuccessorDraws participants with a GUID below `old`, else
  /// the last (the lease then bounds the wait of a Fast DDS reader).
  dds_entity_t create_successor(const dds_guid_t& old) const {
    for (int draw = 1;; ++draw) {
      const dds_entity_t made = create_participant();
      if (made < 0) fail("cannot recreate the participant", made);
      if (draw == kSuccessorDraws || below(guid_of(made), old)) return made;
      dds_delete(made);
    }
  }

  static constexpr int kFirstDraws = 16;
  std::size_t first_random_byte() const { return options().security.enabled() ? 6 : 4; }
  static constexpr int kSuccessorDraws = 16;

  /// A built-in topic reader, made on first use: Cyclone fills it with what
  /// discovery knows already, and the processes that never ask pay nothing.
  dds_entity_t builtin(dds_entity_t& reader, dds_entity_t topic) {
    if (reader == 0) {
      const dds_entity_t made = dds_create_reader(participant_, topic, nullptr, nullptr);
      if (made < 0) fail("cannot read the discovered entities", made);
      reader = made;
    }
    return reader;
  }

  /// Calls `visit` on every alive sample `reader` holds (left in it).
  template <class Visit>
  static void read_alive(dds_entity_t reader, Visit&& visit) {
    constexpr std::size_t kBatch = 1024;
    std::vector<void*> buffer(kBatch, nullptr);
    std::vector<dds_sample_info_t> infos(kBatch);
    const dds_return_t n = dds_read(reader, buffer.data(), infos.data(), kBatch, kBatch);
    if (n < 0) fail("read of the discovered entities failed", n);
    for (dds_return_t i = 0; i < n; ++i) {
      const auto& info = infos[static_cast<std::size_t>(i)];
      if (!info.valid_data || info.instance_state != DDS_IST_ALIVE) continue;
      visit(buffer[static_cast<std::size_t>(i)]);
    }
    if (n > 0) dds_return_loan(reader, buffer.data(), n);
  }

  template <class Visit>
  static void for_each_endpoint(dds_entity_t reader, Visit&& visit) {
    read_alive(reader, [&](const void* sample) {
      visit(*static_cast<const dds_builtintopic_endpoint_t*>(sample));
    });
  }

  /// About once a second: the peers to options().peer_watch, and recreate()
  /// when it asks. A failure is logged by Cyclone and tried again later.
  void watch_peers() {
    std::unique_lock<std::mutex> lock(watch_mutex_);
    while (!watch_cv_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; })) {
      lock.unlock();
      try {
        if (options().peer_watch(discovered_peers())) recreate();
      } catch (const std::exception&) {
        // Left to the next round; the watch counts only what succeeded.
      }
      lock.lock();
    }
  }

  dds_entity_t participant_ = 0;
  std::vector<PortCollision> collisions_;  // made while acquiring the domain
  TopicTable<dds_entity_t> topics_;
  PartitionTable<dds_entity_t> publishers_;
  PartitionTable<dds_entity_t> subscribers_;
  std::shared_mutex handles_mutex_;
  std::mutex entities_mutex_;
  std::set<CycloneEntity*> entities_;  // guarded by entities_mutex_
  std::mutex discovery_mutex_;
  // Built-in topic readers, guarded by discovery_mutex_.
  dds_entity_t participants_ = 0, publications_ = 0, subscriptions_ = 0;
  std::atomic<std::uint64_t> recreations_{0};
  std::thread watch_;
  std::mutex watch_mutex_;
  std::condition_variable watch_cv_;
  bool stop_ = false;  // guarded by watch_mutex_
};

// ------------------------------------------------------------------ writer

template <class Msg>
class CycloneWriter final : public WriterBackend, public CycloneEntity {
 public:
  using C = typename CycloneType<Msg>::C;

  CycloneWriter(std::shared_ptr<CycloneParticipant> participant, const std::string& topic,
                const QosProfile& profile)
      : WriterBackend(topic, participant->event_sink()),
        participant_(std::move(participant)),
        profile_(profile) {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    attach();
    participant_->add(this);
  }

  ~CycloneWriter() override {
    participant_->remove(this);
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    dds_delete(writer_);
  }

  void attach() override {
    const dds_entity_t t =
        participant_->topic(MessageTraits<Msg>::kType, topic(), CycloneType<Msg>::descriptor());
    const QosPtr qos = make_qos(profile_, true);
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_offered_incompatible_qos(listener, &CycloneWriter::on_incompatible_qos);
    dds_lset_liveliness_lost(listener, &CycloneWriter::on_liveliness_lost);
    writer_ =
        dds_create_writer(participant_->parent(profile_.partitions, true), t, qos.get(), listener);
    dds_delete_listener(listener);
    if (writer_ < 0) fail("cannot create a writer on '" + topic() + "'" + where(profile_), writer_);
    // A recreated transient-local writer holds what the old one held (a
    // mission written once must reach a late joiner still).
    std::lock_guard<std::mutex> lock(replay_mutex_);
    for (const auto& [op, sample] : replay_) apply(op, sample);
  }

  void detach() override { dds_delete(writer_); }

  void write(const void* sample) override {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    record_and_apply(Op::kWrite, *static_cast<const Msg*>(sample));
    count_written();
  }

  void dispose(const void* sample) override {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    record_and_apply(Op::kDispose, *static_cast<const Msg*>(sample));
  }

  void unregister(const void* sample) override {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    record_and_apply(Op::kUnregister, *static_cast<const Msg*>(sample));
  }

  bool acknowledged() const override {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    return dds_wait_for_acks(writer_, 0) == DDS_RETCODE_OK;
  }

 protected:
  WriterStatus middleware_status() const override {
    WriterStatus status;
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    dds_publication_matched_status_t matched{};
    if (dds_get_publication_matched_status(writer_, &matched) == DDS_RETCODE_OK) {
      status.matched_readers = matched.current_count;
    }
    dds_offered_deadline_missed_status_t deadline{};
    if (dds_get_offered_deadline_missed_status(writer_, &deadline) == DDS_RETCODE_OK) {
      status.deadline_missed = deadline.total_count;
    }
    dds_liveliness_lost_status_t lost{};
    if (dds_get_liveliness_lost_status(writer_, &lost) == DDS_RETCODE_OK) {
      status.liveliness_lost = lost.total_count;
    }
    dds_offered_incompatible_qos_status_t incompatible{};
    if (dds_get_offered_incompatible_qos_status(writer_, &incompatible) == DDS_RETCODE_OK) {
      status.incompatible_qos = incompatible.total_count - partition_mismatches_.load();
    }
    return status;
  }

 private:
  static void on_incompatible_qos(dds_entity_t /*writer*/,
                                  const dds_offered_incompatible_qos_status_t status, void* arg) {
    auto* self = static_cast<CycloneWriter*>(arg);
    if (is_partition(status.last_policy_id)) {
      self->partition_mismatches_ += status.total_count_change;
      return;
    }
    self->offered_incompatible_qos(policy_name(status.last_policy_id),
                                   status.total_count - self->partition_mismatches_.load());
  }

  static void on_liveliness_lost(dds_entity_t /*writer*/, const dds_liveliness_lost_status_t status,
                                 void* arg) {
    static_cast<CycloneWriter*>(arg)->liveliness_lost(status.total_count);
  }

  enum class Op { kWrite, kDispose, kUnregister };

  /// `op` on the current handle; throws DdsError if Cyclone refuses it.
  void apply(Op op, const Msg& sample) {
    C c{};
    CycloneScratch scratch;
    to_c(sample, c, scratch);
    dds_return_t rc = 0;
    switch (op) {
      case Op::kWrite:
        rc = dds_write(writer_, &c);
        break;
      case Op::kDispose:
        rc = dds_dispose(writer_, &c);
        break;
      case Op::kUnregister:
        rc = dds_unregister_instance(writer_, &c);
        break;
    }
    if (rc < 0) {
      const char* what = op == Op::kWrite ? "write" : op == Op::kDispose ? "dispose" : "unregister";
      fail(std::string(what) + " on '" + topic() + "' failed", rc);
    }
  }

  /// Transient-local writers keep their last kReplayMax operations, for
  /// attach() after a recreation.
  void record_and_apply(Op op, const Msg& sample) {
    if (profile_.durability == Durability::kTransientLocal) {
      std::lock_guard<std::mutex> lock(replay_mutex_);
      apply(op, sample);
      replay_.emplace_back(op, sample);
      if (replay_.size() > kReplayMax) replay_.erase(replay_.begin());
      return;
    }
    apply(op, sample);
  }

  static constexpr std::size_t kReplayMax = 256;

  std::shared_ptr<CycloneParticipant> participant_;
  QosProfile profile_;
  dds_entity_t writer_ = 0;
  std::atomic<std::uint32_t> partition_mismatches_{0};  // see is_partition()
  std::mutex replay_mutex_;
  std::vector<std::pair<Op, Msg>> replay_;  // guarded by replay_mutex_
};

// ------------------------------------------------------------------ reader

/// Samples per dds_take: every key's depth when the keys are few, else
/// chunks (a take loops until the reader is empty).
std::size_t take_batch(const QosProfile& profile) {
  constexpr std::size_t kChunk = 4096;
  const std::size_t depth = static_cast<std::size_t>(profile.history_depth);
  if (profile.max_instances <= 0) return std::max(kChunk, depth);
  return std::min(std::max(kChunk, depth), static_cast<std::size_t>(profile.max_instances) * depth);
}

template <class Msg>
class CycloneReader final : public ReaderBackend, public CycloneEntity {
 public:
  using C = typename CycloneType<Msg>::C;

  CycloneReader(std::shared_ptr<CycloneParticipant> participant, const std::string& topic,
                const QosProfile& profile)
      : ReaderBackend(topic, participant->event_sink()),
        participant_(std::move(participant)),
        profile_(profile),
        batch_(take_batch(profile)) {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    attach();
    participant_->add(this);
  }

  // Deleting the reader waits for listener calls in progress.
  ~CycloneReader() override {
    participant_->remove(this);
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    dds_delete(reader_);
  }

  void attach() override {
    const dds_entity_t t =
        participant_->topic(MessageTraits<Msg>::kType, topic(), CycloneType<Msg>::descriptor());
    const QosPtr qos = make_qos(profile_, false);
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneReader::on_data_available);
    dds_lset_liveliness_changed(listener, &CycloneReader::on_liveliness_changed);
    dds_lset_requested_incompatible_qos(listener, &CycloneReader::on_incompatible_qos);
    reader_ =
        dds_create_reader(participant_->parent(profile_.partitions, false), t, qos.get(), listener);
    dds_delete_listener(listener);
    if (reader_ < 0) fail("cannot create a reader on '" + topic() + "'" + where(profile_), reader_);
    unread_ = dds_create_readcondition(
        reader_, DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE);
    if (unread_ < 0) {
      dds_delete(reader_);
      fail("cannot create a read condition on '" + topic() + "'", unread_);
    }
  }

  void detach() override { dds_delete(reader_); }

  void fetch(void* out, bool take) override {
    auto& samples = *static_cast<std::vector<Sample<Msg>>*>(out);
    // Not while recreate() replaces the reader: nothing then (a data
    // callback calls this, and recreate() waits for it to return).
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex(), std::try_to_lock);
    if (!handles.owns_lock()) return;
    std::lock_guard<std::mutex> fetch_lock(fetch_mutex_);
    std::vector<void*>& buffer = buffer_;
    std::vector<dds_sample_info_t>& infos = infos_;
    std::size_t size = batch_;
    for (;;) {
      buffer.assign(size, nullptr);
      infos.resize(size);
      const auto max = static_cast<std::uint32_t>(size);
      const dds_return_t n = take ? dds_take(reader_, buffer.data(), infos.data(), size, max)
                                  : dds_read(reader_, buffer.data(), infos.data(), size, max);
      if (n < 0) fail((take ? "take on '" : "read on '") + topic() + "' failed", n);
      if (!take && static_cast<std::size_t>(n) == size) {
        // read() returns every sample held: again with room for more.
        dds_return_loan(reader_, buffer.data(), n);
        size *= 2;
        continue;
      }
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[static_cast<std::size_t>(i)].valid_data) continue;
        const C& received = *static_cast<const C*>(buffer[static_cast<std::size_t>(i)]);
        if (const char* reason = oversized(received)) {
          refuse(reason);
          continue;
        }
        Sample<Msg> sample;
        from_c(received, sample.data);
        if (!admit(sample.data)) continue;
        const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
        sample.info.source_timestamp_ns = info.source_timestamp;
        sample.info.instance_alive = info.instance_state == DDS_IST_ALIVE;
        samples.push_back(std::move(sample));
      }
      if (n > 0) dds_return_loan(reader_, buffer.data(), n);
      if (!take || static_cast<std::size_t>(n) < size) break;
    }
  }

  bool has_unread() override {
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex(), std::try_to_lock);
    return handles.owns_lock() && dds_triggered(unread_) > 0;
  }

 protected:
  ReaderStatus middleware_status() const override {
    ReaderStatus status;
    std::shared_lock<std::shared_mutex> handles(participant_->handles_mutex());
    dds_subscription_matched_status_t matched{};
    if (dds_get_subscription_matched_status(reader_, &matched) == DDS_RETCODE_OK) {
      status.matched_writers = matched.current_count;
    }
    dds_requested_deadline_missed_status_t deadline{};
    if (dds_get_requested_deadline_missed_status(reader_, &deadline) == DDS_RETCODE_OK) {
      status.deadline_missed = deadline.total_count;
    }
    dds_sample_lost_status_t lost{};
    if (dds_get_sample_lost_status(reader_, &lost) == DDS_RETCODE_OK) {
      status.samples_lost = lost.total_count;
    }
    dds_sample_rejected_status_t rejected{};
    if (dds_get_sample_rejected_status(reader_, &rejected) == DDS_RETCODE_OK) {
      status.samples_rejected = rejected.total_count;
    }
    dds_requested_incompatible_qos_status_t incompatible{};
    if (dds_get_requested_incompatible_qos_status(reader_, &incompatible) == DDS_RETCODE_OK) {
      status.incompatible_qos = incompatible.total_count - partition_mismatches_.load();
    }
    return status;
  }

 private:
  static void on_data_available(dds_entity_t /*reader*/, void* arg) {
    static_cast<CycloneReader*>(arg)->notify_data();
  }

  static void on_liveliness_changed(dds_entity_t /*reader*/,
                                    const dds_liveliness_changed_status_t status, void* arg) {
    static_cast<CycloneReader*>(arg)->liveliness_changed(status.alive_count,
                                                         status.not_alive_count_change);
  }

  static void on_incompatible_qos(dds_entity_t /*reader*/,
                                  const dds_requested_incompatible_qos_status_t status, void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    if (is_partition(status.last_policy_id)) {
      self->partition_mismatches_ += status.total_count_change;
      return;
    }
    self->requested_incompatible_qos(policy_name(status.last_policy_id),
                                     status.total_count - self->partition_mismatches_.load());
  }

  std::shared_ptr<CycloneParticipant> participant_;
  QosProfile profile_;
  std::size_t batch_;
  dds_entity_t reader_ = 0;
  dds_entity_t unread_ = 0;
  std::atomic<std::uint32_t> partition_mismatches_{0};  // see is_partition()
  std::mutex fetch_mutex_;                              // guards the buffers below
  std::vector<void*> buffer_;
  std::vector<dds_sample_info_t> infos_;
};

}  // namespace

std::shared_ptr<Participant> make_cyclone_participant(int domain_id,
                                                      const ParticipantOptions& options) {
  return std::make_shared<CycloneParticipant>(domain_id, options);
}

}  // namespace mpcg::dds::detail
