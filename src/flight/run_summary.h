// What a flight reports when it ends: the summary that `run` writes as JSON
// (reports/run_report.h) and the monitors fill (flight/monitors.h).
#ifndef FORMATION_SRC_FLIGHT_RUN_SUMMARY_H_
#define FORMATION_SRC_FLIGHT_RUN_SUMMARY_H_

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fleet/gains.h"
#include "flight/metrics.h"

namespace formation {

// Side slip is judged after the initial transient: from this time on.
inline constexpr double kSideslipGraceS = 5.0;
// The formation counts as settled once its error stays below this.
inline constexpr double kSettleErrorM = 1.0;

// One link's counters over a sampled flight (link.h).
struct LinkSummary {
  int from = 0, to = 0;  // drone indices, j -> i
  std::int64_t sent = 0, lost = 0, late = 0;
  double max_age_s = 0, mean_age_s = 0;
};

// Separation over a flight (flight/separation_monitor.h): centre distances d_ij, collision radii
// r_i, clearance d_ij - r_i - r_j (negative: the two overlap), safety distance D_ij = r_i + r_j +
// margin. Drones are indices into the fleet.
struct SafetySummary {
  // The closest pass: the smallest clearance between two drones over the flight.
  double closest_clearance_m = std::numeric_limits<double>::infinity();
  double closest_distance_m = std::numeric_limits<double>::infinity();
  double closest_safety_distance_m = 0;
  double closest_time_s = 0;
  int closest_a = -1, closest_b = -1;
  // Collision episodes: a pair that starts to overlap (clearance < 0) counts once per episode.
  std::int64_t collisions = 0;
  std::optional<double> first_collision_time_s;
  int first_a = -1, first_b = -1;
  double collision_time_s = 0;  // time during which some pair overlaps
  double unsafe_time_s = 0;     // time during which some pair is inside its safety distance
  // Obstacles (formation/obstacles): the smallest clearance of a drone to one, and the episodes.
  bool has_obstacles = false;
  double obstacle_clearance_m = std::numeric_limits<double>::infinity();
  double obstacle_time_s = 0;
  int obstacle_drone = -1, obstacle = -1;
  std::int64_t obstacle_collisions = 0;
  // The barrier filter (flight/safety.h).
  bool filter = false;
  std::int64_t filter_active_steps = 0;    // steps at which a barrier changed some drone's u_i
  std::int64_t filter_corrections = 0;     // (drone, step) pairs it changed
  std::int64_t filter_fallback_steps = 0;  // steps at which some drone's QP had no solution
  std::int64_t filter_saturations = 0;     // (drone, step) pairs clipped to the jerk box alone
  bool stopped = false;                    // --on-collision stop ended the flight
};

// One change of the fleet's mode in flight (flight/events_stage.h).
struct EventSummary {
  double t = 0;          // when it applied [s] (the step nearest the scheduled time)
  std::string entry;     // the schedule's entry ("20 fail d3"; a timed outage's end adds "(end)")
  std::string change;    // what it did: the drone, the repaired links, the hand-off, the new slots
  int active = 0;        // active drones after it
  bool cut_off = false;  // some active drone is cut off from every informed one
  bool target_lost = false;                  // no active drone knows xi*
  std::vector<Eigen::Vector2d> offsets;      // every drone's slot Delta_i after it [m]
  std::vector<std::vector<int>> neighbours;  // the repaired graph after it: N_i per drone
  // The time from the change until the formation error is below kSettleErrorM and stays there
  // until the next change (or the end); nullopt if it never is.
  std::optional<double> reform_time_s;
};

struct RunSummary {
  Gains gains;
  std::string delay;
  double end_time_s = 0;
  FormationMetrics final;
  double final_velocity_error_mps = 0;  // from the true world velocity, side slip included
  double max_sideslip_mps = 0;          // max |v_lat| for t >= kSideslipGraceS
  double max_sideslip_ratio = 0;        // max |v_lat| / |v| for t >= kSideslipGraceS
  std::optional<double> settle_time_s;
  bool diverged = false;
  std::string divergence_reason;
  std::vector<LinkSummary> links;  // sampled networks only, in the order of formation/neighbours
  SafetySummary safety;
  std::vector<EventSummary> events;  // in time order; empty without a schedule
  // The fleet file's own events after the end of a shorter flight: not flown.
  std::vector<std::string> events_not_flown;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_RUN_SUMMARY_H_
