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
  if (!grip || grip->model != m) return;
  const double damping = grip->damping;
  for (size_t i = 0; i < grip->drones.size(); ++i) {
    const Drone& drone = grip->drones[i];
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

}  // namespace

std::pair<int, int> FirstMujocoWarning(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) return {i, d->warning[i].lastinfo};
  }
  return {-1, 0};
}

GripScope::GripScope(const SideslipGrip* grip) : previous_(active_grip) {
  static std::once_flag installed;
  std::call_once(installed, [] { mjcb_passive = &SideslipPassiveForce; });
  active_grip = grip;
}

GripScope::~GripScope() { active_grip = previous_; }

SingleModelPhysics::SingleModelPhysics(const Fleet& fleet)
    : fleet_(fleet),
      data_(mj_makeData(fleet.model.get())),
      headings_(fleet.size()),
      grip_{fleet.model.get(), fleet.sideslip_damping, fleet.drones, headings_.data()} {
  for (const Drone& drone : fleet.drones) {
    slots_.push_back({&drone, data_.get(), fleet.model.get()});
  }
}

void SingleModelPhysics::Reset() {
  const GripScope grip(&grip_);
  mj_resetDataKeyframe(fleet_.model.get(), data_.get(), fleet_.keyframe);
  mj_forward(fleet_.model.get(), data_.get());
}

std::string SingleModelPhysics::Step(const FlightFrame& frame) {
  for (size_t i = 0; i < headings_.size(); ++i) {
    const Measured& s = frame.measured[i];
    headings_[i] = {true, s.body.theta, s.heading};
  }
  const GripScope grip(&grip_);
  mj_step(fleet_.model.get(), data_.get());
  const auto [warning, info] = FirstMujocoWarning(data_.get());
  return warning < 0 ? "" : mju_warningText(warning, info);
}

}  // namespace formation
