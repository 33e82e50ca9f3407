#include "flight/barrier_qp.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace formation {
namespace {

bool Feasible(const Eigen::Vector2d& u, std::span<const HalfPlane> constraints) {
  for (const HalfPlane& c : constraints) {
    if (!c.Holds(u, kQpTolerance)) return false;
  }
  return true;
}

}  // namespace

QpResult SolveHalfPlaneQp(const Eigen::Vector2d& q, std::span<const HalfPlane> constraints) {
  if (Feasible(q, constraints)) return {q, QpStatus::kUnchanged};
  QpResult best;
  double best_cost = std::numeric_limits<double>::infinity();
  const size_t m = constraints.size();
  for (size_t k = 0; k < m; ++k) {
    const HalfPlane& line = constraints[k];
    if (line.a.dot(q) >= line.b) continue;  // the minimiser's active set holds a violated one
    // Line k as u(t) = base + t d; the others cut it to an interval [lo, hi] of t.
    const double norm2 = line.a.squaredNorm();
    const Eigen::Vector2d base = line.b / norm2 * line.a;
    const Eigen::Vector2d d(-line.a.y(), line.a.x());
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool empty = false;
    for (size_t j = 0; j < m && !empty; ++j) {
      if (j == k) continue;
      const HalfPlane& c = constraints[j];
      const double slope = c.a.dot(d), rest = c.b - c.a.dot(base);  // slope t >= rest
      const double tolerance = kQpTolerance * (1.0 + std::abs(c.b));
      if (std::abs(slope) <= 1e-12 * c.a.norm() * d.norm()) {
        empty = rest > tolerance;  // parallel: all of line k or none of it
      } else if (slope > 0) {
        lo = std::max(lo, rest / slope);
      } else {
        hi = std::min(hi, rest / slope);
      }
    }
    if (empty || lo > hi + kQpTolerance * (1.0 + std::abs(lo) + std::abs(hi))) continue;
    const double t = std::clamp(d.dot(q - base) / d.squaredNorm(), lo, std::max(lo, hi));
    const Eigen::Vector2d u = base + t * d;
    const double cost = (u - q).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best = {u, QpStatus::kSolved};
    }
  }
  return best;
}

}  // namespace formation
