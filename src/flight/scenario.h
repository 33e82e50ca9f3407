// One scenario for every command: which fleet flies, and the overrides of its own formation/
// fields that a flight can have, defined once. `run`, `render` and `analyze` take them as flags
// (cli/flight_flags.h), a sweep case as its keys model, gains, delay and network (sweep/sweep.h),
// Python as keywords; each fills a Scenario, and ScenarioOptions is the one parse of its text.
//
// The duration and the telemetry rate are not part of a scenario: they say how long a flight is
// recorded, not what flies. An analysis has neither: its verdict rests on the delay law's peak
// and rate bound and on the network's worst-case age of information, never on a duration.
#ifndef FORMATION_SRC_FLIGHT_SCENARIO_H_
#define FORMATION_SRC_FLIGHT_SCENARIO_H_

#include <string>

#include "fleet/model.h"
#include "flight/simulation.h"

namespace formation {

inline constexpr const char* kDefaultScenarioModel = "models/pentagon5.xml";

// The text of a scenario, as typed: an empty field (a negative rate) keeps the model's value.
struct Scenario {
  std::string model = kDefaultScenarioModel;  // --model: the fleet file
  std::string gains;                          // --gains k1,k2,k3,k4 (formation/gains)
  std::string delay;                          // --delay LAW (formation/delay)
  double broadcast_rate_hz = -1;              // --broadcast-rate Hz, 0 reads continuously
  std::string loss;                           // --loss LAW (formation/loss)
  std::string jitter;                         // --jitter LAW (formation/jitter)
  std::string links;          // --links "FROM->TO latency=LAW ...; ..." (formation/links)
  std::string safety_filter;  // --safety-filter on|off (formation/safety_filter)
  std::string events;         // --events "T ACTION ...; ..." (formation/events); none: no events
};

// The scenario's overrides as the options of a flight of `duration_s` seconds recorded at
// `telemetry_rate_hz`. Throws InputError naming the flag (--gains, --delay, --broadcast-rate,
// --loss, --jitter, --safety-filter); the rest is checked against a fleet by ValidateScenario or
// Simulate.
SimulationOptions ScenarioOptions(const Scenario& scenario,
                                  double duration_s = SimulationOptions{}.duration_s,
                                  double telemetry_rate_hz = SimulationOptions{}.telemetry_rate_hz);

// Checks the options' overrides against `fleet` as a flight does before it flies (the network
// against the fleet's graph and timestep, a loss or jitter without packets), whatever their
// duration and telemetry rate: what analyze checks. InputError naming the flag.
void ValidateScenario(const Fleet& fleet, const SimulationOptions& options);

// The delay law the scenario flies: the override, else the model's.
const DelayLaw& ScenarioDelay(const Fleet& fleet, const SimulationOptions& options);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_SCENARIO_H_
