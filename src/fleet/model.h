// The model: what an MJCF fleet file says, resolved once at load time.
//
// A fleet file is an ordinary MJCF. Its `formation/*` custom fields (models/README.md) name the
// drones and give the formation: the graph, the informed drones, the offsets Delta_i, the target
// velocity xi*, the gains and the delay law. Each drone N is a body N with joints N_x, N_y
// (slides along world x, y) and N_yaw (hinge about z), a motor N_torque on N_yaw and an
// integrator actuator N_thrust_rate whose activation is the thrust F along the body x axis.
//
// m_i and J_i come from the compiled model: m_i is the inertia seen by drone i's x slide and J_i
// the one seen by its yaw hinge (diagonal of the joint-space mass matrix at the keyframe), so
// they include every geom of the drone.
#ifndef FORMATION_SRC_FLEET_MODEL_H_
#define FORMATION_SRC_FLEET_MODEL_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "fleet/defaults.h"
#include "fleet/events.h"
#include "fleet/gains.h"
#include "fleet/graph.h"
#include "fleet/safety_spec.h"
#include "network/link.h"

namespace formation {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles an MJCF file. Throws InputError naming the file, with MuJoCo's own message.
ModelPtr CompileMjcfFile(const std::string& path);
// Compiles MJCF text (tests, generated fleets); `name` stands for the file in messages. The text
// may <include file="drone.xml"/>: the standard drone (standard_drone.h) is provided in memory.
ModelPtr CompileMjcfString(const std::string& xml, const std::string& name);

// Addresses of one drone in mjModel/mjData.
struct Drone {
  std::string name;
  int body = -1;
  int qpos_x = -1, qpos_y = -1, qpos_yaw = -1;  // mjData::qpos indices
  int dof_x = -1, dof_y = -1, dof_yaw = -1;     // mjData::qvel indices
  int torque_actuator = -1;                     // mjData::ctrl index of N_torque
  int thrust_actuator = -1;                     // mjData::ctrl index of N_thrust_rate
  int thrust_act = -1;                          // mjData::act index: the thrust F
  double mass = 0.0;                            // m_i [kg]
  double yaw_inertia = 0.0;                     // J_i [kg m^2]
};

// MuJoCo 2.2's XML reader takes at most this many numbers in one <custom><numeric> (and
// overflows a buffer on the stack beyond it, so CompileMjcf* refuse such a field first). A fleet
// of more than kMaxNumericSize / 2 drones gives its offsets per drone (models/README.md).
inline constexpr int kMaxNumericSize = 500;
// ... and at most this many in a <key qpos> or qvel: a fleet of more than kMaxKeyValues / 3 drones
// reserves an empty key (<size nkey="1"/>) and gives each drone's slice of it in a custom field,
// which the loader copies into the key (models/README.md).
inline constexpr int kMaxKeyValues = 1000;
// The per-drone initial state: x y yaw, their velocities, and the thrust F.
inline constexpr int kInitialStateSize = 7;

struct Fleet {
  std::string source;  // the file it came from, for messages and the summary
  std::string name;    // <mujoco model="...">
  ModelPtr model;
  int keyframe = -1;  // the initial state
  std::vector<Drone> drones;
  Topology topology;
  std::vector<Eigen::Vector2d> offsets;  // Delta_i [m], world frame
  Eigen::Vector2d target_velocity;       // xi* [m/s], world frame
  Gains gains;
  DelayLaw delay;                                     // parsed once at load, network.h
  double delay_rate_bound = kDefaultDelayRateBound;   // d in Theorem 1
  double sideslip_damping = kDefaultSideslipDamping;  // c [N s/m]: lateral force -c v_lat
  double min_speed = kDefaultMinSpeed;
  double divergence_error = kDefaultDivergenceError;  // [m] formation error that ends a run
  double divergence_velocity_error = 0;               // [m/s] velocity error that ends a run
  NetworkSpec network;  // packets, loss, jitter; continuous reading by default (link.h)
  SafetySpec safety;    // collision radii, margin, obstacles, the barrier filter (safety_spec.h)
  EventPolicy policy;   // reserves, informed backups, re-forming (fleet/events.h)
  std::vector<FleetEvent> events;  // formation/events, sorted by time
  std::vector<std::string> names() const;
  int size() const { return static_cast<int>(drones.size()); }
};

// Loads and validates a fleet file. Throws InputError naming the file and the field.
Fleet LoadFleet(const std::string& path);
// The same for a compiled model; `source` names it in messages.
Fleet FleetFromModel(ModelPtr model, const std::string& source);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_MODEL_H_
