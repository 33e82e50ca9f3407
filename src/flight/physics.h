// Physics stage: MuJoCo steps the fleet's single model (one mjModel, one mjData for every drone).
//
// Reads: mjData::ctrl as the actuate stage wrote it, and the headings the sense stage measured.
// Writes: the whole mjData, from t_k to t_{k+1} = t_k + dt (mj_step, the model's integrator).
//
// A passive force models the lateral grip the paper's kinematics assume: in the body frame the
// side-slip speed v_lat = xi'.n is damped by F_lat = -c v_lat n, with c the model's
// formation/sideslip_damping (world frame: qfrc_passive on the x and y slides).
//
// mjcb_passive is one function pointer for the whole process, while several flights may step at
// once on different threads (python's sweeps). Each thread points a thread_local slot at the
// flight it is stepping (Activate); the callback reads that slot, so the per-step path takes no
// lock, and flights on other threads, even of the same mjModel, never see each other's forces.
#ifndef FORMATION_SRC_FLIGHT_PHYSICS_H_
#define FORMATION_SRC_FLIGHT_PHYSICS_H_

#include <mujoco/mujoco.h>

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

struct SideslipGrip {
  const Fleet* fleet = nullptr;
  double damping = 0;
  std::vector<MeasuredHeading> headings;  // one per drone
};

class SingleModelPhysics {
 public:
  explicit SingleModelPhysics(const Fleet& fleet);

  // Makes this flight's grip the calling thread's passive force while in scope.
  class Scope {
   public:
    explicit Scope(const SideslipGrip* grip);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    const SideslipGrip* previous_;
  };
  [[nodiscard]] Scope Activate() const { return Scope(&grip_); }

  // The fleet's keyframe, then mj_forward: the state at t_0.
  void Reset();
  // One mj_step from the commands in ctrl. Returns MuJoCo's first warning of the step as text
  // (MuJoCo then resets mjData, so what follows would not be the flight); empty if none.
  std::string Step(const FlightFrame& frame);

  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }

 private:
  const Fleet& fleet_;
  DataPtr data_;
  SideslipGrip grip_;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PHYSICS_H_
