// The physics stage over islands (flight/physics.h): drone i steps in its own mjData of a
// one-drone model (flight/island_model.h), the islands on a oneTBB thread pool.
//
// Threads: `threads` workers in a task_arena of this flight's own (no other flight's work, and
// no more threads than asked: sweeps fly one thread per flight). The islands are cut into
// contiguous chunks of kGrain drones (the work of one chunk is about 30 us, well over the pool's
// per-task cost), so a small fleet steps on the calling thread alone. Each island's arithmetic
// is the same whichever thread steps it and whatever the chunks (it shares nothing with the
// other islands: its own mjData, its own grip, read-only models), so the telemetry is the same
// bit for bit for any number of threads; MuJoCo's warnings are read after the step, in drone
// order, and reported with the fleet's own qpos, dof or actuator index, as the single model
// would name them.
#ifndef FORMATION_SRC_FLIGHT_ISLAND_PHYSICS_H_
#define FORMATION_SRC_FLIGHT_ISLAND_PHYSICS_H_

#include <oneapi/tbb/task_arena.h>

#include <memory>
#include <string>
#include <vector>

#include "fleet/model.h"
#include "flight/island_model.h"
#include "flight/physics.h"

namespace formation {

class IslandPhysics final : public Physics {
 public:
  static constexpr int kGrain = 16;  // drones per task

  // Preconditions: !IslandObstacle(fleet), threads >= 1 (std::invalid_argument if not).
  IslandPhysics(const Fleet& fleet, int threads);
  ~IslandPhysics() override;
  void Reset() override;
  std::string Step(const FlightFrame& frame) override;

  int model_count() const { return static_cast<int>(islands_.models.size()); }

 private:
  void StepIsland(int i);
  // MuJoCo's warning of island i in the fleet's terms; empty if none.
  std::string Warning(int i) const;

  const Fleet& fleet_;
  IslandModels islands_;
  std::vector<DataPtr> data_;               // one per drone
  std::vector<MeasuredHeading> headings_;   // one per drone
  std::vector<SideslipGrip> grips_;         // one per drone
  std::unique_ptr<tbb::task_arena> arena_;  // null for one thread
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_ISLAND_PHYSICS_H_
