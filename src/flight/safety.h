// Safety stage: the place where a filter may change each drone's u_i before it reaches the
// actuators (a barrier that keeps drones apart, say). Today it passes u_i through unchanged, so
// the flight is exactly the protocol's.
//
// Reads and writes: frame.u; may read anything the stages before it wrote (frame.measured,
// frame.views, frame.network).
#ifndef FORMATION_SRC_FLIGHT_SAFETY_H_
#define FORMATION_SRC_FLIGHT_SAFETY_H_

#include "flight/frame.h"

namespace formation {

class SafetyFilter {
 public:
  void Step(FlightFrame&) {}
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_SAFETY_H_
