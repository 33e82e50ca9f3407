// Events stage: the fleet's schedule (fleet/events.h) applied in flight. At the step k nearest
// each change's time (k = round(t / dt)) it applies the change to the mode, assigning a new
// shape's slots from the drones' positions at t_k as just measured, and records it in the
// summary; the stages after it read the mode from frame.mode.
//
// Reads: frame.measured (positions, for the slot assignment).
// Writes: frame.mode, frame.mode_version; summary.events (each change, what it did, and whether
// the mode it opens is cut off or has lost the target).
// With no schedule and no reserves the mode is the file's graph and offsets throughout, and the
// flight is exactly the one without this stage.
#ifndef FORMATION_SRC_FLIGHT_EVENTS_STAGE_H_
#define FORMATION_SRC_FLIGHT_EVENTS_STAGE_H_

#include <optional>
#include <string>
#include <vector>

#include "fleet/events.h"
#include "fleet/model.h"
#include "flight/frame.h"
#include "flight/run_summary.h"

namespace formation {

// The flight's schedule: --events (options.events; "none" for no events) else the fleet's
// formation/events; `what` gets its source for messages. InputError naming the entry.
std::vector<FleetEvent> FlightEvents(const Fleet& fleet, const std::optional<std::string>& events,
                                     std::string* what);

class EventStage {
 public:
  // `events`: the flight's schedule (the fleet's, or --events); `what` names its source. Throws
  // InputError naming the entry of an event after the flight's end (`flight_s`) when
  // `refuse_late` (a schedule given for this flight, --events), or of one that cannot apply in
  // sequence (a drone that fails twice, a link that is not in the graph, an explicit shape of the
  // wrong size). Without `refuse_late` (the file's own schedule, written for the scenario's
  // length, flown shorter) the late events are not flown: late() lists them.
  EventStage(const Fleet& fleet, std::vector<FleetEvent> events, const std::string& what,
             double flight_s, bool refuse_late = true);
  const std::vector<std::string>& late() const { return late_; }
  void Step(FlightFrame& frame, RunSummary& summary);
  // Applies `event` (at time `t`) at the next Step: an interactive change (the viewer's fail and
  // revive keys). InputError, with nothing changed, when it cannot apply to the mode now.
  void Inject(FleetEvent event, double t);
  const FleetMode& mode() const { return mode_; }
  const std::vector<FleetEvent>& schedule() const { return events_; }

 private:
  const Fleet& fleet_;
  std::vector<FleetEvent> events_;
  std::vector<ModeChange> changes_;
  std::vector<long> steps_;  // changes_[c]'s step
  size_t next_ = 0;
  FleetMode mode_;
  std::vector<std::string> names_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<std::string> late_;  // entries after the flight's end, not flown
  double heading_deg_ = 0;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_EVENTS_STAGE_H_
