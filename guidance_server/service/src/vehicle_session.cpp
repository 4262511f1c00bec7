#include "vehicle_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "mpcg/guidance/make_guidance.hpp"
#include "mpcg/guidance_service/resume.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::guidance_service {

namespace {

// The reference's wire status from the solver's report. msg::SolverStatus
// is its own concept, the status of a published reference: it also names
// what the session decides (kStaleNav, kIdle, kFailed), so it is not an alias
// of mpc::SolverStatus but is derived from mpc::SolverStatus and
// mpc::ReferenceSource here, by switches without a default: a new solver
// outcome or source is a -Wswitch warning until it is mapped.
msg::SolverStatus wire_status(const std::optional<guidance::SolverReport>& report) {
  if (!report) return msg::SolverStatus::kNotUsed;  // a baseline law
  switch (report->source) {
    case mpc::ReferenceSource::kPreviousPlan:
      return msg::SolverStatus::kFallbackShifted;
    case mpc::ReferenceSource::kFallbackLaw:
      return msg::SolverStatus::kFallbackSaturated;
    case mpc::ReferenceSource::kOptimal:
      break;
  }
  switch (report->status) {
    case mpc::SolverStatus::kSolved:
      return msg::SolverStatus::kOk;
    case mpc::SolverStatus::kSolvedAcceptable:
      return msg::SolverStatus::kAcceptable;
    case mpc::SolverStatus::kMaxIterations:
    case mpc::SolverStatus::kCpuTimeExceeded:
    case mpc::SolverStatus::kInfeasible:
    case mpc::SolverStatus::kFailed:
      break;  // not with kOptimal: the solver uses a plan only from a success
  }
  return msg::SolverStatus::kFailed;
}

bool is_fallback(msg::SolverStatus status) {
  return status == msg::SolverStatus::kFallbackShifted ||
         status == msg::SolverStatus::kFallbackSaturated || status == msg::SolverStatus::kFailed;
}

bool same_sample(const msg::NavState& a, const msg::NavState& b) {
  return a.seq == b.seq && a.stamp == b.stamp;
}

}  // namespace

CurrentProgress current_progress(const msg::CurrentEstimate& e) {
  return CurrentProgress{e.nu_x,
                         e.nu_y,
                         e.sigma_x * e.sigma_x,
                         e.sigma_y * e.sigma_y,
                         e.cov_xy,
                         static_cast<int>(e.samples)};
}

namespace {

/// A previous server's law state on `progress`'s segment; nothing if its
/// file held none (format 1: the leg only).
std::optional<guidance::LawResume> law_state(const VehicleProgress& progress) {
  if (progress.stamp == 0.0) return std::nullopt;
  guidance::LawResume state;
  state.line = progress.segment;
  state.t = progress.stamp;
  state.d_int = progress.d_int;
  if (progress.current) {
    const CurrentProgress& c = *progress.current;
    navigation::CurrentEstimate e;
    e.nu_x = c.nu_x;
    e.nu_y = c.nu_y;
    e.covariance << c.var_x, c.cov_xy, c.cov_xy, c.var_y;
    e.samples = c.samples;
    state.current = e;
  }
  return state;
}

}  // namespace

VehicleSession::VehicleSession(std::string vehicle_id, const GuidanceServiceOptions& options)
    : vehicle_id_(std::move(vehicle_id)),
      options_(options),
      estimator_(options.estimator_defaults),
      gate_(options.position_gate) {}

bool VehicleSession::set_mission(const msg::Mission& mission, path::Path path) {
  if (mission_ && *mission_ == mission) return false;
  // A different mission for a vehicle already on one starts from its first
  // line; the first one this server sees may be a resume after a restart.
  Start start = mission_ ? Start::kFirstLine : Start::kNearest;
  mission_ = mission;
  path_ = std::move(path);
  current_line_ = 0;
  complete_ = false;
  law_resume_.reset();
  last_stamp_ = last_d_int_ = start_stamp_ = 0.0;
  restart_guidance(start);
  if (resume_at_ && resume_at_->mission_id == mission.mission_id) {
    // A previous server's progress on this very mission: its segment, not
    // the nearest one.
    start_from(*resume_at_, resume_at_->from_peer ? "another server's reference" : "state file");
  }
  resume_at_.reset();  // only the first mission may be the one it was on
  spdlog::info("guidance: vehicle '{}': mission {} with {} segments (turn radius {} m) at {} m/s",
               vehicle_id_, mission.mission_id, path_->segments().size(), mission.turn_radius,
               mission.surge_speed);
  return true;
}

void VehicleSession::start_from(const VehicleProgress& progress, const char* source) {
  current_line_ = std::min(progress.segment, path_->segments().size() - 1);
  complete_ = progress.complete;
  law_resume_ = law_state(progress);
  start_stamp_ = progress.stamp;
  guessing_ = false;
  guessed_answers_.clear();
  restart_guidance(Start::kCurrent);
  spdlog::info("guidance: vehicle '{}': mission {} resumes on segment {}{} ({})", vehicle_id_,
               mission_->mission_id, current_line_, complete_ ? ", complete" : "", source);
}

bool VehicleSession::adopt(const VehicleProgress& peer, std::uint64_t seq) {
  if (answered()) return disagrees_with_guess(peer, seq);
  if (!mission_) {
    if (resume_at_ && resume_at_->stamp >= peer.stamp) return false;
    resume_at_ = peer;
    return true;
  }
  if (peer.mission_id != mission_->mission_id || peer.stamp <= start_stamp_) return false;
  start_from(peer, "another server's reference");
  return true;
}

// A session that guessed its segment (the nearest line) and answered its
// first samples hears another server's reference for one of those very
// samples, or, while it still guesses, for a sample newer than any it
// answered (that server answers faster), on another segment: that server
// knew where the vehicle was. Our own references, which our reader gets
// too, always agree with what we answered for their sample.
bool VehicleSession::disagrees_with_guess(const VehicleProgress& peer, std::uint64_t seq) {
  const auto ours = guessed_answers_.find(seq);
  std::optional<std::size_t> answered_segment;
  if (ours != guessed_answers_.end()) {
    answered_segment = ours->second;
  } else if (guessing_ && newest_seq_ && seq > *newest_seq_) {
    answered_segment = current_line_;
  }
  if (!answered_segment || *answered_segment == peer.segment) return false;
  if (peer.mission_id != mission_->mission_id) return false;
  start_from(peer, "another server's reference, in place of the nearest line");
  return true;
}

bool VehicleSession::set_config(
    const msg::GuidanceConfig& config, const mpc::MpcSettings& settings,
    const std::optional<navigation::CurrentEstimatorSettings>& estimator) {
  if (config_ && *config_ == config) return false;
  config_ = config;
  config_settings_ = settings;
  estimator_ = estimator;
  if (!estimator_) estimate_.reset();
  // Before the first sample the mission's own start rule still applies.
  restart_guidance(guidance_ ? Start::kCurrent : next_start_);
  spdlog::info(
      "guidance: vehicle '{}': configuration {} (Tp {} s, Nsteps {}, Kd {}, Kbeta {}, "
      "Kdint {}, tol {}, max_iter {}, budget {} s)",
      vehicle_id_, config.config_id, config.Tp, config.Nsteps, config.Kd, config.Kbeta,
      config.Kdint, config.tol, config.max_iter, config.max_solve_time);
  return true;
}

void VehicleSession::restart_guidance(Start start) {
  guidance_.reset();
  next_start_ = start;
  last_nav_.reset();  // a repeat must be answered by the new guidance
}

std::optional<VehicleProgress> VehicleSession::progress() const {
  if (!mission_) return std::nullopt;
  VehicleProgress p{vehicle_id_, mission_->mission_id, current_line_, complete_};
  p.stamp = last_stamp_;
  p.d_int = last_d_int_;
  if (estimate_ && estimate_->samples > 0) {
    p.current = current_progress(*estimate_);
  }
  return p;
}

double VehicleSession::sample_time() const {
  return config_settings_ ? config_settings_->Ts : options_.mpc_defaults.Ts;
}

bool VehicleSession::late(const msg::NavState& nav) const {
  // Once NavState has gone stale, an older seq is a restarted source (a
  // vehicle_sim started afresh at seq 0), however close to the newest one.
  return !stale_ && newest_seq_ && nav.seq < *newest_seq_ && *newest_seq_ - nav.seq <= kLateWindow;
}

// The guidance laws integrate over stamp differences (d_int, ILOS's y_int),
// so a stepped clock (NTP, a GPS time fix) would count a jump as time that
// passed: +60 s of d at once, or time going backwards. The seq counts
// samples whatever the clock does, so when the stamps disagree with it by
// more than stale_after, the step is taken as seq difference x Ts and the
// jump goes into an offset kept from then on. Stamps that agree (every
// sample of a lock-step run) pass unchanged.
double VehicleSession::guidance_time(const msg::NavState& nav) {
  const double stamp = nav.stamp.seconds();
  if (has_time_ && nav.seq > last_time_seq_) {
    const double expected = static_cast<double>(nav.seq - last_time_seq_) * sample_time();
    const double step = stamp + time_offset_ - last_time_;
    if (std::abs(step - expected) > options_.stale_after) {
      time_offset_ = last_time_ + expected - stamp;
      ++counters.clock_steps;
      counters.last_problem = "NavState clock stepped by " + std::to_string(step - expected) + " s";
      spdlog::warn(
          "guidance: vehicle '{}': NavState stamps stepped by {:+.3f} s between seq {} and {}: "
          "taken as {:.3f} s",
          vehicle_id_, step - expected, last_time_seq_, nav.seq, expected);
    }
  }
  has_time_ = true;
  last_time_ = stamp + time_offset_;
  last_time_seq_ = nav.seq;
  return last_time_;
}

double VehicleSession::r_max() const {
  return config_settings_ ? config_settings_->r_max : options_.mpc_defaults.r_max;
}

// With estimation on, the magnitude of the latest estimate (none yet: 0, so
// a mission sent before the first fix is judged on the surge alone); off,
// the configured |nu_hat|, the current the model is told about.
double VehicleSession::current_allowance() const {
  if (estimator_) return estimate_ ? std::hypot(estimate_->nu_x, estimate_->nu_y) : 0.0;
  return std::abs(config_settings_ ? config_settings_->nu_hat : options_.mpc_defaults.nu_hat);
}

void VehicleSession::record_estimate(const msg::NavState& nav) {
  const std::optional<navigation::CurrentEstimate> estimate = guidance_->current_estimate();
  if (!estimate) return;
  msg::CurrentEstimate out;
  out.vehicle_id = vehicle_id_;
  out.stamp = nav.stamp;
  out.seq = nav.seq;
  out.mission_id = mission_->mission_id;
  out.nu_x = estimate->nu_x;
  out.nu_y = estimate->nu_y;
  out.sigma_x = estimate->sigma_x;
  out.sigma_y = estimate->sigma_y;
  out.cov_xy = estimate->covariance(0, 1);
  out.valid = estimate->valid;
  out.samples = estimate->samples;
  estimate_ = out;
}

void VehicleSession::build_guidance(path::Point position) {
  mpc::MpcSettings settings = config_settings_ ? *config_settings_ : options_.mpc_defaults;
  settings.U = mission_->surge_speed;
  std::size_t start = 0;
  const bool nearest = next_start_ == Start::kNearest;
  if (nearest) start = nearest_segment(*path_, position);
  // Not the nearest line from the current one on: a lawnmower's next leg is
  // one spacing away, so a vehicle blown off its leg during an outage can be
  // nearer a later leg, and the last leg ends beside the first one's start,
  // which would complete the mission at once (tests/faults). The path
  // follower moves on from the current line by itself if the vehicle went
  // past its end.
  if (next_start_ == Start::kCurrent) start = current_line_;
  guidance::LawSettings law;
  law.kind = mission_->guidance_law;
  law.mpc = settings;
  law.current_estimator = estimator_;
  guidance_ = guidance::make_guidance(law, follower_from(*path_, mission_->switch_distance, start),
                                      mission_->surge_speed);
  if (law_resume_) {
    guidance_->resume(*law_resume_);
    law_resume_.reset();
  }
  current_line_ = start;
  // The nearest line is a new guess, a mission's first line is none; a
  // restart on the current line (NavState back after a silence) keeps a
  // guessed segment a guess.
  if (nearest || next_start_ == Start::kFirstLine) {
    guessed_answers_.clear();
    guessing_ = nearest;
  }
  if (nearest && start > 0) {
    spdlog::info(
        "guidance: vehicle '{}': resuming on segment {} of {} (nearest to ({:.2f}, {:.2f}))",
        vehicle_id_, start, path_->segments().size(), position.x, position.y);
  }
}

msg::YawRateReference VehicleSession::safe_reference(const msg::NavState& nav,
                                                     msg::SolverStatus status) const {
  msg::YawRateReference ref;
  ref.vehicle_id = vehicle_id_;
  ref.stamp = nav.stamp;
  ref.seq = nav.seq;
  ref.mission_id = mission_ ? mission_->mission_id : 0;
  ref.r_ref = 0.0;
  // Stale navigation keeps the surge so the vehicle keeps steerage; a
  // finished mission stops it.
  ref.u_ref = status == msg::SolverStatus::kIdle ? 0.0 : mission_->surge_speed;
  ref.active_line = static_cast<std::int32_t>(current_line_);
  ref.mission_complete = complete_;
  ref.solver_status = status;
  return ref;
}

// The time the vehicle had to move: the stamps' difference, but at most 4
// sample times per seq, so a clock stepped forward does not widen the reach.
std::optional<std::string> VehicleSession::implausible(const msg::NavState& nav) {
  if (last_judged_ && same_sample(*last_judged_, nav)) return std::nullopt;  // a repeat
  double dt = 0.0;
  if (last_judged_ && nav.seq < last_judged_->seq) {
    gate_.reset();  // a restarted source (late samples were dropped before this)
  } else if (last_judged_) {
    const double by_seq = 4.0 * sample_time() * static_cast<double>(nav.seq - last_judged_->seq);
    dt = std::clamp(nav.stamp.seconds() - last_judged_->stamp.seconds(), 0.0, by_seq);
  }
  last_judged_ = nav;
  switch (gate_.judge(nav.x, nav.y, dt)) {
    case navigation::PositionGate::Verdict::kAccepted:
      return std::nullopt;
    case navigation::PositionGate::Verdict::kMoved:
      spdlog::warn(
          "guidance: vehicle '{}': NavState {} confirms a move of {:.1f} m: guidance restarts "
          "there on its current line",
          vehicle_id_, nav.seq, gate_.last_distance());
      restart_guidance(Start::kCurrent);
      return std::nullopt;
    case navigation::PositionGate::Verdict::kRefused:
      break;
  }
  char reason[200];
  std::snprintf(reason, sizeof reason,
                "NavState.x, NavState.y: %.1f m from the last accepted position, beyond the "
                "%.1f m the vehicle can have moved (max ground speed %.3g m/s, tolerance %.3g m)",
                gate_.last_distance(), gate_.last_reach(), options_.position_gate.max_speed,
                options_.position_gate.tolerance);
  return std::string(reason);
}

double VehicleSession::silence(double now) {
  if (!heard_at_) heard_at_ = now;
  return now - *heard_at_;
}

msg::YawRateReference VehicleSession::answer(const msg::NavState& nav, double now) {
  heard_at_ = now;
  if (last_nav_ && same_sample(*last_nav_, nav)) {
    // A lock-step repeat: the vehicle is alive, waiting for its command.
    last_nav_time_ = now;
    return last_reference_;
  }
  if (newest_seq_ && nav.seq < *newest_seq_) {
    spdlog::warn(
        "guidance: vehicle '{}': NavState seq went back from {} to {}: the source "
        "restarted, guidance restarts from the vehicle's position",
        vehicle_id_, *newest_seq_, nav.seq);
    restart_guidance(Start::kNearest);
    has_time_ = false;  // a new source, a new clock
    time_offset_ = 0.0;
  }
  newest_seq_ = nav.seq;
  if (stale_) {
    spdlog::info("guidance: vehicle '{}': NavState is back", vehicle_id_);
    stale_ = false;
    restart_guidance(Start::kCurrent);
  }
  last_nav_time_ = now;
  msg::YawRateReference ref =
      complete_ ? safe_reference(nav, msg::SolverStatus::kIdle) : solve(nav);
  last_nav_ = nav;
  last_reference_ = ref;
  ++counters.published;
  if (guessing_) {
    guessed_answers_[nav.seq] = current_line_;
    guessing_ = guessed_answers_.size() < kGuessWindow;
  }
  return ref;
}

msg::YawRateReference VehicleSession::solve(const msg::NavState& nav) {
  try {
    if (!guidance_) build_guidance({nav.x, nav.y});
    const guidance::GuidanceOutput out =
        guidance_->step({guidance_time(nav), nav.x, nav.y, nav.psi, nav.u, nav.r});
    current_line_ = out.line;
    complete_ = out.mission_complete;
    last_stamp_ = nav.stamp.seconds();
    last_d_int_ = out.d_int;
    record_estimate(nav);
    if (complete_) {
      spdlog::info("guidance: vehicle '{}': mission {} complete", vehicle_id_,
                   mission_->mission_id);
      return safe_reference(nav, msg::SolverStatus::kIdle);
    }
    msg::YawRateReference ref = safe_reference(nav, wire_status(out.solver));
    const double bound = r_max();
    // The MPC never leaves its bound; the clamp guards the contract anyway.
    ref.r_ref = std::clamp(out.r_ref, -bound, bound);
    ref.u_ref = out.surge_ref;
    ref.guidance_law = mission_->guidance_law;
    ref.psi_ref = out.heading_ref;  // what a heading law asks the low-level controller for
    ref.d = out.frame.d;
    ref.beta = out.frame.beta;
    ref.d_int = out.d_int;
    ref.iterations = out.iterations;
    ref.solve_time = out.solve_ms * 1e-3;
    for (const mpc::PredictedPoint& point : guidance_->prediction()) {
      if (ref.horizon.size() == msg::kMaxHorizonPoints) break;
      ref.horizon.push_back({point.t, point.state.d, point.state.beta, point.r});
    }
    failing_ = is_fallback(ref.solver_status);
    if (failing_) {
      ++counters.solver_failures;
      counters.last_problem = std::string("solver fell back: ") + msg::to_string(ref.solver_status);
    }
    return ref;
  } catch (const std::exception& error) {
    // Nothing usable came out: command the safe reference and start afresh.
    spdlog::error("guidance: vehicle '{}': guidance failed: {}", vehicle_id_, error.what());
    ++counters.solver_failures;
    counters.last_problem = std::string("guidance failed: ") + error.what();
    failing_ = true;
    restart_guidance(Start::kCurrent);
    return safe_reference(nav, msg::SolverStatus::kFailed);
  }
}

std::optional<msg::YawRateReference> VehicleSession::stale_reference(double now) {
  if (!options_.detect_stale || !mission_ || !last_nav_ || complete_) return std::nullopt;
  if (now - last_nav_time_ <= options_.stale_after) return std::nullopt;
  if (!stale_) {
    stale_ = true;
    ++counters.deadline_misses;
    counters.last_problem = "NavState stale";
    spdlog::warn("guidance: vehicle '{}': no NavState for {:.2f} s: safe reference (r_ref = 0)",
                 vehicle_id_, now - last_nav_time_);
  }
  ++counters.published;
  return safe_reference(*last_nav_, msg::SolverStatus::kStaleNav);
}

}  // namespace mpcg::guidance_service
