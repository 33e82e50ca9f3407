#include "flight/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/demand.h"

namespace formation {

double WrapAngle(double radians) {
  double wrapped = std::remainder(radians, 2.0 * std::numbers::pi);
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

Eigen::Vector2d SlotCentroid(const TelemetrySample& sample,
                             const std::vector<Eigen::Vector2d>& offsets) {
  FORMATION_DEMAND(sample.drones.size() == offsets.size() && !offsets.empty(), sample.drones.size(),
                   offsets.size());
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < offsets.size(); ++i) {
    sum += Eigen::Vector2d(sample.drones[i].x, sample.drones[i].y) - offsets[i];
  }
  return sum / static_cast<double>(offsets.size());
}

FormationMetrics ComputeMetrics(const TelemetrySample& sample,
                                const std::vector<Eigen::Vector2d>& offsets,
                                const Eigen::Vector2d& target_velocity) {
  const Eigen::Vector2d centroid = SlotCentroid(sample, offsets);
  const double target_heading = std::atan2(target_velocity.y(), target_velocity.x());
  FormationMetrics m;
  double v_min = INFINITY, v_max = -INFINITY, h_min = INFINITY, h_max = -INFINITY;
  for (size_t i = 0; i < offsets.size(); ++i) {
    const DroneSample& s = sample.drones[i];
    const Eigen::Vector2d xi(s.x, s.y);
    const Eigen::Vector2d velocity = s.v * Eigen::Vector2d(std::cos(s.theta), std::sin(s.theta));
    const double heading_deg = WrapAngle(s.theta - target_heading) * 180.0 / std::numbers::pi;
    m.formation_error_m = std::max(m.formation_error_m, (xi - offsets[i] - centroid).norm());
    m.velocity_error_mps = std::max(m.velocity_error_mps, (velocity - target_velocity).norm());
    m.heading_error_deg = std::max(m.heading_error_deg, std::abs(heading_deg));
    v_min = std::min(v_min, s.v);
    v_max = std::max(v_max, s.v);
    h_min = std::min(h_min, heading_deg);
    h_max = std::max(h_max, heading_deg);
  }
  m.speed_spread_mps = v_max - v_min;
  m.heading_spread_deg = h_max - h_min;
  return m;
}

}  // namespace formation
