#include "fault_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "mpcg/common/angles.hpp"
#include "mpcg/common/input_error.hpp"
#include "mpcg/guidance_service/guidance_service.hpp"
#include "mpcg/low_level/low_level_service.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/vehicle_service/vehicle_simulator.hpp"

namespace mpcg::faults {

namespace {

// Real-time stamps are Unix time; start the run at a plausible one so a
// backward clock jump never makes a stamp negative.
constexpr double kEpoch = 1.7e9;

msg::Mission mission_of(const FaultLoopOptions& o) {
  msg::Mission mission;
  mission.vehicle_id = o.vehicle_id;
  mission.mission_id = 1;
  for (const path::Point& p : o.scenario.waypoints) mission.waypoints.push_back({p.x, p.y});
  mission.surge_speed = o.scenario.U;
  mission.switch_distance = o.scenario.switch_distance;
  return mission;
}

guidance_service::GuidanceServiceOptions guidance_options(const FaultLoopOptions& o) {
  guidance_service::GuidanceServiceOptions s;
  s.mpc_defaults = scenarios::effective_mpc(o.scenario);
  s.stale_after = o.stale_after;
  s.detect_stale = true;  // the real-time server
  return s;
}

low_level::LowLevelServiceOptions low_level_options(const FaultLoopOptions& o) {
  low_level::LowLevelServiceOptions s;
  s.actuation = o.scenario.vehicle == scenarios::VehicleKind::kDynamic
                    ? vehicle::ActuationKind::kForceAndTorque
                    : vehicle::ActuationKind::kSpeedAndYawRate;
  s.gains = o.scenario.low_level;
  s.model = o.scenario.dynamics;
  s.ts = o.scenario.Ts;
  s.stale_after = o.stale_after;
  s.r_max = o.scenario.r_max;
  return s;
}

/// The loop's state: the three services, the channel and what is recorded.
class FaultLoop {
 public:
  explicit FaultLoop(const FaultLoopOptions& o)
      : o_(o),
        lines_(path::lines_from_waypoints(o.scenario.waypoints)),
        sim_(o.scenario, o.vehicle_id, false),
        channel_(o.faults),
        guidance_(guidance_options(o)),
        low_level_(low_level_options(o)) {
    if (!guidance_.on_mission(mission_of(o))) {
      throw InputError("scenario.waypoints", guidance_.counters().last_problem);
    }
    result_.r_max = o.scenario.r_max;
  }

  FaultLoopResult run() {
    const double ts = o_.scenario.Ts;
    const auto last = static_cast<std::uint64_t>(std::floor(o_.scenario.duration / ts + 1e-9));
    const auto ticks = static_cast<int>(std::lround(ts / o_.tick));
    for (std::uint64_t k = 0; k <= last && !result_.mission_complete; ++k) {
      const double t = static_cast<double>(k) * ts;
      record_sample(t);
      const msg::NavState nav = sim_.nav_state(msg::Time::from_seconds(kEpoch + t));
      low_level_.on_nav_state(nav, t);  // the controller's own, clean measurement
      channel_.send(nav, t);
      for (int i = 0; i < ticks && !result_.mission_complete; ++i) {
        const double now = t + i * o_.tick;
        for (const msg::NavState& m : channel_.receive(now)) {
          if (auto ref = guidance_.on_nav_state(m, now)) take(*ref, now);
        }
        if (i == ticks / 2) tick_services(now);
      }
      // Simulated time throughout: the vehicle's command timeout counts on it.
      sim_.step(t + (ticks - 1) * o_.tick);
    }
    finish();
    return result_;
  }

 private:
  // The server's and the controller's Ts timers.
  void tick_services(double now) {
    for (const msg::YawRateReference& ref : guidance_.stale_references(now)) {
      ++result_.stale_references;
      take(ref, now);
    }
    for (const msg::ActuatorCommand& command : low_level_.poll(now)) apply(command, now);
  }

  void take(const msg::YawRateReference& ref, double now) {
    ++result_.references;
    const double magnitude = std::abs(ref.r_ref);
    result_.max_abs_r_ref = std::max(result_.max_abs_r_ref, magnitude);
    if (!(magnitude <= result_.r_max)) ++result_.out_of_bound;
    if (ref.active_line >= 0) line_ = static_cast<std::size_t>(ref.active_line);
    r_ref_ = ref.r_ref;
    if (ref.mission_complete && !result_.mission_complete) {
      result_.mission_complete = true;
      result_.completed_at = now;
    }
    if (auto command = low_level_.on_reference(ref, now)) apply(*command, now);
  }

  void apply(const msg::ActuatorCommand& command, double now) {
    result_.max_abs_command = std::max(result_.max_abs_command, std::abs(command.yaw_rate));
    sim_.apply(command, now);
  }

  void record_sample(double t) {
    const vehicle::VehicleState& s = sim_.state();
    const path::Line& line = lines_.at(std::min(line_, lines_.size() - 1));
    const double d = line.frame({s.x, s.y}, s.psi).d;
    result_.samples.push_back({t, s.x, s.y, static_cast<int>(line_), d, r_ref_});
    if (t >= o_.faults.start && t < o_.faults.stop) {
      result_.max_abs_d_during_faults = std::max(result_.max_abs_d_during_faults, std::abs(d));
    }
  }

  void finish() {
    result_.faults = channel_.counts();
    result_.guidance = guidance_.counters();
    result_.low_level = low_level_.counters();
    result_.recovery_time = recovery_time();
  }

  // The first time after the faults from which |d| stays below the threshold
  // for recovered_for s (or to the end of the run), minus the faults' end.
  double recovery_time() const {
    const std::vector<LoopSample>& samples = result_.samples;
    const double stop = std::isfinite(o_.faults.stop) ? o_.faults.stop : o_.faults.start;
    std::size_t since = samples.size();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples[i].t < stop) continue;
      if (std::abs(samples[i].d) >= o_.recovered_within) {
        since = samples.size();
        continue;
      }
      if (since == samples.size()) since = i;
      if (samples[i].t - samples[since].t >= o_.recovered_for) break;
    }
    if (since == samples.size()) return std::numeric_limits<double>::quiet_NaN();
    const bool held =
        samples.back().t - samples[since].t >= o_.recovered_for || result_.mission_complete;
    return held ? samples[since].t - stop : std::numeric_limits<double>::quiet_NaN();
  }

  const FaultLoopOptions& o_;
  std::vector<path::Line> lines_;
  vehicle_service::VehicleSimulator sim_;
  FaultChannel<msg::NavState> channel_;
  guidance_service::GuidanceService guidance_;
  low_level::LowLevelService low_level_;
  std::size_t line_ = 0;
  double r_ref_ = 0.0;
  FaultLoopResult result_;
};

}  // namespace

FaultLoopResult run_fault_loop(const FaultLoopOptions& options) {
  require_positive("tick", options.tick);
  require_positive("stale_after", options.stale_after);
  require_positive("recovered_within", options.recovered_within);
  require_non_negative("recovered_for", options.recovered_for);
  if (options.tick > options.scenario.Ts) throw InputError("tick", "must be <= Ts");
  FaultLoop loop(options);
  return loop.run();
}

void write_samples_csv(const std::string& file, const FaultLoopResult& result) {
  std::ofstream out(file);
  if (!out) throw InputError("file", "cannot write '" + file + "'");
  out << "t,x,y,line,d,r_ref\n";
  for (const LoopSample& s : result.samples) {
    out << s.t << ',' << s.x << ',' << s.y << ',' << s.line << ',' << s.d << ',' << s.r_ref << '\n';
  }
}

std::string summary_line(const FaultLoopResult& r) {
  char text[640];
  std::snprintf(text, sizeof text,
                "%s; references %llu (%llu stale-nav), max |r_ref| %.3f deg/s of %.3f, "
                "%llu out of bound; guidance dropped %llu late, %llu clock steps, went stale %llu "
                "times; mission %s at %.1f s; "
                "max |d| during faults %.2f m; recovered %.1f s after the faults",
                to_string(r.faults).c_str(), static_cast<unsigned long long>(r.references),
                static_cast<unsigned long long>(r.stale_references), rad_to_deg(r.max_abs_r_ref),
                rad_to_deg(r.r_max), static_cast<unsigned long long>(r.out_of_bound),
                static_cast<unsigned long long>(r.guidance.late),
                static_cast<unsigned long long>(r.guidance.clock_steps),
                static_cast<unsigned long long>(r.guidance.deadline_misses),
                r.mission_complete ? "complete" : "NOT complete", r.completed_at,
                r.max_abs_d_during_faults, r.recovery_time);
  return text;
}

}  // namespace mpcg::faults
