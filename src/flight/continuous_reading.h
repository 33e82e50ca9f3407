// Communicate by continuous reading (flight/communicate.h): at t_k every drone i reads
// xi_j(t_k - tau), xi'_j(t_k - tau), xi''_j(t_k - tau) of itself and of each neighbour j in N_i,
// with one tau = tau(t_k) drawn from the delay law for the whole fleet (paper eq. (3)). States
// between control steps are linearly interpolated (network.h, StateHistory::At); before t = 0 the
// initial state stands in.
#ifndef FORMATION_SRC_FLIGHT_CONTINUOUS_READING_H_
#define FORMATION_SRC_FLIGHT_CONTINUOUS_READING_H_

#include <vector>

#include "flight/communicate.h"

namespace formation {

class ContinuousReading final : public Communication {
 public:
  // `reach`: HistoryReach's seconds of history.
  ContinuousReading(const Fleet& fleet, const DelayLaw& delay, double reach);

  void Step(FlightFrame& frame) override;
  void Finish(RunSummary&) const override {}
  bool packets() const override { return false; }

 private:
  const Fleet& fleet_;
  DelaySampler delay_;
  StateHistory history_;
  std::vector<PublishedState> delayed_;  // every drone at t_k - tau
  // Drone i's neighbours' states, contiguous from begin_[i] (their offsets set once).
  std::vector<ReceivedState> received_;
  std::vector<int> begin_;  // n + 1 offsets into received_
  long mode_version_ = -1;  // the mode the layout was built for
  // Lays received_ out for `mode`'s graph and offsets.
  void Rebuild(const FleetMode& mode);
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_CONTINUOUS_READING_H_
