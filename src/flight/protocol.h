// The protocol: the paper's virtual input u_i, with the signs that make it negative feedback.
//
// With tilde states xt_i = xi_i - xi_0 - Delta_i, xt'_i = xi'_i - xi*, xt''_i = xi''_i, all read
// at t - tau(t):
//   u_i = sum_{j in N_i} [ k1 (xt_j - xt_i) + k2 (xt'_j - xt'_i) ] - k3 xt''_i - k4 h_i xt'_i.
// The paper prints +k3 and +k4, which is positive feedback (the delay-free loop then has an
// eigenvalue at +3.11 with the paper's gains). Stacked, eps' = A eps + B eps(t - tau) with B's
// last block row [-k1 L, -(k2 L + k4 H), -k3 I].
//
// Locality: xt_j - xt_i = (xi_j - Delta_j) - (xi_i - Delta_i) and xt'_j - xt'_i = xi'_j - xi'_i,
// so the centroid xi_0 cancels and is never needed; only an informed drone holds xi*. The
// types below carry exactly what drone i knows, nothing more.
#ifndef FORMATION_SRC_FLIGHT_PROTOCOL_H_
#define FORMATION_SRC_FLIGHT_PROTOCOL_H_

#include <Eigen/Core>
#include <optional>
#include <span>

#include "fleet/gains.h"
#include "network/network.h"

namespace formation {

// A delayed state as received, with the offset Delta of the drone that sent it.
struct ReceivedState {
  PublishedState state;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

// What drone i uses at time t: its own delayed state, its neighbours' delayed states, and xi*
// only if it is informed (h_i = 1). Under packets (link.h) each neighbour's state carries its own
// stamp s_ij: self_at_stamps[j] is drone i's own state at s_ij, so that the link term compares
// the two drones at the same instant and a common translation still cancels; empty, every link
// term uses `self` (one delay for the whole view, as in the paper).
struct LocalView {
  ReceivedState self;
  std::span<const ReceivedState> neighbours;
  std::optional<Eigen::Vector2d> target_velocity;
  std::span<const PublishedState> self_at_stamps;
};

// u_i [m/s^3], world frame.
Eigen::Vector2d ConsensusInput(const Gains& gains, const LocalView& view);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PROTOCOL_H_
