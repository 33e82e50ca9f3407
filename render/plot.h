// The paper's figures from a recorded run: trajectories, speeds, headings, formation error and
// delay against time, as PNGs drawn with PLplot's pngcairo device.
//
// PLplot keeps global state; every call here is serialized by one process-wide mutex, each figure
// is drawn on its own stream (plinit ... plend1), and nothing is ever written to stdout.
#ifndef FORMATION_RENDER_PLOT_H_
#define FORMATION_RENDER_PLOT_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flight/telemetry.h"

namespace formation {

// A change of the fleet's mode (the summary's `events`): when, what, and every drone's slot after
// it, in telemetry drone order.
struct PlotEvent {
  double t = 0;
  std::string entry;
  std::vector<Eigen::Vector2d> offsets;
};

struct FigureInputs {
  Telemetry telemetry;
  std::vector<Eigen::Vector2d> offsets;  // Delta_i in telemetry drone order [m]
  Eigen::Vector2d target_velocity = Eigen::Vector2d::Zero();  // xi* [m/s]
  // Each drone's colour in the model (drone_colours.h), in telemetry drone order; empty: a
  // fixed palette.
  std::vector<std::array<std::uint8_t, 3>> colours;
  // Over packets with a burst cap: the hard bound l_max + (K + 1) / f on the age of information
  // (link.h), from the summary's `delay` and `network`; nullopt otherwise.
  std::optional<double> worst_case_age_s;
  // The summary's safety.margin_m: the gap a pair keeps on top of its collision radii [m].
  std::optional<double> safety_margin_m;
  // The flight's events (summary `events`), in time order: the formation error after each uses
  // its slots and the telemetry's active drones (N_status), and the error figure marks each.
  std::vector<PlotEvent> events;
};

// Figure size in pixels.
inline constexpr int kFigureWidth = 1200;
inline constexpr int kFigureHeight = 800;

// The summary JSON that `run` writes beside the telemetry: <folder of telemetry_csv>/summary.json.
std::string DefaultSummaryPath(const std::string& telemetry_csv);

// Reads `offsets` ([[x, y], ...] in drone order), `target_velocity` ([vx, vy]) and, if present,
// `colours` ([[r, g, b], ...] in [0, 1], the model's drone colours) and `network` (its
// `broadcast_rate_hz`, `loss` and `jitter` with the run's `delay`: the worst-case age) from the
// run's summary JSON. If
// the summary has `drones` (names), the offsets are matched to the telemetry's drones by name.
// Throws InputError naming the file and the key on any problem.
FigureInputs LoadFigureInputs(Telemetry telemetry, const std::string& summary_json);

// Reads the telemetry CSV and its summary; an empty summary_json means DefaultSummaryPath().
FigureInputs LoadFigureInputs(const std::string& telemetry_csv, const std::string& summary_json);

// Writes the five figures into out_dir (created if missing) and returns their paths, in order:
// trajectories.png, speed.png, heading.png, formation_error.png, delay.png, and a sixth,
// age_of_information.png, when the telemetry has the N_aoi columns of a fleet over packets
// (each drone's largest age over its in-links, with the worst-case bound as a dashed line when
// the network has one), and separation.png when the telemetry has the min_clearance column (the
// smallest gap between two drones' collision circles, with the safety margin dashed: below it a
// pair is inside its safety distance, below 0 it collides). Each PNG is written
// to a temporary name in out_dir and renamed into place. Throws InputError if out_dir cannot be
// created or written, or if the inputs are inconsistent (no samples, drone counts that differ).
std::vector<std::string> WriteFigures(const FigureInputs& in, const std::string& out_dir);

// The colour of drone i in every figure (8-bit RGB): in.colours[i], the model's; without them
// a fixed palette that repeats after 10 drones.
std::array<std::uint8_t, 3> DroneColour(const FigureInputs& in, size_t i);

}  // namespace formation

#endif  // FORMATION_RENDER_PLOT_H_
