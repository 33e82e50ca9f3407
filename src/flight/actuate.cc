#include "flight/actuate.h"

#include "flight/actuation.h"

namespace formation {

void Actuate(const Fleet& fleet, std::span<const DroneSlot> slots, FlightFrame& frame) {
  for (int i = 0; i < fleet.size(); ++i) {
    const Drone& drone = *slots[i].drone;
    mjData* d = slots[i].data;
    const Measured& s = frame.measured[i];
    // A failed or parked drone's controller is off: it coasts.
    const ActuatorCommand command = frame.mode->active(i)
                                        ? MapToActuators(frame.u[i], s.body, s.heading, drone.mass,
                                                         drone.yaw_inertia, fleet.min_speed)
                                        : ActuatorCommand{0.0, 0.0};
    frame.commands[i] = command;
    d->ctrl[drone.torque_actuator] = command.torque;
    d->ctrl[drone.thrust_actuator] = command.thrust_rate;
  }
}

}  // namespace formation
