// The gain-design problem as a smooth nonlinear program (no solver here: values and exact first
// and second derivatives, for Ipopt in ipopt_design.h).
//
// Closed loop (reduced disagreement system, analysis/delay_system.h): z' = A z + B(k) z(t - tau),
// B(k) = sum_i k_i B_i is linear in the gains k = (k1, k2, k3, k4). Size m = 3n - 1.
//
// Maximise T over k in [lo, hi]^4, T >= 0, P, Q, Rt (Rt = R / T) subject to Theorem 1 at
// (T, d) and the decay requirement at rate gamma:
//
//   Omega(k, T, P, Q, Rt) + S S' + eps I = 0              (2m x 2m, upper triangle)
//   tr P + tr Q + tr Rt = 1                                 (normalisation; the LMI is homogeneous)
//   (Acl + gamma I)' X + X (Acl + gamma I) + W W' + eps I = 0,  Acl = A + B(k)   (m x m)
//   tr X = 1
//   P = Lp Lp' + eps I,  Q = Lq Lq' + eps I,  Rt = Lr Lr' + eps I,  X = M M' + eps I,
//
// with Omega the stabilising-sign Theorem 1 matrix of lmi.h in the scaled form
//   Omega = He(e1' P F) + e1'Q e1 + (d-1) e2'Q e2 + T^2 F'Rt F - (e1-e2)' Rt (e1-e2),  F = [A B].
// Lp, Lq, Lr, M, W (m x m) and S (2m x 2m) are lower-triangular factors: every strict matrix
// inequality becomes a polynomial equality (P > 0, Omega < 0, X > 0 and the Lyapunov inequality
// with margin eps). The Lyapunov pair says every eigenvalue of Acl has Re <= -gamma.
//
// Variables, in order: k (4), T, then the lower triangles (column-major) of Lp, Lq, Lr, S, M, W.
// Constraints: Omega rows, normalisation, Lyapunov rows, tr X. Pentagon (m = 14): 936 variables,
// 513 equalities, ~29k Jacobian and ~8k Hessian nonzeros.
//
// Derivatives. The Jacobian is built column by column (one variable at a time, as a dense
// derivative matrix) on a sparsity pattern found once from two random generic points. The
// Lagrangian Hessian uses the block structure: with multiplier matrices Lambda (Omega rows) and
// Gamma (Lyapunov rows), sum_c lambda_c c(x) = tr(G_P P) + tr(G_Q Q) + tr(G_R Rt) + tr(Lambda S S')
// + tr(G_X X) + tr(Gamma W W') + const, each G independent of the factor it multiplies, so a factor
// L enters as tr(G L L'): Hessian 2 G within each column of L, no coupling between columns or
// factors. Only k and T couple blocks (dense rows, formulas in design_nlp.cc).
#ifndef FORMATION_SRC_DESIGN_DESIGN_NLP_H_
#define FORMATION_SRC_DESIGN_DESIGN_NLP_H_

#include <Eigen/Core>
#include <array>
#include <vector>

#include "fleet/graph.h"

namespace formation {

// A + B(k) with B linear in k: B(k) = sum_i k_i B_i.
struct GainLinearSystem {
  Eigen::MatrixXd A;
  std::array<Eigen::MatrixXd, 4> B;
  int size() const { return static_cast<int>(A.rows()); }
  Eigen::MatrixXd DelayedMatrix(const std::array<double, 4>& k) const;
};

// The reduced consensus loop of `topology` (n >= 2) split by gain. Throws std::logic_error if
// ReducedConsensusSystem is not linear in the gains (it is, with B(0) = 0).
GainLinearSystem ReducedGainLinearSystem(const Topology& topology);

// The lower triangle of a size x size matrix, column-major, at `offset` in the variable vector
// (also the upper triangle of a symmetric constraint block: Index(j, i) for entry (i <= j)).
struct TriangleLayout {
  int offset = 0;
  int size = 0;
  int count() const { return size * (size + 1) / 2; }
  int Index(int row, int col) const {  // row >= col
    return offset + col * size - col * (col - 1) / 2 + (row - col);
  }
  Eigen::MatrixXd Unpack(const double* x) const;             // lower-triangular matrix
  void Pack(const Eigen::MatrixXd& lower, double* x) const;  // its lower triangle
};

struct DesignNlpConfig {
  double d = 0.5;       // tau' bound of Theorem 1
  double gamma = 0.15;  // required decay rate (shift of the Lyapunov block)
  double gain_lo = 0.05, gain_hi = 20.0;
  double t_cap = 100.0;   // upper bound of T
  double epsilon = 1e-6;  // strictness margin of every factorised inequality
};

class DesignNlp {
 public:
  DesignNlp(GainLinearSystem system, DesignNlpConfig config);

  const DesignNlpConfig& config() const { return config_; }
  const GainLinearSystem& system() const { return system_; }
  int num_variables() const { return num_variables_; }
  int num_constraints() const { return num_constraints_; }
  static constexpr int kTIndex = 4;  // x[4] = T

  // Layouts of the factors.
  const TriangleLayout& lp() const { return lp_; }
  const TriangleLayout& lq() const { return lq_; }
  const TriangleLayout& lr() const { return lr_; }
  const TriangleLayout& s() const { return s_; }
  const TriangleLayout& lm() const { return lm_; }
  const TriangleLayout& w() const { return w_; }

  void Bounds(std::vector<double>* x_lo, std::vector<double>* x_hi) const;

  double Objective(const double* x) const;  // -T
  void ObjectiveGradient(const double* x, double* grad) const;
  void Constraints(const double* x, double* g) const;  // all equalities (= 0)

  // Jacobian in triplet form; the pattern is fixed at construction.
  int jacobian_nonzeros() const { return static_cast<int>(jac_rows_.size()); }
  void JacobianStructure(int* rows, int* cols) const;
  void JacobianValues(const double* x, double* values) const;

  // Lower triangle (row >= col) of the Lagrangian Hessian obj_factor * f + sum lambda_c c_c.
  int hessian_nonzeros() const { return static_cast<int>(hess_rows_.size()); }
  void HessianStructure(int* rows, int* cols) const;
  void HessianValues(const double* x, double obj_factor, const double* lambda,
                     double* values) const;

  // Dense Jacobian (tests).
  Eigen::MatrixXd DenseJacobian(const double* x) const;

  // Builds x from matrices: k, T, factors of P, Q, Rt, S from -Omega - eps I,
  // M, W from X and the Lyapunov residual. P, Q, Rt, X are rescaled so that the normalisations
  // hold. Returns false (x still filled, with clamped eigenvalues) when a factorisation needed
  // a non-positive-definite matrix, i.e. the point is not strictly feasible.
  bool InitialPoint(const std::array<double, 4>& k, double t, const Eigen::MatrixXd& p,
                    const Eigen::MatrixXd& q, const Eigen::MatrixXd& rt, const Eigen::MatrixXd& x,
                    std::vector<double>* point) const;

  // Evaluation helpers on a point.
  std::array<double, 4> Gains(const double* x) const { return {x[0], x[1], x[2], x[3]}; }
  Eigen::MatrixXd Omega(const double* x) const;  // Theorem 1 matrix

 private:
  struct Point;
  Point Unpack(const double* x) const;
  // Derivative of every constraint with respect to variable v (dense, num_constraints).
  void Column(const Point& p, int v, Eigen::VectorXd* column) const;
  void BuildJacobianPattern();
  void BuildHessianPattern();

  GainLinearSystem system_;
  DesignNlpConfig config_;
  int m_ = 0;
  TriangleLayout lp_, lq_, lr_, s_, lm_, w_;
  int num_variables_ = 0;
  // Constraint layout: Omega upper triangle (via TriangleLayout on (j, i)), norm, Lyapunov, tr X.
  TriangleLayout omega_rows_, lyap_rows_;
  int norm_row_ = -1, trace_row_ = -1;
  int num_constraints_ = 0;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<std::vector<int>> jac_pattern_;  // per variable: constraint rows
  std::vector<int> hess_rows_, hess_cols_;
};

// Solves A' X + X A = -C for Hurwitz A (Kronecker form, dense LU; m <= ~40).
Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_DESIGN_NLP_H_
