#include "analysis/delay_verdict.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace formation {
namespace {

// A T_max that counts: certified, else 0.
double Certified(const std::optional<TmaxResult>& result) {
  return result && result->status == TmaxStatus::kCertified ? result->t_max_s : 0.0;
}

}  // namespace

std::string ToString(DelayVerdict verdict) {
  switch (verdict) {
    case DelayVerdict::kUnstableWithoutDelay:
      return "unstable_without_delay";
    case DelayVerdict::kCertifiedTheorem1:
      return "certified_theorem1";
    case DelayVerdict::kCertifiedTheorem2:
      return "certified_theorem2";
    case DelayVerdict::kCertifiedSmallGain:
      return "certified_smallgain";
    case DelayVerdict::kStableExactMargin:
      return "stable_exact_margin";
    case DelayVerdict::kCertifiedNetwork:
      return "certified_network";
    case DelayVerdict::kNotCertified:
      return "not_certified";
  }
  return "unknown";
}

DelayVerdict Verdict(const AnalysisReport& report, const DelayLaw& law) {
  if (report.status == AnalysisStatus::kUnstableWithoutDelay) {
    return DelayVerdict::kUnstableWithoutDelay;
  }
  const double peak = law.peak();
  if (law.rate_bound() <= report.d && peak <= Certified(report.theorem1)) {
    return DelayVerdict::kCertifiedTheorem1;
  }
  if (peak <= Certified(report.theorem2)) return DelayVerdict::kCertifiedTheorem2;
  if (report.smallgain && report.smallgain->status == SmallGainStatus::kCertified &&
      peak <= report.smallgain->t_max_s) {
    return DelayVerdict::kCertifiedSmallGain;
  }
  if (law.kind() == DelayLaw::Kind::kConstant && report.margin_verified.value_or(false) &&
      peak < report.exact_margin.tau_s) {
    return DelayVerdict::kStableExactMargin;
  }
  return DelayVerdict::kNotCertified;
}

NetworkAge NetworkAgeBound(const Topology& topology, const Gains& gains, const DelayLaw& latency,
                           const NetworkSpec& network) {
  NetworkAge age;
  age.self_terms = network.self_terms;
  const NetworkLoop loop = NetworkSmallGainLoop(topology, gains, network.self_terms);
  const auto link_age = [&](const NetworkChannel& link) {
    return network.WorstLinkAge(link.from, link.drone, latency.peak());
  };
  for (const NetworkChannel& channel : loop.channels) {
    if (!channel.self()) age.worst_age_s = std::max(age.worst_age_s, link_age(channel));
  }
  age.certificate = CertifyNetwork(loop, ChannelAgeBounds(loop, link_age, latency.peak()));
  age.certified_t_s = age.certificate.link_t_s;
  if (std::isfinite(age.worst_age_s) || !(age.certified_t_s > 0)) return age;
  // Uncapped links: the union bound of the worst Bernoulli link (none if another law is
  // uncapped: its bursts have no such bound here).
  double worst = 0;
  for (const NetworkChannel& link : loop.channels) {
    if (link.self() || std::isfinite(link_age(link))) continue;
    const LinkLaws laws = network.Laws(link.from, link.drone);
    if (laws.loss->kind != LossSpec::Kind::kBernoulli) return age;
    worst = std::max(
        worst, AgeExceedanceBound(laws.loss->p, age.certified_t_s, laws.LatencyMax(latency.peak()),
                                  network.broadcast_rate_hz, 3600.0 * network.broadcast_rate_hz));
  }
  age.exceedance_per_link_hour = worst;
  return age;
}

DelayVerdict Verdict(const AnalysisReport& report, const NetworkAge& age) {
  if (report.status == AnalysisStatus::kUnstableWithoutDelay) {
    return DelayVerdict::kUnstableWithoutDelay;
  }
  return age.certificate.status == SmallGainStatus::kCertified ? DelayVerdict::kCertifiedNetwork
                                                               : DelayVerdict::kNotCertified;
}

}  // namespace formation
