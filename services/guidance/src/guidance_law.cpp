#include "mpcg/guidance/guidance_law.hpp"

#include "mpcg/common/input_error.hpp"

namespace mpcg::guidance {

void validate(const Navigation& navigation) {
  require_finite("navigation.t", navigation.t);
  require_finite("navigation.x", navigation.x);
  require_finite("navigation.y", navigation.y);
  require_finite("navigation.psi", navigation.psi);
  require_finite("navigation.u", navigation.u);
  require_finite("navigation.r", navigation.r);
}

}  // namespace mpcg::guidance
