#include "flight/safety.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace formation {
namespace {

// Of j_max, per violated pair: enough to tip a symmetric stand-off, small against the barrier
// (at 0.25 j_max the nudges of a crowd of twenty drones drove it to chaos).
constexpr double kNudge = 0.02;
constexpr double kMinRange = 1e-6;  // [m]: two centres closer than this share a direction

Eigen::Vector2d Left(const Eigen::Vector2d& x) { return {-x.y(), x.x()}; }

// [lo, hi] of an actuator quantity times its gear; the whole line when not limited.
std::pair<double, double> Range(bool limited, const mjtNum* range, double gear) {
  if (!limited) return {-INFINITY, INFINITY};
  const double a = range[0] * gear, b = range[1] * gear;
  return {std::min(a, b), std::max(a, b)};
}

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
  const mjModel* m = fleet.model.get();
  for (const Drone& d : fleet.drones) {
    const int t = d.thrust_actuator, y = d.torque_actuator;
    const auto [alpha_lo, alpha_hi] =
        Range(m->actuator_ctrllimited[t], m->actuator_ctrlrange + 2 * t, m->actuator_gear[6 * t]);
    const auto [thrust_lo, thrust_hi] =
        Range(m->actuator_actlimited[t], m->actuator_actrange + 2 * t, m->actuator_gear[6 * t]);
    const auto [torque_lo, torque_hi] =
        Range(m->actuator_ctrllimited[y], m->actuator_ctrlrange + 2 * y, m->actuator_gear[6 * y]);
    ranges_.push_back({alpha_lo, alpha_hi, thrust_lo, thrust_hi, torque_lo, torque_hi});
  }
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
    // A drone whose controller is off keeps no half of its own: i keeps the whole barrier.
    if (add(p, self.velocity - other.velocity, self.acceleration - other.acceleration,
            spec_.Distance(i, j) + spec_.buffer + inflation_, frame.mode->active(j) ? 0.5 : 1.0) &&
        p.squaredNorm() > 0) {
      *nudge += Left(p.normalized());
    }
  });
  for (const Obstacle& o : spec_.obstacles) {
    const Eigen::Vector2d p = self.position - o.centre;
    if (p.squaredNorm() >= spec_.sensing_range * spec_.sensing_range) continue;
    add(p, self.velocity, self.acceleration, spec_.ObstacleDistance(i, o) + spec_.buffer, 1.0);
  }
}

SafetyFilter::JerkBox SafetyFilter::RealisableBox(int i, const Measured& m) const {
  const Drone& d = fleet_.drones[i];
  const ActuatorRange& r = ranges_[i];
  const BodyState& b = m.body;
  const double j_max = spec_.max_jerk;
  // Along h, u.h = alpha / m - v w^2 (flight/actuation.h): alpha inside its range, and F kept
  // inside its own by a first-order barrier (rate 3 lambda), since a saturated F turns alpha off.
  const double spin = b.v * b.omega * b.omega, rate = c2_;
  double along_lo = std::max({r.alpha_lo, rate * (r.thrust_lo - b.thrust)}) / d.mass - spin;
  double along_hi = std::min({r.alpha_hi, rate * (r.thrust_hi - b.thrust)}) / d.mass - spin;
  // Across, the map asks tau = J (u.n - 2 F w / m) / v_eff: u.n inside what tau can give.
  const double v_eff =
      std::abs(b.v) >= fleet_.min_speed ? b.v : std::copysign(fleet_.min_speed, b.v);
  const double turn = 2 * b.thrust * b.omega / d.mass;
  const double t1 = r.torque_lo * v_eff / d.yaw_inertia, t2 = r.torque_hi * v_eff / d.yaw_inertia;
  double across_lo = turn + std::min(t1, t2), across_hi = turn + std::max(t1, t2);
  along_lo = std::max(along_lo, -j_max), along_hi = std::min(along_hi, j_max);
  across_lo = std::max(across_lo, -j_max), across_hi = std::min(across_hi, j_max);
  // An empty interval (F at its bound and spinning): its middle, the least infeasible point.
  if (along_lo > along_hi) along_lo = along_hi = 0.5 * (along_lo + along_hi);
  if (across_lo > across_hi) across_lo = across_hi = 0.5 * (across_lo + across_hi);
  return {along_lo, along_hi, across_lo, across_hi};
}

Eigen::Vector2d SafetyFilter::AlignAndBrake(int i, const FlightFrame& frame,
                                            const JerkBox& box) const {
  const PublishedState& self = frame.published[i];
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int count = 0;
  grid_.ForEachNear(self.position, spec_.sensing_range, [&](int j, double) {
    if (j == i) return;
    mean += sensed_[j].velocity;
    ++count;
  });
  Eigen::Vector2d target = -c2_ * self.acceleration;
  if (count > 0) target -= c1_ * (self.velocity - mean / count);
  const Eigen::Vector2d& h = frame.measured[i].heading;
  const Eigen::Vector2d side = Left(h);
  return std::clamp(target.dot(h), box.along_lo, box.along_hi) * h +
         std::clamp(target.dot(side), box.across_lo, box.across_hi) * side;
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
    if (!frame.mode->active(i)) continue;
    Eigen::Vector2d nudge;
    Constraints(i, frame, &nudge);
    bool any = false;
    for (char v : violated_) any |= v;
    const Eigen::Vector2d h = frame.measured[i].heading, side = Left(h);
    const JerkBox jb = RealisableBox(i, frame.measured[i]);
    if (!any) {
      // No barrier asks anything: only the box, which the protocol's u_i rarely meets.
      const double along = frame.u[i].dot(h), across = frame.u[i].dot(side);
      if (along < jb.along_lo || along > jb.along_hi || across < jb.across_lo ||
          across > jb.across_hi) {
        frame.u[i] = std::clamp(along, jb.along_lo, jb.along_hi) * h +
                     std::clamp(across, jb.across_lo, jb.across_hi) * side;
        ++s.filter_saturations;
      }
      continue;
    }
    const std::array<HalfPlane, 4> box = {HalfPlane{h, jb.along_lo}, HalfPlane{-h, -jb.along_hi},
                                          HalfPlane{side, jb.across_lo},
                                          HalfPlane{-side, -jb.across_hi}};
    constraints_.insert(constraints_.end(), box.begin(), box.end());
    // One nudge however many pairs ask for it: in a crowd their sum would swamp the barrier.
    const Eigen::Vector2d q = frame.u[i] + kNudge * j_max * nudge / std::max(1.0, nudge.norm());
    QpResult result = SolveHalfPlaneQp(q, constraints_);
    if (result.status == QpStatus::kInfeasible) {
      result.u = AlignAndBrake(i, frame, jb);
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
