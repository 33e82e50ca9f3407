// Communicate over packets (flight/communicate.h; the laws in link.h). Every 1/f seconds (from
// t = 1/f) each drone j broadcasts its state stamped t_k on each link j -> i, with latency
// tau(t_k) (the fleet's delay law, or the link's own formation/links law) plus the link's
// jitter, lost by the link's loss process (seeded per link from formation/network_seed and the
// link's index); before the first packet arrives, a receiver holds the initial state stamped 0.
//
// Drone i's link term with j uses j's state and i's own state at the packet's stamp s_ij (from
// i's history), so a common translation still cancels; the self terms read i's state at the
// newest stamp it holds (`delayed`) or its current state (`local`). A drone that hears nobody
// reads itself as under continuous reading, at t_k - tau(t_k).
//
// frame.tau is the largest age of information t_k - s_ij over every link; frame.network[i] is
// drone i's largest age over its in-links and the packets lost on them so far.
#ifndef FORMATION_SRC_FLIGHT_PACKET_NETWORK_H_
#define FORMATION_SRC_FLIGHT_PACKET_NETWORK_H_

#include <optional>
#include <utility>
#include <vector>

#include "flight/communicate.h"

namespace formation {

class PacketNetwork final : public Communication {
 public:
  // `reach`: HistoryReach's seconds of history. Precondition: network.sampled().
  PacketNetwork(const Fleet& fleet, const NetworkSpec& network, const DelayLaw& delay,
                double reach);

  void Step(FlightFrame& frame) override;
  void Finish(RunSummary& summary) const override;
  bool packets() const override { return true; }

 private:
  const Fleet& fleet_;
  const NetworkSpec network_;
  DelaySampler delay_;
  StateHistory history_;
  long broadcast_stride_ = 0;  // control steps per broadcast
  // One Link per directed edge j -> i, drone i's in-links contiguous from begin_[i].
  std::vector<Link> links_;
  std::vector<int> from_;  // each link's sender j
  // A link's own latency law (formation/links); nullopt: the fleet's.
  std::vector<std::optional<DelaySampler>> latency_;
  std::vector<int> begin_;  // n + 1 offsets into links_
  // Per link: what its receiver holds (the sender's offset set once), and the receiver's own
  // state at that packet's stamp.
  std::vector<ReceivedState> received_;
  std::vector<PublishedState> self_at_stamps_;
  // The links of a mode that ended (a failed sender or receiver, a link down): their counters.
  std::vector<LinkSummary> retired_;
  long mode_version_ = -1;
  // Lays the links out for `mode`'s graph at t_k: a link that stays keeps its state, a new one
  // (a repair, a join, a link back) starts holding the sender's state at t_k - tau(t_k) (at t_0,
  // every link's initial state).
  void Rebuild(const FleetMode& mode, const FlightFrame& frame, double tau);
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PACKET_NETWORK_H_
