// Islands: each drone of a fleet as a one-drone MuJoCo model, so that it steps in an mjData of its
// own (flight/island_physics.h).
//
// Why: MuJoCo 2.2.2 keeps actuator moment arms dense (nu x nv) and fills a 3 x nv Jacobian for
// every site actuator, so one model of n drones costs O(n^2) per step. Drones that do not touch
// each other are n independent systems: n islands cost O(n), and can step on several cores.
//
// How (MuJoCo 2.2.2 has no model-editing API). The island is written from the fleet's *compiled*
// model, not from its file: a one-drone MJCF of the drone's body with an explicit <inertial>,
// its three joints in the fleet's order, its thrust site and its two actuators, every number
// printed with 17 significant digits. After MuJoCo compiles it, every numeric field of those
// elements (body, joints, dofs, site, actuators, qpos0, qpos_spring: the mjtNum arrays of
// mjxmacro.h) and the whole mjOption are copied from the fleet's model, so the island holds the
// fleet's own doubles even where the compiler normalises a quaternion; the flags the compiler
// derives (body_simple, body_sameframe, site_sameframe, dof_simplenum, the joint and actuator
// types, the limited flags) are then checked equal to the fleet's. Working from the compiled
// model keeps the fleet file the one source: its includes, classes, defaults and generated or
// in-memory text are resolved by MuJoCo once, not re-implemented (no XML parser is needed to
// read it). Drones whose copied numbers are equal byte for byte share one island model.
//
// What an island leaves out, and why the flight is the same without it: the other drones, every
// other body, the drone's geoms (with contacts off and no fluid, geoms enter the dynamics only
// through the body's mass and inertia, which are copied), the keyframe (the island's state is
// set from the fleet's key), the custom fields and the visual assets.
//
// Bit for bit. MuJoCo's smooth dynamics work per kinematic tree: kinematics, the composite
// inertia, the sparse LDL factor of the mass matrix (it walks a dof's ancestors only), the bias
// forces, the passive force (flight/physics.h) and Euler's update are per drone, in the same order
// of operations. The one sum over drones is qfrc_actuator = moment^T force, where another
// drone's actuators add exact zeros (moment 0, and MuJoCo skips zero forces): x + 0 = x. So an
// island's state equals its slice of the fleet's mjData bit for bit (tests/flight/
// island_physics_test.cc holds every shipped fleet to it).
//
// Which fleets: IslandObstacle says why a fleet cannot fly as islands. Coupled drones (an
// equality, a tendon, contacts enabled on a drone's geoms or explicit contact pairs) would lose
// their coupling; a moving body that is no drone, an actuator of no drone or a drone with child
// bodies would lose their dynamics; fluid forces (density or viscosity > 0) read the geoms an
// island leaves out. Such a fleet keeps the single model, where MuJoCo does all of it exactly.
#ifndef FORMATION_SRC_FLIGHT_ISLAND_MODEL_H_
#define FORMATION_SRC_FLIGHT_ISLAND_MODEL_H_

#include <optional>
#include <string>
#include <vector>

#include "fleet/model.h"

namespace formation {

// Why `fleet` cannot fly as islands, naming the element; nullopt when it can.
std::optional<std::string> IslandObstacle(const Fleet& fleet);

struct IslandModels {
  std::vector<ModelPtr> models;  // one per distinct drone structure
  std::vector<int> model_of;     // drone i -> its index in models
  // Drone i's addresses in its island (one drone: qpos 0..2, ctrl 0..1, act 0), with the fleet's
  // name, mass and yaw inertia.
  std::vector<Drone> drones;
};

// The islands of `fleet`. Precondition: !IslandObstacle(fleet) (std::invalid_argument if not).
// Throws std::logic_error if a compiled island differs from the fleet in a flag it cannot copy.
IslandModels DeriveIslandModels(const Fleet& fleet);

// The one-drone MJCF of drone `i` before its numbers are copied (for tests and messages).
std::string IslandMjcf(const Fleet& fleet, int i);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_ISLAND_MODEL_H_
