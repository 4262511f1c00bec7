// fault_proxy: a FaultChannel between two DDS domains. The vehicle side
// (--from-domain: vehicle_sim, low_level_controller, mission, recorder) and
// the guidance side (--to-domain: guidance_server) see each other only
// through it:
//   NavState          vehicle -> guidance, through the faults;
//   Mission, GuidanceConfig   vehicle -> guidance, clean (transient-local);
//   YawRateReference, Status  guidance -> vehicle, clean.
// Fault times are s since the first NavState. At exit (SIGINT/SIGTERM) it
// prints what it did and writes it to --summary as JSON.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "mpcg/common/input_error.hpp"
#include "mpcg/faults/fault_channel.hpp"
#include "mpcg/process/process_options.hpp"
#include "mpcg/process/wakeup.hpp"

namespace {

using namespace mpcg;
using namespace std::chrono_literals;

struct ProxyOptions {
  process::ProcessOptions process;  // --domain: the vehicle side
  int to_domain = -1;
  faults::FaultSettings faults;
  std::string clock_jumps;
  std::string summary;
};

nlohmann::json counts_json(const faults::FaultCounts& c) {
  return {{"sent", c.sent},
          {"dropped", c.dropped},
          {"delayed", c.delayed},
          {"duplicated", c.duplicated},
          {"held", c.held},
          {"delivered", c.delivered},
          {"out_of_order", c.out_of_order},
          {"clock_jumps", c.clock_jumps},
          {"clock_offset_s", c.clock_offset},
          {"max_delay_s", c.max_delay}};
}

class Proxy {
 public:
  explicit Proxy(const ProxyOptions& o)
      : o_(o),
        vehicle_side_(process::make_participant(o.process, "fault_proxy")),
        guidance_side_(process::make_participant(guidance_options(o), "fault_proxy")),
        channel_(o.faults),
        navs_in_(vehicle_side_->create_reader<msg::NavState>()),
        navs_out_(guidance_side_->create_writer<msg::NavState>(
            process::stream_qos(*guidance_side_, dds::MessageType::kNavState, o.process.lockstep))),
        missions_in_(vehicle_side_->create_reader<msg::Mission>()),
        missions_out_(guidance_side_->create_writer<msg::Mission>()),
        configs_in_(vehicle_side_->create_reader<msg::GuidanceConfig>()),
        configs_out_(guidance_side_->create_writer<msg::GuidanceConfig>()),
        refs_in_(guidance_side_->create_reader<msg::YawRateReference>()),
        refs_out_(vehicle_side_->create_writer<msg::YawRateReference>(process::stream_qos(
            *vehicle_side_, dds::MessageType::kYawRateReference, o.process.lockstep))),
        statuses_in_(guidance_side_->create_reader<msg::Status>()),
        statuses_out_(vehicle_side_->create_writer<msg::Status>()),
        status_(*vehicle_side_, "fault_proxy") {
    navs_in_.set_on_data([this] { wakeup_.notify(); });
    refs_in_.set_on_data([this] { wakeup_.notify(); });
  }

  void run() {
    spdlog::info("fault_proxy: {} domain {} -> {}: {}", o_.process.dds, o_.process.domain,
                 o_.to_domain, describe());
    while (!process::stop_requested()) {
      wakeup_.wait(1ms);  // delays are served to the millisecond
      forward_clean();
      const double now = process::monotonic_seconds();
      for (msg::NavState& nav : navs_in_.take()) {
        if (!start_) start_ = now;
        channel_.send(std::move(nav), now - *start_);
      }
      if (start_) {
        for (const msg::NavState& nav : channel_.receive(now - *start_)) write(navs_out_, nav);
      }
      publish_status(false);
    }
    publish_status(true);
    report();
  }

 private:
  static process::ProcessOptions guidance_options(const ProxyOptions& o) {
    process::ProcessOptions p = o.process;
    p.domain = o.to_domain;
    return p;
  }

  std::string describe() const {
    const faults::FaultSettings& f = o_.faults;
    char text[320];
    std::snprintf(text, sizeof text,
                  "drop %.2f, delay %.2f x [%.3f, %.3f] s, duplicate %.2f, reorder %.2f x %d, "
                  "%zu clock jumps, from %.1f s to %.1f s, seed %llu",
                  f.drop, f.delay_probability, f.delay_min, f.delay_max, f.duplicate,
                  f.reorder_probability, f.reorder_window, f.clock_jumps.size(), f.start, f.stop,
                  static_cast<unsigned long long>(f.seed));
    return text;
  }

  void forward_clean() {
    for (const msg::Mission& m : missions_in_.take()) write(missions_out_, m);
    for (const msg::GuidanceConfig& c : configs_in_.take()) write(configs_out_, c);
    for (const msg::YawRateReference& r : refs_in_.take()) write(refs_out_, r);
    for (const msg::Status& s : statuses_in_.take()) write(statuses_out_, s);
  }

  template <class T>
  void write(dds::Writer<T>& writer, const T& message) {
    try {
      writer.write(message);
    } catch (const std::exception& error) {
      spdlog::error("fault_proxy: not forwarded: {}", error.what());
    }
  }

  void publish_status(bool stopping) {
    if (!stopping && !status_.due()) return;
    const faults::FaultCounts& c = channel_.counts();
    service::Counters counters;
    counters.received = c.sent;
    counters.published = c.delivered;
    counters.rejected = c.dropped;
    counters.last_problem = faults::to_string(c).substr(0, msg::kStatusTextMax);
    status_.publish("", counters,
                    stopping ? msg::ProcessState::kStopping : msg::ProcessState::kRunning, true);
    status_.mark_published();
  }

  void report() const {
    std::printf("fault_proxy: %s\n", faults::to_string(channel_.counts()).c_str());
    std::fflush(stdout);
    if (o_.summary.empty()) return;
    nlohmann::json summary = counts_json(channel_.counts());
    summary["in_flight_at_exit"] = channel_.in_flight();
    summary["settings"] = describe();
    std::ofstream(o_.summary) << summary.dump(2) << "\n";
  }

  ProxyOptions o_;
  std::shared_ptr<dds::Participant> vehicle_side_;
  std::shared_ptr<dds::Participant> guidance_side_;
  faults::FaultChannel<msg::NavState> channel_;
  dds::Reader<msg::NavState> navs_in_;
  dds::Writer<msg::NavState> navs_out_;
  dds::Reader<msg::Mission> missions_in_;
  dds::Writer<msg::Mission> missions_out_;
  dds::Reader<msg::GuidanceConfig> configs_in_;
  dds::Writer<msg::GuidanceConfig> configs_out_;
  dds::Reader<msg::YawRateReference> refs_in_;
  dds::Writer<msg::YawRateReference> refs_out_;
  dds::Reader<msg::Status> statuses_in_;
  dds::Writer<msg::Status> statuses_out_;
  process::StatusPublisher status_;
  process::Wakeup wakeup_;
  std::optional<double> start_;
};

void add_fault_flags(CLI::App& app, ProxyOptions& o) {
  faults::FaultSettings& f = o.faults;
  app.add_option("--drop", f.drop, "probability a NavState is lost")->capture_default_str();
  app.add_option("--duplicate", f.duplicate, "probability of a second copy")->capture_default_str();
  app.add_option("--delay-probability", f.delay_probability, "probability a copy is delayed")
      ->capture_default_str();
  app.add_option("--delay-min", f.delay_min, "s")->capture_default_str();
  app.add_option("--delay-max", f.delay_max, "s")->capture_default_str();
  app.add_option("--reorder-probability", f.reorder_probability,
                 "probability a NavState is held back")
      ->capture_default_str();
  app.add_option("--reorder-window", f.reorder_window,
                 "a held NavState is overtaken by 1..N later ones")
      ->capture_default_str();
  app.add_option("--hold-timeout", f.hold_timeout, "s a held NavState waits at most")
      ->capture_default_str();
  app.add_option("--faults-from", f.start, "s after the first NavState")->capture_default_str();
  app.add_option("--faults-until", f.stop, "s after the first NavState (default: forever)");
  app.add_option("--clock-jumps", o.clock_jumps,
                 "'T:OFFSET,...' s: step the stamps by OFFSET from T on (e.g. 20:+30,40:-15)");
  app.add_option("--seed", f.seed, "of the fault draws")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fault_proxy: forwards NavState between two DDS domains through injected faults"};
  ProxyOptions options;
  process::add_process_flags(app, options.process);
  app.add_option("--to-domain", options.to_domain, "the guidance side's domain (0-232)")
      ->required();
  add_fault_flags(app, options);
  app.add_option("--summary", options.summary, "write the counts here as JSON at exit");
  CLI11_PARSE(app, argc, argv);
  process::install_stop_handlers();
  try {
    if (options.to_domain < 0 || options.to_domain > 232) {
      throw InputError("to-domain", "must be 0..232");
    }
    if (options.to_domain == options.process.domain) {
      throw InputError("to-domain", "must differ from --domain");
    }
    options.faults.clock_jumps = faults::parse_clock_jumps(options.clock_jumps);
    faults::validate(options.faults);
    Proxy proxy(options);
    proxy.run();
  } catch (const InputError& error) {
    std::fprintf(stderr, "fault_proxy: invalid input: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fault_proxy: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
