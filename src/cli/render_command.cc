// formation render: fly a fleet, then replay its telemetry into an MP4; the telemetry and the
// summary are written beside the video.
#include <filesystem>
#include <iostream>
#include <memory>

#include "base/errors.h"
#include "base/output_paths.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "render_video.h"
#include "reports/run_report.h"

namespace formation::cli {
namespace {

struct RenderFlags {
  FlightFlags flight;
  std::string out = "out/formation.mp4";
  std::string telemetry;  // empty: run.csv beside the video
  std::string summary;    // empty: summary.json beside the video
  double fps = 30;
  int width = 1280;
  int height = 720;
};

std::string Beside(const std::string& video, const std::string& name) {
  return (std::filesystem::path(video).parent_path() / name).string();
}

}  // namespace

void AddRenderCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand("render", "Fly a fleet and render it to an H.264 MP4");
  auto flags = std::make_shared<RenderFlags>();
  AddFlightFlags(*sub, flags->flight);
  sub->add_option("--out", flags->out, "MP4 path")->capture_default_str();
  sub->add_option("--fps", flags->fps, "Frames per second of simulated time")
      ->capture_default_str();
  sub->add_option("--width", flags->width, "Frame width (even)")->capture_default_str();
  sub->add_option("--height", flags->height, "Frame height (even)")->capture_default_str();
  sub->add_option("--telemetry", flags->telemetry, "Telemetry CSV (default: run.csv beside --out)");
  sub->add_option("--summary", flags->summary, "Summary JSON (default: summary.json beside --out)");
  commands.Add(sub, [flags] {
    const Fleet fleet = LoadScenarioFleet(flags->flight.scenario);
    const SimulationOptions options = ToSimulationOptions(flags->flight);
    RenderOptions render;
    render.out_path = flags->out;
    render.fps = flags->fps;
    render.width = flags->width;
    render.height = flags->height;
    render.duration = flags->flight.duration_s;
    // Over packets the links are drawn red at the network's worst-case age, if it has one.
    render.aoi_red_s = RunWorstCaseAge(fleet, options).value_or(0.0);
    if (const NetworkSpec network = EffectiveNetwork(fleet, options); network.sampled()) {
      render.loss_flash_s = 1.0 / network.broadcast_rate_hz;
    }
    const std::string telemetry =
        flags->telemetry.empty() ? Beside(flags->out, "run.csv") : flags->telemetry;
    const std::string summary =
        flags->summary.empty() ? Beside(flags->out, "summary.json") : flags->summary;
    // Every flag and destination is checked before the work starts; the check creates nothing.
    ValidateRenderOptions(fleet, render);
    CheckOutputPaths({{flags->out, "--out"}, {telemetry, "--telemetry"}, {summary, "--summary"}});
    // The flight streams into the CSV, which the replay then reads back as a stream: neither
    // keeps the telemetry in memory, so a render's memory does not grow with its duration.
    TelemetryCsvWriter csv(telemetry, "--telemetry");
    const RunSummary result = Simulate(fleet, options, csv);
    // A diverged run stops early: film what was flown, then exit 3 like `run`.
    if (result.diverged || result.safety.stopped) render.duration = 0;
    // A telemetry that cannot be filmed (a flight that stopped before two samples or one frame)
    // exits 2 before either output is written.
    ValidateRenderCsv(fleet, csv.Flush(), render);
    WriteRunOutputs(fleet, options, result, csv, summary);
    // The progress line on stderr reports the frames, the time and the fps.
    render.events = result.events;
    RenderVideoFromCsv(fleet, telemetry, render);
    if (result.diverged) return kExitDiverged;
    return result.safety.stopped ? kExitCollision : kExitOk;
  });
}

}  // namespace formation::cli
