// formation plot: the paper's figures from a recorded run.
#include <iostream>
#include <memory>

#include "base/output_paths.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "plot.h"
#include "reports/command_reports.h"

namespace formation::cli {

void AddPlotCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand("plot", "Write PNG figures of a recorded run");
  auto telemetry = std::make_shared<std::string>(kDefaultTelemetry);
  auto summary = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("out/figures");
  sub->add_option("--telemetry", *telemetry, "Telemetry CSV of a run")->capture_default_str();
  sub->add_option("--summary", *summary,
                  "The run's summary JSON (default: summary.json beside "
                  "the telemetry)");
  sub->add_option("--out-dir", *out_dir, "Folder for the PNGs")->capture_default_str();
  commands.Add(sub, [telemetry, summary, out_dir] {
    CheckOutputFolder(*out_dir, "--out-dir");
    const FigureInputs inputs = LoadFigureInputs(*telemetry, *summary);
    PrintPlotReport(WriteFigures(inputs, *out_dir), std::cout);
    return kExitOk;
  });
}

}  // namespace formation::cli
