#include "fleet/model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "base/errors.h"
#include "base/parse.h"
#include "fleet/custom_fields.h"
#include "fleet/safety_spec.h"
#include "fleet/standard_drone.h"
#include "network/network.h"

namespace formation {
namespace {

constexpr int kErrorLength = 1000;
constexpr double kFrameTolerance = 1e-6;  // m, and quaternion components

int FindId(const mjModel* m, mjtObj type, const std::string& name, const char* kind,
           const std::string& source) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(source + ": " + kind + " '" + name + "' not found");
  return id;
}

bool AxisIs(const mjtNum* axis, double x, double y, double z) {
  return std::abs(axis[0] - x) < 1e-9 && std::abs(axis[1] - y) < 1e-9 &&
         std::abs(axis[2] - z) < 1e-9;
}

int FindJoint(const mjModel* m, const std::string& name, int body, int type, double ax, double ay,
              double az, const char* expected, const std::string& source) {
  const int id = FindId(m, mjOBJ_JOINT, name, "joint", source);
  if (m->jnt_type[id] != type || !AxisIs(m->jnt_axis + 3 * id, ax, ay, az)) {
    throw InputError(source + ": joint '" + name + "': expected " + expected);
  }
  if (m->jnt_bodyid[id] != body) {
    throw InputError(source + ": joint '" + name + "': expected it on body '" +
                     mj_id2name(m, mjOBJ_BODY, body) + "'");
  }
  // The protocol and the actuation map model no joint forces of their own.
  const int dof = m->jnt_dofadr[id];
  if (m->jnt_limited[id] || m->jnt_stiffness[id] != 0 || m->dof_damping[dof] != 0 ||
      m->dof_frictionloss[dof] != 0) {
    throw InputError(source + ": joint '" + name +
                     "': expected no limits, stiffness, damping or frictionloss (the drone model "
                     "has none)");
  }
  return id;
}

std::string Triple(const mjtNum* v) {
  std::ostringstream text;
  text << v[0] << " " << v[1] << " " << v[2];
  return text.str();
}

Drone ResolveDrone(const mjModel* m, const std::string& name, const std::string& source) {
  Drone drone;
  drone.name = name;
  drone.body = FindId(m, mjOBJ_BODY, name, "body", source);
  if (m->body_parentid[drone.body] != 0) {
    throw InputError(source + ": body '" + name + "': expected a child of <worldbody>");
  }
  const int jx = FindJoint(m, name + "_x", drone.body, mjJNT_SLIDE, 1, 0, 0,
                           "a slide joint along world x (axis=\"1 0 0\")", source);
  const int jy = FindJoint(m, name + "_y", drone.body, mjJNT_SLIDE, 0, 1, 0,
                           "a slide joint along world y (axis=\"0 1 0\")", source);
  const int jyaw = FindJoint(m, name + "_yaw", drone.body, mjJNT_HINGE, 0, 0, 1,
                             "a hinge joint about z (axis=\"0 0 1\")", source);
  if (m->body_jntnum[drone.body] != 3) {
    throw InputError(source + ": body '" + name + "': expected exactly the joints " + name +
                     "_x, " + name + "_y, " + name + "_yaw");
  }
  // The slides carry world x and y, the hinge the heading from +x, only for a body at
  // x = y = 0, unrotated, with its centre of mass on the yaw axis.
  const mjtNum* body_pos = m->body_pos + 3 * drone.body;
  const mjtNum* body_quat = m->body_quat + 4 * drone.body;
  if (std::abs(body_pos[0]) > kFrameTolerance || std::abs(body_pos[1]) > kFrameTolerance ||
      std::abs(body_quat[1]) > kFrameTolerance || std::abs(body_quat[2]) > kFrameTolerance ||
      std::abs(body_quat[3]) > kFrameTolerance) {
    throw InputError(source + ": body '" + name +
                     "': expected pos=\"0 0 z\" and no rotation (the joints carry x, y and the "
                     "heading), got pos=\"" +
                     Triple(body_pos) + "\"");
  }
  const mjtNum* hinge_pos = m->jnt_pos + 3 * jyaw;
  const mjtNum* com = m->body_ipos + 3 * drone.body;
  if (std::abs(hinge_pos[0]) > kFrameTolerance || std::abs(hinge_pos[1]) > kFrameTolerance ||
      std::abs(com[0]) > kFrameTolerance || std::abs(com[1]) > kFrameTolerance) {
    throw InputError(source + ": body '" + name +
                     "': expected the yaw hinge and the centre of mass at x = y = 0 of the body "
                     "frame, got hinge at \"" +
                     Triple(hinge_pos) + "\", centre of mass at \"" + Triple(com) + "\"");
  }
  drone.qpos_x = m->jnt_qposadr[jx];
  drone.qpos_y = m->jnt_qposadr[jy];
  drone.qpos_yaw = m->jnt_qposadr[jyaw];
  drone.dof_x = m->jnt_dofadr[jx];
  drone.dof_y = m->jnt_dofadr[jy];
  drone.dof_yaw = m->jnt_dofadr[jyaw];

  const std::string torque = name + "_torque";
  drone.torque_actuator = FindId(m, mjOBJ_ACTUATOR, torque, "actuator", source);
  const int t = drone.torque_actuator;
  if (m->actuator_trntype[t] != mjTRN_JOINT || m->actuator_trnid[2 * t] != jyaw ||
      m->actuator_dyntype[t] != mjDYN_NONE || m->actuator_gaintype[t] != mjGAIN_FIXED ||
      m->actuator_biastype[t] != mjBIAS_NONE) {
    throw InputError(source + ": actuator '" + torque + "': expected a <motor> on joint '" + name +
                     "_yaw'");
  }
  // ctrl is the torque tau itself: unit gear and gain.
  if (m->actuator_gear[6 * t] != 1 || m->actuator_gainprm[mjNGAIN * t] != 1) {
    throw InputError(source + ": actuator '" + torque +
                     "': expected gear=\"1\" and gain 1 (the control is the torque in N m)");
  }

  const std::string thrust = name + "_thrust_rate";
  drone.thrust_actuator = FindId(m, mjOBJ_ACTUATOR, thrust, "actuator", source);
  const int a = drone.thrust_actuator;
  const mjtNum* gear = m->actuator_gear + 6 * a;
  const bool along_heading =
      gear[0] > 0 && gear[1] == 0 && gear[2] == 0 && gear[3] == 0 && gear[4] == 0 && gear[5] == 0;
  if (m->actuator_dyntype[a] != mjDYN_INTEGRATOR || m->actuator_trntype[a] != mjTRN_SITE ||
      m->site_bodyid[m->actuator_trnid[2 * a]] != drone.body || !along_heading ||
      m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] != mjBIAS_NONE) {
    throw InputError(source + ": actuator '" + thrust +
                     "': expected a <general dyntype=\"integrator\"> on a site of body '" + name +
                     "' with gear=\"g 0 0 0 0 0\" (thrust along the heading, g > 0)");
  }
  // The activation is the thrust F itself (unit gear and gain), applied along the heading on
  // a line through the yaw axis: the site lies on the body's x axis and shares its x direction.
  const int site = m->actuator_trnid[2 * a];
  mjtNum site_x[3];
  const mjtNum unit_x[3] = {1, 0, 0};
  mju_rotVecQuat(site_x, unit_x, m->site_quat + 4 * site);
  if (gear[0] != 1 || m->actuator_gainprm[mjNGAIN * a] != 1) {
    throw InputError(source + ": actuator '" + thrust +
                     "': expected gear=\"1 0 0 0 0 0\" and gainprm=\"1\" (the activation is the "
                     "thrust in N, along the heading)");
  }
  if (std::abs(m->site_pos[3 * site + 1]) > kFrameTolerance ||
      std::abs(site_x[0] - 1) > kFrameTolerance) {
    throw InputError(source + ": actuator '" + thrust + "': site '" +
                     mj_id2name(m, mjOBJ_SITE, site) +
                     "': expected it on the body's x axis (pos=\"x 0 z\") with the body's x "
                     "direction (thrust along the heading through the yaw axis), got pos=\"" +
                     Triple(m->site_pos + 3 * site) + "\"");
  }
  // A stateful actuator's activation index: MuJoCo 2.2 orders them last.
  drone.thrust_act = a - (m->nu - m->na);
  return drone;
}

// "d1: d2; d2: d3 d5" -> neighbour indices.
std::vector<std::vector<int>> ParseNeighbours(const std::string& text,
                                              const std::map<std::string, int>& index,
                                              const CustomFields& fields) {
  const std::string field = "formation/neighbours";
  std::vector<std::vector<int>> neighbours(index.size());
  std::set<int> listed;
  std::stringstream entries(text);
  std::string entry;
  while (std::getline(entries, entry, ';')) {
    if (SplitWords(entry).empty()) continue;
    const auto colon = entry.find(':');
    if (colon == std::string::npos) {
      fields.Fail(field,
                  "expected 'drone: neighbour neighbour ...' entries separated by ';', "
                  "got '" +
                      entry + "'");
    }
    const auto receiver = SplitWords(entry.substr(0, colon));
    if (receiver.size() != 1 || !index.contains(receiver[0])) {
      fields.Fail(field, "unknown drone '" + entry.substr(0, colon) + "' before ':'");
    }
    const int i = index.at(receiver[0]);
    if (!listed.insert(i).second) fields.Fail(field, "drone '" + receiver[0] + "' listed twice");
    for (const std::string& name : SplitWords(entry.substr(colon + 1))) {
      if (!index.contains(name)) {
        fields.Fail(field,
                    "unknown drone '" + name + "' in the neighbours of '" + receiver[0] + "'");
      }
      const int j = index.at(name);
      if (j == i) fields.Fail(field, "drone '" + name + "' lists itself (self-loop)");
      if (std::find(neighbours[i].begin(), neighbours[i].end(), j) != neighbours[i].end()) {
        fields.Fail(field, "duplicate neighbour '" + name + "' of '" + receiver[0] + "'");
      }
      neighbours[i].push_back(j);
    }
  }
  return neighbours;
}

// Drone names in formation/drones order, and each name's index.
struct DroneIndex {
  std::vector<std::string> names;
  std::map<std::string, int> index;
};

// formation/drones, each resolved to its addresses in the model.
DroneIndex ResolveDrones(const mjModel* m, const CustomFields& fields, const std::string& source,
                         std::vector<Drone>& drones) {
  DroneIndex drone_index;
  drone_index.names =
      SplitWords(fields.RequiredText("formation/drones", "the drone body names, e.g. \"d1 d2\""));
  if (drone_index.names.empty()) {
    fields.Fail("formation/drones", "expected at least one drone name");
  }
  for (const std::string& name : drone_index.names) {
    if (!drone_index.index.emplace(name, static_cast<int>(drone_index.index.size())).second) {
      fields.Fail("formation/drones", "drone '" + name + "' listed twice");
    }
    drones.push_back(ResolveDrone(m, name, source));
  }
  return drone_index;
}

// A fleet too large for a <key> gives each drone's initial state in formation/initial/NAME; they
// fill the first key, which the file reserves with <size nkey="1"/>.
void FillKeyFromFields(mjModel* m, const CustomFields& fields, const std::vector<Drone>& drones) {
  const std::string first = "formation/initial/" + drones.front().name;
  if (!fields.Numeric(first)) return;
  if (mj_name2id(m, mjOBJ_KEY, "initial") >= 0) {
    fields.Fail(first, "the file also has a <key name=\"initial\">: give the initial state once");
  }
  if (m->nkey < 1) {
    fields.Fail(first, "expected <size nkey=\"1\"/> to reserve the key these fields fill");
  }
  m->key_time[0] = 0;
  for (const Drone& drone : drones) {
    const auto s = fields.RequiredNumeric(
        "formation/initial/" + drone.name, kInitialStateSize,
        "x y yaw [m, rad], their rates [m/s, rad/s] and the thrust F [N] of drone " + drone.name);
    m->key_qpos[drone.qpos_x] = s[0];
    m->key_qpos[drone.qpos_y] = s[1];
    m->key_qpos[drone.qpos_yaw] = s[2];
    m->key_qvel[drone.dof_x] = s[3];
    m->key_qvel[drone.dof_y] = s[4];
    m->key_qvel[drone.dof_yaw] = s[5];
    m->key_act[drone.thrust_act] = s[6];
  }
}

// The keyframe of the initial state: "initial", else the first key unless <size nkey> left it
// empty.
int InitialKeyframe(const mjModel* m, const std::string& source) {
  const int keyframe = mj_name2id(m, mjOBJ_KEY, "initial");
  if (keyframe >= 0) return keyframe;
  if (m->nkey == 0) {
    throw InputError(source +
                     ": no <keyframe><key name=\"initial\">: expected the initial "
                     "qpos, qvel and act of every drone");
  }
  // <size nkey="..."/> reserves keys that MuJoCo fills with the reference pose at rest.
  const int k = 0;
  bool empty = m->key_time[k] == 0;
  for (int i = 0; i < m->nq && empty; ++i) empty = m->key_qpos[k * m->nq + i] == m->qpos0[i];
  for (int i = 0; i < m->nv && empty; ++i) empty = m->key_qvel[k * m->nv + i] == 0;
  for (int i = 0; i < m->na && empty; ++i) empty = m->key_act[k * m->na + i] == 0;
  if (empty) {
    throw InputError(source +
                     ": no <keyframe><key name=\"initial\">, and the first key is "
                     "empty (every drone at rest at the origin, as <size nkey> "
                     "reserves it): expected the initial qpos, qvel and act of every "
                     "drone");
  }
  return k;
}

// formation/neighbours and formation/informed; every drone reachable from an informed one.
Topology ReadTopology(const CustomFields& fields, const DroneIndex& drones) {
  const std::map<std::string, int>& index = drones.index;
  Topology topology;
  topology.neighbours = ParseNeighbours(
      fields.RequiredText("formation/neighbours", "\"d1: d2; d2: d3 d5; ...\""), index, fields);
  topology.informed.assign(drones.names.size(), false);
  const auto informed = SplitWords(
      fields.RequiredText("formation/informed", "the names of the drones that know xi*"));
  for (const std::string& name : informed) {
    if (!index.contains(name)) fields.Fail("formation/informed", "unknown drone '" + name + "'");
    if (topology.informed[index.at(name)]) {
      fields.Fail("formation/informed", "drone '" + name + "' listed twice");
    }
    topology.informed[index.at(name)] = true;
  }
  if (informed.empty()) {
    fields.Fail("formation/informed", "expected at least one informed drone (h_i = 1)");
  }
  const std::vector<int> cut_off = UnreachableFromInformed(topology);
  if (!cut_off.empty()) {
    std::string list;
    for (int i : cut_off) list += (list.empty() ? "" : ", ") + drones.names[i];
    fields.Fail("formation/neighbours",
                "drones " + list +
                    " cannot be reached from any informed drone, so no protocol "
                    "can bring them to xi*; add an edge towards them");
  }
  return topology;
}

// formation/reserve, formation/informed_backup, formation/reform and formation/events
// (fleet/events.h); the drones active at t = 0 must still all be reached from an informed one.
void ReadEventFields(const CustomFields& fields, const DroneIndex& drones, Fleet& fleet) {
  EventPolicy& policy = fleet.policy;
  const int n = fleet.size();
  policy.initial.assign(n, DroneStatus::kActive);
  const auto names_of = [&](const std::string& field) {
    std::vector<int> list;
    for (const std::string& name : SplitWords(fields.Text(field).value_or(""))) {
      if (!drones.index.contains(name)) fields.Fail(field, "unknown drone '" + name + "'");
      const int i = drones.index.at(name);
      if (std::find(list.begin(), list.end(), i) != list.end()) {
        fields.Fail(field, "drone '" + name + "' listed twice");
      }
      list.push_back(i);
    }
    return list;
  };
  for (int i : names_of("formation/reserve")) policy.initial[i] = DroneStatus::kReserve;
  policy.informed_backup = names_of("formation/informed_backup");
  if (const auto reform = fields.Text("formation/reform"); reform && *reform != "keep") {
    const std::vector<std::string> words = SplitWords(*reform);
    const std::string what = fields.source() + ": custom " + fields.Field("formation/reform");
    if (words.size() != 2) {
      fields.Fail("formation/reform",
                  "expected keep or SHAPE SIZE (e.g. 'polygon 30'), got '" + *reform + "'");
    }
    ShapeSpec shape;
    shape.shape = ParseFleetShape(words[0], what);
    shape.size = ParseNumber(words[1], what + ": SIZE");
    if (!(shape.size > 0)) fields.Fail("formation/reform", "SIZE: expected metres > 0");
    shape.text = words[0] + " " + words[1];
    policy.reform = shape;
  }
  const FleetMode initial = InitialMode(fleet.topology, fleet.offsets, policy);
  if (initial.active_count() == 0) {
    fields.Fail("formation/reserve", "expected at least one drone active at t = 0");
  }
  if (initial.target_lost || !initial.cut_off.empty()) {
    fields.Fail("formation/reserve",
                "with the reserves out of the graph, " +
                    (initial.target_lost
                         ? std::string("no informed drone is active")
                         : "no informed drone reaches " + drones.names[initial.cut_off.front()]) +
                    " at t = 0");
  }
  if (const auto events = fields.Text("formation/events")) {
    fleet.events =
        ParseEventSchedule(*events, drones.names, policy,
                           fields.source() + ": custom " + fields.Field("formation/events"));
  }
}

// The formation itself: the offsets Delta_i and the target velocity xi*. Returns |xi*|.
double ReadFormation(const CustomFields& fields, Fleet& fleet) {
  const int n = fleet.size();
  if (2 * n <= kMaxNumericSize || fields.Numeric("formation/offsets")) {
    const auto offsets = fields.RequiredNumeric("formation/offsets", 2 * n,
                                                "x y of Delta_i per drone, in drone order [m]");
    for (int i = 0; i < n; ++i) fleet.offsets.emplace_back(offsets[2 * i], offsets[2 * i + 1]);
  } else {
    // Too many numbers for one field: one field per drone.
    for (const Drone& drone : fleet.drones) {
      const auto offset = fields.RequiredNumeric(
          "formation/offset/" + drone.name, 2,
          "x y of Delta_i of drone " + drone.name + " [m]; a fleet of more than " +
              std::to_string(kMaxNumericSize / 2) + " drones gives its offsets per drone");
      fleet.offsets.emplace_back(offset[0], offset[1]);
    }
  }

  const double speed = fields.RequiredNumeric("formation/target_speed", 1, "|xi*| [m/s]")[0];
  const double heading =
      fields.RequiredNumeric("formation/target_heading", 1, "heading of xi* [degrees]")[0];
  if (!(speed > 0)) fields.Fail("formation/target_speed", "expected a speed > 0 m/s");
  const double rad = heading * std::numbers::pi / 180.0;
  fleet.target_velocity = speed * Eigen::Vector2d(std::cos(rad), std::sin(rad));
  return speed;
}

// The optional fields (models/README.md), each checked; `speed` is |xi*|, which scales the
// default velocity error that ends a run.
void ReadOptionalFields(const CustomFields& fields, double speed, Fleet& fleet) {
  const std::string& source = fleet.source;
  if (auto gains = fields.Numeric("formation/gains")) {
    fleet.gains = GainsFromValues(*gains, source + ": custom field 'formation/gains'");
  }
  fleet.delay = ParseDelayLaw(fields.Text("formation/delay").value_or(kDefaultDelay),
                              source + ": custom field 'formation/delay'");

  fleet.delay_rate_bound = fields.Scalar("formation/delay_rate_bound", kDefaultDelayRateBound);
  if (!(fleet.delay_rate_bound >= 0 && fleet.delay_rate_bound < 1)) {
    fields.Fail("formation/delay_rate_bound", "expected 0 <= d < 1 (Theorem 1)");
  }
  fleet.sideslip_damping = fields.Scalar("formation/sideslip_damping", kDefaultSideslipDamping);
  if (!(fleet.sideslip_damping >= 0)) {
    fields.Fail("formation/sideslip_damping", "expected a damping >= 0 N s/m");
  }
  fleet.min_speed = fields.Scalar("formation/min_speed", kDefaultMinSpeed);
  if (!(fleet.min_speed > 0)) fields.Fail("formation/min_speed", "expected a speed > 0 m/s");
  fleet.divergence_error = fields.Scalar("formation/divergence_error", kDefaultDivergenceError);
  if (!(fleet.divergence_error > 0)) {
    fields.Fail("formation/divergence_error", "expected a distance > 0 m");
  }

  fleet.divergence_velocity_error =
      fields.Scalar("formation/divergence_velocity_error", kDefaultDivergenceSpeedFactor * speed);
  if (!(fleet.divergence_velocity_error > 0)) {
    fields.Fail("formation/divergence_velocity_error", "expected a speed > 0 m/s");
  }
}

// The network fields (link.h). A loss or jitter law, a self-terms choice or a seed needs a
// broadcast rate: they mean nothing under continuous reading. The broadcast period must be a
// whole number of control steps (a packet is stamped with the step at which it is sent).
void ReadNetworkFields(const CustomFields& fields, double timestep, Fleet& fleet) {
  NetworkSpec& network = fleet.network;
  const std::string prefix = fleet.source + ": custom field '";
  network.broadcast_rate_hz = fields.Scalar("formation/broadcast_rate", 0.0);
  if (!(network.broadcast_rate_hz >= 0)) {
    fields.Fail("formation/broadcast_rate", "expected a rate >= 0 Hz (0: continuous reading)");
  }
  const auto loss = fields.Text("formation/loss");
  const auto jitter = fields.Text("formation/jitter");
  const auto self_terms = fields.Text("formation/self_terms");
  const auto seed = fields.Numeric("formation/network_seed");
  const auto links = fields.Text("formation/links");
  if (loss) network.loss = ParseLossSpec(*loss, prefix + "formation/loss'");
  if (jitter) network.jitter = ParseJitterSpec(*jitter, prefix + "formation/jitter'");
  if (self_terms) {
    if (*self_terms == "local") {
      network.self_terms = NetworkSpec::SelfTerms::kLocal;
    } else if (*self_terms != "delayed") {
      fields.Fail("formation/self_terms",
                  "expected 'delayed' or 'local', got '" + *self_terms + "'");
    }
  }
  if (seed) {
    const double value = fields.Scalar("formation/network_seed", 0.0);
    if (!(value >= 0 && value < 0x1p53 && value == std::floor(value))) {
      fields.Fail("formation/network_seed", "expected a whole number >= 0");
    }
    network.seed = static_cast<std::uint64_t>(value);
  }
  if (!network.sampled()) {
    for (const auto& [name, given] : {std::pair{"formation/loss", loss.has_value()},
                                      {"formation/jitter", jitter.has_value()},
                                      {"formation/self_terms", self_terms.has_value()},
                                      {"formation/network_seed", seed.has_value()},
                                      {"formation/links", links.has_value()}}) {
      if (given) fields.Fail(name, "needs formation/broadcast_rate > 0 (packets)");
    }
    return;
  }
  auto format = [](double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return std::string(buffer);
  };
  const double steps = 1.0 / (network.broadcast_rate_hz * timestep);
  if (!(steps >= 1.0 - 1e-9) || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    fields.Fail("formation/broadcast_rate",
                "expected a rate whose period is a whole number of control steps (timestep " +
                    format(timestep) + " s, so at most " + format(1.0 / timestep) +
                    " Hz, e.g. 20, 50 or 100)");
  }
  if (links) {
    std::vector<std::string> names;
    for (const Drone& drone : fleet.drones) names.push_back(drone.name);
    network.links =
        ParseLinkOverrides(*links, names, fleet.topology.neighbours, prefix + "formation/links'");
    network.links_spec = *links;
  }
}

// m_i and J_i: the joint-space inertia each drone's x slide and yaw hinge see at the keyframe.
void MeasureInertias(const mjModel* m, int keyframe, const std::string& source,
                     std::vector<Drone>& drones) {
  DataPtr data(mj_makeData(m));
  mj_resetDataKeyframe(m, data.get(), keyframe);
  mj_forward(m, data.get());
  for (Drone& drone : drones) {
    drone.mass = data->qM[m->dof_Madr[drone.dof_x]];
    drone.yaw_inertia = data->qM[m->dof_Madr[drone.dof_yaw]];
    if (!(drone.mass > 0) || !(drone.yaw_inertia > 0)) {
      throw InputError(source + ": body '" + drone.name +
                       "': expected a positive mass and yaw inertia");
    }
  }
}

// The value of attribute `key` in the text of one element (between its quotes), if present.
std::optional<std::string> Attribute(const std::string& element, const std::string& key) {
  auto space = [&](size_t p) {
    return p < element.size() && std::isspace(static_cast<unsigned char>(element[p]));
  };
  for (size_t at = element.find(key); at != std::string::npos; at = element.find(key, at + 1)) {
    if (!space(at - 1)) continue;
    size_t p = at + key.size();
    while (space(p)) ++p;
    if (p >= element.size() || element[p] != '=') continue;
    ++p;
    while (space(p)) ++p;
    if (p >= element.size() || (element[p] != '"' && element[p] != '\'')) continue;
    const size_t end = element.find(element[p], p + 1);
    if (end != std::string::npos) return element.substr(p + 1, end - p - 1);
  }
  return std::nullopt;
}

// MuJoCo 2.2 crashes on a <numeric> of more than kMaxNumericSize numbers (it reads them into a
// fixed buffer on the stack before it checks the size): refuse such a field before MuJoCo sees
// it. A plain scan of the text: a regex would recurse per character of a long data attribute.
void CheckNumericSizes(const std::string& xml, const std::string& name) {
  const std::string tag = "<numeric";
  for (size_t at = xml.find(tag); at != std::string::npos; at = xml.find(tag, at + 1)) {
    const size_t after = at + tag.size();
    if (after >= xml.size() || !(std::isspace(static_cast<unsigned char>(xml[after])) ||
                                 xml[after] == '/' || xml[after] == '>')) {
      continue;
    }
    const std::string element = xml.substr(at, xml.find('>', after) - at);
    size_t count = 0;
    if (const auto size = Attribute(element, "size")) {
      const auto words = SplitWords(*size);
      if (!words.empty()) {
        const std::string& digits = words[0];
        const bool whole = digits.find_first_not_of("0123456789") == std::string::npos;
        count = !whole ? 0 : digits.size() > 6 ? kMaxNumericSize + 1 : std::stoul(digits);
      }
    }
    if (const auto data = Attribute(element, "data")) {
      count = std::max(count, SplitWords(*data).size());
    }
    if (count > static_cast<size_t>(kMaxNumericSize)) {
      throw InputError("model file '" + name + "': <custom><numeric name=\"" +
                       Attribute(element, "name").value_or("") + "\"> holds " +
                       std::to_string(count) + " numbers; MuJoCo 2.2 takes at most " +
                       std::to_string(kMaxNumericSize) + " in one field");
    }
  }
}

// MuJoCo 2.2's XML loader keeps the last parsed model in a process-wide global: one load at a
// time, since sweeps and Python threads load fleets concurrently.
std::mutex& LoaderMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

ModelPtr CompileMjcfFile(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw InputError("model file '" + path + "': cannot be read (missing or no access)");
  CheckNumericSizes(std::string(std::istreambuf_iterator<char>(probe), {}), path);
  char error[kErrorLength] = "";
  ModelPtr model;
  {
    std::lock_guard lock(LoaderMutex());
    model.reset(mj_loadXML(path.c_str(), nullptr, error, kErrorLength));
  }
  if (!model) {
    throw InputError("model file '" + path + "': MuJoCo could not compile it: " + error);
  }
  return model;
}

ModelPtr CompileMjcfString(const std::string& xml, const std::string& name) {
  CheckNumericSizes(xml, name);
  // mjVFS holds its file table inline (megabytes): on the heap, not on a thread's stack.
  struct VfsDeleter {
    void operator()(mjVFS* vfs) const {
      mj_deleteVFS(vfs);
      delete vfs;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  auto add = [&](const std::string& file, const std::string& text) {
    if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(text.size())) != 0) {
      throw std::runtime_error("cannot create a virtual file for '" + file + "'");
    }
    const int id = mj_findFileVFS(vfs.get(), file.c_str());
    std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[id]));
  };
  add(name, xml);
  // <include file="drone.xml"/> finds the standard drone without a file beside `name`.
  add(kStandardDroneFile, StandardDroneXml());
  char error[kErrorLength] = "";
  ModelPtr model;
  {
    std::lock_guard lock(LoaderMutex());
    model.reset(mj_loadXML(name.c_str(), vfs.get(), error, kErrorLength));
  }
  if (!model) {
    throw InputError("model file '" + name + "': MuJoCo could not compile it: " + error);
  }
  return model;
}

std::vector<std::string> Fleet::names() const {
  std::vector<std::string> list;
  for (const Drone& drone : drones) list.push_back(drone.name);
  return list;
}

Fleet LoadFleet(const std::string& path) { return FleetFromModel(CompileMjcfFile(path), path); }

Fleet FleetFromModel(ModelPtr model, const std::string& source) {
  const mjModel* m = model.get();
  const CustomFields fields(m, source);
  Fleet fleet;
  fleet.source = source;
  fleet.name = m->names;  // the model name is the first entry of names
  const DroneIndex index = ResolveDrones(m, fields, source, fleet.drones);
  FillKeyFromFields(model.get(), fields, fleet.drones);
  fleet.keyframe = InitialKeyframe(m, source);
  fleet.topology = ReadTopology(fields, index);
  const double speed = ReadFormation(fields, fleet);
  ReadOptionalFields(fields, speed, fleet);
  ReadNetworkFields(fields, model->opt.timestep, fleet);
  ReadEventFields(fields, index, fleet);
  MeasureInertias(m, fleet.keyframe, source, fleet.drones);
  fleet.safety = ReadSafetySpec(m, fields, fleet.drones, fleet.offsets);
  fleet.model = std::move(model);
  return fleet;
}

}  // namespace formation
