// What a fleet file says about safety (models/README.md, "Safety"): each drone's collision
// radius, the margin, the obstacles, and the barrier filter's parameters (flight/safety.h).
//
// Drone i's collision radius r_i is the radius of the smallest circle about its body's origin (the
// yaw axis) in the body's plane that holds every geom of the body and its children: over the
// geoms, |(x, y) of the geom's centre| + the geom's bounding-sphere radius (MuJoCo's
// geom_rbound), at qpos0. `formation/collision_radius` (one number, or one per drone) overrides
// it. A pair collides when its centres are closer than r_i + r_j; it keeps its safety distance
// when they are at least D_ij = r_i + r_j + margin apart.
//
// An obstacle is a geom of the world body named in `formation/obstacles`: a sphere, or a box,
// cylinder, capsule or ellipsoid standing upright (its z axis the world's); it is the circle of
// its planar extent about its (x, y) centre.
#ifndef FORMATION_SRC_FLEET_SAFETY_SPEC_H_
#define FORMATION_SRC_FLEET_SAFETY_SPEC_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fleet/custom_fields.h"
#include "fleet/defaults.h"
#include "network/network.h"

namespace formation {

struct Drone;

struct Obstacle {
  std::string name;        // the geom's name
  Eigen::Vector2d centre;  // [m], world frame
  double radius = 0;       // [m]
};

struct SafetySpec {
  std::vector<double> radius;            // r_i [m], one per drone
  double margin = kDefaultSafetyMargin;  // [m]
  std::vector<Obstacle> obstacles;
  // The barrier filter (flight/safety.h): off by default, so that a file without safety fields
  // flies the protocol unchanged.
  bool filter = false;               // formation/safety_filter on|off
  double rate = kDefaultSafetyRate;  // lambda [1/s]
  // [m] the filter keeps D + buffer: what its barrier does not model (the side slip, a fallback
  // step's unkept half) comes out of the buffer, not out of D.
  double buffer = kDefaultSafetyBuffer;
  double max_jerk = 0;                          // j_max [m/s^3]
  double sensing_range = kDefaultSensingRange;  // [m]
  DelayLaw sensing_delay;                       // sigma(t) of the range sensor
  bool age_accounted = true;                    // formation/safety_age accounted|ignored

  double Distance(int i, int j) const { return radius[i] + radius[j] + margin; }
  double ObstacleDistance(int i, const Obstacle& o) const { return radius[i] + o.radius + margin; }
  double max_radius() const;
};

// Whether a pair that starts at relative position p and velocity v (world frame, no acceleration:
// every drone starts without thrust or turn) is inside the barrier of flight/safety.h with safety
// distance D and rate lambda: h = |p| - D, h' + lambda h and h'' + 2 lambda h' + lambda^2 h all
// >= 0. From such a start the filter can keep the pair apart; from another (two drones closing
// faster than lambda (|p| - D)) no filter with that barrier can promise to.
bool StartsInsideBarrier(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double distance,
                         double rate);

// r of one body: the bounding circle of its geoms in its plane (see above), at qpos0.
double BodyCollisionRadius(const mjModel* m, int body);
// The same from `data` after mj_kinematics at qpos0.
double BodyCollisionRadius(const mjModel* m, const mjData* data, int body);

// The fields, checked (InputError naming the file and field). The default max_jerk is the smallest
// over the drones of the thrust-rate actuator's bound / m_i (the longitudinal jerk the actuators
// can give). Also refuses two slots (offsets) closer than their safety distance, naming the two
// drones: such a formation can only be held in collision.
SafetySpec ReadSafetySpec(const mjModel* m, const CustomFields& fields,
                          const std::vector<Drone>& drones,
                          const std::vector<Eigen::Vector2d>& offsets);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_SAFETY_SPEC_H_
