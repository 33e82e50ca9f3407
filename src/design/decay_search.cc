#include "design/decay_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/delay_system.h"
#include "design/nelder_mead.h"

namespace formation {

DecaySearchResult SearchDecayRate(const GainLinearSystem& system, std::array<double, 4> start,
                                  double target, double lo, double hi, int max_evaluations,
                                  const std::function<bool()>& stop) {
  if (!(lo > 0.0 && lo < hi)) throw std::invalid_argument("SearchDecayRate: need 0 < lo < hi");
  auto gains = [](const Point4& u) {
    Point4 k;
    for (int i = 0; i < 4; ++i) k[i] = std::exp(u[i]);
    return k;
  };
  DecaySearchResult best;
  // f(u) = alpha(exp(u)); keeps the best point seen.
  auto f = [&](const Point4& u) {
    const Point4 k = gains(u);
    const double alpha = SpectralAbscissa({system.A, system.DelayedMatrix(k)});
    ++best.evaluations;
    if (best.evaluations == 1 || -alpha > best.decay_rate) {
      best.decay_rate = -alpha;
      best.k = k;
    }
    return alpha;
  };
  Point4 u0;
  for (int i = 0; i < 4; ++i) u0[i] = std::log(std::clamp(start[i], lo, hi));
  NelderMeadOptions options;
  options.lo = std::log(lo);
  options.hi = std::log(hi);
  MinimiseNelderMead(f, u0, options, [&] {
    return best.decay_rate >= target || best.evaluations >= max_evaluations || (stop && stop());
  });
  best.reached = best.decay_rate >= target;
  return best;
}

}  // namespace formation
