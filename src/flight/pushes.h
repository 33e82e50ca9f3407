// Pushes: an external force on a drone, from outside the flight (the viewer's ctrl-drag), applied
// through the physics as MuJoCo's perturbations are: mjData::xfrc_applied of the drone's body in
// the mjData that steps it (its slot's: the fleet's one mjData, or its island's). The flight
// itself never writes xfrc_applied (mj_resetData zeroes it); whoever pushes writes it between two
// steps, and it acts on every step until it is written again.
//
// Reads: each slot's xfrc_applied (x and y: the drones slide in the plane, so z and the torque
// would do nothing or fight the yaw controller, and the pusher leaves them 0).
// Writes: frame.push, which the record stage writes as N_push_x,N_push_y (telemetry.h), so that a
// telemetry says when, where and how hard a drone was pushed.
#ifndef FORMATION_SRC_FLIGHT_PUSHES_H_
#define FORMATION_SRC_FLIGHT_PUSHES_H_

#include <span>

#include "flight/frame.h"
#include "flight/physics.h"

namespace formation {

// Precondition: frame.push.size() == slots.size().
void ReadPushes(std::span<const DroneSlot> slots, FlightFrame& frame);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PUSHES_H_
