// Sense stage: every drone's state at t_k, measured from MuJoCo.
//
// Reads: the physics' mjData at t_k, through each drone's slot (physics.h: its addresses, model.h,
// Drone, in the single model or in its island).
// Writes: frame.measured and frame.published. Per drone i, world frame:
//   xi = (slide qpos x, y), xi' = (slide qvel x, y), heading th = the hinge's qpos, h = (cos th,
//   sin th), n = (-sin th, cos th), forward speed v = xi'.h, yaw rate w = the hinge's qvel,
//   thrust F = the integrator's activation, side slip v_lat = xi'.n, and
//   xi'' = (F/m) h + v w n (actuation.h, ModelAcceleration: the model's acceleration from F, w).
#ifndef FORMATION_SRC_FLIGHT_SENSE_H_
#define FORMATION_SRC_FLIGHT_SENSE_H_

#include <mujoco/mujoco.h>

#include "fleet/model.h"
#include "flight/frame.h"
#include "flight/physics.h"

namespace formation {

// One drone's measurement.
Measured MeasureDrone(const Drone& drone, const mjData* d);

// The stage: every drone, slots[i] for drone i.
void Sense(std::span<const DroneSlot> slots, FlightFrame& frame);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_SENSE_H_
