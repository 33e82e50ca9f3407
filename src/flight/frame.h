// The flight's blackboard: what one control step k at t_k = k dt knows, written by each stage in
// the loop's order and read by the stages after it (flight/flight_loop.h). Data flows one way:
//   sense -> events -> communicate -> protocol -> safety -> actuate -> monitors -> physics ->
//   record.
// Every vector has one entry per drone, in the fleet's order; every vector quantity is in the
// world frame, SI units. A stage writes only the fields its header names.
#ifndef FORMATION_SRC_FLIGHT_FRAME_H_
#define FORMATION_SRC_FLIGHT_FRAME_H_

#include <Eigen/Core>
#include <vector>

#include "fleet/events.h"
#include "flight/actuation.h"
#include "flight/protocol.h"
#include "flight/telemetry.h"
#include "network/network.h"

namespace formation {

// One drone's state as measured from MuJoCo at t_k (flight/sense.h).
struct Measured {
  BodyState body;                                     // th, v = xi'.h, w, F
  PublishedState published;                           // xi, xi', xi'' = (F/m) h + v w n
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();  // h = (cos th, sin th)
  double sideslip = 0;                                // v_lat = xi'.n [m/s]
};

// The formation and velocity errors of metrics.h at t_k (flight/monitors.h).
struct StepErrors {
  double formation_error_m = 0;
  double velocity_error_mps = 0;
};

struct FlightFrame {
  explicit FlightFrame(int drones)
      : measured(drones), published(drones), views(drones), u(drones), commands(drones) {}

  // The loop.
  long step = 0;      // k
  double t = 0;       // t_k [s]
  bool last = false;  // the final step: no physics after it (set by the loop and the monitors)

  // events: the mode in force from t_k on (fleet/events.h: statuses, repaired graph, informed set,
  // offsets), owned by the events stage; mode_version counts its changes, so a stage that keeps
  // state built from the mode (the network's links) knows when to rebuild it.
  const FleetMode* mode = nullptr;
  long mode_version = 0;

  // sense: every drone's state at t_k.
  std::vector<Measured> measured;
  std::vector<PublishedState> published;  // measured[i].published, contiguous for the history

  // communicate: tau(t_k) (under packets, the largest age of information over the links), what
  // each drone knows of itself and its neighbours (views[i] points into the stage's buffers,
  // valid until its next step), and under packets each drone's age and losses.
  double tau = 0;
  std::vector<LocalView> views;
  std::vector<DroneNetworkSample> network;  // packets only, else empty

  // protocol, then safety: u_i [m/s^3], the jerk each drone asks for.
  std::vector<Eigen::Vector2d> u;

  // actuate: (torque, thrust rate) from u_i and the drone's current state.
  std::vector<ActuatorCommand> commands;

  // monitors: whether every state and command is finite, and the step's errors (infinite when
  // not finite).
  bool finite = true;
  StepErrors errors;
  // The smallest clearance |xi_i - xi_j| - r_i - r_j over the pairs at t_k [m] (negative: two
  // drones overlap); infinite with one drone (flight/separation_monitor.h).
  double min_clearance = 0;

  // pushes (flights that record them, flight/pushes.h): the external force on each drone's body
  // from t_k to t_{k+1}, mjData::xfrc_applied's x and y [N]; empty otherwise.
  std::vector<DronePushSample> push;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_FRAME_H_
