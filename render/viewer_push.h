// The viewer's push: ctrl-drag pulls the selected drone towards the mouse, as MuJoCo's simulate
// perturbs a selected body, through the physics: a force in the drone's xfrc_applied, in the
// mjData that steps it (its slot's: the fleet's, or its own island's), which the consensus must
// reject once it lets go. The flight records it (flight/pushes.h: N_push_x,N_push_y).
//
// The force is the spring of MuJoCo's perturbation (mjv_applyPerturbForce): stiffness k (the
// model's <visual><map stiffness>, 100 /s^2 by default), the body's translational mass
// m = 1 / body_invweight0 as MuJoCo takes it, and damping sqrt(k) m:
//     F = k m (a - x) - sqrt(k) m (v - a'),
// x and v the drone's position and velocity at the step (its slides' qpos and qvel, what the sense
// stage measures), a the anchor and a' its velocity. The damping is on the velocity relative to
// the anchor, not to the ground: the anchor moves with the camera that follows the fleet at
// 50 m/s, and a damping against the ground would brake the whole flight. F has no z and no
// torque: a drone slides in the plane, and its heading is the controller's. Across a sideways
// push the drones' lateral grip (formation/sideslip_damping, 400 N s/m) resists: the drone moves
// over about c / (k m) seconds (1.8 s for the standard drone), a push along its heading at once.
//
// Between two frames of the window the anchor moves on with its velocity: a(t) = a_0 + a'(t - t_0).
#ifndef FORMATION_RENDER_VIEWER_PUSH_H_
#define FORMATION_RENDER_VIEWER_PUSH_H_

#include <Eigen/Core>

#include "flight/physics.h"

namespace formation {

struct PushAnchor {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // a_0 [m], world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // a' [m/s]
  double t0 = 0;                                       // when a = a_0 [s of the flight]
};

// The force above, on the drone of `slot` at time t [N, world frame].
Eigen::Vector2d PushForce(const DroneSlot& slot, const PushAnchor& anchor, double t);
// Writes PushForce into the slot's xfrc_applied (force x, y; z and the torque 0).
void ApplyPush(const DroneSlot& slot, const PushAnchor& anchor, double t);
// Zeroes the slot's xfrc_applied: the push is over.
void ReleasePush(const DroneSlot& slot);

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_PUSH_H_
