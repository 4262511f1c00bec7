// Fixed-step RK4 for the vehicle models, and the checks of what they feed it
// (private header: not part of the mpcg_vehicle interface).
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "mpcg/common/input_error.hpp"
#include "mpcg/vehicle/vehicle.hpp"

namespace mpcg::vehicle::detail {

template <std::size_t N>
using Vec = std::array<double, N>;

template <std::size_t N>
Vec<N> axpy(const Vec<N>& x, double a, const Vec<N>& k) {
  Vec<N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + a * k[i];
  return out;
}

/// One classic RK4 step of length h for x' = f(x). The models hold their
/// input constant over the step (zero-order hold), so time never enters f.
template <std::size_t N, typename F>
Vec<N> rk4_step(const Vec<N>& x, double h, const F& f) {
  const Vec<N> k1 = f(x);
  const Vec<N> k2 = f(axpy(x, 0.5 * h, k1));
  const Vec<N> k3 = f(axpy(x, 0.5 * h, k2));
  const Vec<N> k4 = f(axpy(x, h, k3));
  Vec<N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return out;
}

/// Integrates x' = f(x) over dt with `substeps` equal RK4 steps. Call
/// check_step_inputs() first.
template <std::size_t N, typename F>
Vec<N> rk4_integrate(Vec<N> x, double dt, int substeps, const F& f) {
  const double h = dt / static_cast<double>(substeps);
  for (int i = 0; i < substeps; ++i) x = rk4_step(x, h, f);
  return x;
}

/// Rejects a non-positive dt, fewer than one sub-step and a non-finite state,
/// so that a bad message is reported instead of becoming a NaN trajectory.
inline void check_step_inputs(const VehicleState& state, double dt, int substeps) {
  require_positive("dt", dt);
  if (substeps < 1) {
    throw InputError("substeps", "must be >= 1, got " + std::to_string(substeps));
  }
  require_finite("state.x", state.x);
  require_finite("state.y", state.y);
  require_finite("state.psi", state.psi);
  require_finite("state.u", state.u);
  require_finite("state.r", state.r);
}

inline void check_current(const Current& current) {
  require_finite("current.x", current.x);
  require_finite("current.y", current.y);
}

}  // namespace mpcg::vehicle::detail
