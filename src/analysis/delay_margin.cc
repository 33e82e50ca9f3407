#include "analysis/delay_margin.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "analysis/dense_eigen.h"
#include "analysis/eigen_solvers.h"
#include "base/demand.h"

namespace formation {
namespace {

using Complex = std::complex<double>;

struct SweepPoint {
  double omega = 0.0;
  int count = 0;      // eigenvalues of M(omega) with |mu| > 1
  double dist = 0.0;  // min ||mu| - 1|
  Eigen::VectorXcd mu;
};

// The eigenvalues mu of M(omega) whose unit-circle crossings the sweep locates.
using MuFunction = std::function<Eigen::VectorXcd(double omega)>;

SweepPoint EvaluateSweep(const MuFunction& mu_of, double omega) {
  SweepPoint point;
  point.omega = omega;
  point.mu = mu_of(omega);
  point.dist = std::numeric_limits<double>::infinity();
  for (const Complex& mu : point.mu) {
    if (std::abs(mu) > 1.0) ++point.count;
    point.dist = std::min(point.dist, std::abs(std::abs(mu) - 1.0));
  }
  return point;
}

// mu = eig (j omega I - A)^-1 B.
Eigen::VectorXcd StateSpaceMu(const DelaySystem& system, double omega) {
  const int n = system.size();
  for (int attempt = 0;; ++attempt) {
    Eigen::MatrixXcd t = Complex(0.0, omega) * Eigen::MatrixXcd::Identity(n, n);
    t -= system.A.cast<Complex>();
    const Eigen::MatrixXcd m = t.partialPivLu().solve(system.B.cast<Complex>());
    if (m.allFinite() || attempt == 3) {
      return EigenEigenvalues(m);
    }
    omega *= 1.0 + 1e-9;  // j omega is an eigenvalue of A: step off it
  }
}

// The k eigenvalues closest to the unit circle (in | |mu| - 1 |).
std::vector<Complex> ClosestToCircle(const Eigen::VectorXcd& mu, size_t k) {
  std::vector<Complex> mus(mu.begin(), mu.end());
  k = std::min(k, mus.size());
  std::partial_sort(mus.begin(), mus.begin() + k, mus.end(), [](Complex x, Complex y) {
    return std::abs(std::abs(x) - 1.0) < std::abs(std::abs(y) - 1.0);
  });
  mus.resize(k);
  return mus;
}

// The element of `mu` nearest to z.
Complex Nearest(const Eigen::VectorXcd& mu, Complex z) {
  Eigen::Index i = 0;
  (mu.array() - z).abs().minCoeff(&i);
  return mu(i);
}

// arg in [0, 2 pi).
double Angle(Complex z) {
  const double angle = std::arg(z);
  return angle < 0.0 ? angle + 2.0 * std::numbers::pi : angle;
}

struct Crossing {
  double omega;
  double tau;
};

class Sweeper {
 public:
  explicit Sweeper(MuFunction mu_of) : mu_of_(std::move(mu_of)) {}

  // A grid cell [a, b]: locate its count changes; a cell whose eigenvalues come close to the unit
  // circle at both ends without a change may hide a pair of crossings, so it is subdivided (up
  // to twice, into 4) first.
  void Cell(const SweepPoint& a, const SweepPoint& b, int depth) {
    if (a.count != b.count) {
      pending_.push_back({a, b});
    } else if (depth < 2 && std::max(a.dist, b.dist) < 0.05) {
      SweepPoint left = a;
      for (int i = 1; i <= 4; ++i) {
        const SweepPoint right =
            i == 4 ? b : EvaluateSweep(mu_of_, a.omega + (b.omega - a.omega) * i / 4);
        Cell(left, right, depth + 1);
        left = right;
      }
    }
  }

  // Locates the cells whose count changed: all of them, or (prioritised) in the order of a lower
  // estimate of their crossing delay, until that estimate exceeds the smallest delay located. The
  // estimate: for each of the k + 1 eigenvalues closest to the circle at either end of the cell (k
  // the count's change) and its nearest eigenvalue at the other end, (the smaller argument of the
  // two - 3 x its change across the cell - 0.02 rad) / the cell's upper frequency. A heuristic (an
  // eigenvalue's argument moves smoothly across a cell of the 200-per-decade grid); the check
  // (VerifyConsensusMargin) catches a miss.
  void LocatePending(bool prioritised) {
    width_ = prioritised ? 1e-10 : 1e-14;  // Newton polishes the located crossing anyway
    guided_ = prioritised;
    if (!prioritised) {
      for (const auto& [a, b] : pending_) Locate(a, b, false);
      pending_.clear();
      return;
    }
    std::vector<std::pair<double, size_t>> order;
    for (size_t i = 0; i < pending_.size(); ++i) {
      double estimate = std::numeric_limits<double>::infinity();
      const auto& [a, b] = pending_[i];
      const size_t take = std::abs(b.count - a.count) + 1;
      for (const auto& [p, other] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
        for (const Complex& mu : ClosestToCircle(p->mu, take)) {
          const Complex match = Nearest(other->mu, mu);
          const double change =
              std::abs(std::remainder(std::arg(match) - std::arg(mu), 2.0 * std::numbers::pi));
          const double angle = std::min(Angle(mu), Angle(match)) - 3.0 * change - 0.02;
          estimate = std::min(estimate, std::max(0.0, angle) / b.omega);
        }
      }
      order.push_back({std::isfinite(estimate) ? estimate : 0.0, i});
    }
    std::sort(order.begin(), order.end());
    for (const auto& [estimate, i] : order) {
      double best = std::numeric_limits<double>::infinity();
      for (const Crossing& c : crossings_) {
        if (c.tau > 1e-12) best = std::min(best, c.tau);
      }
      if (estimate > best) break;
      Locate(pending_[i].first, pending_[i].second, true);
    }
    pending_.clear();
  }

  const std::vector<Crossing>& crossings() const { return crossings_; }
  int evaluations() const { return evaluations_; }

 private:
  // Bisection on the count down to a relative width of width_ (splitting where it changes more
  // than once). Guided (prioritised sweeps): the count is evaluated just either side of where
  // log |mu| of the eigenvalue closest to the circle interpolates to 0, so a simple crossing is
  // bracketed in a few evaluations instead of 27 halvings; the bracket stays the count's, and a
  // guess that leaves more than half of the cell falls back to halving.
  void Locate(const SweepPoint& a, const SweepPoint& b, bool guided) {
    if (a.count == b.count) return;
    if (b.omega - a.omega <= width_ * b.omega) {
      Record(a, b);
      return;
    }
    const double w = b.omega - a.omega;
    if (guided && guided_) {
      const double fa = std::log(std::abs(ClosestToCircle(a.mu, 1).front()));
      const double fb = std::log(std::abs(ClosestToCircle(b.mu, 1).front()));
      if (fa * fb < 0.0) {
        const double x = a.omega + w * fa / (fa - fb);
        const double h = std::max(1e-3 * w, 0.3 * width_ * b.omega);
        const double lo = x - h, hi = x + h;
        if (lo > a.omega && hi < b.omega) {
          evaluations_ += 2;
          const SweepPoint p = EvaluateSweep(mu_of_, lo), q = EvaluateSweep(mu_of_, hi);
          Locate(a, p, lo - a.omega < 0.5 * w);
          Locate(p, q, true);
          Locate(q, b, b.omega - hi < 0.5 * w);
          return;
        }
      }
    }
    ++evaluations_;
    const SweepPoint m = EvaluateSweep(mu_of_, 0.5 * (a.omega + b.omega));
    Locate(a, m, true);
    Locate(m, b, true);
  }

  void Record(const SweepPoint& a, const SweepPoint& b) {
    const double omega = 0.5 * (a.omega + b.omega);
    SweepPoint p = EvaluateSweep(mu_of_, omega);
    const int changes = std::abs(b.count - a.count);
    std::vector<Complex> mus(p.mu.begin(), p.mu.end());
    std::sort(mus.begin(), mus.end(), [](Complex x, Complex y) {
      return std::abs(std::abs(x) - 1.0) < std::abs(std::abs(y) - 1.0);
    });
    for (int i = 0; i < changes && i < static_cast<int>(mus.size()); ++i) {
      double angle = std::arg(mus[i]);  // e^{-j omega tau} = 1 / mu  =>  omega tau = arg mu
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
      crossings_.push_back({omega, angle / omega});
    }
  }

  MuFunction mu_of_;
  double width_ = 1e-14;
  bool guided_ = false;
  std::vector<std::pair<SweepPoint, SweepPoint>> pending_;
  std::vector<Crossing> crossings_;
  int evaluations_ = 0;
};

// The sweep over [omega_max 10^-decades, omega_max] and the polish of the first crossing (see
// the header); `refine` is Newton's method on the characteristic equation at a delay.
using RootRefiner = std::function<Complex(double tau, Complex s0, bool* converged)>;

void SweepForMargin(const MuFunction& mu_of, const RootRefiner& refine, double omega_max,
                    const DelayMarginOptions& options, DelayMarginResult* out) {
  DelayMarginResult& result = *out;
  const int points = static_cast<int>(std::ceil(options.points_per_decade * options.decades));
  Sweeper sweeper(mu_of);
  SweepPoint previous = EvaluateSweep(mu_of, omega_max * std::pow(10.0, -options.decades));
  for (int i = 1; i <= points; ++i) {
    const double omega = omega_max * std::pow(10.0, -options.decades * (1.0 - double(i) / points));
    const SweepPoint current = EvaluateSweep(mu_of, omega);
    sweeper.Cell(previous, current, 0);
    previous = current;
  }
  sweeper.LocatePending(options.prioritised);
  result.crossing_frequencies = static_cast<int>(sweeper.crossings().size());
  const Crossing* first = nullptr;
  for (const Crossing& c : sweeper.crossings()) {
    if (c.tau > 1e-12 && (first == nullptr || c.tau < first->tau)) first = &c;
  }
  if (first == nullptr) return;  // stable for all constant delays
  result.status = DelayMarginStatus::kFound;
  result.tau_s = first->tau;
  result.omega_rad_s = first->omega;
  // Polish on the characteristic equation: Newton for the root near j omega, its direction
  // d Re s / d tau by central differences, and one Newton step on tau putting it on the axis.
  bool converged = false;
  const Complex s = refine(result.tau_s, Complex(0.0, first->omega), &converged);
  if (converged && std::abs(s.imag() - first->omega) < 1e-6 * (1.0 + first->omega)) {
    const double h = 1e-6 * result.tau_s;
    bool ok_plus = false, ok_minus = false;
    const Complex plus = refine(result.tau_s + h, s, &ok_plus);
    const Complex minus = refine(result.tau_s - h, s, &ok_minus);
    if (ok_plus && ok_minus) {
      result.direction = (plus.real() - minus.real()) / (2.0 * h);
      if (result.direction != 0.0) {
        const double corrected = result.tau_s - s.real() / result.direction;
        if (std::abs(corrected - result.tau_s) < 1e-6 * result.tau_s) result.tau_s = corrected;
      }
      result.omega_rad_s = s.imag();
    }
  }
}

Eigen::MatrixXd ChebyshevDifferentiation(int n, Eigen::VectorXd* nodes) {
  // Trefethen, Spectral Methods in MATLAB, cheb.m: x_j = cos(pi j / n), j = 0..n.
  Eigen::VectorXd x(n + 1), c(n + 1);
  for (int j = 0; j <= n; ++j) {
    x(j) = std::cos(std::numbers::pi * j / n);
    c(j) = ((j == 0 || j == n) ? 2.0 : 1.0) * (j % 2 == 0 ? 1.0 : -1.0);
  }
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      if (i != j) d(i, j) = (c(i) / c(j)) / (x(i) - x(j));
    }
    d(i, i) = -d.row(i).sum();
  }
  *nodes = x;
  return d;
}

}  // namespace

std::string ToString(DelayMarginStatus status) {
  switch (status) {
    case DelayMarginStatus::kFound:
      return "found";
    case DelayMarginStatus::kStableForAllDelays:
      return "stable_for_all_delays";
    case DelayMarginStatus::kUnstableWithoutDelay:
      return "unstable_without_delay";
  }
  return "unknown";
}

std::complex<double> RefineRoot(const DelaySystem& system, double tau, std::complex<double> s0,
                                bool* converged, int max_iterations) {
  const int n = system.size();
  const Eigen::MatrixXcd a = system.A.cast<Complex>();
  const Eigen::MatrixXcd b = system.B.cast<Complex>();
  const Eigen::MatrixXcd identity = Eigen::MatrixXcd::Identity(n, n);
  Complex s = s0;
  bool done = false;
  for (int k = 0; k < max_iterations && !done; ++k) {
    const Complex delay = std::exp(-s * tau);
    const Eigen::MatrixXcd t = s * identity - a - delay * b;
    const Eigen::MatrixXcd dt = identity + (tau * delay) * b;
    const Complex trace = t.partialPivLu().solve(dt).trace();  // (det T)' / det T
    if (!std::isfinite(trace.real()) || !std::isfinite(trace.imag()) || std::abs(trace) == 0.0) {
      done = true;  // T(s) exactly singular: s is a root
      break;
    }
    const Complex step = -1.0 / trace;
    s += step;
    done = std::abs(step) <= 1e-13 * (1.0 + std::abs(s));
  }
  if (converged != nullptr) *converged = done;
  return s;
}

Eigen::VectorXcd PseudospectralRoots(const DelaySystem& system, double tau, int nodes) {
  if (!(tau >= 0.0) || nodes < 1) throw std::invalid_argument("PseudospectralRoots: tau, nodes");
  const int n = system.size();
  if (tau == 0.0) {
    return EigenEigenvalues(Eigen::MatrixXd(system.A + system.B));
  }
  Eigen::VectorXd x;
  const Eigen::MatrixXd d = ChebyshevDifferentiation(nodes, &x);  // theta_j = tau (x_j - 1) / 2
  const int size = n * (nodes + 1);
  Eigen::MatrixXd generator = Eigen::MatrixXd::Zero(size, size);
  // Row block 0 (theta = 0): the DDE, phi'(0) = A phi(0) + B phi(-tau).
  generator.block(0, 0, n, n) = system.A;
  generator.block(0, nodes * n, n, n) += system.B;
  // Row blocks 1..N: d/dtheta = (2 / tau) d/dx on the collocation nodes.
  for (int i = 1; i <= nodes; ++i) {
    for (int j = 0; j <= nodes; ++j) {
      const double w = 2.0 / tau * d(i, j);
      if (w != 0.0) generator.block(i * n, j * n, n, n).diagonal().setConstant(w);
    }
  }
  return EigenEigenvalues(generator);
}

std::complex<double> RightmostRoot(const DelaySystem& system, double tau, int nodes,
                                   int candidates) {
  const Eigen::VectorXcd roots = PseudospectralRoots(system, tau, nodes);
  std::vector<Complex> sorted(roots.begin(), roots.end());
  std::sort(sorted.begin(), sorted.end(), [](Complex x, Complex y) { return x.real() > y.real(); });
  Complex best = sorted.front();
  bool have = false;
  for (int i = 0; i < candidates && i < static_cast<int>(sorted.size()); ++i) {
    bool converged = false;
    const Complex refined = tau > 0.0 ? RefineRoot(system, tau, sorted[i], &converged) : sorted[i];
    const Complex root = (tau == 0.0 || converged) ? refined : sorted[i];
    if (!have || root.real() > best.real()) {
      best = root;
      have = true;
    }
  }
  return best;
}

DelayMarginResult ExactDelayMargin(const DelaySystem& system, const DelayMarginOptions& options) {
  ValidateDelaySystem(system, "ExactDelayMargin");
  if (options.points_per_decade < 1 || !(options.decades > 0.0)) {
    throw std::invalid_argument("ExactDelayMargin: points_per_decade >= 1, decades > 0");
  }
  DelayMarginResult result;
  result.spectral_abscissa = SpectralAbscissa(system);
  if (!StableWithoutDelay(system)) {
    result.status = DelayMarginStatus::kUnstableWithoutDelay;
    result.tau_s = 0.0;
    return result;
  }
  const double norm_b = JacobiSingularValues(system.B)(0);
  if (norm_b == 0.0) return result;  // no delayed term
  const double omega_max = 1.01 * (JacobiSingularValues(system.A)(0) + norm_b);
  SweepForMargin([&system](double omega) { return StateSpaceMu(system, omega); },
                 [&system](double tau, Complex s0, bool* converged) {
                   return RefineRoot(system, tau, s0, converged);
                 },
                 omega_max, options, &result);
  return result;
}

namespace {

// The formation loop's matrices: L, V = k2 L + k4 H, and Q(s), Q'(s), s^3 I + e^{-s tau} Q(s).
struct ConsensusMatrices {
  ConsensusMatrices(const Topology& topology, const Gains& g)
      : l(InNeighbourLaplacian(topology).cast<Complex>()),
        v(g.k2 * l + g.k4 * InformedMatrix(topology).cast<Complex>()),
        gains(g) {}
  Eigen::MatrixXcd Q(Complex s) const {
    Eigen::MatrixXcd q = s * v + gains.k1 * l;
    q.diagonal().array() += gains.k3 * s * s;
    return q;
  }
  Eigen::MatrixXcd l, v;
  Gains gains;
};

// sqrt(|M|_1 |M|_inf) >= |M|_2.
double NormBound(const Eigen::MatrixXcd& m) {
  const double one = m.cwiseAbs().colwise().sum().maxCoeff();
  const double inf = m.cwiseAbs().rowwise().sum().maxCoeff();
  return std::sqrt(one * inf);
}

// The positive root of w^3 = c2 w^2 + c1 w + c0 (all c >= 0), by bisection.
double CubicRoot(double c2, double c1, double c0) {
  double lo = 0.0, hi = 1.0 + c2 + std::sqrt(c1) + std::cbrt(c0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid * mid * mid > c2 * mid * mid + c1 * mid + c0 ? hi : lo) = mid;
  }
  return hi;
}

// From this size on the complex LU goes to LAPACK (OpenBLAS, several times faster than Eigen's
// here at 500 x 500); below, Eigen (the small fleets' figures unchanged to the last digit).
constexpr int kLapackMinSize = 64;

// log det of a square complex matrix (imaginary part: the phase, up to 2 pi).
Complex LogDet(const Eigen::MatrixXcd& m) {
  if (m.rows() >= kLapackMinSize) {
    const Complex value = DenseLogDeterminant(m);
    if (std::isfinite(value.real()) && std::isfinite(value.imag())) return value;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(m);
  Complex sum = lu.permutationP().determinant() < 0 ? Complex(0.0, std::numbers::pi) : 0.0;
  for (int i = 0; i < m.rows(); ++i) sum += std::log(lu.matrixLU()(i, i));
  return sum;
}

}  // namespace

std::complex<double> RefineConsensusRoot(const Topology& topology, const Gains& gains, double tau,
                                         std::complex<double> s0, bool* converged,
                                         int max_iterations) {
  const ConsensusMatrices c(topology, gains);
  Complex s = s0;
  bool done = false;
  double last_step = std::numeric_limits<double>::infinity();
  for (int k = 0; k < max_iterations && !done; ++k) {
    const Complex delay = std::exp(-s * tau);
    const Eigen::MatrixXcd q = c.Q(s);
    Eigen::MatrixXcd t = delay * q;
    t.diagonal().array() += s * s * s;
    Eigen::MatrixXcd dq = c.v;
    dq.diagonal().array() += 2.0 * gains.k3 * s;
    Eigen::MatrixXcd dt = delay * (dq - tau * q);
    dt.diagonal().array() += 3.0 * s * s;
    const Complex trace =
        (t.rows() >= kLapackMinSize ? DenseSolve(t, dt)
                                    : Eigen::MatrixXcd(t.partialPivLu().solve(dt)))
            .trace();
    if (!std::isfinite(trace.real()) || !std::isfinite(trace.imag()) || std::abs(trace) == 0.0) {
      done = true;
      break;
    }
    const Complex step = -1.0 / trace;
    s += step;
    last_step = std::abs(step);
    // Rounding in the n x n solve stalls the steps near 1e-14 |s| for large fleets.
    done = last_step <= 1e-12 * (1.0 + std::abs(s));
  }
  if (!done && last_step <= 1e-9 * (1.0 + std::abs(s))) done = true;
  if (converged != nullptr) *converged = done;
  return s;
}

DelayMarginResult ExactConsensusMargin(const Topology& topology, const Gains& gains,
                                       DelayMarginOptions options) {
  if (options.points_per_decade < 1 || !(options.decades > 0.0)) {
    throw std::invalid_argument("ExactConsensusMargin: points_per_decade >= 1, decades > 0");
  }
  const DelaySystem reduced = ReducedConsensusSystem(topology, gains);
  DelayMarginResult result;
  int info = 0;
  const Eigen::MatrixXd closed = reduced.A + reduced.B;
  const Eigen::VectorXcd eig = DenseEigenvalues(closed, &info);
  if (info != 0) throw std::runtime_error("ExactConsensusMargin: LAPACK failed (delay-free loop)");
  result.spectral_abscissa = eig.real().maxCoeff();
  if (!(result.spectral_abscissa < -1e-9 * (1.0 + closed.norm()))) {
    result.status = DelayMarginStatus::kUnstableWithoutDelay;
    result.tau_s = 0.0;
    return result;
  }
  const ConsensusMatrices c(topology, gains);
  const double omega_max = 1.01 * CubicRoot(gains.k3, NormBound(c.v), gains.k1 * NormBound(c.l));
  options.prioritised = true;
  SweepForMargin(
      [&c](double omega) {
        const Complex s(0.0, omega);
        const Eigen::MatrixXcd m = -c.Q(s) / (s * s * s);
        int status = 0;
        Eigen::VectorXcd mu = DenseEigenvalues(m, &status);
        if (status != 0) mu = EigenEigenvalues(m);
        return mu;
      },
      [&](double tau, Complex s0, bool* converged) {
        return RefineConsensusRoot(topology, gains, tau, s0, converged);
      },
      omega_max, options, &result);
  return result;
}

int ConsensusRightHalfPlaneRoots(const Topology& topology, const Gains& gains, double tau) {
  const ConsensusMatrices c(topology, gains);
  // arg f(j w), f = det(s^3 I + e^{-s tau} Q) / det(s^3 I + Q): f(0) = 1 (the zero mode cancels)
  // and f -> 1 as |s| -> infinity in Re s >= 0.
  auto phase = [&](double omega) {
    const Complex s(0.0, omega);
    const Eigen::MatrixXcd q = c.Q(s);
    Eigen::MatrixXcd num = std::exp(-s * tau) * q, den = q;
    num.diagonal().array() += s * s * s;
    den.diagonal().array() += s * s * s;
    return (LogDet(num) - LogDet(den)).imag();
  };
  auto wrap = [](double a) { return std::remainder(a, 2.0 * std::numbers::pi); };
  // Beyond omega_hi, |E| < 1 for f = det(I + E), E = (e^{-s tau} - 1) Q (s^3 I + Q)^{-1}: every
  // eigenvalue of I + E stays in the disc |z - 1| < 1, so the remaining phase is -sum arg(1 + e_i).
  const double omega_hi =
      CubicRoot(4.0 * gains.k3, 4.0 * NormBound(c.v), 4.0 * gains.k1 * NormBound(c.l));
  double omega = 1e-6 * omega_hi;
  double total = wrap(phase(omega));  // f(j omega) ~ 1 there: the principal branch
  double step = 1e-3 * omega;
  double last = total;
  for (int steps = 0; omega < omega_hi; ++steps) {
    if (steps > 200000) return -1;
    const double next = std::min(omega + step, omega_hi);
    const double value = phase(next);
    const double change = wrap(value - last);
    if (std::abs(change) > std::numbers::pi / 8.0) {
      step *= 0.5;
      if (step < 1e-12 * omega) return -1;
      continue;
    }
    total += change;
    last = value;
    omega = next;
    step *= 1.5;
  }
  const Complex s(0.0, omega_hi);
  const Eigen::MatrixXcd q = c.Q(s);
  Eigen::MatrixXcd den = q;
  den.diagonal().array() += s * s * s;
  const Eigen::MatrixXcd e =
      (std::exp(-s * tau) - 1.0) * den.transpose().partialPivLu().solve(q.transpose()).transpose();
  int status = 0;
  const Eigen::VectorXcd eig = DenseEigenvalues(e, &status);
  if (status != 0) return -1;
  double tail = 0.0;
  for (const Complex& x : eig) tail -= std::arg(1.0 + x);
  // The contour (the axis upwards, closed through Re s > 0) is clockwise: N = -winding; the
  // lower half axis mirrors the upper one (real coefficients).
  const double winding = 2.0 * (total + tail) / (2.0 * std::numbers::pi);
  return static_cast<int>(std::lround(-winding));
}

std::complex<double> FollowConsensusRootFrom(const Topology& topology, const Gains& gains,
                                             double tau, std::complex<double> root, int direction,
                                             bool* converged) {
  FORMATION_DEMAND(direction == 1 || direction == -1, direction);
  Complex s = root;
  *converged = true;
  for (int i = 1; i <= 4 && *converged; ++i) {
    s = RefineConsensusRoot(topology, gains, (1.0 + direction * 2.5e-4 * i) * tau, s, converged);
  }
  return s;
}

std::complex<double> FollowConsensusRoot(const Topology& topology, const Gains& gains,
                                         const DelayMarginResult& margin, int direction,
                                         bool* converged) {
  FORMATION_DEMAND(direction == 1 || direction == -1, direction);
  const Complex root = RefineConsensusRoot(topology, gains, margin.tau_s,
                                           Complex(0.0, margin.omega_rad_s), converged);
  if (!*converged) return root;
  return FollowConsensusRootFrom(topology, gains, margin.tau_s, root, direction, converged);
}

bool VerifyConsensusMargin(const Topology& topology, const Gains& gains,
                           const DelayMarginResult& margin) {
  if (margin.status != DelayMarginStatus::kFound) return false;
  // The root at tau* is refined once, the start of both directions.
  bool ok_root = false, ok_below = false, ok_above = false;
  const Complex root = RefineConsensusRoot(topology, gains, margin.tau_s,
                                           Complex(0.0, margin.omega_rad_s), &ok_root);
  if (!ok_root) return false;
  const Complex below = FollowConsensusRootFrom(topology, gains, margin.tau_s, root, -1, &ok_below);
  const Complex above = FollowConsensusRootFrom(topology, gains, margin.tau_s, root, 1, &ok_above);
  if (!ok_below || !ok_above || !(below.real() < 0.0) || !(above.real() > 0.0)) return false;
  // Above tau* the converged root right of the axis already is a right-half-plane root; the
  // count (one phase tracking, minutes at 500 drones) is needed only below.
  return ConsensusRightHalfPlaneRoots(topology, gains, (1.0 - 1e-3) * margin.tau_s) == 0;
}

}  // namespace formation
