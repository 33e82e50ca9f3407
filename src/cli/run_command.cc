// formation run: fly a fleet headless, write telemetry CSV and summary JSON.
#include <iostream>
#include <memory>

#include "base/atomic_file.h"
#include "base/output_paths.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "fleet/model.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"
#include "reports/run_report.h"

namespace formation::cli {

void AddRunCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand("run", "Fly a fleet headless; write telemetry and a summary");
  auto flags = std::make_shared<FlightFlags>();
  AddFlightFlags(*sub, *flags);
  auto telemetry = std::make_shared<std::string>(kDefaultTelemetry);
  auto summary = std::make_shared<std::string>(kDefaultSummary);
  sub->add_option("--telemetry", *telemetry, "Telemetry CSV path")->capture_default_str();
  sub->add_option("--telemetry-rate", flags->telemetry_rate_hz, "Telemetry rows per second")
      ->capture_default_str();
  sub->add_option("--summary", *summary, "Summary JSON path")->capture_default_str();
  commands.Add(sub, [flags, telemetry, summary] {
    const Fleet fleet = LoadScenarioFleet(flags->scenario);
    const SimulationOptions options = ToSimulationOptions(*flags);
    CheckOutputPaths({{*telemetry, "--telemetry"}, {*summary, "--summary"}});
    // The telemetry streams into a temporary CSV as the fleet flies (constant memory).
    TelemetryCsvWriter csv(*telemetry, "--telemetry");
    const RunSummary result = Simulate(fleet, options, csv);
    WriteRunOutputs(fleet, options, result, csv, *summary);
    if (result.diverged) return kExitDiverged;
    return result.safety.stopped ? kExitCollision : kExitOk;
  });
}

}  // namespace formation::cli
