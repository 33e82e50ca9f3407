#include "flight/physics.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <mutex>

namespace formation {
namespace {

thread_local const SideslipGrip* active_grip = nullptr;

void SideslipPassiveForce(const mjModel* m, mjData* d) {
  const SideslipGrip* grip = active_grip;
  if (!grip || grip->fleet->model.get() != m) return;
  const double damping = grip->damping;
  const std::vector<Drone>& drones = grip->fleet->drones;
  for (size_t i = 0; i < drones.size(); ++i) {
    const Drone& drone = drones[i];
    const double theta = d->qpos[drone.qpos_yaw];
    const MeasuredHeading& known = grip->headings[i];
    const bool same = known.known && std::bit_cast<std::uint64_t>(theta) ==
                                         std::bit_cast<std::uint64_t>(known.theta);
    const double s = same ? known.heading.y() : std::sin(theta);
    const double c = same ? known.heading.x() : std::cos(theta);
    const double v_lat = -d->qvel[drone.dof_x] * s + d->qvel[drone.dof_y] * c;
    d->qfrc_passive[drone.dof_x] += damping * v_lat * s;
    d->qfrc_passive[drone.dof_y] -= damping * v_lat * c;
  }
}

// The first MuJoCo warning raised in d since its last reset, as text; empty if none.
std::string MujocoWarning(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) return mju_warningText(i, d->warning[i].lastinfo);
  }
  return "";
}

}  // namespace

SingleModelPhysics::Scope::Scope(const SideslipGrip* grip) : previous_(active_grip) {
  static std::once_flag installed;
  std::call_once(installed, [] { mjcb_passive = &SideslipPassiveForce; });
  active_grip = grip;
}

SingleModelPhysics::Scope::~Scope() { active_grip = previous_; }

SingleModelPhysics::SingleModelPhysics(const Fleet& fleet)
    : fleet_(fleet),
      data_(mj_makeData(fleet.model.get())),
      grip_{&fleet, fleet.sideslip_damping, std::vector<MeasuredHeading>(fleet.size())} {}

void SingleModelPhysics::Reset() {
  mj_resetDataKeyframe(fleet_.model.get(), data_.get(), fleet_.keyframe);
  mj_forward(fleet_.model.get(), data_.get());
}

std::string SingleModelPhysics::Step(const FlightFrame& frame) {
  for (size_t i = 0; i < grip_.headings.size(); ++i) {
    const Measured& s = frame.measured[i];
    grip_.headings[i] = {true, s.body.theta, s.heading};
  }
  mj_step(fleet_.model.get(), data_.get());
  return MujocoWarning(data_.get());
}

}  // namespace formation
