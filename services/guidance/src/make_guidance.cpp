#include "mpcg/guidance/make_guidance.hpp"

#include "mpcg/guidance/baseline_guidance.hpp"
#include "mpcg/guidance/mpc_guidance.hpp"

namespace mpcg::guidance {

std::unique_ptr<GuidanceLaw> make_guidance(const LawSettings& settings, path::PathFollower path,
                                           double surge_speed) {
  switch (settings.kind) {
    case LawKind::kLcf:
      return std::make_unique<LcfGuidance>(settings.lcf, std::move(path), surge_speed);
    case LawKind::kIlos:
      return std::make_unique<IlosGuidance>(settings.ilos, std::move(path), surge_speed);
    case LawKind::kLos: {
      IlosParameters los = settings.ilos;
      los.sigma = 0.0;
      return std::make_unique<IlosGuidance>(los, std::move(path), surge_speed);
    }
    case LawKind::kMpc:
      break;
  }
  return std::make_unique<MpcGuidance>(settings.mpc, std::move(path), surge_speed,
                                       settings.current_estimator);
}

}  // namespace mpcg::guidance
