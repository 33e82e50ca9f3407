// Monitors: judges of the flight that read the frame and fill the summary; they never change
// what the drones do, except that one may end the flight (frame.last). The loop calls every
// monitor in its list, in order, at each step:
//   Observe       after actuate, before physics: the state at t_k and the commands for it;
//   AfterPhysics  after the step to t_{k+1} (not on the last step), with MuJoCo's warning;
//   Finish        once, on the last step, after the loop set summary.end_time_s.
// A monitor may read what a monitor before it in the list wrote into the frame.
#ifndef FORMATION_SRC_FLIGHT_MONITOR_H_
#define FORMATION_SRC_FLIGHT_MONITOR_H_

#include <string>

#include "flight/frame.h"
#include "flight/run_summary.h"

namespace formation {

class Monitor {
 public:
  virtual ~Monitor() = default;
  virtual void Observe(FlightFrame& frame, RunSummary& summary) = 0;
  // `warning`: MuJoCo's first warning of the step as text, empty if none.
  virtual void AfterPhysics(FlightFrame&, const std::string& /*warning*/, RunSummary&) {}
  virtual void Finish(const FlightFrame&, RunSummary&) {}
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_MONITOR_H_
