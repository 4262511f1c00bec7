// Which guidance law flies a mission, and the baselines' parameters: plain
// settings, no solver, so that scenarios and processes that never run a law
// (vehicle_sim, low_level_controller) can read and check them.
#pragma once

#include <cstdint>
#include <string>

#include "mpcg/common/angles.hpp"

namespace mpcg::guidance {

/// The guidance law: the MPC (yaw-rate reference), or a heading baseline
/// (docs/baselines.md), for which the low-level controller runs in heading
/// mode. LOS is ILOS with sigma = 0.
enum class LawKind : std::uint32_t { kMpc, kLcf, kIlos, kLos };

struct LcfParameters {
  double approach_angle = deg_to_rad(45.0);  ///< theta_a, rad, in (0, pi/2]
  double k_delta = 0.5;                      ///< 1/m, slope of the approach angle at y1 = 0
  double k_target = 0.5;                     ///< 1/s, k1 of the virtual target's speed law
};

struct IlosParameters {
  double lookahead = 2.0;  ///< Delta, m
  double sigma = 0.1;      ///< m/s, integral gain; 0: plain LOS
};

/// Throw mpcg::InputError naming the field ("lcf-approach-angle-deg", ...).
void validate(const LcfParameters& parameters);
void validate(const IlosParameters& parameters);

/// "mpc" | "lcf" | "ilos" | "los".
const char* to_string(LawKind kind);
/// The inverse of to_string; throws mpcg::InputError naming `field`.
LawKind parse_law(const std::string& text, const std::string& field = "guidance");

}  // namespace mpcg::guidance
