#include "design/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace formation {

NelderMeadResult MinimiseNelderMead(const std::function<double(const Point4&)>& objective,
                                    Point4 u0, const NelderMeadOptions& o,
                                    const std::function<bool()>& done) {
  NelderMeadResult result;
  auto project = [&](Point4 u) {
    for (double& ui : u) ui = std::clamp(ui, o.lo, o.hi);
    return u;
  };
  auto f = [&](const Point4& u) {  // keeps the best point seen
    const double value = objective(u);
    ++result.evaluations;
    if (result.evaluations == 1 || value < result.best_value) {
      result.best_value = value;
      result.best = u;
    }
    return value;
  };
  u0 = project(u0);
  double step = o.step;
  int restarts = 0;
  std::array<Point4, 5> x;
  std::array<double, 5> fx;
  auto init_simplex = [&](const Point4& center) {
    x[0] = center;
    fx[0] = f(center);
    for (int i = 0; i < 4; ++i) {
      Point4 v = center;
      v[i] += (v[i] + step <= o.hi || v[i] - step < o.lo) ? step : -step;
      x[i + 1] = project(v);
      fx[i + 1] = f(x[i + 1]);
    }
  };
  init_simplex(u0);
  while (!done()) {
    std::array<int, 5> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    std::array<Point4, 5> xs;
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
    if (diameter < o.collapse_diameter) {
      if (restarts >= o.restarts) {
        result.collapsed = true;
        break;
      }
      ++restarts;
      step = std::min(2.0 * step, 4.0);
      init_simplex(result.best);
      continue;
    }
    Point4 c{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) c[j] += 0.25 * x[i][j];
    }
    auto along = [&](double t) {  // c + t (c - worst)
      Point4 v;
      for (int j = 0; j < 4; ++j) v[j] = c[j] + t * (c[j] - x[4][j]);
      return project(v);
    };
    const Point4 xr = along(1.0);
    const double fr = f(xr);
    if (fr < fx[0]) {
      const Point4 xe = along(2.0);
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
      const Point4 xc = fr < fx[4] ? along(0.5) : along(-0.5);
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
  return result;
}

}  // namespace formation
