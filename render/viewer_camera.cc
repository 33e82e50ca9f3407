#include "viewer_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace formation {
namespace {

constexpr double kMinDistanceM = 5, kMaxDistanceM = 20000;
constexpr double kMinElevationDeg = -89, kMaxElevationDeg = -5;

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

ViewerCamera::ViewerCamera(const CameraSettings& settings) : settings_(settings) {
  free_.azimuth_deg = settings.azimuth_deg;
  free_.elevation_deg = settings.elevation_deg;
  free_.distance = settings.min_distance_m;
}

void ViewerCamera::Follow(const CameraTarget& target, double dt) {
  if (!follower_) {
    follower_.emplace(target, target.distance);
  } else if (dt > 0) {
    follower_->Advance(last_target_, target, last_target_.distance, target.distance, dt, settings_);
  }
  last_target_ = target;
}

void ViewerCamera::ToggleFollow() {
  if (following_) free_ = pose();
  following_ = !following_;
  if (following_) {
    settings_.azimuth_deg = free_.azimuth_deg;
    settings_.elevation_deg = free_.elevation_deg;
  }
}

void ViewerCamera::Rotate(double dx, double dy) {
  double& azimuth = following_ ? settings_.azimuth_deg : free_.azimuth_deg;
  double& elevation = following_ ? settings_.elevation_deg : free_.elevation_deg;
  azimuth -= 180 * dx;
  azimuth = std::remainder(azimuth, 360.0);
  elevation = std::clamp(elevation - 180 * dy, kMinElevationDeg, kMaxElevationDeg);
}

void ViewerCamera::Pan(double dx, double dy) {
  if (following_) ToggleFollow();
  const double h = 2 * free_.distance * std::tan(0.5 * Radians(settings_.fovy_deg));
  const double az = Radians(free_.azimuth_deg);
  const Eigen::Vector2d ahead(std::cos(az), std::sin(az)), right(std::sin(az), -std::cos(az));
  const double foreshortening = std::max(0.2, std::sin(-Radians(free_.elevation_deg)));
  free_.lookat -= h * (dx * right + dy / foreshortening * ahead);
}

void ViewerCamera::Zoom(double notches) {
  if (following_) {
    zoom_ = std::clamp(zoom_ * std::pow(1.1, -notches), 0.05, 50.0);
  } else {
    free_.distance =
        std::clamp(free_.distance * std::pow(1.1, -notches), kMinDistanceM, kMaxDistanceM);
  }
}

CameraPose ViewerCamera::pose() const {
  if (!following_) return free_;
  if (!follower_) {
    CameraPose pose = free_;
    pose.azimuth_deg = settings_.azimuth_deg;
    pose.elevation_deg = settings_.elevation_deg;
    return pose;
  }
  CameraPose pose = follower_->Pose(settings_, zoom_);
  pose.distance = std::clamp(pose.distance, kMinDistanceM, kMaxDistanceM);
  return pose;
}

Eigen::Vector2d ViewerCamera::velocity() const {
  return following_ && follower_ ? follower_->velocity() : Eigen::Vector2d::Zero();
}

}  // namespace formation
