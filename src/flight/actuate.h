// Actuate stage: each drone's u_i mapped to its actuators with its *current* own state
// (actuation.h: the yaw torque tau_i and the thrust rate alpha_i that realise the jerk u_i in
// the unicycle model), written into MuJoCo's ctrl.
//
// Reads: frame.u (after the safety stage) and frame.measured.
// Writes: frame.commands and mjData::ctrl at each drone's torque and thrust-rate actuators,
// through its slot (physics.h).
#ifndef FORMATION_SRC_FLIGHT_ACTUATE_H_
#define FORMATION_SRC_FLIGHT_ACTUATE_H_

#include <mujoco/mujoco.h>

#include "fleet/model.h"
#include "flight/frame.h"
#include "flight/physics.h"

namespace formation {

void Actuate(const Fleet& fleet, std::span<const DroneSlot> slots, FlightFrame& frame);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_ACTUATE_H_
