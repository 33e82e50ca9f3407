// Communicate stage: what each drone knows at t_k of its own and its neighbours' states.
//
// Reads: frame.t, frame.step, frame.published (the states just measured, published into the
// stage's StateHistory).
// Writes: frame.tau and frame.views (and, under packets, frame.network), views[i] as the
// protocol's LocalView (protocol.h) without xi*, which the protocol stage adds for informed
// drones.
//
// Two ways (the fleet's formation/broadcast_rate f; link.h):
//  - continuous reading (f = 0, flight/continuous_reading.h): every drone reads its own and its
//    neighbours' states at t_k - tau(t_k), tau the fleet's delay law (paper eq. (3));
//  - packets (f > 0, flight/packet_network.h): drones broadcast every 1/f s over lossy links,
//    and each reads the newest packet it holds; tau is then the largest age of information.
// The history keeps only as far back as the flight can read (HistoryReach).
#ifndef FORMATION_SRC_FLIGHT_COMMUNICATE_H_
#define FORMATION_SRC_FLIGHT_COMMUNICATE_H_

#include <memory>
#include <string>

#include "fleet/model.h"
#include "flight/frame.h"
#include "flight/run_summary.h"
#include "network/link.h"
#include "network/network.h"

namespace formation {

class Communication {
 public:
  virtual ~Communication() = default;
  virtual void Step(FlightFrame& frame) = 0;
  // Each link's counters at the end of the flight (packets only).
  virtual void Finish(RunSummary& summary) const = 0;
  virtual bool packets() const = 0;
};

// How far back a flight of `flight_s` seconds can ever read: tau <= the law's peak (under
// packets the worst-case age of information, link.h), and nothing before t = 0 (the initial
// state stands in for it). Throws InputError naming `what` when the history would need more
// than 256 MB.
double HistoryReach(const Fleet& fleet, const NetworkSpec& network, const DelayLaw& delay,
                    double flight_s, const std::string& what);

// The stage for `network`: continuous reading or packets. `what` names the delay law's source
// in messages (HistoryReach).
std::unique_ptr<Communication> MakeCommunication(const Fleet& fleet, const NetworkSpec& network,
                                                 const DelayLaw& delay, double flight_s,
                                                 const std::string& what);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_COMMUNICATE_H_
