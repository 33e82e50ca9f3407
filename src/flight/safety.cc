#include "flight/safety.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace formation {
namespace {

// Of j_max, per violated pair: enough to tip a symmetric stand-off, small against the barrier
// (at 0.25 j_max the nudges of a crowd of twenty drones drove it to chaos).
constexpr double kNudge = 0.02;
constexpr size_t kFallbackConstraints = 8;
constexpr double kMinRange = 1e-6;  // [m]: two centres closer than this share a direction

Eigen::Vector2d Left(const Eigen::Vector2d& x) { return {-x.y(), x.x()}; }

}  // namespace

SafetyFilter::SafetyFilter(const Fleet& fleet, bool enabled)
    : fleet_(fleet),
      spec_(fleet.safety),
      enabled_(enabled),
      c2_(3 * spec_.rate),
      c1_(3 * spec_.rate * spec_.rate),
      c0_(spec_.rate * spec_.rate * spec_.rate),
      sensing_delay_(spec_.sensing_delay) {
  if (!enabled_) return;
  if (spec_.sensing_delay.peak() > 0) {
    history_.emplace(fleet.size(), fleet.model->opt.timestep, spec_.sensing_delay.peak());
  }
  sensed_.resize(fleet.size());
  sensed_positions_.resize(fleet.size());
}

void SafetyFilter::Constraints(int i, const FlightFrame& frame, Eigen::Vector2d* nudge) {
  constraints_.clear();
  violated_.clear();
  *nudge = Eigen::Vector2d::Zero();
  const PublishedState& self = frame.published[i];
  const Eigen::Vector2d& q = frame.u[i];
  // One barrier: p, v, a relative; D the distance; `share` 1/2 for a pair, 1 for an obstacle.
  auto add = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& v, const Eigen::Vector2d& a,
                 double distance, double share) {
    const double r = std::max(p.norm(), kMinRange);
    const Eigen::Vector2d e = p / r;
    const double ev = e.dot(v), ea = e.dot(a);
    const double g = (v.squaredNorm() - ev * ev) / r;  // |P v|^2 / r, P = I - e e'
    const double h = r - distance, h1 = ev, h2 = g + ea;
    const double h3 = 3 * (v.dot(a) - ev * ea - ev * g) / r;  // h''' less e.(u_i - u_j)
    const double f = h3 + c2_ * h2 + c1_ * h1 + c0_ * h;
    HalfPlane c{e, -share * f};
    constraints_.push_back(c);
    violated_.push_back(c.a.dot(q) < c.b);
    return violated_.back();
  };
  grid_.ForEachNear(self.position, spec_.sensing_range, [&](int j, double) {
    if (j == i) return;
    const PublishedState& other = sensed_[j];
    const Eigen::Vector2d p = self.position - other.position;
    if (add(p, self.velocity - other.velocity, self.acceleration - other.acceleration,
            spec_.Distance(i, j) + inflation_, 0.5) &&
        p.squaredNorm() > 0) {
      *nudge += Left(p.normalized());
    }
  });
  for (const Obstacle& o : spec_.obstacles) {
    const Eigen::Vector2d p = self.position - o.centre;
    if (p.squaredNorm() >= spec_.sensing_range * spec_.sensing_range) continue;
    add(p, self.velocity, self.acceleration, spec_.ObstacleDistance(i, o), 1.0);
  }
}

void SafetyFilter::Step(FlightFrame& frame, RunSummary& summary) {
  SafetySummary& s = summary.safety;
  s.filter = enabled_;
  if (!enabled_) return;
  const int n = fleet_.size();
  // What the range sensor gives at t_k: every drone at t_k - sigma, and its age.
  double age = 0;
  if (history_) {
    history_->Publish(frame.published);
    age = sensing_delay_.Tau(frame.t);
    history_->AtAll(frame.t - age, sensed_);
    age = std::min(age, frame.t);  // before t = 0 the history holds the initial state
  } else {
    sensed_ = frame.published;
  }
  const double accounted = spec_.age_accounted ? age : 0.0;
  for (int j = 0; j < n; ++j) {
    PublishedState& x = sensed_[j];
    x.position += accounted * x.velocity + 0.5 * accounted * accounted * x.acceleration;
    x.velocity += accounted * x.acceleration;
    sensed_positions_[j] = x.position;
  }
  // Every drone's jerk stays in its box |u.h|, |u.n| <= j_max, so |u_j| <= sqrt(2) j_max.
  const double j_max = spec_.max_jerk, jerk = std::sqrt(2.0) * j_max;
  const double dp = jerk * accounted * accounted * accounted / 6;
  const double dv = jerk * accounted * accounted / 2;
  const double da = jerk * accounted;
  const double lambda = spec_.rate;
  inflation_ = dp + dv / lambda + da / (lambda * lambda);  // 0 with fresh or ignored ages
  grid_.Build(sensed_positions_, spec_.sensing_range);

  bool changed = false, fallback = false;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d nudge;
    Constraints(i, frame, &nudge);
    bool any = false;
    for (char v : violated_) any |= v;
    const Eigen::Vector2d h = frame.measured[i].heading, side = Left(h);
    if (!any) {
      // No barrier asks anything: only the actuator box, which the protocol's u_i rarely meets.
      const double along = frame.u[i].dot(h), across = frame.u[i].dot(side);
      if (std::abs(along) > j_max || std::abs(across) > j_max) {
        frame.u[i] =
            std::clamp(along, -j_max, j_max) * h + std::clamp(across, -j_max, j_max) * side;
        ++s.filter_saturations;
      }
      continue;
    }
    const std::array<HalfPlane, 4> box = {HalfPlane{h, -j_max}, HalfPlane{-h, -j_max},
                                          HalfPlane{side, -j_max}, HalfPlane{-side, -j_max}};
    const size_t barriers = constraints_.size();
    constraints_.insert(constraints_.end(), box.begin(), box.end());
    // One nudge however many pairs ask for it: in a crowd their sum would swamp the barrier.
    const Eigen::Vector2d q = frame.u[i] + kNudge * j_max * nudge / std::max(1.0, nudge.norm());
    QpResult result = SolveHalfPlaneQp(q, constraints_);
    if (result.status == QpStatus::kInfeasible) {
      // The fallback weighs the constraints q violates most (its enumeration is cubic).
      worst_.clear();
      for (size_t c = 0; c < barriers; ++c) {
        const double slack =
            (constraints_[c].a.dot(q) - constraints_[c].b) / constraints_[c].a.norm();
        if (slack < 0) worst_.emplace_back(slack, c);
      }
      std::sort(worst_.begin(), worst_.end());
      if (worst_.size() > kFallbackConstraints) worst_.resize(kFallbackConstraints);
      soft_.clear();
      for (const auto& [slack, c] : worst_) soft_.push_back(constraints_[c]);
      result.u = LeastViolating(q, soft_, box);
      fallback = true;
    }
    frame.u[i] = result.u;
    changed = true;
    ++s.filter_corrections;
  }
  s.filter_active_steps += changed;
  s.filter_fallback_steps += fallback;
}

}  // namespace formation
