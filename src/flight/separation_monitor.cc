#include "flight/separation_monitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {
namespace {

constexpr int kAllPairsUpTo = 32;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

SeparationMonitor::SeparationMonitor(const Fleet& fleet, double dt, bool stop_on_collision)
    : spec_(fleet.safety), dt_(dt), stop_(stop_on_collision), r_max_(fleet.safety.max_radius()) {
  positions_.resize(fleet.size());
  obstacle_hit_.assign(fleet.size() * spec_.obstacles.size(), 0);
  obstacle_hit_before_ = obstacle_hit_;
}

void SeparationMonitor::FindPairs(const std::vector<Eigen::Vector2d>& p, double below) {
  pairs_.clear();
  const int n = static_cast<int>(p.size());
  double closest = kInfinity;
  Pair best{-1, -1, kInfinity, kInfinity};
  auto add = [&](int a, int b, double d2) {
    const double d = std::sqrt(d2);
    const Pair pair{a, b, d - spec_.radius[a] - spec_.radius[b], d};
    if (pair.clearance < below) pairs_.push_back(pair);
    if (pair.clearance < closest) {
      closest = pair.clearance;
      best = pair;
    }
  };
  if (n <= kAllPairsUpTo) {
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) add(a, b, (p[a] - p[b]).squaredNorm());
    }
  } else {
    // R also covers every pair inside its safety distance (distance < 2 r_max + margin).
    const double least = 2 * r_max_ + spec_.margin + 1e-3;
    double radius = std::max(search_, least);
    for (;;) {
      grid_.Build(p, radius);
      pairs_.clear();
      closest = kInfinity;
      grid_.ForEachPair(radius, add);
      if (closest <= radius - 2 * r_max_) break;  // exact: no pair outside R is closer
      radius *= 2;
    }
    // Keep the cell while it fits (an unchanged cell re-sorts in O(n)); else follow the closest.
    const double wanted = std::max((closest + 2 * r_max_) * 1.25, least);
    search_ = wanted > radius || wanted < radius / 4 ? wanted : radius;
  }
  if (best.a >= 0 && !(best.clearance < below)) pairs_.push_back(best);  // else already in
}

void SeparationMonitor::Observe(FlightFrame& frame, RunSummary& summary) {
  SafetySummary& s = summary.safety;
  const int n = static_cast<int>(frame.published.size());
  for (int i = 0; i < n; ++i) positions_[i] = frame.published[i].position;
  // Every pair inside its safety distance, and the closest one.
  FindPairs(positions_, spec_.margin);
  const double step = frame.last ? 0.0 : dt_;  // the time until the next step
  frame.min_clearance = kInfinity;
  colliding_.clear();
  bool unsafe = false;
  for (const Pair& pair : pairs_) {
    if (pair.clearance < frame.min_clearance) frame.min_clearance = pair.clearance;
    if (pair.clearance < s.closest_clearance_m) {
      s.closest_clearance_m = pair.clearance;
      s.closest_distance_m = pair.distance;
      s.closest_safety_distance_m = spec_.Distance(pair.a, pair.b);
      s.closest_time_s = frame.t;
      s.closest_a = pair.a;
      s.closest_b = pair.b;
    }
    if (pair.clearance < spec_.margin) unsafe = true;
    if (pair.clearance < 0) colliding_.emplace_back(pair.a, pair.b);
  }
  std::sort(colliding_.begin(), colliding_.end());
  for (const auto& pair : colliding_) {
    if (std::binary_search(colliding_before_.begin(), colliding_before_.end(), pair)) continue;
    ++s.collisions;
    if (!s.first_collision_time_s) {
      s.first_collision_time_s = frame.t;
      s.first_a = pair.first;
      s.first_b = pair.second;
    }
  }
  if (!colliding_.empty()) s.collision_time_s += step;
  if (unsafe) s.unsafe_time_s += step;
  colliding_before_.swap(colliding_);

  // Obstacles: few, every drone against each.
  const int m = static_cast<int>(spec_.obstacles.size());
  s.has_obstacles = m > 0;
  bool hit = false;
  for (int i = 0; i < n && m > 0; ++i) {
    for (int o = 0; o < m; ++o) {
      const Obstacle& obstacle = spec_.obstacles[o];
      const double clearance =
          (positions_[i] - obstacle.centre).norm() - spec_.radius[i] - obstacle.radius;
      if (clearance < s.obstacle_clearance_m) {
        s.obstacle_clearance_m = clearance;
        s.obstacle_time_s = frame.t;
        s.obstacle_drone = i;
        s.obstacle = o;
      }
      const bool inside = clearance < 0;
      obstacle_hit_[i * m + o] = inside;
      if (inside && !obstacle_hit_before_[i * m + o]) {
        ++s.obstacle_collisions;
        hit = true;
      }
    }
  }
  obstacle_hit_before_.swap(obstacle_hit_);
  if (stop_ && (!colliding_before_.empty() || hit) && !frame.last) {
    frame.last = true;
    s.stopped = true;
  }
}

}  // namespace formation
