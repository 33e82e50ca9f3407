// Reaching a delay-free decay rate: the start of a design whose gains are too slow or unstable.
//
// Nelder-Mead on the spectral abscissa alpha(k) = max Re eig(A + B(k)) of the reduced loop, over
// log k within [lo, hi]^4 (trial points projected onto the box), stopped as soon as
// alpha <= -target. alpha is cheap (one 3n-1 eigenvalue problem) but not smooth where the
// rightmost eigenvalues coalesce, which is where its minimisers lie: a derivative-free search is
// the robust tool here (a Lyapunov-BMI phase in Ipopt stalled from most random starts). The
// simplex (nelder_mead.h) restarts around its best point when it collapses; the number of
// evaluations is bounded, and `stop` (if set) ends the search early (a caller's time limit).
#ifndef FORMATION_SRC_DESIGN_DECAY_SEARCH_H_
#define FORMATION_SRC_DESIGN_DECAY_SEARCH_H_

#include <array>
#include <functional>

#include "design/design_nlp.h"

namespace formation {

struct DecaySearchResult {
  std::array<double, 4> k{};
  double decay_rate = 0.0;  // -alpha(k)
  int evaluations = 0;
  bool reached = false;  // decay_rate >= target
};

// Preconditions: 0 < lo < hi; start inside or clamped into the box.
DecaySearchResult SearchDecayRate(const GainLinearSystem& system, std::array<double, 4> start,
                                  double target, double lo, double hi, int max_evaluations = 4000,
                                  const std::function<bool()>& stop = nullptr);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_DECAY_SEARCH_H_
