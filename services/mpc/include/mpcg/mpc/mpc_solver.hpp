// The line-following MPC: one Ipopt solve per sample, warm-started from the
// shifted previous solution, with a fallback that never leaves the bound.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/mpc/transcription.hpp"

namespace mpcg::mpc {

enum class SolverStatus {
  kSolved,            ///< converged to "tol"
  kSolvedAcceptable,  ///< converged to "acceptable_tol"
  kMaxIterations,
  kCpuTimeExceeded,  ///< over the wall-time budget (max_solve_time)
  kInfeasible,
  kFailed,  ///< any other Ipopt outcome (restoration failure, numerical trouble, ...)
};

const char* to_string(SolverStatus status);
inline bool succeeded(SolverStatus status) {
  return status == SolverStatus::kSolved || status == SolverStatus::kSolvedAcceptable;
}

/// Where the reference came from.
enum class ReferenceSource {
  kOptimal,       ///< the first control of this sample's solution
  kPreviousPlan,  ///< solve failed: the last good plan, shifted to now
  kFallbackLaw,   ///< solve failed and no plan: a saturated line-of-sight law
};

const char* to_string(ReferenceSource source);

struct PredictedPoint {
  double t = 0.0;  ///< s from now
  ModelState state;
  double r = 0.0;  ///< rad/s
};

struct MpcSolution {
  double r_ref = 0.0;  ///< rad/s, always within [-r_max, r_max]
  SolverStatus status = SolverStatus::kFailed;
  ReferenceSource source = ReferenceSource::kFallbackLaw;
  int iterations = 0;
  double solve_ms = 0.0;  ///< wall time of the whole solve() call
  double cost = 0.0;      ///< objective of the returned solution (eq. 7)
};

class MpcNlp;  // the Ipopt TNLP, an implementation detail

class MpcSolver {
 public:
  /// Validates `settings` (mpcg::InputError naming the field) and sets Ipopt up once.
  explicit MpcSolver(const MpcSettings& settings);
  ~MpcSolver();
  MpcSolver(const MpcSolver&) = delete;
  MpcSolver& operator=(const MpcSolver&) = delete;

  /// Solves from the measured state. With settings.path_model the prediction
  /// runs through `preview`, the curvature ahead (ignored without it).
  /// Throws mpcg::InputError for a non-finite state ("state.d", "state.beta",
  /// "state.d_int") or a bad preview ("preview.curvature[3]", ...).
  MpcSolution solve(const ModelState& state, const PathPreview& preview = {});

  /// Forgets the previous solution (e.g. after a switch to a new line); the
  /// next solve starts from a roll-out of the fallback law.
  void reset();

  /// The last successful plan sampled every `dt` s over the horizon (empty
  /// before the first success).
  std::vector<PredictedPoint> predicted_horizon(double dt) const;

  const MpcSettings& settings() const { return transcription_.settings(); }
  const Transcription& transcription() const { return transcription_; }

  /// The saturated line-of-sight law used for guesses and as last resort
  /// (along a path with the path's yaw rate added: Transcription::path_yaw_rate).
  double fallback_law(const ModelState& state) const;

 private:
  void prepare_guess(const ModelState& state);
  MpcSolution fall_back(const ModelState& state, MpcSolution solution) const;

  Transcription transcription_;
  struct IpoptState;  // the NLP and the Ipopt applications
  std::unique_ptr<IpoptState> ipopt_;
  // The last good plan and how old it is, s.
  std::vector<double> plan_;
  ModelState plan_initial_;
  double plan_age_ = 0.0;
  bool has_plan_ = false;
  bool warm_ = false;  // the NLP holds a solution to start from
};

}  // namespace mpcg::mpc
