#include "fleet/safety_spec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "base/format.h"
#include "base/parse.h"
#include "fleet/model.h"

namespace formation {
namespace {

constexpr double kUprightTolerance = 1e-9;

bool InSubtree(const mjModel* m, int body, int root) {
  for (; body > 0; body = m->body_parentid[body]) {
    if (body == root) return true;
  }
  return false;
}

// The planar radius of an upright world geom, or a message saying why it cannot be an obstacle.
double ObstacleRadius(const mjModel* m, int geom, const std::string& source,
                      const std::string& name) {
  const mjtNum* size = m->geom_size + 3 * geom;
  const int type = m->geom_type[geom];
  if (type == mjGEOM_SPHERE) return size[0];
  // The geom's z axis in the world: the third column of its rotation (world body: its own frame).
  mjtNum mat[9];
  mju_quat2Mat(mat, m->geom_quat + 4 * geom);
  const bool upright = std::abs(mat[8] - 1.0) < kUprightTolerance;
  if (!upright) {
    throw InputError(source + ": custom field 'formation/obstacles': geom '" + name +
                     "': expected it upright (its z axis along the world's)");
  }
  switch (type) {
    case mjGEOM_BOX:
      return std::hypot(size[0], size[1]);
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE:
      return size[0];
    case mjGEOM_ELLIPSOID:
      return std::max(size[0], size[1]);
    default:
      throw InputError(source + ": custom field 'formation/obstacles': geom '" + name +
                       "': expected a sphere, box, cylinder, capsule or ellipsoid");
  }
}

std::vector<Obstacle> ReadObstacles(const mjModel* m, const CustomFields& fields) {
  std::vector<Obstacle> obstacles;
  const auto text = fields.Text("formation/obstacles");
  if (!text) return obstacles;
  for (const std::string& name : SplitWords(*text)) {
    const int geom = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (geom < 0) fields.Fail("formation/obstacles", "geom '" + name + "' not found");
    if (m->geom_bodyid[geom] != 0) {
      fields.Fail("formation/obstacles",
                  "geom '" + name + "': expected a geom of <worldbody> (obstacles do not move)");
    }
    for (const Obstacle& o : obstacles) {
      if (o.name == name) fields.Fail("formation/obstacles", "geom '" + name + "' named twice");
    }
    const mjtNum* pos = m->geom_pos + 3 * geom;
    obstacles.push_back(
        {name, Eigen::Vector2d(pos[0], pos[1]), ObstacleRadius(m, geom, fields.source(), name)});
  }
  return obstacles;
}

double PositiveScalar(const CustomFields& fields, const std::string& name, double fallback,
                      const std::string& expected) {
  const double value = fields.Scalar(name, fallback);
  if (!(value > 0)) fields.Fail(name, "expected " + expected + ", got " + FormatNumber(value));
  return value;
}

bool Choice(const CustomFields& fields, const std::string& name, const std::string& yes,
            const std::string& no, bool fallback) {
  const auto text = fields.Text(name);
  if (!text) return fallback;
  if (*text == yes) return true;
  if (*text == no) return false;
  fields.Fail(name, "expected '" + yes + "' or '" + no + "', got '" + *text + "'");
}

// The smallest thrust-rate bound / m_i over the drones; 0 if some thrust rate is unbounded.
double ActuatorJerk(const mjModel* m, const std::vector<Drone>& drones) {
  double jerk = std::numeric_limits<double>::infinity();
  for (const Drone& drone : drones) {
    const int a = drone.thrust_actuator;
    if (!m->actuator_ctrllimited[a]) return 0;
    const double bound = std::min(std::abs(m->actuator_ctrlrange[2 * a]),
                                  std::abs(m->actuator_ctrlrange[2 * a + 1]));
    jerk = std::min(jerk, bound * std::abs(m->actuator_gear[6 * a]) / drone.mass);
  }
  return drones.empty() ? 0 : jerk;
}

}  // namespace

bool StartsInsideBarrier(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double distance,
                         double rate) {
  const double r = p.norm();
  if (!(r > distance)) return false;
  const Eigen::Vector2d e = p / r;
  const double h = r - distance, h1 = e.dot(v), h2 = (v.squaredNorm() - h1 * h1) / r;
  return h1 + rate * h >= 0 && h2 + 2 * rate * h1 + rate * rate * h >= 0;
}

double SafetySpec::max_radius() const {
  return radius.empty() ? 0 : *std::max_element(radius.begin(), radius.end());
}

double BodyCollisionRadius(const mjModel* m, int body) {
  DataPtr data(mj_makeData(m));
  mj_kinematics(m, data.get());
  return BodyCollisionRadius(m, data.get(), body);
}

double BodyCollisionRadius(const mjModel* m, const mjData* data, int body) {
  const mjtNum* origin = data->xpos + 3 * body;
  double radius = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!InSubtree(m, m->geom_bodyid[g], body)) continue;
    const mjtNum* centre = data->geom_xpos + 3 * g;
    radius = std::max(radius,
                      std::hypot(centre[0] - origin[0], centre[1] - origin[1]) + m->geom_rbound[g]);
  }
  return radius;
}

SafetySpec ReadSafetySpec(const mjModel* m, const CustomFields& fields,
                          const std::vector<Drone>& drones,
                          const std::vector<Eigen::Vector2d>& offsets) {
  const int n = static_cast<int>(drones.size());
  SafetySpec spec;
  if (auto given = fields.Numeric("formation/collision_radius")) {
    if (given->size() != 1 && static_cast<int>(given->size()) != n) {
      fields.Fail("formation/collision_radius",
                  "expected one radius [m] for every drone or one per drone (" + std::to_string(n) +
                      "), got " + std::to_string(given->size()) + " numbers");
    }
    for (double r : *given) {
      if (!(r > 0)) {
        fields.Fail("formation/collision_radius", "expected radii > 0 m, got " + FormatNumber(r));
      }
    }
    spec.radius = given->size() == 1 ? std::vector<double>(n, (*given)[0]) : *given;
  } else {
    DataPtr data(mj_makeData(m));  // one for the fleet: a large model's arena is costly to make
    mj_kinematics(m, data.get());
    for (const Drone& drone : drones) {
      const double r = BodyCollisionRadius(m, data.get(), drone.body);
      if (!(r > 0)) {
        throw InputError(fields.source() + ": body '" + drone.name +
                         "': has no geom to give it a collision radius (or set "
                         "formation/collision_radius)");
      }
      spec.radius.push_back(r);
    }
  }
  spec.margin = fields.Scalar("formation/safety_margin", kDefaultSafetyMargin);
  if (!(spec.margin >= 0)) {
    fields.Fail("formation/safety_margin",
                "expected a distance >= 0 m, got " + FormatNumber(spec.margin));
  }
  spec.obstacles = ReadObstacles(m, fields);
  spec.filter = Choice(fields, "formation/safety_filter", "on", "off", false);
  spec.rate = PositiveScalar(fields, "formation/safety_rate", kDefaultSafetyRate, "a rate > 0 1/s");
  spec.buffer = fields.Scalar("formation/safety_buffer", kDefaultSafetyBuffer);
  if (!(spec.buffer >= 0 && std::isfinite(spec.buffer))) {
    fields.Fail("formation/safety_buffer",
                "expected a distance >= 0 m, got " + FormatNumber(spec.buffer));
  }
  spec.sensing_range =
      PositiveScalar(fields, "formation/sensing_range", kDefaultSensingRange, "a distance > 0 m");
  spec.sensing_delay =
      ParseDelayLaw(fields.Text("formation/sensing_delay").value_or(kDefaultSensingDelay),
                    fields.source() + ": custom field 'formation/sensing_delay'");
  spec.age_accounted = Choice(fields, "formation/safety_age", "accounted", "ignored", true);
  const double actuator_jerk = ActuatorJerk(m, drones);
  if (fields.Numeric("formation/max_jerk")) {
    spec.max_jerk = PositiveScalar(fields, "formation/max_jerk", 0, "a jerk > 0 m/s^3");
  } else if (actuator_jerk > 0) {
    spec.max_jerk = actuator_jerk;
  } else if (spec.filter) {
    fields.Fail("formation/max_jerk",
                "missing: the thrust-rate actuators are unbounded, so the filter needs the jerk "
                "bound j_max [m/s^3] of every drone");
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n && static_cast<int>(offsets.size()) == n; ++j) {
      const double d = (offsets[i] - offsets[j]).norm();
      if (d < spec.Distance(i, j)) {
        fields.Fail("formation/offsets", "drones '" + drones[i].name + "' and '" + drones[j].name +
                                             "' have slots " + FormatNumber(d) +
                                             " m apart, closer than their safety distance " +
                                             FormatNumber(spec.Distance(i, j)) +
                                             " m (collision radii + formation/safety_margin)");
      }
    }
  }
  return spec;
}

}  // namespace formation
