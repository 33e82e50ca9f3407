#include "analysis/lmi.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "analysis/eigen_solvers.h"

namespace formation {

int MatrixVariables::Add(int size, std::string name) {
  if (size < 1) throw std::invalid_argument("MatrixVariables: size must be >= 1");
  sizes_.push_back(size);
  offsets_.push_back(num_scalars_);
  names_.push_back(std::move(name));
  num_scalars_ += size * (size + 1) / 2;
  return count() - 1;
}

int MatrixVariables::Index(int handle, int i, int j) const {
  if (i > j) std::swap(i, j);
  if (i < 0 || j >= size(handle)) throw std::invalid_argument("MatrixVariables: index range");
  return offsets_[handle] + j * (j + 1) / 2 + i;
}

Eigen::MatrixXd MatrixVariables::Value(int handle, const Eigen::VectorXd& y) const {
  const int m = size(handle);
  Eigen::MatrixXd x(m, m);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i <= j; ++i) x(i, j) = x(j, i) = y(Index(handle, i, j));
  }
  return x;
}

void MatrixVariables::SetValue(int handle, const Eigen::MatrixXd& value, Eigen::VectorXd* y) const {
  const int m = size(handle);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i <= j; ++i) (*y)(Index(handle, i, j)) = 0.5 * (value(i, j) + value(j, i));
  }
}

namespace {

using SparseRow = std::vector<std::pair<int, double>>;

std::vector<SparseRow> SparseRows(const Eigen::MatrixXd& m) {
  std::vector<SparseRow> rows(m.rows());
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) {
      if (m(i, j) != 0.0) rows[i].push_back({j, m(i, j)});
    }
  }
  return rows;
}

// M_var += c (w z' + z w').
void AddSymmetricOuter(int var, const SparseRow& w, const SparseRow& z, double c,
                       AffineSymmetricMatrix* m) {
  for (const auto& [i, wi] : w) {
    for (const auto& [j, zj] : z) m->Add(var, i, j, (i == j ? 2.0 : 1.0) * c * wi * zj);
  }
}

void CheckSystem(const DelaySystem& system) {
  if (system.A.size() == 0 || system.A.rows() != system.A.cols() ||
      system.B.rows() != system.A.rows() || system.B.cols() != system.A.cols() ||
      !system.A.allFinite() || !system.B.allFinite()) {
    throw std::invalid_argument("delay LMI: A, B must be square, of one size and finite");
  }
}

void CheckDelay(double t, double d) {
  if (!std::isfinite(t) || t < 0.0) throw std::invalid_argument("delay LMI: need T >= 0");
  if (!(d >= 0.0 && d < 1.0)) throw std::invalid_argument("delay LMI: need 0 <= d < 1");
}

// Block selector e_k = [0 .. I .. 0] (n x blocks*n).
Eigen::MatrixXd Selector(int n, int blocks, int k) {
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, blocks * n);
  e.block(0, k * n, n, n).setIdentity();
  return e;
}

HomogeneousLmi JensenOmega(const DelaySystem& system, double t, double d, bool with_q) {
  CheckSystem(system);
  CheckDelay(t, d);
  const int n = system.size();
  HomogeneousLmi lmi;
  const int p = lmi.vars.Add(n, "P");
  const int q = with_q ? lmi.vars.Add(n, "Q") : -1;
  const int r = lmi.vars.Add(n, "Rt");
  lmi.omega = AffineSymmetricMatrix(2 * n);
  const Eigen::MatrixXd e1 = Selector(n, 2, 0);
  const Eigen::MatrixXd e2 = Selector(n, 2, 1);
  Eigen::MatrixXd f(n, 2 * n);
  f << system.A, system.B;
  AddSymmetrisedProduct(lmi.vars, p, e1, f, 1.0, &lmi.omega);
  if (with_q) {
    AddSymmetrisedProduct(lmi.vars, q, e1, e1, 0.5, &lmi.omega);
    AddSymmetrisedProduct(lmi.vars, q, e2, e2, 0.5 * (d - 1.0), &lmi.omega);
  }
  AddSymmetrisedProduct(lmi.vars, r, f, f, 0.5 * t * t, &lmi.omega);
  AddSymmetrisedProduct(lmi.vars, r, e1 - e2, e1 - e2, -0.5, &lmi.omega);
  lmi.positive = with_q ? std::vector<int>{p, q, r} : std::vector<int>{p, r};
  return lmi;
}

double MaxAbsEigenvalue(const Eigen::VectorXd& eig) { return eig.cwiseAbs().maxCoeff(); }

}  // namespace

void AddSymmetrisedProduct(const MatrixVariables& vars, int handle, const Eigen::MatrixXd& u,
                           const Eigen::MatrixXd& v, double c, AffineSymmetricMatrix* m) {
  const int size = vars.size(handle);
  if (u.rows() != size || v.rows() != size || u.cols() != m->size() || v.cols() != m->size()) {
    throw std::invalid_argument("AddSymmetrisedProduct: U, V must be " + std::to_string(size) +
                                " x " + std::to_string(m->size()));
  }
  const std::vector<SparseRow> ur = SparseRows(u);
  const std::vector<SparseRow> vr = SparseRows(v);
  // Coefficient of X(a, b): c (U' E_ab V + V' E_ab U), E_ab = e_a e_b' + e_b e_a' (a < b) or
  // e_a e_a' (a = b); U' E_ab V = u_a' v_b + u_b' v_a with u_a the a-th row of U.
  for (int b = 0; b < size; ++b) {
    for (int a = 0; a <= b; ++a) {
      const int var = vars.Index(handle, a, b);
      AddSymmetricOuter(var, ur[a], vr[b], c, m);
      if (a != b) AddSymmetricOuter(var, ur[b], vr[a], c, m);
    }
  }
}

std::string ToString(DelayLmi kind) {
  switch (kind) {
    case DelayLmi::kTheorem1:
      return "theorem1";
    case DelayLmi::kTheorem2:
      return "theorem2";
    case DelayLmi::kWirtinger:
      return "wirtinger";
  }
  return "unknown";
}

HomogeneousLmi Theorem1Omega(const DelaySystem& system, double t, double d) {
  return JensenOmega(system, t, d, /*with_q=*/true);
}

HomogeneousLmi Theorem2Omega(const DelaySystem& system, double t) {
  return JensenOmega(system, t, 0.0, /*with_q=*/false);
}

HomogeneousLmi WirtingerPhi(const DelaySystem& system, double h) {
  CheckSystem(system);
  CheckDelay(h, 0.0);
  const int n = system.size();
  HomogeneousLmi lmi;
  const int p = lmi.vars.Add(2 * n, "P");
  const int s = lmi.vars.Add(n, "S");
  const int r = lmi.vars.Add(n, "R");
  lmi.omega = AffineSymmetricMatrix(3 * n);
  const Eigen::MatrixXd e1 = Selector(n, 3, 0);
  const Eigen::MatrixXd e2 = Selector(n, 3, 1);
  const Eigen::MatrixXd e3 = Selector(n, 3, 2);
  const Eigen::MatrixXd f = system.A * e1 + system.B * e2;
  Eigen::MatrixXd g0(2 * n, 3 * n), g1(2 * n, 3 * n);
  g0 << e1, h * e3;
  g1 << f, e1 - e2;
  AddSymmetrisedProduct(lmi.vars, p, g0, g1, 1.0, &lmi.omega);
  AddSymmetrisedProduct(lmi.vars, s, e1, e1, 0.5, &lmi.omega);
  AddSymmetrisedProduct(lmi.vars, s, e2, e2, -0.5, &lmi.omega);
  AddSymmetrisedProduct(lmi.vars, r, f, f, 0.5 * h * h, &lmi.omega);
  AddSymmetrisedProduct(lmi.vars, r, e1 - e2, e1 - e2, -0.5, &lmi.omega);
  const Eigen::MatrixXd w2 = e1 + e2 - 2.0 * e3;
  AddSymmetrisedProduct(lmi.vars, r, w2, w2, -1.5, &lmi.omega);
  lmi.positive = {p, s, r};
  return lmi;
}

Eigen::VectorXd MarginSdp::FullY(const Eigen::VectorXd& sdp_y) const {
  const int num = static_cast<int>(sdp_y.size());  // (full - 1) + t
  Eigen::VectorXd y(num);
  for (int v = 0; v < num; ++v) {
    if (v != pivot) y(v) = sdp_y(v < pivot ? v : v - 1);
  }
  double rest = 0.0;
  for (int q : trace_indices) {
    if (q != pivot) rest += y(q);
  }
  y(pivot) = 1.0 - rest;
  return y;
}

MarginSdp BuildMarginSdp(const HomogeneousLmi& lmi) {
  const int num_full = lmi.vars.num_scalars();
  MarginSdp out;
  for (int handle : lmi.positive) {
    for (int i = 0; i < lmi.vars.size(handle); ++i) {
      out.trace_indices.push_back(lmi.vars.Index(handle, i, i));
    }
  }
  if (out.trace_indices.empty()) throw std::invalid_argument("BuildMarginSdp: no positive vars");
  // Pivot: the diagonal entry with the fewest Omega entries (its pattern is copied onto every
  // other diagonal entry by the substitution).
  std::vector<int> count(num_full, 0);
  for (const LmiEntry& e : lmi.omega.entries()) {
    if (e.var >= 0) ++count[e.var];
  }
  out.pivot = *std::min_element(out.trace_indices.begin(), out.trace_indices.end(),
                                [&](int a, int b) { return count[a] < count[b]; });
  const int t_var = num_full - 1;  // [y without pivot (num_full - 1); t]
  const int pivot = out.pivot;
  auto index = [pivot](int v) { return v < pivot ? v : v - 1; };
  // y_pivot = 1 - sum of the other diagonal entries.
  auto substitute = [&](const AffineSymmetricMatrix& m, double sign, AffineSymmetricMatrix* o) {
    for (const LmiEntry& e : m.entries()) {
      const double value = sign * e.value;
      if (e.var == LmiEntry::kConstant) {
        o->AddConstant(e.row, e.col, value);
      } else if (e.var == pivot) {
        o->AddConstant(e.row, e.col, value);
        for (int q : out.trace_indices) {
          if (q != pivot) o->Add(index(q), e.row, e.col, -value);
        }
      } else {
        o->Add(index(e.var), e.row, e.col, value);
      }
    }
  };
  out.sdp.num_vars = num_full;
  AffineSymmetricMatrix omega_block(lmi.omega.size());  // -Omega - t I >= 0
  substitute(lmi.omega, -1.0, &omega_block);
  omega_block.AddIdentity(t_var, -1.0);
  out.sdp.blocks.push_back(std::move(omega_block));
  for (int handle : lmi.positive) {  // X - t I >= 0
    const int m = lmi.vars.size(handle);
    AffineSymmetricMatrix x(m);
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i <= j; ++i) x.Add(lmi.vars.Index(handle, i, j), i, j, 1.0);
    }
    AffineSymmetricMatrix block(m);
    substitute(x, 1.0, &block);
    block.AddIdentity(t_var, -1.0);
    out.sdp.blocks.push_back(std::move(block));
  }
  out.sdp.objective = Eigen::VectorXd::Zero(num_full);
  out.sdp.objective(t_var) = -1.0;  // maximise t
  return out;
}

Eigen::MatrixXd EvaluateOmega(const DelaySystem& system, DelayLmi kind, double t, double d,
                              const LyapunovMatrices& m) {
  const Eigen::MatrixXd& a = system.A;
  const Eigen::MatrixXd& b = system.B;
  const int n = system.size();
  if (kind == DelayLmi::kWirtinger) {
    const double h = t;
    const Eigen::MatrixXd e1 = Selector(n, 3, 0);
    const Eigen::MatrixXd e2 = Selector(n, 3, 1);
    const Eigen::MatrixXd e3 = Selector(n, 3, 2);
    const Eigen::MatrixXd f = a * e1 + b * e2;
    Eigen::MatrixXd g0(2 * n, 3 * n), g1(2 * n, 3 * n);
    g0 << e1, h * e3;
    g1 << f, e1 - e2;
    const Eigen::MatrixXd he = g0.transpose() * m.P * g1;
    const Eigen::MatrixXd w1 = e1 - e2;
    const Eigen::MatrixXd w2 = e1 + e2 - 2.0 * e3;
    return he + he.transpose() + e1.transpose() * m.Q * e1 - e2.transpose() * m.Q * e2 +
           h * h * f.transpose() * m.R * f - w1.transpose() * m.R * w1 -
           3.0 * w2.transpose() * m.R * w2;
  }
  if (!(t > 0.0)) throw std::invalid_argument("EvaluateOmega: Jensen LMIs need T > 0");
  const Eigen::MatrixXd q = kind == DelayLmi::kTheorem1 ? m.Q : Eigen::MatrixXd::Zero(n, n).eval();
  const double dd = kind == DelayLmi::kTheorem1 ? d : 0.0;
  Eigen::MatrixXd omega(2 * n, 2 * n);
  const Eigen::MatrixXd& p = m.P;
  const Eigen::MatrixXd& r = m.R;
  omega.topLeftCorner(n, n) = p * a + a.transpose() * p + q + t * a.transpose() * r * a - r / t;
  omega.topRightCorner(n, n) = p * b + t * a.transpose() * r * b + r / t;
  omega.bottomLeftCorner(n, n) = omega.topRightCorner(n, n).transpose();
  omega.bottomRightCorner(n, n) = (dd - 1.0) * q + t * b.transpose() * r * b - r / t;
  return omega;
}

CertificateCheck CheckCertificate(const DelaySystem& system, DelayLmi kind, double t, double d,
                                  const LyapunovMatrices& m) {
  constexpr double kRelative = 1e-10;
  CertificateCheck check;
  const Eigen::MatrixXd omega = EvaluateOmega(system, kind, t, d, m);
  const Eigen::VectorXd omega_eig = SymmetricEigenvalues(0.5 * (omega + omega.transpose()));
  check.omega_max_eigenvalue = omega_eig.maxCoeff();
  const bool omega_ok =
      omega.allFinite() && check.omega_max_eigenvalue < -kRelative * MaxAbsEigenvalue(omega_eig);
  check.lyapunov_min_eigenvalue = std::numeric_limits<double>::infinity();
  bool positive_ok = true;
  std::string which;
  const bool has_q = kind != DelayLmi::kTheorem2;
  const std::vector<std::pair<const Eigen::MatrixXd*, const char*>> positives = {
      {&m.P, "P"}, {has_q ? &m.Q : nullptr, kind == DelayLmi::kWirtinger ? "S" : "Q"}, {&m.R, "R"}};
  for (const auto& [x, name] : positives) {
    if (x == nullptr) continue;
    if (x->size() == 0 || !x->allFinite()) {
      positive_ok = false;
      which = name;
      continue;
    }
    const Eigen::VectorXd eig = SymmetricEigenvalues(0.5 * (*x + x->transpose()));
    const double lo = eig.minCoeff();
    check.lyapunov_min_eigenvalue = std::min(check.lyapunov_min_eigenvalue, lo);
    if (!(lo > kRelative * MaxAbsEigenvalue(eig))) {
      positive_ok = false;
      which = name;
    }
  }
  check.certified = omega_ok && positive_ok;
  {
    // Normalised margin in the SDP's variables (R / T for the Jensen conditions).
    const double r_scale = kind == DelayLmi::kWirtinger ? 1.0 : 1.0 / t;
    double trace = m.P.trace() + r_scale * m.R.trace();
    double smallest = -check.omega_max_eigenvalue;
    auto min_eig = [](const Eigen::MatrixXd& x) {
      return SymmetricEigenvalues(0.5 * (x + x.transpose())).minCoeff();
    };
    if (m.P.size() > 0 && m.R.size() > 0 && m.P.allFinite() && m.R.allFinite()) {
      smallest = std::min({smallest, min_eig(m.P), r_scale * min_eig(m.R)});
      if (has_q && m.Q.size() > 0 && m.Q.allFinite()) {
        trace += m.Q.trace();
        smallest = std::min(smallest, min_eig(m.Q));
      }
      check.normalized_margin = trace > 0.0 ? smallest / trace : 0.0;
    }
  }
  std::ostringstream reason;
  if (!omega_ok)
    reason << "Omega not negative definite (max eigenvalue " << check.omega_max_eigenvalue << ")";
  if (!positive_ok) {
    if (!omega_ok) reason << "; ";
    reason << which << " not positive definite";
  }
  check.reason = reason.str();
  return check;
}

LmiSolution SolveDelayLmi(const DelaySystem& system, DelayLmi kind, double t, double d,
                          const SdpOptions& options) {
  CheckSystem(system);
  if (!(t > 0.0) || !std::isfinite(t)) throw std::invalid_argument("SolveDelayLmi: need T > 0");
  CheckDelay(t, kind == DelayLmi::kTheorem1 ? d : 0.0);
  const auto start = std::chrono::steady_clock::now();
  LmiSolution solution;
  solution.kind = kind;
  solution.t = t;
  solution.d = d;
  const HomogeneousLmi lmi = kind == DelayLmi::kTheorem1   ? Theorem1Omega(system, t, d)
                             : kind == DelayLmi::kTheorem2 ? Theorem2Omega(system, t)
                                                           : WirtingerPhi(system, t);
  const MarginSdp margin_sdp = BuildMarginSdp(lmi);
  auto matrices_of = [&](const Eigen::VectorXd& y) {
    LyapunovMatrices m;
    if (kind == DelayLmi::kWirtinger) {
      m = {lmi.vars.Value(0, y), lmi.vars.Value(1, y), lmi.vars.Value(2, y)};
    } else {
      const bool with_q = kind == DelayLmi::kTheorem1;
      m.P = lmi.vars.Value(0, y);
      if (with_q) m.Q = lmi.vars.Value(1, y);
      m.R = t * lmi.vars.Value(with_q ? 2 : 1, y);  // R = T Rt
    }
    return m;
  };
  // Stop CSDP as soon as an iterate is already a checked certificate with t > tolerance.
  SdpOptions sdp_options = options;
  sdp_options.stop_early = [&](const Eigen::VectorXd& sdp_y) {
    if (!(margin_sdp.Margin(sdp_y) > kMarginTolerance)) return false;
    LmiSolution candidate;
    candidate.check = CheckCertificate(system, kind, t, d, matrices_of(margin_sdp.FullY(sdp_y)));
    return candidate.certified();
  };
  const SdpResult result = SolveSdp(margin_sdp.sdp, sdp_options);
  solution.sdp_status = result.status;
  solution.margin = margin_sdp.Margin(result.y);
  solution.matrices = matrices_of(margin_sdp.FullY(result.y));
  solution.claimed_feasible = result.status != SdpStatus::kInfeasible &&
                              result.status != SdpStatus::kUnbounded &&
                              std::isfinite(solution.margin) && solution.margin > kMarginTolerance;
  solution.check = CheckCertificate(system, kind, t, d, solution.matrices);
  if (solution.check.certified && !solution.certified()) {
    solution.check.reason = "margin " + std::to_string(solution.check.normalized_margin) +
                            " below tolerance (solver: " + ToString(result.status) + ")";
  }
  solution.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

}  // namespace formation
