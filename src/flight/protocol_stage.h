// Protocol stage: each drone's u_i from what it knows (protocol.h, the paper's eq. (6) with the
// corrected signs).
//
// Reads: frame.views (communicate); adds xi* to the views of informed drones (h_i = 1).
// Writes: frame.u, u_i [m/s^3], world frame.
#ifndef FORMATION_SRC_FLIGHT_PROTOCOL_STAGE_H_
#define FORMATION_SRC_FLIGHT_PROTOCOL_STAGE_H_

#include "fleet/gains.h"
#include "fleet/model.h"
#include "flight/frame.h"

namespace formation {

void RunProtocol(const Fleet& fleet, const Gains& gains, FlightFrame& frame);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PROTOCOL_STAGE_H_
