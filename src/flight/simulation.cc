#include "flight/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "base/errors.h"
#include "base/format.h"
#include "fleet/gains.h"
#include "flight/events_stage.h"
#include "flight/flight_loop.h"
#include "flight/island_model.h"
#include "network/link.h"
#include "network/network.h"

namespace formation {
namespace {

constexpr double kMaxDurationS = 24 * 3600.0;

constexpr int kMaxThreads = 1024;

void ValidateOptions(const Fleet& fleet, const SimulationOptions& options) {
  if (!(options.threads >= 1 && options.threads <= kMaxThreads)) {
    throw InputError("--threads: expected a thread count in [1, " + std::to_string(kMaxThreads) +
                     "], got " + std::to_string(options.threads));
  }
  FliesIslands(fleet, options);
  if (!(options.duration_s > 0) || !(options.duration_s <= kMaxDurationS)) {
    throw InputError("--duration: expected seconds in (0, 86400], got " +
                     std::to_string(options.duration_s));
  }
  const double dt = fleet.model->opt.timestep;
  const double stride = 1.0 / (options.telemetry_rate_hz * dt);
  if (!(options.telemetry_rate_hz > 0) || !std::isfinite(stride) || stride < 1.0 - 1e-9 ||
      std::abs(stride - std::round(stride)) > 1e-6) {
    throw InputError("--telemetry-rate: expected a rate in Hz that divides the model's step rate " +
                     std::to_string(1.0 / dt) + " Hz (e.g. 100), got " +
                     std::to_string(options.telemetry_rate_hz));
  }
  {
    // The schedule parses and applies in order within the flight (the stage's own checks).
    std::string what;
    std::vector<FleetEvent> events = FlightEvents(fleet, options.events, &what);
    EventStage check(fleet, std::move(events), what, std::lround(options.duration_s / dt) * dt,
                     options.events.has_value());
  }
  const NetworkSpec network = EffectiveNetwork(fleet, options);
  if (network.sampled()) {
    const double steps = 1.0 / (network.broadcast_rate_hz * dt);
    if (!(steps >= 1.0 - 1e-9) || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
      throw InputError((options.broadcast_rate_hz ? "--broadcast-rate"
                                                  : fleet.source + ": formation/broadcast_rate") +
                       std::string(": expected a rate whose period is a whole number of the "
                                   "model's timesteps (") +
                       FormatNumber(dt) + " s, e.g. 20, 50 or 100 Hz), got " +
                       FormatNumber(network.broadcast_rate_hz));
    }
  } else if (options.loss || options.jitter || options.links) {
    throw InputError(std::string(options.loss     ? "--loss"
                                 : options.jitter ? "--jitter"
                                                  : "--links") +
                     ": needs packets: a --broadcast-rate > 0 or a model with "
                     "formation/broadcast_rate");
  }
}

}  // namespace

PhysicsPath ParsePhysicsPath(const std::string& text, const std::string& flag) {
  if (text == "auto") return PhysicsPath::kAuto;
  if (text == "islands") return PhysicsPath::kIslands;
  if (text == "single") return PhysicsPath::kSingle;
  throw InputError(flag + ": expected auto, islands or single, got '" + text + "'");
}

bool FliesIslands(const Fleet& fleet, const SimulationOptions& options) {
  if (options.physics == PhysicsPath::kSingle) return false;
  const auto obstacle = IslandObstacle(fleet);
  if (obstacle && options.physics == PhysicsPath::kIslands) {
    throw InputError("--physics islands: " + fleet.source + " cannot fly as islands: " + *obstacle +
                     "; fly it with --physics single (or auto)");
  }
  return !obstacle;
}

SimulationOptions ParseSimulationOptions(double duration_s, double telemetry_rate_hz,
                                         const std::string& gains, const std::string& delay) {
  SimulationOptions options;
  options.duration_s = duration_s;
  options.telemetry_rate_hz = telemetry_rate_hz;
  if (!gains.empty()) options.gains = ParseGains(gains, "--gains");
  if (!delay.empty()) options.delay = ParseDelayLaw(delay, "--delay");
  return options;
}

std::optional<double> RunWorstCaseAge(const Fleet& fleet, const SimulationOptions& options) {
  return WorstCaseAge(EffectiveNetwork(fleet, options), options.delay.value_or(fleet.delay).peak());
}

void ValidateSimulationOptions(const Fleet& fleet, const SimulationOptions& options) {
  ValidateOptions(fleet, options);
}

NetworkSpec EffectiveNetwork(const Fleet& fleet, const SimulationOptions& options) {
  NetworkSpec network = fleet.network;
  if (options.broadcast_rate_hz) network.broadcast_rate_hz = *options.broadcast_rate_hz;
  if (options.loss) network.loss = *options.loss;
  if (options.jitter) network.jitter = *options.jitter;
  if (options.links) {
    std::vector<std::string> names;
    for (const Drone& drone : fleet.drones) names.push_back(drone.name);
    network.links = ParseLinkOverrides(*options.links, names, fleet.topology.neighbours, "--links");
    network.links_spec = *options.links;
  }
  return network;
}

void ParseNetworkOptions(double broadcast_rate_hz, const std::string& loss,
                         const std::string& jitter, SimulationOptions& options) {
  if (broadcast_rate_hz >= 0) {
    if (!std::isfinite(broadcast_rate_hz)) {
      throw InputError("--broadcast-rate: expected a finite rate >= 0 Hz (0: continuous reading)");
    }
    options.broadcast_rate_hz = broadcast_rate_hz;
  }
  if (!loss.empty()) options.loss = ParseLossSpec(loss, "--loss");
  if (!jitter.empty()) options.jitter = ParseJitterSpec(jitter, "--jitter");
}

RunSummary Simulate(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink) {
  ValidateOptions(fleet, options);
  RunSummary summary;
  summary.gains = options.gains.value_or(fleet.gains);
  summary.delay = options.delay.value_or(fleet.delay).spec();
  FlyStages(fleet, options, sink, summary);
  return summary;
}

RunResult Simulate(const Fleet& fleet, const SimulationOptions& options) {
  TelemetryRecorder recorder;
  RunResult result;
  result.summary = Simulate(fleet, options, recorder);
  result.telemetry = std::move(recorder.telemetry);
  return result;
}

}  // namespace formation
