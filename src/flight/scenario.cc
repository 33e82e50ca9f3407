#include "flight/scenario.h"

#include "base/errors.h"

namespace formation {

SimulationOptions ScenarioOptions(const Scenario& scenario, double duration_s,
                                  double telemetry_rate_hz) {
  SimulationOptions options =
      ParseSimulationOptions(duration_s, telemetry_rate_hz, scenario.gains, scenario.delay);
  ParseNetworkOptions(scenario.broadcast_rate_hz, scenario.loss, scenario.jitter, options);
  if (!scenario.links.empty()) options.links = scenario.links;
  if (!scenario.events.empty()) options.events = scenario.events;
  if (scenario.safety_filter == "on" || scenario.safety_filter == "off") {
    options.safety_filter = scenario.safety_filter == "on";
  } else if (!scenario.safety_filter.empty()) {
    throw InputError("--safety-filter: expected on or off, got '" + scenario.safety_filter + "'");
  }
  return options;
}

void ValidateScenario(const Fleet& fleet, const SimulationOptions& options) {
  // A duration and a telemetry rate that every fleet accepts (one row a step), so that only the
  // scenario's own fields can fail.
  SimulationOptions checked = options;
  checked.duration_s = SimulationOptions{}.duration_s;
  checked.telemetry_rate_hz = 1.0 / fleet.model->opt.timestep;
  ValidateSimulationOptions(fleet, checked);
}

const DelayLaw& ScenarioDelay(const Fleet& fleet, const SimulationOptions& options) {
  return options.delay ? *options.delay : fleet.delay;
}

}  // namespace formation
