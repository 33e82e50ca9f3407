// What each video frame shows, computed from the telemetry alone (no OpenGL): the interpolated
// state, the camera, the trails, the ghost slots and the HUD numbers. Deterministic: frame k
// depends only on the telemetry and k, so frames can be rendered in any order and in parallel.
#ifndef FORMATION_RENDER_FRAME_PLAN_H_
#define FORMATION_RENDER_FRAME_PLAN_H_

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "flight/metrics.h"
#include "flight/telemetry.h"

namespace formation {

// The telemetry at time t: linear interpolation between the two samples that bracket t (clamped
// to the first/last sample). Precondition: at least one sample, times non-decreasing.
TelemetrySample InterpolateTelemetry(const Telemetry& telemetry, double t);

// Number of frames for `duration` seconds at `fps`: frame k is at t0 + k / fps, k < count.
int FrameCount(double duration, double fps);

struct CameraSettings {
  double azimuth_deg = 90;      // looking along this world heading (the flight direction)
  double elevation_deg = -55;   // below the horizon
  double fovy_deg = 45;         // the model's <visual><global fovy>
  double aspect = 16.0 / 9.0;   // width / height
  double margin = 1.25;         // drones and slots stay within 1/margin of the half-picture
  double pad_m = 6;             // around each drone and slot (its size and markers)
  double top_reserved = 0;      // fraction of the picture height kept free at the top (HUD)
  double min_distance_m = 50;   // closest zoom
  double follow_omega = 1.5;    // rad/s: natural frequency of the critically damped follower
  double zoom_omega = 1.0;      // rad/s: same for the zoom
  double zoom_lookahead_s = 2;  // zoom out ahead of a widening formation
};

struct CameraPose {
  Eigen::Vector2d lookat = Eigen::Vector2d::Zero();  // world x, y [m]
  double distance = 0;                               // from lookat [m]
  double azimuth_deg = 90;
  double elevation_deg = -55;
};

// What the camera aims for at one frame: the centroid, its velocity and the distance that frames
// every drone and slot. `t_first` and `t_last` are the whole telemetry's first and last times
// (the velocity's central difference stays inside them); `telemetry` may be a window of it
// (TelemetryWindow) that holds the samples around t - 0.5 s and t + 0.5 s.
struct CameraTarget {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double distance = 0;
};
CameraTarget CameraTargetAt(const Telemetry& telemetry, const std::vector<Eigen::Vector2d>& offsets,
                            double t, double t_first, double t_last,
                            const CameraSettings& settings);
// How far around t CameraTargetAt reads the telemetry [s].
inline constexpr double kCameraVelocityHalfWindowS = 0.5;

// The camera poses that follow the targets of frames 0, 1/fps, ... (below).
std::vector<CameraPose> FollowCameraTargets(const std::vector<CameraTarget>& targets, double fps,
                                            const CameraSettings& settings);

// The follower of FollowCameraTargets one frame at a time, for a caller that does not know the
// targets ahead (the viewer): critically damped in the centre (natural frequency follow_omega,
// the targets' velocity fed forward: at a constant velocity no lag but its integration's) and in
// the distance (zoom_omega), integrated semi-implicitly in substeps of at most 2 ms, the targets
// interpolated linearly over each frame. Starts on the first target.
class CameraFollower {
 public:
  CameraFollower(const CameraTarget& first, double distance);
  // From the last frame's target and distance to these over dt seconds.
  void Advance(const CameraTarget& from, const CameraTarget& to, double distance_from,
               double distance_to, double dt, const CameraSettings& settings);
  // The pose: looking at the followed centre shifted ahead so that it appears in the middle of
  // the framing window (below the HUD band), from the followed distance times `zoom`.
  CameraPose Pose(const CameraSettings& settings, double zoom = 1) const;
  const Eigen::Vector2d& centre() const { return p_; }
  const Eigen::Vector2d& velocity() const { return v_; }  // of the centre [m/s]
  double distance() const { return d_; }

 private:
  Eigen::Vector2d p_, v_;
  double d_, dv_ = 0;
};

// The camera for frames t0 + k / fps, k < count: it follows the drones' centroid and frames all
// drones and slots (below the reserved top band, the centroid in the middle of what is left).
// A critically damped follower with velocity feed-forward (no lag at constant velocity) smooths
// the centroid; the zoom is a critically damped follower of the distance that frames the
// formation (its maximum over the zoom look-ahead window). Starts on the target.
std::vector<CameraPose> PlanCamera(const Telemetry& telemetry,
                                   const std::vector<Eigen::Vector2d>& offsets, double t0,
                                   double fps, int count, const CameraSettings& settings);

// Drone i's recent path at time t, oldest first: the position at max(t - length_s, start of the
// telemetry), the positions at the multiples of step_s after it and before t, and the position
// at t. One point at the start of the telemetry; empty before it.
std::vector<Eigen::Vector2d> TrailPoints(const Telemetry& telemetry, int drone, double t,
                                         double length_s, double step_s);

// Indices of the points of a polyline to keep so that every dropped point is within tolerance
// of the chord that replaces it, and no chord spans more than max_span points (always keeps the
// first and the last). Straight trails become a few segments: fewer geoms to draw.
std::vector<int> SimplifyPolyline(const std::vector<Eigen::Vector2d>& points, double tolerance,
                                  int max_span);

// How long a drone's in-links flash after a packet on them was lost [s], when the broadcast
// period is not known (RenderOptions::loss_flash_s). Short: at 20 % loss and 20 Hz a link loses
// four packets a second, and a longer flash would hardly ever go out.
inline constexpr double kLossFlashS = 0.1;

// Per drone, how brightly its in-links flash at t: 1 - (t - t_loss) / flash_s for the latest
// sample at or before t (and after t - flash_s) whose N_lost count rose over the sample before
// it, 0 if none; empty when the telemetry has no network samples (continuous reading).
std::vector<double> LossFlash(const Telemetry& telemetry, double t, double flash_s);

// Everything frame-specific that the renderer draws.
struct FrameState {
  double t = 0;
  TelemetrySample sample;  // interpolated at t (network: aoi interpolated, lost of the earlier)
  CameraPose camera;
  std::vector<std::vector<Eigen::Vector2d>> trails;  // per drone, oldest first
  std::vector<Eigen::Vector2d> slots;                // target slot of each drone
  FormationMetrics metrics;
  std::vector<double> loss_flash;  // per drone (LossFlash; set by the replay, not MakeFrameState)
  double aoi_red_s = 0;            // the age drawn red (RenderOptions::aoi_red_s)
  // The viewer's (the video leaves them): a drone singled out, ringed in white, whose in-links
  // alone are drawn, with or without packets (reading continuously, every link's age is tau(t));
  // -1: none. And the point a push pulls it towards (render/viewer_push.h), drawn as a line.
  int selected = -1;
  std::optional<Eigen::Vector2d> push_anchor;
  // A flight with events (fleet/events.h): the graph in force at t, whose links are drawn; null:
  // the fleet's graph, its links drawn under packets only.
  const std::vector<std::vector<int>>* links = nullptr;
};

struct TrailSettings {
  double length_s = 10;  // how much history a trail shows
  double step_s = 0.2;   // segment length in time (on a fixed grid: no shimmer)
  // At most about this many trail points in a frame, all drones together (0: no limit): a big
  // fleet gets a coarser step instead of a cost that grows with it (llvmpipe pays per geom).
  int max_points = 6000;
  // Past this many drones the trails shorten as 1/n (to a quarter of length_s at most): side by
  // side, hundreds of full-length ribbons merge into one band that hides the formation.
  int full_length_drones = 50;
};

// The trail length for a fleet of `drones`: length_s, or length_s * full_length_drones /
// drones past that count, not below length_s / 4.
double TrailLength(const TrailSettings& trails, int drones);
// The trail step for a fleet of `drones`: step_s, or the smallest multiple of it that keeps
// drones * TrailLength / step within max_points (so the points stay on a fixed time grid).
double TrailStep(const TrailSettings& trails, int drones);

// A sliding window over telemetry read in time order, for a replay in constant memory: what
// InterpolateTelemetry, TrailPoints, CameraTargetAt and MakeFrameState return on the window is
// bit for bit what they return on the whole telemetry, as long as the window has read past the
// latest time asked (ReadPast) and dropped nothing a reader still needs (DropBefore).
class TelemetryWindow {
 public:
  // Each sample is handed to `check` (which may throw) as it is read.
  using Next = std::function<bool(TelemetrySample*)>;
  explicit TelemetryWindow(Next next, std::function<void(const TelemetrySample&)> check = {});
  // Reads until the window holds a sample later than t, or the telemetry ends.
  void ReadPast(double t);
  // Reads to the end.
  void ReadAll() { ReadPast(INFINITY); }
  // Drops samples that no time at or after t needs: keeps the last sample at or before t (and
  // at least two).
  void DropBefore(double t);
  const Telemetry& telemetry() const { return window_; }
  bool ended() const { return ended_; }
  long samples_read() const { return read_; }
  double first_time() const { return first_t_; }  // of the whole telemetry; NaN before a sample
  double last_time() const { return last_t_; }    // the latest read

 private:
  Next next_;
  std::function<void(const TelemetrySample&)> check_;
  Telemetry window_;
  bool ended_ = false;
  long read_ = 0;
  double first_t_ = NAN, last_t_ = NAN;
};

// `offsets`: the slots in force at t. With the telemetry's statuses, the slots and the metrics are
// the active drones' (an inactive drone's slot NaN).
FrameState MakeFrameState(const Telemetry& telemetry, const std::vector<Eigen::Vector2d>& offsets,
                          const Eigen::Vector2d& target_velocity, double t,
                          const CameraPose& camera, const TrailSettings& trails);

}  // namespace formation

#endif  // FORMATION_RENDER_FRAME_PLAN_H_
