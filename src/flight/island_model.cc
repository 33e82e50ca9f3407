#include "flight/island_model.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

namespace formation {
namespace {

// The fleet's elements that make up drone i (ids in the fleet's model), in the island's order.
struct DroneElements {
  int body = -1;
  std::vector<int> joints;      // the body's joints, in the fleet's order (its kinematics)
  int site = -1;                // the thrust actuator's site
  int actuators[2] = {-1, -1};  // torque, thrust rate: MuJoCo orders stateless ones first
};

DroneElements ElementsOf(const mjModel* m, const Drone& drone) {
  DroneElements e;
  e.body = drone.body;
  for (int k = 0; k < m->body_jntnum[drone.body]; ++k)
    e.joints.push_back(m->body_jntadr[drone.body] + k);
  e.site = m->actuator_trnid[2 * drone.thrust_actuator];
  e.actuators[0] = drone.torque_actuator;
  e.actuators[1] = drone.thrust_actuator;
  return e;
}

// The same elements in an island: body 1, joints 0.., site 0, actuators 0 and 1.
DroneElements IslandElements(int joints) {
  DroneElements e;
  e.body = 1;
  for (int k = 0; k < joints; ++k) e.joints.push_back(k);
  e.site = 0;
  e.actuators[0] = 0;
  e.actuators[1] = 1;
  return e;
}

// Every numeric row an island copies from the fleet, in one fixed order: `row(pointer, width)`.
// Sliding and hinge joints have one qpos and one dof each (the loader checks the types).
void VisitRows(const mjModel* m, const DroneElements& e,
               const std::function<void(const mjtNum*, int)>& row) {
#define FORMATION_ROW(field, index, width) row(m->field + static_cast<long>(index) * (width), width)
  FORMATION_ROW(body_pos, e.body, 3);
  FORMATION_ROW(body_quat, e.body, 4);
  FORMATION_ROW(body_ipos, e.body, 3);
  FORMATION_ROW(body_iquat, e.body, 4);
  FORMATION_ROW(body_mass, e.body, 1);
  FORMATION_ROW(body_subtreemass, e.body, 1);
  FORMATION_ROW(body_inertia, e.body, 3);
  FORMATION_ROW(body_invweight0, e.body, 2);
  for (int j : e.joints) {
    FORMATION_ROW(jnt_solref, j, mjNREF);
    FORMATION_ROW(jnt_solimp, j, mjNIMP);
    FORMATION_ROW(jnt_pos, j, 3);
    FORMATION_ROW(jnt_axis, j, 3);
    FORMATION_ROW(jnt_stiffness, j, 1);
    FORMATION_ROW(jnt_range, j, 2);
    FORMATION_ROW(jnt_margin, j, 1);
    const int q = m->jnt_qposadr[j];
    FORMATION_ROW(qpos0, q, 1);
    FORMATION_ROW(qpos_spring, q, 1);
    const int v = m->jnt_dofadr[j];
    FORMATION_ROW(dof_solref, v, mjNREF);
    FORMATION_ROW(dof_solimp, v, mjNIMP);
    FORMATION_ROW(dof_frictionloss, v, 1);
    FORMATION_ROW(dof_armature, v, 1);
    FORMATION_ROW(dof_damping, v, 1);
    FORMATION_ROW(dof_invweight0, v, 1);
    FORMATION_ROW(dof_M0, v, 1);
  }
  FORMATION_ROW(site_size, e.site, 3);
  FORMATION_ROW(site_pos, e.site, 3);
  FORMATION_ROW(site_quat, e.site, 4);
  for (int a : e.actuators) {
    FORMATION_ROW(actuator_dynprm, a, mjNDYN);
    FORMATION_ROW(actuator_gainprm, a, mjNGAIN);
    FORMATION_ROW(actuator_biasprm, a, mjNBIAS);
    FORMATION_ROW(actuator_ctrlrange, a, 2);
    FORMATION_ROW(actuator_forcerange, a, 2);
    FORMATION_ROW(actuator_actrange, a, 2);
    FORMATION_ROW(actuator_gear, a, 6);
    FORMATION_ROW(actuator_cranklength, a, 1);
    FORMATION_ROW(actuator_acc0, a, 1);
    FORMATION_ROW(actuator_length0, a, 1);
    FORMATION_ROW(actuator_lengthrange, a, 2);
  }
#undef FORMATION_ROW
}

// The flags MuJoCo derives at compile time, which the island must have as the fleet has them.
std::vector<std::pair<const char*, int>> Flags(const mjModel* m, const DroneElements& e) {
  std::vector<std::pair<const char*, int>> flags = {{"body_simple", m->body_simple[e.body]},
                                                    {"body_sameframe", m->body_sameframe[e.body]},
                                                    {"site_sameframe", m->site_sameframe[e.site]}};
  const int joints = static_cast<int>(e.joints.size());
  for (int k = 0; k < joints; ++k) {
    const int j = e.joints[k];
    flags.push_back({"jnt_type", m->jnt_type[j]});
    flags.push_back({"jnt_limited", m->jnt_limited[j]});
    // How many simple dofs follow (MuJoCo treats them as one diagonal block): in the fleet a run
    // of them may go on into the next drone, which changes only how the loop over them is cut.
    flags.push_back({"dof_simplenum", std::min(m->dof_simplenum[m->jnt_dofadr[j]], joints - k)});
  }
  for (int a : e.actuators) {
    flags.push_back({"actuator_trntype", m->actuator_trntype[a]});
    flags.push_back({"actuator_dyntype", m->actuator_dyntype[a]});
    flags.push_back({"actuator_gaintype", m->actuator_gaintype[a]});
    flags.push_back({"actuator_biastype", m->actuator_biastype[a]});
    flags.push_back({"actuator_ctrllimited", m->actuator_ctrllimited[a]});
    flags.push_back({"actuator_forcelimited", m->actuator_forcelimited[a]});
    flags.push_back({"actuator_actlimited", m->actuator_actlimited[a]});
  }
  return flags;
}

std::string Numbers(const mjtNum* v, int n) {
  std::string text;
  char buffer[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", v[i]);  // round-trips every double
    if (i > 0) text += ' ';
    text += buffer;
  }
  return text;
}

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  if (name == nullptr || *name == '\0') return std::string("#").append(std::to_string(id));
  std::string quoted = "'";
  quoted += name;
  quoted += '\'';
  return quoted;
}

const char* Bool(int flag) { return flag ? "true" : "false"; }

// One actuator as a <general> with every compiled attribute of the fleet's.
std::string Actuator(const mjModel* m, int a, const std::string& name,
                     const std::string& transmission) {
  static const char* kDyn[] = {"none", "integrator", "filter", "muscle", "user"};
  static const char* kGain[] = {"fixed", "muscle", "user"};
  static const char* kBias[] = {"none", "affine", "muscle", "user"};
  std::string text =
      "    <general name=\"" + name + "\" " + transmission + " dyntype=\"" +
      kDyn[m->actuator_dyntype[a]] + "\" gaintype=\"" + kGain[m->actuator_gaintype[a]] +
      "\" biastype=\"" + kBias[m->actuator_biastype[a]] + "\"\n             dynprm=\"" +
      Numbers(m->actuator_dynprm + a * mjNDYN, mjNDYN) + "\" gainprm=\"" +
      Numbers(m->actuator_gainprm + a * mjNGAIN, mjNGAIN) + "\" biasprm=\"" +
      Numbers(m->actuator_biasprm + a * mjNBIAS, mjNBIAS) + "\" gear=\"" +
      Numbers(m->actuator_gear + 6 * a, 6) + "\"\n             ctrllimited=\"" +
      Bool(m->actuator_ctrllimited[a]) + "\" forcelimited=\"" + Bool(m->actuator_forcelimited[a]) +
      "\" actlimited=\"" + Bool(m->actuator_actlimited[a]) + "\"";
  // A range is checked (lo < hi) only where it is used.
  if (m->actuator_ctrllimited[a]) {
    text += " ctrlrange=\"" + Numbers(m->actuator_ctrlrange + 2 * a, 2) + "\"";
  }
  if (m->actuator_forcelimited[a]) {
    text += " forcerange=\"" + Numbers(m->actuator_forcerange + 2 * a, 2) + "\"";
  }
  if (m->actuator_actlimited[a]) {
    text += " actrange=\"" + Numbers(m->actuator_actrange + 2 * a, 2) + "\"";
  }
  return text + "/>\n";
}

std::string Mjcf(const mjModel* m, const DroneElements& e) {
  const int b = e.body;
  std::string xml =
      "<mujoco model=\"island\">\n"
      "  <compiler angle=\"radian\" autolimits=\"false\"/>\n"
      // No contacts, no constraints: the smallest arena that steps one drone.
      "  <size njmax=\"1\" nconmax=\"1\"/>\n"
      "  <worldbody>\n"
      "    <body name=\"drone\" pos=\"" +
      Numbers(m->body_pos + 3 * b, 3) + "\" quat=\"" + Numbers(m->body_quat + 4 * b, 4) +
      "\">\n"
      "      <inertial pos=\"" +
      Numbers(m->body_ipos + 3 * b, 3) + "\" quat=\"" + Numbers(m->body_iquat + 4 * b, 4) +
      "\" mass=\"" + Numbers(m->body_mass + b, 1) + "\" diaginertia=\"" +
      Numbers(m->body_inertia + 3 * b, 3) + "\"/>\n";
  for (size_t k = 0; k < e.joints.size(); ++k) {
    const int j = e.joints[k];
    xml += "      <joint name=\"j" + std::to_string(k) + "\" type=\"" +
           (m->jnt_type[j] == mjJNT_SLIDE ? "slide" : "hinge") + "\" pos=\"" +
           Numbers(m->jnt_pos + 3 * j, 3) + "\" axis=\"" + Numbers(m->jnt_axis + 3 * j, 3) +
           "\" armature=\"" + Numbers(m->dof_armature + m->jnt_dofadr[j], 1) +
           "\" limited=\"false\"/>\n";
  }
  xml += "      <site name=\"thrust\" pos=\"" + Numbers(m->site_pos + 3 * e.site, 3) +
         "\" quat=\"" + Numbers(m->site_quat + 4 * e.site, 4) +
         "\"/>\n"
         "    </body>\n"
         "  </worldbody>\n"
         "  <actuator>\n";
  const int yaw = m->actuator_trnid[2 * e.actuators[0]];
  int yaw_index = 0;
  while (e.joints[yaw_index] != yaw) ++yaw_index;
  xml += Actuator(m, e.actuators[0], "torque", "joint=\"j" + std::to_string(yaw_index) + "\"");
  xml += Actuator(m, e.actuators[1], "thrust_rate", "site=\"thrust\"");
  return xml + "  </actuator>\n</mujoco>\n";
}

// The fleet's numbers of drone elements `e` as bytes: drones with equal bytes share a model.
std::string RowBytes(const mjModel* m, const DroneElements& e) {
  std::string bytes;
  VisitRows(m, e, [&](const mjtNum* v, int n) {
    bytes.append(reinterpret_cast<const char*>(v), sizeof(mjtNum) * n);
  });
  return bytes;
}

ModelPtr CompileIsland(const Fleet& fleet, const DroneElements& from, const std::string& xml) {
  const mjModel* m = fleet.model.get();
  ModelPtr island = CompileMjcfString(xml, "island of " + fleet.source);
  const DroneElements to = IslandElements(static_cast<int>(from.joints.size()));
  std::vector<std::pair<const mjtNum*, int>> source;
  std::vector<mjtNum*> target;
  VisitRows(m, from, [&](const mjtNum* v, int n) { source.emplace_back(v, n); });
  VisitRows(island.get(), to,
            [&](const mjtNum* v, int) { target.push_back(const_cast<mjtNum*>(v)); });
  for (size_t r = 0; r < source.size(); ++r) {
    std::memcpy(target[r], source[r].first, sizeof(mjtNum) * source[r].second);
  }
  island->opt = m->opt;
  const auto want = Flags(m, from);
  const auto got = Flags(island.get(), to);
  for (size_t f = 0; f < want.size(); ++f) {
    if (want[f].second != got[f].second) {
      throw std::logic_error(fleet.source + ": the island of body " +
                             Name(m, mjOBJ_BODY, from.body) + " compiled with " + want[f].first +
                             " = " + std::to_string(got[f].second) + ", the fleet has " +
                             std::to_string(want[f].second));
    }
  }
  return island;
}

}  // namespace

std::optional<std::string> IslandObstacle(const Fleet& fleet) {
  const mjModel* m = fleet.model.get();
  if (m->neq > 0) {
    return "the equality constraint " + Name(m, mjOBJ_EQUALITY, 0) + " couples bodies";
  }
  if (m->ntendon > 0) return "the tendon " + Name(m, mjOBJ_TENDON, 0) + " couples bodies";
  if (m->opt.density > 0 || m->opt.viscosity > 0) {
    return "fluid forces (<option density|viscosity> > 0) act on the geoms an island leaves out";
  }
  std::map<int, int> drone_of_body;
  std::set<int> drone_actuators;
  for (int i = 0; i < fleet.size(); ++i) {
    drone_of_body[fleet.drones[i].body] = i;
    drone_actuators.insert({fleet.drones[i].torque_actuator, fleet.drones[i].thrust_actuator});
  }
  if (!(m->opt.disableflags & mjDSBL_CONTACT)) {
    if (m->npair > 0) return "the contact pair " + Name(m, mjOBJ_PAIR, 0) + " couples bodies";
    for (int g = 0; g < m->ngeom; ++g) {
      const auto drone = drone_of_body.find(m->geom_bodyid[g]);
      if (drone != drone_of_body.end() && (m->geom_contype[g] || m->geom_conaffinity[g])) {
        return "contacts are on and geom " + Name(m, mjOBJ_GEOM, g) + " of drone '" +
               fleet.drones[drone->second].name + "' can collide (contype or conaffinity)";
      }
    }
  }
  for (int b = 1; b < m->nbody; ++b) {
    if (drone_of_body.contains(b)) continue;
    const auto root = drone_of_body.find(m->body_rootid[b]);
    if (root != drone_of_body.end()) {
      return "drone '" + fleet.drones[root->second].name + "' carries the body " +
             Name(m, mjOBJ_BODY, b) + " (an island is one body)";
    }
    if (m->body_weldid[b] != 0) {
      return "the body " + Name(m, mjOBJ_BODY, b) + " moves and is no drone";
    }
  }
  for (int a = 0; a < m->nu; ++a) {
    if (!drone_actuators.contains(a)) {
      return "the actuator " + Name(m, mjOBJ_ACTUATOR, a) + " drives no drone";
    }
  }
  return std::nullopt;
}

std::string IslandMjcf(const Fleet& fleet, int i) {
  return Mjcf(fleet.model.get(), ElementsOf(fleet.model.get(), fleet.drones.at(i)));
}

IslandModels DeriveIslandModels(const Fleet& fleet) {
  if (const auto obstacle = IslandObstacle(fleet)) {
    throw std::invalid_argument(fleet.source + ": cannot fly as islands: " + *obstacle);
  }
  const mjModel* m = fleet.model.get();
  IslandModels islands;
  std::map<std::string, int> model_of_key;
  for (const Drone& drone : fleet.drones) {
    const DroneElements from = ElementsOf(m, drone);
    const std::string xml = Mjcf(m, from);
    const std::string key = xml + RowBytes(m, from);
    auto [it, added] = model_of_key.emplace(key, static_cast<int>(islands.models.size()));
    if (added) islands.models.push_back(CompileIsland(fleet, from, xml));
    islands.model_of.push_back(it->second);

    Drone local = drone;
    local.body = 1;
    for (size_t k = 0; k < from.joints.size(); ++k) {
      const int q = m->jnt_qposadr[from.joints[k]];
      const int v = m->jnt_dofadr[from.joints[k]];
      const int index = static_cast<int>(k);
      if (q == drone.qpos_x) local.qpos_x = index;
      if (q == drone.qpos_y) local.qpos_y = index;
      if (q == drone.qpos_yaw) local.qpos_yaw = index;
      if (v == drone.dof_x) local.dof_x = index;
      if (v == drone.dof_y) local.dof_y = index;
      if (v == drone.dof_yaw) local.dof_yaw = index;
    }
    local.torque_actuator = 0;
    local.thrust_actuator = 1;
    local.thrust_act = 0;
    islands.drones.push_back(local);
  }
  return islands;
}

}  // namespace formation
