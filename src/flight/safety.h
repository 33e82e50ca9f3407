// Safety stage: a barrier filter that changes each drone's u_i as little as possible so that no
// two drones (and no drone and obstacle) come closer than their safety distance, from what the
// drone knows, however old (docs/safety.md). Off (formation/safety_filter off, the default),
// u_i passes through unchanged and the flight is exactly the protocol's.
//
// Reads: frame.u (the protocol's u_i, the nominal q_i), frame.published (drone i's own state at
// t_k, current) and, through its range sensor, the other drones' published states at t_k -
// sigma(t_k) (formation/sensing_delay; every drone within formation/sensing_range, graph neighbour
// or not). Writes: frame.u, and the filter's counters in summary.safety.
//
// The barrier (world frame; drone i, another drone j): p = xi_i - xi_j, v = p', a = p'',
// r = |p|, e = p / r, g = (|v|^2 - (e.v)^2) / r,
//   h   = r - D                           (D = D_ij = r_i + r_j + margin; h >= 0 is safe)
//   h'  = e.v,   h'' = g + e.a,   h''' = 3 (v.a - (e.v)(e.a) - (e.v) g) / r + e.(u_i - u_j)
// u is a jerk (xi''' = u), so h has relative degree 3. The exponential barrier with the triple
// pole -lambda (formation/safety_rate) asks
//   h''' + 3 lambda h'' + 3 lambda^2 h' + lambda^3 h >= 0,
// which keeps h >= 0 from any start with h, h' + lambda h and h'' + 2 lambda h' + lambda^2 h >= 0
// (fleet/safety_spec.h, StartsInsideBarrier; the generator draws such starts). Writing f for the
// left side less e.(u_i - u_j), the pair's constraint e.(u_i - u_j) + f >= 0 is shared: drone i
// keeps e.u_i >= -f / 2 and j the mirror half, so the halves add up to it whatever the other does
// within its own. (The distance, not its square: |p|^2 - D^2 weighs a far pair's closing speed by
// its distance and asked a crowd of drones 50 m apart for more jerk than they have.)
//
// Age. j's state as sensed is s old. With the age accounted (formation/safety_age), drone i
// predicts it to t_k at constant acceleration, p_j + v_j s + a_j s^2 / 2, v_j + a_j s; as j's jerk
// is at most J = sqrt(2) j_max (the filter keeps every drone's u in the box |u.h|, |u.n| <=
// j_max, j_max formation/max_jerk), the prediction is off by at most dp = J s^3 / 6 in position,
// dv = J s^2 / 2 in velocity and da = J s in acceleration, and D is inflated by the distance these
// errors make over the barrier's time constant 1 / lambda: D + dp + dv / lambda + da / lambda^2.
// This is a margin, not a proof: the barrier's derivatives still use the predicted velocity and
// acceleration (docs/safety.md). Ignored, drone i uses the sensed state as if it were current (the
// twin that shows why the age matters).
//
// An obstacle (centre c, static, known): p = xi_i - c, v = xi_i', a = xi_i'', and drone i alone
// keeps e.u_i + f >= 0.
//
// The box. The barrier assumes the jerk flown is the jerk asked for. flight/actuation.h makes
// u.h = alpha / m - v w^2 and u.n = 2 F w / m + v_eff tau / J, so drone i's box is the j_max box
// intersected with what its MJCF ranges give: alpha in the thrust rate's ctrlrange, F kept in its
// actrange by alpha <= 3 lambda (F_max - F) (and the mirror), tau in the torque's ctrlrange.
//
// Per drone, each step: if q_i meets every constraint, u_i = q_i clipped to the box (so a fleet
// whose pairs are far apart flies the certified protocol exactly once its u_i are inside the box,
// as they are in a formed fleet; the clipping is what makes J a bound). Else u_i solves the QP of
// flight/barrier_qp.h: minimise |u - q'_i|^2 over the constraints and the box, where q'_i = q_i +
// 0.02 j_max n / max(1, |n|), n the sum of R(+90 deg) e over the violated pairs: a deterministic
// nudge to each drone's right that breaks the symmetric head-on deadlock (two drones braking to a
// stand-off on one line). Every barrier keeps D + formation/safety_buffer (15 cm): the side slip
// the model leaves out makes the realised jerk differ from u, and a fallback step leaves its half
// of some pairs unkept; both come out of the buffer, not out of D. No solution (pressed from two
// sides): the fallback brakes and aligns, u_i = -3 lambda xi_i'' - 3 lambda^2 (xi_i' - mean
// velocity of the sensed drones), clipped to the box, which takes out the closing speeds that made
// the QP infeasible; the steps that needed it are counted.
//
// What this guarantees (docs/safety.md): with fresh data (no sensing delay), safety while the QP
// is feasible, under the stated bounds (each drone's jerk at most j_max, the realised jerk the
// commanded one), and the certified protocol once no constraint is active. Not: liveness in every
// crowd (a crowd whose drones must cross it can jam; the generator's --assign optimal avoids
// most crossings), safety through a fallback step, or a proof under delay (the inflation is a
// margin).
#ifndef FORMATION_SRC_FLIGHT_SAFETY_H_
#define FORMATION_SRC_FLIGHT_SAFETY_H_

#include <optional>
#include <vector>

#include "fleet/model.h"
#include "flight/barrier_qp.h"
#include "flight/frame.h"
#include "flight/proximity.h"
#include "flight/run_summary.h"
#include "network/network.h"

namespace formation {

class SafetyFilter {
 public:
  // `enabled`: the fleet's formation/safety_filter, or the run's override.
  SafetyFilter(const Fleet& fleet, bool enabled);
  bool enabled() const { return enabled_; }
  void Step(FlightFrame& frame, RunSummary& summary);

 private:
  // Drone i's constraints against the sensed drones and the obstacles, into constraints_;
  // *nudge gets the sum of R(+90) p / |p| over the pairs whose constraint q_i violates.
  void Constraints(int i, const FlightFrame& frame, Eigen::Vector2d* nudge);

  // What drone i's actuators can realise this step: u.h in [along_lo, along_hi] and u.n in
  // [across_lo, across_hi] (the realisable-jerk box, see Step).
  struct JerkBox {
    double along_lo, along_hi, across_lo, across_hi;
  };
  JerkBox RealisableBox(int i, const Measured& m) const;
  // The fallback when the QP has no solution: drone i's jerk toward zero acceleration and the
  // mean velocity of the drones it senses (xi''' = -3 lambda xi'' - 3 lambda^2 (xi' - mean)),
  // clipped to its box.
  Eigen::Vector2d AlignAndBrake(int i, const FlightFrame& frame, const JerkBox& box) const;
  // Per drone, from the MJCF: alpha (thrust rate), F (thrust) and tau (torque) ranges, already
  // multiplied by the gear; infinite where the actuator is not limited.
  struct ActuatorRange {
    double alpha_lo, alpha_hi, thrust_lo, thrust_hi, torque_lo, torque_hi;
  };

  const Fleet& fleet_;
  const SafetySpec& spec_;
  std::vector<ActuatorRange> ranges_;
  bool enabled_;
  double c2_, c1_, c0_;  // 3 lambda, 3 lambda^2, lambda^3
  DelaySampler sensing_delay_;
  std::optional<StateHistory> history_;  // when the sensor has a latency
  std::vector<PublishedState> sensed_;   // every drone as sensed, predicted over the age
  std::vector<Eigen::Vector2d> sensed_positions_;
  double inflation_ = 0;  // dp + dv / lambda + da / lambda^2 of this step's age [m]
  ProximityGrid grid_;
  std::vector<HalfPlane> constraints_;
  std::vector<char> violated_;  // per constraint: q_i violates it
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_SAFETY_H_
