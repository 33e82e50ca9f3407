#include "cli/flight_flags.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <thread>
#include <vector>

#include "base/atomic_file.h"
#include "base/errors.h"
#include "cli/commands.h"

namespace formation::cli {
namespace {

namespace fs = std::filesystem;

// Where the shipped fleets are, in the order searched.
std::vector<fs::path> ShippedModelFolders() {
  std::vector<fs::path> folders;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    folders.push_back(executable.parent_path().parent_path() / "share" / "formation" / "models");
  }
  folders.push_back(FORMATION_SOURCE_MODELS_DIR);
  return folders;
}

}  // namespace

std::string ResolveModelPath(const std::string& path, const std::string& flag) {
  const fs::path given(path);
  std::error_code error;
  if (path.empty()) throw InputError(flag + ": expected a fleet file (.xml)");
  if (fs::exists(given, error)) return path;
  if (given.is_absolute()) throw InputError(flag + " '" + path + "': no such fleet file");
  // "models/NAME" as the README and the default write it, or a bare "NAME".
  fs::path name;
  if (!given.has_parent_path()) {
    name = given;
  } else if (given.parent_path() == "models" || given.parent_path() == "./models") {
    name = given.filename();
  }
  std::string looked = "the working directory " + fs::current_path(error).string();
  if (!name.empty()) {
    for (const fs::path& folder : ShippedModelFolders()) {
      const fs::path candidate = folder / name;
      if (fs::is_regular_file(candidate, error)) return candidate.string();
      looked += ", " + folder.string();
    }
  }
  throw InputError(flag + " '" + path + "': no such fleet file (looked in " + looked + ")");
}

void AddScenarioFlags(CLI::App& app, Scenario& scenario) {
  app.add_option("--model", scenario.model, "Fleet MJCF file")->capture_default_str();
  app.add_option("--gains", scenario.gains, "k1,k2,k3,k4 (default: the model's formation/gains)");
  app.add_option("--delay", scenario.delay,
                 "none | const:T | sin2:PEAK[:RATE] | random:PEAK:RATE:SEED "
                 "(default: the model's formation/delay)");
  app.add_option("--broadcast-rate", scenario.broadcast_rate_hz,
                 "Packets: each drone broadcasts at this rate [Hz], 0 reads continuously "
                 "(default: the model's formation/broadcast_rate)");
  app.add_option("--loss", scenario.loss,
                 "none | bernoulli:P[:K] | gilbert:PGB:PBG:LG:LB[:K], per link (default: the "
                 "model's formation/loss)");
  app.add_option("--jitter", scenario.jitter,
                 "none | uniform:LO:HI | shexp:SHIFT:MEAN:CAP seconds, per packet (default: the "
                 "model's formation/jitter)");
  app.add_option("--links", scenario.links,
                 "Per-link laws replacing the model's formation/links: \"FROM->TO latency=LAW "
                 "loss=LAW jitter=LAW; ...\" (each key optional)");
  app.add_option("--safety-filter", scenario.safety_filter,
                 "on|off: the barrier filter that keeps drones apart (default: the model's "
                 "formation/safety_filter)");
  app.add_option("--events", scenario.events,
                 "The event schedule replacing the model's formation/events: \"TIME fail NAME; "
                 "TIME join NAME; TIME revive NAME; TIME link_down FROM->TO [S [every P]]; TIME link_up FROM->TO; "
                 "TIME shape polygon|line|v|grid SIZE\" (docs/events.md); none: no events");
}

Fleet LoadScenarioFleet(const Scenario& scenario) {
  return LoadFleet(ResolveModelPath(scenario.model));
}

void AddFlightFlags(CLI::App& app, FlightFlags& flags) {
  AddScenarioFlags(app, flags.scenario);
  app.add_option("--duration", flags.duration_s, "Simulated seconds")->capture_default_str();
  app.add_option("--on-collision", flags.on_collision,
                 "report: count collisions and fly on; stop: end the flight at the first one "
                 "(exit 4)")
      ->check(CLI::IsMember({"report", "stop"}))
      ->capture_default_str();
  app.add_option("--physics", flags.physics,
                 "auto: one MuJoCo island per drone unless the drones are coupled, then the "
                 "single model; islands: refuse a coupled fleet; single: the fleet's one model")
      ->capture_default_str();
  app.add_option("--threads", flags.threads,
                 "Threads stepping the islands (0: every core); the telemetry is the same for any "
                 "count")
      ->capture_default_str();
}

SimulationOptions ToSimulationOptions(const FlightFlags& flags) {
  SimulationOptions options =
      ScenarioOptions(flags.scenario, flags.duration_s, flags.telemetry_rate_hz);
  options.stop_on_collision = flags.on_collision == "stop";
  options.physics = ParsePhysicsPath(flags.physics, "--physics");
  if (flags.threads < 0) {
    throw InputError("--threads: expected a thread count >= 1, or 0 for every core, got " +
                     std::to_string(flags.threads));
  }
  options.threads = flags.threads > 0
                        ? flags.threads
                        : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return options;
}

}  // namespace formation::cli
