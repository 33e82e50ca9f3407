// The actuation map: virtual input u_i -> (yaw torque tau_i, thrust rate alpha_i), the exact
// inverse of xi''' = u for the paper's drone model.
//
// Model (world frame, heading h = (cos th, sin th), normal n = (-sin th, cos th)):
//   xi' = v h,  th' = w,  v' = F/m,  w' = tau/J,  F' = alpha.
// Differentiating, with h' = w n and n' = -w h:
//   xi''  = (F/m) h + v w n
//   xi''' = (alpha/m) h + (F/m) w n + (F/m) w n + v (tau/J) n - v w^2 h
//         = (alpha/m - v w^2) h + (2 F w / m + v tau / J) n.
// Setting xi''' = u and projecting on h and n:
//   alpha = m (u.h + v w^2)              = m (u_x cos th + u_y sin th + v w^2)
//   tau   = J (u.n - 2 F w / m) / v      = J (-u_x sin th + u_y cos th - 2 F w / m) / v.
// Guard: tau needs 1/v. Below min_speed the map uses v_eff = min_speed with the sign of v
// (+ at v = 0), so the torque stays bounded; the turn is then slower than u asks, which only
// matters at standstill, never in a converged formation.
#ifndef FORMATION_SRC_FLIGHT_ACTUATION_H_
#define FORMATION_SRC_FLIGHT_ACTUATION_H_

#include <Eigen/Core>
#include <cmath>

namespace formation {

// The drone's own, current (undelayed) state the map needs.
struct BodyState {
  double theta = 0;   // heading [rad]
  double v = 0;       // forward speed along the heading [m/s]
  double omega = 0;   // yaw rate [rad/s]
  double thrust = 0;  // F [N]
};

struct ActuatorCommand {
  double torque = 0;       // tau_i [N m]
  double thrust_rate = 0;  // alpha_i [N/s]
};

// Preconditions: mass > 0, yaw_inertia > 0, min_speed > 0.
ActuatorCommand MapToActuators(const Eigen::Vector2d& u, const BodyState& state, double mass,
                               double yaw_inertia, double min_speed);
// The same with h = (cos th, sin th) already computed (the loop needs it for every drone).
ActuatorCommand MapToActuators(const Eigen::Vector2d& u, const BodyState& state,
                               const Eigen::Vector2d& heading, double mass, double yaw_inertia,
                               double min_speed);

// The ideal model's xi'' = (F/m) h + v w n.
Eigen::Vector2d ModelAcceleration(const BodyState& state, double mass);
Eigen::Vector2d ModelAcceleration(const BodyState& state, const Eigen::Vector2d& heading,
                                  double mass);

// h = (cos th, sin th).
inline Eigen::Vector2d Heading(double theta) { return {std::cos(theta), std::sin(theta)}; }

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_ACTUATION_H_
