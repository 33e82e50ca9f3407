// The viewer's parts that need no window (render/viewer_*.h): its clock, camera, push, session
// and recording, and its controls table. The window itself is tested under Xvfb (tests/view/).
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "base/errors.h"
#include "fleet/model.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"
#include "render_video.h"
#include "support/mujoco_guard.h"
#include "support/render_test_util.h"
#include "viewer_camera.h"
#include "viewer_clock.h"
#include "viewer_controls.h"
#include "viewer_push.h"
#include "viewer_recording.h"
#include "viewer_session.h"

namespace formation {
namespace {

using testing::TempDir;

const Fleet& Pentagon() {
  static const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  return fleet;
}

bool Same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

const auto kNoDeadline = ViewerSession::Clock::time_point::max();

// --- the clock ---

TEST(ViewerClockTest, RealTimeOwesOneStepPerTimestepOfWallTimeCarryingTheFraction) {
  ViewerClock clock(0.001, 1);
  EXPECT_EQ(clock.Owed(0.0165), 16);  // 16.5 steps: 16 now, the half carried
  clock.Flown(16, 0.0165);
  EXPECT_EQ(clock.Owed(0.0165), 17);  // 0.5 + 16.5
  clock.Flown(17, 0.0165);
  ViewerClock ten(0.001, 10);
  EXPECT_EQ(ten.Owed(0.01), 100);
  ViewerClock slow(0.001, 0.1);
  EXPECT_EQ(slow.Owed(0.01), 1);
}

TEST(ViewerClockTest, AStallIsNotCaughtUpAndWhatWasNotFlownIsForgotten) {
  ViewerClock clock(0.001, 1);
  EXPECT_EQ(clock.Owed(5.0), std::lround(kMaxCatchUpS / 0.001));  // 5 s of stall: 0.25 s owed
  clock.Flown(100, 5.0);          // the budget ran out after 100 steps
  EXPECT_EQ(clock.Owed(0.0), 1);  // at most one step carried, not 150
}

TEST(ViewerClockTest, PausedOwesNothingAndMaxOwesWithoutBound) {
  ViewerClock clock(0.001, 1);
  clock.TogglePause();
  EXPECT_TRUE(clock.paused());
  EXPECT_EQ(clock.Owed(1.0), 0);
  EXPECT_EQ(clock.Label(), "paused");
  clock.TogglePause();
  clock.ToggleMax();
  EXPECT_EQ(clock.Owed(0.01), -1);
  EXPECT_EQ(clock.Label(), "max");
  clock.ToggleMax();  // back to x1
  EXPECT_EQ(clock.Label(), "x1");
}

TEST(ViewerClockTest, SpeedsStepThroughTheTableAndStopAtItsEnds) {
  ViewerClock clock(0.001, 1);
  clock.Faster();
  EXPECT_EQ(clock.Label(), "x2");
  for (int i = 0; i < 10; ++i) clock.Faster();
  EXPECT_EQ(clock.speed(), 10);
  for (int i = 0; i < 10; ++i) clock.Slower();
  EXPECT_EQ(clock.speed(), 0.1);
  EXPECT_EQ(clock.Label(), "x0.1");
  clock.RealTime();
  EXPECT_EQ(clock.speed(), 1);
  EXPECT_EQ(ParseViewerSpeed("0.5", "--speed"), 0.5);
  EXPECT_EQ(ParseViewerSpeed("max", "--speed"), 0);
  EXPECT_THROW(ParseViewerSpeed("3", "--speed"), InputError);
  EXPECT_THROW(ParseViewerSpeed("fast", "--speed"), InputError);
}

TEST(ViewerClockTest, AchievedSpeedIsSimulatedOverWallTime) {
  ViewerClock clock(0.001, 1);
  for (int i = 0; i < 8; ++i) clock.Flown(50, 0.125);  // 0.4 s flown in 1 s of wall time
  EXPECT_NEAR(clock.achieved_speed(), 0.4, 1e-12);
}

// --- the camera ---

CameraSettings Settings() {
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  return CameraSettingsFor(Pentagon(), options);
}

TEST(ViewerCameraTest, FollowingAFleetAtConstantVelocityKeepsUpWithIt) {
  ViewerCamera camera(Settings());
  CameraTarget target{{0, 600}, {35, 35}, 120};
  camera.Follow(target, 0);
  for (int k = 0; k < 600; ++k) {  // 20 s at 30 frames a second
    target.centre += target.velocity / 30;
    camera.Follow(target, 1.0 / 30);
  }
  EXPECT_NEAR((camera.velocity() - target.velocity).norm(), 0, 1e-6);
  EXPECT_NEAR(camera.pose().distance, 120, 1e-3);
  // The look-at point leads the centre by the video's look-ahead, whatever the speed (within the
  // follower's discrete lag: its substeps).
  CameraFollower still(target, 120);
  EXPECT_NEAR((camera.pose().lookat - still.Pose(camera.settings()).lookat).norm(), 0, 0.2);
}

TEST(ViewerCameraTest, PanningMovesTheGroundWithTheMouseAndFreesTheCamera) {
  ViewerCamera camera(Settings());
  camera.Follow({{0, 600}, {0, 0}, 100}, 0);
  const CameraPose before = camera.pose();
  camera.Pan(0.1, 0);  // a tenth of the window height to the right
  EXPECT_FALSE(camera.following());
  const CameraPose after = camera.pose();
  const double h = 2 * before.distance * std::tan(0.5 * Settings().fovy_deg * M_PI / 180);
  EXPECT_NEAR((after.lookat - before.lookat).norm(), 0.1 * h, 1e-9);
  // Dragged right, the ground follows the mouse: the look-at point goes the other way, to the
  // screen's left (looking along the azimuth, right is (sin az, -cos az)).
  const double az = before.azimuth_deg * M_PI / 180;
  EXPECT_LT((after.lookat - before.lookat).dot(Eigen::Vector2d(std::sin(az), -std::cos(az))), 0);
  EXPECT_EQ(camera.velocity(), Eigen::Vector2d::Zero());
  camera.ToggleFollow();
  EXPECT_TRUE(camera.following());
}

TEST(ViewerCameraTest, RotationKeepsLookingDownAndZoomScalesTheDistance) {
  ViewerCamera camera(Settings());
  camera.Follow({{0, 600}, {0, 0}, 100}, 0);
  camera.Rotate(0.5, 0);
  EXPECT_NEAR(camera.pose().azimuth_deg, std::remainder(Settings().azimuth_deg - 90, 360), 1e-9);
  camera.Rotate(0, 5);
  EXPECT_EQ(camera.pose().elevation_deg, -89);
  camera.Rotate(0, -5);
  EXPECT_EQ(camera.pose().elevation_deg, -5);
  const double d = camera.pose().distance;
  camera.Zoom(1);
  EXPECT_NEAR(camera.pose().distance, d / 1.1, 1e-9);
}

// --- the push ---

// A flight of the pentagon through the session, `steps` steps after t = 0.
std::unique_ptr<ViewerSession> Session(const ViewerOutputs& outputs = {},
                                       PhysicsPath physics = PhysicsPath::kIslands) {
  SimulationOptions options;
  options.duration_s = 10;
  options.physics = physics;
  ValidateSimulationOptions(Pentagon(), options);
  return std::make_unique<ViewerSession>(Pentagon(), options, outputs);
}

TEST(ViewerPushTest, TheForceIsMuJoCosPerturbationSpringRelativeToTheAnchor) {
  SimulationOptions options;
  options.duration_s = 1;
  ValidateSimulationOptions(Pentagon(), options);
  TelemetryRecorder sink;
  RunSummary summary;
  Flight flight(Pentagon(), options, sink, summary);
  for (int k = 0; k < 10; ++k) flight.Step();
  const DroneSlot& slot = flight.slots()[1];
  const Drone& drone = *slot.drone;
  const Eigen::Vector2d x(slot.data->qpos[drone.qpos_x], slot.data->qpos[drone.qpos_y]);
  const Eigen::Vector2d v(slot.data->qvel[drone.dof_x], slot.data->qvel[drone.dof_y]);
  const PushAnchor anchor{x + Eigen::Vector2d(2, -1), v, 0.5};
  const double k = slot.model->vis.map.stiffness;
  const double m = 1 / slot.model->body_invweight0[2 * drone.body];
  EXPECT_NEAR(m, 1.5 * drone.mass, 1e-9);  // two of its three directions slide: 3 m / 2
  // Moving with the drone, 2 m off it: the spring alone.
  const Eigen::Vector2d f = PushForce(slot, anchor, 0.5);
  EXPECT_NEAR((f - k * m * Eigen::Vector2d(2, -1)).norm(), 0, 1e-9);
  // An anchor set 0.1 s earlier has moved on with its velocity since: the same force.
  const PushAnchor earlier{anchor.position - 0.1 * v, v, 0.4};
  EXPECT_NEAR((PushForce(slot, earlier, 0.5) - f).norm(), 0, 1e-6);
  // An anchor at rest on the drone: only the damping, against the drone's velocity.
  const Eigen::Vector2d brake = PushForce(slot, {x, Eigen::Vector2d::Zero(), 0}, 0);
  EXPECT_NEAR((brake + std::sqrt(k) * m * v).norm(), 0, 1e-9);
  ApplyPush(slot, anchor, 0.5);
  const mjtNum* applied = slot.data->xfrc_applied + 6 * drone.body;
  EXPECT_EQ(applied[0], f.x());
  EXPECT_EQ(applied[1], f.y());
  for (int a = 2; a < 6; ++a) EXPECT_EQ(applied[a], 0);
  ReleasePush(slot);
  for (int a = 0; a < 6; ++a) EXPECT_EQ(applied[a], 0);
}

// --- the session ---

TEST(ViewerSessionTest, UntouchedItFliesTheFlightOfRunBitForBit) {
  TempDir dir("viewer_session");
  const ViewerOutputs outputs{(dir.path() / "view.csv").string(),
                              (dir.path() / "view.json").string()};
  auto session = Session(outputs);
  // In uneven pieces, as a window asks.
  for (long steps : {1L, 17L, 250L, 3L, 4000L}) session->Advance(steps, INFINITY, kNoDeadline);
  session->Advance(-1, INFINITY, kNoDeadline);
  EXPECT_TRUE(session->ended());
  EXPECT_EQ(session->t(), 10);
  session->Close();
  SimulationOptions options;
  options.duration_s = 10;
  const RunResult run = Simulate(Pentagon(), options);
  const Telemetry view = ReadTelemetryCsv(outputs.telemetry);
  ASSERT_TRUE(view.pushes);
  ASSERT_EQ(view.samples.size(), run.telemetry.samples.size());
  for (size_t k = 0; k < view.samples.size(); ++k) {
    for (int i = 0; i < 5; ++i) {
      const DroneSample& a = view.samples[k].drones[i];
      const DroneSample& b = run.telemetry.samples[k].drones[i];
      // The CSV keeps 12 significant digits.
      ASSERT_NEAR(a.x, b.x, 1e-9 * std::abs(b.x) + 1e-12) << "t = " << view.samples[k].t;
      ASSERT_NEAR(a.y, b.y, 1e-9 * std::abs(b.y) + 1e-12);
      ASSERT_EQ(view.samples[k].push[i].fx, 0);
    }
  }
  EXPECT_TRUE(std::filesystem::exists(outputs.summary));
}

TEST(ViewerSessionTest, APushActsThroughThePhysicsOfTheDronesOwnDataAndIsRecorded) {
  for (PhysicsPath physics : {PhysicsPath::kIslands, PhysicsPath::kSingle}) {
    auto pushed = Session({}, physics);
    auto untouched = Session({}, physics);
    pushed->Advance(1000, INFINITY, kNoDeadline);
    untouched->Advance(1000, INFINITY, kNoDeadline);
    const FrameState at1 = pushed->Frame(pushed->t(), {});
    const DroneSample& d = at1.sample.drones[3];
    // Pulled 10 m to the side of its heading, the anchor moving with the fleet.
    const Eigen::Vector2d side(-std::sin(d.theta), std::cos(d.theta));
    pushed->Push(3, {Eigen::Vector2d(d.x, d.y) + 10 * side,
                     d.v * Eigen::Vector2d(std::cos(d.theta), std::sin(d.theta)), pushed->t()});
    pushed->Advance(500, INFINITY, kNoDeadline);
    EXPECT_GT(pushed->push_force().norm(), 100);
    pushed->StopPush();
    EXPECT_EQ(pushed->push_force().norm(), 0);
    pushed->Advance(500, INFINITY, kNoDeadline);
    untouched->Advance(1000, INFINITY, kNoDeadline);
    const FrameState a = pushed->Frame(pushed->t(), {});
    const FrameState b = untouched->Frame(untouched->t(), {});
    ASSERT_EQ(a.t, b.t);
    const double moved = std::hypot(a.sample.drones[3].x - b.sample.drones[3].x,
                                    a.sample.drones[3].y - b.sample.drones[3].y);
    EXPECT_GT(moved, 1) << "physics " << static_cast<int>(physics);
    // The twin: a drone not pushed has only the consensus's answer to move it, far less.
    const double other = std::hypot(a.sample.drones[0].x - b.sample.drones[0].x,
                                    a.sample.drones[0].y - b.sample.drones[0].y);
    EXPECT_LT(other, moved);
  }
}

// The fail and revive keys: the selected drone's controller goes off (its status failed in the
// frames, which the renderer greys, and in the summary's events) and comes back; a second fail
// of a failed drone, or a revive of an active one, is refused with nothing changed.
TEST(ViewerSessionTest, FailAndReviveChangeTheFleetFromTheNextStep) {
  auto session = Session();
  session->Advance(1000, INFINITY, kNoDeadline);
  EXPECT_EQ(session->Frame(session->t(), {}).sample.status.at(2), 0);
  EXPECT_EQ(session->FailDrone(2), "fail d3 (viewer)");
  EXPECT_THROW(session->FailDrone(2), InputError);
  session->Advance(1000, INFINITY, kNoDeadline);
  const FrameState failed = session->Frame(session->t(), {});
  EXPECT_EQ(failed.sample.status.at(2), 1);
  EXPECT_EQ(failed.sample.drones[2].torque, 0);
  EXPECT_EQ(failed.sample.drones[2].thrust_rate, 0);
  EXPECT_THROW(session->ReviveDrone(0), InputError);
  EXPECT_EQ(session->ReviveDrone(2), "revive d3 (viewer)");
  session->Advance(1000, INFINITY, kNoDeadline);
  EXPECT_EQ(session->Frame(session->t(), {}).sample.status.at(2), 0);
  const RunSummary& summary = session->Close();
  ASSERT_EQ(summary.events.size(), 2u);
  EXPECT_NEAR(summary.events[0].t, 1.0, 1.5e-3);  // the next step after the first second
  EXPECT_NE(summary.events[0].change.find("d3 failed"), std::string::npos);
  EXPECT_NE(summary.events[1].change.find("d3 revived"), std::string::npos);
}

TEST(ViewerSessionTest, AdvanceStopsAtTheRowOfTheGivenTimeAndAtTheDeadline) {
  auto session = Session();
  EXPECT_EQ(session->t(), 0);  // the row at t = 0 is there before any step
  session->Advance(-1, 0.333, kNoDeadline);
  EXPECT_NEAR(session->t(), 0.34, 1e-9);  // the first row at or after 0.333 s
  EXPECT_EQ(session->row_steps(), 10);
  const long flown = session->Advance(-1, INFINITY, ViewerSession::Clock::now());
  EXPECT_LE(flown, 16);  // the deadline is read every 16 steps
  EXPECT_FALSE(session->ended());
}

TEST(ViewerSessionTest, AResetFliesAgainFromTheStartAndTheOutputsHoldTheLastFlight) {
  TempDir dir("viewer_reset");
  const ViewerOutputs outputs{(dir.path() / "view.csv").string(),
                              (dir.path() / "view.json").string()};
  auto session = Session(outputs);
  session->Advance(3000, INFINITY, kNoDeadline);
  const double first = session->Frame(session->t(), {}).sample.drones[0].x;
  session->Reset();
  EXPECT_EQ(session->t(), 0);
  session->Advance(1500, INFINITY, kNoDeadline);
  session->Close();
  const Telemetry written = ReadTelemetryCsv(outputs.telemetry);
  EXPECT_EQ(written.samples.front().t, 0);
  EXPECT_NEAR(written.samples.back().t, 1.5, 1e-9);
  EXPECT_NE(written.samples.back().drones[0].x, first);
}

TEST(ViewerSessionTest, FramesAreTheVideosFramesOfTheRowsKept) {
  auto session = Session();
  session->Advance(4000, INFINITY, kNoDeadline);
  CameraPose camera;
  camera.distance = 150;
  const FrameState frame = session->Frame(3.5, camera);
  // The video's frame of the same rows: MakeFrameState on the flight's telemetry.
  SimulationOptions options;
  options.duration_s = 10;
  const RunResult run = Simulate(Pentagon(), options);
  const FrameState video = MakeFrameState(run.telemetry, Pentagon().offsets,
                                          Pentagon().target_velocity, 3.5, camera, {});
  ASSERT_EQ(frame.trails.size(), video.trails.size());
  for (size_t i = 0; i < frame.trails.size(); ++i) {
    ASSERT_EQ(frame.trails[i].size(), video.trails[i].size());
    for (size_t k = 0; k < frame.trails[i].size(); ++k) {
      EXPECT_TRUE(Same(frame.trails[i][k].x(), video.trails[i][k].x()));
    }
  }
  EXPECT_TRUE(Same(frame.metrics.formation_error_m, video.metrics.formation_error_m));
  EXPECT_EQ(frame.aoi_red_s, 0.15);  // reading continuously: the delay law's peak
}

// --- the recording ---

TEST(ViewerRecordingTest, AFlightIsFrameCountFramesAtOnePerSimulatedFrameTime) {
  TempDir dir("viewer_recording");
  const std::string path = (dir.path() / "view.mp4").string();
  ViewerRecording recording(path, 64, 48, 10, 2.0);
  std::vector<std::uint8_t> frame(64 * 48 * 3, 90);
  int frames = 0;
  while (std::isfinite(recording.next_t())) {
    EXPECT_NEAR(recording.next_t(), frames / 10.0, 1e-12);
    recording.Add(frame.data());
    ++frames;
  }
  EXPECT_EQ(frames, FrameCount(2.0, 10));
  recording.NewFlight();  // a reset: the next flight's frames from its t = 0
  EXPECT_EQ(recording.next_t(), 0);
  recording.Add(frame.data());
  EXPECT_FALSE(std::filesystem::exists(path));  // a temporary file until it is finished
  recording.Finish();
  EXPECT_EQ(testing::ProbeVideo(path)["nb_read_frames"], std::to_string(frames + 1));
}

TEST(ViewerRecordingTest, ABadNameOrSizeIsAnInputErrorNamingTheFlag) {
  TempDir dir("viewer_recording_bad");
  try {
    ViewerRecording((dir.path() / "view.avi").string(), 64, 48, 10, 1);
    FAIL() << "an .avi was taken";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--record"), std::string::npos) << error.what();
  }
  EXPECT_THROW(ViewerRecording((dir.path() / "v.mp4").string(), 65, 48, 10, 1), InputError);
  EXPECT_THROW(ViewerRecording((dir.path() / "v.mp4").string(), 64, 48, 0, 1), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// --- the controls ---

TEST(ViewerControlsTest, EveryControlIsDescribedAndTheWindowsListFitsMjrOverlay) {
  size_t inputs = 0, actions = 0;
  for (const ViewerControl& c : ViewerControls()) {
    EXPECT_GT(std::strlen(c.input), 0u);
    EXPECT_GT(std::strlen(c.action), 0u);
    inputs += std::strlen(c.input) + 1;
    actions += std::strlen(c.action) + 1;
  }
  // mjr_overlay draws at most mjMAXOVERLAY characters of a column (and cuts the rest).
  EXPECT_LT(inputs, static_cast<size_t>(mjMAXOVERLAY));
  EXPECT_LT(actions, static_cast<size_t>(mjMAXOVERLAY));
  const std::string text = ViewerControlsText();
  EXPECT_NE(text.find("  space "), std::string::npos);
  EXPECT_NE(text.find("ctrl + drag"), std::string::npos);
}

}  // namespace
}  // namespace formation
