// The network: when each drone hears its neighbours.
//
// Every control step each drone publishes its state s_i = (xi_i, xi'_i, xi''_i) into a shared
// history. A receiver at time t reads the states published at t - tau(t) (its neighbours' and
// its own), linearly interpolated between the two bracketing control steps; before t = 0 the
// history holds the initial state. Delay laws tau(t) >= 0:
//   none                  tau = 0
//   const:T               tau = T
//   sin2:PEAK[:RATE]      tau = PEAK sin^2(RATE t), RATE defaults to 2 (the paper's law is
//                         sin2:0.15); |tau'| <= PEAK * RATE
//   random:PEAK:RATE:SEED piecewise linear between knots every kRandomKnotPeriod seconds, each
//                         knot a bounded random step from the last: 0 <= tau <= PEAK and
//                         |tau'| <= RATE; the same SEED gives the same tau(t) everywhere.
#ifndef FORMATION_SRC_NETWORK_NETWORK_H_
#define FORMATION_SRC_NETWORK_NETWORK_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "base/split_mix64.h"

namespace formation {

inline constexpr double kRandomKnotPeriod = 0.05;  // s

// What a delay law says: immutable, parsed once (by ParseDelayLaw), held by the fleet and the
// options; a run draws tau(t) from its own DelaySampler.
class DelayLaw {
 public:
  enum class Kind { kNone, kConstant, kSin2, kRandom };

  DelayLaw() = default;
  Kind kind() const { return kind_; }
  double peak() const { return peak_; }  // T: an upper bound of tau(t)
  double rate_bound() const;             // an upper bound of |tau'(t)|
  double rate() const { return rate_; }  // sin2's RATE, random's RATE (else 0)
  std::uint64_t seed() const { return seed_; }
  const std::string& spec() const { return spec_; }

 private:
  friend DelayLaw ParseDelayLaw(const std::string& spec, const std::string& what);
  Kind kind_ = Kind::kNone;
  std::string spec_ = "none";
  double peak_ = 0, rate_ = 0;
  std::uint64_t seed_ = 0;
};

// Throws InputError naming `what` and the accepted forms.
DelayLaw ParseDelayLaw(const std::string& spec, const std::string& what);

// tau(t) of one law for one run: `random` draws its knots lazily, in order, from its SEED, so
// two samplers of the same law give the same tau(t) whatever times they are asked.
class DelaySampler {
 public:
  explicit DelaySampler(const DelayLaw& law);
  const DelayLaw& law() const { return law_; }
  double Tau(double t);  // t >= 0

 private:
  DelayLaw law_;
  SplitMix64 random_;
  std::vector<double> knots_;
};

// (xi, xi', xi'') of one drone, world frame.
struct PublishedState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
};

// What every drone has published, one entry per control step k at t_k = k * period; enough
// steps are kept to read back `max_delay` seconds.
class StateHistory {
 public:
  StateHistory(int drones, double period, double max_delay);

  // Appends the states at t_k, k = number of previous calls. Precondition: one per drone.
  void Publish(const std::vector<PublishedState>& states);
  // Drone i's state at time s <= latest time, linearly interpolated; s <= 0 gives the first
  // published state. Precondition: s >= latest time - max_delay.
  PublishedState At(int drone, double s) const;
  // Every drone's At(i, s), into out[i]: the bracketing steps are found once for the fleet.
  void AtAll(double s, std::vector<PublishedState>& out) const;
  double latest_time() const { return (published_ - 1) * period_; }

 private:
  const PublishedState& Entry(long k, int drone) const;
  int drones_;
  double period_;
  long capacity_;  // control steps kept
  long published_ = 0;
  std::vector<PublishedState> ring_;  // capacity_ x drones_
  std::vector<PublishedState> initial_;
};

}  // namespace formation

#endif  // FORMATION_SRC_NETWORK_NETWORK_H_
