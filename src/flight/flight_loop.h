// The flight: a fixed loop of stages over the drones, one pass per physics step k (t_k = k dt,
// dt = the model's timestep), which is also a control step:
//   1. sense        flight/sense.h           measure every drone's state at t_k from MuJoCo;
//      events       flight/events_stage.h    the schedule's changes due at t_k: the mode (who is
//                                            active, the repaired graph, informed set, offsets);
//      (pushes      flight/pushes.h          the viewer's flights: the external force on each
//                                            drone, for the record);
//   2. communicate  flight/communicate.h     what each drone knows of itself and its neighbours
//                                            (continuous reading at t_k - tau, or packets);
//   3. protocol     flight/protocol_stage.h  u_i, the paper's jerk command;
//   4. safety       flight/safety.h          may change u_i (a pass-through today);
//   5. actuate      flight/actuate.h         u_i -> (torque, thrust rate) into mjData::ctrl;
//   6. monitors     flight/monitor.h         judge the state at t_k (finite, errors, divergence,
//                                            side slip, settling); may end the flight;
//   7. physics      flight/physics.h         mj_step to t_{k+1} (not after the last step): the
//                                            single model or one island per drone;
//   8. record       flight/record.h          the telemetry row at t_k, every 1/rate seconds.
// The flight ends after `duration` seconds or when a monitor ends it; every monitor then
// finishes the summary. A new stage is one file and one line here; a new monitor one file and
// one line in the monitors' list (flight_loop.cc).
#ifndef FORMATION_SRC_FLIGHT_FLIGHT_LOOP_H_
#define FORMATION_SRC_FLIGHT_FLIGHT_LOOP_H_

#include <memory>
#include <span>
#include <string>

#include "fleet/model.h"
#include "flight/frame.h"
#include "flight/physics.h"
#include "flight/run_summary.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"

namespace formation {

// One flight, a step at a time: what FlyStages loops over, and what an interactive caller (the
// viewer) drives at its own pace. Every pass of Step() is one physics step k.
class Flight {
 public:
  // `options` already validated (ValidateSimulationOptions); `summary`'s gains and delay set by
  // the caller. Resets the physics to the keyframe: the state at t_0.
  Flight(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink,
         RunSummary& summary);
  ~Flight();
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  // Runs the stages at t_k, then steps the physics to t_{k+1} unless this was the last step.
  // Returns false once the last step is done (the duration reached or a monitor ended it); then
  // call Finish() once.
  bool Step();
  // Sets summary.end_time_s and lets every monitor and the network finish the summary.
  void Finish();

  const FlightFrame& frame() const { return frame_; }
  // An interactive change from the next step on (the viewer's keys): `drone` fails (FailDrone) or
  // a failed drone comes back (ReviveDrone). Returns the entry as the summary will list it;
  // InputError if it cannot apply (the drone is not active, resp. not failed), nothing changed.
  std::string FailDrone(int drone);
  std::string ReviveDrone(int drone);
  // The drones' slots (their mjData), for a caller that reads or perturbs the state between steps.
  std::span<const DroneSlot> slots() const;

 private:
  struct Stages;
  // The change `action NAME (viewer)` of `kind` for `drone`, at the next step.
  std::string Inject(FleetEvent::Kind kind, int drone, const std::string& action);
  const Fleet& fleet_;
  RunSummary& summary_;
  long steps_;
  FlightFrame frame_;
  std::unique_ptr<Stages> stages_;
  long k_ = 0;
};

// Flies `fleet` with `options` (already validated: ValidateSimulationOptions), handing each
// telemetry row to `sink` and filling `summary` (whose gains and delay the caller set).
void FlyStages(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink,
               RunSummary& summary);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_FLIGHT_LOOP_H_
