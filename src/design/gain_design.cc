#include "design/gain_design.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "analysis/delay_system.h"
#include "analysis/lmi.h"
#include "base/errors.h"
#include "base/parse.h"
#include "design/decay_search.h"
#include "design/design_nlp.h"
#include "design/ipopt_design.h"
#include "design/nelder_mead.h"

namespace formation {
namespace {

using Clock = std::chrono::steady_clock;

// Phase 1 aims this far above the designed decay rate, so that the phase-2 Lyapunov start is
// strictly feasible.
constexpr double kPhase1Headroom = 0.01;
constexpr int kMaxDraws = 8;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::array<double, 4> ToArray(const Gains& g) { return g.AsArray(); }
Gains ToGains(const std::array<double, 4>& k) { return Gains{k[0], k[1], k[2], k[3]}; }

std::string Describe(const Gains& g) {
  std::ostringstream out;
  out.precision(4);
  out << "(" << g.k1 << ", " << g.k2 << ", " << g.k3 << ", " << g.k4 << ")";
  return out.str();
}

// Gains k_i = exp(U(log lo, log hi)).
Gains RandomGains(std::mt19937_64* rng, const GainBounds& bounds) {
  std::uniform_real_distribution<double> u(std::log(bounds.lo), std::log(bounds.hi));
  std::array<double, 4> k{};
  for (double& ki : k) ki = std::exp(u(*rng));
  return ToGains(k);
}

void CheckOptions(const Topology& topology, const GainDesignOptions& o) {
  if (topology.size() < 2) throw std::invalid_argument("DesignGains: need n >= 2 drones");
  if (!(o.d >= 0.0 && o.d < 1.0)) throw std::invalid_argument("DesignGains: need 0 <= d < 1");
  if (!(o.min_decay >= 0.0) || !std::isfinite(o.min_decay)) {
    throw std::invalid_argument("DesignGains: need min_decay >= 0");
  }
  if (!(o.bounds.lo > 0.0 && o.bounds.lo < o.bounds.hi) || !std::isfinite(o.bounds.hi)) {
    throw std::invalid_argument("DesignGains: need 0 < lo < hi");
  }
  if (o.starts < 1) throw std::invalid_argument("DesignGains: need starts >= 1");
  if (o.significant_digits < 1 || o.significant_digits > 15) {
    throw std::invalid_argument("DesignGains: significant_digits in [1, 15]");
  }
  if (o.search_evaluations < 1) {
    throw std::invalid_argument("DesignGains: need search_evaluations >= 1");
  }
}

}  // namespace

std::string ToString(DesignStartOutcome outcome) {
  switch (outcome) {
    case DesignStartOutcome::kCertified:
      return "certified";
    case DesignStartOutcome::kNotCertified:
      return "not_certified";
    case DesignStartOutcome::kDecayInfeasible:
      return "decay_infeasible";
    case DesignStartOutcome::kNoStartPoint:
      return "no_start_point";
    case DesignStartOutcome::kIpoptFailed:
      return "ipopt_failed";
    case DesignStartOutcome::kSkipped:
      return "skipped";
  }
  return "unknown";
}

std::string ToString(GainDesignStatus status) {
  switch (status) {
    case GainDesignStatus::kDesignedAndCertified:
      return "designed_and_certified";
    case GainDesignStatus::kConstraintsInfeasible:
      return "constraints_infeasible";
    case GainDesignStatus::kIpoptFailed:
      return "ipopt_failed";
    case GainDesignStatus::kNotCertified:
      return "not_certified";
  }
  return "unknown";
}

std::string ToString(DesignBound bound) {
  switch (bound) {
    case DesignBound::kTheorem1:
      return "theorem1";
    case DesignBound::kSmallGain:
      return "smallgain";
  }
  return "unknown";
}

DesignBound ParseDesignBound(const std::string& text, const std::string& what) {
  if (text == "theorem1") return DesignBound::kTheorem1;
  if (text == "smallgain") return DesignBound::kSmallGain;
  throw InputError(what + ": expected theorem1 or smallgain, got '" + text + "'");
}

SmallGainOptions SearchSmallGainOptions() {
  SmallGainOptions options;
  options.norm.tolerance = 1e-3;
  options.scaling_points_per_decade = 6;
  options.diagonal_iterations = 10;
  return options;
}

GainBounds ParseGainBounds(const std::string& text, const std::string& what) {
  const std::string expected = what + ": expected LO:HI with 0 < LO < HI, got '" + text + "'";
  const auto colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos) {
    throw InputError(expected);
  }
  GainBounds bounds;
  bounds.lo = ParseNumber(text.substr(0, colon), what + " LO");
  bounds.hi = ParseNumber(text.substr(colon + 1), what + " HI");
  if (!(bounds.lo > 0.0) || !(bounds.lo < bounds.hi)) throw InputError(expected);
  return bounds;
}

double RoundToSignificant(double value, int digits, double lo, double hi) {
  if (value == 0.0 || !std::isfinite(value)) return std::clamp(value, lo, hi);
  const double exponent = std::floor(std::log10(std::abs(value)));
  const double scale = std::pow(10.0, digits - 1 - exponent);
  double rounded = std::round(value * scale) / scale;
  if (rounded < lo) rounded = std::ceil(value * scale) / scale;
  if (rounded > hi) rounded = std::floor(value * scale) / scale;
  return std::clamp(rounded, lo, hi);
}

GainCertificate CertifyGains(const Topology& topology, const Gains& gains, double d,
                             double min_decay, double tolerance_s) {
  GainCertificate c;
  c.gains = gains;
  const DelaySystem system = ReducedConsensusSystem(topology, gains);
  c.spectral_abscissa = SpectralAbscissa(system);
  c.meets_decay = -c.spectral_abscissa >= min_decay;
  c.exact_margin = ExactDelayMargin(system);
  if (!c.meets_decay) {
    c.tmax.status =
        c.spectral_abscissa >= 0.0 ? TmaxStatus::kUnstableWithoutDelay : TmaxStatus::kNotCertified;
    return c;
  }
  TmaxOptions options;
  options.tolerance_s = tolerance_s;
  if (c.exact_margin.status == DelayMarginStatus::kFound) {
    options.upper_bound_s = c.exact_margin.tau_s;
  }
  c.tmax = FindTmax(system, DelayLmi::kTheorem1, d, options);
  return c;
}

namespace {

using Log = std::function<void(const std::string&)>;

// Start s with phase 1: start 0 is the given gains, the others random draws; a draw whose decay
// search is stuck short of the rate (a local minimum of the spectral abscissa, often on the box's
// boundary) is replaced by a new draw, up to kMaxDraws times. Fills the start's fields of
// *report; returns the gains at decay rate >= sigma, or nothing (decay_infeasible).
std::optional<std::array<double, 4>> ReachDecayRate(const GainLinearSystem& system, int s,
                                                    double sigma, const GainDesignOptions& o,
                                                    std::mt19937_64* rng,
                                                    Clock::time_point start_time,
                                                    DesignStartReport* report, const Log& log) {
  const int draws = s == 0 ? 1 : kMaxDraws;
  for (int draw = 0; draw < draws; ++draw) {
    Gains start = s == 0 ? o.start_gains : RandomGains(rng, o.bounds);
    for (double* ki : {&start.k1, &start.k2, &start.k3, &start.k4}) {
      *ki = std::clamp(*ki, o.bounds.lo, o.bounds.hi);
    }
    report->start = start;
    report->draws = draw + 1;
    const std::array<double, 4> k = ToArray(start);
    report->start_decay = -SpectralAbscissa({system.A, system.DelayedMatrix(k)});
    log("start " + std::to_string(s) + ": gains " + Describe(start) + ", decay rate " +
        std::to_string(report->start_decay));
    if (report->start_decay >= sigma) return k;
    // Phase 1: reach the decay rate (with headroom for the phase-2 Lyapunov start).
    report->phase1 = true;
    const DecaySearchResult search = SearchDecayRate(
        system, k, sigma + kPhase1Headroom, o.bounds.lo, o.bounds.hi,
        /*max_evaluations=*/4000, [&] { return Since(start_time) >= o.max_total_seconds; });
    report->phase1_evaluations += search.evaluations;
    report->phase1_decay = search.decay_rate;
    log("  phase 1 (decay search): " + std::to_string(search.evaluations) +
        " evaluations, decay rate " + std::to_string(search.decay_rate));
    if (search.decay_rate >= sigma) return search.k;
    if (Since(start_time) >= o.max_total_seconds) {
      report->timed_out = true;
      break;
    }
  }
  return std::nullopt;
}

// Phase 2's start point: CSDP's Theorem 1 solution at the first certified T0 of 0.8, 0.48, ...
// times the exact margin of the start gains.
struct StartPoint {
  double t0 = 0.0;
  LmiSolution lmi;
};

std::optional<StartPoint> FindStartPoint(const DelaySystem& start_system,
                                         const GainDesignOptions& o) {
  const DelayMarginResult margin = ExactDelayMargin(start_system);
  StartPoint point;
  point.t0 = margin.status == DelayMarginStatus::kFound
                 ? 0.8 * margin.tau_s
                 : 1.0 / (start_system.A.norm() + start_system.B.norm());
  for (int attempt = 0; attempt < 8; ++attempt, point.t0 *= 0.6) {
    point.lmi = SolveDelayLmi(start_system, DelayLmi::kTheorem1, point.t0, o.d);
    if (point.lmi.certified() && point.lmi.margin > 10.0 * o.epsilon) return point;
  }
  return std::nullopt;
}

// Phases 2 and 3 for gains k at decay rate sigma: Ipopt from the CSDP start point (within the
// per-run and the total time limits, counted from start_time), then the rounded gains
// re-certified. Fills the Ipopt and certificate fields and
// the outcome of *report.
void MaximiseTheorem1(const Topology& topology, const GainLinearSystem& system,
                      const DesignNlp& phase2, const std::array<double, 4>& k, double sigma,
                      const GainDesignOptions& o, IpoptRunOptions ipopt,
                      Clock::time_point start_time, DesignStartReport* report, const Log& log) {
  const DelaySystem start_system{system.A, system.DelayedMatrix(k)};
  const std::optional<StartPoint> start = FindStartPoint(start_system, o);
  if (!start) {
    report->outcome = DesignStartOutcome::kNoStartPoint;
    log("  no Theorem 1 start point found");
    return;
  }
  report->start_t_s = start->t0;
  const int m = system.size();
  const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd acl = start_system.A + start_system.B + sigma * eye;
  const LyapunovMatrices& lmi = start->lmi.matrices;
  std::vector<double> x0;
  phase2.InitialPoint(k, start->t0, lmi.P, lmi.Q, lmi.R / start->t0, SolveLyapunov(acl, eye), &x0);
  ipopt.max_seconds =
      std::max(1e-3, std::min(o.max_run_seconds, o.max_total_seconds - Since(start_time)));
  const IpoptRunResult run = RunIpopt(phase2, x0, ipopt);
  report->ipopt_status = run.status;
  report->stalled = run.stalled;
  report->timed_out = run.timed_out;
  report->iterations = run.iterations;
  report->ipopt_seconds = run.seconds;
  // Ipopt's point; when it stopped early, its best near-feasible point.
  const std::vector<double>& x =
      (run.succeeded || run.best_feasible_x.empty()) ? run.x : run.best_feasible_x;
  if (x.empty()) {
    report->outcome = DesignStartOutcome::kIpoptFailed;
    log("  phase 2: " + run.status + " without an iterate");
    return;
  }
  report->ipopt_t_s = x[4];
  std::array<double, 4> designed = phase2.Gains(x.data());
  for (double& ki : designed) {
    ki = RoundToSignificant(ki, o.significant_digits, o.bounds.lo, o.bounds.hi);
  }
  report->certificate =
      CertifyGains(topology, ToGains(designed), o.d, o.min_decay, o.certify_tolerance_s);
  report->outcome = report->certificate.certified() ? DesignStartOutcome::kCertified
                                                    : DesignStartOutcome::kNotCertified;
  log("  phase 2 (T): " + run.status + (run.stalled ? " (stalled)" : "") + ", " +
      std::to_string(run.iterations) + " iterations, " + std::to_string(run.seconds) +
      " s, Ipopt T " + std::to_string(x[4]) + "; rounded " + Describe(ToGains(designed)) +
      ": certified T_max " + std::to_string(report->certificate.tmax.t_max_s) + " s, decay " +
      std::to_string(-report->certificate.spectral_abscissa));
}

// The rounded gains of k (to the design's significant digits, inside the bounds).
Gains Rounded(const std::array<double, 4>& k, const GainDesignOptions& o) {
  std::array<double, 4> rounded = k;
  for (double& ki : rounded) {
    ki = RoundToSignificant(ki, o.significant_digits, o.bounds.lo, o.bounds.hi);
  }
  return ToGains(rounded);
}

// Phases 2 and 3 of the small-gain design for gains k at decay rate sigma (gain_design.h): the
// Nelder-Mead search over log k, within the total time limit counted from start_time, then the
// rounded gains re-certified (and, when they certify less than the start did in the search,
// the rounded start gains too; the better is kept). Fills the search and certificate fields and
// the outcome of *report.
void MaximiseSmallGain(const Topology& topology, const GainLinearSystem& system,
                       const std::array<double, 4>& k, double sigma, const GainDesignOptions& o,
                       Clock::time_point start_time, DesignStartReport* report, const Log& log) {
  auto gains = [](const Point4& u) {
    std::array<double, 4> g;
    for (int i = 0; i < 4; ++i) g[i] = std::exp(u[i]);
    return g;
  };
  double best_t = 0.0, start_t = 0.0;
  const auto spent = [&] {
    return report->search_evaluations >= o.search_evaluations ||
           Since(start_time) >= o.max_total_seconds;
  };
  const auto objective = [&](const Point4& u) {
    // An iteration asks for up to four points; past the budget they are refused uncomputed.
    if (spent()) return std::numeric_limits<double>::infinity();
    const std::array<double, 4> g = gains(u);
    const double decay = -SpectralAbscissa({system.A, system.DelayedMatrix(g)});
    double value = sigma - decay;  // > 0: short of the rate
    if (decay >= sigma) {
      const SmallGainResult sg = SmallGainTmax(topology, ToGains(g), o.search_small_gain);
      const double t = sg.status == SmallGainStatus::kCertified ? sg.t_max_s : 0.0;
      if (report->search_evaluations == 0) start_t = t;
      best_t = std::max(best_t, t);
      value = -t;
    }
    ++report->search_evaluations;
    return value;
  };
  NelderMeadOptions nm;
  nm.lo = std::log(o.bounds.lo);
  nm.hi = std::log(o.bounds.hi);
  nm.step = 0.25;
  nm.collapse_diameter = 1e-3;
  nm.restarts = 0;
  Point4 u0;
  for (int i = 0; i < 4; ++i) u0[i] = std::log(k[i]);
  const NelderMeadResult search = MinimiseNelderMead(objective, u0, nm, spent);
  report->search_t_s = best_t;
  const Gains designed = Rounded(gains(search.best), o);
  report->certificate = CertifySmallGain(topology, designed, o.min_decay, o.small_gain);
  const std::string rounded_note = "rounded " + Describe(designed) + ": small-gain T_max " +
                                   std::to_string(report->certificate.small_gain.t_max_s) + " s";
  if (report->certificate.t_max_s() < start_t) {
    const GainCertificate start =
        CertifySmallGain(topology, Rounded(k, o), o.min_decay, o.small_gain);
    if (start.certified() && start.t_max_s() > report->certificate.t_max_s()) {
      report->certificate = start;
    }
  }
  report->outcome = report->certificate.certified() ? DesignStartOutcome::kCertified
                                                    : DesignStartOutcome::kNotCertified;
  log("  search (small-gain T): " + std::to_string(report->search_evaluations) + " certificates" +
      (search.collapsed ? " (converged)" : "") + ", best T " + std::to_string(best_t) + " s; " +
      rounded_note + "; kept " + Describe(report->certificate.gains) + ": certified T_max " +
      std::to_string(report->certificate.t_max_s()) + " s, decay " +
      std::to_string(-report->certificate.spectral_abscissa));
}

// The best certified start, the status and its message, from the starts' reports.
void Conclude(const GainDesignOptions& o, double sigma, GainDesignResult* result) {
  bool any_phase2 = false, any_candidate = false, all_decay_infeasible = true, timed_out = false;
  for (int s = 0; s < static_cast<int>(result->starts.size()); ++s) {
    const DesignStartReport& r = result->starts[s];
    result->total_iterations += r.iterations;
    result->ipopt_seconds += r.ipopt_seconds;
    any_phase2 = any_phase2 || !r.ipopt_status.empty();
    any_candidate = any_candidate || r.has_certificate();
    timed_out = timed_out || r.timed_out || r.outcome == DesignStartOutcome::kSkipped;
    if (r.outcome != DesignStartOutcome::kDecayInfeasible &&
        r.outcome != DesignStartOutcome::kSkipped) {
      all_decay_infeasible = false;
    }
    if (!r.certificate.certified()) continue;
    if (result->best_start < 0 ||
        r.certificate.t_max_s() > result->starts[result->best_start].certificate.t_max_s()) {
      result->best_start = s;
    }
  }
  std::ostringstream message;
  if (result->best_start >= 0) {
    const DesignStartReport& best = result->starts[result->best_start];
    result->status = GainDesignStatus::kDesignedAndCertified;
    result->gains = best.certificate.gains;
    result->certificate = best.certificate;
    result->ipopt_status = best.ipopt_status;
    result->iterations = best.iterations;
    message << "certified " << (o.bound == DesignBound::kSmallGain ? "small-gain " : "") << "T_max "
            << best.certificate.t_max_s() << " s at decay rate "
            << -best.certificate.spectral_abscissa << " /s (start " << result->best_start << ")";
  } else if (all_decay_infeasible) {
    result->status = GainDesignStatus::kConstraintsInfeasible;
    message << "no start reached the decay rate " << sigma << " /s (min-decay " << o.min_decay
            << " + margin " << o.decay_margin << ") with gains in [" << o.bounds.lo << ", "
            << o.bounds.hi << "]";
    if (timed_out) message << " before the time limit (" << o.max_total_seconds << " s)";
  } else if (any_candidate) {
    result->status = GainDesignStatus::kNotCertified;
    message << (o.bound == DesignBound::kSmallGain ? "the search" : "Ipopt")
            << " returned gains, but none certified a T_max > 0 at decay rate >= " << o.min_decay
            << " /s";
  } else {
    result->status = GainDesignStatus::kIpoptFailed;
    message << (any_phase2 ? "Ipopt failed on every start" : "no start reached Ipopt's phase 2");
  }
  if (result->best_start < 0) {  // the last Ipopt run's status, if any
    for (const DesignStartReport& r : result->starts) {
      if (!r.ipopt_status.empty()) result->ipopt_status = r.ipopt_status;
    }
  }
  result->message = message.str();
}

}  // namespace

GainCertificate CertifySmallGain(const Topology& topology, const Gains& gains, double min_decay,
                                 const SmallGainOptions& options) {
  GainCertificate c;
  c.gains = gains;
  c.bound = DesignBound::kSmallGain;
  c.spectral_abscissa = SpectralAbscissa(ReducedConsensusSystem(topology, gains));
  c.meets_decay = -c.spectral_abscissa >= min_decay;
  c.exact_margin = ExactConsensusMargin(topology, gains);
  if (!c.meets_decay) {
    c.small_gain.status = c.spectral_abscissa >= 0.0 ? SmallGainStatus::kUnstableWithoutDelay
                                                     : SmallGainStatus::kNotCertified;
    return c;
  }
  c.small_gain = SmallGainTmax(topology, gains, options);
  return c;
}

GainDesignResult DesignGains(const Topology& topology, const GainDesignOptions& o) {
  CheckOptions(topology, o);
  const auto start_time = Clock::now();
  const Log log = [&](const std::string& line) {
    if (o.progress) o.progress(line);
  };
  const GainLinearSystem system = ReducedGainLinearSystem(topology);
  const double sigma = o.min_decay + o.decay_margin;  // designed decay rate

  DesignNlpConfig phase2_config;
  phase2_config.d = o.d;
  phase2_config.gamma = sigma;
  phase2_config.gain_lo = o.bounds.lo;
  phase2_config.gain_hi = o.bounds.hi;
  phase2_config.epsilon = o.epsilon;
  // The Theorem 1 NLP (its structure is O(n^4) in memory: not built for small-gain designs).
  std::optional<DesignNlp> phase2;
  if (o.bound == DesignBound::kTheorem1) phase2.emplace(system, phase2_config);

  IpoptRunOptions ipopt;
  ipopt.max_iterations = o.max_iterations;
  ipopt.exact_hessian = o.exact_hessian;
  ipopt.verbose = o.verbose;
  ipopt.stall_iterations = o.stall_iterations;

  GainDesignResult result;
  std::mt19937_64 rng(o.seed);
  for (int s = 0; s < o.starts; ++s) {
    DesignStartReport& report = result.starts.emplace_back();
    if (Since(start_time) >= o.max_total_seconds) {
      report.outcome = DesignStartOutcome::kSkipped;
      continue;
    }
    const std::optional<std::array<double, 4>> k =
        ReachDecayRate(system, s, sigma, o, &rng, start_time, &report, log);
    if (!k) {
      report.outcome = DesignStartOutcome::kDecayInfeasible;
      continue;
    }
    if (o.bound == DesignBound::kSmallGain) {
      MaximiseSmallGain(topology, system, *k, sigma, o, start_time, &report, log);
    } else {
      MaximiseTheorem1(topology, system, *phase2, *k, sigma, o, ipopt, start_time, &report, log);
    }
  }
  Conclude(o, sigma, &result);
  result.wall_s = Since(start_time);
  return result;
}

}  // namespace formation
