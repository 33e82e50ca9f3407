// Separation monitor: how close the drones come to each other and to the obstacles, at every
// control step (a monitor, flight/monitor.h). Contacts are off in the fleets (no physics sees a
// collision), so this is the only judge of one.
//
// Reads: frame.published (xi_i at t_k, world frame) and the fleet's collision radii, margin and
// obstacles (fleet/safety_spec.h). Writes: frame.min_clearance, summary.safety (the closest pass,
// collision episodes, time in collision and inside the safety distance, obstacle clearance), and
// with `stop_on_collision` frame.last at the first collision.
//
// Cost: O(n) per step for a spread fleet. The smallest clearance is exact: pairs closer than a
// search radius R are found on a ProximityGrid of cell R, and any pair whose clearance is below R -
// 2 r_max is among them; R starts at the last step's smallest clearance + 2 r_max (+ 25 %) and
// doubles until that holds. Fleets of at most 32 drones compare every pair.
#ifndef FORMATION_SRC_FLIGHT_SEPARATION_MONITOR_H_
#define FORMATION_SRC_FLIGHT_SEPARATION_MONITOR_H_

#include <utility>
#include <vector>

#include "fleet/model.h"
#include "flight/monitor.h"
#include "flight/proximity.h"

namespace formation {

class SeparationMonitor final : public Monitor {
 public:
  SeparationMonitor(const Fleet& fleet, double dt, bool stop_on_collision);
  void Observe(FlightFrame& frame, RunSummary& summary) override;

 private:
  struct Pair {
    int a, b;
    double clearance, distance;
  };
  // Every pair with clearance < `below` (at least the closest pair), into pairs_.
  void FindPairs(const std::vector<Eigen::Vector2d>& p, double below);

  const SafetySpec& spec_;
  double dt_;
  bool stop_;
  double r_max_;
  double search_ = 0;  // R of the last step
  ProximityGrid grid_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<Pair> pairs_;
  std::vector<std::pair<int, int>> colliding_, colliding_before_;
  std::vector<char> obstacle_hit_, obstacle_hit_before_;  // drone x obstacle
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_SEPARATION_MONITOR_H_
