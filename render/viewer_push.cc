#include "viewer_push.h"

#include <cmath>

namespace formation {

Eigen::Vector2d PushForce(const DroneSlot& slot, const PushAnchor& anchor, double t) {
  const mjModel* m = slot.model;
  const mjData* d = slot.data;
  const Drone& drone = *slot.drone;
  // mjv_applyPerturbForce's stiffness and mass.
  const double k = m->vis.map.stiffness;
  const double mass = 1.0 / std::max(mjMINVAL, m->body_invweight0[2 * drone.body]);
  const Eigen::Vector2d x(d->qpos[drone.qpos_x], d->qpos[drone.qpos_y]);
  const Eigen::Vector2d v(d->qvel[drone.dof_x], d->qvel[drone.dof_y]);
  const Eigen::Vector2d a = anchor.position + anchor.velocity * (t - anchor.t0);
  return k * mass * (a - x) - std::sqrt(k) * mass * (v - anchor.velocity);
}

void ApplyPush(const DroneSlot& slot, const PushAnchor& anchor, double t) {
  const Eigen::Vector2d f = PushForce(slot, anchor, t);
  mjtNum* applied = slot.data->xfrc_applied + 6 * slot.drone->body;
  applied[0] = f.x();
  applied[1] = f.y();
  for (int a = 2; a < 6; ++a) applied[a] = 0;
}

void ReleasePush(const DroneSlot& slot) {
  mjtNum* applied = slot.data->xfrc_applied + 6 * slot.drone->body;
  for (int a = 0; a < 6; ++a) applied[a] = 0;
}

}  // namespace formation
