// The guidance-law interface: navigation in, a yaw-rate (or heading)
// reference and the line-following state out. No DDS, no I/O: the
// in-process simulator and the guidance_server process drive it alike.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mpcg/mpc/mpc_solver.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/path/line.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::guidance {

/// The vehicle's navigation solution at one sample.
struct Navigation {
  double t = 0.0;    ///< s
  double x = 0.0;    ///< m, earth frame
  double y = 0.0;    ///< m
  double psi = 0.0;  ///< rad, heading
  double u = 0.0;    ///< m/s, surge speed through the water
  double r = 0.0;    ///< rad/s, yaw rate
};

/// What the low-level controller is asked to track.
enum class ReferenceKind { kYawRate, kHeading };

/// How the solver did on one sample, in the MPC's own enums: one enum per
/// concept, carried as an enum through every layer above. mpc::SolverStatus
/// is the solve's outcome, mpc::ReferenceSource where the reference came
/// from; text is made only where it is written (log.csv, the summary:
/// mpc::to_string), and the guidance_server derives the reference's wire
/// status (msg::SolverStatus, which also carries its own session states)
/// from these two by a total switch. The law itself is guidance::LawKind,
/// which the wire uses as it is (msg::GuidanceLaw is an alias).
struct SolverReport {
  mpc::SolverStatus status = mpc::SolverStatus::kFailed;
  mpc::ReferenceSource source = mpc::ReferenceSource::kFallbackLaw;
};

struct GuidanceOutput {
  ReferenceKind kind = ReferenceKind::kYawRate;
  double r_ref = 0.0;        ///< rad/s (kYawRate), within the law's bound
  double heading_ref = 0.0;  ///< rad (kHeading)
  double surge_ref = 0.0;    ///< m/s
  std::size_t line = 0;      ///< index of the active line
  path::LineFrame frame;     ///< s, d, beta on the active line
  double d_int = 0.0;        ///< m s, integral of d since the line became active
  bool line_switched = false;
  bool mission_complete = false;
  /// The MPC's report; empty for a law without a solver (the baselines).
  std::optional<SolverReport> solver;
  int iterations = 0;
  double solve_ms = 0.0;
};

/// What a law carries from sample to sample that a restarted
/// guidance_server hands to the law it builds (its predecessor's state).
struct LawResume {
  std::size_t line = 0;                                ///< the active line the state is on
  double t = 0.0;                                      ///< s, the sample the state is from
  double d_int = 0.0;                                  ///< m s, on `line`
  std::optional<navigation::CurrentEstimate> current;  ///< if it estimated one
};

class GuidanceLaw {
 public:
  virtual ~GuidanceLaw() = default;
  /// One sample. Throws mpcg::InputError for non-finite navigation.
  virtual GuidanceOutput step(const Navigation& navigation) = 0;
  virtual std::string name() const = 0;
  /// The law's plan over its horizon from the last sample, as far as it has
  /// one (the MPC's last successful plan); empty for a law that plans nothing.
  virtual std::vector<mpc::PredictedPoint> prediction() const { return {}; }
  /// The water current the law estimates, if it runs an estimator (the MPC
  /// with LawSettings::current_estimator); read by the guidance_server.
  virtual std::optional<navigation::CurrentEstimate> current_estimate() const { return {}; }
  /// Before the first sample: go on from `state` where the law can (the MPC:
  /// d_int if its first sample is on state.line, and the current estimate).
  /// A law without such state ignores it.
  virtual void resume(const LawResume& state) { (void)state; }
};

/// A law that follows a mission's lines. The base owns the leg switching and
/// the line frame of every sample; a law turns that into one reference.
class LineFollowingLaw : public GuidanceLaw {
 public:
  GuidanceOutput step(const Navigation& navigation) final;
  const path::PathFollower& path() const { return path_; }

 protected:
  /// `surge_speed` (m/s, > 0) is the reference passed to the low-level controller.
  LineFollowingLaw(path::PathFollower path, double surge_speed);

  /// One sample's reference. `out` has the active line, its frame, the switch
  /// and completion flags and the surge reference; `dt` is the time since the
  /// previous sample on the same line or, across a smooth switch onto or off
  /// an arc, on the same path (empty on the first sample after a corner).
  virtual void step_on_line(const Navigation& navigation, std::optional<double> dt,
                            GuidanceOutput& out) = 0;

 private:
  path::PathFollower path_;
  double surge_speed_;
  double previous_t_ = 0.0;
  bool has_previous_ = false;
};

/// Throws mpcg::InputError naming the first non-finite field of `navigation`.
void validate(const Navigation& navigation);

}  // namespace mpcg::guidance
