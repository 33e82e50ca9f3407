#include "design/random_search.h"

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "analysis/delay_system.h"
#include "analysis/lmi.h"

namespace formation {

RandomSearchResult RandomSearchGains(const Topology& topology, const RandomSearchOptions& o) {
  if (!(o.d >= 0.0 && o.d < 1.0) || !(o.min_decay >= 0.0) || !(o.bounds.lo > 0.0) ||
      !(o.bounds.lo < o.bounds.hi) || !(o.wall_s > 0.0)) {
    throw std::invalid_argument("RandomSearchGains: invalid options");
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  RandomSearchResult result;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(std::log(o.bounds.lo), std::log(o.bounds.hi));
  while (elapsed() < o.wall_s && result.samples < o.max_samples) {
    ++result.samples;
    const Gains g{std::exp(u(rng)), std::exp(u(rng)), std::exp(u(rng)), std::exp(u(rng))};
    const DelaySystem system = ReducedConsensusSystem(topology, g);
    if (-SpectralAbscissa(system) < o.min_decay) {
      ++result.decay_rejected;
      continue;
    }
    if (result.found) {
      const double incumbent = result.best.tmax.t_max_s;
      const DelayMarginResult margin = ExactDelayMargin(system);
      if (margin.status == DelayMarginStatus::kFound && margin.tau_s <= incumbent) {
        ++result.pruned;
        continue;
      }
      // The certified set is an interval [0, T_max]: not certified at the incumbent's T, it
      // cannot beat it.
      if (!SolveDelayLmi(system, DelayLmi::kTheorem1, incumbent, o.d).certified()) {
        ++result.pruned;
        continue;
      }
    }
    ++result.certified;
    GainCertificate c = CertifyGains(topology, g, o.d, o.min_decay, o.tolerance_s);
    if (c.certified() && (!result.found || c.tmax.t_max_s > result.best.tmax.t_max_s)) {
      result.best = c;
      result.found = true;
    }
  }
  result.wall_s = elapsed();
  return result;
}

}  // namespace formation
