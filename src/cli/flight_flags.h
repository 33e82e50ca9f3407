// The scenario's flags (scenario.h), shared by every command that flies or judges a fleet (run,
// render, analyze), the flight's own flags (run, render), and the outputs of a run.
#ifndef FORMATION_SRC_CLI_FLIGHT_FLAGS_H_
#define FORMATION_SRC_CLI_FLIGHT_FLAGS_H_

#include <CLI/CLI.hpp>
#include <string>

#include "fleet/model.h"
#include "flight/scenario.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"

namespace formation::cli {

inline constexpr const char* kDefaultModel = kDefaultScenarioModel;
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

// --model, --gains, --delay, --broadcast-rate, --loss, --jitter, --links and --safety-filter into
// `scenario`.
void AddScenarioFlags(CLI::App& app, Scenario& scenario);
// The scenario's fleet: its --model resolved (ResolveModelPath) and loaded.
Fleet LoadScenarioFleet(const Scenario& scenario);

struct FlightFlags {
  Scenario scenario;
  double duration_s = SimulationOptions{}.duration_s;
  double telemetry_rate_hz = SimulationOptions{}.telemetry_rate_hz;
  std::string on_collision = "report";  // --on-collision report|stop
  std::string physics = "auto";         // --physics auto|islands|single
  int threads = 0;                      // --threads N; 0: every core
};

// The scenario's flags, --duration, --on-collision, --physics and --threads (each command adds
// --telemetry-rate if it has one).
void AddFlightFlags(CLI::App& app, FlightFlags& flags);
// Parses the scenario's flags (InputError naming the flag) into a flight's options.
SimulationOptions ToSimulationOptions(const FlightFlags& flags);
}  // namespace formation::cli

#endif  // FORMATION_SRC_CLI_FLIGHT_FLAGS_H_
