// The fleet generator: MJCF fleet files (models/README.md) from a handful of numbers.
//
// Two layers. FleetXml() writes any fleet described drone by drone (FleetSpec): every drone is
// the standard drone of models/drone.xml, taken with <include file="drone.xml"/> (so the file
// needs drone.xml beside it: WriteStandardDroneBeside), and only its named body, actuators and
// keyframe entries are repeated. GenerateFleetSpec()
// lays out such a fleet from GeneratorOptions, the flags of `formation generate`:
//
//   shape     offsets Delta_i (centroid at 0, world frame, drawn for the target heading psi):
//             polygon  regular n-gon of circumradius R; drone 1 at world +y (as in
//                      pentagon5.xml), then counter-clockwise
//             line     line abreast of the course, spacing R, drone 1 on the left
//             v        apex (drone 1) ahead, then alternately left and right arms trailing back
//                      at 45 deg to the course, spacing R along each arm
//             grid     ceil(sqrt n) columns across the course, rows trailing back, spacing R
//   topology  N_i, whom drone i hears (drones 1..n, indices modulo n):
//             ring                 i hears i-1 (information runs 1 -> 2 -> ... -> n -> 1)
//             bidirectional-ring   i hears i-1 and i+1
//             knn:K                i hears the K drones whose offsets are nearest its own (ties:
//                                  lower index first)
//             star                 drone 1 hears every drone, every drone hears drone 1
//             then `chords` extra edges: chord c = 0..C-1 makes drone r = 1 + floor(c n / C)
//             also hear drone r + floor(n / 2), the one across the ring (skipped if already
//             heard).
//   initial   reproducible from `seed` with SplitMix64 (no std:: distributions): positions
//             uniform in the square start +- spread, speeds uniform in [75, 100] m/s, headings
//             uniform in [10, 75] degrees (the ranges of the paper's table), no thrust. A
//             drone whose start is not inside the barrier of some earlier drone (fleet/
//             safety_spec.h, StartsInsideBarrier: at least the safety distance apart, and not
//             closing faster than the filter's default rate allows) is drawn again, position,
//             speed and heading, so a scatter that needs no redraw is the one drawn before this
//             rule; a spread too small for n such draws is refused, naming --spread.
//   assign    index: drone i takes the i-th start drawn; optimal: the drawn starts are handed to
//             the slots by the least total squared distance from start to offset (fleet/
//             slot_assignment.h), so paths into the formation cross little (docs/safety.md).
//
// Past MuJoCo 2.2's XML limits the file gives per drone what one field cannot hold: the offsets
// beyond 250 drones (formation/offset/NAME), the initial state beyond 333 (formation/initial/NAME
// filling a reserved key); model.h has the limits.
//
// Every failure is an InputError naming the flag (--n, --shape, --radius, --topology, ...).
#ifndef FORMATION_SRC_FLEET_FLEET_GENERATOR_H_
#define FORMATION_SRC_FLEET_FLEET_GENERATOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fleet/defaults.h"
#include "fleet/gains.h"
#include "fleet/graph.h"

namespace formation {

inline constexpr int kMinGeneratedDrones = 2;
inline constexpr int kMaxGeneratedDrones = 1000;

// One drone of a fleet file.
struct DroneSpec {
  std::string name;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();    // Delta_i [m]
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // initial xi_i [m]
  double speed = 0;                                    // initial forward speed [m/s]
  double heading_deg = 0;                              // initial heading [degrees from +x]
  // Unset: the standard drone's (models/drone.xml); set: written on this drone's hull geom.
  std::optional<double> hull_mass;        // [kg]
  std::optional<double> hull_half_width;  // [m] the box's x and y half-size; sets J with the mass
};

// A whole fleet file.
struct FleetSpec {
  std::string model_name = "fleet";
  std::string comment;  // the file's leading comment ("--", which XML forbids there, is split)
  std::string
      command;  // if set: the command that made the file, as <text name="generator/command">
  std::vector<DroneSpec> drones;
  Topology topology;                                     // indices into drones
  double target_speed = kDefaultTargetSpeed;             // |xi*| [m/s]
  double target_heading_deg = kDefaultTargetHeadingDeg;  // [degrees]
  Gains gains;
  std::string delay = kDefaultDelay;
  double delay_rate_bound = kDefaultDelayRateBound;   // d of Theorem 1
  double sideslip_damping = kDefaultSideslipDamping;  // c [N s/m]
  double altitude = 10;                               // [m]
  std::optional<bool> safety_filter;  // if set: written as formation/safety_filter on|off
  // If not empty: formation/reserve, formation/informed_backup, formation/reform and
  // formation/events (fleet/events.h), as the file takes them.
  std::string reserve, informed_backup, reform, events;
};

// Writes the standard drone (models/drone.xml) as drone.xml in the folder of `fleet_path`, so
// the fleet file written there finds its include. An identical drone.xml there is kept; a
// different one is an InputError naming `what` (e.g. "--out"), and nothing is written.
void WriteStandardDroneBeside(const std::string& fleet_path, const std::string& what);

// Writes the fleet file `xml` to `fleet_path` with the standard drone beside it (as
// WriteStandardDroneBeside), both or neither: each is written whole to a temporary file before
// either is renamed into place, and a failure removes what this call wrote (drone.xml, created
// folders). Throws InputError naming `what`.
void WriteFleetWithStandardDrone(const std::string& fleet_path, const std::string& xml,
                                 const std::string& what);
// `text` escaped for an XML attribute value (& < > ").
std::string XmlAttribute(const std::string& text);
// One drone's <body>, using those classes and the material `name`'s colour.
std::string DroneBodyXml(const DroneSpec& drone, double altitude);
// The whole MJCF text. Precondition: spec is consistent (GenerateFleetSpec's output, or a
// hand-made spec; FleetFromModel validates the result).
std::string FleetXml(const FleetSpec& spec);

enum class FleetShape { kPolygon, kLine, kV, kGrid };
enum class StartAssignment { kIndex, kOptimal };

struct GeneratedTopology {
  enum class Kind { kRing, kBidirectionalRing, kKnn, kStar };
  Kind kind = Kind::kRing;
  int k = 0;  // knn:K
};

struct GeneratorOptions {
  int n = 5;
  FleetShape shape = FleetShape::kPolygon;
  double radius = 30;  // [m] polygon circumradius; line, v, grid: spacing
  GeneratedTopology topology;
  int chords = 0;
  std::vector<int> informed = {1};  // 1-based drone numbers
  std::uint64_t seed = 1;
  Eigen::Vector2d start = Eigen::Vector2d(0, 600);  // centre of the initial scatter [m]
  double spread = 50;                               // half-width of the initial scatter square [m]
  double target_speed = kDefaultTargetSpeed;
  double target_heading_deg = kDefaultTargetHeadingDeg;
  Gains gains;  // the hand-picked 1, 3, 4, 4 (gains.h)
  std::string delay = kDefaultDelay;
  double delay_rate_bound = kDefaultDelayRateBound;  // written as formation/delay_rate_bound
  std::string model_name;      // empty: derived from shape and n, e.g. "polygon5"
  bool safety_filter = false;  // formation/safety_filter (flight/safety.h)
  StartAssignment assign = StartAssignment::kIndex;
  // The event fields, written verbatim when not empty (the loader checks them).
  std::string reserve, informed_backup, reform, events;
};

// The standard drone's collision radius (fleet/safety_spec.h) and the safety distance of two
// standard drones at the default margin: what the generator keeps between slots and starts.
double StandardDroneRadius();
double StandardSafetyDistance();
// The world velocity of a drone's initial state.
Eigen::Vector2d InitialVelocity(const DroneSpec& d);

// Flag parsers: InputError naming `what` and the accepted forms.
FleetShape ParseFleetShape(const std::string& text, const std::string& what);
GeneratedTopology ParseGeneratedTopology(const std::string& text, const std::string& what);
// "1,3" -> {1, 3}: whole numbers, no range check (ValidateGeneratorOptions does that).
std::vector<int> ParseDroneNumbers(const std::string& text, const std::string& what);

StartAssignment ParseStartAssignment(const std::string& text, const std::string& what);
std::string ToString(FleetShape shape);
std::string ToString(StartAssignment assign);
std::string ToString(const GeneratedTopology& topology);

// Throws InputError naming the flag: n outside [2, 1000], radius or spread not finite or <= 0 /
// < 0, knn:K with K outside [1, n-1], chords outside [0, n], informed empty, out of [1, n] or
// repeated, target speed <= 0, non-finite numbers, a bad delay law or gains, d outside [0, 1)
// or below the delay law's own rate bound, a model name that
// is not a plain word, or a graph where some drone cannot be reached from an informed one.
void ValidateGeneratorOptions(const GeneratorOptions& options);

// The offsets of `n` slots in `shape` (centroid at 0, world frame [m]), drawn for a fleet heading
// `heading_deg` from +x: polygon (circumradius `size`, slot 0 ahead-left at +90 deg), line (across
// the heading), v (apex ahead), grid (rows behind); `size` is the spacing but for the polygon.
// Precondition: n >= 1, size finite.
std::vector<Eigen::Vector2d> ShapeOffsets(FleetShape shape, int n, double size, double heading_deg);

// Validates, then lays the fleet out. Deterministic: the same options give the same spec.
FleetSpec GenerateFleetSpec(const GeneratorOptions& options);
std::string GenerateFleetXml(const GeneratorOptions& options);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_FLEET_GENERATOR_H_
