#include "flight/health_monitors.h"

#include <algorithm>
#include <cmath>

#include "base/format.h"

namespace formation {

void FiniteCheck::Observe(FlightFrame& frame, RunSummary&) {
  bool finite = std::isfinite(frame.tau);
  for (size_t i = 0; i < frame.measured.size() && finite; ++i) {
    const Measured& s = frame.measured[i];
    finite = s.published.position.allFinite() && s.published.velocity.allFinite() &&
             std::isfinite(s.body.theta) && std::isfinite(s.body.thrust) &&
             std::isfinite(frame.commands[i].torque) &&
             std::isfinite(frame.commands[i].thrust_rate);
  }
  frame.finite = finite;
}

void StepErrorMonitor::Observe(FlightFrame& frame, RunSummary&) {
  if (!frame.finite) {
    frame.errors = {INFINITY, INFINITY};
    return;
  }
  // Over the active drones, with the mode's offsets: a failed or parked drone has no slot.
  const std::vector<Measured>& measured = frame.measured;
  const FleetMode& mode = *frame.mode;
  const size_t n = measured.size();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int active = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!mode.active(i)) continue;
    sum += measured[i].published.position - mode.offsets[i];
    ++active;
  }
  const Eigen::Vector2d centroid = sum / static_cast<double>(active);
  StepErrors e;
  for (size_t i = 0; i < n; ++i) {
    if (!mode.active(i)) continue;
    const Measured& s = measured[i];
    const Eigen::Vector2d velocity = s.body.v * s.heading;
    e.formation_error_m =
        std::max(e.formation_error_m, (s.published.position - mode.offsets[i] - centroid).norm());
    e.velocity_error_mps =
        std::max(e.velocity_error_mps, (velocity - fleet_.target_velocity).norm());
  }
  frame.errors = e;
}

void DivergenceMonitor::Observe(FlightFrame& frame, RunSummary& summary) {
  if (!frame.finite) {
    summary.divergence_reason = "a state or command is not finite";
  } else if (frame.errors.formation_error_m > fleet_.divergence_error) {
    summary.divergence_reason =
        "the formation error exceeded " + FormatNumber(fleet_.divergence_error) + " m";
  } else if (frame.errors.velocity_error_mps > fleet_.divergence_velocity_error) {
    summary.divergence_reason =
        "the velocity error exceeded " + FormatNumber(fleet_.divergence_velocity_error) + " m/s";
  } else {
    return;
  }
  summary.diverged = true;
  frame.last = true;
}

void DivergenceMonitor::AfterPhysics(FlightFrame& frame, const std::string& warning,
                                     RunSummary& summary) {
  if (warning.empty()) return;
  summary.diverged = true;
  summary.divergence_reason = "MuJoCo warned after this step (its state is then reset): " + warning;
  frame.last = true;
}

}  // namespace formation
