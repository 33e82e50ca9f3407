// The safety filter's per-drone problem: the closest input to the protocol's under half-plane
// constraints, in the plane, solved exactly.
//
//   minimise |u - q|^2   subject to   a_k . u >= b_k,  k = 1..m          (u, q, a_k in R^2)
//
// The feasible set is a convex polygon (possibly unbounded), so the minimiser is q itself, or lies
// on a line a_k . u = b_k that q violates (if every active constraint held at q, u - q = sum mu_k
// a_k with mu >= 0 would give |u - q|^2 <= 0). So for each violated k the solver cuts line k by
// every other constraint to an interval, takes the point of it closest to q, and keeps the best
// over k: exact, deterministic (ties to the lowest k), O(v m) for v violated constraints of m. KKT
// at the result: u - q = sum_k mu_k a_k with mu_k >= 0 only on active constraints
// (tests/flight/barrier_qp_test.cc checks it, and the result against CSDP).
// When the constraints have no common point it says so (kInfeasible); the filter has its own
// fallback (flight/safety.h).
#ifndef FORMATION_SRC_FLIGHT_BARRIER_QP_H_
#define FORMATION_SRC_FLIGHT_BARRIER_QP_H_

#include <Eigen/Core>
#include <span>

namespace formation {

struct HalfPlane {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  // a . u >= b; a != 0
  double b = 0;
  bool Holds(const Eigen::Vector2d& u, double tolerance) const {
    return a.dot(u) >= b - tolerance * (1.0 + std::abs(b));
  }
};

enum class QpStatus { kUnchanged, kSolved, kInfeasible };

struct QpResult {
  Eigen::Vector2d u = Eigen::Vector2d::Zero();  // q when kUnchanged; unset when kInfeasible
  QpStatus status = QpStatus::kInfeasible;
};

inline constexpr double kQpTolerance = 1e-9;  // relative, on each constraint

QpResult SolveHalfPlaneQp(const Eigen::Vector2d& q, std::span<const HalfPlane> constraints);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_BARRIER_QP_H_
