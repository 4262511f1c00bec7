// guidance_server: the DDS adapter around GuidanceService. Subscribes
// Mission, GuidanceConfig (transient-local) and NavState; answers each
// NavState with the YawRateReference of the same seq; sends safe references
// for vehicles whose NavState went stale (wall clock, also in lock-step,
// where the vehicle republishes an unanswered NavState every few ms); Status
// about once a second (process-wide under vehicle_id "", and per vehicle);
// the CurrentEstimate of each vehicle that estimates the current, after
// each of its references.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/wakeup.hpp"
#include "mpcg/scenario/scenario.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

// Real time: 4 Ts. Lock-step: longer, so a loaded machine never takes a
// slow sample for a dead vehicle (that would restart the solver and the run
// would no longer repeat `mpcg simulate`).
constexpr double kStaleAfterRealTime = 0.5;
constexpr double kStaleAfterLockstep = 2.0;

struct ServerOptions {
  process::ProcessOptions process;
  std::string vehicle;        // empty: every vehicle
  double stale_after = -1.0;  // < 0: the mode's default (kStaleAfter*)
  double ts = 0.125;
  std::string preset = "mission";  // the guidance settings of vehicles without a GuidanceConfig
};

class GuidanceServer {
 public:
  explicit GuidanceServer(const ServerOptions& options)
      : options_(options),
        participant_(process::make_participant(options.process, "guidance_server")),
        service_(service_options(options)),
        missions_(participant_->create_reader<msg::Mission>()),
        configs_(participant_->create_reader<msg::GuidanceConfig>()),
        navs_(participant_->create_reader<msg::NavState>()),
        references_(participant_->create_writer<msg::YawRateReference>(process::stream_qos(
            *participant_, dds::MessageType::kYawRateReference, options.process.lockstep))),
        estimates_(process::optional_entity(
            dds::kTopicCurrentEstimate,
            [&] {
              return participant_->create_writer<msg::CurrentEstimate>(process::stream_qos(
                  *participant_, dds::MessageType::kCurrentEstimate, options.process.lockstep));
            })),
        status_(*participant_, "guidance_server") {
    missions_.set_on_data([this] { wakeup_.notify(); });
    configs_.set_on_data([this] { wakeup_.notify(); });
    navs_.set_on_data([this] { wakeup_.notify(); });
  }

  void run() {
    spdlog::info("guidance_server: {} on domain {}, {}", options_.process.dds,
                 options_.process.domain, options_.process.lockstep ? "lock-step" : "real time");
    double next_tick = process::monotonic_seconds() + options_.ts;
    while (!process::stop_requested()) {
      wakeup_.wait(10ms);
      // Staleness is judged at the time before this round's solves: a long
      // solve must not make its own vehicle look silent.
      const double round_start = process::monotonic_seconds();
      for (const msg::Mission& m : missions_.take()) {
        if (serves(m.vehicle_id)) service_.on_mission(m);
      }
      for (const msg::GuidanceConfig& c : configs_.take()) {
        if (serves(c.vehicle_id)) service_.on_config(c);
      }
      for (const msg::NavState& nav : navs_.take()) {
        if (!serves(nav.vehicle_id)) continue;
        if (auto ref = service_.on_nav_state(nav, process::monotonic_seconds())) {
          write_estimate(nav.vehicle_id);
          write(*ref);
        }
      }
      const double now = process::monotonic_seconds();
      if (now >= next_tick) {
        next_tick += options_.ts * std::ceil((now - next_tick) / options_.ts + 1e-9);
        for (const msg::YawRateReference& ref : service_.stale_references(round_start)) {
          write(ref);
        }
      }
      publish_status(false);
    }
    publish_status(true);
  }

 private:
  static guidance_service::GuidanceServiceOptions service_options(const ServerOptions& o) {
    guidance_service::GuidanceServiceOptions s;
    // Without a GuidanceConfig a vehicle flies the preset, as `mpcg simulate`
    // does. Simulated time keeps the simulator's solve budget, so a lock-step
    // run solves exactly what `mpcg simulate` solves however loaded the
    // machine; real time gets the real-time budget.
    const scenarios::Scenario preset =
        scenarios::preset_scenario(scenarios::parse_preset(o.preset, "preset"));
    s.mpc_defaults = preset.mpc;
    if (!o.process.lockstep)
      s.mpc_defaults.ipopt.max_solve_time = mpc::IpoptSettings{}.max_solve_time;
    if (preset.current_estimation) s.estimator_defaults = preset.current_estimator;
    s.detect_stale = true;
    s.stale_after = o.stale_after >= 0.0
                        ? o.stale_after
                        : (o.process.lockstep ? kStaleAfterLockstep : kStaleAfterRealTime);
    return s;
  }

  bool serves(const std::string& vehicle) const {
    return options_.vehicle.empty() || vehicle == options_.vehicle;
  }

  void write(const msg::YawRateReference& ref) {
    try {
      references_.write(ref);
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
      estimates_.write(*estimate);
    } catch (const std::exception& error) {
      spdlog::error("guidance_server: current estimate not published: {}", error.what());
    }
  }

  void publish_status(bool force) {
    if (!force && !status_.due()) return;
    service::Counters total = service_.counters();
    const dds::ReaderStatus nav = navs_.status();
    total.rejected += nav.invalid_samples + missions_.status().invalid_samples +
                      configs_.status().invalid_samples;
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
  dds::Reader<msg::Mission> missions_;
  dds::Reader<msg::GuidanceConfig> configs_;
  dds::Reader<msg::NavState> navs_;
  dds::Writer<msg::YawRateReference> references_;
  dds::Writer<msg::CurrentEstimate> estimates_;
  process::StatusPublisher status_;
  process::Wakeup wakeup_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"guidance_server: model predictive guidance over DDS for a fleet of vehicles"};
  ServerOptions options;
  process::add_process_flags(app, options.process);
  app.add_option("--vehicle", options.vehicle, "serve only this vehicle id (default: every one)");
  app.add_option("--preset", options.preset,
                 "guidance settings of a vehicle without a GuidanceConfig: mission | paper (the "
                 "paper's OCP)")
      ->capture_default_str();
  app.add_option("--stale-after", options.stale_after,
                 "s of wall time without NavState before safe references (default 0.5, "
                 "lock-step 2)");
  CLI11_PARSE(app, argc, argv);
  process::install_stop_handlers();
  try {
    GuidanceServer server(options);
    server.run();
  } catch (const InputError& error) {
    std::fprintf(stderr, "guidance_server: invalid input: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "guidance_server: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
