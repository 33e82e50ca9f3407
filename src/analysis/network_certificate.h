// The rate-free certificate of a fleet flying over packets (link.h): every link its own delay.
//
// Channels. Under packets drone i evaluates each link term with the neighbour's state and its own
// state both at the packet's stamp s_ij, and (self terms `delayed`) its self terms at its newest
// stamp (flight/packet_network.h). Per axis, write each delayed term as c(t - a) = c(t) -
// Delta_a(c')(t), Delta_a(v)(t) = integral_{t - a(t)}^{t} v(s) ds, with the term's own age a(t):
//   link j -> i   c_ij = k1 (xt_j - xt_i) + k2 (xt'_j - xt'_i)     age a_ij(t)
//   self i        c_i  = -k3 xt''_i - k4 h_i xt'_i                 age min_j a_ij(t) (delayed only)
// Every channel vanishes on a common translation, so it is a row of C on the disagreement state z
// of delay_system.h. With M (n x m) summing each drone's channels (M C = Kr, the last block row of
// Br, with self terms delayed; with self terms local the Kr - M C part stays in the loop undelayed)
// and E = [0; 0; I], the loop is z' = A_cl z - E M w, v = C z', w = Delta(v), that is
//
//    G(s) = -C s (sI - A_cl)^{-1} E M   (m x m; realisation A_cl, E M, -C A_cl, -C E M),
//
// A_cl = Ar + Br the delay-free loop either way (an undelayed term is its own value at a = 0).
//
// Uncertainty. The channels' delays are independent, so Delta = diag(Delta_c) with ||Delta_c|| <=
// T_c (small_gain.h: the gain of one Delta is at most its delay bound), and only a DIAGONAL
// scaling D commutes with it (a full X, valid for one shared delay, is not). With Tb = diag(T_c),
// the loop is stable for every such set of delays if A_cl is Hurwitz and, for some diagonal D > 0,
//
//    || D^{1/2} Tb^{1/2} G Tb^{1/2} D^{-1/2} ||_inf < 1                                  (NSG)
//
// (Tb^{1/2} G Tb^{1/2} is a diagonal similarity of Tb G: small gain with Delta_c / T_c, of gain at
// most 1). The margin rho = 1 / that norm: every bound times rho is still certified, so the
// channels' own bounds are certified iff rho >= 1. With one bound T for every channel, (NSG) is
// T < 1 / inf_D ||D^{1/2} G D^{-1/2}||_inf: the per-link certificate T_link, below the shared-delay
// certificate of small_gain.h (a larger uncertainty set). D is searched on a frequency grid and the
// result re-verified by the Hamiltonian test (small_gain.h's Certify, diagonal scaling).
#ifndef FORMATION_SRC_ANALYSIS_NETWORK_CERTIFICATE_H_
#define FORMATION_SRC_ANALYSIS_NETWORK_CERTIFICATE_H_

#include <functional>
#include <string>
#include <vector>

#include "analysis/small_gain.h"
#include "fleet/gains.h"
#include "fleet/graph.h"
#include "network/link.h"

namespace formation {

// One delayed channel: the link from -> drone, or drone's self terms (from == -1).
struct NetworkChannel {
  int drone = 0;
  int from = -1;
  bool self() const { return from < 0; }
};

struct NetworkLoop {
  StateSpace g;                          // G of the header, on the disagreement state
  std::vector<NetworkChannel> channels;  // G's rows and columns, links of drone 0 first, then 1...
};

// The channel loop of `topology` with `gains`, the self terms delayed or local. Preconditions:
// those of ReducedConsensusSystem (std::invalid_argument).
NetworkLoop NetworkSmallGainLoop(const Topology& topology, const Gains& gains,
                                 NetworkSpec::SelfTerms self_terms);

// Each channel's age bound: link_bound(link) for a link; for a self channel the smallest bound of
// its drone's in-links, or drone_without_links_bound for a drone that hears nobody (it reads
// itself through the fleet's delay law).
using LinkBound = std::function<double(const NetworkChannel& link)>;
std::vector<double> ChannelAgeBounds(const NetworkLoop& loop, const LinkBound& link_bound,
                                     double drone_without_links_bound);

struct NetworkCertificate {
  SmallGainStatus status = SmallGainStatus::kNotCertified;  // of the channels' own bounds
  double link_t_s = 0;  // T_link: every channel bounded by it is certified (0 unless certified)
  double margin = 0;    // rho for the given bounds (0 unless computed and verified)
  SmallGainScaling scaling = SmallGainScaling::kNone;  // of the margin's certificate
  int channels = 0, states = 0;
  double seconds = 0;
  std::string reason;  // why not certified / failed
};

// (NSG) for `bounds` (one per channel, each >= 0; any +infinity: only T_link is computed, the
// status is then not certified). options.scaling kAuto means diagonal; kFull is refused
// (std::invalid_argument: it does not commute with independent delays).
NetworkCertificate CertifyNetwork(const NetworkLoop& loop, const std::vector<double>& bounds,
                                  SmallGainOptions options = {});

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_NETWORK_CERTIFICATE_H_
