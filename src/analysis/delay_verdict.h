// The domain verdict of an analysis for a given delay law: is this delay covered?
//
// For a law with peak T = max tau(t) and rate bound r >= |tau'(t)|, in this order:
//   unstable_without_delay  the analysis found the delay-free loop unstable;
//   certified_theorem1      r <= d (the report's Theorem 1 rate bound) and T <= its certified
//                           T_max (time-varying delay with tau' <= d);
//   certified_theorem2      T <= Theorem 2's certified T_max (any variation in [0, T]);
//   certified_smallgain     T <= the small-gain certificate's T (any variation in [0, T]);
//   stable_exact_margin     a constant delay T below the exact constant-delay margin, the margin
//                           computed and its check passed;
//   not_certified           otherwise (including every bound that was not run).
//
// A fleet flying over packets (link.h) is judged by its age of information instead: a sawtooth
// of slope 1 between packets, so Theorem 1 (tau' <= d < 1) never applies. Every link has its own
// age, so neither do the certificates of one shared delay (Theorem 2, small_gain.h): the verdict
// is the per-channel certificate of network_certificate.h. A link's worst-case age is
// l_max + (K + 1) / f, with l_max the delay law's peak plus the jitter's bound and K the loss's
// burst cap (0 without loss); a drone's delayed self terms are as old as its newest packet:
//   certified_network       the channels' worst-case ages are within (NSG) (margin >= 1);
//   not_certified           otherwise, and whenever the loss has no cap (the age is then
//                           unbounded; NetworkAge gives the probability of passing T_link).
#ifndef FORMATION_SRC_ANALYSIS_DELAY_VERDICT_H_
#define FORMATION_SRC_ANALYSIS_DELAY_VERDICT_H_

#include <optional>
#include <string>

#include "analysis/analyze.h"
#include "analysis/network_certificate.h"
#include "network/link.h"
#include "network/network.h"

namespace formation {

enum class DelayVerdict {
  kUnstableWithoutDelay,
  kCertifiedTheorem1,
  kCertifiedTheorem2,
  kCertifiedSmallGain,
  kStableExactMargin,
  kCertifiedNetwork,
  kNotCertified,
};
std::string ToString(DelayVerdict verdict);

DelayVerdict Verdict(const AnalysisReport& report, const DelayLaw& law);

// What a sampled network's ages come to against the per-channel certificate.
struct NetworkAge {
  double worst_age_s = 0;          // of every link; infinity when the loss has no burst cap
  double certified_t_s = 0;        // T_link: the per-link certificate (network_certificate.h)
  NetworkCertificate certificate;  // (NSG) for the channels' worst-case ages
  NetworkSpec::SelfTerms self_terms = NetworkSpec::SelfTerms::kDelayed;
  // For uncapped Bernoulli loss: the union bound on P(some link's age > certified_t_s) within
  // one hour of flight, per link (AgeExceedanceBound); null otherwise.
  std::optional<double> exceedance_per_link_hour;
};
// Preconditions: network.sampled(); those of NetworkSmallGainLoop.
NetworkAge NetworkAgeBound(const Topology& topology, const Gains& gains, const DelayLaw& latency,
                           const NetworkSpec& network);

// The verdict of a fleet flying over packets, from the report of its analysis (for an unstable
// delay-free loop) and its network's ages.
DelayVerdict Verdict(const AnalysisReport& report, const NetworkAge& age);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_DELAY_VERDICT_H_
