// When a flight counts as converged: the one criterion that the summary's and the sweep's
// `converged`, the stability map (scripts/stability_map.py), the fleets test and the docs
// (docs/model.md, "Convergence") all use.
//
// Converged: the flight did not diverge, its formation error stayed below kSettleErrorM (1 m)
// over at least its last kConvergedHoldS (10 s), i.e. settle_time_s <= end_time_s - 10 s, and
// its final velocity error (the true world velocity against xi*) is below
// kConvergedVelocityErrorMps (1 m/s).
//
// Why each part: "the error shrank since half-way" called a flight that ended 25.7 m off
// converged; "settled" alone (error below 1 m at the end) accepts a flight whose error dips under
// 1 m in its last instant while it still oscillates (a stability-map cell just under the exact
// margin settled at 59.998 s with a velocity error of 19.7 m/s); and the protocol's goal is the
// common velocity xi* as well as the shape. A flight shorter than 10 s therefore never converges.
#ifndef FORMATION_SRC_FLIGHT_CONVERGENCE_H_
#define FORMATION_SRC_FLIGHT_CONVERGENCE_H_

#include "flight/run_summary.h"

namespace formation {

inline constexpr double kConvergedHoldS = 10.0;
inline constexpr double kConvergedVelocityErrorMps = 1.0;

inline bool Converged(const RunSummary& s) {
  return !s.diverged && s.settle_time_s.has_value() &&
         *s.settle_time_s <= s.end_time_s - kConvergedHoldS &&
         s.final_velocity_error_mps < kConvergedVelocityErrorMps;
}

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_CONVERGENCE_H_
