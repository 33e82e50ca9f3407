// Monitors that measure how well the fleet flies (flight/monitor.h; the metrics of metrics.h:
// errors are maxima over the drones, positions relative to the slot centroid).
#ifndef FORMATION_SRC_FLIGHT_METRIC_MONITORS_H_
#define FORMATION_SRC_FLIGHT_METRIC_MONITORS_H_

#include "fleet/model.h"
#include "flight/monitor.h"

namespace formation {

// summary.max_sideslip_mps and max_sideslip_ratio: max |v_lat| and |v_lat| / |v| over every drone
// for t >= kSideslipGraceS (after the initial transient).
class SideslipMonitor final : public Monitor {
 public:
  void Observe(FlightFrame& frame, RunSummary& summary) override;
};

// summary.final (metrics.h at the last step) and final_velocity_error_mps (from the true world
// velocity, side slip included); infinite when the last state is not finite.
class FinalMetricsMonitor final : public Monitor {
 public:
  explicit FinalMetricsMonitor(const Fleet& fleet) : fleet_(fleet) {}
  void Observe(FlightFrame&, RunSummary&) override {}
  void Finish(const FlightFrame& frame, RunSummary& summary) override;

 private:
  const Fleet& fleet_;
};

// summary.settle_time_s: the time from which the formation error stayed below kSettleErrorM to
// the end, for a flight that did not diverge and ends below it. Reads frame.errors, and
// summary.final (FinalMetricsMonitor must come before it).
class SettleMonitor final : public Monitor {
 public:
  explicit SettleMonitor(double dt) : dt_(dt) {}
  void Observe(FlightFrame& frame, RunSummary& summary) override;
  void Finish(const FlightFrame& frame, RunSummary& summary) override;

 private:
  double dt_;
  double last_unsettled_ = 0;
};

// summary.events[e].reform_time_s: after each change of mode (flight/events_stage.h), the time
// until the formation error is below kSettleErrorM and stays there until the next change or the
// end (0 when it never rose to it); nullopt when the window ends above it. Reads frame.errors
// and summary.events (the events stage appends to it before the monitors run).
class ReformMonitor final : public Monitor {
 public:
  explicit ReformMonitor(double dt) : dt_(dt) {}
  void Observe(FlightFrame& frame, RunSummary& summary) override;
  void Finish(const FlightFrame& frame, RunSummary& summary) override;

 private:
  // Closes the window of the changes [first_, tracked_).
  void Close(RunSummary& summary) const;
  double dt_;
  size_t first_ = 0, tracked_ = 0;
  double last_unsettled_ = -1;  // < the window's start: never unsettled in it
  double last_error_ = 0;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_METRIC_MONITORS_H_
