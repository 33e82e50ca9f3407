#include "analysis/small_gain.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "analysis/dense_eigen.h"
#include "analysis/eigen_solvers.h"
#include "analysis/sdp.h"

namespace formation {
namespace {

using Complex = std::complex<double>;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// From this size on, complex solves go to LAPACK (dense_eigen.h): OpenBLAS's kernels are several
// times faster than Eigen's at 500 x 500; below, Eigen (the small fleets' figures unchanged to the
// last digit).
constexpr int kLapackMinSize = 64;

double MaxSingularValue(const Eigen::MatrixXcd& m) {
  if (m.size() == 0) return 0.0;
  if (m.rows() <= 16) return JacobiSingularValues(m)(0);
  // LAPACK's zgesdd from 17 x 17 on: at ring20's 20 x 20 Eigen's BDCSVD took a third of a
  // small-gain design (120.9 s -> 79.4 s), with the same figures.
  const double sigma = LargestSingularValue(m);
  if (std::isfinite(sigma)) return sigma;
  return JacobiSingularValues(m)(0);
}

double MaxSingularValue(const Eigen::MatrixXd& m) {
  if (m.size() == 0) return 0.0;
  if (m.rows() >= kLapackMinSize) {  // one-sided Jacobi takes seconds at 500 x 500
    const double sigma = LargestSingularValue(Eigen::MatrixXcd(m.cast<Complex>()));
    if (std::isfinite(sigma)) return sigma;
  }
  return JacobiSingularValues(m)(0);
}

// max Re eig < -1e-9 (1 + |A|_F): the threshold of StableWithoutDelay (delay_system.h).
// *poles (when given) gets the eigenvalues.
bool Hurwitz(const Eigen::MatrixXd& a, bool* failed, Eigen::VectorXcd* poles = nullptr) {
  int info = 0;
  const Eigen::VectorXcd eig = DenseEigenvalues(a, &info);
  *failed = info != 0;
  if (poles != nullptr) *poles = eig;
  return !*failed && eig.real().maxCoeff() < -1e-9 * (1.0 + a.norm());
}

// Frequencies to start from: a logarithmic grid spanning the poles' moduli a decade either side,
// plus the imaginary parts of the lightly damped poles (resonances).
std::vector<double> PoleGrid(const Eigen::VectorXcd& poles, int points_per_decade) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  std::vector<double> resonances;
  for (const Complex& p : poles) {
    const double r = std::abs(p);
    if (r == 0.0) continue;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    if (p.imag() > 0.0 && -p.real() < 0.3 * r) resonances.push_back(p.imag());
  }
  if (!(hi > 0.0)) lo = hi = 1.0;
  lo /= 10.0;
  hi *= 10.0;
  const int points =
      std::max(2, static_cast<int>(std::ceil(points_per_decade * std::log10(hi / lo))));
  std::vector<double> grid;
  for (int i = 0; i <= points; ++i) grid.push_back(lo * std::pow(hi / lo, double(i) / points));
  // At most 60 resonances, the least damped first would be better; the evenly thinned set is
  // enough: the grid is a start, not the guarantee.
  const size_t stride = std::max<size_t>(1, resonances.size() / 60);
  for (size_t i = 0; i < resonances.size(); i += stride) grid.push_back(resonances[i]);
  std::sort(grid.begin(), grid.end());
  return grid;
}

// Golden-section search for a local maximum of f on [a, b] (in log omega).
double GoldenMaximum(const std::function<double(double)>& f, double a, double b, int iterations,
                     double* best_value) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double la = std::log(a), lb = std::log(b);
  double x1 = lb - r * (lb - la), x2 = la + r * (lb - la);
  double f1 = f(std::exp(x1)), f2 = f(std::exp(x2));
  for (int i = 0; i < iterations; ++i) {
    if (f1 > f2) {
      lb = x2;
      x2 = x1;
      f2 = f1;
      x1 = lb - r * (lb - la);
      f1 = f(std::exp(x1));
    } else {
      la = x1;
      x1 = x2;
      f1 = f2;
      x2 = la + r * (lb - la);
      f2 = f(std::exp(x2));
    }
  }
  *best_value = std::max(f1, f2);
  return std::exp(f1 > f2 ? x1 : x2);
}

// The grid's lower bound: the largest sampled gain, refined around the three highest local maxima;
// it stops as soon as a sample reaches stop_above.
void GridLowerBound(const std::function<double(double)>& sigma, const std::vector<double>& grid,
                    double stop_above, HinfNormResult* result) {
  std::vector<double> values(grid.size());
  for (size_t i = 0; i < grid.size(); ++i) {
    values[i] = sigma(grid[i]);
    if (values[i] >= stop_above) {
      result->lower = values[i];
      result->peak_frequency = grid[i];
      return;
    }
  }
  std::vector<size_t> maxima;
  for (size_t i = 0; i < grid.size(); ++i) {
    const bool left = i == 0 || values[i] >= values[i - 1];
    const bool right = i + 1 == grid.size() || values[i] >= values[i + 1];
    if (left && right) maxima.push_back(i);
    if (values[i] > result->lower) {
      result->lower = values[i];
      result->peak_frequency = grid[i];
    }
  }
  std::sort(maxima.begin(), maxima.end(),
            [&](size_t a, size_t b) { return values[a] > values[b]; });
  for (size_t k = 0; k < maxima.size() && k < 3; ++k) {
    const size_t i = maxima[k];
    const double a = i == 0 ? grid[0] / 2.0 : grid[i - 1];
    const double b = i + 1 == grid.size() ? grid[i] * 2.0 : grid[i + 1];
    double value = 0.0;
    const double omega = GoldenMaximum(sigma, a, b, 30, &value);
    if (value > result->lower) {
      result->lower = value;
      result->peak_frequency = omega;
    }
  }
}

// ---- Scaling search on a fixed set of frequency responses G_k ----

// Full symmetric X: is there X > 0 with G_k* X G_k < gamma^2 X for all k? (margin SDP; the
// returned X has tr X = m).
bool FullScalingFeasible(const std::vector<Eigen::MatrixXcd>& g, double gamma, Eigen::MatrixXd* x) {
  const int m = static_cast<int>(g.front().rows());
  // Variables: X(i, j), i <= j, except X(0, 0) = m - sum_{i>0} X(i, i); then t.
  std::vector<std::pair<int, int>> entries;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i <= j; ++i) {
      if (i == 0 && j == 0) continue;
      entries.push_back({i, j});
    }
  }
  const int num_x = static_cast<int>(entries.size());
  const int t_var = num_x;
  auto basis = [&](int v) {  // X as a function of variable v (the constant part for v = -1)
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(m, m);
    if (v < 0) {
      e(0, 0) = m;
      return e;
    }
    const auto [i, j] = entries[v];
    if (i == j) {
      e(i, i) = 1.0;
      e(0, 0) = -1.0;
    } else {
      e(i, j) = e(j, i) = 1.0;
    }
    return e;
  };
  SdpProblem problem;
  problem.num_vars = num_x + 1;
  problem.objective = Eigen::VectorXd::Zero(num_x + 1);
  problem.objective(t_var) = -1.0;
  auto add = [](AffineSymmetricMatrix* block, int var, const Eigen::MatrixXd& f) {
    for (int c = 0; c < f.cols(); ++c) {
      for (int r = 0; r <= c; ++r) {
        if (f(r, c) != 0.0) block->Add(var < 0 ? LmiEntry::kConstant : var, r, c, f(r, c));
      }
    }
  };
  {
    AffineSymmetricMatrix block(m);  // X - t I >= 0
    for (int v = -1; v < num_x; ++v) add(&block, v, basis(v));
    block.AddIdentity(t_var, -1.0);
    problem.blocks.push_back(std::move(block));
  }
  const double g2 = gamma * gamma;
  for (const Eigen::MatrixXcd& gk : g) {
    AffineSymmetricMatrix block(2 * m);  // [Re M, -Im M; Im M, Re M] - t I >= 0
    for (int v = -1; v < num_x; ++v) {
      const Eigen::MatrixXd e = basis(v);
      const Eigen::MatrixXcd hm = g2 * e.cast<Complex>() - gk.adjoint() * e.cast<Complex>() * gk;
      Eigen::MatrixXd real(2 * m, 2 * m);
      real << hm.real(), -hm.imag(), hm.imag(), hm.real();
      add(&block, v, 0.5 * (real + real.transpose()));
    }
    block.AddIdentity(t_var, -1.0);
    problem.blocks.push_back(std::move(block));
  }
  const SdpResult solved = SolveSdp(problem);
  if (solved.status != SdpStatus::kSolved && solved.status != SdpStatus::kReducedAccuracy) {
    return false;
  }
  if (!(solved.y(t_var) > 1e-9)) return false;
  Eigen::MatrixXd value = basis(-1);
  for (int v = 0; v < num_x; ++v) value += solved.y(v) * basis(v);
  *x = value;
  return true;
}

Eigen::MatrixXd FullScaling(const std::vector<Eigen::MatrixXcd>& g, double unscaled_peak) {
  const int m = static_cast<int>(g.front().rows());
  double lo = 0.0;  // no similarity goes below the spectral radius
  for (const Eigen::MatrixXcd& gk : g) {
    lo = std::max(
        lo,
        EigenEigenvalues(gk).cwiseAbs().maxCoeff());
  }
  double hi = unscaled_peak * 1.001;
  Eigen::MatrixXd best = Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd x;
  if (!FullScalingFeasible(g, hi, &x)) return best;
  best = x;
  lo = std::min(lo, hi);
  while (hi - lo > 2e-4 * hi) {
    const double mid = 0.5 * (lo + hi);
    if (FullScalingFeasible(g, mid, &x)) {
      hi = mid;
      best = x;
    } else {
      lo = mid;
    }
  }
  return best;
}

// Top singular triplet of M: exact SVD for small M (Jacobi below 16 columns, LAPACK's
// divide and conquer to 100; Eigen's BDCSVD did the same split but cost 110 s of compile time
// under the sanitizers), warm-started power iteration otherwise.
double TopSingular(const Eigen::MatrixXcd& m, Eigen::VectorXcd* u, Eigen::VectorXcd* v) {
  if (m.cols() < 16) return JacobiTopSingularTriplet(m, u, v);
  if (m.rows() <= 100) {
    const double sigma = LargestSingularTriplet(m, u, v);
    if (std::isfinite(sigma)) return sigma;
    return JacobiTopSingularTriplet(m, u, v);
  }
  if (v->size() != m.cols()) *v = Eigen::VectorXcd::Ones(m.cols()).normalized();
  double sigma = 0.0;
  for (int it = 0; it < 500; ++it) {
    Eigen::VectorXcd mv = m * *v;
    const double s = mv.norm();
    if (s == 0.0) break;
    *u = mv / s;
    Eigen::VectorXcd w = m.adjoint() * *u;
    *v = w.normalized();
    const bool done = std::abs(s - sigma) <= 1e-12 * s;
    sigma = s;
    if (done) break;
  }
  *u = m * *v;
  sigma = u->norm();
  if (sigma > 0.0) *u /= sigma;
  return sigma;
}

// Diagonal X = diag(e^{2d}): BFGS on the soft-max of log sigma_max(e^D G_k e^-D), smoothing
// mu = 0.02 -> 0.005 -> 0.001. A level stops once ten iterations together lowered its objective
// by less than 1e-4 (0.01 % of the gain, so of T): at 500 drones the search crept on for 120
// iterations (six minutes) to gain 0.011 %.
Eigen::MatrixXd DiagonalScaling(const std::vector<Eigen::MatrixXcd>& g, int iterations) {
  const int m = static_cast<int>(g.front().rows());
  const int count = static_cast<int>(g.size());
  std::vector<Eigen::VectorXcd> warm_u(count), warm_v(count);
  auto evaluate = [&](const Eigen::VectorXd& d, double mu, Eigen::VectorXd* gradient) {
    const Eigen::VectorXd e = d.array().exp(), ei = (-d).array().exp();
    std::vector<double> logs(count);
    std::vector<Eigen::VectorXd> grads(count);
    for (int k = 0; k < count; ++k) {
      const Eigen::MatrixXcd scaled = e.asDiagonal() * g[k] * ei.asDiagonal();
      const double s = TopSingular(scaled, &warm_u[k], &warm_v[k]);
      logs[k] = std::log(std::max(s, 1e-300));
      grads[k] = warm_u[k].cwiseAbs2() - warm_v[k].cwiseAbs2();
    }
    const double top = *std::max_element(logs.begin(), logs.end());
    double sum = 0.0;
    gradient->setZero(m);
    for (int k = 0; k < count; ++k) {
      const double w = std::exp((logs[k] - top) / mu);
      sum += w;
      *gradient += w * grads[k];
    }
    *gradient /= sum;
    return top + mu * std::log(sum);
  };
  Eigen::VectorXd d = Eigen::VectorXd::Zero(m);
  for (double mu : {0.02, 0.005, 0.001}) {
    Eigen::MatrixXd h = Eigen::MatrixXd::Identity(m, m);  // inverse Hessian estimate
    Eigen::VectorXd grad;
    double f = evaluate(d, mu, &grad);
    std::vector<double> history = {f};  // f after each iteration of this level
    for (int it = 0; it < iterations && grad.norm() > 1e-9; ++it) {
      Eigen::VectorXd step = -h * grad;
      if (step.dot(grad) >= 0.0) {
        h.setIdentity();
        step = -grad;
      }
      const double cap = 1.0 / std::max(1.0, step.cwiseAbs().maxCoeff());  // |step| <= 1 in log
      step *= cap;
      double alpha = 1.0;
      Eigen::VectorXd next_grad;
      double next = 0.0;
      bool accepted = false;
      for (int ls = 0; ls < 20; ++ls) {
        next = evaluate(d + alpha * step, mu, &next_grad);
        if (next <= f + 1e-4 * alpha * step.dot(grad)) {
          accepted = true;
          break;
        }
        alpha *= 0.5;
      }
      if (!accepted) break;
      const Eigen::VectorXd s = alpha * step, y = next_grad - grad;
      const double sy = s.dot(y);
      if (sy > 1e-12) {
        const Eigen::VectorXd hy = h * y;
        h += ((sy + y.dot(hy)) / (sy * sy)) * s * s.transpose() -
             (hy * s.transpose() + s * hy.transpose()) / sy;
      }
      d += s;
      grad = next_grad;
      if (f - next < 1e-10 * std::abs(f) + 1e-14) {
        f = next;
        break;
      }
      f = next;
      history.push_back(f);
      if (history.size() > 10 && history[history.size() - 11] - f < 1e-4) break;
    }
  }
  d.array() -= d.mean();
  Eigen::VectorXd x = (2.0 * d).array().exp();
  x *= m / x.sum();
  return x.asDiagonal();
}

// G(j omega) = s Q (s^3 I + Q)^-1 with Q = k3 s^2 I + s velocity + k1 L, as G' = P'^-1 (s Q)'.
Eigen::MatrixXcd ConsensusResponse(const Eigen::MatrixXcd& l, const Eigen::MatrixXcd& velocity,
                                   const Gains& gains, double omega) {
  const Complex s(0.0, omega);
  Eigen::MatrixXcd q = s * velocity + gains.k1 * l;
  q.diagonal().array() += gains.k3 * s * s;
  Eigen::MatrixXcd p = q;
  p.diagonal().array() += s * s * s;
  if (p.rows() >= kLapackMinSize) {
    int info = 0;
    Eigen::MatrixXcd g = DenseSolve(p.transpose(), (s * q).transpose(), &info);
    if (info == 0) return g.transpose();
  }
  return p.transpose().partialPivLu().solve((s * q).transpose()).transpose();
}

}  // namespace

std::string ToString(HinfTestStatus status) {
  switch (status) {
    case HinfTestStatus::kBelow:
      return "below";
    case HinfTestStatus::kNotBelow:
      return "not_below";
    case HinfTestStatus::kSolverFailed:
      return "solver_failed";
  }
  return "unknown";
}

std::string ToString(SmallGainScaling scaling) {
  switch (scaling) {
    case SmallGainScaling::kAuto:
      return "auto";
    case SmallGainScaling::kNone:
      return "none";
    case SmallGainScaling::kDiagonal:
      return "diagonal";
    case SmallGainScaling::kFull:
      return "full";
  }
  return "unknown";
}

std::string ToString(SmallGainStatus status) {
  switch (status) {
    case SmallGainStatus::kCertified:
      return "certified";
    case SmallGainStatus::kNotCertified:
      return "not_certified";
    case SmallGainStatus::kSolverFailed:
      return "solver_failed";
    case SmallGainStatus::kUnstableWithoutDelay:
      return "unstable_without_delay";
  }
  return "unknown";
}

StateSpace SmallGainLoop(const DelaySystem& system) {
  ValidateDelaySystem(system, "small-gain loop");
  std::vector<int> rows;
  for (int i = 0; i < system.size(); ++i) {
    if (system.B.row(i).cwiseAbs().maxCoeff() > 0.0) rows.push_back(i);
  }
  if (rows.empty()) throw std::invalid_argument("SmallGainLoop: B = 0 (no delayed term)");
  const int n = system.size(), m = static_cast<int>(rows.size());
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, m), k(m, n);
  for (int c = 0; c < m; ++c) {
    e(rows[c], c) = 1.0;
    k.row(c) = system.B.row(rows[c]);
  }
  StateSpace g;
  g.A = system.A + system.B;
  g.B = e;
  g.C = -k * g.A;
  g.D = -k * e;
  return g;
}

Eigen::MatrixXcd FrequencyResponse(const StateSpace& g, double omega) {
  Eigen::MatrixXcd t = -g.A.cast<Complex>();
  t.diagonal().array() += Complex(0.0, omega);
  return g.D.cast<Complex>() + g.C.cast<Complex>() * t.partialPivLu().solve(g.B.cast<Complex>());
}

Eigen::MatrixXcd ConsensusFrequencyResponse(const Topology& topology, const Gains& gains,
                                            double omega) {
  const Eigen::MatrixXcd l = InNeighbourLaplacian(topology).cast<Complex>();
  return ConsensusResponse(l, gains.k2 * l + gains.k4 * InformedMatrix(topology).cast<Complex>(),
                           gains, omega);
}

HinfTest HinfNormBelow(const StateSpace& g, double gamma, const GainResponse& response) {
  if (!(gamma > 0.0) || !std::isfinite(gamma)) {
    throw std::invalid_argument("HinfNormBelow: gamma must be positive and finite");
  }
  HinfTest test;
  test.gamma = gamma;
  const double sigma_d = MaxSingularValue(g.D);
  if (sigma_d >= gamma) {  // the norm is at least sigma_max(D), its value at omega = infinity
    test.status = HinfTestStatus::kNotBelow;
    test.witness_gain = sigma_d;
    test.witness_frequency = std::numeric_limits<double>::infinity();
    return test;
  }
  const int n = g.states(), m = g.channels();
  const Eigen::MatrixXd r = gamma * gamma * Eigen::MatrixXd::Identity(m, m) - g.D.transpose() * g.D;
  const Eigen::LLT<Eigen::MatrixXd> r_llt(r);
  const Eigen::MatrixXd rinv_dt_c = r_llt.solve(g.D.transpose() * g.C);
  const Eigen::MatrixXd ah = g.A + g.B * rinv_dt_c;
  Eigen::MatrixXd h(2 * n, 2 * n);
  h.topLeftCorner(n, n) = ah;
  h.topRightCorner(n, n) = g.B * r_llt.solve(g.B.transpose());
  h.bottomLeftCorner(n, n) = -(g.C.transpose() * g.C + g.C.transpose() * g.D * rinv_dt_c);
  h.bottomRightCorner(n, n) = -ah.transpose();
  int info = 0;
  const Eigen::VectorXcd eig = DenseEigenvalues(h, &info);
  if (info != 0 || !eig.allFinite()) {
    test.status = HinfTestStatus::kSolverFailed;
    return test;
  }
  const double h1 = h.cwiseAbs().colwise().sum().maxCoeff();
  const GainResponse evaluate =
      response ? response : [&g](double omega) { return FrequencyResponse(g, omega); };
  test.min_axis_distance = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> near;  // (relative distance, frequency)
  for (const Complex& lambda : eig) {
    const double scale = std::abs(lambda) + 1e-3 * h1;
    const double distance = std::abs(lambda.real()) / scale;
    test.min_axis_distance = std::min(test.min_axis_distance, distance);
    if (lambda.imag() < 0.0) continue;  // conjugates
    if (distance <= kAxisTolerance) test.axis_frequencies.push_back(lambda.imag());
    if (std::abs(lambda.real()) <= 1e-3 * std::abs(lambda))
      near.push_back({distance, lambda.imag()});
  }
  // Witness search: the gain at the (near-)axis eigenvalues' frequencies, the closest 20 first.
  std::sort(near.begin(), near.end());
  if (near.size() > 20) near.resize(20);
  for (const auto& [distance, omega] : near) {
    const double gain = MaxSingularValue(evaluate(std::max(omega, 1e-12)));
    if (gain > test.witness_gain) {
      test.witness_gain = gain;
      test.witness_frequency = omega;
    }
  }
  std::sort(test.axis_frequencies.begin(), test.axis_frequencies.end());
  test.status = test.axis_frequencies.empty() && test.witness_gain < gamma
                    ? HinfTestStatus::kBelow
                    : HinfTestStatus::kNotBelow;
  return test;
}

HinfNormResult HinfNorm(const StateSpace& g, const HinfNormOptions& options,
                        const GainResponse& response, const std::vector<double>& grid) {
  if (!(options.tolerance > 0.0) || options.points_per_decade < 1 || options.max_iterations < 1) {
    throw std::invalid_argument("HinfNorm: tolerance > 0, points_per_decade >= 1, iterations >= 1");
  }
  HinfNormResult result;
  const GainResponse evaluate =
      response ? response : [&g](double omega) { return FrequencyResponse(g, omega); };
  auto sigma = [&](double omega) {
    ++result.frequency_evaluations;
    return MaxSingularValue(evaluate(omega));
  };
  result.lower = MaxSingularValue(g.D);
  result.peak_frequency = std::numeric_limits<double>::infinity();
  if (grid.empty()) {
    int info = 0;
    GridLowerBound(sigma, PoleGrid(DenseEigenvalues(g.A, &info), options.points_per_decade),
                   options.stop_above, &result);
  } else {
    GridLowerBound(sigma, grid, options.stop_above, &result);
  }
  if (result.lower >= options.stop_above) {
    result.status = HinfNormStatus::kAbove;
    return result;
  }
  double widen = 1.0;  // grows when a test brings no progress (numerical trouble near the axis)
  for (int it = 0; it < options.max_iterations; ++it) {
    const double gamma = (1.0 + widen * options.tolerance) * result.lower;
    const HinfTest test = HinfNormBelow(g, gamma, evaluate);
    ++result.hamiltonian_tests;
    if (test.status == HinfTestStatus::kSolverFailed) return result;
    if (test.status == HinfTestStatus::kBelow) {
      result.upper = gamma;
      result.status = HinfNormStatus::kConverged;
      return result;
    }
    const double before = result.lower;
    if (test.witness_gain > result.lower) {
      result.lower = test.witness_gain;
      result.peak_frequency = test.witness_frequency;
    }
    const std::vector<double>& w = test.axis_frequencies;
    for (size_t i = 0; i + 1 < w.size(); ++i) {  // Bruinsma-Steinbuch midpoints
      const double mid = 0.5 * (w[i] + w[i + 1]);
      const double value = sigma(mid);
      if (value > result.lower) {
        result.lower = value;
        result.peak_frequency = mid;
      }
    }
    if (result.lower >= options.stop_above) {
      result.status = HinfNormStatus::kAbove;
      return result;
    }
    if (!(result.lower > before * (1.0 + 1e-3 * options.tolerance))) widen *= 4.0;
  }
  return result;
}

StateSpace ScaledLoop(const StateSpace& g, const Eigen::MatrixXd& x) {
  const Eigen::LLT<Eigen::MatrixXd> llt(x);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("ScaledLoop: X not positive");
  const Eigen::MatrixXd w = llt.matrixU();
  const Eigen::MatrixXd wi = w.inverse();
  return StateSpace{g.A, g.B * wi, w * g.C, w * g.D * wi};
}

bool VerifySmallGain(const StateSpace& g, const Eigen::MatrixXd& x, double t, HinfTest* test) {
  if (!(t > 0.0) || !std::isfinite(t)) throw std::invalid_argument("VerifySmallGain: t > 0");
  bool failed = false;
  if (!Hurwitz(g.A, &failed)) {
    if (test != nullptr) *test = HinfTest{};
    return false;
  }
  const HinfTest result = HinfNormBelow(ScaledLoop(g, x), 1.0 / t);
  if (test != nullptr) *test = result;
  return result.status == HinfTestStatus::kBelow;
}

namespace {

SmallGainResult Certify(const StateSpace& g, const GainResponse& response,
                        const SmallGainOptions& options) {
  const auto start = Clock::now();
  SmallGainResult result;
  result.states = g.states();
  result.channels = g.channels();
  const int m = g.channels();
  result.x = Eigen::MatrixXd::Identity(m, m);
  bool failed = false;
  Eigen::VectorXcd poles;
  const bool stable = Hurwitz(g.A, &failed, &poles);
  if (failed) {
    result.status = SmallGainStatus::kSolverFailed;
    result.reason = "LAPACK failed on the eigenvalues of the delay-free loop";
    result.seconds = SecondsSince(start);
    return result;
  }
  if (!stable) {
    result.status = SmallGainStatus::kUnstableWithoutDelay;
    result.reason = "the delay-free loop A + B is not Hurwitz";
    result.seconds = SecondsSince(start);
    return result;
  }
  const HinfNormResult unscaled =
      HinfNorm(g, options.norm, response, PoleGrid(poles, options.norm.points_per_decade));
  result.hamiltonian_tests += unscaled.hamiltonian_tests;
  if (unscaled.status != HinfNormStatus::kConverged) {
    result.status = SmallGainStatus::kSolverFailed;
    result.reason = "the Hamiltonian test did not converge (unscaled)";
    result.seconds = SecondsSince(start);
    return result;
  }
  result.unscaled_t_s = 1.0 / unscaled.upper;
  result.gain_upper = unscaled.upper;
  result.gain_lower = unscaled.lower;
  result.peak_frequency = unscaled.peak_frequency;

  SmallGainScaling scaling = options.scaling;
  if (scaling == SmallGainScaling::kAuto) {
    scaling = m <= options.full_scaling_max_channels ? SmallGainScaling::kFull
                                                     : SmallGainScaling::kDiagonal;
  }
  if (scaling != SmallGainScaling::kNone && m > 1) {
    const auto scaling_start = Clock::now();
    // The scaling grid: the frequencies where the unscaled gain is within 70 % of its peak (at
    // most 60, the highest), and the peak itself.
    std::vector<double> grid = PoleGrid(poles, options.scaling_points_per_decade);
    grid.push_back(unscaled.peak_frequency);
    std::vector<std::pair<double, double>> gains;
    std::vector<Eigen::MatrixXcd> responses;
    for (double omega : grid) {
      if (!std::isfinite(omega)) continue;
      Eigen::MatrixXcd gk = response(omega);
      gains.push_back({MaxSingularValue(gk), omega});
    }
    std::sort(gains.rbegin(), gains.rend());
    for (const auto& [gain, omega] : gains) {
      if (gain < 0.3 * unscaled.lower || responses.size() >= 60) break;
      responses.push_back(response(omega));
    }
    Eigen::MatrixXd x = Eigen::MatrixXd::Identity(m, m);
    if (!responses.empty()) {
      x = scaling == SmallGainScaling::kFull
              ? FullScaling(responses, unscaled.lower)
              : DiagonalScaling(responses, options.diagonal_iterations);
    }
    result.scaling_seconds = SecondsSince(scaling_start);
    const auto verify_start = Clock::now();
    const Eigen::LLT<Eigen::MatrixXd> llt(x);
    if (llt.info() == Eigen::Success) {
      const Eigen::MatrixXd w = llt.matrixU();
      const Eigen::MatrixXd wi = w.inverse();
      const bool diagonal = w.isDiagonal(0.0) && wi.isDiagonal(0.0);
      const GainResponse scaled_response = [&](double omega) {
        // A diagonal W in O(m^2) (the same numbers as the dense products, whose other terms are
        // exact zeros).
        if (diagonal) {
          return Eigen::MatrixXcd(w.diagonal().asDiagonal() * response(omega) *
                                  wi.diagonal().asDiagonal());
        }
        return Eigen::MatrixXcd(w.cast<Complex>() * response(omega) * wi.cast<Complex>());
      };
      // A scaled loop whose measured gain already reaches the unscaled certified bound cannot
      // improve on it: its Hamiltonian tests are skipped (kAbove).
      HinfNormOptions norm = options.norm;
      norm.stop_above = result.gain_upper;
      const HinfNormResult scaled = HinfNorm(ScaledLoop(g, x), norm, scaled_response,
                                             PoleGrid(poles, options.norm.points_per_decade));
      result.hamiltonian_tests += scaled.hamiltonian_tests;
      if (scaled.status == HinfNormStatus::kConverged && scaled.upper < result.gain_upper) {
        result.gain_upper = scaled.upper;
        result.gain_lower = scaled.lower;
        result.peak_frequency = scaled.peak_frequency;
        result.scaling = scaling;
        result.x = x;
      }
    }
    result.verify_seconds = SecondsSince(verify_start);
  }
  // The reported T = 1 / gamma (rounded down) rests on the Hamiltonian test that passed at gamma
  // for this X, within HinfNorm (A Hurwitz was checked above): re-running VerifySmallGain would
  // repeat the same eigenvalue problem (a 2 (3n - 1) square one: minutes at 500 drones).
  result.status = SmallGainStatus::kCertified;
  result.t_max_s = std::nextafter(1.0 / result.gain_upper, 0.0);
  result.seconds = SecondsSince(start);
  return result;
}

}  // namespace

SmallGainResult SmallGainTmax(const DelaySystem& system, const SmallGainOptions& options) {
  return SmallGainTmax(SmallGainLoop(system), options);
}

SmallGainResult SmallGainTmax(const StateSpace& g, const SmallGainOptions& options) {
  return Certify(
      g, [&g](double omega) { return FrequencyResponse(g, omega); }, options);
}

SmallGainResult SmallGainTmax(const Topology& topology, const Gains& gains,
                              const SmallGainOptions& options) {
  const StateSpace g = SmallGainLoop(ReducedConsensusSystem(topology, gains));
  const Eigen::MatrixXcd l = InNeighbourLaplacian(topology).cast<Complex>();
  const Eigen::MatrixXcd velocity =
      gains.k2 * l + gains.k4 * InformedMatrix(topology).cast<Complex>();
  const GainResponse response = [&](double omega) {
    return ConsensusResponse(l, velocity, gains, omega);
  };
  return Certify(g, response, options);
}

}  // namespace formation
