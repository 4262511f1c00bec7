// The guidance-law interface: navigation in, a yaw-rate (or heading)
// reference and the line-following state out. No DDS, no I/O: the
// in-process simulator and the guidance_server process drive it alike.
#pragma once

#include <cstddef>
#include <string>

#include "mpcg/path/line.hpp"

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
  // Solver report (MPC only; others report "none").
  std::string solver_status = "none";
  std::string reference_source = "law";
  int iterations = 0;
  double solve_ms = 0.0;
};

class GuidanceLaw {
 public:
  virtual ~GuidanceLaw() = default;
  /// One sample. Throws mpcg::InputError for non-finite navigation.
  virtual GuidanceOutput step(const Navigation& navigation) = 0;
  virtual std::string name() const = 0;
};

/// Throws mpcg::InputError naming the first non-finite field of `navigation`.
void validate(const Navigation& navigation);

}  // namespace mpcg::guidance
