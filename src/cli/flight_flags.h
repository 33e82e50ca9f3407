// Flags shared by every command that flies a fleet (run, render), and the outputs of a run.
#ifndef FORMATION_SRC_CLI_FLIGHT_FLAGS_H_
#define FORMATION_SRC_CLI_FLIGHT_FLAGS_H_

#include <CLI/CLI.hpp>
#include <string>

#include "fleet/model.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"

namespace formation::cli {

inline constexpr const char* kDefaultModel = "models/pentagon5.xml";
// Where `run` writes and `plot` reads a run by default.
inline constexpr const char* kDefaultTelemetry = "out/run.csv";
inline constexpr const char* kDefaultSummary = "out/summary.json";

// The fleet file that a --model value names. A path that exists is taken as it is (relative to
// the working directory). A relative path that does not, and names a shipped fleet
// ("models/ring20.xml" or "ring20.xml"), is looked up in the shipped models folders, so that the
// default works from any folder: <executable>/../share/formation/models (the installed layout,
// `cmake --install`) and the source tree's models/ (a build tree). Throws InputError naming
// `flag`, the path and every place it looked.
std::string ResolveModelPath(const std::string& path, const std::string& flag = "--model");

struct FlightFlags {
  std::string model = kDefaultModel;
  double duration_s = SimulationOptions{}.duration_s;
  double telemetry_rate_hz = SimulationOptions{}.telemetry_rate_hz;
  std::string gains;              // empty: the model's
  std::string delay;              // empty: the model's
  double broadcast_rate_hz = -1;  // < 0: the model's
  std::string loss, jitter;       // empty: the model's
  std::string links;              // empty: the model's formation/links
};

void AddFlightFlags(CLI::App& app, FlightFlags& flags);
// Parses --gains, --delay and the network flags (InputError naming the flag).
SimulationOptions ToSimulationOptions(const FlightFlags& flags);
}  // namespace formation::cli

#endif  // FORMATION_SRC_CLI_FLIGHT_FLAGS_H_
