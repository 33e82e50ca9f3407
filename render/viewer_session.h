// The viewer's flight, without the window: a Flight (flight/flight_loop.h) stepped at whatever
// pace the window asks, the selected drone's push applied before each step (viewer_push.h), its
// telemetry streamed to --telemetry (and its summary to --summary when it closes) and its last
// seconds kept in memory, from which each frame is made exactly as the video makes its frames
// (frame_plan.h: MakeFrameState, LossFlash, CameraTargetAt). No OpenGL: the tests fly it
// headless.
//
// A reset starts a new Flight from the keyframe; its outputs start again, so that the files hold
// the flight shown when the window closes.
#ifndef FORMATION_RENDER_VIEWER_SESSION_H_
#define FORMATION_RENDER_VIEWER_SESSION_H_

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "fleet/model.h"
#include "flight/flight_loop.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"
#include "frame_plan.h"
#include "viewer_push.h"

namespace formation {

struct ViewerOutputs {
  std::string telemetry;  // the CSV; empty: none written
  std::string summary;    // the JSON (with a telemetry only)
};

class ViewerSession {
 public:
  using Clock = std::chrono::steady_clock;

  // `options` validated by the caller (ValidateSimulationOptions); record_pushes is set here.
  ViewerSession(const Fleet& fleet, const SimulationOptions& options, const ViewerOutputs& outputs);
  ~ViewerSession();

  // Steps the flight until `steps` steps are flown (-1: no bound), it ends, its latest telemetry
  // row reaches `until` [s] or the clock passes `deadline` (read every 16 steps). Returns the
  // steps flown.
  long Advance(long steps, double until, Clock::time_point deadline);
  bool ended() const { return ended_; }
  // The latest telemetry row's time [s]: the state the window shows.
  double t() const;
  // The steps of one telemetry row (a single step of the paused viewer).
  long row_steps() const { return row_steps_; }

  // The frame of t (<= t(), within the last kKeptS seconds), as the video draws it, with the
  // camera `camera`.
  FrameState Frame(double t, const CameraPose& camera) const;
  // The video's camera target at t() (its framing of every drone and slot).
  CameraTarget CameraTargetNow(const CameraSettings& settings) const;

  // Pushes drone `drone` towards `anchor` from the next step on, until StopPush.
  void Push(int drone, const PushAnchor& anchor);
  void StopPush();
  int pushed() const { return pushed_; }  // -1: none
  // The force on the pushed drone at the last step flown [N]; 0 without a push.
  Eigen::Vector2d push_force() const;

  // Drone `drone` fails (its controller off: it coasts, greyed) or a failed drone comes back, from
  // the next step on, as the schedule's fail and revive do (fleet/events.h). Returns the
  // summary's entry; InputError when it cannot (not active, resp. not failed).
  std::string FailDrone(int drone);
  std::string ReviveDrone(int drone);

  void Reset();
  // Ends the flight where it is (its summary's end time: t()), writes the outputs if any were
  // asked and prints its one-line result (WriteRunOutputs). Once.
  const RunSummary& Close();

  const Fleet& fleet() const { return fleet_; }
  const SimulationOptions& options() const { return options_; }
  const RunSummary& summary() const { return *summary_; }
  // How many seconds of rows are kept: the trails', the camera's and the loss flashes' reach.
  static constexpr double kKeptS = 12;

 private:
  class Recent;  // the last kKeptS seconds of rows
  void Start();

  const Fleet& fleet_;
  SimulationOptions options_;
  ViewerOutputs outputs_;
  double aoi_red_s_ = 0;     // the age drawn red on the links
  double loss_flash_s_ = 0;  // how long a link glows after a loss
  long row_steps_ = 1;
  std::unique_ptr<Recent> recent_;
  std::unique_ptr<TelemetryCsvWriter> csv_;
  std::unique_ptr<TelemetryFanOut> sink_;
  std::unique_ptr<RunSummary> summary_;
  std::unique_ptr<Flight> flight_;
  long k_ = 0;  // the step about to run
  bool ended_ = false;
  bool closed_ = false;
  int pushed_ = -1;
  PushAnchor anchor_;
};

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_SESSION_H_
