// The Ipopt view of the transcription (private to the MPC library).
#pragma once

#include <IpTNLP.hpp>
#include <chrono>
#include <vector>

#include "mpcg/mpc/transcription.hpp"

namespace mpcg::mpc {

/// A thin Ipopt::TNLP over Transcription, in the style of Ipopt's hs071
/// example: sizes, bounds, a starting point, the derivatives, and a place for
/// the result. The starting point (primal, and duals for a warm start) is
/// whatever the caller left in primal()/multipliers before the solve; the
/// solve overwrites them with the result.
class MpcNlp final : public Ipopt::TNLP {
 public:
  explicit MpcNlp(const Transcription& transcription);

  void set_initial_state(const ModelState& state) { initial_ = state; }
  const ModelState& initial_state() const { return initial_; }

  std::vector<double>& primal() { return z_; }
  const std::vector<double>& primal() const { return z_; }
  /// Clears the duals: the next solve gets no dual starting point.
  void clear_duals();
  /// Starts the wall-clock budget of the next solve.
  void start_clock(double budget_s);
  double objective_value() const { return objective_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  /// Stops the solve once its wall-time budget is spent.
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  const Transcription& transcription_;
  ModelState initial_;
  std::vector<double> z_, z_lower_, z_upper_, lambda_;
  std::chrono::steady_clock::time_point deadline_;
  double objective_ = 0.0;
};

}  // namespace mpcg::mpc
