#include "mpcg/guidance/guidance_settings.hpp"

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

void validate(const LcfParameters& p) {
  require_positive("lcf-approach-angle-deg", p.approach_angle);
  if (p.approach_angle > 0.5 * kPi + 1e-12)
    throw InputError("lcf-approach-angle-deg", "must be <= 90 deg");
  require_positive("lcf-k-delta", p.k_delta);
  require_positive("lcf-k-target", p.k_target);
}

void validate(const IlosParameters& p) {
  require_positive("los-lookahead", p.lookahead);
  require_non_negative("ilos-sigma", p.sigma);
}

const char* to_string(LawKind kind) {
  switch (kind) {
    case LawKind::kLcf:
      return "lcf";
    case LawKind::kIlos:
      return "ilos";
    case LawKind::kLos:
      return "los";
    case LawKind::kMpc:
      return "mpc";
  }
  return "unknown";
}

LawKind parse_law(const std::string& text, const std::string& field) {
  for (LawKind kind : {LawKind::kMpc, LawKind::kLcf, LawKind::kIlos, LawKind::kLos}) {
    if (text == to_string(kind)) return kind;
  }
  throw InputError(field, "must be 'mpc', 'lcf', 'ilos' or 'los', got '" + text + "'");
}

}  // namespace mpcg::guidance
