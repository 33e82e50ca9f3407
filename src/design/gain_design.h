// Gain design: the gains k in [lo, hi]^4 that maximise the certified Theorem 1 delay bound T_max
// (time-varying delay, tau' <= d) of the formation loop, subject to a delay-free decay rate: every
// eigenvalue of the reduced A + B (every nonzero closed-loop eigenvalue) has Re <= -min_decay.
//
// Method, per start (start 0: the given gains; the others: seeded log-uniform draws in the
// bounds, deterministic for a seed, redrawn up to 8 times while phase 1 cannot reach the rate):
//   1. Phase 1 (only when the start is too slow or unstable): a Nelder-Mead search on the
//      spectral abscissa (decay_search.h) moves the gains to decay rate
//      min_decay + decay_margin + 0.01. Not reaching min_decay + decay_margin: this start cannot
//      meet the decay requirement (outcome decay_infeasible).
//   2. Start point for phase 2, built with CSDP: the analysis library's Theorem 1 solution
//      (SolveDelayLmi) at T0 = 0.8, 0.48, ... times the exact constant-delay margin of the start
//      gains (the first T0 that certifies), and the Lyapunov solution X of the decay block.
//   3. Phase 2: Ipopt maximises T over (k, T, P, Q, R, X) with every matrix inequality as a
//      Cholesky-factored equality, exact first and second derivatives (design_nlp.h), decay
//      rate min_decay + decay_margin (the margin absorbs the rounding below).
//   4. Re-certification of what Ipopt returned: gains rounded to `significant_digits`, the decay
//      rate checked from eig(A + B), the exact margin (delay_margin.h) and the certified T_max
//      by the CSDP bisection (tmax.h) at those rounded gains. Only this T_max is reported;
//      Ipopt's own T is kept for the record (ipopt_t_s) and never used as the answer.
// The best certified start wins. Reports (JSON, text): design_report.h.
//
// With bound = smallgain, the bound maximised is instead the rate-free small-gain certificate
// (small_gain.h: any tau(t) in [0, T], O(n^3) per frequency, so fleets of 20 drones and more can
// be designed). Phases 2-3 become one derivative-free search: Nelder-Mead (nelder_mead.h) over
// log k in the box, from the phase-1 gains, on f(k) = -T_sg(k) where the decay rate is at least
// min_decay + decay_margin, else the rate's shortfall (> 0, worse than any certified point);
// T_sg is the guaranteed-test certificate computed with the cheaper `search_small_gain`
// options; the search ends when the simplex collapses (1e-3 in log k, finer than the rounding),
// after search_evaluations, or at the time limit. Why not Ipopt: T_sg(k) is the reciprocal of an
// H-infinity norm, a maximum over frequencies, hence not differentiable where two peaks are
// equal (at the optimum, typically), and each value is a bisection of guaranteed tests; a
// 4-dimensional derivative-free search needs no gradients and is already in the project (the
// decay search). Re-certification as above: the rounded gains' decay rate, their exact margin
// (ExactConsensusMargin, the n x n method) and their small-gain certificate with the full
// `small_gain` options; when that certifies less than the search's value at the start, the
// rounded start gains are certified too and the better of the two is the start's result, so a
// design never reports less than its (decay-feasible) start.
//
// Status: designed_and_certified (some start certified a positive T_max at decay >= min_decay);
// constraints_infeasible (no start reached the decay rate: with these bounds the requirement
// could not be met); ipopt_failed (Ipopt failed on every start that reached phase 2 and left no
// usable point); not_certified (Ipopt returned gains, but no rounded design met the decay rate
// and certified a T_max > 0). Every Ipopt run is bounded by max_iterations and the wall-clock
// limits, so the design always returns.
#ifndef FORMATION_SRC_DESIGN_GAIN_DESIGN_H_
#define FORMATION_SRC_DESIGN_GAIN_DESIGN_H_

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/delay_margin.h"
#include "analysis/small_gain.h"
#include "analysis/tmax.h"
#include "fleet/gains.h"
#include "fleet/graph.h"

namespace formation {

enum class GainDesignStatus {
  kDesignedAndCertified,
  kConstraintsInfeasible,
  kIpoptFailed,
  kNotCertified,
};
std::string ToString(GainDesignStatus status);

struct GainBounds {
  double lo = 0.05;
  double hi = 20.0;
};

// "LO:HI" with 0 < LO < HI, both finite. Throws InputError naming `what` (e.g. "--gain-bounds").
GainBounds ParseGainBounds(const std::string& text, const std::string& what);

// The delay bound a design maximises and certifies.
enum class DesignBound {
  kTheorem1,   // Theorem 1's T_max at d (tau' <= d), Ipopt on the LMI
  kSmallGain,  // the small-gain T_max (any tau(t)), Nelder-Mead on the certificate
};
std::string ToString(DesignBound bound);  // "theorem1", "smallgain"

// "theorem1" or "smallgain". Throws InputError naming `what` (e.g. "--bound").
DesignBound ParseDesignBound(const std::string& text, const std::string& what);

// The search's certificate options: the default ones with a coarser scaling search (fewer
// grid points and BFGS iterations) and a looser norm tolerance, several times cheaper; still the
// guaranteed test, so every value the search sees is a certified bound.
SmallGainOptions SearchSmallGainOptions();

struct GainDesignOptions {
  double d = 0.5;           // tau' bound of Theorem 1, 0 <= d < 1
  double min_decay = 0.15;  // required delay-free decay rate [1/s], >= 0
  GainBounds bounds;
  int starts = 4;                     // >= 1
  std::uint64_t seed = 1;             // the random starts
  Gains start_gains;                  // start 0 (e.g. the model's gains); clamped into the bounds
  int max_iterations = 300;           // per Ipopt run
  double max_run_seconds = 120.0;     // per Ipopt run (wall clock)
  double max_total_seconds = 1200.0;  // later starts are skipped once exceeded
  bool exact_hessian = true;          // else Ipopt's limited-memory quasi-Newton
  int stall_iterations = 25;          // Ipopt stops when T has stalled this long (0: off)
  int significant_digits = 4;         // rounding of the designed gains
  double decay_margin = 2e-3;         // designed at min_decay + decay_margin [1/s]
  double epsilon = 1e-6;              // strictness margin of the factorised inequalities
  double certify_tolerance_s = 1e-4;  // bisection tolerance of the re-certification
  bool verbose = false;               // Ipopt's iteration log on stderr
  DesignBound bound = DesignBound::kTheorem1;
  int search_evaluations = 200;  // smallgain: certificates per start's search (>= 1)
  SmallGainOptions search_small_gain = SearchSmallGainOptions();  // smallgain: the search's
  SmallGainOptions small_gain;                       // smallgain: the re-certification's
  std::function<void(const std::string&)> progress;  // one line per stage, if set
};

// The independent verdict on one gain set: decay rate, exact margin, certified T_max of `bound`.
struct GainCertificate {
  Gains gains;
  DesignBound bound = DesignBound::kTheorem1;
  double spectral_abscissa = 0.0;  // max Re eig(reduced A + B)
  bool meets_decay = false;        // -spectral_abscissa >= min_decay
  DelayMarginResult exact_margin;
  TmaxResult tmax;             // theorem1: Theorem 1 at d (not run when the decay is not met)
  SmallGainResult small_gain;  // smallgain: the certificate (not run when the decay is not met)
  double t_max_s() const {
    return bound == DesignBound::kTheorem1 ? tmax.t_max_s : small_gain.t_max_s;
  }
  bool certified() const {
    const bool bound_certified = bound == DesignBound::kTheorem1
                                     ? tmax.status == TmaxStatus::kCertified
                                     : small_gain.status == SmallGainStatus::kCertified;
    return meets_decay && bound_certified && t_max_s() > 0.0;
  }
};

// Theorem 1 T_max by the CSDP bisection (upper bound: the exact margin), skipped (tmax status
// not_certified, no solve) when the decay rate is below min_decay.
GainCertificate CertifyGains(const Topology& topology, const Gains& gains, double d,
                             double min_decay, double tolerance_s = 1e-4);

// The small-gain certificate (SmallGainTmax for the formation loop) and the exact margin by the
// n x n method (ExactConsensusMargin), skipped (status not_certified) below min_decay.
GainCertificate CertifySmallGain(const Topology& topology, const Gains& gains, double min_decay,
                                 const SmallGainOptions& options = {});

// Rounds to `digits` significant digits, staying inside [lo, hi].
double RoundToSignificant(double value, int digits, double lo, double hi);

// What became of one start (DesignStartReport::outcome).
enum class DesignStartOutcome {
  kCertified,        // its rounded gains certified a T_max > 0 at the decay rate
  kNotCertified,     // Ipopt returned gains that did not
  kDecayInfeasible,  // phase 1 could not reach the decay rate
  kNoStartPoint,     // no Theorem 1 start point for Ipopt
  kIpoptFailed,      // Ipopt returned no iterate
  kSkipped,          // the total time limit was reached before it
};
std::string ToString(DesignStartOutcome outcome);

struct DesignStartReport {
  Gains start;                 // the (last) start drawn
  int draws = 1;               // random draws tried (start 0: 1)
  double start_decay = 0.0;    // -spectral abscissa of the start
  bool phase1 = false;         // the decay search was needed
  int phase1_evaluations = 0;  // its spectral-abscissa evaluations
  double phase1_decay = 0.0;   // the decay rate it reached
  double start_t_s = 0.0;      // T0 of the CSDP start point (0: none found)
  std::string ipopt_status;    // phase 2 ("" if not reached)
  bool stalled = false;        // Ipopt stopped by the stall rule
  bool timed_out = false;      // phase 1 or Ipopt stopped by the time limit
  int iterations = 0;          // Ipopt's
  double ipopt_seconds = 0.0;
  double ipopt_t_s = 0.0;       // Ipopt's T (not certified)
  int search_evaluations = 0;   // smallgain: certificates the search computed
  double search_t_s = 0.0;      // smallgain: its best T (search options, unrounded gains)
  GainCertificate certificate;  // of the rounded gains (certified, not_certified only)
  DesignStartOutcome outcome = DesignStartOutcome::kSkipped;
  bool has_certificate() const {
    return outcome == DesignStartOutcome::kCertified ||
           outcome == DesignStartOutcome::kNotCertified;
  }
};

struct GainDesignResult {
  GainDesignStatus status = GainDesignStatus::kIpoptFailed;
  std::string message;
  int best_start = -1;  // index into starts, -1 when nothing certified
  Gains gains;          // the certified design (meaningful only when designed_and_certified)
  GainCertificate certificate;
  std::string ipopt_status;    // of the winning run
  int iterations = 0;          // of the winning run
  int total_iterations = 0;    // all runs
  double ipopt_seconds = 0.0;  // all runs
  double wall_s = 0.0;
  std::vector<DesignStartReport> starts;
};

// Preconditions (std::invalid_argument): topology valid with n >= 2, 0 <= d < 1,
// min_decay >= 0 finite, 0 < lo < hi finite, starts >= 1, search_evaluations >= 1.
GainDesignResult DesignGains(const Topology& topology, const GainDesignOptions& options);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_GAIN_DESIGN_H_
