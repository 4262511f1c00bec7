#include "mpc_nlp.hpp"

#include <algorithm>
#include <cmath>

namespace mpcg::mpc {

MpcNlp::MpcNlp(const Transcription& transcription)
    : transcription_(transcription),
      z_(transcription.variable_count(), 0.0),
      z_lower_(transcription.variable_count(), 0.0),
      z_upper_(transcription.variable_count(), 0.0),
      lambda_(transcription.constraint_count(), 0.0) {}

void MpcNlp::clear_duals() {
  std::fill(z_lower_.begin(), z_lower_.end(), 0.0);
  std::fill(z_upper_.begin(), z_upper_.end(), 0.0);
  std::fill(lambda_.begin(), lambda_.end(), 0.0);
}

bool MpcNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                          Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = transcription_.variable_count();
  m = transcription_.constraint_count();
  nnz_jac_g = transcription_.jacobian_nonzeros();
  nnz_h_lag = transcription_.hessian_nonzeros();
  index_style = C_STYLE;
  return true;
}

bool MpcNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                             Ipopt::Number* g_l, Ipopt::Number* g_u) {
  transcription_.variable_bounds(x_l, x_u);
  std::fill(g_l, g_l + m, 0.0);  // every constraint is a collocation equation
  std::fill(g_u, g_u + m, 0.0);
  return true;
}

bool MpcNlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                                Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index,
                                bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) std::copy(z_.begin(), z_.end(), x);
  // Ipopt asks for duals only with warm_start_init_point; zeros are a valid
  // (if poor) start, which its bound push then moves inside.
  if (init_z) {
    std::copy(z_lower_.begin(), z_lower_.end(), z_L);
    std::copy(z_upper_.begin(), z_upper_.end(), z_U);
  }
  if (init_lambda) std::copy(lambda_.begin(), lambda_.end(), lambda);
  return true;
}

bool MpcNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = transcription_.objective(x);
  return true;
}

bool MpcNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  transcription_.objective_gradient(x, grad_f);
  return true;
}

bool MpcNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) {
  transcription_.constraints(x, initial_, g);
  // Along an arc 1 - kappa d can reach 0: report an evaluation error, which
  // makes Ipopt shorten the step, instead of handing it inf or NaN.
  if (transcription_.path_sin())
    return std::all_of(g, g + m, [](double v) { return std::isfinite(v); });
  return true;
}

bool MpcNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                        Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    transcription_.jacobian_structure(iRow, jCol);
  } else {
    transcription_.jacobian_values(x, values);
  }
  return true;
}

bool MpcNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                    Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                    Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    transcription_.hessian_structure(iRow, jCol);
  } else {
    transcription_.hessian_values(x, obj_factor, lambda, values);
  }
  return true;
}

void MpcNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                               const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index,
                               const Ipopt::Number*, const Ipopt::Number* lambda,
                               Ipopt::Number obj_value, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) {
  objective_ = obj_value;
  std::copy(x, x + z_.size(), z_.begin());
  std::copy(z_L, z_L + z_lower_.size(), z_lower_.begin());
  std::copy(z_U, z_U + z_upper_.size(), z_upper_.begin());
  std::copy(lambda, lambda + lambda_.size(), lambda_.begin());
}

}  // namespace mpcg::mpc

namespace mpcg::mpc {

void MpcNlp::start_clock(double budget_s) {
  deadline_ = std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(budget_s));
}

bool MpcNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
                                   Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                   Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                   const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  return std::chrono::steady_clock::now() < deadline_;
}

}  // namespace mpcg::mpc
