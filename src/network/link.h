// The radio link j -> i of a sampled network: packet loss, per-packet latency jitter, the
// receiver's newest-packet rule, and the age of information it leaves (issue 12).
//
// Packets. Drone j broadcasts its state with a stamp t_k = k / f (f the broadcast rate, Hz).
// On link j -> i the packet is lost (LossProcess) or arrives at t_k + l_k, l_k = tau_ji(t_k) +
// jitter_k: the link's delay law (network.h) plus a per-packet jitter (JitterSpec). Jitter can
// reorder packets: the receiver keeps the packet with the NEWEST stamp it has seen, and a packet
// older than the one it holds is dropped as late (LinkReceiver).
//
// Age of information. a_ij(t) = t - (stamp held by i from j). Between arrivals it grows at rate 1,
// so it is a sawtooth, not a slowly varying delay. With latency at most l_max, at most K
// consecutive losses and rate f, a link's age is at most
//
//    a_max = l_max + (K + 1) / f                                                    (AoI bound)
//
// (the newest packet delivered is at most K + 1 periods old when the next one is sent, and it
// took at most l_max to arrive). With Bernoulli loss p and no cap K, m consecutive losses leave an
// age of at most l_max + (m + 1) / f, so the age exceeds T only after at least
// k(T) = floor((T - l_max) f) consecutive losses; over N broadcasts the union bound gives
// P(some a_ij > T) <= N p^k (AgeExceedanceBound).
//
// Loss processes (per link, seeded with SplitMix64 so the same seed loses the same packets on
// every machine):
//   none                       no packet is lost
//   bernoulli:P[:K]            each packet lost with probability P in [0, 1]
//   gilbert:PGB:PBG:LG:LB[:K]  Gilbert-Elliott: a two-state chain, good -> bad with probability
//                              PGB and bad -> good with PBG per packet, a packet lost with
//                              probability LG in the good state and LB in the bad one. Stationary
//                              loss rate (PBG LG + PGB LB) / (PGB + PBG); with LG = 0, LB = 1
//                              (Gilbert's channel) the mean burst of losses is 1 / PBG packets.
// K (optional, a whole number >= 0) caps the bursts: after K consecutive losses the next packet
// is delivered, which is what makes the AoI bound hard.
// Jitter laws (seconds, added to the link's delay law per packet):
//   none                       0
//   uniform:LO:HI              uniform in [LO, HI], 0 <= LO <= HI
//   shexp:SHIFT:MEAN:CAP       SHIFT + an exponential of mean MEAN, cut at CAP >= SHIFT (the cap
//                              keeps the latency bounded, as the certificate needs)
#ifndef FORMATION_SRC_NETWORK_LINK_H_
#define FORMATION_SRC_NETWORK_LINK_H_

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "base/split_mix64.h"
#include "network/network.h"

namespace formation {

// What a loss spec says (immutable, parsed once).
struct LossSpec {
  enum class Kind { kNone, kBernoulli, kGilbertElliott };
  Kind kind = Kind::kNone;
  double p = 0.0;                           // bernoulli
  double p_good_bad = 0.0, p_bad_good = 1;  // gilbert transitions
  double loss_good = 0.0, loss_bad = 1.0;   // gilbert loss probabilities
  int max_burst = -1;                       // K; -1: no cap
  std::string spec = "none";

  // Long-run fraction of packets lost (without the cap).
  double StationaryLossRate() const;
};

// Throws InputError naming `what` and the accepted forms.
LossSpec ParseLossSpec(const std::string& spec, const std::string& what);

// The losses of one link, packet by packet.
class LossProcess {
 public:
  LossProcess(const LossSpec& spec, std::uint64_t seed);
  // Whether the next packet is lost.
  bool NextLost();

 private:
  LossSpec spec_;
  SplitMix64 random_;
  bool bad_ = false;
  int burst_ = 0;  // consecutive losses so far
};

struct JitterSpec {
  enum class Kind { kNone, kUniform, kShiftedExponential };
  Kind kind = Kind::kNone;
  double lo = 0.0, hi = 0.0;  // uniform bounds; shexp: lo = SHIFT, hi = CAP
  double mean = 0.0;          // shexp
  std::string spec = "none";

  double UpperBound() const { return hi; }
};

// Throws InputError naming `what` and the accepted forms.
JitterSpec ParseJitterSpec(const std::string& spec, const std::string& what);

class JitterSampler {
 public:
  JitterSampler(const JitterSpec& spec, std::uint64_t seed);
  double Next();

 private:
  JitterSpec spec_;
  SplitMix64 random_;
};

// The receiver end of one link: the newest packet by stamp, and the link's counters.
class LinkReceiver {
 public:
  // Offers a packet stamped `stamp` that arrives now. Returns true when it replaces the held
  // one (a newer stamp); an older or equal stamp is counted as late and dropped.
  bool Offer(double stamp);
  bool has_packet() const { return held_stamp_ > -std::numeric_limits<double>::infinity(); }
  double held_stamp() const { return held_stamp_; }
  std::int64_t late() const { return late_; }

 private:
  double held_stamp_ = -std::numeric_limits<double>::infinity();
  std::int64_t late_ = 0;
};

// One directed link j -> i: the packets in flight, the receiver, and the link's statistics.
// Deterministic: the loss and jitter draws depend only on the seed and the order of Send calls.
class Link {
 public:
  Link(const LossSpec& loss, const JitterSpec& jitter, std::uint64_t seed);

  // What the receiver holds before the first packet arrives (not counted as sent).
  void Prime(double stamp, const PublishedState& state);

  // Drone j broadcasts `state` stamped `stamp`; `latency` is the link's delay law at the stamp
  // (>= 0), to which the packet's jitter is added. Stamps must increase.
  void Send(double stamp, double latency, const PublishedState& state);
  // Hands the receiver every packet that has arrived by `now`, in order of arrival; returns
  // whether the held packet changed.
  bool Deliver(double now);
  // The age of information at `now` (infinity before the first packet), and accumulates the
  // statistics; call once per control step, after Deliver.
  double Observe(double now);

  const LinkReceiver& receiver() const { return receiver_; }
  const PublishedState& held() const { return held_; }
  std::int64_t sent() const { return sent_; }
  std::int64_t lost() const { return lost_; }
  double max_age() const { return max_age_; }
  double mean_age() const { return observations_ ? age_sum_ / observations_ : 0.0; }

 private:
  struct Packet {
    double arrival, stamp;
    PublishedState state;
  };
  LossProcess loss_;
  JitterSampler jitter_;
  std::vector<Packet> in_flight_;  // a min-heap on (arrival, stamp)
  LinkReceiver receiver_;
  PublishedState held_;
  std::int64_t sent_ = 0, lost_ = 0, observations_ = 0;
  double last_stamp_ = -std::numeric_limits<double>::infinity();
  double max_age_ = 0.0, age_sum_ = 0.0;
};

// One link's own laws (formation/links, --links), overriding the network's defaults for it.
struct LinkOverride {
  int from = -1, to = -1;           // drone indices: the link from -> to
  std::optional<DelayLaw> latency;  // its delay law (network.h); nullopt: the fleet's
  std::optional<LossSpec> loss;
  std::optional<JitterSpec> jitter;
};

// Parses "FROM->TO key=VALUE [key=VALUE ...]; ..." with keys latency (a delay law), loss and
// jitter (the laws above), FROM and TO drone names, every link one of `neighbours` (whom each
// drone hears) and named once. Throws InputError naming `what`, the entry and what was expected.
std::vector<LinkOverride> ParseLinkOverrides(const std::string& spec,
                                             const std::vector<std::string>& drones,
                                             const std::vector<std::vector<int>>& neighbours,
                                             const std::string& what);

// One link's laws, resolved: its own where its override names them, else the network's defaults.
struct LinkLaws {
  const LossSpec* loss;
  const JitterSpec* jitter;
  const DelayLaw* latency;  // nullptr: the fleet's own delay law
  // l_max of the (AoI bound): the latency law's peak (`fleet_peak_s` for the fleet's own law) plus
  // the jitter's bound.
  double LatencyMax(double fleet_peak_s) const;
};

// What a fleet says about its network (models/README.md, `formation/broadcast_rate` and the
// fields after it). Rate 0 is continuous reading (network.h): every drone reads its neighbours'
// states at t - tau(t), today's model and the default.
struct NetworkSpec {
  // Which state the self terms (-k3 xt''_i - k4 h_i xt'_i) read under packets: `delayed`, the
  // drone's own state at the stamp of the newest packet it holds (the paper's protocol, where
  // every term sees the same delay); `local`, its current state (a drone knows itself without a
  // radio).
  enum class SelfTerms { kDelayed, kLocal };
  double broadcast_rate_hz = 0.0;
  LossSpec loss;
  JitterSpec jitter;
  SelfTerms self_terms = SelfTerms::kDelayed;
  std::uint64_t seed = 0;
  std::vector<LinkOverride> links;  // per-link laws; the links not named use the ones above
  std::string links_spec;           // their spec ("" when none)
  bool sampled() const { return broadcast_rate_hz > 0.0; }
  // Link from -> to's override, or nullptr.
  const LinkOverride* Override(int from, int to) const;
  // Link from -> to's laws (any pair: one without an override has the defaults).
  LinkLaws Laws(int from, int to) const;
  // The AoI bound of link from -> to (its own laws, else the defaults; the fleet's latency law
  // has peak `latency_peak_s`); +infinity when its loss has no burst cap.
  double WorstLinkAge(int from, int to, double latency_peak_s) const;
};

std::string ToString(NetworkSpec::SelfTerms self_terms);

// The (AoI bound) above: l_max + (K + 1) / f. Preconditions: rate > 0, K >= 0, l_max >= 0.
double WorstCaseAge(double latency_max_s, int max_burst, double rate_hz);

// The (AoI bound) for a network whose latency law peaks at `latency_peak_s`: l_max = the peak +
// the jitter's bound, K = 0 without loss; the largest of the default laws' and each overridden
// link's own. nullopt for continuous reading (rate 0) and for a loss without a burst cap (the age
// has no hard bound).
std::optional<double> WorstCaseAge(const NetworkSpec& network, double latency_peak_s);

// Union bound on the probability that a Bernoulli(p) link's age exceeds T at some time during
// `broadcasts` packets (see above), at most 1; 1 when k(T) = 0 (the age can pass T without a
// loss). Preconditions: p in [0, 1], rate > 0, broadcasts >= 0.
double AgeExceedanceBound(double p, double threshold_s, double latency_max_s, double rate_hz,
                          double broadcasts);

}  // namespace formation

#endif  // FORMATION_SRC_NETWORK_LINK_H_
