// The one vendor-neutral publish/subscribe interface of mpcg.
//
//   auto participant = mpcg::dds::make_participant(mpcg::dds::default_vendor(), domain);
//   auto writer = participant->create_writer<mpcg::msg::NavState>();
//   auto reader = participant->create_reader<mpcg::msg::YawRateReference>();
//   writer.write(state);                       // throws InputError on a bound
//   if (reader.wait_for_data(100ms)) for (auto& ref : reader.take()) ...
//
// Topic names and QoS come from topics.hpp and qos.hpp unless given. The
// vendor (Cyclone DDS or Fast DDS) is picked at run time; both speak the same
// IDL types on the same topics and interoperate. No vendor type appears here.
//
// Lifetimes: writers and readers keep their participant alive, so they can be
// destroyed in any order. All members are thread-safe except moving or
// destroying an entity while another thread uses it.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mpcg/dds/detail/backend.hpp"
#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/qos.hpp"
#include "mpcg/dds/rtps_ports.hpp"
#include "mpcg/dds/status.hpp"
#include "mpcg/dds/topics.hpp"
#include "mpcg/dds/validate.hpp"

namespace mpcg::dds {

/// A failure inside the middleware (entity creation, a write refused).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ------------------------------------------------------------ vendor, domain

enum class Vendor { kCyclone, kFastDds };

/// "cyclone" (or "cyclonedds") and "fastdds" (or "fast-dds", "fastrtps"),
/// case-insensitive; anything else throws InputError(field).
Vendor parse_vendor(const std::string& text, const std::string& field = "dds");
const char* to_string(Vendor vendor);  ///< "cyclone" or "fastdds"
/// $MPCG_DDS_VENDOR if set and non-empty, else kCyclone.
Vendor default_vendor();

inline constexpr int kMaxDomainId = 232;  ///< the RTPS port mapping's limit
/// A domain id 0..kMaxDomainId; throws InputError(field).
int parse_domain(const std::string& text, const std::string& field = "domain");
/// $MPCG_DDS_DOMAIN if set and non-empty, else 0.
int default_domain();

/// Where the participants talk.
enum class Network {
  /// 127.0.0.1 only, unicast discovery, UDP only (no shared memory): the
  /// default, for local runs and tests; it ignores CYCLONEDDS_URI and the
  /// Fast DDS XML profiles' transports.
  kLoopback,
  /// The vendor's own configuration: CYCLONEDDS_URI for Cyclone; the default
  /// XML profile (FASTRTPS_DEFAULT_PROFILES_FILE) or built-in transports for
  /// Fast DDS. Beware the shared-memory trap in containers (docs/dds.md).
  kVendorDefault,
};
/// "loopback" or "default"; throws InputError(field).
Network parse_network(const std::string& text, const std::string& field = "dds-network");
const char* to_string(Network network);

/// DDS Security with the OMG builtin plugins (PKI-DH authentication,
/// permissions access control, AES-GCM-GMAC encryption) on either vendor.
/// Paths to PEM certificates and keys and to S/MIME-signed XML
/// (`openssl smime -sign -text`); relative paths are taken from the working
/// directory. All empty: security off. docs/security.md has the set-up.
struct SecurityFiles {
  std::string identity_ca;           ///< the CA that issued every identity
  std::string identity_certificate;  ///< this participant's, issued by identity_ca
  std::string private_key;           ///< its key, unencrypted PEM
  std::string permissions_ca;        ///< the CA that signed governance and permissions
  std::string governance;            ///< signed governance document (.p7s)
  std::string permissions;           ///< signed permissions with a grant for the subject

  bool enabled() const { return !identity_ca.empty(); }
  /// Every file exists and is readable; else InputError(field) naming the
  /// missing one.
  void check(const std::string& field = "secure") const;

  /// The layout `--secure DIR` reads: DIR/identity_ca.pem,
  /// DIR/permissions_ca.pem, DIR/governance.p7s,
  /// DIR/permissions-<identity>.p7s and DIR/<identity>.<vendor>.{cert,key}
  /// ("cyclone"/"fastdds") if that certificate exists, else
  /// DIR/<identity>.{cert,key}. Checked as check(field) does.
  static SecurityFiles from_directory(const std::string& dir, const std::string& identity,
                                      Vendor vendor, const std::string& field = "secure");
};

/// Another participant as discovery shows it (Participant::discovered_peers).
struct DiscoveredPeer {
  std::string key;              ///< its GUID prefix, hex
  std::string name;             ///< its participant name, "" if it gave none
  std::uint32_t endpoints = 0;  ///< its readers and writers that discovery knows
};
/// Called about once a second with the peers discovery knows; true asks for
/// the participant to be recreated (Participant::recreations).
using PeerWatch = std::function<bool(const std::vector<DiscoveredPeer>& peers)>;

struct ParticipantOptions {
  std::string name = "mpcg";  ///< participant name, shown by discovery tools
  Network network = Network::kLoopback;
  /// Fast DDS only, kLoopback only: add the shared-memory transport next to
  /// UDP. Off by default (no data flows between containers that share the
  /// network but not IPC).
  bool fastdds_shared_memory = false;
  /// Cyclone only: a configuration (XML or file://...) that replaces the
  /// generated loopback one, or CYCLONEDDS_URI under kVendorDefault.
  std::string cyclone_config;
  QosTiming timing;  ///< for the default per-topic QoS
  /// Between hosts (--interface, --peers; docs/integration.md): when either
  /// is set they replace `network`'s choice of interface and discovery.
  /// An IPv4 address of one of this host's interfaces (resolve_interface);
  /// empty: the vendor's choice.
  std::string interface_address;
  /// IPv4 addresses of the hosts discovered by unicast (resolve_peers).
  /// Non-empty: multicast off; discovery announces to the discovery ports
  /// of the first kMaxLocalParticipants participants on each peer and on
  /// interface_address (so that this host's own processes find each other).
  std::vector<std::string> peers;
  /// DDS Security; off unless security.enabled(). Cyclone: a <Security>
  /// block in the domain configuration (one per domain and process, like the
  /// rest of it); Fast DDS: dds.sec.* participant properties.
  SecurityFiles security;
  /// The partitions of default_qos(): every reader and writer made with the
  /// participant's default profiles (a process serving one vehicle under
  /// --vehicle-partitions: that vehicle's id). Empty: the default partition.
  /// Checked as QosProfile::partitions are.
  std::vector<std::string> partitions;
  /// Recovery from the secure cross-vendor stall (docs/security.md): where
  /// the vendor lists its peers (Cyclone), a thread of the participant calls
  /// it about once a second; when it returns true the participant is
  /// recreated in place (new GUID, new handshakes; every reader and writer
  /// made from it keeps working). Empty: no watch.
  PeerWatch peer_watch;

  /// Defaults, with the network from $MPCG_DDS_NETWORK if set.
  static ParticipantOptions from_environment();
  /// An interface or peers were given (they override `network`).
  bool explicit_network() const { return !interface_address.empty() || !peers.empty(); }
};

/// An interface of this host with its IPv4 address.
struct NetworkInterface {
  std::string name;     ///< e.g. "eth0"
  std::string address;  ///< e.g. "192.168.1.20"
};
/// `text` is the name or an IPv4 address of an interface of this host that
/// is up; else InputError(field) listing the host's interfaces.
NetworkInterface resolve_interface(const std::string& text, const std::string& field = "interface");
/// "HOST[,HOST...]": each a unicast IPv4 address or a host name resolved to
/// one; duplicates dropped. InputError(field) naming the bad entry.
std::vector<std::string> resolve_peers(const std::string& text, const std::string& field = "peers");
/// The Cyclone configuration of an interface and a peer list (either may be
/// empty): unicast discovery with multicast off when there are peers.
std::string cyclone_network_config(const std::string& interface_address,
                                   const std::vector<std::string>& peers);

/// The Cyclone configuration kLoopback uses (a CYCLONEDDS_URI-style XML).
std::string cyclone_loopback_config();
/// The Cyclone configuration fragment of `security` (a <CycloneDDS> document
/// with only the <Security> block), to merge after another configuration.
/// Throws InputError("secure") if the plugins cannot be found.
std::string cyclone_security_config(const SecurityFiles& security);
/// How many participants per domain and host loopback discovery reaches.
inline constexpr int kMaxLocalParticipants = 32;

/// A socket the middleware had bound to another domain's discovery port,
/// moved by creating this participant's domain again: a participant of
/// that domain announcing itself there would otherwise have joined this one
/// (docs/dds.md, "Vendor, domain, network").
struct PortCollision {
  std::uint32_t port = 0;
  WellKnownPort owner;
};

// --------------------------------------------------------- writer, reader

struct SampleInfo {
  std::int64_t source_timestamp_ns = 0;  ///< the writer's clock at write()
  bool instance_alive = true;            ///< false once disposed or without writers
};

template <class T>
struct Sample {
  T data;
  SampleInfo info;
};

template <class T>
class Writer {
 public:
  Writer() = default;
  explicit Writer(std::unique_ptr<detail::WriterBackend> backend) : backend_(std::move(backend)) {}

  /// Checks the IDL bounds (InputError naming the field), then publishes.
  /// Throws DdsError if the middleware refuses the sample.
  void write(const T& sample) {
    validate_bounds(sample);
    backend().write(&sample);
  }
  /// Disposes the instance with the key fields of `sample`.
  void dispose(const T& sample) {
    validate_bounds(sample);
    backend().dispose(&sample);
  }
  /// Unregisters the instance with the key fields of `sample`: this writer
  /// frees it, and readers free theirs once no writer has it (a closed
  /// vehicle session); writing the key again registers it afresh.
  void unregister(const T& sample) {
    validate_bounds(sample);
    backend().unregister(&sample);
  }

  WriterStatus status() const { return backend().status(); }
  std::uint32_t matched_readers() const { return status().matched_readers; }
  /// Waits until at least `count` readers are matched; false on timeout.
  /// On a volatile topic that does not yet mean the reader sees this writer:
  /// a sample written now may still miss it (docs/dds.md); keep publishing.
  bool wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return matched_readers() >= count; }, timeout);
  }
  /// Waits until every matched reliable reader has acknowledged every
  /// sample written so far; false on timeout. Acknowledged means in the
  /// reader's history, not yet taken by its application. A lock-step loop
  /// paces itself on it, so that no reader falls behind the writer's history.
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return backend().acknowledged(); }, timeout);
  }
  const std::string& topic() const { return backend().topic(); }
  explicit operator bool() const { return backend_ != nullptr; }

 private:
  detail::WriterBackend& backend() const {
    if (!backend_) throw DdsError("mpcg::dds::Writer: use of an empty writer");
    return *backend_;
  }
  std::unique_ptr<detail::WriterBackend> backend_;
};

template <class T>
class Reader {
 public:
  Reader() = default;
  explicit Reader(std::unique_ptr<detail::ReaderBackend> backend) : backend_(std::move(backend)) {}

  /// Removes and returns every valid sample held (with keep-last 1: the
  /// latest per key). Samples that break the IDL bounds are dropped and
  /// counted in status().invalid_samples.
  std::vector<T> take() { return strip(fetch(true)); }
  /// Returns every valid sample held, leaving them in the reader (with
  /// keep-last 1: the latest per key, read again until replaced).
  std::vector<T> read() { return strip(fetch(false)); }
  std::vector<Sample<T>> take_samples() { return fetch(true); }
  std::vector<Sample<T>> read_samples() { return fetch(false); }

  /// Blocks until the reader holds a sample not yet read or taken, or the
  /// timeout passes; returns whether there is one. (A dispose notification
  /// also counts, so take() may then return nothing.)
  bool wait_for_data(std::chrono::nanoseconds timeout) { return backend().wait_for_data(timeout); }
  /// Calls `callback` on a middleware thread whenever data arrives (it may
  /// call take()); an empty function removes it. Keep it short; exceptions
  /// it throws are swallowed.
  void set_on_data(std::function<void()> callback) { backend().set_on_data(std::move(callback)); }

  ReaderStatus status() const { return backend().status(); }
  std::uint32_t matched_writers() const { return status().matched_writers; }
  /// Waits until at least `count` writers are matched; false on timeout.
  bool wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return detail::poll_until([&] { return matched_writers() >= count; }, timeout);
  }
  const std::string& topic() const { return backend().topic(); }
  explicit operator bool() const { return backend_ != nullptr; }

 private:
  std::vector<Sample<T>> fetch(bool take) {
    std::vector<Sample<T>> out;
    backend().fetch(&out, take);
    return out;
  }
  static std::vector<T> strip(std::vector<Sample<T>> samples) {
    std::vector<T> out;
    out.reserve(samples.size());
    for (auto& sample : samples) out.push_back(std::move(sample.data));
    return out;
  }
  detail::ReaderBackend& backend() const {
    if (!backend_) throw DdsError("mpcg::dds::Reader: use of an empty reader");
    return *backend_;
  }
  std::unique_ptr<detail::ReaderBackend> backend_;
};

// ------------------------------------------------------------- participant

class Participant : public std::enable_shared_from_this<Participant> {
 public:
  virtual ~Participant() = default;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  virtual Vendor vendor() const = 0;
  int domain_id() const { return domain_id_; }
  const ParticipantOptions& options() const { return options_; }

  /// The per-topic profile from options().timing, in options().partitions.
  QosProfile default_qos(MessageType type) const {
    QosProfile qos = dds::default_qos(type, options_.timing);
    qos.partitions = options_.partitions;
    return qos;
  }

  /// Calls `handler` for every incompatible-QoS and liveliness-lost event
  /// of this participant's readers and writers, made before or after (on a
  /// middleware thread: keep it short). Empty: none. Counted either way.
  void set_event_handler(DdsEventHandler handler) { events_->set_handler(std::move(handler)); }
  /// The events so far, over all readers and writers.
  DdsEventTotals event_totals() const { return events_->totals(); }
  /// The writers on `topic` of the other participants (not this one's) that
  /// discovery knows now, with their ownership: how guidance_server and
  /// mpcg monitor see a second server of the same strength. Fast DDS keeps a
  /// deleted Cyclone writer until its participant's lease ends (docs/dds.md).
  virtual std::vector<DiscoveredWriter> discovered_writers(const std::string& topic) = 0;

  /// The other participants discovery knows now, with how many endpoints of
  /// each it knows. Cyclone only; Fast DDS 2.9 lists none (its API has no
  /// built-in topic readers).
  virtual std::vector<DiscoveredPeer> discovered_peers() { return {}; }
  /// How many times options().peer_watch had this participant recreated.
  virtual std::uint64_t recreations() const { return 0; }
  /// The sockets moved off other domains' ports while this participant's
  /// domain was made. Cyclone only: Fast DDS does not read its transmit
  /// sockets.
  virtual std::vector<PortCollision> port_collisions() const { return {}; }

  /// Internal: where the vendors' entities report their events.
  const std::shared_ptr<detail::EventSink>& event_sink() const { return events_; }

  /// On the type's default topic with its default QoS.
  template <class T>
  Writer<T> create_writer() {
    return create_writer<T>(default_topic(MessageTraits<T>::kType),
                            default_qos(MessageTraits<T>::kType));
  }
  template <class T>
  Writer<T> create_writer(const QosProfile& qos) {
    return create_writer<T>(default_topic(MessageTraits<T>::kType), qos);
  }
  /// Throws InputError for a bad QoS, DdsError if the middleware fails
  /// (e.g. the topic already exists in this participant with another type).
  template <class T>
  Writer<T> create_writer(const std::string& topic, const QosProfile& qos) {
    validate(qos);
    return Writer<T>(make_writer(MessageTraits<T>::kType, topic, qos));
  }

  template <class T>
  Reader<T> create_reader() {
    return create_reader<T>(default_topic(MessageTraits<T>::kType),
                            default_qos(MessageTraits<T>::kType));
  }
  template <class T>
  Reader<T> create_reader(const QosProfile& qos) {
    return create_reader<T>(default_topic(MessageTraits<T>::kType), qos);
  }
  template <class T>
  Reader<T> create_reader(const std::string& topic, const QosProfile& qos) {
    validate(qos);
    return Reader<T>(make_reader(MessageTraits<T>::kType, topic, qos));
  }

 protected:
  Participant(int domain_id, ParticipantOptions options)
      : domain_id_(domain_id), options_(std::move(options)) {}

  virtual std::unique_ptr<detail::WriterBackend> make_writer(MessageType type,
                                                             const std::string& topic,
                                                             const QosProfile& qos) = 0;
  virtual std::unique_ptr<detail::ReaderBackend> make_reader(MessageType type,
                                                             const std::string& topic,
                                                             const QosProfile& qos) = 0;

 private:
  int domain_id_;
  ParticipantOptions options_;
  std::shared_ptr<detail::EventSink> events_ = std::make_shared<detail::EventSink>();
};

/// Creates a participant of `vendor` on `domain_id` (0..kMaxDomainId).
/// Cyclone keeps one configuration per domain and process: the first
/// participant on a domain fixes it for the later ones.
/// Throws InputError for a bad domain or options, DdsError if the
/// middleware fails.
std::shared_ptr<Participant> make_participant(Vendor vendor, int domain_id = 0,
                                              const ParticipantOptions& options = {});

}  // namespace mpcg::dds
