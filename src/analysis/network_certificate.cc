#include "analysis/network_certificate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/delay_system.h"

namespace formation {
namespace {

using Clock = std::chrono::steady_clock;

// Tb^{1/2} G Tb^{1/2} for Tb = diag(bounds).
StateSpace Normalised(const StateSpace& g, const std::vector<double>& bounds) {
  Eigen::VectorXd root(bounds.size());
  for (size_t c = 0; c < bounds.size(); ++c) root[c] = std::sqrt(bounds[c]);
  const auto r = root.asDiagonal();
  return StateSpace{g.A, g.B * r, r * g.C, r * g.D * r};
}

}  // namespace

NetworkLoop NetworkSmallGainLoop(const Topology& topology, const Gains& gains,
                                 NetworkSpec::SelfTerms self_terms) {
  const DelaySystem reduced = ReducedConsensusSystem(topology, gains);
  const int n = topology.size();
  const int states = reduced.size();
  const int v0 = n - 1, a0 = 2 * n - 1;  // z = [delta (n - 1); v (n); a (n)], delta_i = xt_i - xt_0
  const Eigen::MatrixXd h = InformedMatrix(topology);
  NetworkLoop loop;
  for (int i = 0; i < n; ++i) {
    for (int j : topology.neighbours[i]) loop.channels.push_back({i, j});
    if (self_terms == NetworkSpec::SelfTerms::kDelayed) loop.channels.push_back({i, -1});
  }
  const int m = static_cast<int>(loop.channels.size());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, states), sum = Eigen::MatrixXd::Zero(n, m);
  for (int k = 0; k < m; ++k) {
    const auto [i, j] = loop.channels[k];
    sum(i, k) = 1.0;
    if (j < 0) {
      c(k, a0 + i) = -gains.k3;
      c(k, v0 + i) = -gains.k4 * h(i, i);
      continue;
    }
    if (j > 0) c(k, j - 1) += gains.k1;
    if (i > 0) c(k, i - 1) -= gains.k1;
    c(k, v0 + j) += gains.k2;
    c(k, v0 + i) -= gains.k2;
  }
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(states, n);
  e.bottomRows(n).setIdentity();
  if (self_terms == NetworkSpec::SelfTerms::kDelayed &&
      !(sum * c).isApprox(reduced.B.bottomRows(n), 1e-12)) {
    throw std::logic_error("NetworkSmallGainLoop: the channels do not sum to the protocol");
  }
  loop.g.A = reduced.A + reduced.B;
  loop.g.B = e * sum;
  loop.g.C = -c * loop.g.A;
  loop.g.D = -c * loop.g.B;
  return loop;
}

std::vector<double> ChannelAgeBounds(const NetworkLoop& loop, const LinkBound& link_bound,
                                     double drone_without_links_bound) {
  const int n = static_cast<int>(loop.g.A.rows() + 1) / 3;  // 3n - 1 states
  std::vector<double> newest(n, drone_without_links_bound);
  std::vector<bool> heard(n, false);
  std::vector<double> bounds;
  for (const NetworkChannel& channel : loop.channels) {
    if (channel.self()) {
      bounds.push_back(0.0);  // filled below
      continue;
    }
    const double bound = link_bound(channel);
    bounds.push_back(bound);
    newest[channel.drone] = heard[channel.drone] ? std::min(newest[channel.drone], bound) : bound;
    heard[channel.drone] = true;
  }
  for (size_t c = 0; c < bounds.size(); ++c) {
    if (loop.channels[c].self()) bounds[c] = newest[loop.channels[c].drone];
  }
  return bounds;
}

NetworkCertificate CertifyNetwork(const NetworkLoop& loop, const std::vector<double>& bounds,
                                  SmallGainOptions options) {
  if (options.scaling == SmallGainScaling::kFull) {
    throw std::invalid_argument(
        "CertifyNetwork: a full scaling does not commute with independent channel delays");
  }
  if (options.scaling == SmallGainScaling::kAuto) options.scaling = SmallGainScaling::kDiagonal;
  if (bounds.size() != loop.channels.size()) {
    throw std::invalid_argument("CertifyNetwork: one bound per channel expected");
  }
  for (double b : bounds) {
    if (!(b >= 0)) throw std::invalid_argument("CertifyNetwork: every bound must be >= 0");
  }
  const auto start = Clock::now();
  NetworkCertificate out;
  out.channels = static_cast<int>(loop.channels.size());
  out.states = loop.g.states();
  auto finish = [&](SmallGainStatus status, std::string reason) {
    out.status = status;
    out.reason = std::move(reason);
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
  };
  const SmallGainResult link = SmallGainTmax(loop.g, options);
  if (link.status != SmallGainStatus::kCertified) {
    return finish(link.status, "per-link certificate: " + link.reason);
  }
  out.link_t_s = link.t_max_s;
  const double hi = *std::max_element(bounds.begin(), bounds.end());
  if (!std::isfinite(hi)) return finish(SmallGainStatus::kNotCertified, "an age is unbounded");
  if (!(hi > 0)) {  // no delay at all: A_cl is Hurwitz (checked by T_link)
    out.margin = std::numeric_limits<double>::infinity();
    return finish(SmallGainStatus::kCertified, "");
  }
  // An undelayed channel (bound 0) is bounded by a tiny delay instead: a larger set, still sound.
  std::vector<double> positive = bounds;
  for (double& b : positive) b = std::max(b, 1e-9 * hi);
  const double lo = *std::min_element(positive.begin(), positive.end());
  if (lo == hi) {
    // One bound T: (NSG) scales with T, so rho = T_link / T from the verified T_link.
    out.margin = out.link_t_s / hi;
    out.scaling = link.scaling;
  } else {
    const SmallGainResult own = SmallGainTmax(Normalised(loop.g, positive), options);
    if (own.status == SmallGainStatus::kSolverFailed) {
      return finish(own.status, "structured certificate: " + own.reason);
    }
    if (own.status == SmallGainStatus::kCertified) {
      out.margin = own.t_max_s;
      out.scaling = own.scaling;
    }
  }
  if (out.margin >= 1.0) return finish(SmallGainStatus::kCertified, "");
  return finish(SmallGainStatus::kNotCertified,
                "the channels' age bounds are not within the structured certificate");
}

}  // namespace formation
