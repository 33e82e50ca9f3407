// Monitors that decide whether the flight is still the flight (flight/monitor.h). The run
// stops early, as diverged, when any state or command is not finite, the formation error
// exceeds the model's formation/divergence_error, the velocity error its
// formation/divergence_velocity_error (default 5 |xi*|: an unstable loop saturates the actuators
// and can wander at hundreds of metres of error without blowing up), or MuJoCo raises a warning
// (d->warning): on a bad qpos, qvel or qacc MuJoCo resets mjData, which leaves a finite state
// that is not the flight, so the run ends at the last step before the warning.
#ifndef FORMATION_SRC_FLIGHT_HEALTH_MONITORS_H_
#define FORMATION_SRC_FLIGHT_HEALTH_MONITORS_H_

#include "fleet/model.h"
#include "flight/monitor.h"

namespace formation {

// Writes frame.finite: tau, every measured state and every command finite.
class FiniteCheck final : public Monitor {
 public:
  void Observe(FlightFrame& frame, RunSummary& summary) override;
};

// Writes frame.errors (metrics.h's formation and velocity errors from the measured states, the
// same arithmetic as ComputeMetrics, so the same bits); infinite when the frame is not finite.
class StepErrorMonitor final : public Monitor {
 public:
  explicit StepErrorMonitor(const Fleet& fleet) : fleet_(fleet) {}
  void Observe(FlightFrame& frame, RunSummary& summary) override;

 private:
  const Fleet& fleet_;
};

// Ends the flight (summary.diverged, divergence_reason, frame.last) on a state that is not
// finite, an error past the fleet's divergence bounds, or a MuJoCo warning.
class DivergenceMonitor final : public Monitor {
 public:
  explicit DivergenceMonitor(const Fleet& fleet) : fleet_(fleet) {}
  void Observe(FlightFrame& frame, RunSummary& summary) override;
  void AfterPhysics(FlightFrame& frame, const std::string& warning, RunSummary& summary) override;

 private:
  const Fleet& fleet_;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_HEALTH_MONITORS_H_
