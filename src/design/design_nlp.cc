#include "design/design_nlp.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <stdexcept>

#include "analysis/delay_system.h"
#include "analysis/eigen_solvers.h"
#include "fleet/gains.h"

namespace formation {

Eigen::MatrixXd GainLinearSystem::DelayedMatrix(const std::array<double, 4>& k) const {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(size(), size());
  for (int i = 0; i < 4; ++i) b += k[i] * B[i];
  return b;
}

GainLinearSystem ReducedGainLinearSystem(const Topology& topology) {
  GainLinearSystem out;
  const DelaySystem zero = ReducedConsensusSystem(topology, Gains{0.0, 0.0, 0.0, 0.0});
  out.A = zero.A;
  for (int i = 0; i < 4; ++i) {
    std::array<double, 4> unit = {0.0, 0.0, 0.0, 0.0};
    unit[i] = 1.0;
    const DelaySystem s =
        ReducedConsensusSystem(topology, Gains{unit[0], unit[1], unit[2], unit[3]});
    if ((s.A - out.A).norm() != 0.0) throw std::logic_error("reduced system: A depends on gains");
    out.B[i] = s.B - zero.B;
  }
  if (zero.B.norm() != 0.0) throw std::logic_error("reduced system: B(0) != 0");
  // Linearity check at a generic gain set.
  const std::array<double, 4> probe = {0.7, 1.3, 2.9, 0.4};
  const DelaySystem s =
      ReducedConsensusSystem(topology, Gains{probe[0], probe[1], probe[2], probe[3]});
  if ((s.B - out.DelayedMatrix(probe)).norm() > 1e-12 * (1.0 + s.B.norm())) {
    throw std::logic_error("reduced system: B is not linear in the gains");
  }
  return out;
}

Eigen::MatrixXd TriangleLayout::Unpack(const double* x) const {
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(size, size);
  for (int c = 0; c < size; ++c) {
    for (int r = c; r < size; ++r) l(r, c) = x[Index(r, c)];
  }
  return l;
}

void TriangleLayout::Pack(const Eigen::MatrixXd& lower, double* x) const {
  for (int c = 0; c < size; ++c) {
    for (int r = c; r < size; ++r) x[Index(r, c)] = lower(r, c);
  }
}

Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n * n, n * n);
  // vec(A'X + XA), X column-major: row (i, j) = i + n j.
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int row = i + n * j;
      for (int q = 0; q < n; ++q) {
        k(row, q + n * j) += a(q, i);  // (A'X)(i, j) = sum_q A(q, i) X(q, j)
        k(row, i + n * q) += a(q, j);  // (XA)(i, j) = sum_q X(i, q) A(q, j)
      }
    }
  }
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(c.data(), n * n);
  const Eigen::VectorXd v = k.partialPivLu().solve(rhs);
  const Eigen::MatrixXd x = Eigen::Map<const Eigen::MatrixXd>(v.data(), n, n);
  return 0.5 * (x + x.transpose());
}

struct DesignNlp::Point {
  std::array<double, 4> k{};
  double t = 0.0;
  Eigen::MatrixXd lp, lq, lr, s, lm, w;
  Eigen::MatrixXd p, q, rt, x;
  Eigen::MatrixXd b, f, acl;  // B(k), [A B], A + B + gamma I
};

namespace {

// Lower-triangular factor L with L L' = X, for X > 0; otherwise the factor of X with its
// eigenvalues clamped at `floor` and *ok = false.
Eigen::MatrixXd Factor(const Eigen::MatrixXd& x, double floor, bool* ok) {
  const Eigen::MatrixXd sym = 0.5 * (x + x.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(sym);
  if (llt.info() == Eigen::Success) {
    const Eigen::MatrixXd l = llt.matrixL();
    if (l.allFinite() && l.diagonal().minCoeff() > 0.0) return l;
  }
  *ok = false;
  Eigen::MatrixXd vectors;
  const Eigen::VectorXd clamped = SymmetricEigenvalues(sym, &vectors).cwiseMax(floor);
  const Eigen::MatrixXd fixed = vectors * clamped.asDiagonal() * vectors.transpose();
  Eigen::LLT<Eigen::MatrixXd> again(0.5 * (fixed + fixed.transpose()));
  return again.matrixL();
}

Eigen::MatrixXd Outer2(int n, int a, const Eigen::VectorXd& l) {  // e_a l' + l e_a'
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  d.row(a) += l.transpose();
  d.col(a) += l;
  return d;
}

void PackUpper(const TriangleLayout& rows, const Eigen::MatrixXd& m, Eigen::VectorXd* out) {
  for (int j = 0; j < m.cols(); ++j) {
    for (int i = 0; i <= j; ++i) (*out)(rows.Index(j, i)) = m(i, j);
  }
}

// Symmetric multiplier matrix with sum_{i<=j} lambda_ij c_ij = <Lambda, C>.
Eigen::MatrixXd Multipliers(const TriangleLayout& rows, const double* lambda) {
  const int n = rows.size;
  Eigen::MatrixXd m(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      const double v = lambda[rows.Index(j, i)];
      m(i, j) = m(j, i) = i == j ? v : 0.5 * v;
    }
  }
  return m;
}

}  // namespace

DesignNlp::DesignNlp(GainLinearSystem system, DesignNlpConfig config)
    : system_(std::move(system)), config_(config), m_(system_.size()) {
  if (m_ < 1) throw std::invalid_argument("DesignNlp: empty system");
  if (!(config_.d >= 0.0 && config_.d < 1.0)) throw std::invalid_argument("DesignNlp: need 0<=d<1");
  if (!(config_.gain_lo < config_.gain_hi)) throw std::invalid_argument("DesignNlp: gain bounds");
  int offset = 5;
  auto take = [&](TriangleLayout* layout, int size) {
    layout->offset = offset;
    layout->size = size;
    offset += layout->count();
  };
  take(&lp_, m_);
  take(&lq_, m_);
  take(&lr_, m_);
  take(&s_, 2 * m_);
  take(&lm_, m_);
  take(&w_, m_);
  num_variables_ = offset;
  int row = 0;
  omega_rows_ = {row, 2 * m_};
  row += omega_rows_.count();
  norm_row_ = row++;
  lyap_rows_ = {row, m_};
  row += lyap_rows_.count();
  trace_row_ = row++;
  num_constraints_ = row;
  BuildJacobianPattern();
  BuildHessianPattern();
}

DesignNlp::Point DesignNlp::Unpack(const double* x) const {
  Point p;
  for (int i = 0; i < 4; ++i) p.k[i] = x[i];
  const double eps = config_.epsilon;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m_, m_);
  p.t = x[kTIndex];
  p.lp = lp_.Unpack(x);
  p.lq = lq_.Unpack(x);
  p.lr = lr_.Unpack(x);
  p.s = s_.Unpack(x);
  p.p = p.lp * p.lp.transpose() + eps * eye;
  p.q = p.lq * p.lq.transpose() + eps * eye;
  p.rt = p.lr * p.lr.transpose() + eps * eye;
  p.lm = lm_.Unpack(x);
  p.w = w_.Unpack(x);
  p.x = p.lm * p.lm.transpose() + eps * eye;
  p.b = system_.DelayedMatrix(p.k);
  p.f.resize(m_, 2 * m_);
  p.f << system_.A, p.b;
  p.acl = system_.A + p.b + config_.gamma * eye;
  return p;
}

Eigen::MatrixXd DesignNlp::Omega(const double* x) const {
  const Point p = Unpack(x);
  const int m = m_;
  Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  omega.topRows(m) = p.p * p.f;
  omega = (omega + omega.transpose()).eval();
  omega.topLeftCorner(m, m) += p.q;
  omega.bottomRightCorner(m, m) += (config_.d - 1.0) * p.q;
  omega += p.t * p.t * p.f.transpose() * p.rt * p.f;
  omega.topLeftCorner(m, m) -= p.rt;
  omega.topRightCorner(m, m) += p.rt;
  omega.bottomLeftCorner(m, m) += p.rt;
  omega.bottomRightCorner(m, m) -= p.rt;
  return omega;
}

void DesignNlp::Bounds(std::vector<double>* x_lo, std::vector<double>* x_hi) const {
  constexpr double kInf = 1e20;
  x_lo->assign(num_variables_, -kInf);
  x_hi->assign(num_variables_, kInf);
  for (int i = 0; i < 4; ++i) {
    (*x_lo)[i] = config_.gain_lo;
    (*x_hi)[i] = config_.gain_hi;
  }
  (*x_lo)[kTIndex] = 0.0;
  (*x_hi)[kTIndex] = config_.t_cap;
}

double DesignNlp::Objective(const double* x) const { return -x[kTIndex]; }

void DesignNlp::ObjectiveGradient(const double* x, double* grad) const {
  (void)x;
  std::fill(grad, grad + num_variables_, 0.0);
  grad[kTIndex] = -1.0;
}

void DesignNlp::Constraints(const double* x, double* g) const {
  const Point p = Unpack(x);
  const double eps = config_.epsilon;
  Eigen::Map<Eigen::VectorXd> out(g, num_constraints_);
  Eigen::MatrixXd c = Omega(x) + p.s * p.s.transpose();
  c.diagonal().array() += eps;
  Eigen::MatrixXd lyap = p.acl.transpose() * p.x + p.x * p.acl + p.w * p.w.transpose();
  lyap.diagonal().array() += eps;
  Eigen::VectorXd full = Eigen::VectorXd::Zero(num_constraints_);
  PackUpper(omega_rows_, c, &full);
  PackUpper(lyap_rows_, lyap, &full);
  full(norm_row_) = p.p.trace() + p.q.trace() + p.rt.trace() - 1.0;
  full(trace_row_) = p.x.trace() - 1.0;
  out = full;
}

void DesignNlp::Column(const Point& p, int v, Eigen::VectorXd* column) const {
  const int m = m_;
  const int m2 = 2 * m;
  column->setZero(num_constraints_);
  auto in = [v](const TriangleLayout& l) {
    return l.count() > 0 && v >= l.offset && v < l.offset + l.count();
  };
  // (row, col) of variable v in factor l.
  auto locate = [v](const TriangleLayout& l, int* row, int* col) {
    int rest = v - l.offset;
    int c = 0;
    while (rest >= l.size - c) {
      rest -= l.size - c;
      ++c;
    }
    *col = c;
    *row = c + rest;
  };
  auto omega_he_top = [&](const Eigen::MatrixXd& top) {  // He(e1' Y), Y m x 2m
    Eigen::MatrixXd z = Eigen::MatrixXd::Zero(m2, m2);
    z.topRows(m) = top;
    return Eigen::MatrixXd(z + z.transpose());
  };
  if (v < 4) {
    const Eigen::MatrixXd& bi = system_.B[v];
    Eigen::MatrixXd top = Eigen::MatrixXd::Zero(m, m2);
    top.rightCols(m) = p.p * bi;
    Eigen::MatrixXd d = omega_he_top(top);
    Eigen::MatrixXd y = Eigen::MatrixXd::Zero(m2, m2);
    y.bottomRows(m) = bi.transpose() * p.rt * p.f;
    d += p.t * p.t * (y + y.transpose());
    PackUpper(omega_rows_, d, column);
    PackUpper(lyap_rows_, bi.transpose() * p.x + p.x * bi, column);
    return;
  }
  if (v == kTIndex) {
    PackUpper(omega_rows_, 2.0 * p.t * p.f.transpose() * p.rt * p.f, column);
    return;
  }
  int a = 0, b = 0;
  if (in(lp_)) {
    locate(lp_, &a, &b);
    const Eigen::VectorXd l = p.lp.col(b);
    Eigen::MatrixXd top = Eigen::MatrixXd::Zero(m, m2);
    top.row(a) += l.transpose() * p.f;
    top += l * p.f.row(a);
    PackUpper(omega_rows_, omega_he_top(top), column);
    (*column)(norm_row_) = 2.0 * p.lp(a, b);
  } else if (in(lq_)) {
    locate(lq_, &a, &b);
    const Eigen::MatrixXd dq = Outer2(m, a, p.lq.col(b));
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m2, m2);
    d.topLeftCorner(m, m) = dq;
    d.bottomRightCorner(m, m) = (config_.d - 1.0) * dq;
    PackUpper(omega_rows_, d, column);
    (*column)(norm_row_) = 2.0 * p.lq(a, b);
  } else if (in(lr_)) {
    locate(lr_, &a, &b);
    const Eigen::VectorXd l = p.lr.col(b);
    const Eigen::VectorXd u = p.f.row(a).transpose();
    const Eigen::VectorXd fl = p.f.transpose() * l;
    Eigen::MatrixXd d = p.t * p.t * (u * fl.transpose() + fl * u.transpose());
    Eigen::VectorXd de(m2), dl(m2);
    de.setZero();
    de(a) = 1.0;
    de(m + a) = -1.0;
    dl << l, -l;
    d -= de * dl.transpose() + dl * de.transpose();
    PackUpper(omega_rows_, d, column);
    (*column)(norm_row_) = 2.0 * p.lr(a, b);
  } else if (in(s_)) {
    locate(s_, &a, &b);
    PackUpper(omega_rows_, Outer2(m2, a, p.s.col(b)), column);
  } else if (in(lm_)) {
    locate(lm_, &a, &b);
    const Eigen::MatrixXd dx = Outer2(m, a, p.lm.col(b));
    PackUpper(lyap_rows_, p.acl.transpose() * dx + dx * p.acl, column);
    (*column)(trace_row_) = 2.0 * p.lm(a, b);
  } else if (in(w_)) {
    locate(w_, &a, &b);
    PackUpper(lyap_rows_, Outer2(m, a, p.w.col(b)), column);
  } else {
    throw std::logic_error("DesignNlp::Column: variable out of range");
  }
}

void DesignNlp::BuildJacobianPattern() {
  jac_pattern_.assign(num_variables_, {});
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uni(0.3, 1.7);
  std::vector<std::vector<bool>> hit(num_variables_, std::vector<bool>(num_constraints_, false));
  for (int trial = 0; trial < 2; ++trial) {
    std::vector<double> x(num_variables_);
    for (double& xi : x) xi = uni(rng) * (uni(rng) > 1.0 ? 1.0 : -1.0);
    for (int i = 0; i < 5; ++i) x[i] = uni(rng);
    const Point p = Unpack(x.data());
    Eigen::VectorXd col;
    for (int v = 0; v < num_variables_; ++v) {
      Column(p, v, &col);
      for (int r = 0; r < num_constraints_; ++r) {
        if (col(r) != 0.0) hit[v][r] = true;
      }
    }
  }
  jac_rows_.clear();
  jac_cols_.clear();
  for (int v = 0; v < num_variables_; ++v) {
    for (int r = 0; r < num_constraints_; ++r) {
      if (hit[v][r]) {
        jac_pattern_[v].push_back(r);
        jac_rows_.push_back(r);
        jac_cols_.push_back(v);
      }
    }
  }
}

void DesignNlp::JacobianStructure(int* rows, int* cols) const {
  std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
  std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
}

void DesignNlp::JacobianValues(const double* x, double* values) const {
  const Point p = Unpack(x);
  Eigen::VectorXd col;
  int k = 0;
  for (int v = 0; v < num_variables_; ++v) {
    Column(p, v, &col);
    for (int r : jac_pattern_[v]) values[k++] = col(r);
  }
}

Eigen::MatrixXd DesignNlp::DenseJacobian(const double* x) const {
  const Point p = Unpack(x);
  Eigen::MatrixXd jac(num_constraints_, num_variables_);
  Eigen::VectorXd col;
  for (int v = 0; v < num_variables_; ++v) {
    Column(p, v, &col);
    jac.col(v) = col;
  }
  return jac;
}

namespace {

// Walks the Hessian's lower triangle in a fixed order, calling add(row, col, value).
template <typename Add>
void WalkFactorBlock(const TriangleLayout& l, const Eigen::MatrixXd& g, Add&& add) {
  for (int b = 0; b < l.size; ++b) {
    for (int c = b; c < l.size; ++c) {
      for (int a = c; a < l.size; ++a) add(l.Index(a, b), l.Index(c, b), 2.0 * g(a, c));
    }
  }
}

// Entries (L(a,b), col) of the column `col`: the lower triangle of `values` (m x m).
template <typename Add>
void WalkFactorColumn(const TriangleLayout& l, int col, const Eigen::MatrixXd& values, Add&& add) {
  for (int b = 0; b < l.size; ++b) {
    for (int a = b; a < l.size; ++a) add(l.Index(a, b), col, values(a, b));
  }
}

}  // namespace

void DesignNlp::BuildHessianPattern() {
  // The same walk as HessianValues, recording positions instead of values.
  hess_rows_.clear();
  hess_cols_.clear();
  const int m = m_;
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  auto add = [this](int row, int col, double) {
    hess_rows_.push_back(row);
    hess_cols_.push_back(col);
  };
  WalkFactorBlock(lp_, zero, add);
  WalkFactorBlock(lq_, zero, add);
  WalkFactorBlock(lr_, zero, add);
  WalkFactorBlock(s_, zero, add);
  WalkFactorBlock(lm_, zero, add);
  WalkFactorBlock(w_, zero, add);
  const Eigen::MatrixXd small = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) add(j, i, 0.0);
    add(kTIndex, i, 0.0);
    WalkFactorColumn(lp_, i, small, add);
    WalkFactorColumn(lr_, i, small, add);
    WalkFactorColumn(lm_, i, small, add);
  }
  add(kTIndex, kTIndex, 0.0);
  WalkFactorColumn(lr_, kTIndex, small, add);
}

void DesignNlp::HessianStructure(int* rows, int* cols) const {
  std::copy(hess_rows_.begin(), hess_rows_.end(), rows);
  std::copy(hess_cols_.begin(), hess_cols_.end(), cols);
}

void DesignNlp::HessianValues(const double* x, double obj_factor, const double* lambda,
                              double* values) const {
  (void)obj_factor;  // the objective is linear
  const Point p = Unpack(x);
  const int m = m_;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m, m);
  int k = 0;
  auto add = [&](int, int, double value) { values[k++] = value; };
  const Eigen::MatrixXd mult = Multipliers(lyap_rows_, lambda);  // Lyapunov rows
  const double mu_x = lambda[trace_row_];
  const Eigen::MatrixXd lam = Multipliers(omega_rows_, lambda);
  const double mu_n = lambda[norm_row_];
  const Eigen::MatrixXd l11 = lam.topLeftCorner(m, m);
  const Eigen::MatrixXd l12 = lam.topRightCorner(m, m);
  const Eigen::MatrixXd l21 = lam.bottomLeftCorner(m, m);
  const Eigen::MatrixXd l22 = lam.bottomRightCorner(m, m);
  const Eigen::MatrixXd mp = system_.A * l11 + p.b * l21;
  const Eigen::MatrixXd gp = mp + mp.transpose() + mu_n * eye;
  const Eigen::MatrixXd gq = l11 + (config_.d - 1.0) * l22 + mu_n * eye;
  const Eigen::MatrixXd flf = p.f * lam * p.f.transpose();
  const Eigen::MatrixXd gr = p.t * p.t * flf - (l11 - l12 - l21 + l22) + mu_n * eye;
  WalkFactorBlock(lp_, gp, add);
  WalkFactorBlock(lq_, gq, add);
  WalkFactorBlock(lr_, gr, add);
  WalkFactorBlock(s_, lam, add);
  const Eigen::MatrixXd gx = p.acl * mult + mult * p.acl.transpose() + mu_x * eye;
  WalkFactorBlock(lm_, gx, add);
  WalkFactorBlock(w_, mult, add);
  for (int i = 0; i < 4; ++i) {
    const Eigen::MatrixXd& bi = system_.B[i];
    const double t2 = p.t * p.t;
    for (int j = i; j < 4; ++j) {
      add(j, i, 2.0 * t2 * (p.rt * bi * l22 * system_.B[j].transpose()).trace());
    }
    const Eigen::MatrixXd ni = bi * (l21 * system_.A.transpose() + l22 * p.b.transpose());
    add(kTIndex, i, 4.0 * p.t * (p.rt * ni).trace());
    const Eigen::MatrixXd dgp = bi * l21 + l12 * bi.transpose();
    WalkFactorColumn(lp_, i, 2.0 * dgp * p.lp, add);
    WalkFactorColumn(lr_, i, 2.0 * t2 * (ni + ni.transpose()) * p.lr, add);
    WalkFactorColumn(lm_, i, 2.0 * (bi * mult + mult * bi.transpose()) * p.lm, add);
  }
  add(kTIndex, kTIndex, 2.0 * (p.rt * flf).trace());
  WalkFactorColumn(lr_, kTIndex, 4.0 * p.t * flf * p.lr, add);
}

bool DesignNlp::InitialPoint(const std::array<double, 4>& k, double t, const Eigen::MatrixXd& p_in,
                             const Eigen::MatrixXd& q_in, const Eigen::MatrixXd& rt_in,
                             const Eigen::MatrixXd& x_in, std::vector<double>* point) const {
  const double eps = config_.epsilon;
  const int m = m_;
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m, m);
  constexpr double kFloor = 1e-10;
  point->assign(num_variables_, 0.0);
  double* x = point->data();
  for (int i = 0; i < 4; ++i) x[i] = k[i];
  x[kTIndex] = t;
  bool ok = true;
  {
    const double scale = p_in.trace() + q_in.trace() + rt_in.trace();
    if (!(scale > 0.0)) throw std::invalid_argument("DesignNlp::InitialPoint: P, Q, Rt empty");
    lp_.Pack(Factor(p_in / scale - eps * eye, kFloor, &ok), x);
    lq_.Pack(Factor(q_in / scale - eps * eye, kFloor, &ok), x);
    lr_.Pack(Factor(rt_in / scale - eps * eye, kFloor, &ok), x);
    // Re-normalise exactly (the factors of clamped matrices may have moved the trace).
    const Point p0 = Unpack(x);
    const double tr = p0.p.trace() + p0.q.trace() + p0.rt.trace();
    if (std::abs(tr - 1.0) > 1e-12) {
      const double f = std::sqrt((1.0 - 3 * m * eps) / (tr - 3 * m * eps));
      for (const TriangleLayout* l : {&lp_, &lq_, &lr_}) {
        for (int i = l->offset; i < l->offset + l->count(); ++i) x[i] *= f;
      }
    }
    Eigen::MatrixXd minus = -Omega(x);
    minus.diagonal().array() -= eps;
    s_.Pack(Factor(minus, kFloor, &ok), x);
  }
  const Eigen::MatrixXd xs = x_in / x_in.trace();
  lm_.Pack(Factor(xs - eps * eye, kFloor, &ok), x);
  {
    const Point p0 = Unpack(x);
    const double f = std::sqrt((1.0 - m * eps) / (p0.x.trace() - m * eps));
    for (int i = lm_.offset; i < lm_.offset + lm_.count(); ++i) x[i] *= f;
  }
  const Point p1 = Unpack(x);
  Eigen::MatrixXd residual = -(p1.acl.transpose() * p1.x + p1.x * p1.acl);
  residual.diagonal().array() -= eps;
  w_.Pack(Factor(residual, kFloor, &ok), x);
  return ok;
}

}  // namespace formation
