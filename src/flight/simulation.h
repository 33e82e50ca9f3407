// A flight of the fleet as a library call: its options (the flags of `run`), their checks, and
// Simulate, which flies the stages of flight/flight_loop.h (where the loop is written out).
#ifndef FORMATION_SRC_FLIGHT_SIMULATION_H_
#define FORMATION_SRC_FLIGHT_SIMULATION_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fleet/gains.h"
#include "fleet/model.h"
#include "flight/run_summary.h"
#include "flight/telemetry.h"

namespace formation {

// How the physics stage steps MuJoCo (flight/physics.h).
enum class PhysicsPath {
  kAuto,     // islands, unless the fleet's drones are coupled (IslandObstacle): the single model
  kIslands,  // one mjData per drone (flight/island_model.h); a coupled fleet is refused
  kSingle,   // the fleet's one mjModel and mjData
};

// "auto", "islands" or "single" (InputError naming `flag` otherwise).
PhysicsPath ParsePhysicsPath(const std::string& text, const std::string& flag);

struct SimulationOptions {
  double duration_s = 60.0;
  double telemetry_rate_hz = 100.0;
  std::optional<Gains> gains;     // overrides the model's
  std::optional<DelayLaw> delay;  // overrides the model's delay law (parsed once)
  // Override the model's network fields (--broadcast-rate, --loss, --jitter, --links; link.h).
  std::optional<double> broadcast_rate_hz;
  std::optional<LossSpec> loss;
  std::optional<JitterSpec> jitter;
  // Replaces the model's formation/links (per-link laws, link.h); checked against the fleet.
  std::optional<std::string> links;
  // Overrides the model's formation/safety_filter (--safety-filter on|off; flight/safety.h).
  std::optional<bool> safety_filter;
  // Replaces the model's formation/events (--events: the schedule's text, fleet/events.h; "" an
  // empty schedule).
  std::optional<std::string> events;
  // --on-collision stop: the flight ends at the first collision (summary.safety.stopped).
  bool stop_on_collision = false;
  // --physics: the physics stage's path; --threads: the islands' thread pool (1: the calling
  // thread alone, as sweeps fly). The telemetry is the same for every path and thread count.
  PhysicsPath physics = PhysicsPath::kAuto;
  int threads = 1;
  // The viewer's: each step reads the external force on every drone (mjData::xfrc_applied, which
  // its pushes write between steps) into the telemetry's N_push_x,N_push_y (flight/pushes.h).
  bool record_pushes = false;
};

// Whether a flight of `fleet` with `options` steps islands (kAuto resolved). Throws InputError
// naming --physics when islands are asked for a fleet that cannot fly them.
bool FliesIslands(const Fleet& fleet, const SimulationOptions& options);

// Checks `options` against `fleet` as Simulate does before flying (InputError naming the flag).
void ValidateSimulationOptions(const Fleet& fleet, const SimulationOptions& options);

// The fleet's network with the options' overrides.
NetworkSpec EffectiveNetwork(const Fleet& fleet, const SimulationOptions& options);

// The hard bound on every link's age of information in a flight over packets (link.h's
// WorstCaseAge with the flight's delay law and network); nullopt for continuous reading and for a
// loss without a burst cap. Throws InputError on a delay spec that does not parse.
std::optional<double> RunWorstCaseAge(const Fleet& fleet, const SimulationOptions& options);

// Parses --broadcast-rate, --loss and --jitter into `options` (empty text: the model's; a
// negative rate: the model's). InputError naming the flag.
void ParseNetworkOptions(double broadcast_rate_hz, const std::string& loss,
                         const std::string& jitter, SimulationOptions& options);

struct RunResult {
  Telemetry telemetry;
  RunSummary summary;
};

// The options of `run`'s flags (--duration, --telemetry-rate, --gains k1,k2,k3,k4, --delay
// SPEC; empty gains or delay: the model's). Throws InputError naming the flag.
SimulationOptions ParseSimulationOptions(double duration_s, double telemetry_rate_hz,
                                         const std::string& gains, const std::string& delay);

// Validates options (InputError naming the flag), then flies, handing each telemetry row to
// `sink` as it is made: the loop's own memory is O(drones + delay history), whatever the
// duration, and the summary is computed on line. Deterministic. Safe to call from several
// threads at once (each flight has its own mjData; the passive force is per thread).
RunSummary Simulate(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink);
// The same, keeping the telemetry in memory.
RunResult Simulate(const Fleet& fleet, const SimulationOptions& options);

// Its summary JSON and one-line result: reports/run_report.h.

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_SIMULATION_H_
