// The one place that turns a law's settings into a guidance law: the
// in-process simulator and the guidance service build their laws here, so a
// law (and its parameters) means the same in both.
#pragma once

#include <memory>
#include <optional>

#include "mpcg/guidance/guidance_law.hpp"
#include "mpcg/guidance/guidance_settings.hpp"
#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/navigation/current_estimator.hpp"
#include "mpcg/path/path_follower.hpp"

namespace mpcg::guidance {

/// Everything a law may need; each law reads its own part.
struct LawSettings {
  LawKind kind = LawKind::kMpc;
  mpc::MpcSettings mpc;  ///< its U should equal the surge speed
  LcfParameters lcf;
  IlosParameters ilos;  ///< LOS uses its lookahead with sigma = 0
  /// The MPC estimates the current from its navigation and predicts with it
  /// (empty: it uses mpc.nu_hat).
  std::optional<navigation::CurrentEstimatorSettings> current_estimator;
};

/// The law `settings.kind` on `path`, asking the low-level controller for
/// `surge_speed`. Throws mpcg::InputError for invalid parameters.
std::unique_ptr<GuidanceLaw> make_guidance(const LawSettings& settings, path::PathFollower path,
                                           double surge_speed);

}  // namespace mpcg::guidance
