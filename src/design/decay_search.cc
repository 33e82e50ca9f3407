#include "design/decay_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace formation {
namespace {

using Vec = std::array<double, 4>;

}  // namespace

DecaySearchResult SearchDecayRate(const GainLinearSystem& system, std::array<double, 4> start,
                                  double target, double lo, double hi, int max_evaluations) {
  if (!(lo > 0.0 && lo < hi)) throw std::invalid_argument("SearchDecayRate: need 0 < lo < hi");
  const double ulo = std::log(lo), uhi = std::log(hi);
  DecaySearchResult best;
  Vec best_u{};
  auto project = [&](Vec u) {
    for (double& ui : u) ui = std::clamp(ui, ulo, uhi);
    return u;
  };
  auto gains = [](const Vec& u) {
    Vec k;
    for (int i = 0; i < 4; ++i) k[i] = std::exp(u[i]);
    return k;
  };
  // f(u) = alpha(exp(u)); keeps the best point seen.
  auto f = [&](const Vec& u) {
    const Vec k = gains(u);
    Eigen::EigenSolver<Eigen::MatrixXd> eig(system.A + system.DelayedMatrix(k), false);
    const double alpha = eig.eigenvalues().real().maxCoeff();
    ++best.evaluations;
    if (best.evaluations == 1 || -alpha > best.decay_rate) {
      best.decay_rate = -alpha;
      best.k = k;
      best_u = u;
    }
    return alpha;
  };
  Vec u0;
  for (int i = 0; i < 4; ++i) u0[i] = std::log(std::clamp(start[i], lo, hi));
  u0 = project(u0);
  double step = 0.5;
  std::array<Vec, 5> x;
  std::array<double, 5> fx;
  auto done = [&] { return best.decay_rate >= target || best.evaluations >= max_evaluations; };
  auto init_simplex = [&](const Vec& center) {
    x[0] = center;
    fx[0] = f(center);
    for (int i = 0; i < 4; ++i) {
      Vec v = center;
      v[i] += (v[i] + step <= uhi || v[i] - step < ulo) ? step : -step;
      x[i + 1] = project(v);
      fx[i + 1] = f(x[i + 1]);
    }
  };
  init_simplex(u0);
  while (!done()) {
    std::array<int, 5> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    std::array<Vec, 5> xs;
    std::array<double, 5> fs;
    for (int i = 0; i < 5; ++i) {
      xs[i] = x[order[i]];
      fs[i] = fx[order[i]];
    }
    x = xs;
    fx = fs;
    double diameter = 0.0;
    for (int i = 1; i < 5; ++i) {
      for (int j = 0; j < 4; ++j) diameter = std::max(diameter, std::abs(x[i][j] - x[0][j]));
    }
    if (diameter < 1e-6) {  // collapsed short of the target: restart, larger each time
      step = std::min(2.0 * step, 4.0);
      init_simplex(best_u);
      continue;
    }
    Vec c{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) c[j] += 0.25 * x[i][j];
    }
    auto along = [&](double t) {  // c + t (c - worst)
      Vec v;
      for (int j = 0; j < 4; ++j) v[j] = c[j] + t * (c[j] - x[4][j]);
      return project(v);
    };
    const Vec xr = along(1.0);
    const double fr = f(xr);
    if (fr < fx[0]) {
      const Vec xe = along(2.0);
      const double fe = f(xe);
      if (fe < fr) {
        x[4] = xe;
        fx[4] = fe;
      } else {
        x[4] = xr;
        fx[4] = fr;
      }
    } else if (fr < fx[3]) {
      x[4] = xr;
      fx[4] = fr;
    } else {
      const Vec xc = fr < fx[4] ? along(0.5) : along(-0.5);
      const double fc = f(xc);
      if (fc < std::min(fr, fx[4])) {
        x[4] = xc;
        fx[4] = fc;
      } else {  // shrink towards the best
        for (int i = 1; i < 5; ++i) {
          for (int j = 0; j < 4; ++j) x[i][j] = x[0][j] + 0.5 * (x[i][j] - x[0][j]);
          fx[i] = f(x[i]);
        }
      }
    }
  }
  best.reached = best.decay_rate >= target;
  return best;
}

}  // namespace formation
