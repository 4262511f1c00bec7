#include "mpcg/mpc/mpc_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>

#include "mpc_nlp.hpp"
#include "mpcg/common/input_error.hpp"
#include "quiet_cpu_timers.hpp"

namespace mpcg::mpc {

const char* to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::kSolved:
      return "solved";
    case SolverStatus::kSolvedAcceptable:
      return "acceptable";
    case SolverStatus::kMaxIterations:
      return "max_iterations";
    case SolverStatus::kCpuTimeExceeded:
      return "time_exceeded";
    case SolverStatus::kInfeasible:
      return "infeasible";
    case SolverStatus::kFailed:
      return "failed";
  }
  return "failed";
}

const char* to_string(ReferenceSource source) {
  switch (source) {
    case ReferenceSource::kOptimal:
      return "optimal";
    case ReferenceSource::kPreviousPlan:
      return "previous_plan";
    case ReferenceSource::kFallbackLaw:
      return "fallback_law";
  }
  return "fallback_law";
}

namespace {

SolverStatus from_ipopt(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolverStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolverStatus::kSolvedAcceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolverStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::User_Requested_Stop:  // our wall-time budget, see MpcNlp
      return SolverStatus::kCpuTimeExceeded;
    case Ipopt::Infeasible_Problem_Detected:
      return SolverStatus::kInfeasible;
    default:
      return SolverStatus::kFailed;
  }
}

// Sets one Ipopt option given as text, by the type Ipopt registered for it;
// false for an unknown name, a value of the wrong form or out of range.
// (Trying every setter in turn would throw std::invalid_argument from
// std::stod for a non-numeric value, and Ipopt prints each type mismatch.)
bool set_option(Ipopt::IpoptApplication& app, Ipopt::OptionsList& options, const std::string& name,
                const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(option)) return false;
  char* end = nullptr;
  switch (option->Type()) {
    case Ipopt::OT_String:
      return options.SetStringValue(name, value, true, true);
    case Ipopt::OT_Number: {
      const double number = std::strtod(value.c_str(), &end);
      return end != value.c_str() && *end == '\0' &&
             options.SetNumericValue(name, number, true, true);
    }
    case Ipopt::OT_Integer: {
      errno = 0;
      const long integer = std::strtol(value.c_str(), &end, 10);
      return end != value.c_str() && *end == '\0' && errno == 0 && integer >= INT_MIN &&
             integer <= INT_MAX &&
             options.SetIntegerValue(name, static_cast<int>(integer), true, true);
    }
    default:
      return false;
  }
}

// One Ipopt application with its options; the first solve builds Ipopt's
// algorithm objects, every later one re-uses them (ReOptimizeTNLP) and skips
// re-reading the problem structure (warm_start_same_structure). Ipopt 3.11's
// MUMPS interface still redoes its symbolic analysis on every solve.
class IpoptRunner {
 public:
  IpoptRunner(const MpcSettings& settings, bool constant_derivatives, bool warm_start)
      : app_(IpoptApplicationFactory()) {
    Ipopt::OptionsList& options = *app_->Options();
    options.SetIntegerValue("print_level", settings.ipopt.print_level);
    options.SetStringValue("sb", "yes");
    options.SetNumericValue("tol", settings.ipopt.tol);
    options.SetNumericValue("acceptable_tol", settings.ipopt.acceptable_tol);
    options.SetIntegerValue("max_iter", settings.ipopt.max_iter);
    options.SetStringValue("mu_strategy", "monotone");
    // MUMPS has a large fixed cost per call at this size (mostly its
    // save/restore bookkeeping; profile in docs/mpc.md), so every call saved
    // counts: no mandatory iterative-refinement solve per step.
    options.SetIntegerValue("min_refinement_steps", 0);
    // MUMPS's default workspace of 1000 % extra is touched on every call, and
    // its scaling passes cost more than they bring on these well-scaled
    // KKT systems (measured: docs/mpc.md).
    options.SetIntegerValue("mumps_mem_percent", 5);
    options.SetIntegerValue("mumps_permuting_scaling", 0);
    options.SetIntegerValue("mumps_scaling", 0);
    if (constant_derivatives) {
      // The linear model is a QP: Ipopt evaluates the derivatives once.
      options.SetStringValue("jac_c_constant", "yes");
      options.SetStringValue("jac_d_constant", "yes");
      options.SetStringValue("hessian_constant", "yes");
    }
    if (warm_start) {
      // Start near the previous optimum: small barrier parameter, duals kept,
      // and only a tiny push away from the bounds.
      options.SetStringValue("warm_start_init_point", "yes");
      // mu_init this small lets a solve that starts at the shifted optimum
      // finish in one or two iterations (docs/mpc.md compares the values).
      options.SetNumericValue("mu_init", 1e-8);
      options.SetNumericValue("warm_start_bound_push", 1e-6);
      options.SetNumericValue("warm_start_bound_frac", 1e-6);
      options.SetNumericValue("warm_start_slack_bound_push", 1e-6);
      options.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
      options.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    }
    for (const auto& [name, value] : settings.ipopt.extra) {
      if (!set_option(*app_, options, name, value)) {
        throw InputError("ipopt." + name, "not accepted by Ipopt: '" + value + "'");
      }
    }
    if (app_->Initialize() != Ipopt::Solve_Succeeded) {
      throw InputError("ipopt", "Ipopt rejected the options");
    }
  }

  SolverStatus run(const Ipopt::SmartPtr<MpcNlp>& nlp, int& iterations) {
    Ipopt::ApplicationReturnStatus status;
    if (!started_) {
      status = app_->OptimizeTNLP(nlp);
      started_ = true;
      app_->Options()->SetStringValue("warm_start_same_structure", "yes");
    } else {
      status = app_->ReOptimizeTNLP(nlp);
    }
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app_->Statistics();
    iterations = Ipopt::IsValid(statistics) ? statistics->IterationCount() : 0;
    return from_ipopt(status);
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  bool started_ = false;
};

}  // namespace

struct MpcSolver::IpoptState {
  Ipopt::SmartPtr<MpcNlp> nlp;
  IpoptRunner cold;
  IpoptRunner warm;
};

MpcSolver::MpcSolver(const MpcSettings& settings) : transcription_((validate(settings), settings)) {
  const bool constant = transcription_.has_constant_derivatives();
  ipopt_ = std::make_unique<IpoptState>(IpoptState{new MpcNlp(transcription_),
                                                   IpoptRunner(settings, constant, false),
                                                   IpoptRunner(settings, constant, true)});
  plan_.assign(transcription_.variable_count(), 0.0);
}

MpcSolver::~MpcSolver() = default;

void MpcSolver::reset() {
  warm_ = false;
  has_plan_ = false;
}

double MpcSolver::fallback_law(const ModelState& state) const {
  // Line of sight with a look-ahead of a few seconds of travel, turning at
  // the bounded rate. No wrapping: the model's beta lives in [-pi, pi], so a
  // vehicle at beta = +pi turns towards smaller beta, as the MPC would.
  const MpcSettings& s = settings();
  const double lookahead = std::max(1.0, 4.0 * s.U);
  const double desired_beta = -std::atan(state.d / lookahead);
  constexpr double kTurnTime = 1.0;  // s to remove the heading error at the unsaturated rate
  return std::clamp(-(state.beta - desired_beta) / kTurnTime, -s.r_max, s.r_max);
}

void MpcSolver::prepare_guess(const ModelState& state) {
  std::vector<double>& z = ipopt_->nlp->primal();
  if (warm_) {
    const std::vector<double> previous = z;
    transcription_.shifted_guess(previous.data(), ipopt_->nlp->initial_state(), settings().Ts,
                                 z.data());
  } else {
    transcription_.rollout_guess(
        state, [this](const ModelState& x) { return fallback_law(x); }, z.data());
    ipopt_->nlp->clear_duals();
  }
  ipopt_->nlp->set_initial_state(state);
}

MpcSolution MpcSolver::solve(const ModelState& state, const PathPreview& preview) {
  require_finite("state.d", state.d);
  require_finite("state.beta", state.beta);
  require_finite("state.d_int", state.d_int);
  validate(preview);
  if (settings().path_model) transcription_.set_preview(preview);
  const auto start = std::chrono::steady_clock::now();
  plan_age_ += settings().Ts;

  const bool warm = warm_ && settings().ipopt.warm_start;
  warm_ = warm;
  prepare_guess(state);
  ipopt_->nlp->start_clock(settings().ipopt.max_solve_time);
  MpcSolution solution;
  {
    const detail::QuietCpuTimers quiet;  // Ipopt's own CPU timers: see quiet_cpu_timers.hpp
    solution.status = (warm ? ipopt_->warm : ipopt_->cold).run(ipopt_->nlp, solution.iterations);
  }

  const std::vector<double>& z = ipopt_->nlp->primal();
  const double first_control = z[transcription_.control_index(0)];
  if (succeeded(solution.status) && std::isfinite(first_control)) {
    solution.r_ref = std::clamp(first_control, -settings().r_max, settings().r_max);
    solution.source = ReferenceSource::kOptimal;
    solution.cost = ipopt_->nlp->objective_value();
    plan_ = z;
    plan_initial_ = state;
    plan_age_ = 0.0;
    has_plan_ = true;
    warm_ = true;
  } else {
    solution = fall_back(state, solution);
    warm_ = false;  // the iterate is not a trustworthy start
  }
  solution.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

MpcSolution MpcSolver::fall_back(const ModelState& state, MpcSolution solution) const {
  if (has_plan_ && plan_age_ < settings().Tp) {
    solution.r_ref = transcription_.control_at(plan_.data(), plan_age_);
    solution.source = ReferenceSource::kPreviousPlan;
  } else {
    solution.r_ref = fallback_law(state);
    if (settings().path_model) solution.r_ref += transcription_.path_yaw_rate(0.0);
    solution.source = ReferenceSource::kFallbackLaw;
  }
  solution.r_ref = std::clamp(solution.r_ref, -settings().r_max, settings().r_max);
  return solution;
}

std::vector<PredictedPoint> MpcSolver::predicted_horizon(double dt) const {
  std::vector<PredictedPoint> points;
  if (!has_plan_ || dt <= 0.0) return points;
  const double remaining = settings().Tp - plan_age_;
  if (remaining < 0.0) return points;
  // Counted, not stepped until t passes the end: a step too small to move t
  // (1e-301 from a 1e-300 s horizon) would loop for ever. Within the ranges
  // there are about Nsteps + 1 points; the cap only guards a caller's dt.
  constexpr double kMaxPoints = 100000.0;
  const double count = std::min(std::floor((remaining + 1e-9) / dt) + 1.0, kMaxPoints);
  points.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < static_cast<int>(count); ++i) {
    const double t = i * dt;
    const double plan_time = t + plan_age_;
    points.push_back({t, transcription_.state_at(plan_.data(), plan_initial_, plan_time),
                      transcription_.control_at(plan_.data(), plan_time)});
  }
  return points;
}

}  // namespace mpcg::mpc
