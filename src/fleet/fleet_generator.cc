#include "fleet/fleet_generator.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "base/atomic_file.h"
#include "base/errors.h"
#include "base/parse.h"
#include "base/split_mix64.h"
#include "fleet/model.h"
#include "fleet/slot_assignment.h"
#include "fleet/standard_drone.h"
#include "network/network.h"

namespace formation {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// The paper's initial table spans these (models/pentagon5.xml).
constexpr double kMinInitialSpeed = 75, kMaxInitialSpeed = 100;     // m/s
constexpr double kMinInitialHeading = 10, kMaxInitialHeading = 75;  // degrees
constexpr double kMaxMagnitude = 1e6;  // m or m/s: beyond this a number is a typo

std::string Num(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  std::string text = buffer;
  return text == "-0" ? "0" : text;
}

// Colours: the pentagon's five, then evenly spread hues.
std::string Rgba(int i) {
  static const char* kFirst[] = {"0.90 0.20 0.20", "0.95 0.60 0.10", "0.20 0.75 0.25",
                                 "0.20 0.45 0.95", "0.70 0.30 0.85"};
  if (i < 5) return std::string(kFirst[i]) + " 1";
  const double h = std::fmod(i * 0.6180339887498949, 1.0) * 6.0;
  const double x = 1.0 - std::abs(std::fmod(h, 2.0) - 1.0);
  const double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  const int sector = std::min(5, static_cast<int>(h));
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f %.2f %.2f 1", 0.15 + 0.75 * rgb[sector][0],
                0.15 + 0.75 * rgb[sector][1], 0.15 + 0.75 * rgb[sector][2]);
  return buffer;
}

// Text for an XML comment, which may not contain "--".
std::string XmlComment(std::string text) {
  for (size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) {
    text.replace(at, 2, "- -");
  }
  if (!text.empty() && text.back() == '-') text += ' ';
  // Wrapped at 100 columns, continuation lines indented under the text.
  std::string wrapped, line;
  for (const std::string& word : SplitWords(text)) {
    if (!line.empty() && line.size() + 1 + word.size() > 95) {
      wrapped += line + "\n    ";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return wrapped + line;
}

// Draws of one position before the spread is called too small for the fleet.
constexpr int kMaxPlacementAttempts = 1000;
// Random sequential placement of discs jams near 55 % of the plane; refuse well before.
constexpr double kMaxScatterDensity = 0.3;

[[noreturn]] void Fail(const std::string& what, const std::string& why) {
  throw InputError(what + ": " + why);
}

// The smallest spread at which n discs of diameter `apart` fill kMaxScatterDensity of the square.
double LeastSpread(int n, double apart) {
  return 0.5 * std::sqrt(n * std::numbers::pi * apart * apart / 4 / kMaxScatterDensity);
}

[[noreturn]] void FailSpread(const GeneratorOptions& o, double apart) {
  char least[32];
  std::snprintf(least, sizeof least, "%.0f", std::ceil(LeastSpread(o.n, apart)));
  Fail("--spread", Num(o.spread) + " m is too small for " + std::to_string(o.n) +
                       " drones started at least their safety distance " + Num(apart) +
                       " m apart and closing no faster than the safety filter's rate allows "
                       "(fleet/safety_spec.h, StartsInsideBarrier): use --spread " +
                       least + " or more");
}

void CheckFinite(double value, double lo, bool lo_open, const std::string& what,
                 const std::string& expected) {
  const bool above = lo_open ? value > lo : value >= lo;
  if (!std::isfinite(value) || !above || std::abs(value) > kMaxMagnitude) {
    std::ostringstream text;
    text << value;
    Fail(what, "expected " + expected + ", got " + text.str());
  }
}

void AddNeighbour(std::vector<int>& heard, int i, int j) {
  if (j != i && std::find(heard.begin(), heard.end(), j) == heard.end()) heard.push_back(j);
}

Topology MakeTopology(const GeneratorOptions& o, const std::vector<Eigen::Vector2d>& offsets) {
  const int n = o.n;
  Topology topology;
  topology.neighbours.assign(n, {});
  for (int i = 0; i < n; ++i) {
    std::vector<int>& heard = topology.neighbours[i];
    switch (o.topology.kind) {
      case GeneratedTopology::Kind::kRing:
        AddNeighbour(heard, i, (i + n - 1) % n);
        break;
      case GeneratedTopology::Kind::kBidirectionalRing:
        AddNeighbour(heard, i, (i + n - 1) % n);
        AddNeighbour(heard, i, (i + 1) % n);
        break;
      case GeneratedTopology::Kind::kKnn: {
        std::vector<int> others;
        for (int j = 0; j < n; ++j) {
          if (j != i) others.push_back(j);
        }
        std::stable_sort(others.begin(), others.end(), [&](int a, int b) {
          return (offsets[a] - offsets[i]).squaredNorm() < (offsets[b] - offsets[i]).squaredNorm();
        });
        for (int k = 0; k < o.topology.k; ++k) AddNeighbour(heard, i, others[k]);
        std::sort(heard.begin(), heard.end());
        break;
      }
      case GeneratedTopology::Kind::kStar:
        if (i == 0) {
          for (int j = 1; j < n; ++j) AddNeighbour(heard, i, j);
        } else {
          AddNeighbour(heard, i, 0);
        }
        break;
    }
  }
  for (int c = 0; c < o.chords; ++c) {
    const int r = static_cast<int>((static_cast<long>(c) * n) / o.chords);
    AddNeighbour(topology.neighbours[r], r, (r + n / 2) % n);
  }
  topology.informed.assign(n, false);
  for (int number : o.informed) topology.informed[number - 1] = true;
  return topology;
}

std::string DefaultModelName(const GeneratorOptions& o) {
  return ToString(o.shape) + std::to_string(o.n);
}

}  // namespace

std::string XmlAttribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string DroneBodyXml(const DroneSpec& d, double altitude) {
  const std::string& n = d.name;
  std::string hull = "      <geom class=\"hull\" material=\"" + n + "\"";
  if (d.hull_mass) hull += " mass=\"" + Num(*d.hull_mass) + "\"";
  // Two of the box's three sizes: MuJoCo keeps the class's height for the third.
  if (d.hull_half_width) {
    hull += " size=\"" + Num(*d.hull_half_width) + " " + Num(*d.hull_half_width) + "\"";
  }
  hull += "/>\n";
  std::string xml = "    <body name=\"" + n + "\" pos=\"0 0 " + Num(altitude) +
                    "\" childclass=\"drone\">\n"
                    "      <joint name=\"" +
                    n +
                    "_x\" class=\"slide_x\"/>\n"
                    "      <joint name=\"" +
                    n +
                    "_y\" class=\"slide_y\"/>\n"
                    "      <joint name=\"" +
                    n + "_yaw\" class=\"yaw\"/>\n" + hull + "      <geom class=\"nose\"/>\n";
  const char* corners[] = {"1.2 1.2", "-1.2 1.2", "-1.2 -1.2", "1.2 -1.2"};
  for (const char* c : corners) {
    xml += std::string("      <geom class=\"arm\" fromto=\"0 0 0 ") + c + " 0\"/>\n";
  }
  for (const char* c : corners) {
    xml += std::string("      <geom class=\"rotor\" pos=\"") + c + " 0.08\" material=\"" + n +
           "\"/>\n";
  }
  xml += "      <site name=\"" + n + "_thrust\" class=\"thrust\"/>\n    </body>\n";
  return xml;
}

namespace {

// The sections of a fleet file, in file order (FleetXml).

// MuJoCo 2.2 reads at most kMaxKeyValues numbers into a <key>: a larger fleet reserves the key
// and gives each drone's part of it in formation/initial/NAME (model.h).
bool KeyInFields(const FleetSpec& spec) {
  return 3 * static_cast<int>(spec.drones.size()) > kMaxKeyValues;
}

std::string HeaderXml(const FleetSpec& spec) {
  std::string comment = spec.comment;
  if (!spec.command.empty()) {
    comment +=
        (comment.empty() ? "" : " ") +
        std::string(
            "The exact command that wrote this file is the custom text generator/command below (an "
            "XML comment cannot hold its double dashes).");
  }
  std::string xml;
  if (!comment.empty()) xml += "<!-- " + XmlComment(comment) + " -->\n";
  xml += "<mujoco model=\"" + spec.model_name + "\">\n";
  xml += R"(  <compiler angle="radian" autolimits="true"/>
)";
  if (KeyInFields(spec)) {
    xml += "  <!-- The initial key, filled from formation/initial/* by the loader. -->\n";
    xml += "  <size nkey=\"1\"/>\n";
  }
  xml += R"(  <!-- Planar flight at a fixed altitude: no gravity, no contacts. -->
  <option timestep="0.001" gravity="0 0 0" integrator="Euler">
    <flag contact="disable"/>
  </option>

  <visual>
    <global offwidth="1920" offheight="1080" fovy="45"/>
    <quality shadowsize="2048"/>
    <map znear="0.5" zfar="5000" haze="0.2"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
    <rgba haze="0.75 0.82 0.9 1"/>
  </visual>

)";
  return xml;
}

// The ground's and the sky's textures and one material per drone, then the standard drone.
std::string AssetXml(const FleetSpec& spec) {
  std::string xml = R"(  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.52 0.58 0.52" rgb2="0.44 0.50 0.44" mark="edge" markrgb="0.35 0.4 0.35"/>
    <material name="ground" texture="grid" texrepeat="250 250" reflectance="0"/>
    <texture name="sky" type="skybox" builtin="gradient" width="256" height="256"
             rgb1="0.75 0.85 0.95" rgb2="0.35 0.5 0.75"/>
)";
  for (size_t i = 0; i < spec.drones.size(); ++i) {
    xml += "    <material name=\"" + spec.drones[i].name + "\" rgba=\"" +
           Rgba(static_cast<int>(i)) + "\" specular=\"0.3\"/>\n";
  }
  xml += "  </asset>\n\n";
  xml += "  <!-- The standard drone's classes and materials (models/README.md). -->\n";
  xml += std::string("  <include file=\"") + kStandardDroneFile + "\"/>\n";
  return xml;
}

std::string CustomXml(const FleetSpec& spec) {
  const int n = static_cast<int>(spec.drones.size());
  std::string names, neighbours, informed, offsets;
  for (int i = 0; i < n; ++i) {
    const DroneSpec& d = spec.drones[i];
    names += (i ? " " : "") + d.name;
    offsets += (i ? "  " : "") + Num(d.offset.x()) + " " + Num(d.offset.y());
    if (!spec.topology.neighbours[i].empty()) {
      neighbours += std::string(neighbours.empty() ? "" : "; ") + d.name + ":";
      for (int j : spec.topology.neighbours[i]) neighbours += " " + spec.drones[j].name;
    }
    if (spec.topology.informed[i]) informed += (informed.empty() ? "" : " ") + d.name;
  }
  auto numeric = [](const std::string& name, int size, const std::string& data) {
    return "    <numeric name=\"formation/" + name + "\" size=\"" + std::to_string(size) +
           "\" data=\"" + data + "\"/>\n";
  };
  const Gains& k = spec.gains;
  std::string xml = "\n  <custom>\n";
  xml += "    <text name=\"formation/drones\" data=\"" + names + "\"/>\n";
  xml += "    <!-- N_i: whom each drone hears. -->\n";
  xml += "    <text name=\"formation/neighbours\" data=\"" + neighbours + "\"/>\n";
  xml += "    <text name=\"formation/informed\" data=\"" + informed + "\"/>\n";
  if (2 * n <= kMaxNumericSize) {
    xml += numeric("offsets", 2 * n, offsets);
  } else {
    xml += "    <!-- Delta_i per drone: MuJoCo 2.2 holds at most " +
           std::to_string(kMaxNumericSize) + " numbers in one field. -->\n";
    for (const DroneSpec& d : spec.drones) {
      xml += numeric("offset/" + d.name, 2, Num(d.offset.x()) + " " + Num(d.offset.y()));
    }
  }
  xml += numeric("target_speed", 1, Num(spec.target_speed));
  xml += numeric("target_heading", 1, Num(spec.target_heading_deg));
  xml += numeric("gains", 4, Num(k.k1) + " " + Num(k.k2) + " " + Num(k.k3) + " " + Num(k.k4));
  xml += "    <text name=\"formation/delay\" data=\"" + XmlAttribute(spec.delay) + "\"/>\n";
  xml += numeric("delay_rate_bound", 1, Num(spec.delay_rate_bound));
  xml += numeric("sideslip_damping", 1, Num(spec.sideslip_damping));
  if (KeyInFields(spec)) {
    xml += "    <!-- Initial state per drone: x y heading, vx vy omega, thrust (the key). -->\n";
    for (const DroneSpec& d : spec.drones) {
      const double theta = d.heading_deg * kDegree;
      xml += numeric("initial/" + d.name, kInitialStateSize,
                     Num(d.position.x()) + " " + Num(d.position.y()) + " " + Num(theta) + " " +
                         Num(d.speed * std::cos(theta)) + " " + Num(d.speed * std::sin(theta)) +
                         " 0 0");
    }
  }
  if (spec.safety_filter) {
    xml += "    <!-- The barrier filter that keeps the drones apart (flight/safety.h). -->\n";
    xml += std::string("    <text name=\"formation/safety_filter\" data=\"") +
           (*spec.safety_filter ? "on" : "off") + "\"/>\n";
  }
  const std::pair<const char*, const std::string*> event_fields[] = {
      {"formation/reserve", &spec.reserve},
      {"formation/informed_backup", &spec.informed_backup},
      {"formation/reform", &spec.reform},
      {"formation/events", &spec.events}};
  bool any_event_field = false;
  for (const auto& [name, value] : event_fields) {
    if (value->empty()) continue;
    if (!any_event_field) xml += "    <!-- The fleet in flight: docs/events.md. -->\n";
    any_event_field = true;
    xml += std::string("    <text name=\"") + name + "\" data=\"" + XmlAttribute(*value) + "\"/>\n";
  }
  if (!spec.command.empty()) {
    xml += "    <!-- The command that wrote this file. -->\n";
    xml += "    <text name=\"generator/command\" data=\"" + XmlAttribute(spec.command) + "\"/>\n";
  }
  xml += "  </custom>\n\n";
  return xml;
}

// The light, a ground under a minute of flight at the target velocity (and then some), and the
// drones' bodies.
std::string WorldbodyXml(const FleetSpec& spec) {
  const double n = static_cast<double>(spec.drones.size());
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  for (const DroneSpec& d : spec.drones) start += d.position / n;
  const double psi = spec.target_heading_deg * kDegree;
  const Eigen::Vector2d travel =
      60 * spec.target_speed * Eigen::Vector2d(std::cos(psi), std::sin(psi));
  const Eigen::Vector2d ground = start + travel / 2;
  const double ground_size = std::max(3000.0, 0.5 * travel.norm() + 1500.0);
  std::string xml = "  <worldbody>\n";
  xml +=
      R"(    <light name="sun" directional="true" pos="0 0 100" dir="-0.3 -0.2 -1" castshadow="true"/>
)";
  xml += "    <geom name=\"ground\" type=\"plane\" pos=\"" + Num(std::round(ground.x())) + " " +
         Num(std::round(ground.y())) + " 0\" size=\"" + Num(std::round(ground_size)) + " " +
         Num(std::round(ground_size)) + " 1\" material=\"ground\"\n";
  xml += "          contype=\"0\" conaffinity=\"0\"/>\n";
  xml += "    <!-- Drones fly at " + Num(spec.altitude) +
         " m; the slide joints carry x, y from the keyframe. -->\n";
  for (const DroneSpec& d : spec.drones) xml += DroneBodyXml(d, spec.altitude);
  xml += "  </worldbody>\n\n";
  return xml;
}

std::string ActuatorXml(const FleetSpec& spec) {
  std::string xml = "  <actuator>\n";
  xml +=
      "    <!-- MuJoCo wants stateless actuators (torques) before stateful ones (thrust rates). "
      "-->\n";
  for (const DroneSpec& d : spec.drones) {
    xml += "    <motor name=\"" + d.name + "_torque\" class=\"torque\" joint=\"" + d.name +
           "_yaw\"/>\n";
  }
  for (const DroneSpec& d : spec.drones) {
    xml += "    <general name=\"" + d.name + "_thrust_rate\" class=\"thrust_rate\" site=\"" +
           d.name + "_thrust\"/>\n";
  }
  xml += "  </actuator>\n";
  return xml;
}

// Positions, world velocity from speed and heading, zero thrust; none if the key is in fields.
std::string KeyframeXml(const FleetSpec& spec) {
  if (KeyInFields(spec)) return "";
  std::string qpos, qvel, act;
  for (size_t i = 0; i < spec.drones.size(); ++i) {
    const DroneSpec& d = spec.drones[i];
    const std::string sep = i ? " " : "";
    const double theta = d.heading_deg * kDegree;
    qpos += sep + Num(d.position.x()) + " " + Num(d.position.y()) + " " + Num(theta);
    qvel += sep + Num(d.speed * std::cos(theta)) + " " + Num(d.speed * std::sin(theta)) + " 0";
    act += sep + "0";
  }
  std::string xml = "\n  <keyframe>\n";
  xml += "    <!-- Positions [m], speed along heading [m/s], heading; F = omega = 0. -->\n";
  xml += "    <key name=\"initial\"\n         qpos=\"" + qpos + "\"\n         qvel=\"" + qvel +
         "\"\n         act=\"" + act + "\"/>\n";
  xml += "  </keyframe>\n";
  return xml;
}

}  // namespace

std::string FleetXml(const FleetSpec& spec) {
  return HeaderXml(spec) + AssetXml(spec) + CustomXml(spec) + WorldbodyXml(spec) +
         ActuatorXml(spec) + KeyframeXml(spec) + "</mujoco>\n";
}

namespace {

std::string StandardDronePathBeside(const std::string& fleet_path) {
  return (std::filesystem::path(fleet_path).parent_path() / kStandardDroneFile).string();
}

}  // namespace

namespace {

// Whether drone.xml beside `fleet_path` must be written (false: an identical one is there).
// Throws InputError naming `what` when a different one is there.
bool StandardDroneMissingBeside(const std::string& fleet_path, const std::string& what) {
  const std::string path = StandardDronePathBeside(fleet_path);
  std::ifstream existing(path, std::ios::binary);
  if (!existing) return true;
  std::ostringstream text;
  text << existing.rdbuf();
  if (text.str() != StandardDroneXml()) {
    Fail(what, path +
                   " exists and is not the standard drone (models/drone.xml), which the fleet "
                   "includes; write the fleet into another folder or remove that file");
  }
  return false;
}

}  // namespace

void WriteStandardDroneBeside(const std::string& fleet_path, const std::string& what) {
  if (StandardDroneMissingBeside(fleet_path, what)) {
    WriteFileAtomically(StandardDronePathBeside(fleet_path), StandardDroneXml(), what);
  }
}

void WriteFleetWithStandardDrone(const std::string& fleet_path, const std::string& xml,
                                 const std::string& what) {
  const bool drone_missing = StandardDroneMissingBeside(fleet_path, what);
  const std::string drone_path = StandardDronePathBeside(fleet_path);
  const std::string created = FirstMissingFolder(fleet_path);
  std::string fleet_temporary, drone_temporary;
  bool drone_written = false;
  try {
    // Both files whole first; then the drone, which the fleet needs, and the fleet last.
    fleet_temporary = WriteTemporaryFile(fleet_path, xml, what);
    if (drone_missing) drone_temporary = WriteTemporaryFile(drone_path, StandardDroneXml(), what);
    if (drone_missing) {
      CommitTemporaryFile(drone_temporary, drone_path, what);
      drone_temporary.clear();
      drone_written = true;
    }
    CommitTemporaryFile(fleet_temporary, fleet_path, what);
  } catch (...) {
    std::error_code ignored;
    for (const std::string& temporary : {fleet_temporary, drone_temporary}) {
      if (!temporary.empty()) std::filesystem::remove(temporary, ignored);
    }
    if (drone_written) std::filesystem::remove(drone_path, ignored);
    RemoveCreatedFolders(fleet_path, created);
    throw;
  }
}

FleetShape ParseFleetShape(const std::string& text, const std::string& what) {
  if (text == "polygon") return FleetShape::kPolygon;
  if (text == "line") return FleetShape::kLine;
  if (text == "v") return FleetShape::kV;
  if (text == "grid") return FleetShape::kGrid;
  Fail(what, "unknown shape '" + text + "'; expected polygon, line, v or grid");
}

StartAssignment ParseStartAssignment(const std::string& text, const std::string& what) {
  if (text == "index") return StartAssignment::kIndex;
  if (text == "optimal") return StartAssignment::kOptimal;
  Fail(what, "unknown assignment '" + text + "'; expected index or optimal");
}

GeneratedTopology ParseGeneratedTopology(const std::string& text, const std::string& what) {
  GeneratedTopology topology;
  if (text == "ring") return topology;
  if (text == "bidirectional-ring") {
    topology.kind = GeneratedTopology::Kind::kBidirectionalRing;
    return topology;
  }
  if (text == "star") {
    topology.kind = GeneratedTopology::Kind::kStar;
    return topology;
  }
  if (text.rfind("knn:", 0) == 0) {
    const std::string k = text.substr(4);
    if (k.empty() || k.size() > 9 ||
        !std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      Fail(what, "expected knn:K with K a whole number, got '" + text + "'");
    }
    topology.kind = GeneratedTopology::Kind::kKnn;
    topology.k = std::stoi(k);
    return topology;
  }
  Fail(what, "unknown topology '" + text + "'; expected ring, bidirectional-ring, knn:K or star");
}

std::vector<int> ParseDroneNumbers(const std::string& text, const std::string& what) {
  std::vector<int> numbers;
  for (double value : ParseNumberList(text, ',', what + " '" + text + "'")) {
    if (value != std::floor(value) || std::abs(value) > 1e9) {
      Fail(what, "expected whole drone numbers separated by ',', got '" + text + "'");
    }
    numbers.push_back(static_cast<int>(value));
  }
  return numbers;
}

std::string ToString(StartAssignment assign) {
  return assign == StartAssignment::kOptimal ? "optimal" : "index";
}

std::string ToString(FleetShape shape) {
  switch (shape) {
    case FleetShape::kPolygon:
      return "polygon";
    case FleetShape::kLine:
      return "line";
    case FleetShape::kV:
      return "v";
    case FleetShape::kGrid:
      return "grid";
  }
  return "?";
}

std::string ToString(const GeneratedTopology& topology) {
  switch (topology.kind) {
    case GeneratedTopology::Kind::kRing:
      return "ring";
    case GeneratedTopology::Kind::kBidirectionalRing:
      return "bidirectional-ring";
    case GeneratedTopology::Kind::kKnn:
      return "knn:" + std::to_string(topology.k);
    case GeneratedTopology::Kind::kStar:
      return "star";
  }
  return "?";
}

void ValidateGeneratorOptions(const GeneratorOptions& o) {
  if (o.n < kMinGeneratedDrones || o.n > kMaxGeneratedDrones) {
    Fail("--n", "expected between " + std::to_string(kMinGeneratedDrones) + " and " +
                    std::to_string(kMaxGeneratedDrones) + " drones, got " + std::to_string(o.n));
  }
  CheckFinite(o.radius, 0, true, "--radius", "a finite size > 0 m");
  CheckFinite(o.spread, 0, false, "--spread", "a finite half-width >= 0 m");
  CheckFinite(o.target_speed, 0, true, "--target-speed", "a finite speed > 0 m/s");
  CheckFinite(o.target_heading_deg, -kMaxMagnitude, false, "--target-heading",
              "a finite heading in degrees");
  CheckFinite(o.start.x(), -kMaxMagnitude, false, "--start", "finite coordinates [m]");
  CheckFinite(o.start.y(), -kMaxMagnitude, false, "--start", "finite coordinates [m]");
  if (o.topology.kind == GeneratedTopology::Kind::kKnn &&
      (o.topology.k < 1 || o.topology.k > o.n - 1)) {
    Fail("--topology", "knn:K needs 1 <= K <= n - 1 = " + std::to_string(o.n - 1) +
                           ", got K = " + std::to_string(o.topology.k));
  }
  if (o.chords < 0 || o.chords > o.n) {
    Fail("--chords",
         "expected 0 to n = " + std::to_string(o.n) + " chords, got " + std::to_string(o.chords));
  }
  if (o.informed.empty()) Fail("--informed", "expected at least one drone number");
  std::set<int> seen;
  for (int number : o.informed) {
    if (number < 1 || number > o.n) {
      Fail("--informed",
           "drone number " + std::to_string(number) + " is outside 1.." + std::to_string(o.n));
    }
    if (!seen.insert(number).second) {
      Fail("--informed", "drone number " + std::to_string(number) + " is listed twice");
    }
  }
  GainsFromValues({o.gains.k1, o.gains.k2, o.gains.k3, o.gains.k4}, "--gains");
  const DelayLaw law = ParseDelayLaw(o.delay, "--delay");
  if (!(o.delay_rate_bound >= 0 && o.delay_rate_bound < 1)) {
    Fail("--delay-rate-bound", "expected 0 <= d < 1 (Theorem 1), got " + Num(o.delay_rate_bound));
  }
  if (law.rate_bound() > o.delay_rate_bound) {
    Fail("--delay-rate-bound", "d = " + Num(o.delay_rate_bound) + " is below the rate bound " +
                                   Num(law.rate_bound()) + " of --delay " + o.delay);
  }
  if (!o.model_name.empty() && !std::all_of(o.model_name.begin(), o.model_name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      })) {
    Fail("--name", "expected letters, digits, '_', '-' or '.', got '" + o.model_name + "'");
  }
  const std::vector<Eigen::Vector2d> offsets =
      ShapeOffsets(o.shape, o.n, o.radius, o.target_heading_deg);
  const double apart = StandardSafetyDistance();
  for (int i = 0; i < o.n; ++i) {
    for (int j = i + 1; j < o.n; ++j) {
      const double d = (offsets[i] - offsets[j]).norm();
      if (d < apart) {
        Fail("--radius", Num(o.radius) + " puts the slots of d" + std::to_string(i + 1) + " and d" +
                             std::to_string(j + 1) + " " + Num(d) +
                             " m apart, closer than the safety distance " + Num(apart) +
                             " m of two standard drones");
      }
    }
  }
  if (o.spread < LeastSpread(o.n, apart)) FailSpread(o, apart);
  const Topology topology = MakeTopology(o, offsets);
  const std::vector<int> cut_off = UnreachableFromInformed(topology);
  if (!cut_off.empty()) {
    std::string list;
    for (int i : cut_off) list += (list.empty() ? "d" : ", d") + std::to_string(i + 1);
    Fail("--topology", ToString(o.topology) + " with --informed leaves drones " + list +
                           " unreachable from every informed drone; use more neighbours or "
                           "informed drones");
  }
}

FleetSpec GenerateFleetSpec(const GeneratorOptions& o) {
  ValidateGeneratorOptions(o);
  FleetSpec spec;
  spec.model_name = o.model_name.empty() ? DefaultModelName(o) : o.model_name;
  spec.target_speed = o.target_speed;
  spec.target_heading_deg = o.target_heading_deg;
  spec.gains = o.gains;
  spec.delay = o.delay;
  spec.delay_rate_bound = o.delay_rate_bound;
  const std::vector<Eigen::Vector2d> offsets =
      ShapeOffsets(o.shape, o.n, o.radius, o.target_heading_deg);
  spec.topology = MakeTopology(o, offsets);
  spec.safety_filter = o.safety_filter;
  spec.reserve = o.reserve;
  spec.informed_backup = o.informed_backup;
  spec.reform = o.reform;
  spec.events = o.events;
  const double apart = StandardSafetyDistance();
  SplitMix64 random(o.seed);
  for (int i = 0; i < o.n; ++i) {
    DroneSpec d;
    d.name = "d";
    d.name += std::to_string(i + 1);
    d.offset = offsets[i];
    for (int attempt = 0;; ++attempt) {
      if (attempt == kMaxPlacementAttempts) FailSpread(o, apart);
      // Rounded so the file reads well; still fully determined by the seed.
      const double x = o.start.x() + random.Uniform(-o.spread, o.spread);
      const double y = o.start.y() + random.Uniform(-o.spread, o.spread);
      d.position = Eigen::Vector2d(std::round(x * 100) / 100, std::round(y * 100) / 100);
      d.speed = std::round(random.Uniform(kMinInitialSpeed, kMaxInitialSpeed) * 100) / 100;
      d.heading_deg =
          std::round(random.Uniform(kMinInitialHeading, kMaxInitialHeading) * 100) / 100;
      if (std::all_of(spec.drones.begin(), spec.drones.end(), [&](const DroneSpec& other) {
            return StartsInsideBarrier(d.position - other.position,
                                       InitialVelocity(d) - InitialVelocity(other), apart,
                                       kDefaultSafetyRate);
          })) {
        break;
      }
    }
    spec.drones.push_back(d);
  }
  if (o.assign == StartAssignment::kOptimal) {
    std::vector<Eigen::Vector2d> starts;
    for (const DroneSpec& d : spec.drones) starts.push_back(d.position);
    const std::vector<int> sigma = MinSquaredDistanceAssignment(starts, offsets);
    const std::vector<DroneSpec> drawn = spec.drones;
    for (int j = 0; j < o.n; ++j) {
      spec.drones[j].position = drawn[sigma[j]].position;
      spec.drones[j].speed = drawn[sigma[j]].speed;
      spec.drones[j].heading_deg = drawn[sigma[j]].heading_deg;
    }
  }
  std::ostringstream comment;
  comment << o.n << " drones in a " << ToString(o.shape) << " (" << Num(o.radius)
          << " m), topology " << ToString(o.topology);
  if (o.chords > 0) comment << " with " << o.chords << " chords";
  comment << ", flown at " << Num(o.target_speed) << " m/s, heading " << Num(o.target_heading_deg)
          << " degrees. Made by formation generate (seed " << o.seed
          << "); the formation/* custom fields are documented in models/README.md.";
  spec.comment = comment.str();
  return spec;
}

Eigen::Vector2d InitialVelocity(const DroneSpec& d) {
  const double theta = d.heading_deg * kDegree;
  return d.speed * Eigen::Vector2d(std::cos(theta), std::sin(theta));
}

double StandardDroneRadius() {
  static const double radius = [] {
    DroneSpec d;
    d.name = "d1";
    const std::string xml = std::string("<mujoco><include file=\"") + kStandardDroneFile +
                            "\"/><asset><material name=\"d1\"/></asset><worldbody>" +
                            DroneBodyXml(d, 10) + "</worldbody></mujoco>";
    const ModelPtr m = CompileMjcfString(xml, "the standard drone");
    return BodyCollisionRadius(m.get(), mj_name2id(m.get(), mjOBJ_BODY, "d1"));
  }();
  return radius;
}

double StandardSafetyDistance() { return 2 * StandardDroneRadius() + kDefaultSafetyMargin; }

std::string GenerateFleetXml(const GeneratorOptions& options) {
  return FleetXml(GenerateFleetSpec(options));
}

std::vector<Eigen::Vector2d> ShapeOffsets(FleetShape shape, int n, double size,
                                          double heading_deg) {
  const double psi = heading_deg * kDegree;
  const Eigen::Vector2d ahead(std::cos(psi), std::sin(psi));
  const Eigen::Vector2d left(-ahead.y(), ahead.x());
  std::vector<Eigen::Vector2d> offsets(n);
  for (int i = 0; i < n; ++i) {
    switch (shape) {
      case FleetShape::kPolygon: {
        const double a = std::numbers::pi / 2 + 2 * std::numbers::pi * i / n;
        offsets[i] = size * Eigen::Vector2d(std::cos(a), std::sin(a));
        break;
      }
      case FleetShape::kLine:
        offsets[i] = ((n - 1) / 2.0 - i) * size * left;
        break;
      case FleetShape::kV: {
        const int rank = (i + 1) / 2;             // 0 apex, 1, 1, 2, 2, ...
        const double side = i % 2 == 1 ? 1 : -1;  // odd: left arm
        const double s = rank * size * std::numbers::sqrt2 / 2;
        offsets[i] = -s * ahead + side * s * left;
        break;
      }
      case FleetShape::kGrid: {
        const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
        const int row = i / columns, column = i % columns;
        offsets[i] = ((columns - 1) / 2.0 - column) * size * left - row * size * ahead;
        break;
      }
    }
  }
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& offset : offsets) centroid += offset / n;
  for (auto& offset : offsets) {
    offset -= centroid;
    // Print-stable: no -0 and no 1e-15 residues of the centroid subtraction.
    for (int k = 0; k < 2; ++k) {
      if (std::abs(offset[k]) < 1e-9) offset[k] = 0;
    }
  }
  return offsets;
}

}  // namespace formation
