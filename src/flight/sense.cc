#include "flight/sense.h"

#include "flight/actuation.h"

namespace formation {

Measured MeasureDrone(const Drone& drone, const mjData* d) {
  Measured out;
  const double theta = d->qpos[drone.qpos_yaw];
  const Eigen::Vector2d heading = Heading(theta);
  const Eigen::Vector2d normal(-heading.y(), heading.x());
  const Eigen::Vector2d velocity(d->qvel[drone.dof_x], d->qvel[drone.dof_y]);
  out.body = {theta, velocity.dot(heading), d->qvel[drone.dof_yaw], d->act[drone.thrust_act]};
  out.heading = heading;
  out.sideslip = velocity.dot(normal);
  out.published.position = Eigen::Vector2d(d->qpos[drone.qpos_x], d->qpos[drone.qpos_y]);
  out.published.velocity = velocity;
  out.published.acceleration = ModelAcceleration(out.body, heading, drone.mass);
  return out;
}

void Sense(std::span<const DroneSlot> slots, FlightFrame& frame) {
  for (size_t i = 0; i < slots.size(); ++i) {
    frame.measured[i] = MeasureDrone(*slots[i].drone, slots[i].data);
    frame.published[i] = frame.measured[i].published;
  }
}

}  // namespace formation
