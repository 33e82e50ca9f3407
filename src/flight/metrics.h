// Formation metrics of one instant, shared by the simulation summary, the HUD and the plots.
//
// With xi_i the position, Delta_i the offset and xi* the target velocity (world frame):
//   formation error  e = max_i | (xi_i - Delta_i) - mean_j (xi_j - Delta_j) |          [m]
//   velocity error       max_i | xi'_i - xi* |, xi'_i = v_i (cos theta_i, sin theta_i) [m/s]
//   heading error        max_i | wrap(theta_i - atan2(xi*_y, xi*_x)) |                 [deg]
//   speed spread         max_i v_i - min_i v_i                                          [m/s]
//   heading spread       max - min of wrap(theta_i - theta*)                            [deg]
#ifndef FORMATION_SRC_FLIGHT_METRICS_H_
#define FORMATION_SRC_FLIGHT_METRICS_H_

#include <Eigen/Core>
#include <vector>

#include "flight/telemetry.h"

namespace formation {

struct FormationMetrics {
  double formation_error_m = 0;
  double velocity_error_mps = 0;
  double heading_error_deg = 0;
  double speed_spread_mps = 0;
  double heading_spread_deg = 0;
};

// Precondition: sample.drones.size() == offsets.size() > 0.
FormationMetrics ComputeMetrics(const TelemetrySample& sample,
                                const std::vector<Eigen::Vector2d>& offsets,
                                const Eigen::Vector2d& target_velocity);

// Centroid of the formation's target slots: mean_j (xi_j - Delta_j); slot i is it + Delta_i.
Eigen::Vector2d SlotCentroid(const TelemetrySample& sample,
                             const std::vector<Eigen::Vector2d>& offsets);

// Angle wrapped to (-pi, pi].
double WrapAngle(double radians);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_METRICS_H_
