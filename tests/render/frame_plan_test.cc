// What each frame shows, without OpenGL: interpolation, trails, and the camera (smooth, no lag,
// frames every drone).
#include "frame_plan.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>

#include "fleet/fleet_generator.h"
#include "fleet/model.h"
#include "progress.h"
#include "synthetic_telemetry.h"

namespace formation {
namespace {

const std::string kModel = std::string(FORMATION_SOURCE_DIR) + "/models/pentagon5.xml";

Telemetry TwoSamples() {
  Telemetry t;
  t.drone_names = {"a"};
  TelemetrySample s0, s1;
  s0.t = 1.0;
  s0.tau = 0.1;
  s0.drones = {DroneSample{.x = 0, .y = 10, .theta = 0, .v = 2}};
  s1.t = 2.0;
  s1.tau = 0.3;
  s1.drones = {DroneSample{.x = 4, .y = 20, .theta = 7, .v = 4}};
  t.samples = {s0, s1};
  return t;
}

TEST(FramePlanTest, InterpolatesLinearlyBetweenTheBracketingSamples) {
  const Telemetry t = TwoSamples();
  const TelemetrySample mid = InterpolateTelemetry(t, 1.25);
  EXPECT_DOUBLE_EQ(mid.t, 1.25);
  EXPECT_DOUBLE_EQ(mid.tau, 0.15);
  EXPECT_DOUBLE_EQ(mid.drones[0].x, 1.0);
  EXPECT_DOUBLE_EQ(mid.drones[0].y, 12.5);
  EXPECT_DOUBLE_EQ(mid.drones[0].theta, 1.75);  // unwrapped angles interpolate as numbers
  EXPECT_DOUBLE_EQ(mid.drones[0].v, 2.5);
  EXPECT_DOUBLE_EQ(InterpolateTelemetry(t, 0.0).drones[0].x, 0.0);  // held before the start
  EXPECT_DOUBLE_EQ(InterpolateTelemetry(t, 9.0).drones[0].x, 4.0);  // and after the end
}

// Over packets the age interpolates and the loss count holds the earlier sample's.
TEST(FramePlanTest, InterpolatesTheAgeAndHoldsTheLossCount) {
  Telemetry t = TwoSamples();
  t.samples[0].network = {{0.02, 3}};
  t.samples[1].network = {{0.06, 4}};
  const TelemetrySample mid = InterpolateTelemetry(t, 1.25);
  ASSERT_EQ(mid.network.size(), 1u);
  EXPECT_DOUBLE_EQ(mid.network[0].aoi, 0.03);
  EXPECT_EQ(mid.network[0].lost, 3);
  EXPECT_EQ(InterpolateTelemetry(t, 2.0).network[0].lost, 4);
  EXPECT_TRUE(InterpolateTelemetry(TwoSamples(), 1.25).network.empty());  // continuous reading
}

// A receiver's links flash for flash_s after the sample at which its loss count rose.
TEST(FramePlanTest, LossFlashFadesAfterTheSampleWhereALossShows) {
  Telemetry t;
  t.drone_names = {"a", "b"};
  for (int k = 0; k <= 20; ++k) {
    TelemetrySample s;
    s.t = 0.01 * k;
    s.drones.resize(2);
    s.network = {{0.05, k >= 10 ? 1 : 0}, {0.05, 0}};  // a loses a packet at t = 0.1
    t.samples.push_back(s);
  }
  EXPECT_DOUBLE_EQ(LossFlash(t, 0.1, 0.05)[0], 1.0);
  EXPECT_NEAR(LossFlash(t, 0.12, 0.05)[0], 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(LossFlash(t, 0.16, 0.05)[0], 0.0);  // out again after flash_s
  EXPECT_DOUBLE_EQ(LossFlash(t, 0.09, 0.05)[0], 0.0);  // nothing before the loss
  EXPECT_DOUBLE_EQ(LossFlash(t, 0.12, 0.05)[1], 0.0);  // b lost nothing
  EXPECT_TRUE(LossFlash(TwoSamples(), 1.5, 0.05).empty());
}

TEST(FramePlanTest, FrameCountCoversTheDurationAtTheFrameRate) {
  EXPECT_EQ(FrameCount(3.0, 30), 90);
  EXPECT_EQ(FrameCount(60.0, 30), 1800);
  EXPECT_EQ(FrameCount(0.0, 30), 0);
}

class FramePlanFleetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fleet_ = new Fleet(LoadFleet(kModel)); }
  static void TearDownTestSuite() { delete fleet_; }
  static inline Fleet* fleet_ = nullptr;
};

TEST_F(FramePlanFleetTest, TrailsStartEmptyAndGrowUpToTheirLength) {
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 20.0);
  EXPECT_EQ(TrailPoints(t, 0, 0.0, 10, 0.2).size(), 1u);  // no segment yet
  const auto at3 = TrailPoints(t, 0, 3.0, 10, 0.2);
  EXPECT_EQ(at3.size(), 16u);  // 0, 0.2, ..., 2.8, 3.0
  const auto at20 = TrailPoints(t, 0, 20.0, 10, 0.2);
  EXPECT_EQ(at20.size(), 51u);  // 10 s of history
  const TelemetrySample now = InterpolateTelemetry(t, 20.0);
  EXPECT_NEAR((at20.back() - Eigen::Vector2d(now.drones[0].x, now.drones[0].y)).norm(), 0, 1e-9);
  const TelemetrySample then = InterpolateTelemetry(t, 10.0);
  EXPECT_NEAR((at20.front() - Eigen::Vector2d(then.drones[0].x, then.drones[0].y)).norm(), 0, 1e-9);
}

// Largest frame-to-frame change of the look-at velocity [m/frame^2]: jitter.
double Jitter(const std::vector<Eigen::Vector2d>& path) {
  double worst = 0;
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    worst = std::max(worst, (path[k + 1] - 2 * path[k] + path[k - 1]).norm());
  }
  return worst;
}

Eigen::Vector2d Centroid(const TelemetrySample& s) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const DroneSample& d : s.drones) c += Eigen::Vector2d(d.x, d.y);
  return c / s.drones.size();
}

// Telemetry with deterministic position noise of +-2 m on every sample.
Telemetry Noisy(Telemetry t) {
  unsigned state = 12345;
  for (auto& s : t.samples) {
    for (auto& d : s.drones) {
      state = state * 1103515245u + 12345u;
      d.x += 4.0 * ((state >> 8) % 1000) / 1000.0 - 2.0;
      state = state * 1103515245u + 12345u;
      d.y += 4.0 * ((state >> 8) % 1000) / 1000.0 - 2.0;
    }
  }
  return t;
}

TEST_F(FramePlanFleetTest, CameraIsSmoothWhereTheRawCentroidJitters) {
  const Telemetry t = Noisy(SyntheticConvergingTelemetry(*fleet_, 10.0));
  const int count = FrameCount(10.0, 30);
  const auto poses = PlanCamera(t, fleet_->offsets, 0, 30, count, CameraSettings{});
  std::vector<Eigen::Vector2d> camera, raw;
  for (int k = 0; k < count; ++k) {
    camera.push_back(poses[k].lookat);
    raw.push_back(Centroid(InterpolateTelemetry(t, k / 30.0)));
  }
  EXPECT_LT(Jitter(camera), 0.02);
  EXPECT_GT(Jitter(raw), 0.5);  // the twin: following the raw centroid would shake
  double zoom_jitter = 0;
  for (int k = 1; k + 1 < count; ++k) {
    zoom_jitter = std::max(zoom_jitter, std::abs(poses[k + 1].distance - 2 * poses[k].distance +
                                                 poses[k - 1].distance));
  }
  EXPECT_LT(zoom_jitter, 0.1);
}

TEST_F(FramePlanFleetTest, CameraFollowsTheCentroidWithoutLag) {
  // The synthetic centroid flies at 50 m/s: a plain low-pass filter would trail it by tens of m.
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 20.0);
  const int count = FrameCount(20.0, 30);
  const auto poses = PlanCamera(t, fleet_->offsets, 0, 30, count, CameraSettings{});
  for (int k = 0; k < count; k += 10) {
    EXPECT_LT((poses[k].lookat - Centroid(InterpolateTelemetry(t, k / 30.0))).norm(), 1.0)
        << "frame " << k;
  }
  EXPECT_GT((poses.back().lookat - poses.front().lookat).norm(), 900);
}

// The free camera's frame: its axes, its eye and tan(fovy / 2).
struct CameraBasis {
  Eigen::Vector3d forward, up, right, eye;
  double tan_half;
};

CameraBasis Basis(const CameraPose& pose, const CameraSettings& settings, double altitude) {
  const double az = pose.azimuth_deg * std::numbers::pi / 180;
  const double el = pose.elevation_deg * std::numbers::pi / 180;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az),
                           std::cos(el));
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d eye =
      Eigen::Vector3d(pose.lookat.x(), pose.lookat.y(), altitude) - pose.distance * forward;
  const double tan_half = std::tan(settings.fovy_deg * std::numbers::pi / 360);
  return {forward, up, right, eye, tan_half};
}

// Every drone and slot projects inside the picture for the camera of MuJoCo's free camera.
bool AllInView(const TelemetrySample& s, const std::vector<Eigen::Vector2d>& offsets,
               const CameraPose& pose, const CameraSettings& settings, double altitude,
               double top = 0.95) {
  const auto [forward, up, right, eye, tan_half] = Basis(pose, settings, altitude);
  auto inside = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector3d v = Eigen::Vector3d(p.x(), p.y(), altitude) - eye;
    const double z = v.dot(forward);
    const double y = v.dot(up) / (z * tan_half);
    return z > 0 && y < top && y > -0.95 &&
           std::abs(v.dot(right) / (z * tan_half * settings.aspect)) < 0.95;
  };
  const Eigen::Vector2d slot_centroid = SlotCentroid(s, offsets);
  for (size_t i = 0; i < s.drones.size(); ++i) {
    if (!inside({s.drones[i].x, s.drones[i].y}) || !inside(slot_centroid + offsets[i])) {
      return false;
    }
  }
  return true;
}

TEST_F(FramePlanFleetTest, CameraFramesEveryDroneAndSlot) {
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 10.0);
  const int count = FrameCount(10.0, 30);
  CameraSettings settings;
  const auto poses = PlanCamera(t, fleet_->offsets, 0, 30, count, settings);
  for (int k = 0; k < count; ++k) {
    ASSERT_TRUE(
        AllInView(InterpolateTelemetry(t, k / 30.0), fleet_->offsets, poses[k], settings, 10))
        << "frame " << k;
  }
  // The twin: a camera with too little margin loses drones, and the check sees it.
  CameraSettings tight = settings;
  tight.margin = 0.5;
  tight.pad_m = 0;
  const auto close = PlanCamera(t, fleet_->offsets, 0, 30, count, tight);
  EXPECT_FALSE(AllInView(InterpolateTelemetry(t, 0), fleet_->offsets, close[0], tight, 10));
}

TEST_F(FramePlanFleetTest, CameraKeepsTheHudBandFree) {
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 10.0);
  const int count = FrameCount(10.0, 30);
  CameraSettings settings;
  settings.top_reserved = 0.25;  // the top quarter: normalized y above 0.5
  const auto poses = PlanCamera(t, fleet_->offsets, 0, 30, count, settings);
  for (int k = 0; k < count; ++k) {
    ASSERT_TRUE(
        AllInView(InterpolateTelemetry(t, k / 30.0), fleet_->offsets, poses[k], settings, 10, 0.5))
        << "frame " << k;
  }
  // The twin: the camera that ignores the band puts drones into it.
  const auto free = PlanCamera(t, fleet_->offsets, 0, 30, count, CameraSettings{});
  bool intrudes = false;
  for (int k = 0; k < count && !intrudes; ++k) {
    intrudes =
        !AllInView(InterpolateTelemetry(t, k / 30.0), fleet_->offsets, free[k], settings, 10, 0.5);
  }
  EXPECT_TRUE(intrudes);
}

TEST_F(FramePlanFleetTest, FrameStateHasSlotsTrailsAndMetrics) {
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 3.0);
  const FrameState s =
      MakeFrameState(t, fleet_->offsets, fleet_->target_velocity, 1.0, CameraPose{}, {});
  ASSERT_EQ(s.slots.size(), 5u);
  ASSERT_EQ(s.trails.size(), 5u);
  EXPECT_EQ(s.trails[0].size(), 6u);  // 0, 0.2, ..., 1.0
  EXPECT_GT(s.metrics.formation_error_m, 0);
  const Eigen::Vector2d centroid = SlotCentroid(s.sample, fleet_->offsets);
  EXPECT_NEAR((s.slots[2] - centroid - fleet_->offsets[2]).norm(), 0, 1e-9);
}

// A pass over a telemetry in memory, for TelemetryWindow.
TelemetryWindow::Next Over(const Telemetry& t) {
  auto at = std::make_shared<size_t>(0);
  return [&t, at](TelemetrySample* sample) {
    if (*at >= t.samples.size()) return false;
    *sample = t.samples[(*at)++];
    return true;
  };
}

bool SameTrails(const FrameState& a, const FrameState& b) {
  if (a.trails.size() != b.trails.size()) return false;
  for (size_t i = 0; i < a.trails.size(); ++i) {
    if (a.trails[i] != b.trails[i]) return false;
  }
  return true;
}

bool SameSample(const TelemetrySample& a, const TelemetrySample& b) {
  if (a.t != b.t || a.tau != b.tau || a.drones.size() != b.drones.size()) return false;
  for (size_t i = 0; i < a.drones.size(); ++i) {
    if (a.drones[i].x != b.drones[i].x || a.drones[i].y != b.drones[i].y ||
        a.drones[i].theta != b.drones[i].theta) {
      return false;
    }
  }
  return true;
}

// The replay's window gives every frame bit for bit what the whole telemetry gives, while it
// holds no more than the trail's length of samples.
TEST_F(FramePlanFleetTest, AWindowOfTheTelemetryMakesTheSameFrames) {
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 25.0);
  const TrailSettings trails;
  TelemetryWindow window(Over(t));
  size_t largest = 0;
  for (int k = 0; k < FrameCount(25.0, 30); ++k) {
    const double time = k / 30.0;
    window.ReadPast(time + kCameraVelocityHalfWindowS);
    const CameraTarget a = CameraTargetAt(window.telemetry(), fleet_->offsets, time, 0,
                                          window.last_time(), CameraSettings{});
    const CameraTarget b = CameraTargetAt(t, fleet_->offsets, time, 0, 25.0, CameraSettings{});
    ASSERT_TRUE(a.centre == b.centre && a.velocity == b.velocity && a.distance == b.distance)
        << "frame " << k;
    const FrameState in_window = MakeFrameState(window.telemetry(), fleet_->offsets,
                                                fleet_->target_velocity, time, {}, trails);
    const FrameState whole =
        MakeFrameState(t, fleet_->offsets, fleet_->target_velocity, time, {}, trails);
    ASSERT_TRUE(SameSample(in_window.sample, whole.sample)) << "frame " << k;
    ASSERT_TRUE(SameTrails(in_window, whole)) << "frame " << k;
    largest = std::max(largest, window.telemetry().samples.size());
    window.DropBefore(time - trails.length_s - kCameraVelocityHalfWindowS);
  }
  // 100 Hz from the previous frame's oldest trail point to this frame's camera look-ahead:
  // 10 s of trail + 2 x 0.5 s + a frame, not the 25 s read.
  EXPECT_LE(largest, static_cast<size_t>(100 * (trails.length_s + 1 + 0.1) + 3));
  EXPECT_EQ(window.samples_read(), static_cast<long>(t.samples.size()));
}

// Twin: a window that drops what the trails still need gives shorter trails, and the
// comparison sees it.
TEST_F(FramePlanFleetTest, AWindowThatDropsTooMuchLosesTrail) {
  const Telemetry t = SyntheticConvergingTelemetry(*fleet_, 15.0);
  TelemetryWindow window(Over(t));
  window.ReadPast(12.0);
  window.DropBefore(11.0);  // the trail at 12 s reaches back to 2 s
  const FrameState in_window =
      MakeFrameState(window.telemetry(), fleet_->offsets, fleet_->target_velocity, 12.0, {}, {});
  const FrameState whole =
      MakeFrameState(t, fleet_->offsets, fleet_->target_velocity, 12.0, {}, {});
  EXPECT_TRUE(SameSample(in_window.sample, whole.sample));
  EXPECT_FALSE(SameTrails(in_window, whole));
}

// ---- At swarm scale --------------------------------------------------------------------------

// A generated polygon of n drones, 9.4 m apart (swarm100's spacing), compiled in memory.
Fleet Polygon(int n) {
  GeneratorOptions o;
  o.n = n;
  o.radius = 1.5 * n;
  o.spread = 10 * std::sqrt(n);  // room for n starts apart (fleet_generator.h)
  o.topology = ParseGeneratedTopology("knn:4", "--topology");
  return FleetFromModel(CompileMjcfString(FleetXml(GenerateFleetSpec(o)), "polygon.xml"),
                        "polygon.xml");
}

// The largest |x| and |y| of the drones in normalized picture coordinates (1 = the edge).
Eigen::Vector2d PictureExtent(const TelemetrySample& s, const CameraPose& pose,
                              const CameraSettings& settings, double altitude) {
  const auto [forward, up, right, eye, tan_half] = Basis(pose, settings, altitude);
  Eigen::Vector2d extent = Eigen::Vector2d::Zero();
  for (const DroneSample& d : s.drones) {
    const Eigen::Vector3d v = Eigen::Vector3d(d.x, d.y, altitude) - eye;
    const double z = v.dot(forward);
    extent =
        extent.cwiseMax(Eigen::Vector2d(std::abs(v.dot(right) / (z * tan_half * settings.aspect)),
                                        std::abs(v.dot(up) / (z * tan_half))));
  }
  return extent;
}

// The render's camera at 200 and 500 drones: every drone and slot inside the picture in every
// frame (the HUD band kept free), and the formed fleet filling at least a third of the
// picture's width or height, so that its shape can be seen.
TEST(FramePlanScaleTest, CameraFramesAndFillsWithA200And500DroneFleet) {
  for (int n : {200, 500}) {
    const Fleet fleet = Polygon(n);
    const Telemetry t = SyntheticConvergingTelemetry(fleet, 6.0, 20);
    const int count = FrameCount(6.0, 10);
    CameraSettings settings;
    settings.top_reserved = 0.1;
    const auto poses = PlanCamera(t, fleet.offsets, 0, 10, count, settings);
    for (int k = 0; k < count; ++k) {
      const TelemetrySample s = InterpolateTelemetry(t, k / 10.0);
      ASSERT_TRUE(AllInView(s, fleet.offsets, poses[k], settings, 10, 0.75))
          << n << " drones, frame " << k;
    }
    // Formed (the scatter has closed onto the slots), the fleet spans the picture.
    EXPECT_GT(PictureExtent(InterpolateTelemetry(t, 6.0), poses.back(), settings, 10).maxCoeff(),
              0.33)
        << n;
    // The twin: a camera zoomed out four times as far shows the fleet as a speck, and the
    // fill check sees it.
    CameraSettings far = settings;
    far.margin = 4 * settings.margin;
    const auto distant = PlanCamera(t, fleet.offsets, 0, 10, count, far);
    EXPECT_LT(PictureExtent(InterpolateTelemetry(t, 6.0), distant.back(), far, 10).maxCoeff(), 0.33)
        << n;
  }
}

// Trails cost a bounded number of points per frame, whatever the fleet's size: they shorten past
// 50 drones, and the step grows in multiples of the base step (a fixed time grid, no shimmer).
TEST(FramePlanScaleTest, TrailPointsAreBoundedAtScale) {
  const TrailSettings trails;
  EXPECT_DOUBLE_EQ(TrailLength(trails, 5), 10);
  EXPECT_DOUBLE_EQ(TrailLength(trails, 100), 5);
  EXPECT_DOUBLE_EQ(TrailLength(trails, 500), 2.5);
  EXPECT_DOUBLE_EQ(TrailStep(trails, 5), 0.2);
  EXPECT_DOUBLE_EQ(TrailStep(trails, 200), 0.2);   // 2.5 s: 200 x 13 points
  EXPECT_DOUBLE_EQ(TrailStep(trails, 1000), 0.6);  // 2.5 s: 1000 x 5 points
  const Fleet fleet = Polygon(1000);
  const Telemetry t = SyntheticConvergingTelemetry(fleet, 12.0, 10);
  auto points = [&](const TrailSettings& settings) {
    size_t total = 0;
    const FrameState s =
        MakeFrameState(t, fleet.offsets, fleet.target_velocity, 11.9, CameraPose{}, settings);
    for (const auto& trail : s.trails) total += trail.size();
    return total;
  };
  EXPECT_LE(points(trails), static_cast<size_t>(trails.max_points + 2 * 1000));
  // The twin: with neither the budget nor the shorter trails the same frame holds eight times
  // as many.
  TrailSettings unlimited = trails;
  unlimited.max_points = 0;
  unlimited.full_length_drones = 0;
  EXPECT_GT(points(unlimited), static_cast<size_t>(8 * trails.max_points));
}

TEST(ProgressTest, BarShowsFramesRateAndTimeLeft) {
  const std::string bar = Progress::FormatBar("render", 450, 1800, 30.0, 20);
  EXPECT_NE(bar.find("[#####---------------]"), std::string::npos) << bar;
  EXPECT_NE(bar.find(" 450/1800 frames"), std::string::npos) << bar;
  EXPECT_NE(bar.find("30.0 fps"), std::string::npos) << bar;
  EXPECT_NE(bar.find("0:45 left"), std::string::npos) << bar;  // 1350 frames at 30 fps
}

}  // namespace
}  // namespace formation
