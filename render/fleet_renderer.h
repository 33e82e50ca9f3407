// Draws one frame of the fleet with MuJoCo's renderer into its offscreen buffer: the drones at
// their telemetry pose, their trails, ghost markers on the target slots, a marker disc under
// each drone (so it stays visible when the camera is far) and the HUD. A fleet over packets
// (the telemetry's N_aoi, N_lost columns) also shows its network: each link j -> i as an arrow
// from sender to receiver, coloured by the receiver's age of information (AgeColour), with a
// white glow that flashes when a packet on the receiver's in-links was lost (docs/rendering.md).
// A pair of drones closer than the sum of their collision radii (colliding) is marked in red: a
// ring under each and a bar between them.
//
// One renderer, two outputs: the video draws into MuJoCo's offscreen buffer on an OSMesa context
// (render_video.h), the viewer into its GLFW window (viewer_window.h); the scene, the markers,
// the links, the collision marks and the HUD are this code in both. The viewer adds what only a
// live view has through the frame (FrameState::selected, push_anchor) and Overlay's text.
#ifndef FORMATION_RENDER_FLEET_RENDERER_H_
#define FORMATION_RENDER_FLEET_RENDERER_H_

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fleet/drone_colours.h"
#include "fleet/model.h"
#include "flight/proximity.h"
#include "frame_plan.h"

namespace formation {

// Quality knobs. The defaults are the fast ones: on llvmpipe, 4x multisampling halves the frame
// rate and shadows cost another third, and neither adds much to a top-down chase view.
struct RenderQuality {
  int multisamples = 0;  // overrides <visual><quality offsamples>
  bool shadows = false;
  bool skybox = false;  // the default camera (55 degrees down) never sees the horizon
  double znear_m = 2;   // clipping planes in metres (MuJoCo's are fractions of the extent)
  double zfar_m = 8000;
  // At most 12 slices and 6 stacks for round geoms and one quad per box face: llvmpipe pays
  // per vertex (docs/rendering.md), and the drones are small on screen.
  bool coarse_tessellation = true;
  bool trilinear_textures = false;  // else GL_LINEAR_MIPMAP_NEAREST, cheaper on llvmpipe
  bool markers = true;              // trails, ghosts, marker discs
  // Drones are drawn up to this much larger than they are when the camera is far (a 5 m drone
  // in a 150 m wide picture is a dot); 1 draws them at their true size.
  double max_drone_scale = 3;
  bool hud = true;
  // Label density at scale: the white line from each drone to its slot is drawn for at most
  // this many drones (every k-th one past it; 0: none). Beyond a few dozen, lines hide the
  // formation instead of showing its error. There are no per-drone text labels.
  int max_error_lines = 24;
  // A drone smaller than this on screen [px, radius] is drawn as its marker disc alone (in its
  // full colour), without its hull, arms and rotors: at swarm scale they are sub-pixel detail
  // that costs llvmpipe ten geoms a drone.
  double min_detail_px = 2.5;
};

// Throws InputError naming the fleet file and <visual><global offwidth offheight> when the
// model's offscreen buffer is smaller than width x height (MuJoCo would silently clip the
// frame to its bottom-left corner).
void CheckOffscreenBuffer(const Fleet& fleet, int width, int height);

// The HUD's height as a fraction of a frame of this height (the camera keeps that band free).
// The HUD (mjr_overlay, top-left) shows t, tau(t), the formation error and the speed and
// heading spreads: on five lines, or on three below 400 px.
double HudHeightFraction(int height);

// The colour of a link whose age of information is `fraction` of FrameState::aoi_red_s: green
// (fresh) at 0, yellow at 0.5, red at 1 and beyond.
Rgba AgeColour(double fraction);

// Where a FleetRenderer draws: MuJoCo's offscreen framebuffer (the model's offwidth x offheight),
// read back by ReadPixels; or the default framebuffer of the current context, a window.
enum class RenderTarget { kOffscreen, kWindow };

class FleetRenderer {
 public:
  // Needs an OpenGL context current on this thread (OsMesaContext, or a window's). Works on its
  // own copy of the model. Throws InputError (CheckOffscreenBuffer, offscreen only),
  // std::runtime_error if MuJoCo's context cannot be made or has no such buffer.
  FleetRenderer(const Fleet& fleet, int width, int height, const RenderQuality& quality = {},
                RenderTarget target = RenderTarget::kOffscreen);
  ~FleetRenderer();
  FleetRenderer(const FleetRenderer&) = delete;
  FleetRenderer& operator=(const FleetRenderer&) = delete;

  // Draws the frame into the target, at width() x height() from its bottom-left corner.
  void Render(const FrameState& state);
  // The window's framebuffer was resized (kWindow; the offscreen buffer has a fixed size).
  void SetSize(int width, int height);
  // Text in a corner of the last frame (mjr_overlay with the HUD's font; grid an mjtGridPos):
  // the viewer's status, help and selected drone.
  void Overlay(int grid, const std::string& left, const std::string& right);

  // Picking, in the last frame's camera; (relx, rely) in [0, 1], from the bottom-left corner.
  // The point of the drones' horizontal plane (their height) under that point of the picture: the
  // ray through it (mjv_select's, from the scene's camera and frustum) met with the plane; none
  // when the ray points above it.
  std::optional<Eigen::Vector2d> PlanePoint(double relx, double rely) const;
  // The drone drawn there: the nearest to PlanePoint within its marker disc as drawn (scaled
  // with the zoom), or within 12 pixels of its centre; -1 if none. Drones are drawn larger than
  // they are (max_drone_scale), so mjv_select's ray against the model's geoms would miss them.
  int DroneAt(double relx, double rely) const;
  // Reads the last frame: RGB, width * height * 3 bytes, rows bottom-up as OpenGL stores them
  // (mjr_readPixels).
  void ReadPixels(unsigned char* rgb);
  // The same frame in BGR order, as the video encoder takes it: swscale's fast path to yuv420p
  // starts from BGR24, and llvmpipe reads back either order at the same cost
  // (docs/rendering.md).
  void ReadPixelsBgr(unsigned char* bgr);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<Rgba>& colours() const { return colours_; }

 private:
  double DroneScale(int drone, double distance) const;
  void ScaleDrones(double distance);
  void AddMarkers(const FrameState& state);
  void AddLinks(const FrameState& state);
  void AddCollisions(const FrameState& state);
  void AddSelection(const FrameState& state);
  void DrawHud(const FrameState& state);
  mjvGeom* NewGeom();

  const Fleet& fleet_;
  int width_, height_;
  RenderQuality quality_;
  RenderTarget target_;
  ModelPtr model_;
  DataPtr data_;
  std::vector<Rgba> colours_;
  std::vector<int> drone_of_body_;          // body id -> drone index, -1 for other bodies
  std::vector<Eigen::Vector2d> positions_;  // AddCollisions' scratch: the drones at this frame
  ProximityGrid grid_;
  std::vector<double> extents_;     // per drone: horizontal radius about its origin [m]
  std::vector<double> depths_;      // per drone: how far it reaches below its origin [m]
  double slot_spacing_ = INFINITY;  // the smallest distance between two target slots [m]
  bool detailed_ = true;            // this frame draws the drones' own geoms
  // The last frame's drones as drawn, for DroneAt: centres and marker radii [m].
  std::vector<Eigen::Vector2d> drawn_positions_;
  std::vector<double> drawn_radii_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
};

}  // namespace formation

#endif  // FORMATION_RENDER_FLEET_RENDERER_H_
