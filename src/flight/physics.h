// Physics stage: MuJoCo steps the fleet from t_k to t_{k+1} = t_k + dt (mj_step, the model's
// integrator). Two ways, one interface (Physics), chosen per flight (SimulationOptions::physics):
//   single   SingleModelPhysics: the fleet's one mjModel and one mjData for every drone;
//   islands  IslandPhysics (flight/island_physics.h): one mjData per drone of a one-drone model
//            derived from the fleet's (flight/island_model.h), stepped on a thread pool.
// Both give the same telemetry bit for bit (tests/flight/island_physics_test.cc).
//
// Reads: mjData::ctrl as the actuate stage wrote it, and the headings the sense stage measured.
// Writes: the mjData, from t_k to t_{k+1}.
// The stages that read or write MuJoCo's state (sense, actuate) find drone i through slots():
// its addresses (model.h, Drone) and the mjData that holds them, whichever way it steps.
//
// A passive force models the lateral grip the paper's kinematics assume: in the body frame the
// side-slip speed v_lat = xi'.n is damped by F_lat = -c v_lat n, with c the model's
// formation/sideslip_damping (world frame: qfrc_passive on the x and y slides).
//
// mjcb_passive is one function pointer for the whole process, while several flights (python's
// sweeps), or the islands of one flight, step at once on different threads. Each thread points a
// thread_local slot at the grip of the model it is stepping (GripScope); the callback reads that
// slot, so the per-step path takes no lock, and other threads, even of the same mjModel, never
// see each other's forces.
#ifndef FORMATION_SRC_FLIGHT_PHYSICS_H_
#define FORMATION_SRC_FLIGHT_PHYSICS_H_

#include <mujoco/mujoco.h>

#include <span>
#include <string>
#include <vector>

#include "fleet/model.h"
#include "flight/frame.h"

namespace formation {

// The heading of a drone as last measured: at that qpos (every call of an Euler step) the grip
// reuses it instead of calling sin and cos again; the bits are the same.
struct MeasuredHeading {
  bool known = false;
  double theta = 0;
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();  // (cos theta, sin theta)
};

// The grip of the drones of one mjModel: drones[i]'s addresses in it, headings[i] its heading.
struct SideslipGrip {
  const mjModel* model = nullptr;
  double damping = 0;
  std::span<const Drone> drones;
  const MeasuredHeading* headings = nullptr;
};

// Makes `grip` the calling thread's passive force while in scope.
class GripScope {
 public:
  explicit GripScope(const SideslipGrip* grip);
  ~GripScope();
  GripScope(const GripScope&) = delete;
  GripScope& operator=(const GripScope&) = delete;

 private:
  const SideslipGrip* previous_;
};

// Where drone i lives: its addresses (and the fleet's mass and inertia), the mjData that holds
// them and that mjData's model (the fleet's, or drone i's island).
struct DroneSlot {
  const Drone* drone = nullptr;
  mjData* data = nullptr;
  const mjModel* model = nullptr;
};

// The first MuJoCo warning raised in d since its last reset as (warning index, its info); -1 if
// none.
std::pair<int, int> FirstMujocoWarning(const mjData* d);

class Physics {
 public:
  virtual ~Physics() = default;
  // The fleet's keyframe, then mj_forward: the state at t_0.
  virtual void Reset() = 0;
  // One mj_step of every drone from the commands in ctrl. Returns MuJoCo's first warning of the
  // step as text (MuJoCo then resets mjData, so what follows would not be the flight); empty if
  // none.
  virtual std::string Step(const FlightFrame& frame) = 0;
  // Drone i's slot, in formation/drones order; stable for the flight.
  std::span<const DroneSlot> slots() const { return slots_; }

 protected:
  std::vector<DroneSlot> slots_;
};

class SingleModelPhysics final : public Physics {
 public:
  explicit SingleModelPhysics(const Fleet& fleet);
  void Reset() override;
  std::string Step(const FlightFrame& frame) override;

 private:
  const Fleet& fleet_;
  DataPtr data_;
  std::vector<MeasuredHeading> headings_;  // one per drone
  SideslipGrip grip_;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PHYSICS_H_
