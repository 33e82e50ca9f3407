// formation view: fly a fleet live in a window (render/viewer_window.h), with the flight flags of
// `run`; optionally its telemetry, summary and a video of the window.
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "base/errors.h"
#include "base/output_paths.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "viewer_clock.h"
#include "viewer_controls.h"
#include "viewer_session.h"
#include "viewer_window.h"

namespace formation::cli {
namespace {

struct ViewFlags {
  FlightFlags flight;
  std::string telemetry;  // empty: no outputs
  std::string summary;    // empty: summary.json beside the telemetry
  int width = ViewerOptions{}.width;
  int height = ViewerOptions{}.height;
  std::string speed = "1";
  std::optional<double> pause_at;
  bool paused = false;
  std::string record;
  double fps = ViewerOptions{}.fps;
  bool close_at_end = false;
};

}  // namespace

void AddViewCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "view", "Fly a fleet live in a window (MuJoCo's renderer, GLFW): pause, speed, push a drone");
  auto flags = std::make_shared<ViewFlags>();
  AddFlightFlags(*sub, flags->flight);
  sub->add_option("--telemetry-rate", flags->flight.telemetry_rate_hz, "Telemetry rows per second")
      ->capture_default_str();
  sub->add_option("--telemetry", flags->telemetry,
                  "Telemetry CSV of the flight shown when the window closes, pushes included "
                  "(default: none)");
  sub->add_option("--summary", flags->summary,
                  "Its summary JSON (with --telemetry; default: summary.json beside it)");
  sub->add_option("--width", flags->width, "Window width")->capture_default_str();
  sub->add_option("--height", flags->height, "Window height")->capture_default_str();
  sub->add_option("--speed", flags->speed,
                  "Simulated seconds per second at the start: 0.1, 0.2, 0.5, 1, 2, 5, 10 or max")
      ->capture_default_str();
  sub->add_flag("--paused", flags->paused, "Start paused");
  sub->add_option("--pause-at", flags->pause_at, "Pause when the flight reaches this time [s]");
  sub->add_option("--record", flags->record,
                  "Record the window into this MP4, one frame per 1/--fps of simulated time");
  sub->add_option("--fps", flags->fps, "Frames per second of simulated time in --record")
      ->capture_default_str();
  sub->add_flag("--close-at-end", flags->close_at_end,
                "Close the window when the flight ends (under Xvfb: a recording without a hand "
                "on the keys)");
  sub->footer("Keys and mouse (h in the window lists them too):\n" + ViewerControlsText());
  commands.Add(sub, [flags] {
    const Fleet fleet = LoadScenarioFleet(flags->flight.scenario);
    const SimulationOptions options = ToSimulationOptions(flags->flight);
    ValidateSimulationOptions(fleet, options);
    ViewerOptions view;
    view.width = flags->width;
    view.height = flags->height;
    view.speed = ParseViewerSpeed(flags->speed, "--speed");
    if (flags->pause_at && !(*flags->pause_at >= 0 && std::isfinite(*flags->pause_at))) {
      throw InputError("--pause-at: expected a time >= 0 s, got " +
                       std::to_string(*flags->pause_at));
    }
    view.paused = flags->paused;
    view.pause_at = flags->pause_at.value_or(INFINITY);
    view.record = flags->record;
    view.fps = flags->fps;
    view.duration = options.duration_s;
    view.close_at_end = flags->close_at_end;
    CheckWindowSize(view.width, view.height);
    if (!flags->summary.empty() && flags->telemetry.empty()) {
      throw InputError("--summary: a summary is written with the telemetry: give --telemetry too");
    }
    ViewerOutputs outputs;
    outputs.telemetry = flags->telemetry;
    if (!outputs.telemetry.empty()) {
      outputs.summary =
          !flags->summary.empty()
              ? flags->summary
              : (std::filesystem::path(outputs.telemetry).parent_path() / "summary.json").string();
    }
    std::vector<OutputPath> paths;
    if (!outputs.telemetry.empty()) {
      paths.push_back({outputs.telemetry, "--telemetry"});
      paths.push_back({outputs.summary, "--summary"});
    }
    if (!view.record.empty()) paths.push_back({view.record, "--record"});
    CheckOutputPaths(paths);
    // The display (exit 2 without one), then the flight and its outputs.
    ViewerWindow window(fleet, view);
    ViewerSession session(fleet, options, outputs);
    const RunSummary result = window.Run(session);
    if (result.diverged) return kExitDiverged;
    return result.safety.stopped ? kExitCollision : kExitOk;
  });
}

}  // namespace formation::cli
