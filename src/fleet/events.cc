#include "fleet/events.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "base/errors.h"
#include "base/format.h"
#include "base/parse.h"
#include "fleet/slot_assignment.h"

namespace formation {
namespace {

std::string Trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r\n") - begin + 1);
}

class EntryParser {
 public:
  EntryParser(const std::string& what, const std::string& entry,
              const std::vector<std::string>& names)
      : what_(what), entry_(entry), names_(names) {}

  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(what_ + ": entry '" + entry_ + "': " + why);
  }
  std::string Where() const { return what_ + ": entry '" + entry_ + "'"; }

  int Drone(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it == names_.end()) Fail("unknown drone '" + name + "'");
    return static_cast<int>(it - names_.begin());
  }
  std::pair<int, int> Link(const std::string& text) const {
    const size_t arrow = text.find("->");
    if (arrow == std::string::npos || arrow == 0 || arrow + 2 >= text.size()) {
      Fail("expected a link FROM->TO (TO hears FROM), got '" + text + "'");
    }
    const int from = Drone(text.substr(0, arrow)), to = Drone(text.substr(arrow + 2));
    if (from == to) Fail("a link needs two drones, got '" + text + "'");
    return {from, to};
  }
  double Positive(const std::string& text, const std::string& name) const {
    const double value = ParseNumber(text, Where() + ": " + name);
    if (!(value > 0)) Fail(name + ": expected a number > 0, got '" + text + "'");
    return value;
  }

 private:
  const std::string& what_;
  const std::string& entry_;
  const std::vector<std::string>& names_;
};

ShapeSpec ParseShape(const std::vector<std::string>& words, size_t first,
                     const EntryParser& parser) {
  ShapeSpec spec;
  for (size_t w = first; w < words.size(); ++w) spec.text += (w > first ? " " : "") + words[w];
  if (first >= words.size()) {
    parser.Fail("expected shape polygon|line|v|grid SIZE or shape offsets X,Y X,Y ...");
  }
  if (words[first] == "offsets") {
    if (first + 1 >= words.size()) parser.Fail("expected at least one offset X,Y");
    for (size_t w = first + 1; w < words.size(); ++w) {
      const std::vector<double> xy = ParseNumberList(words[w], ',', parser.Where() + ": offset");
      if (xy.size() != 2) parser.Fail("expected an offset X,Y [m], got '" + words[w] + "'");
      spec.offsets.emplace_back(xy[0], xy[1]);
    }
    return spec;
  }
  spec.shape = ParseFleetShape(words[first], parser.Where() + ": shape");
  if (first + 2 != words.size()) parser.Fail("expected shape " + words[first] + " SIZE [m]");
  spec.size = parser.Positive(words[first + 1], "SIZE");
  return spec;
}

std::string Names(const std::vector<int>& drones, const std::vector<std::string>& names) {
  std::string text;
  for (int i : drones) text += (text.empty() ? "" : ", ") + names[i];
  return text;
}

}  // namespace

std::string ToString(DroneStatus status) {
  switch (status) {
    case DroneStatus::kActive:
      return "active";
    case DroneStatus::kFailed:
      return "failed";
    case DroneStatus::kReserve:
      return "reserve";
  }
  return "?";
}

std::optional<std::vector<Eigen::Vector2d>> ShapeSpec::Slots(int n, double heading_deg) const {
  if (shape) return ShapeOffsets(*shape, n, size, heading_deg);
  if (static_cast<int>(offsets.size()) != n) return std::nullopt;
  return offsets;
}

std::vector<FleetEvent> ParseEventSchedule(const std::string& text,
                                           const std::vector<std::string>& names,
                                           const EventPolicy& policy, const std::string& what) {
  std::vector<FleetEvent> events;
  for (const std::string& part : SplitOn(text, ';')) {
    const std::string entry = Trim(part);
    if (entry.empty()) continue;
    const EntryParser parser(what, entry, names);
    const std::vector<std::string> words = SplitWords(entry);
    if (words.size() < 2) parser.Fail("expected TIME ACTION ... (e.g. '20 fail d3')");
    FleetEvent event;
    event.entry = entry;
    event.t = ParseNumber(words[0], parser.Where() + ": TIME");
    if (!(event.t >= 0)) parser.Fail("TIME: expected seconds >= 0, got '" + words[0] + "'");
    const std::string& action = words[1];
    const auto expect_words = [&](size_t count, const std::string& form) {
      if (words.size() != count) parser.Fail("expected '" + form + "'");
    };
    if (action == "fail" || action == "join" || action == "revive") {
      expect_words(3, "TIME " + action + " NAME");
      event.kind = action == "fail"   ? FleetEvent::Kind::kFail
                   : action == "join" ? FleetEvent::Kind::kJoin
                                      : FleetEvent::Kind::kRevive;
      event.drone = parser.Drone(words[2]);
      if (event.kind == FleetEvent::Kind::kJoin &&
          policy.initial[event.drone] != DroneStatus::kReserve) {
        parser.Fail("drone '" + words[2] +
                    "' is not a reserve: only the drones of formation/reserve can join");
      }
    } else if (action == "link_down") {
      if (words.size() != 3 && words.size() != 4 && words.size() != 6) {
        parser.Fail("expected 'TIME link_down FROM->TO [SECONDS [every PERIOD]]'");
      }
      event.kind = FleetEvent::Kind::kLinkDown;
      std::tie(event.from, event.to) = parser.Link(words[2]);
      if (words.size() >= 4) event.seconds = parser.Positive(words[3], "SECONDS");
      if (words.size() == 6) {
        if (words[4] != "every") parser.Fail("expected 'every PERIOD' after SECONDS");
        event.every = parser.Positive(words[5], "PERIOD");
        if (event.every < kMinFlapPeriodS) {
          parser.Fail("PERIOD: expected at least " + FormatNumber(kMinFlapPeriodS) + " s, got " +
                      words[5]);
        }
        if (!(event.every > event.seconds)) {
          parser.Fail("PERIOD: expected more than the outage's " + FormatNumber(event.seconds) +
                      " s, got " + words[5]);
        }
      }
    } else if (action == "link_up") {
      expect_words(3, "TIME link_up FROM->TO");
      event.kind = FleetEvent::Kind::kLinkUp;
      std::tie(event.from, event.to) = parser.Link(words[2]);
    } else if (action == "shape") {
      event.kind = FleetEvent::Kind::kShape;
      event.shape = ParseShape(words, 2, parser);
    } else {
      parser.Fail("unknown action '" + action +
                  "'; expected fail, join, revive, link_down, link_up or shape");
    }
    events.push_back(std::move(event));
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const FleetEvent& a, const FleetEvent& b) { return a.t < b.t; });
  return events;
}

std::vector<ModeChange> ExpandSchedule(const std::vector<FleetEvent>& events, double until) {
  std::vector<ModeChange> changes;
  for (int e = 0; e < static_cast<int>(events.size()); ++e) {
    const FleetEvent& event = events[e];
    if (event.t > until) continue;
    changes.push_back({event.t, e, false});
    if (event.kind != FleetEvent::Kind::kLinkDown || event.seconds == 0) continue;
    for (long k = 0;; ++k) {
      const double start = event.t + k * event.every;
      if (start > until) break;
      if (changes.size() > kMaxModeChanges) {
        throw InputError("event '" + event.entry + "': more than " +
                         std::to_string(kMaxModeChanges) + " changes within " +
                         FormatNumber(until) + " s: use a longer PERIOD or a shorter flight");
      }
      if (k > 0) changes.push_back({start, e, false});
      if (start + event.seconds <= until) changes.push_back({start + event.seconds, e, true});
      if (event.every == 0) break;
    }
  }
  std::stable_sort(changes.begin(), changes.end(),
                   [](const ModeChange& a, const ModeChange& b) { return a.t < b.t; });
  return changes;
}

int FleetMode::active_count() const {
  return static_cast<int>(std::count(status.begin(), status.end(), DroneStatus::kActive));
}

std::vector<int> FleetMode::active_drones() const {
  std::vector<int> drones;
  for (int i = 0; i < static_cast<int>(status.size()); ++i) {
    if (active(i)) drones.push_back(i);
  }
  return drones;
}

void RepairGraph(const Topology& file, const std::vector<int>& informed_backup, FleetMode& mode) {
  const int n = file.size();
  Topology& topology = mode.topology;
  topology.neighbours.assign(n, {});
  topology.informed.assign(n, false);
  std::vector<int> seen(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!mode.active(i)) continue;
    // Backwards from i through the inactive drones: the file's order, breadth first, so a
    // fleet with every drone active hears exactly its file's N_i in its order.
    std::deque<int> frontier = {i};
    seen[i] = i;
    while (!frontier.empty()) {
      const int x = frontier.front();
      frontier.pop_front();
      for (int j : file.neighbours[x]) {
        if (seen[j] == i) continue;
        seen[j] = i;
        if (mode.active(j)) {
          if (!mode.links_down.contains({j, i})) topology.neighbours[i].push_back(j);
        } else {
          frontier.push_back(j);
        }
      }
    }
  }
  bool any = false;
  for (int i = 0; i < n; ++i) {
    topology.informed[i] = file.informed[i] && mode.active(i);
    any = any || topology.informed[i];
  }
  if (!any) {
    for (int b : informed_backup) {
      if (mode.active(b)) {
        topology.informed[b] = true;
        any = true;
        break;
      }
    }
  }
  mode.target_lost = !any;
  mode.cut_off.clear();
  if (any) {
    for (int i : UnreachableFromInformed(topology)) {
      if (mode.active(i)) mode.cut_off.push_back(i);
    }
  }
}

FleetMode InitialMode(const Topology& file, const std::vector<Eigen::Vector2d>& offsets,
                      const EventPolicy& policy) {
  FleetMode mode;
  mode.status = policy.initial;
  mode.offsets = offsets;
  mode.reform = policy.reform;
  RepairGraph(file, policy.informed_backup, mode);
  return mode;
}

namespace {

// Assigns `slots` to the active drones by minimum total squared distance from `positions`
// (nullptr: in the order of the active drones).
void AssignSlots(const std::vector<Eigen::Vector2d>& slots,
                 const std::vector<Eigen::Vector2d>* positions, FleetMode& mode) {
  const std::vector<int> active = mode.active_drones();
  std::vector<int> sigma(active.size());
  for (size_t j = 0; j < sigma.size(); ++j) sigma[j] = static_cast<int>(j);
  if (positions != nullptr) {
    std::vector<Eigen::Vector2d> from;
    for (int i : active) from.push_back((*positions)[i]);
    sigma = MinSquaredDistanceAssignment(from, slots);
  }
  for (size_t j = 0; j < slots.size(); ++j) mode.offsets[active[sigma[j]]] = slots[j];
}

}  // namespace

std::string ApplyChange(const Topology& file, const EventPolicy& policy,
                        const std::vector<FleetEvent>& events, const ModeChange& change,
                        const std::vector<std::string>& names,
                        const std::vector<Eigen::Vector2d>* positions, double heading_deg,
                        FleetMode& mode) {
  const FleetEvent& event = events.at(change.event);
  const auto fail = [&](const std::string& why) -> void {
    throw InputError("event '" + event.entry + "' at " + FormatNumber(change.t) + " s: " + why);
  };
  const Topology before = mode.topology;
  std::string text;
  bool reshape = false;
  switch (event.kind) {
    case FleetEvent::Kind::kFail:
    case FleetEvent::Kind::kJoin:
    case FleetEvent::Kind::kRevive: {
      const bool fails = event.kind == FleetEvent::Kind::kFail;
      const bool joins = event.kind == FleetEvent::Kind::kJoin;
      const DroneStatus expected = fails   ? DroneStatus::kActive
                                   : joins ? DroneStatus::kReserve
                                           : DroneStatus::kFailed;
      if (mode.status[event.drone] != expected) {
        fail("drone '" + names[event.drone] + "' is " + ToString(mode.status[event.drone]) +
             ", not " + ToString(expected));
      }
      if (fails && mode.active_count() == 1) {
        fail("drone '" + names[event.drone] + "' is the last active drone: a fleet keeps one");
      }
      mode.status[event.drone] = fails ? DroneStatus::kFailed : DroneStatus::kActive;
      text = names[event.drone] + (fails ? " failed" : joins ? " joined" : " revived");
      reshape = mode.reform.has_value();
      break;
    }
    case FleetEvent::Kind::kLinkDown:
    case FleetEvent::Kind::kLinkUp: {
      const std::pair<int, int> link = {event.from, event.to};
      const std::string name = names[event.from] + "->" + names[event.to];
      const bool down = event.kind == FleetEvent::Kind::kLinkDown && !change.link_back;
      if (down) {
        const std::vector<int>& heard = mode.topology.neighbours[event.to];
        if (std::find(heard.begin(), heard.end(), event.from) == heard.end()) {
          fail("link " + name + " is not in the graph (" + names[event.to] + " does not hear " +
               names[event.from] + ")");
        }
        mode.links_down.insert(link);
        text = "link " + name + " down";
      } else {
        if (!mode.links_down.contains(link)) fail("link " + name + " is not down");
        mode.links_down.erase(link);
        text = "link " + name + " back";
      }
      break;
    }
    case FleetEvent::Kind::kShape:
      if (event.shape.shape && mode.reform) mode.reform = event.shape;
      text = "shape " + event.shape.text;
      break;
  }
  RepairGraph(file, policy.informed_backup, mode);
  if (event.kind == FleetEvent::Kind::kShape || reshape) {
    const ShapeSpec& shape = event.kind == FleetEvent::Kind::kShape ? event.shape : *mode.reform;
    const auto slots = shape.Slots(mode.active_count(), heading_deg);
    if (!slots) {
      fail("expected " + std::to_string(mode.active_count()) +
           " offsets, one per active drone, got " + std::to_string(shape.offsets.size()));
    }
    if (mode.active_count() > 0) AssignSlots(*slots, positions, mode);
    if (reshape) text += "; re-formed " + shape.text + " (" + std::to_string(slots->size()) + ")";
  }
  std::vector<std::string> gained;
  for (int i = 0; i < file.size(); ++i) {
    for (int j : mode.topology.neighbours[i]) {
      const std::vector<int>& old = before.neighbours[i];
      const bool returns =
          event.kind == FleetEvent::Kind::kJoin || event.kind == FleetEvent::Kind::kRevive;
      if (std::find(old.begin(), old.end(), j) == old.end() &&
          !(returns && (i == event.drone || j == event.drone))) {
        gained.push_back(names[i] + " hears " + names[j]);
      }
    }
  }
  if (!gained.empty()) {
    text += "; repaired:";
    for (size_t g = 0; g < gained.size(); ++g) text += (g ? ", " : " ") + gained[g];
  }
  for (int i = 0; i < file.size(); ++i) {
    if (mode.topology.informed[i] && !before.informed[i] && !file.informed[i]) {
      text += "; " + names[i] + " takes the informed role (formation/informed_backup)";
    }
  }
  if (mode.target_lost) text += "; target lost: no informed drone is active";
  if (!mode.cut_off.empty()) {
    text += "; cut off, no repair possible: " + Names(mode.cut_off, names);
  }
  return text;
}

Topology ActiveTopology(const FleetMode& mode) {
  const std::vector<int> active = mode.active_drones();
  std::map<int, int> index;
  for (size_t a = 0; a < active.size(); ++a) index[active[a]] = static_cast<int>(a);
  Topology sub;
  for (int i : active) {
    std::vector<int> heard;
    for (int j : mode.topology.neighbours[i]) heard.push_back(index.at(j));
    sub.neighbours.push_back(std::move(heard));
    sub.informed.push_back(mode.topology.informed[i]);
  }
  return sub;
}

}  // namespace formation
