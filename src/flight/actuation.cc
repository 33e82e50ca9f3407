#include "flight/actuation.h"

#include <cmath>

#include "base/demand.h"

namespace formation {

ActuatorCommand MapToActuators(const Eigen::Vector2d& u, const BodyState& s, double mass,
                               double yaw_inertia, double min_speed) {
  return MapToActuators(u, s, Heading(s.theta), mass, yaw_inertia, min_speed);
}

ActuatorCommand MapToActuators(const Eigen::Vector2d& u, const BodyState& s,
                               const Eigen::Vector2d& heading, double mass, double yaw_inertia,
                               double min_speed) {
  FORMATION_DEMAND(mass > 0 && yaw_inertia > 0 && min_speed > 0, mass, yaw_inertia, min_speed);
  const Eigen::Vector2d normal(-heading.y(), heading.x());
  const double v_eff = std::abs(s.v) >= min_speed ? s.v : std::copysign(min_speed, s.v);
  ActuatorCommand command;
  command.thrust_rate = mass * (u.dot(heading) + s.v * s.omega * s.omega);
  command.torque = yaw_inertia * (u.dot(normal) - 2.0 * s.thrust * s.omega / mass) / v_eff;
  return command;
}

Eigen::Vector2d ModelAcceleration(const BodyState& s, double mass) {
  return ModelAcceleration(s, Heading(s.theta), mass);
}

Eigen::Vector2d ModelAcceleration(const BodyState& s, const Eigen::Vector2d& heading, double mass) {
  const Eigen::Vector2d normal(-heading.y(), heading.x());
  return (s.thrust / mass) * heading + s.v * s.omega * normal;
}

}  // namespace formation
