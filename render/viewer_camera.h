// The viewer's camera: it follows the fleet as the video's does, or is free; the mouse rotates,
// pans and zooms it as in MuJoCo's simulate.
//
// Follow: the video's framing (frame_plan.h: CameraTargetAt frames every drone and slot, below
// the HUD band) and its follower (CameraFollower), stepped in simulated time, so that a paused
// flight holds the camera still. Rotating changes the azimuth and elevation it frames from,
// zooming scales the distance it chooses. Free: the pose stays where it is put.
//
// The mouse, in fractions of the window height (simulate's units): rotating by dx turns the
// azimuth by -180 dx degrees and the elevation by -180 dy (kept in [-89, -5] degrees: looking
// down, so that the drones' plane is always under the picture's centre); panning moves the
// look-at point on the drones' plane by the picture's height at its distance,
// h = 2 d tan(fovy / 2), times dx sideways and dy / sin(-elevation) ahead, so that the ground
// under the mouse follows it; zooming by `notches` scales the distance by 1.1^-notches (a scroll
// notch; a middle drag of the window's height is 10 notches), within [5 m, 20 km].
#ifndef FORMATION_RENDER_VIEWER_CAMERA_H_
#define FORMATION_RENDER_VIEWER_CAMERA_H_

#include <Eigen/Core>
#include <optional>

#include "frame_plan.h"

namespace formation {

class ViewerCamera {
 public:
  // `settings`: the video's (render_video.h: CameraSettingsFor), for the window's aspect.
  explicit ViewerCamera(const CameraSettings& settings);

  // Follows a frame's target (CameraTargetAt with settings()), dt seconds of simulated time after
  // the last; the first call starts on it. Free, the follower keeps following unseen, so that
  // `c` comes back to a camera on the fleet.
  void Follow(const CameraTarget& target, double dt);
  // Back to the first target's framing (a reset).
  void Restart() { follower_.reset(); }

  void ToggleFollow();
  bool following() const { return following_; }
  void Rotate(double dx, double dy);
  void Pan(double dx, double dy);  // the camera becomes free
  void Zoom(double notches);
  // The window's aspect changed.
  void SetAspect(double aspect) { settings_.aspect = aspect; }

  // The settings the framing is computed with: the video's, with the current view direction.
  const CameraSettings& settings() const { return settings_; }
  CameraPose pose() const;
  // The velocity of the look-at point [m per simulated second]: the fleet's as followed, 0 free.
  Eigen::Vector2d velocity() const;

 private:
  CameraSettings settings_;
  std::optional<CameraFollower> follower_;
  CameraTarget last_target_;
  bool following_ = true;
  double zoom_ = 1;  // follow: the user's factor on the framing distance
  CameraPose free_;  // free: the pose
};

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_CAMERA_H_
