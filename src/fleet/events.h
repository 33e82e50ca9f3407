// A fleet that changes in flight: the event schedule (formation/events, --events), the fleet's
// policies for it (formation/reserve, formation/informed_backup, formation/reform) and the
// modes it passes through (docs/events.md).
//
// Schedule: entries separated by ';', each `TIME ACTION ...` (TIME in seconds from t = 0):
//   fail NAME                       the drone's controller stops (zero torque and thrust rate: it
//                                   coasts), it stops broadcasting, nobody hears it any more;
//   join NAME                       a reserve drone (formation/reserve) enters graph and formation;
//   revive NAME                     a failed drone's controller is back: it rejoins as it joined;
//   link_down FROM->TO [S [every P]] the link FROM -> TO (TO hears FROM) is lost, for S seconds
//                                   if given (else until a link_up), and again every P seconds;
//   link_up FROM->TO                the link is back;
//   shape polygon|line|v|grid SIZE  new offsets: that shape of the generator (SIZE the polygon's
//                                   circumradius, else the spacing [m]) for the active drones;
//   shape offsets X,Y X,Y ...       new offsets, one per active drone;
// a new shape's slots are assigned to the active drones by minimum total squared distance from
// where they are (fleet/slot_assignment.h).
//
// A mode is what the protocol flies between two events: the active drones, the graph, the
// informed set and the offsets. Graph repair (a function of the statuses and the links down, so
// the same whatever order led there): active drone i hears every active j from which a path
// j -> ... -> i of the file's graph (formation/neighbours, reserves included) runs through
// inactive drones only, the failed drone's listeners inherit its in-neighbours, transitively; a
// link down is then removed. Informed: the active drones of formation/informed; when none is
// left, the first active drone of formation/informed_backup takes the role; with no backup the
// target xi* is lost (the fleet still agrees on a velocity, not on xi*). A mode in which some
// active drone has no path from an informed one is cut off: no repair is possible.
//
// Offsets (formation/reform): `keep` (the default) keeps every drone's slot, so a failure leaves
// a gap and a reserve joins at its own formation/offsets entry; `SHAPE SIZE` re-forms that shape
// with one slot per active drone at every failure and join (a shape event's named shape then
// replaces it).
#ifndef FORMATION_SRC_FLEET_EVENTS_H_
#define FORMATION_SRC_FLEET_EVENTS_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fleet/fleet_generator.h"
#include "fleet/graph.h"

namespace formation {

// A flapping link's shortest period, and the most changes a schedule may expand to.
inline constexpr double kMinFlapPeriodS = 0.01;
inline constexpr size_t kMaxModeChanges = 1000000;

enum class DroneStatus : std::uint8_t { kActive = 0, kFailed = 1, kReserve = 2 };
std::string ToString(DroneStatus status);

// A set of slots: a named shape of the generator, or an explicit list.
struct ShapeSpec {
  std::optional<FleetShape> shape;       // nullopt: `offsets`
  double size = 0;                       // [m]
  std::vector<Eigen::Vector2d> offsets;  // explicit slots
  std::string text;                      // as typed
  // The slots for `n` drones at the fleet heading; an explicit list must have n entries.
  std::optional<std::vector<Eigen::Vector2d>> Slots(int n, double heading_deg) const;
};

struct FleetEvent {
  enum class Kind { kFail, kJoin, kRevive, kLinkDown, kLinkUp, kShape };
  Kind kind = Kind::kFail;
  double t = 0;            // [s]
  std::string entry;       // the entry as typed, for messages and the summary
  int drone = -1;          // fail, join
  int from = -1, to = -1;  // link_down, link_up
  double seconds = 0;      // link_down: how long (0: until link_up)
  double every = 0;        // link_down: the period of a flapping link (0: once)
  ShapeSpec shape;
};

// The fleet's policies, from its file.
struct EventPolicy {
  std::vector<DroneStatus> initial;  // kReserve for formation/reserve, else kActive
  std::vector<int> informed_backup;  // formation/informed_backup, in order
  std::optional<ShapeSpec> reform;   // formation/reform: nullopt keeps the slots
};

// Parses a schedule. `names`: the drones, in fleet order; `what` names the source in messages
// (the flag or "file: custom field 'formation/events'"). InputError naming the entry on an
// unknown drone or action, a bad number or link, a join of a drone that is not a reserve.
// Sorted by time (stable: entries at one time apply in the order written).
std::vector<FleetEvent> ParseEventSchedule(const std::string& text,
                                           const std::vector<std::string>& names,
                                           const EventPolicy& policy, const std::string& what);

// One instant at which the mode may change: an event, or the end of a timed link outage.
struct ModeChange {
  double t = 0;
  int event = -1;          // index into the schedule
  bool link_back = false;  // the end of event's outage (the link comes back)
};
// Every change up to `until` seconds, in time order (a flapping link's repetitions included).
// InputError naming the entry past kMaxModeChanges.
std::vector<ModeChange> ExpandSchedule(const std::vector<FleetEvent>& events, double until);

struct FleetMode {
  std::vector<DroneStatus> status;
  Topology topology;  // over all drones: an inactive drone hears nobody and nobody hears it
  std::vector<Eigen::Vector2d> offsets;      // Delta_i [m] (an inactive drone's last)
  std::set<std::pair<int, int>> links_down;  // (from, to)
  std::vector<int> cut_off;                  // active drones no informed drone reaches
  bool target_lost = false;                  // no active drone is informed
  std::optional<ShapeSpec> reform;           // the shape failures and joins re-form
  bool active(int i) const { return status[i] == DroneStatus::kActive; }
  int active_count() const;
  std::vector<int> active_drones() const;
};

// The repaired graph of `file` for these statuses and links down (see the header comment), with
// the informed set and its hand-off. Fills topology, cut_off and target_lost of `mode`.
void RepairGraph(const Topology& file, const std::vector<int>& informed_backup, FleetMode& mode);

// The mode at t = 0: the policy's statuses, the file's offsets, the graph repaired.
FleetMode InitialMode(const Topology& file, const std::vector<Eigen::Vector2d>& offsets,
                      const EventPolicy& policy);

// Applies `change` of `events` to `mode`. `positions`: where every drone is (world frame), for
// the slot assignment of a new shape; nullptr (the analysis) keeps the slots unassigned, in the
// order of the active drones. `heading_deg`: the target heading the shapes are drawn for.
// Returns what changed as text ("d3 failed; d2 hears d4 (from d3)"); InputError naming the entry
// when it cannot apply (a failed or reserve drone fails, an explicit shape of the wrong size, a
// link that is not in the graph).
std::string ApplyChange(const Topology& file, const EventPolicy& policy,
                        const std::vector<FleetEvent>& events, const ModeChange& change,
                        const std::vector<std::string>& names,
                        const std::vector<Eigen::Vector2d>* positions, double heading_deg,
                        FleetMode& mode);

// The active drones' sub-topology, re-indexed 0..m-1 in fleet order (what the analysis solves).
Topology ActiveTopology(const FleetMode& mode);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_EVENTS_H_
