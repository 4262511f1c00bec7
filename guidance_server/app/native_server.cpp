// guidance_server's native adapter: subscribes Mission, GuidanceConfig
// (transient-local) and NavState; answers each NavState with the
// YawRateReference of the same seq; sends safe references for vehicles whose
// NavState went stale (wall clock, also in lock-step, where the vehicle
// republishes an unanswered NavState every few ms); Status about once a
// second (process-wide under vehicle_id "", and per vehicle); the
// CurrentEstimate of each vehicle that estimates the current, after each of
// its references. References and estimates carry --strength (exclusive
// ownership): beside a stronger server this one is a hot standby that
// computes the same and is heard only when that one stops; it logs its role
// and warns of a server of the same strength (docs/reliability.md). Its
// references and estimates are transient-local, and it reads the other
// servers' too: a server that starts late (a standby, a restart beside one)
// starts each vehicle on the leg another server's last reference names,
// not the nearest line (--peer-wait; docs/reliability.md section 9).
//
// --vehicle-partitions without --vehicle (docs/security.md): every vehicle's
// traffic is in the DDS partition of its id, and DDS Security may grant an
// identity one partition. The vehicle_id field alone is never trusted: the
// readers of partition "*" only tell that a vehicle exists; its own readers
// (partition = id) are what the service hears, and a sample in them for
// another id is refused and counted. Its references and estimates go out in
// its partition. These per-vehicle channels open with the first sample of
// an id (at most --max-vehicles) and close with its session.

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/nav_backlog.hpp"
#include "mpcg/navigation/nav_frame.hpp"
#include "mpcg/process/reader_pacing.hpp"
#include "mpcg/process/standby.hpp"
#include "mpcg/process/wakeup.hpp"
#include "server_options.hpp"

namespace mpcg::guidance_server {

namespace {

using namespace std::chrono_literals;

class GuidanceServer {
 public:
  explicit GuidanceServer(const ServerOptions& options)
      : options_(options),
        participant_(
            process::make_participant(options.process, "guidance_server", options.vehicle)),
        service_(service_options(options)),
        fleet_partitions_(options.process.vehicle_partitions && options.vehicle.empty()),
        missions_(participant_->create_reader<msg::Mission>(input_qos(dds::MessageType::kMission))),
        configs_(participant_->create_reader<msg::GuidanceConfig>(
            input_qos(dds::MessageType::kGuidanceConfig))),
        navs_(participant_->create_reader<msg::NavState>(input_qos(dds::MessageType::kNavState))),
        references_(participant_->create_writer<msg::YawRateReference>(
            owned_qos(dds::MessageType::kYawRateReference))),
        estimates_(
            process::optional_entity(dds::kTopicCurrentEstimate,
                                     [&] {
                                       return participant_->create_writer<msg::CurrentEstimate>(
                                           owned_qos(dds::MessageType::kCurrentEstimate));
                                     })),
        peer_references_(
            process::optional_entity(dds::kTopicYawRateReference,
                                     [&] {
                                       return participant_->create_reader<msg::YawRateReference>(
                                           peer_qos(dds::MessageType::kYawRateReference));
                                     })),
        peer_estimates_(
            process::optional_entity(dds::kTopicCurrentEstimate,
                                     [&] {
                                       return participant_->create_reader<msg::CurrentEstimate>(
                                           peer_qos(dds::MessageType::kCurrentEstimate));
                                     })),
        status_(*participant_, "guidance_server"),
        state_file_(options.state_file, options.resume) {
    service_.resume(options.resume);
    missions_.set_on_data([this] { wakeup_.notify(); });
    configs_.set_on_data([this] { wakeup_.notify(); });
    navs_.set_on_data([this] { wakeup_.notify(); });
  }

  void run() {
    spdlog::info(
        "guidance_server: {} on domain {}, {}, strength {}, up to {} vehicles, sessions close "
        "after {} s without NavState",
        options_.process.dds, options_.process.domain,
        options_.process.lockstep ? "lock-step" : "real time", options_.strength,
        options_.max_vehicles, options_.session_timeout);
    double next_tick = process::monotonic_seconds() + options_.ts;
    while (!process::stop_requested()) {
      wakeup_.wait(10ms);
      // Staleness is judged at the time before this round's solves: a long
      // solve must not make its own vehicle look silent.
      const double round_start = process::monotonic_seconds();
      take_peer_progress();
      answer_round(round_start);
      const double now = process::monotonic_seconds();
      if (now >= next_tick) {
        next_tick += options_.ts * std::ceil((now - next_tick) / options_.ts + 1e-9);
        close_idle_sessions(round_start);
        if (fleet_partitions_) close_unused_channels(round_start);
        for (const msg::YawRateReference& ref : service_.stale_references(round_start)) {
          write(ref);
        }
        if (state_file_.enabled())
          state_file_.save(service_.progress(), now);  // once a Ts: a leg switch within one
      }
      if (status_.due()) watch_peers();
      publish_status(false);
      log_capacity(false);
    }
    publish_status(true);
    log_capacity(true);
  }

 private:
  /// One vehicle's readers and writers under --vehicle-partitions, in the
  /// partition of its id.
  struct VehicleChannel {
    dds::Reader<msg::Mission> missions;
    dds::Reader<msg::GuidanceConfig> configs;
    dds::Reader<msg::NavState> navs;
    dds::Writer<msg::YawRateReference> references;
    dds::Writer<msg::CurrentEstimate> estimates;
    double opened = 0.0;  // monotonic s
    bool heard = false;   // a sample came in its partition
  };

  /// s a channel waits for a first sample in its partition: an id named
  /// only by samples of other partitions (an impostor's) holds a channel no
  /// longer than this.
  static constexpr double kChannelGrace = 5.0;

  /// s between two takes of the inputs while a round answers its backlog:
  /// a solve (about a millisecond) or a few hundred refusals.
  static constexpr double kRetakeAfter = 0.002;

  /// This round's inputs: Missions and GuidanceConfigs go to the service at
  /// once, NavStates through the backlog (vehicles under way first), taken
  /// again between answers so that a flood cannot hold a vehicle's next
  /// sample back for the whole round. Not beyond one Ts, so that a steady
  /// stream cannot hold back the safe references and Status of the tick.
  void answer_round(double round_start) {
    take_inputs(round_start);
    double last_take = process::monotonic_seconds();
    while (const std::optional<msg::NavState> nav = backlog_.next()) {
      on_nav_state(*nav);
      const double now = process::monotonic_seconds();
      if (now - last_take >= kRetakeAfter && now - round_start < options_.ts) {
        take_inputs(round_start);
        last_take = now;
      }
    }
  }

  void take_inputs(double now) {
    if (fleet_partitions_) {
      take_from_partitions(now);
      return;
    }
    for (const msg::Mission& m : missions_.take()) on_mission(m);
    for (const msg::GuidanceConfig& c : configs_.take()) on_config(c);
    for (msg::NavState& nav : navs_.take()) queue(std::move(nav));
  }

  void queue(msg::NavState nav) {
    const bool under_way = service_.under_way(nav.vehicle_id);
    backlog_.add(std::move(nav), under_way);
  }

  void on_mission(const msg::Mission& m) {
    if (serves(m.vehicle_id)) service_.on_mission(m);
  }
  void on_config(const msg::GuidanceConfig& c) {
    if (serves(c.vehicle_id)) service_.on_config(c);
  }
  void on_nav_state(msg::NavState nav) {
    if (!serves(nav.vehicle_id) || !to_local_frame(nav)) return;
    if (!readers_ready(nav.vehicle_id)) return;       // vehicle_sim sends it again
    if (listening_for_peers(nav.vehicle_id)) return;  // and the next one
    pace_to_readers(nav.vehicle_id);
    if (auto ref = service_.on_nav_state(nav, process::monotonic_seconds())) {
      write_estimate(nav.vehicle_id);
      write(*ref);
    }
  }

  /// Within --peer-wait of the start, while discovery shows another
  /// server's reference writer, a vehicle that neither the state file names
  /// nor that server's reference has placed yet is not answered: the
  /// reference (the primary's, to a late standby) comes a round trip after
  /// discovery, often after the vehicle's first NavState. A server alone
  /// answers the first sample.
  bool listening_for_peers(const std::string& vehicle_id) {
    if (!peer_references_ || options_.peer_wait <= 0.0) return false;
    if (process::monotonic_seconds() - started_ >= options_.peer_wait) return false;
    if (peers_heard_.count(vehicle_id) > 0) return false;
    const bool in_state_file =
        std::any_of(options_.resume.begin(), options_.resume.end(),
                    [&](const auto& p) { return p.vehicle_id == vehicle_id; });
    return !in_state_file && !participant_->discovered_writers(dds::kTopicYawRateReference).empty();
  }

  /// Lock-step: the answer waits until every reader has the vehicle's last
  /// reference and estimate (process::ReaderPacing).
  void pace_to_readers(const std::string& vehicle_id) {
    try {
      pacing_.before_write(references_for(vehicle_id), estimates_for(vehicle_id));
    } catch (const std::exception&) {
      // No channel for the vehicle: write() logs it.
    }
  }

  /// Lock-step with --wait-readers: whether the vehicle's reference writer
  /// has its readers. A reader that matches late (a secure pair recovered
  /// by recreating a participant, docs/security.md) then pauses the loop
  /// rather than missing the references meanwhile. Logged as it changes.
  bool readers_ready(const std::string& vehicle_id) {
    if (!options_.process.lockstep || options_.wait_readers == 0) return true;
    if (!options_.wait_vehicle.empty() && vehicle_id != options_.wait_vehicle) return true;
    // Our own reader of other servers' references matches our writer too.
    const std::uint32_t own = peer_references_ ? 1 : 0;
    const std::uint32_t all = references_for(vehicle_id).matched_readers();
    const std::uint32_t matched = all > own ? all - own : 0;
    const bool ready = matched >= options_.wait_readers;
    if (ready != readers_ready_) {
      if (ready) {
        spdlog::info("guidance_server: {} reference readers: answering NavState", matched);
      } else {
        spdlog::warn("guidance_server: {} of {} reference readers: NavState waits (--wait-readers)",
                     matched, options_.wait_readers);
      }
      readers_ready_ = ready;
    }
    return ready;
  }

  /// The readers of the inputs: in "*" under --vehicle-partitions for a
  /// fleet (what they take only opens channels), else the participant's.
  dds::QosProfile input_qos(dds::MessageType type) const {
    dds::QosProfile qos = participant_->default_qos(type);
    if (fleet_partitions_) qos.partitions = {"*"};
    return qos;
  }

  /// The ids the "*" readers saw get a channel; then each channel's own
  /// samples go to the service, those of another id refused.
  void take_from_partitions(double now) {
    for (const msg::Mission& m : missions_.take()) open_channel(m.vehicle_id, now);
    for (const msg::GuidanceConfig& c : configs_.take()) open_channel(c.vehicle_id, now);
    for (const msg::NavState& nav : navs_.take()) open_channel(nav.vehicle_id, now);
    for (auto& [id, channel] : channels_) {
      for (const msg::Mission& m : channel.missions.take()) {
        channel.heard = true;
        if (in_partition(id, "Mission", m.vehicle_id)) on_mission(m);
      }
      for (const msg::GuidanceConfig& c : channel.configs.take()) {
        channel.heard = true;
        if (in_partition(id, "GuidanceConfig", c.vehicle_id)) on_config(c);
      }
      for (msg::NavState& nav : channel.navs.take()) {
        channel.heard = true;
        if (in_partition(id, "NavState", nav.vehicle_id)) queue(std::move(nav));
      }
    }
  }

  /// Whether a sample of `vehicle` that came in `partition` may be acted
  /// on; if not it is refused (counted, logged) for the partition's vehicle.
  bool in_partition(const std::string& partition, const char* what, const std::string& vehicle) {
    if (vehicle == partition) return true;
    service_.refuse(partition, std::string(what) + ".vehicle_id",
                    "'" + vehicle + "' came in the partition of vehicle '" + partition +
                        "' (--vehicle-partitions: a vehicle speaks for itself only)");
    return false;
  }

  /// The channel of `id`, made if new and there is room (--max-vehicles);
  /// an id that is no partition name (or over capacity) gets none, and
  /// so is never heard.
  void open_channel(const std::string& id, double now) {
    if (!serves(id) || channels_.count(id) > 0) return;
    if (channels_.size() >= options_.max_vehicles) {
      if (channels_refused_++ % 100 == 0) {
        spdlog::warn(
            "guidance_server: vehicle '{}' not heard: {} vehicle partitions open already "
            "(--max-vehicles; {} refused so far)",
            id, channels_.size(), channels_refused_);
      }
      return;
    }
    try {
      dds::validate_partition(id, "vehicle_id");
      VehicleChannel channel;
      channel.missions = participant_->create_reader<msg::Mission>(
          in_partition_qos(dds::MessageType::kMission, id));
      channel.configs = participant_->create_reader<msg::GuidanceConfig>(
          in_partition_qos(dds::MessageType::kGuidanceConfig, id));
      channel.navs = participant_->create_reader<msg::NavState>(
          in_partition_qos(dds::MessageType::kNavState, id));
      dds::QosProfile refs = owned_qos(dds::MessageType::kYawRateReference);
      refs.partitions = {id};
      channel.references = participant_->create_writer<msg::YawRateReference>(refs);
      if (estimates_) {
        dds::QosProfile estimates = owned_qos(dds::MessageType::kCurrentEstimate);
        estimates.partitions = {id};
        channel.estimates = participant_->create_writer<msg::CurrentEstimate>(estimates);
      }
      channel.opened = now;
      channel.missions.set_on_data([this] { wakeup_.notify(); });
      channel.configs.set_on_data([this] { wakeup_.notify(); });
      channel.navs.set_on_data([this] { wakeup_.notify(); });
      channels_.emplace(id, std::move(channel));
      spdlog::info("guidance_server: vehicle '{}': listening in its partition", id);
    } catch (const std::exception& error) {
      // An id that is no partition name, or one access control refuses.
      ++partition_rejections_;
      if (partition_rejections_ % 100 == 1) {
        spdlog::warn("guidance_server: vehicle '{}' not heard: {} ({} so far)", id, error.what(),
                     partition_rejections_);
      }
    }
  }

  dds::QosProfile in_partition_qos(dds::MessageType type, const std::string& id) const {
    dds::QosProfile qos = participant_->default_qos(type);
    qos.partitions = {id};
    return qos;
  }

  /// Channels whose id opened no session close: after kChannelGrace if
  /// nothing came in their partition, else after --session-timeout (only
  /// refused samples), as silent sessions do.
  void close_unused_channels(double now) {
    const std::vector<std::string> ids = service_.vehicle_ids();
    const std::set<std::string> open(ids.begin(), ids.end());
    for (auto it = channels_.begin(); it != channels_.end();) {
      const double age = now - it->second.opened;
      const double limit = it->second.heard ? options_.session_timeout
                                            : std::min(kChannelGrace, options_.session_timeout);
      if (open.count(it->first) == 0 && age > limit) {
        spdlog::info("guidance_server: vehicle '{}': partition closed (no session)", it->first);
        it = channels_.erase(it);
      } else {
        ++it;
      }
    }
  }

  /// A per-vehicle stream of this server: exclusive ownership, --strength;
  /// transient-local, so a server that starts late (a standby, a restart
  /// beside one) hears each vehicle's last reference at once. The
  /// controllers' readers stay volatile: an old reference is never theirs.
  dds::QosProfile owned_qos(dds::MessageType type) const {
    dds::QosProfile qos = process::stream_qos(*participant_, type, options_.process.lockstep);
    qos.ownership_strength = options_.strength;
    qos.durability = dds::Durability::kTransientLocal;
    return qos;
  }

  /// The reader of other servers' progress: their streams' last sample per
  /// vehicle, with their history (transient-local).
  dds::QosProfile peer_qos(dds::MessageType type) const {
    dds::QosProfile qos = input_qos(type);
    qos.durability = dds::Durability::kTransientLocal;
    qos.history_depth = 1;
    qos.deadline = 0.0;  // no server may be answering: not a fault here
    return qos;
  }

  /// Other servers' references and estimates: where a session that has
  /// answered nothing yet starts (GuidanceService::on_peer_reference).
  void take_peer_progress() {
    if (peer_estimates_) {
      for (const msg::CurrentEstimate& e : peer_estimates_.take()) service_.on_peer_estimate(e);
    }
    if (!peer_references_) return;
    for (const msg::YawRateReference& ref : peer_references_.take()) {
      if (serves(ref.vehicle_id) && service_.on_peer_reference(ref)) {
        peers_heard_.insert(ref.vehicle_id);
      }
    }
  }

  /// Once a second: the other servers' reference writers; a change of role
  /// is logged, a server of the same strength is a warning (and the
  /// process-wide Status's last problem) for as long as it is there.
  void watch_peers() {
    const process::StandbyPeers peers = process::standby_peers(
        participant_->discovered_writers(dds::kTopicYawRateReference), options_.strength);
    const std::string line = process::describe_standby("guidance_server", peers);
    if (line != role_) {
      spdlog::log(peers.equal > 0 ? spdlog::level::warn : spdlog::level::info, "{}", line);
      tie_problem_ = peers.equal > 0 ? line.substr(line.find(": ") + 2) : "";
      role_ = line;
    }
  }

  bool serves(const std::string& vehicle) const {
    return options_.vehicle.empty() || vehicle == options_.vehicle;
  }

  /// The input boundary: positions and headings in the local ENU frame
  /// (--nav-frame, --heading, --datum); false, counted as a rejection, for a
  /// geodetic position out of range.
  bool to_local_frame(msg::NavState& nav) {
    if (frame_.identity()) return true;
    try {
      const navigation::LocalPose local = frame_.to_local({nav.x, nav.y, nav.psi, nav.r});
      nav.x = local.x;
      nav.y = local.y;
      nav.psi = local.psi;
      nav.r = local.r;
      return true;
    } catch (const InputError& error) {
      ++frame_rejections_;
      frame_problem_ = "NavState." + std::string(error.what());
      spdlog::warn("guidance_server: {}: {} refused", nav.vehicle_id, frame_problem_);
      return false;
    }
  }

  /// Sessions silent for --session-timeout end: their instances of the
  /// reference, estimate and Status topics are unregistered, so that no
  /// writer or reader keeps a vehicle that left (or never was).
  void close_idle_sessions(double now) {
    for (const std::string& id : service_.close_idle_sessions(now)) {
      status_.unregister(id);
      // Deleting its writers unregisters the instances.
      if (channels_.erase(id) > 0) continue;
      msg::YawRateReference ref;
      ref.vehicle_id = id;
      unregister(references_, ref);
      if (estimates_) {
        msg::CurrentEstimate estimate;
        estimate.vehicle_id = id;
        unregister(estimates_, estimate);
      }
    }
  }

  template <class T>
  static void unregister(dds::Writer<T>& writer, const T& key) {
    try {
      writer.unregister(key);
    } catch (const std::exception& error) {
      // Never written (a vehicle that sent no NavState): nothing to free.
      spdlog::debug("guidance_server: '{}' on {} not unregistered: {}", key.vehicle_id,
                    writer.topic(), error.what());
    }
  }

  /// What capacity did since the last line, once a minute or at the end.
  void log_capacity(bool force) {
    const guidance_service::CapacityCounters c = service_.capacity();
    if (!force && c.refused == logged_capacity_.refused && c.expired == logged_capacity_.expired)
      return;
    const double now = process::monotonic_seconds();
    if (!force && now - last_capacity_log_ < 60.0) return;
    last_capacity_log_ = now;
    logged_capacity_ = c;
    spdlog::info(
        "guidance_server: capacity: {} of {} sessions open, {} new vehicles refused, {} "
        "sessions closed for silence",
        c.sessions, c.max_vehicles, c.refused, c.expired);
  }

  /// The reference in the navigation's heading convention.
  void write(msg::YawRateReference ref) {
    ref.r_ref = frame_.rate_from_local(ref.r_ref);
    ref.psi_ref = frame_.heading_from_local(ref.psi_ref);
    try {
      references_for(ref.vehicle_id).write(ref);
    } catch (const std::exception& error) {
      spdlog::error("guidance_server: reference not published: {}", error.what());
    }
  }

  // Before its reference: a recorder that stops at the reference completing
  // the mission then mostly has the estimate of that sample already.
  void write_estimate(const std::string& vehicle_id) {
    const std::optional<msg::CurrentEstimate> estimate = service_.current_estimate(vehicle_id);
    if (!estimate || !estimates_) return;
    try {
      estimates_for(vehicle_id).write(*estimate);
    } catch (const std::exception& error) {
      spdlog::error("guidance_server: current estimate not published: {}", error.what());
    }
  }

  /// Under --vehicle-partitions the vehicle's channel's writer (a vehicle
  /// without one: DdsError, logged by the caller), else the one writer.
  dds::Writer<msg::YawRateReference>& references_for(const std::string& id) {
    return fleet_partitions_ ? channel(id).references : references_;
  }
  dds::Writer<msg::CurrentEstimate>& estimates_for(const std::string& id) {
    return fleet_partitions_ ? channel(id).estimates : estimates_;
  }
  VehicleChannel& channel(const std::string& id) {
    const auto found = channels_.find(id);
    if (found == channels_.end()) throw dds::DdsError("vehicle '" + id + "' has no partition open");
    return found->second;
  }

  void publish_status(bool force) {
    if (!force && !status_.due()) return;
    service::Counters total = service_.counters();
    const dds::ReaderStatus nav = navs_.status();
    total.rejected += nav.invalid_samples + missions_.status().invalid_samples +
                      configs_.status().invalid_samples + frame_rejections_;
    // (in_partition()'s refusals are in the service's count already.)
    total.rejected += partition_rejections_;
    if (!frame_problem_.empty()) total.last_problem = frame_problem_;
    if (!tie_problem_.empty()) total.last_problem = tie_problem_;
    total.deadline_misses += nav.deadline_missed;
    const msg::ProcessState state =
        service_.degraded() ? msg::ProcessState::kDegraded : msg::ProcessState::kRunning;
    status_.publish("", total, force ? msg::ProcessState::kStopping : state, true);
    for (const std::string& id : service_.vehicle_ids()) {
      status_.publish(id, service_.vehicle_counters(id), state, true);
    }
    status_.mark_published();
  }

  ServerOptions options_;
  std::shared_ptr<dds::Participant> participant_;
  guidance_service::GuidanceService service_;
  guidance_service::NavBacklog backlog_;
  const bool fleet_partitions_;  // --vehicle-partitions without --vehicle
  dds::Reader<msg::Mission> missions_;
  dds::Reader<msg::GuidanceConfig> configs_;
  dds::Reader<msg::NavState> navs_;
  dds::Writer<msg::YawRateReference> references_;
  dds::Writer<msg::CurrentEstimate> estimates_;
  dds::Reader<msg::YawRateReference> peer_references_;  // empty if not permitted
  dds::Reader<msg::CurrentEstimate> peer_estimates_;
  process::StatusPublisher status_;
  StateFile state_file_;
  bool readers_ready_ = true;  // as last logged (readers_ready)
  process::ReaderPacing pacing_{"guidance_server", options_.process.lockstep};
  const double started_ = process::monotonic_seconds();
  std::set<std::string> peers_heard_;  // vehicles another server's reference placed
  process::Wakeup wakeup_;
  navigation::NavFrame frame_{options_.nav_frame};
  std::uint64_t frame_rejections_ = 0;
  std::map<std::string, VehicleChannel> channels_;  // under fleet_partitions_, by vehicle id
  std::uint64_t channels_refused_ = 0;
  std::uint64_t partition_rejections_ = 0;  // ids that got no channel
  std::string frame_problem_;
  guidance_service::CapacityCounters logged_capacity_;
  double last_capacity_log_ = -1e9;
  std::string role_ = process::describe_standby("guidance_server", {options_.strength});
  std::string tie_problem_;  // while a server of the same strength is there
};

}  // namespace

int run_native_server(const ServerOptions& options) {
  GuidanceServer server(options);
  server.run();
  return 0;
}

}  // namespace mpcg::guidance_server
