// mpcg monitor: a line a second per vehicle from the NavState,
// YawRateReference, Status and CurrentEstimate topics: active line, d, beta,
// r_ref, solve time, deadline misses, the current estimate while there is
// one, the age of the last NavState, reference and Status and whether the
// vehicle is ok, stale or lost (docs/reliability.md, "Monitor"). n/a stands
// for what has not arrived yet. It also prints the DDS events of its own
// readers (incompatible QoS, liveliness lost) and the processes' Status
// counts of theirs. --json prints the same as one JSON object per line (SI
// units), for scripts and tests; --duration ends it. With --ros2 it reads
// /diagnostics instead (docs/ros2.md): a line a second per vehicle from its
// DiagnosticStatus, with its age. Exit status 3 if one of its readers met
// an incompatible QoS (no data could flow), else 0.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "mpcg/common/angles.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/standby.hpp"
#include "mpcg/ros2/diagnostics.hpp"
#include "mpcg/ros2/profile.hpp"
#include "system_commands.hpp"

namespace mpcg::cli {

namespace {

using namespace std::chrono_literals;

/// The exit status when the monitor's readers met an incompatible QoS.
constexpr int kIncompatibleQosExit = 3;

// Freshness bounds (s of the monitor's clock since the last sample arrived).
/// NavState and YawRateReference: 8 samples at Ts = 0.125 s.
constexpr double kStaleStreamAge = 1.0;
/// Status (about 1 Hz) and /diagnostics: 3 samples, the Status deadline.
constexpr double kStaleStatusAge = 3.0;
/// No NavState or no reference (or, --ros2, no diagnostics) for this long:
/// the vehicle, or its guidance, is gone.
constexpr double kLostAge = 5.0;

struct MonitorOptions {
  process::ProcessOptions process;
  double duration = -1.0;  // s; < 0: until SIGINT
  bool json = false;
};

/// The last sample of one stream and when it arrived (the monitor's clock).
template <class T>
struct Latest {
  std::optional<T> value;
  double at = 0.0;

  void update(T sample, double now) {
    value = std::move(sample);
    at = now;
  }
  /// Age in s, empty before the first sample.
  std::optional<double> age(double now) const {
    if (!value) return std::nullopt;
    return now - at;
  }
};

enum class Freshness { kOk, kStale, kLost };

const char* to_string(Freshness f) {
  switch (f) {
    case Freshness::kOk:
      return "ok";
    case Freshness::kStale:
      return "stale";
    case Freshness::kLost:
      return "lost";
  }
  return "lost";
}

/// The text mode's word: shouted when something is wrong.
const char* state_word(Freshness f) {
  return f == Freshness::kOk ? "ok" : f == Freshness::kStale ? "STALE" : "LOST";
}

/// One vehicle as the monitor has seen it.
struct VehicleTrack {
  double first_seen = 0.0;
  bool nav_watched = true;  // false: NavState not readable here (permissions)
  Latest<msg::NavState> nav;
  Latest<msg::YawRateReference> reference;
  Latest<msg::Status> status;  // guidance_server's, of this vehicle
  Latest<msg::CurrentEstimate> estimate;

  /// Lost: no NavState or no reference for kLostAge (never one: since the
  /// vehicle appeared); stale: either older than kStaleStreamAge, the Status
  /// older than kStaleStatusAge, or one of the three not seen yet.
  Freshness freshness(double now) const {
    const double since_first = now - first_seen;
    const auto nav_age = nav_watched ? nav.age(now) : std::optional<double>(0.0);
    const auto ref_age = reference.age(now);
    const auto status_age = status.age(now);
    if (nav_age.value_or(since_first) > kLostAge || ref_age.value_or(since_first) > kLostAge) {
      return Freshness::kLost;
    }
    if (!nav_age || !ref_age || !status_age || *nav_age > kStaleStreamAge ||
        *ref_age > kStaleStreamAge || *status_age > kStaleStatusAge) {
      return Freshness::kStale;
    }
    return Freshness::kOk;
  }
};

std::string age_text(const std::optional<double>& age) {
  if (!age) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", *age);
  return text;
}

nlohmann::json age_json(const std::optional<double>& age) {
  return age ? nlohmann::json(*age) : nlohmann::json();
}

template <class Number>
std::string count_text(const msg::Status* status, Number msg::Status::*field) {
  return status == nullptr ? "n/a" : std::to_string(status->*field);
}

void print_text(double t, const std::string& id, const VehicleTrack& v) {
  const double now = t;
  const msg::YawRateReference* r = v.reference.value ? &*v.reference.value : nullptr;
  const msg::Status* status = v.status.value ? &*v.status.value : nullptr;
  std::printf("%8.1f s  %-12s ", t, id.c_str());
  if (r != nullptr) {
    std::printf("line %2d  d %+8.3f m  beta %+8.2f deg  r_ref %+7.2f deg/s  solve %6.2f ms  %-18s ",
                r->active_line, r->d, rad_to_deg(r->beta), rad_to_deg(r->r_ref),
                r->solve_time * 1e3, msg::to_string(r->solver_status));
  } else {
    std::printf("line n/a  (no reference yet)  ");
  }
  std::printf("deadline misses %s  qos %s  age nav %s ref %s status %s  %s",
              count_text(status, &msg::Status::deadline_misses).c_str(),
              count_text(status, &msg::Status::incompatible_qos).c_str(),
              age_text(v.nav.age(now)).c_str(), age_text(v.reference.age(now)).c_str(),
              age_text(v.status.age(now)).c_str(), state_word(v.freshness(now)));
  if (v.estimate.value) {
    const msg::CurrentEstimate& e = *v.estimate.value;
    std::printf("  current (%+.3f, %+.3f) +- (%.3f, %.3f) m/s %s", e.nu_x, e.nu_y, e.sigma_x,
                e.sigma_y, e.valid ? "valid" : "converging");
  }
  std::printf("%s\n", r != nullptr && r->mission_complete ? "  complete" : "");
}

nlohmann::json estimate_json(const std::optional<msg::CurrentEstimate>& e) {
  if (!e) return nullptr;
  return {{"nu_x", e->nu_x},       {"nu_y", e->nu_y},     {"sigma_x", e->sigma_x},
          {"sigma_y", e->sigma_y}, {"cov_xy", e->cov_xy}, {"valid", e->valid},
          {"samples", e->samples}, {"seq", e->seq}};
}

template <class Value>
nlohmann::json field_json(const msg::YawRateReference* r, Value msg::YawRateReference::*field) {
  return r == nullptr ? nlohmann::json() : nlohmann::json(r->*field);
}

void print_json(double t, const std::string& id, const VehicleTrack& v) {
  const double now = t;
  const msg::YawRateReference* r = v.reference.value ? &*v.reference.value : nullptr;
  const msg::Status* status = v.status.value ? &*v.status.value : nullptr;
  nlohmann::json line = {
      {"t", t},
      {"vehicle", id},
      {"seq", field_json(r, &msg::YawRateReference::seq)},
      {"line", field_json(r, &msg::YawRateReference::active_line)},
      {"d", field_json(r, &msg::YawRateReference::d)},
      {"beta", field_json(r, &msg::YawRateReference::beta)},
      {"r_ref", field_json(r, &msg::YawRateReference::r_ref)},
      {"u_ref", field_json(r, &msg::YawRateReference::u_ref)},
      {"solve_time", field_json(r, &msg::YawRateReference::solve_time)},
      {"iterations", field_json(r, &msg::YawRateReference::iterations)},
      {"status", r ? nlohmann::json(msg::to_string(r->solver_status)) : nlohmann::json()},
      {"complete", r != nullptr && r->mission_complete},
      {"state", to_string(v.freshness(now))},
      {"age_nav", age_json(v.nav.age(now))},
      {"age_reference", age_json(v.reference.age(now))},
      {"age_status", age_json(v.status.age(now))}};
  // No Status yet (it comes about once a second): null, not a made-up 0.
  const auto counter = [&](std::uint64_t msg::Status::*field) {
    return status ? nlohmann::json(status->*field) : nlohmann::json();
  };
  line["deadline_misses"] = counter(&msg::Status::deadline_misses);
  line["rejected"] = counter(&msg::Status::rejected_messages);
  line["solver_failures"] = counter(&msg::Status::solver_failures);
  line["incompatible_qos"] = counter(&msg::Status::incompatible_qos);
  line["liveliness_lost"] = counter(&msg::Status::liveliness_lost);
  line["dds_recoveries"] = counter(&msg::Status::dds_recoveries);
  line["current_estimate"] = estimate_json(v.estimate.value);
  std::printf("%s\n", line.dump().c_str());
}

/// A process whose Status counts incompatible QoS: one line for it.
void print_process(double t, const msg::Status& s, double age, bool json) {
  if (json) {
    const nlohmann::json line = {{"t", t},
                                 {"process", s.process},
                                 {"incompatible_qos", s.incompatible_qos},
                                 {"incompatible_qos_last", s.incompatible_qos_last},
                                 {"liveliness_lost", s.liveliness_lost},
                                 {"dds_recoveries", s.dds_recoveries},
                                 {"age_status", age}};
    std::printf("%s\n", line.dump().c_str());
    return;
  }
  std::printf(
      "%8.1f s  %-12s incompatible QoS %llu (last %s)  liveliness lost %llu  DDS recoveries %llu  "
      "status %.1f s\n",
      t, s.process.c_str(), static_cast<unsigned long long>(s.incompatible_qos),
      s.incompatible_qos_last.c_str(), static_cast<unsigned long long>(s.liveliness_lost),
      static_cast<unsigned long long>(s.dds_recoveries), age);
}

/// The monitor's own DDS events, queued by the middleware's threads and
/// printed by the loop, so that they share stdout with the lines.
class EventQueue {
 public:
  void push(const dds::DdsEvent& event) {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(event);
    if (is_incompatible(event)) incompatible_ = true;
  }
  std::vector<dds::DdsEvent> drain() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<dds::DdsEvent> out;
    out.swap(events_);
    return out;
  }
  bool saw_incompatible_qos() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return incompatible_;
  }
  static bool is_incompatible(const dds::DdsEvent& event) {
    return event.kind == dds::DdsEvent::Kind::kRequestedIncompatibleQos ||
           event.kind == dds::DdsEvent::Kind::kOfferedIncompatibleQos;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<dds::DdsEvent> events_;
  bool incompatible_ = false;
};

/// What to do about an incompatible policy, from the monitor's side.
const char* hint(const dds::DdsEvent& event, bool lockstep) {
  if (event.policy == "deadline") {
    return lockstep ? "the writers offer a deadline and --lockstep asks for none: drop --lockstep"
                    : "the writers offer no deadline (a lock-step system?): run with --lockstep";
  }
  if (event.policy == "reliability") return "a best-effort writer: publish reliable";
  return "use the QoS of docs/dds.md";
}

void print_events(double t, EventQueue& queue, bool json, bool lockstep) {
  for (const dds::DdsEvent& event : queue.drain()) {
    const bool incompatible = EventQueue::is_incompatible(event);
    if (json) {
      nlohmann::json line = {{"t", t},
                             {"event", incompatible ? "incompatible_qos" : "liveliness_lost"},
                             {"topic", event.topic},
                             {"count", event.total}};
      if (incompatible) {
        line["policy"] = event.policy;
        line["hint"] = hint(event, lockstep);
      } else {
        line["alive_writers"] = event.alive_writers;
      }
      std::printf("%s\n", line.dump().c_str());
    } else if (incompatible) {
      std::printf("%8.1f s  %s: %s\n", t, dds::describe(event).c_str(), hint(event, lockstep));
    } else {
      std::printf("%8.1f s  %s\n", t, dds::describe(event).c_str());
    }
  }
}

/// Queues the participant's events for print_events (instead of logging them).
std::shared_ptr<EventQueue> watch_events(dds::Participant& participant) {
  auto queue = std::make_shared<EventQueue>();
  participant.set_event_handler([queue](const dds::DdsEvent& event) { queue->push(event); });
  return queue;
}

int exit_status(const EventQueue& queue) {
  return queue.saw_incompatible_qos() ? kIncompatibleQosExit : 0;
}

// ------------------------------------------------------------------- --ros2

/// A DiagnosticStatus and when it arrived.
struct Diagnostic {
  msg::ros2::DiagnosticStatus status;
  double at = 0.0;

  Freshness freshness(double now) const {
    const double age = now - at;
    if (age > kLostAge) return Freshness::kLost;
    return age > kStaleStatusAge ? Freshness::kStale : Freshness::kOk;
  }
};

void print_diagnostic(double t, const Diagnostic& d, bool json) {
  const msg::ros2::DiagnosticStatus& status = d.status;
  const double age = t - d.at;
  if (json) {
    nlohmann::json line = {{"t", t},
                           {"name", status.name},
                           {"vehicle", status.hardware_id},
                           {"level", ros2::level_name(status.level)},
                           {"message", status.message},
                           {"state", to_string(d.freshness(t))},
                           {"age_diagnostics", age}};
    for (const msg::ros2::KeyValue& entry : status.values) line[entry.key] = entry.value;
    std::printf("%s\n", line.dump().c_str());
    return;
  }
  const auto value = [&](const char* key) { return ros2::value_of(status, key).value_or("n/a"); };
  std::printf(
      "%8.1f s  %-12s %-5s %-28s line %3s  %-16s solve %7s ms  deadline misses %s  "
      "rejected %s  qos %s",
      t, status.hardware_id.c_str(), ros2::level_name(status.level), status.message.c_str(),
      value("active_line").c_str(), value("solver_status").c_str(), value("solve_time_ms").c_str(),
      value("deadline_misses").c_str(), value("rejected_messages").c_str(),
      value("incompatible_qos").c_str());
  if (ros2::value_of(status, "current_x")) {
    std::printf("  current (%s, %s) m/s %s", value("current_x").c_str(), value("current_y").c_str(),
                value("current_valid") == "true" ? "valid" : "converging");
  }
  std::printf("  age %.1f s  %s\n", age, state_word(d.freshness(t)));
}

/// The guidance's process-wide entry counts an incompatible QoS.
bool reports_incompatible_qos(const msg::ros2::DiagnosticStatus& status) {
  const std::optional<std::string> count = ros2::value_of(status, "incompatible_qos");
  return count && *count != "0";
}

/// --ros2: the guidance's /diagnostics, one line a second per vehicle.
int run_ros2_monitor(const MonitorOptions& o) {
  if (o.json) spdlog::set_default_logger(spdlog::stderr_color_mt("mpcg-monitor"));
  auto participant = process::make_participant(o.process, "mpcg-monitor");
  const auto events = watch_events(*participant);
  auto diagnostics = participant->create_reader<msg::ros2::DiagnosticArray>(
      ros2::kDiagnosticsTopic, process::ros2_qos(process::Ros2Topic::kDiagnostics, false));
  std::map<std::string, Diagnostic> latest;
  const double start = process::monotonic_seconds();
  double next = start + 1.0;
  while (!process::stop_requested() &&
         (o.duration < 0 || process::monotonic_seconds() - start < o.duration)) {
    diagnostics.wait_for_data(50ms);
    for (const msg::ros2::DiagnosticArray& array : diagnostics.take()) {
      const double now = process::monotonic_seconds() - start;
      for (const msg::ros2::DiagnosticStatus& status : array.status) {
        latest[status.name] = Diagnostic{status, now};
      }
    }
    if (process::monotonic_seconds() < next) continue;
    next += 1.0;
    const double t = process::monotonic_seconds() - start;
    print_events(t, *events, o.json, o.process.lockstep);
    for (const auto& [name, d] : latest) {
      // The process-wide entry only when it has something to say.
      if (name == ros2::kGuidanceDiagnosticName && !reports_incompatible_qos(d.status)) continue;
      print_diagnostic(t, d, o.json);
    }
    std::fflush(stdout);
  }
  return exit_status(*events);
}

// ------------------------------------------------------------------- native

/// The native topics' readers and what they have shown.
class NativeMonitor {
 public:
  explicit NativeMonitor(const MonitorOptions& o)
      : o_(o),
        participant_(process::make_participant(o.process, "mpcg-monitor")),
        events_(watch_events(*participant_)),
        navs_(process::optional_entity(
            dds::kTopicNavState, [&] { return participant_->create_reader<msg::NavState>(); })),
        refs_(participant_->create_reader<msg::YawRateReference>()),
        statuses_(participant_->create_reader<msg::Status>()),
        estimates_(process::optional_entity(dds::kTopicCurrentEstimate, [&] {
          return participant_->create_reader<msg::CurrentEstimate>();
        })) {}

  int run() {
    start_ = process::monotonic_seconds();
    double next = start_ + 1.0;
    while (!process::stop_requested() &&
           (o_.duration < 0 || process::monotonic_seconds() - start_ < o_.duration)) {
      refs_.wait_for_data(50ms);
      take_all();
      if (process::monotonic_seconds() < next) continue;
      next += 1.0;
      print_all(process::monotonic_seconds() - start_);
    }
    return exit_status(*events_);
  }

 private:
  VehicleTrack& track(const std::string& id, double now) {
    auto [it, added] = vehicles_.try_emplace(id);
    if (added) {
      it->second.first_seen = now;
      it->second.nav_watched = static_cast<bool>(navs_);
    }
    return it->second;
  }

  void take_all() {
    const double now = process::monotonic_seconds() - start_;
    if (navs_) {
      for (auto& n : navs_.take()) track(n.vehicle_id, now).nav.update(n, now);
    }
    for (auto& r : refs_.take()) track(r.vehicle_id, now).reference.update(r, now);
    if (estimates_) {
      for (auto& e : estimates_.take()) track(e.vehicle_id, now).estimate.update(e, now);
    }
    for (auto& s : statuses_.take()) {
      // A process with a problem of its DDS (incompatible QoS, a stalled
      // peer it recovered from) gets a line of its own.
      if (s.incompatible_qos > 0 || s.dds_recoveries > 0) processes_[s.process].update(s, now);
      // guidance_server's per-vehicle Status (not another process's, which
      // may merely know the name).
      if (s.process != "guidance_server" || s.vehicle_id.empty()) continue;
      track(s.vehicle_id, now).status.update(s, now);
    }
  }

  /// Two guidance servers of the same strength: one stream still (DDS's
  /// tie rule), but no standby, and an operator should know.
  void print_tie(double t) {
    const auto tie =
        process::tied_strongest(participant_->discovered_writers(dds::kTopicYawRateReference));
    if (!tie) return;
    if (o_.json) {
      const nlohmann::json line = {{"t", t},
                                   {"event", "ownership_tie"},
                                   {"strength", tie->strength},
                                   {"writers", tie->writers},
                                   {"topic", dds::kTopicYawRateReference}};
      std::printf("%s\n", line.dump().c_str());
      return;
    }
    std::printf(
        "%8.1f s  WARNING: %zu guidance servers publish references at the same strength %ld: "
        "one is used (DDS's tie rule), none is a standby; give the standby a lower --strength\n",
        t, tie->writers, tie->strength);
  }

  void print_all(double t) {
    print_events(t, *events_, o_.json, o_.process.lockstep);
    print_tie(t);
    for (const auto& [process, s] : processes_) print_process(t, *s.value, t - s.at, o_.json);
    for (const auto& [id, v] : vehicles_) {
      if (o_.json) {
        print_json(t, id, v);
      } else {
        print_text(t, id, v);
      }
    }
    std::fflush(stdout);
  }

  const MonitorOptions& o_;
  std::shared_ptr<dds::Participant> participant_;
  std::shared_ptr<EventQueue> events_;
  dds::Reader<msg::NavState> navs_;
  dds::Reader<msg::YawRateReference> refs_;
  dds::Reader<msg::Status> statuses_;
  dds::Reader<msg::CurrentEstimate> estimates_;
  std::map<std::string, VehicleTrack> vehicles_;
  std::map<std::string, Latest<msg::Status>> processes_;  // with incompatible QoS
  double start_ = 0.0;
};

int run_monitor(const MonitorOptions& o) {
  if (o.process.ros2) return run_ros2_monitor(o);
  // Keep stdout to the JSON lines: the log goes to stderr.
  if (o.json) spdlog::set_default_logger(spdlog::stderr_color_mt("mpcg-monitor"));
  NativeMonitor monitor(o);
  return monitor.run();
}

}  // namespace

CommandRunner add_monitor_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "monitor",
      "A live line a second per vehicle, with the age of its NavState, reference and Status "
      "(stale after 1 s, Status 3 s; lost after 5 s); exit 3 on an incompatible QoS");
  auto o = std::make_shared<MonitorOptions>();
  process::add_process_flags(*command, o->process);
  process::add_ros2_flag(*command, o->process);
  command->add_option("--duration", o->duration, "exit after this many s (default: never)");
  command->add_flag(
      "--json", o->json,
      "one JSON object per line: t, vehicle, seq, line, d, beta, r_ref, u_ref, solve_time, "
      "iterations, status, complete, state (ok|stale|lost), age_nav, age_reference, age_status "
      "(s), deadline_misses, rejected, solver_failures, incompatible_qos, liveliness_lost, "
      "dds_recoveries, "
      "current_estimate (nu_x, nu_y, sigma_x, sigma_y, cov_xy, valid, samples, seq); null "
      "before the data; events as {t, event, topic, count, policy, hint} and processes with an "
      "incompatible QoS or DDS recoveries as {t, process, incompatible_qos, "
      "incompatible_qos_last, dds_recoveries, ...} (SI units)");
  return [command, o]() {
    if (!command->parsed()) return -1;
    process::install_stop_handlers();
    return run_monitor(*o);
  };
}

}  // namespace mpcg::cli
