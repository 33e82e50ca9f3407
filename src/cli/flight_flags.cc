#include "cli/flight_flags.h"

#include <cstdio>
#include <iostream>

#include "atomic_file.h"
#include "cli/commands.h"
#include "gains.h"
#include "network.h"

namespace formation::cli {

void AddFlightFlags(CLI::App& app, FlightFlags& flags) {
  app.add_option("--model", flags.model, "Fleet MJCF file")->capture_default_str();
  app.add_option("--duration", flags.duration_s, "Simulated seconds")->capture_default_str();
  app.add_option("--gains", flags.gains, "k1,k2,k3,k4 (default: the model's formation/gains)");
  app.add_option("--delay", flags.delay,
                 "none | const:T | sin2:PEAK[:RATE] | random:PEAK:RATE:SEED "
                 "(default: the model's formation/delay)");
}

SimulationOptions ToSimulationOptions(const FlightFlags& flags) {
  SimulationOptions options;
  options.duration_s = flags.duration_s;
  options.telemetry_rate_hz = flags.telemetry_rate_hz;
  if (!flags.gains.empty()) options.gains = ParseGains(flags.gains, "--gains");
  if (!flags.delay.empty()) {
    ParseDelayLaw(flags.delay, "--delay");
    options.delay = flags.delay;
  }
  return options;
}

int WriteRunOutputs(const Fleet& fleet, const SimulationOptions& options, const RunResult& result,
                    const std::string& telemetry_path, const std::string& summary_path) {
  // Check both destinations before writing either, so a bad path leaves nothing behind.
  EnsureParentDirectory(telemetry_path, "--telemetry");
  EnsureParentDirectory(summary_path, "--summary");
  WriteTelemetryCsv(result.telemetry, telemetry_path);
  WriteFileAtomically(summary_path, SummaryJson(fleet, options, result).dump(2) + "\n",
                      "--summary");
  const RunSummary& s = result.summary;
  if (s.diverged) {
    std::fprintf(stderr, "formation: diverged at t = %.3f s: %s (telemetry %s, summary %s)\n",
                 s.end_time_s, s.divergence_reason.c_str(), telemetry_path.c_str(),
                 summary_path.c_str());
    return kExitDiverged;
  }
  char settled[40] = "not settled";
  if (s.settle_time_s) {
    std::snprintf(settled, sizeof settled, "settled at %.2f s", *s.settle_time_s);
  }
  std::printf(
      "%s: t = %.1f s, formation error %.3g m, velocity error %.3g m/s, heading error %.3g deg, "
      "%s, max side slip %.3g m/s (%.2g %% of speed) after %.0f s\n",
      fleet.name.c_str(), s.end_time_s, s.final.formation_error_m, s.final_velocity_error_mps,
      s.final.heading_error_deg, settled, s.max_sideslip_mps, 100 * s.max_sideslip_ratio,
      kSideslipGraceS);
  return kExitOk;
}

}  // namespace formation::cli
