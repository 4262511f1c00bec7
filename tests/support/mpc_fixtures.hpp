// Test helpers for the MPC: the paper's stage-1 setting and the linear
// model's exact flow.
#pragma once

#include "mpcg/mpc/mpc_settings.hpp"
#include "mpcg/mpc/transcription.hpp"

namespace mpcg::test {

/// The paper's stage-1 setting (Tp = 30 s, Nsteps = 10, Kd = 1, Kbeta =
/// 0.001, Kdint = 0.01, U = 0.5 m/s, 20 deg/s) with a wall-time budget no
/// loaded test machine reaches: success must not depend on how busy the CPU is.
inline mpc::MpcSettings stage1(mpc::PredictionModel model = mpc::PredictionModel::kLinear) {
  mpc::MpcSettings s;
  s.model = model;
  s.ipopt.max_solve_time = 10.0;
  return s;
}

/// The linear model's exact flow over s seconds under a constant yaw rate u:
/// beta linear, d quadratic, d_int cubic in s.
inline mpc::ModelState exact_linear(const mpc::ModelState& x, double u, double s, double U,
                                    double nu) {
  const double v = U * x.beta + nu;  // d' at the start
  return {x.d + v * s + 0.5 * U * u * s * s, x.beta + u * s,
          x.d_int + x.d * s + 0.5 * v * s * s + U * u * s * s * s / 6.0};
}

}  // namespace mpcg::test
