#include "flight/island_physics.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <stdexcept>

namespace formation {

IslandPhysics::IslandPhysics(const Fleet& fleet, int threads)
    : fleet_(fleet), islands_(DeriveIslandModels(fleet)), headings_(fleet.size()) {
  if (threads < 1) throw std::invalid_argument("IslandPhysics: threads must be >= 1");
  const int n = fleet.size();
  data_.reserve(n);
  grips_.reserve(n);
  for (int i = 0; i < n; ++i) {
    const mjModel* m = islands_.models[islands_.model_of[i]].get();
    data_.emplace_back(mj_makeData(m));
    if (!data_.back()) throw std::runtime_error("mj_makeData failed for an island");
    grips_.push_back({m, fleet.sideslip_damping, std::span(&islands_.drones[i], 1), &headings_[i]});
  }
  for (int i = 0; i < n; ++i) {
    slots_.push_back({&islands_.drones[i], data_[i].get(), grips_[i].model});
  }
  if (threads > 1) arena_ = std::make_unique<tbb::task_arena>(threads);
}

IslandPhysics::~IslandPhysics() = default;

void IslandPhysics::Reset() {
  const mjModel* fleet_model = fleet_.model.get();
  const int k = fleet_.keyframe;
  for (int i = 0; i < fleet_.size(); ++i) {
    const mjModel* m = islands_.models[islands_.model_of[i]].get();
    mjData* d = data_[i].get();
    const Drone& from = fleet_.drones[i];
    const Drone& to = islands_.drones[i];
    // The fleet's key, drone i's slice of it (mj_resetDataKeyframe on the single model).
    mj_resetData(m, d);
    d->time = fleet_model->key_time[k];
    const double* qpos = fleet_model->key_qpos + static_cast<long>(k) * fleet_model->nq;
    const double* qvel = fleet_model->key_qvel + static_cast<long>(k) * fleet_model->nv;
    const double* act = fleet_model->key_act + static_cast<long>(k) * fleet_model->na;
    const double* ctrl = fleet_model->key_ctrl + static_cast<long>(k) * fleet_model->nu;
    d->qpos[to.qpos_x] = qpos[from.qpos_x];
    d->qpos[to.qpos_y] = qpos[from.qpos_y];
    d->qpos[to.qpos_yaw] = qpos[from.qpos_yaw];
    d->qvel[to.dof_x] = qvel[from.dof_x];
    d->qvel[to.dof_y] = qvel[from.dof_y];
    d->qvel[to.dof_yaw] = qvel[from.dof_yaw];
    d->act[to.thrust_act] = act[from.thrust_act];
    d->ctrl[to.torque_actuator] = ctrl[from.torque_actuator];
    d->ctrl[to.thrust_actuator] = ctrl[from.thrust_actuator];
    headings_[i] = {};
    const GripScope grip(&grips_[i]);
    mj_forward(m, d);
  }
}

void IslandPhysics::StepIsland(int i) {
  const GripScope grip(&grips_[i]);
  mj_step(grips_[i].model, data_[i].get());
}

std::string IslandPhysics::Step(const FlightFrame& frame) {
  const int n = fleet_.size();
  for (int i = 0; i < n; ++i) {
    const Measured& s = frame.measured[i];
    headings_[i] = {true, s.body.theta, s.heading};
  }
  if (!arena_ || n <= kGrain) {
    for (int i = 0; i < n; ++i) StepIsland(i);
  } else {
    arena_->execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, n, kGrain),
          [&](const tbb::blocked_range<int>& range) {
            for (int i = range.begin(); i < range.end(); ++i) StepIsland(i);
          },
          tbb::simple_partitioner());
    });
  }
  // The single model reports its first warning by kind: the same here, the lowest drone first.
  std::pair<int, int> first{mjNWARNING, 0};
  int drone = -1;
  for (int i = 0; i < n; ++i) {
    const auto warning = FirstMujocoWarning(data_[i].get());
    if (warning.first >= 0 && warning.first < first.first) {
      first = warning;
      drone = i;
    }
  }
  return drone < 0 ? "" : Warning(drone);
}

std::string IslandPhysics::Warning(int i) const {
  auto [warning, info] = FirstMujocoWarning(data_[i].get());
  const Drone& from = fleet_.drones[i];
  const Drone& to = islands_.drones[i];
  const std::pair<int, int> qpos[] = {
      {to.qpos_x, from.qpos_x}, {to.qpos_y, from.qpos_y}, {to.qpos_yaw, from.qpos_yaw}};
  const std::pair<int, int> dofs[] = {
      {to.dof_x, from.dof_x}, {to.dof_y, from.dof_y}, {to.dof_yaw, from.dof_yaw}};
  const std::pair<int, int> actuators[] = {{to.torque_actuator, from.torque_actuator},
                                           {to.thrust_actuator, from.thrust_actuator}};
  auto map = [&](std::span<const std::pair<int, int>> table) {
    for (const auto& [local, fleet] : table) {
      if (local == info) {
        info = fleet;
        return;
      }
    }
  };
  if (warning == mjWARN_BADQPOS) map(qpos);
  if (warning == mjWARN_BADQVEL || warning == mjWARN_BADQACC || warning == mjWARN_INERTIA) {
    map(dofs);
  }
  if (warning == mjWARN_BADCTRL) map(actuators);
  return mju_warningText(warning, info);
}

}  // namespace formation
