#include "flight/events_stage.h"

#include <cmath>
#include <numbers>

#include "base/errors.h"
#include "base/format.h"

namespace formation {

std::vector<FleetEvent> FlightEvents(const Fleet& fleet, const std::optional<std::string>& events,
                                     std::string* what) {
  if (!events) {
    *what = fleet.source + ": custom field 'formation/events'";
    return fleet.events;
  }
  *what = "--events";
  if (*events == "none") return {};
  return ParseEventSchedule(*events, fleet.names(), fleet.policy, *what);
}

EventStage::EventStage(const Fleet& fleet, std::vector<FleetEvent> events, const std::string& what,
                       double flight_s, bool refuse_late)
    : fleet_(fleet),
      events_(std::move(events)),
      mode_(InitialMode(fleet.topology, fleet.offsets, fleet.policy)),
      names_(fleet.names()),
      positions_(fleet.size()),
      heading_deg_(std::atan2(fleet.target_velocity.y(), fleet.target_velocity.x()) * 180.0 /
                   std::numbers::pi) {
  const double dt = fleet.model->opt.timestep;
  for (const FleetEvent& event : events_) {
    if (event.t > flight_s + 0.5 * dt) {
      if (!refuse_late) {
        late_.push_back(event.entry);
        continue;
      }
      throw InputError(what + ": entry '" + event.entry + "': at " + FormatNumber(event.t) +
                       " s, after the flight's end (" + FormatNumber(flight_s) + " s)");
    }
  }
  changes_ = ExpandSchedule(events_, flight_s + 0.5 * dt);
  for (const ModeChange& change : changes_) steps_.push_back(std::lround(change.t / dt));
  // Dry run without positions: a change that cannot apply is refused before the flight starts.
  FleetMode dry = mode_;
  for (const ModeChange& change : changes_) {
    try {
      ApplyChange(fleet.topology, fleet.policy, events_, change, names_, nullptr, heading_deg_,
                  dry);
    } catch (const InputError& error) {
      throw InputError(what + ": " + error.what());
    }
  }
}

void EventStage::Inject(FleetEvent event, double t) {
  event.t = t;
  // Checked against the mode after every change still pending at this step.
  FleetMode dry = mode_;
  events_.push_back(std::move(event));
  const ModeChange change{t, static_cast<int>(events_.size()) - 1, false};
  try {
    for (size_t c = next_; c < changes_.size() && steps_[c] < 0; ++c) {
      ApplyChange(fleet_.topology, fleet_.policy, events_, changes_[c], names_, nullptr,
                  heading_deg_, dry);
    }
    ApplyChange(fleet_.topology, fleet_.policy, events_, change, names_, nullptr, heading_deg_,
                dry);
  } catch (const InputError&) {
    events_.pop_back();
    throw;
  }
  // Due at once: the next Step applies it, after the injections before it.
  size_t at = next_;
  while (at < changes_.size() && steps_[at] < 0) ++at;
  changes_.insert(changes_.begin() + at, change);
  steps_.insert(steps_.begin() + at, -1);
}

void EventStage::Step(FlightFrame& frame, RunSummary& summary) {
  frame.mode = &mode_;
  if (next_ >= changes_.size() || steps_[next_] > frame.step) return;
  for (size_t i = 0; i < positions_.size(); ++i)
    positions_[i] = frame.measured[i].published.position;
  for (; next_ < changes_.size() && steps_[next_] <= frame.step; ++next_) {
    const ModeChange& change = changes_[next_];
    EventSummary entry;
    entry.t = frame.t;
    entry.entry = events_[change.event].entry + (change.link_back ? " (end)" : "");
    entry.change = ApplyChange(fleet_.topology, fleet_.policy, events_, change, names_, &positions_,
                               heading_deg_, mode_);
    entry.active = mode_.active_count();
    entry.cut_off = !mode_.cut_off.empty();
    entry.target_lost = mode_.target_lost;
    entry.offsets = mode_.offsets;
    entry.neighbours = mode_.topology.neighbours;
    summary.events.push_back(std::move(entry));
  }
  ++frame.mode_version;
}

}  // namespace formation
