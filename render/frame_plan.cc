#include "frame_plan.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/demand.h"

namespace formation {
namespace {

// Index of the first sample after t, clamped to [1, size - 1]; size >= 2.
size_t UpperIndex(const Telemetry& telemetry, double t) {
  const auto& s = telemetry.samples;
  const auto it = std::upper_bound(
      s.begin(), s.end(), t, [](double value, const TelemetrySample& x) { return value < x.t; });
  return std::clamp<size_t>(static_cast<size_t>(it - s.begin()), 1, s.size() - 1);
}

// Weight of the later sample, clamped so that t outside the telemetry holds the end state.
double Alpha(const TelemetrySample& a, const TelemetrySample& b, double t) {
  if (b.t <= a.t) return 1.0;
  return std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
}

double Lerp(double a, double b, double alpha) { return a + (b - a) * alpha; }

Eigen::Vector2d PositionAt(const Telemetry& telemetry, int drone, double t) {
  const auto& s = telemetry.samples;
  if (s.size() == 1) return {s[0].drones[drone].x, s[0].drones[drone].y};
  const size_t hi = UpperIndex(telemetry, t);
  const DroneSample& a = s[hi - 1].drones[drone];
  const DroneSample& b = s[hi].drones[drone];
  const double alpha = Alpha(s[hi - 1], s[hi], t);
  return {Lerp(a.x, b.x, alpha), Lerp(a.y, b.y, alpha)};
}

Eigen::Vector2d MeanPosition(const TelemetrySample& sample) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const DroneSample& d : sample.drones) sum += Eigen::Vector2d(d.x, d.y);
  return sum / static_cast<double>(std::max<size_t>(1, sample.drones.size()));
}

struct CameraAxes {
  Eigen::Vector3d forward, up, right;
  Eigen::Vector2d ahead, side;  // the horizontal parts: screen-up and screen-right on the ground
};

CameraAxes AxesOf(const CameraSettings& s) {
  const double az = s.azimuth_deg * std::numbers::pi / 180.0;
  const double el = s.elevation_deg * std::numbers::pi / 180.0;
  CameraAxes a;
  a.forward = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  a.up = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
  a.right = {std::sin(az), -std::cos(az), 0};  // forward x up
  a.ahead = {std::cos(az), std::sin(az)};
  a.side = {std::sin(az), -std::cos(az)};
  return a;
}

// The framing window in normalized picture coordinates: |x| <= 1/margin; y from -1/margin up
// to 1/margin or to just below the reserved band at the top (the HUD), whichever is lower.
double WindowTop(const CameraSettings& s) {
  const double below_band = s.top_reserved > 0 ? 1.0 - 2.0 * s.top_reserved - 0.05 : 1.0;
  return std::min(1.0 / s.margin, below_band);
}
double WindowBottom(const CameraSettings& s) { return -1.0 / s.margin; }

// How far ahead of the centroid the camera looks, per metre of distance, so that the centroid
// appears in the middle of the framing window rather than of the picture.
double LookAheadPerMetre(const CameraSettings& s, double tan_half) {
  const double el = s.elevation_deg * std::numbers::pi / 180.0;
  const double c = 0.5 * (WindowTop(s) + WindowBottom(s)) * tan_half;
  const double denominator = std::sin(el) + c * std::cos(el);
  return std::abs(denominator) > 1e-9 ? c / denominator : 0.0;
}

// The smallest camera distance (>= min_distance_m) at which every point (on the horizontal
// plane of the look-at point, relative to the centroid), padded by pad_m, projects inside the
// framing window. Projection of MuJoCo's free camera with exact perspective, so the near side of
// the formation, which looks bigger, is what usually sets the distance.
double FramingDistance(const std::vector<Eigen::Vector2d>& points, const CameraSettings& s,
                       double tan_half) {
  const CameraAxes a = AxesOf(s);
  const double top = WindowTop(s) * tan_half, bottom = WindowBottom(s) * tan_half;
  const double side_limit = tan_half * s.aspect / s.margin;
  const double ahead_per_metre = LookAheadPerMetre(s, tan_half);
  std::vector<Eigen::Vector2d> padded;
  for (const Eigen::Vector2d& p : points) {
    for (const Eigen::Vector2d& d : {Eigen::Vector2d::Zero().eval(), a.ahead, a.side}) {
      padded.push_back(p + s.pad_m * d);
      padded.push_back(p - s.pad_m * d);
    }
  }
  auto fits = [&](double distance) {
    const Eigen::Vector2d shift = ahead_per_metre * distance * a.ahead;
    for (const Eigen::Vector2d& p : padded) {
      const Eigen::Vector2d q = p - shift;
      const Eigen::Vector3d v = Eigen::Vector3d(q.x(), q.y(), 0) + distance * a.forward;
      const double depth = v.dot(a.forward);
      if (depth <= 0) return false;
      const double y = v.dot(a.up) / depth, x = v.dot(a.right) / depth;
      if (y > top || y < bottom || std::abs(x) > side_limit) return false;
    }
    return true;
  };
  double lo = s.min_distance_m, hi = std::max(2 * lo, 1.0);
  if (fits(lo)) return lo;
  while (!fits(hi) && hi < 1e7) hi *= 2;
  for (int i = 0; i < 50 && hi - lo > 1e-3; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

TelemetrySample InterpolateTelemetry(const Telemetry& telemetry, double t) {
  const auto& s = telemetry.samples;
  FORMATION_DEMAND(!s.empty());
  if (s.size() == 1) {
    TelemetrySample only = s[0];
    only.t = t;
    return only;
  }
  const size_t hi = UpperIndex(telemetry, t);
  const TelemetrySample& a = s[hi - 1];
  const TelemetrySample& b = s[hi];
  const double alpha = Alpha(a, b, t);
  TelemetrySample out;
  out.t = t;
  out.tau = Lerp(a.tau, b.tau, alpha);
  out.drones.resize(a.drones.size());
  for (size_t i = 0; i < a.drones.size(); ++i) {
    const DroneSample& p = a.drones[i];
    const DroneSample& q = b.drones[i];
    DroneSample& r = out.drones[i];
    r.x = Lerp(p.x, q.x, alpha);
    r.y = Lerp(p.y, q.y, alpha);
    r.theta = Lerp(p.theta, q.theta, alpha);  // unwrapped in the telemetry
    r.v = Lerp(p.v, q.v, alpha);
    r.omega = Lerp(p.omega, q.omega, alpha);
    r.thrust = Lerp(p.thrust, q.thrust, alpha);
    r.torque = Lerp(p.torque, q.torque, alpha);
    r.thrust_rate = Lerp(p.thrust_rate, q.thrust_rate, alpha);
  }
  out.status = alpha < 1.0 ? a.status : b.status;  // a status does not interpolate
  if (a.network.size() == a.drones.size() && b.network.size() == a.drones.size()) {
    out.network.resize(a.network.size());
    for (size_t i = 0; i < a.network.size(); ++i) {
      // A count does not interpolate: the losses up to the earlier sample.
      out.network[i] = {Lerp(a.network[i].aoi, b.network[i].aoi, alpha),
                        alpha < 1.0 ? a.network[i].lost : b.network[i].lost};
    }
  }
  return out;
}

std::vector<double> LossFlash(const Telemetry& telemetry, double t, double flash_s) {
  const auto& s = telemetry.samples;
  if (s.empty() || s.front().network.empty()) return {};
  const size_t n = s.front().network.size();
  std::vector<double> flash(n, 0.0);
  // The samples at or before t, latest first, back to t - flash_s.
  size_t k = static_cast<size_t>(
      std::upper_bound(s.begin(), s.end(), t,
                       [](double value, const TelemetrySample& x) { return value < x.t; }) -
      s.begin());
  std::vector<bool> found(n, false);
  for (; k >= 2 && s[k - 1].t > t - flash_s; --k) {
    const TelemetrySample& now = s[k - 1];
    const TelemetrySample& before = s[k - 2];
    if (now.network.size() != n || before.network.size() != n) break;
    for (size_t i = 0; i < n; ++i) {
      if (!found[i] && now.network[i].lost > before.network[i].lost) {
        found[i] = true;
        flash[i] = std::clamp(1.0 - (t - now.t) / flash_s, 0.0, 1.0);
      }
    }
  }
  return flash;
}

int FrameCount(double duration, double fps) {
  if (!(duration > 0) || !(fps > 0)) return 0;
  return static_cast<int>(std::floor(duration * fps + 1e-6));
}

CameraTarget CameraTargetAt(const Telemetry& telemetry, const std::vector<Eigen::Vector2d>& offsets,
                            double t, double t_first, double t_last,
                            const CameraSettings& settings) {
  const double tan_half = std::tan(0.5 * settings.fovy_deg * std::numbers::pi / 180.0);
  CameraTarget target;
  const TelemetrySample sample = InterpolateTelemetry(telemetry, t);
  target.centre = MeanPosition(sample);
  const double h = kCameraVelocityHalfWindowS;  // wide: exact at constant velocity, and quiet
  const double ta = std::max(t_first, t - h), tb = std::min(t_last, t + h);
  target.velocity = tb > ta ? Eigen::Vector2d((MeanPosition(InterpolateTelemetry(telemetry, tb)) -
                                               MeanPosition(InterpolateTelemetry(telemetry, ta))) /
                                              (tb - ta))
                            : Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> points;  // drones and slots, relative to the look-at point
  const bool have_slots = offsets.size() == sample.drones.size() && !offsets.empty();
  const Eigen::Vector2d slot_centroid = have_slots ? SlotCentroid(sample, offsets) : target.centre;
  for (size_t i = 0; i < sample.drones.size(); ++i) {
    points.push_back(Eigen::Vector2d(sample.drones[i].x, sample.drones[i].y) - target.centre);
    if (have_slots) points.push_back(slot_centroid + offsets[i] - target.centre);
  }
  target.distance = FramingDistance(points, settings, tan_half);
  return target;
}

std::vector<CameraPose> FollowCameraTargets(const std::vector<CameraTarget>& targets, double fps,
                                            const CameraSettings& settings) {
  std::vector<CameraPose> poses;
  const int count = static_cast<int>(targets.size());
  if (count == 0) return poses;
  // Zoom out ahead of time: the target distance is the maximum over the look-ahead window.
  const int lookahead = static_cast<int>(std::ceil(settings.zoom_lookahead_s * fps));
  std::vector<double> zoom(count);
  for (int k = 0; k < count; ++k) {
    const int end = std::min(count, k + lookahead + 1);
    double z = targets[k].distance;
    for (int j = k + 1; j < end; ++j) z = std::max(z, targets[j].distance);
    zoom[k] = z;
  }

  poses.resize(count);
  CameraFollower follower(targets[0], zoom[0]);
  poses[0] = follower.Pose(settings);
  for (int k = 1; k < count; ++k) {
    follower.Advance(targets[k - 1], targets[k], zoom[k - 1], zoom[k], 1.0 / fps, settings);
    poses[k] = follower.Pose(settings);
  }
  return poses;
}

CameraFollower::CameraFollower(const CameraTarget& first, double distance)
    : p_(first.centre), v_(first.velocity), d_(distance) {}

void CameraFollower::Advance(const CameraTarget& from, const CameraTarget& to, double distance_from,
                             double distance_to, double dt_frame, const CameraSettings& settings) {
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_frame / 0.002)));
  const double dt = dt_frame / substeps;
  const double wc = settings.follow_omega, wz = settings.zoom_omega;
  for (int s = 1; s <= substeps; ++s) {
    const double a = static_cast<double>(s) / substeps;
    const Eigen::Vector2d c = from.centre + (to.centre - from.centre) * a;
    const Eigen::Vector2d cv = from.velocity + (to.velocity - from.velocity) * a;
    const double z = distance_from + (distance_to - distance_from) * a;
    v_ += (wc * wc * (c - p_) + 2 * wc * (cv - v_)) * dt;
    p_ += v_ * dt;
    dv_ += (wz * wz * (z - d_) - 2 * wz * dv_) * dt;
    d_ += dv_ * dt;
  }
}

CameraPose CameraFollower::Pose(const CameraSettings& settings, double zoom) const {
  const double tan_half = std::tan(0.5 * settings.fovy_deg * std::numbers::pi / 180.0);
  const double d = d_ * zoom;
  return CameraPose{p_ + LookAheadPerMetre(settings, tan_half) * d * AxesOf(settings).ahead, d,
                    settings.azimuth_deg, settings.elevation_deg};
}

std::vector<CameraPose> PlanCamera(const Telemetry& telemetry,
                                   const std::vector<Eigen::Vector2d>& offsets, double t0,
                                   double fps, int count, const CameraSettings& settings) {
  if (count <= 0 || telemetry.samples.empty()) return {};
  const double t_first = telemetry.samples.front().t;
  const double t_last = telemetry.samples.back().t;
  std::vector<CameraTarget> targets(count);
  for (int k = 0; k < count; ++k) {
    targets[k] = CameraTargetAt(telemetry, offsets, t0 + k / fps, t_first, t_last, settings);
  }
  return FollowCameraTargets(targets, fps, settings);
}

TelemetryWindow::TelemetryWindow(Next next, std::function<void(const TelemetrySample&)> check)
    : next_(std::move(next)), check_(std::move(check)) {}

void TelemetryWindow::ReadPast(double t) {
  while (!ended_ && (window_.samples.empty() || !(window_.samples.back().t > t))) {
    TelemetrySample sample;
    if (!next_(&sample)) {
      ended_ = true;
      break;
    }
    if (check_) check_(sample);
    if (read_ == 0) first_t_ = sample.t;
    last_t_ = sample.t;
    ++read_;
    window_.samples.push_back(std::move(sample));
  }
}

void TelemetryWindow::DropBefore(double t) {
  auto& s = window_.samples;
  size_t drop = 0;
  while (s.size() - drop > 2 && s[drop + 1].t <= t) ++drop;
  s.erase(s.begin(), s.begin() + drop);
}

std::vector<Eigen::Vector2d> TrailPoints(const Telemetry& telemetry, int drone, double t,
                                         double length_s, double step_s) {
  std::vector<Eigen::Vector2d> points;
  if (telemetry.samples.empty()) return points;
  const double t_first = telemetry.samples.front().t;
  if (t < t_first) return points;
  const double start = std::max(t_first, t - length_s);
  points.push_back(PositionAt(telemetry, drone, start));
  if (step_s > 0) {
    for (double j = std::floor(start / step_s) + 1;; j += 1) {
      const double s = j * step_s;
      if (s >= t - 1e-9) break;
      if (s > start + 1e-9) points.push_back(PositionAt(telemetry, drone, s));
    }
  }
  if (t > start) points.push_back(PositionAt(telemetry, drone, t));
  return points;
}

std::vector<int> SimplifyPolyline(const std::vector<Eigen::Vector2d>& points, double tolerance,
                                  int max_span) {
  std::vector<int> kept;
  const int n = static_cast<int>(points.size());
  if (n == 0) return kept;
  kept.push_back(0);
  int start = 0;
  while (start < n - 1) {
    // Extend the chord from `start` as far as it stays within tolerance of the points it skips.
    int end = start + 1;
    for (int candidate = start + 2; candidate < n && candidate - start <= max_span; ++candidate) {
      const Eigen::Vector2d a = points[start], d = points[candidate] - a;
      const double length2 = d.squaredNorm();
      bool fits = true;
      for (int k = start + 1; k < candidate && fits; ++k) {
        const Eigen::Vector2d v = points[k] - a;
        const double along = length2 > 0 ? std::clamp(v.dot(d) / length2, 0.0, 1.0) : 0.0;
        fits = (v - along * d).norm() <= tolerance;
      }
      if (!fits) break;
      end = candidate;
    }
    kept.push_back(end);
    start = end;
  }
  return kept;
}

double TrailLength(const TrailSettings& trails, int drones) {
  if (trails.full_length_drones <= 0 || drones <= trails.full_length_drones) return trails.length_s;
  return std::max(0.25, static_cast<double>(trails.full_length_drones) / drones) * trails.length_s;
}

double TrailStep(const TrailSettings& trails, int drones) {
  if (trails.max_points <= 0 || !(trails.step_s > 0) || drones <= 0) return trails.step_s;
  const double needed = TrailLength(trails, drones) * drones / trails.max_points;  // s a point
  const double multiple = std::ceil(needed / trails.step_s - 1e-9);
  return trails.step_s * std::max(1.0, multiple);
}

FrameState MakeFrameState(const Telemetry& telemetry, const std::vector<Eigen::Vector2d>& offsets,
                          const Eigen::Vector2d& target_velocity, double t,
                          const CameraPose& camera, const TrailSettings& trails) {
  FrameState state;
  state.t = t;
  state.sample = InterpolateTelemetry(telemetry, t);
  state.camera = camera;
  const int n = static_cast<int>(state.sample.drones.size());
  state.trails.resize(n);
  const double length = TrailLength(trails, n), step = TrailStep(trails, n);
  for (int i = 0; i < n; ++i) {
    state.trails[i] = TrailPoints(telemetry, i, t, length, step);
  }
  if (static_cast<int>(offsets.size()) == n && n > 0) {
    // Over the active drones (every drone without statuses): a failed or parked drone has no
    // slot, and its slot is NaN.
    TelemetrySample active;
    std::vector<Eigen::Vector2d> active_offsets;
    for (int i = 0; i < n; ++i) {
      if (!state.sample.status.empty() && state.sample.status[i] != 0) continue;
      active.drones.push_back(state.sample.drones[i]);
      active_offsets.push_back(offsets[i]);
    }
    if (active_offsets.empty()) return state;
    const Eigen::Vector2d centroid = SlotCentroid(active, active_offsets);
    for (int i = 0; i < n; ++i) {
      const bool on = state.sample.status.empty() || state.sample.status[i] == 0;
      state.slots.push_back(on ? Eigen::Vector2d(centroid + offsets[i])
                               : Eigen::Vector2d(NAN, NAN));
    }
    state.metrics = ComputeMetrics(active, active_offsets, target_velocity);
  }
  return state;
}

}  // namespace formation
