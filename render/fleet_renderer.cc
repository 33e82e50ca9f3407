#include "fleet_renderer.h"

#define GL_GLEXT_PROTOTYPES  // glBindFramebuffer, glBlitFramebuffer: exported by libOSMesa
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "base/errors.h"

namespace formation {
namespace {

// Extra scene geoms per drone: trail segments, ghost disc and dot, error line, base disc.
constexpr int kExtraGeomsPerDrone = 100;
// Colliding pairs past this many in one frame are not marked (the scene has room for these).
constexpr int kMarkedCollisions = 64;
// Far from the camera, drones are drawn larger, up to RenderQuality::max_drone_scale, so that
// their radius is this fraction of the camera distance.
constexpr double kDroneScreenRadius = 0.03;

Rgba Lighten(const Rgba& c, float amount, float alpha) {
  return {c[0] + (1 - c[0]) * amount, c[1] + (1 - c[1]) * amount, c[2] + (1 - c[2]) * amount,
          alpha};
}

// MuJoCo 2.2's smallest font is 100 % (mjFONTSCALE_50 is not honoured).
int FontScaleFor(int height) {
  if (height < 600) return mjFONTSCALE_100;
  if (height < 900) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

// Below this height the HUD uses three lines instead of five.
constexpr int kCompactHudBelow = 400;

int HudLines(int height) { return height < kCompactHudBelow ? 3 : 5; }

// How far a geom reaches below its centre, assuming the common upright/flat poses (drone parts).
double VerticalHalfExtent(const mjModel* m, int g) {
  const mjtNum* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return size[2];
    case mjGEOM_CYLINDER:
      return size[1];
    case mjGEOM_SPHERE:
    case mjGEOM_CAPSULE:  // a horizontal arm
      return size[0];
    default:
      return m->geom_rbound[g];
  }
}

}  // namespace

double HudHeightFraction(int height) {
  // mjr_overlay: about 0.23 px per percent of font scale per line, plus its padding.
  const double pixels = HudLines(height) * 0.23 * FontScaleFor(height) + 10;
  return std::min(0.5, pixels / std::max(1, height));
}

void CheckOffscreenBuffer(const Fleet& fleet, int width, int height) {
  const mjModel* m = fleet.model.get();
  const int w = m->vis.global.offwidth, h = m->vis.global.offheight;
  if (w < width || h < height) {
    throw InputError(fleet.source + ": the offscreen buffer <visual><global offwidth=\"" +
                     std::to_string(w) + "\" offheight=\"" + std::to_string(h) +
                     "\"> is smaller than the " + std::to_string(width) + "x" +
                     std::to_string(height) + " video; set offwidth >= " + std::to_string(width) +
                     " and offheight >= " + std::to_string(height) + " in the model");
  }
}

FleetRenderer::FleetRenderer(const Fleet& fleet, int width, int height,
                             const RenderQuality& quality, RenderTarget target)
    : fleet_(fleet), width_(width), height_(height), quality_(quality), target_(target) {
  if (target == RenderTarget::kOffscreen) CheckOffscreenBuffer(fleet, width, height);
  model_.reset(mj_copyModel(nullptr, fleet.model.get()));
  if (!model_) throw std::runtime_error("renderer: cannot copy the model of " + fleet.source);
  mjModel* m = model_.get();
  m->vis.quality.offsamples = std::max(0, quality.multisamples);
  if (quality.coarse_tessellation) {
    m->vis.quality.numslices = std::min(m->vis.quality.numslices, 12);
    m->vis.quality.numstacks = std::min(m->vis.quality.numstacks, 6);
    m->vis.quality.numquads = 1;
  }
  // MuJoCo scales the clipping planes by the model extent, which the ground plane makes km-sized.
  const double extent = m->stat.extent > 0 ? m->stat.extent : 1.0;
  m->vis.map.znear = static_cast<float>(quality.znear_m / extent);
  m->vis.map.zfar = static_cast<float>(quality.zfar_m / extent);
  data_.reset(mj_makeData(m));
  if (!data_) throw std::runtime_error("renderer: mj_makeData failed for " + fleet.source);
  if (fleet.keyframe >= 0 && fleet.keyframe < m->nkey) {
    mj_resetDataKeyframe(m, data_.get(), fleet.keyframe);
  }
  mj_forward(m, data_.get());
  colours_ = DroneColours(fleet);
  // Each drone's size in its body frame: horizontal radius and depth below its origin.
  drone_of_body_.assign(m->nbody, -1);
  extents_.assign(fleet.size(), 0.0);
  depths_.assign(fleet.size(), 0.0);
  for (int i = 0; i < fleet.size(); ++i) drone_of_body_[fleet.drones[i].body] = i;
  for (int g = 0; g < m->ngeom; ++g) {
    const int drone = drone_of_body_[m->geom_bodyid[g]];
    if (drone < 0) continue;
    const mjtNum* pos = m->geom_pos + 3 * g;
    const double rbound = m->geom_rbound[g];
    extents_[drone] = std::max(extents_[drone], std::hypot(pos[0], pos[1]) + rbound);
    depths_[drone] = std::max(depths_[drone], VerticalHalfExtent(m, g) - pos[2]);
  }
  for (int i = 0; i < fleet.size(); ++i) {
    if (extents_[i] <= 0) extents_[i] = 1.0;
  }
  // Ghost discs are kept smaller than the slots' spacing so that a big formation stays a ring of
  // dots instead of one white band (O(n^2) once: 10^6 pairs for 1000 drones).
  for (size_t i = 0; i < fleet.offsets.size(); ++i) {
    for (size_t j = i + 1; j < fleet.offsets.size(); ++j) {
      slot_spacing_ = std::min(slot_spacing_, (fleet.offsets[i] - fleet.offsets[j]).norm());
    }
  }

  mjv_defaultScene(&scene_);
  int links = 0;
  for (const std::vector<int>& heard : fleet.topology.neighbours) links += heard.size();
  // Four geoms a link (its glow, its shaft and its head's two strokes) under packets; 33 for each
  // of up to kMarkedCollisions colliding pairs (two rings of 16 and a bar).
  const int collisions = 33 * std::min(fleet.size(), kMarkedCollisions);
  // A flight with events draws its repaired graph, which can have more links than the file's.
  links = 2 * links + 4 * fleet.size();
  mjv_makeScene(m, &scene_,
                m->ngeom + kExtraGeomsPerDrone * fleet.size() + 4 * links + collisions + 16);
  mjr_defaultContext(&context_);
  mjr_makeContext(m, &context_, FontScaleFor(height));
  if (target == RenderTarget::kWindow) {
    mjr_setBuffer(mjFB_WINDOW, &context_);
    if (!context_.windowAvailable || context_.currentBuffer != mjFB_WINDOW) {
      mjr_freeContext(&context_);
      mjv_freeScene(&scene_);
      throw std::runtime_error("renderer: the current OpenGL context has no window buffer");
    }
  } else {
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  }
  if (target == RenderTarget::kOffscreen &&
      (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width ||
       context_.offHeight < height)) {
    const std::string got =
        std::to_string(context_.offWidth) + "x" + std::to_string(context_.offHeight);
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("renderer: no offscreen buffer of " + std::to_string(width) + "x" +
                             std::to_string(height) + " (OpenGL gave " + got + ")");
  }
  if (!quality.trilinear_textures) {
    // MuJoCo mipmaps textures with trilinear filtering; bilinear within the nearest mip level
    // looks the same on the ground's checker and costs llvmpipe less.
    for (int t = 0; t < context_.ntexture; ++t) {
      if (context_.textureType[t] != mjTEXTURE_2D) continue;
      glBindTexture(GL_TEXTURE_2D, context_.texture[t]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  scene_.flags[mjRND_SHADOW] = quality.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = quality.skybox ? 1 : 0;
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
}

FleetRenderer::~FleetRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

mjvGeom* FleetRenderer::NewGeom() {
  if (scene_.ngeom >= scene_.maxgeom) return nullptr;
  return &scene_.geoms[scene_.ngeom++];
}

namespace {

// A flat box from a to b (horizontal, at height z): the trail ribbon and ring segments.
void MakeRibbon(mjvGeom* g, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double z,
                double half_width, double half_thickness, const Rgba& rgba) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  const Eigen::Vector2d u = length > 1e-9 ? Eigen::Vector2d(d / length) : Eigen::Vector2d(1, 0);
  // Overlap the ends by the half width so that consecutive segments join without gaps.
  const mjtNum size[3] = {0.5 * length + half_width, half_width, half_thickness};
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const mjtNum pos[3] = {mid.x(), mid.y(), z};
  const mjtNum mat[9] = {u.x(), -u.y(), 0, u.y(), u.x(), 0, 0, 0, 1};
  mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, rgba.data());
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->specular = 0;
  g->shininess = 0;
}

void MakeDisc(mjvGeom* g, const Eigen::Vector2d& c, double z, double radius, double half_thickness,
              const Rgba& rgba) {
  const mjtNum size[3] = {radius, half_thickness, 0};  // model-style: radius, half height
  const mjtNum pos[3] = {c.x(), c.y(), z};
  const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  mjv_initGeom(g, mjGEOM_CYLINDER, size, pos, mat, rgba.data());
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->specular = 0;
  g->shininess = 0;
}

}  // namespace

Rgba AgeColour(double fraction) {
  const float f =
      static_cast<float>(std::clamp(std::isfinite(fraction) ? fraction : 1.0, 0.0, 1.0));
  constexpr Rgba kFresh = {0.0f, 0.7f, 0.15f, 1}, kHalf = {0.9f, 0.72f, 0.0f, 1},
                 kOld = {0.85f, 0.0f, 0.0f, 1};
  const Rgba& a = f < 0.5f ? kFresh : kHalf;
  const Rgba& b = f < 0.5f ? kHalf : kOld;
  const float w = f < 0.5f ? 2 * f : 2 * f - 1;
  return {a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w, 1};
}

double FleetRenderer::DroneScale(int drone, double distance) const {
  const double wanted = kDroneScreenRadius * distance / std::max(1e-6, extents_[drone]);
  return std::clamp(wanted, 1.0, std::max(1.0, quality_.max_drone_scale));
}

void FleetRenderer::ScaleDrones(double distance) {
  // On screen, a drone's radius is about extent * scale / (distance tan(fovy / 2)) half-heights.
  const double tan_half = std::tan(0.5 * model_->vis.global.fovy * std::numbers::pi / 180.0);
  double largest_px = 0;
  for (int i = 0; i < fleet_.size(); ++i) {
    largest_px = std::max(
        largest_px, DroneScale(i, distance) * extents_[i] / (distance * tan_half) * 0.5 * height_);
  }
  detailed_ = !(largest_px < quality_.min_detail_px);
  int kept = 0;
  // Model geoms of drone bodies: scaled about the body's origin, or dropped when too small.
  for (int k = 0; k < scene_.ngeom; ++k) {
    mjvGeom& g = scene_.geoms[k];
    const bool model_geom = g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model_->ngeom;
    const int drone = model_geom ? drone_of_body_[model_->geom_bodyid[g.objid]] : -1;
    if (drone >= 0 && !detailed_) continue;
    if (kept != k) scene_.geoms[kept] = g;
    mjvGeom& scaled = scene_.geoms[kept++];
    if (drone < 0) continue;
    const double s = DroneScale(drone, distance);
    const mjtNum* origin = data_->xpos + 3 * fleet_.drones[drone].body;
    for (int a = 0; a < 3; ++a) {
      scaled.pos[a] = static_cast<float>(origin[a] + s * (scaled.pos[a] - origin[a]));
      scaled.size[a] = static_cast<float>(s * scaled.size[a]);
    }
  }
  scene_.ngeom = kept;
}

namespace {

// The colour of a drone whose controller is off (failed, or a reserve not yet joined).
constexpr Rgba kInactiveGrey = {0.45f, 0.45f, 0.45f, 1.0f};

bool Inactive(const FrameState& state, int i) {
  return i < static_cast<int>(state.sample.status.size()) && state.sample.status[i] != 0;
}

}  // namespace

void FleetRenderer::AddMarkers(const FrameState& state) {
  const double distance = state.camera.distance;
  // Marker sizes grow with the zoom so that they keep a minimum size on screen.
  // ... but ribbons stay narrower than the slots' spacing, so neighbours' trails stay apart.
  const double trail_half_width = std::min(std::max(0.35, 0.0045 * distance), 0.15 * slot_spacing_);
  const double ghost_radius = std::min(std::max(2.8, 0.03 * distance), 0.4 * slot_spacing_);
  const int n = fleet_.size();
  const int line_every = quality_.max_error_lines > 0
                             ? (n + quality_.max_error_lines - 1) / quality_.max_error_lines
                             : 0;
  for (int i = 0; i < n && i < static_cast<int>(state.sample.drones.size()); ++i) {
    const double scale = DroneScale(i, distance);
    const double marker_radius = 1.1 * scale * extents_[i];
    // The markers lie flat just below the (scaled) drone: z is their top layer.
    const double z = data_->xpos[3 * fleet_.drones[i].body + 2] - scale * depths_[i] - 0.3;
    const Rgba& c = Inactive(state, i) ? kInactiveGrey : colours_[i];
    const DroneSample& s = state.sample.drones[i];
    const Eigen::Vector2d p(s.x, s.y);
    // Trail: a ribbon below the drone, lighter than the drone and fading with age.
    static const std::vector<Eigen::Vector2d> kNoTrail;
    const auto& trail = i < static_cast<int>(state.trails.size()) ? state.trails[i] : kNoTrail;
    // Straight stretches are merged (within a fifth of the ribbon's width, at most a fifth of
    // the trail per segment, so that the fade keeps its steps): llvmpipe pays per geom.
    const std::vector<int> kept = SimplifyPolyline(trail, 0.2 * trail_half_width,
                                                   std::max(1, static_cast<int>(trail.size()) / 5));
    const double last = std::max<size_t>(1, trail.size() - 1);
    for (size_t k = 0; k + 1 < kept.size(); ++k) {
      mjvGeom* g = NewGeom();
      if (g == nullptr) return;
      const float age = static_cast<float>(0.5 * (kept[k] + kept[k + 1]) / last);  // 0 oldest
      MakeRibbon(g, trail[kept[k]], trail[kept[k + 1]], z - 0.4, trail_half_width, 0.05,
                 Lighten(c, 0.3f, 0.25f + 0.65f * age));
    }
    // Ghost: a translucent disc with a dot in its centre on the target slot, and a line from
    // the drone to it.
    if (i < static_cast<int>(state.slots.size()) && state.slots[i].allFinite()) {
      const Eigen::Vector2d slot = state.slots[i];
      mjvGeom* disc = NewGeom();
      if (disc == nullptr) return;
      MakeDisc(disc, slot, z - 0.3, ghost_radius, 0.04, Lighten(c, 0.35f, 0.45f));
      mjvGeom* dot = NewGeom();
      if (dot == nullptr) return;
      MakeDisc(dot, slot, z - 0.2, 0.18 * ghost_radius, 0.05, Lighten(c, 0.6f, 1.0f));
      if (line_every > 0 && i % line_every == 0 && (slot - p).norm() > marker_radius) {
        mjvGeom* g = NewGeom();
        if (g == nullptr) return;
        MakeRibbon(g, p, slot, z - 0.2, 0.4 * trail_half_width, 0.04, {1, 1, 1, 0.6f});
      }
    }
    // A base under the drone in a darker shade of its colour: it outlines the drone and keeps
    // its colour visible on the ground's checker.
    mjvGeom* g = NewGeom();
    if (g == nullptr) return;
    const float shade = detailed_ ? 0.6f : 1.0f;  // alone, the marker is the drone: its colour
    MakeDisc(g, p, z - 0.05, marker_radius, 0.05, {shade * c[0], shade * c[1], shade * c[2], 1});
  }
}

void FleetRenderer::AddCollisions(const FrameState& state) {
  const TelemetrySample& sample = state.sample;
  const int n = std::min<int>(fleet_.size(), static_cast<int>(sample.drones.size()));
  if (n < 2) return;
  positions_.resize(n);
  double largest = 0;
  for (int i = 0; i < n; ++i) {
    positions_[i] = {sample.drones[i].x, sample.drones[i].y};
    largest = std::max(largest, fleet_.safety.radius[i]);
  }
  // Pairs whose centres are closer than r_i + r_j (fleet/safety_spec.h): a red ring about each
  // drone, half again as large as the drone is drawn, and a red bar joining them.
  const Rgba red = {1.0f, 0.08f, 0.05f, 0.9f};
  const double distance = state.camera.distance;
  const double half_width = std::max(0.5, 0.006 * distance);
  grid_.Build(positions_, 2 * largest);
  for (int i = 0; i < n; ++i) {
    const double z = data_->xpos[3 * fleet_.drones[i].body + 2];
    grid_.ForEachNear(positions_[i], 2 * largest, [&](int j, double) {
      if (j <= i || j >= n) return;
      if ((positions_[i] - positions_[j]).norm() >=
          fleet_.safety.radius[i] + fleet_.safety.radius[j])
        return;
      // An outline, not a disc: a drone may itself be red (fleet/drone_colours.h).
      for (int k : {i, j}) {
        const double radius = 1.5 * DroneScale(k, distance) * extents_[k];
        constexpr int kSegments = 16;
        for (int q = 0; q < kSegments; ++q) {
          const double a0 = 2 * M_PI * q / kSegments, a1 = 2 * M_PI * (q + 1) / kSegments;
          mjvGeom* g = NewGeom();
          if (g == nullptr) return;
          MakeRibbon(g, positions_[k] + radius * Eigen::Vector2d(std::cos(a0), std::sin(a0)),
                     positions_[k] + radius * Eigen::Vector2d(std::cos(a1), std::sin(a1)), z + 0.5,
                     half_width, 0.05, red);
          g->emission = 0.6f;
        }
      }
      mjvGeom* bar = NewGeom();
      if (bar == nullptr) return;
      MakeRibbon(bar, positions_[i], positions_[j], z + 0.5, half_width, 0.05, red);
      bar->emission = 0.6f;
    });
  }
}

void FleetRenderer::AddSelection(const FrameState& state) {
  const int i = state.selected;
  if (i < 0 || i >= static_cast<int>(drawn_positions_.size())) return;
  const Rgba white = {1, 1, 1, 0.95f};
  const double distance = state.camera.distance;
  const double half_width = std::max(0.3, 0.004 * distance);
  const double z = data_->xpos[3 * fleet_.drones[i].body + 2] + 0.6;
  // A ring about the drone as drawn (twice its marker disc: clear of the collision marks).
  const Eigen::Vector2d c = drawn_positions_[i];
  const double radius = 1.8 * drawn_radii_[i];
  constexpr int kSegments = 24;
  for (int q = 0; q < kSegments; ++q) {
    const double a0 = 2 * M_PI * q / kSegments, a1 = 2 * M_PI * (q + 1) / kSegments;
    mjvGeom* g = NewGeom();
    if (g == nullptr) return;
    MakeRibbon(g, c + radius * Eigen::Vector2d(std::cos(a0), std::sin(a0)),
               c + radius * Eigen::Vector2d(std::cos(a1), std::sin(a1)), z, half_width, 0.05,
               white);
    g->emission = 0.6f;
  }
  // The push: a line from the drone to the point it is pulled towards, and a dot there.
  if (state.push_anchor) {
    const Rgba orange = {1.0f, 0.55f, 0.0f, 0.95f};
    mjvGeom* line = NewGeom();
    if (line == nullptr) return;
    MakeRibbon(line, c, *state.push_anchor, z + 0.1, half_width, 0.05, orange);
    line->emission = 0.6f;
    mjvGeom* dot = NewGeom();
    if (dot == nullptr) return;
    MakeDisc(dot, *state.push_anchor, z + 0.1, 0.5 * drawn_radii_[i], 0.06, orange);
    dot->emission = 0.6f;
  }
}

void FleetRenderer::AddLinks(const FrameState& state) {
  const TelemetrySample& sample = state.sample;
  const int n = fleet_.size();
  // Every link under packets; a selected drone's in-links alone, with or without packets.
  const bool packets = static_cast<int>(sample.network.size()) == n;
  // A flight with events shows its repaired graph whatever its network.
  if (static_cast<int>(sample.drones.size()) != n ||
      (!packets && state.selected < 0 && state.links == nullptr)) {
    return;
  }
  const std::vector<std::vector<int>>& graph =
      state.links ? *state.links : fleet_.topology.neighbours;
  const double distance = state.camera.distance;
  // Half as wide as a trail, so that a link reads at any zoom; a glow six times as wide.
  const double half_width = 0.5 * std::min(std::max(0.35, 0.0045 * distance), 0.15 * slot_spacing_);
  const double red = state.aoi_red_s > 0 ? state.aoi_red_s : 1.0;
  std::vector<Eigen::Vector2d> positions(n);
  std::vector<double> radii(n), heights(n);
  for (int i = 0; i < n; ++i) {
    positions[i] = {sample.drones[i].x, sample.drones[i].y};
    const double scale = DroneScale(i, distance);
    radii[i] = 1.1 * scale * extents_[i];
    heights[i] = data_->xpos[3 * fleet_.drones[i].body + 2] - scale * depths_[i] - 0.3;
  }
  for (int i = 0; i < n; ++i) {
    if (state.selected >= 0 && i != state.selected) continue;
    // Reading continuously, every link's age of information is the delay tau(t).
    const Rgba colour = AgeColour((packets ? sample.network[i].aoi : sample.tau) / red);
    const double flash = i < static_cast<int>(state.loss_flash.size()) ? state.loss_flash[i] : 0;
    for (int j : graph[i]) {
      const Eigen::Vector2d d = positions[i] - positions[j];
      const double length = d.norm();
      if (length <= radii[i] + radii[j]) continue;  // overlapping drones: nothing to show
      const Eigen::Vector2d u = d / length;
      // Shifted to its right, so that the two links of a pair that hear each other stay apart.
      const Eigen::Vector2d side = 2 * half_width * Eigen::Vector2d(u.y(), -u.x());
      const Eigen::Vector2d from = positions[j] + radii[j] * u + side;
      const Eigen::Vector2d to = positions[i] - radii[i] * u + side;
      const double z = std::min(heights[i], heights[j]) - 0.1;  // above the trails and ghosts
      if (flash > 0) {
        mjvGeom* glow = NewGeom();
        if (glow == nullptr) return;
        MakeRibbon(glow, from, to, z - 0.02, 6 * half_width, 0.03,
                   {1, 1, 1, static_cast<float>(0.85 * flash)});
      }
      // The arrow: a flat shaft and a chevron at the receiver, lit by their own colour (the
      // scene's light would shade them like the ground).
      const Eigen::Vector2d back = -u;
      const double head = std::min(6 * half_width, 0.4 * (to - from).norm());
      const Eigen::Vector2d normal(-u.y(), u.x());
      const Eigen::Vector2d barbs[2] = {to + head * (0.9 * back + 0.45 * normal),
                                        to + head * (0.9 * back - 0.45 * normal)};
      const std::pair<Eigen::Vector2d, Eigen::Vector2d> strokes[3] = {
          {from, to}, {barbs[0], to}, {barbs[1], to}};
      for (const auto& [a, b] : strokes) {
        mjvGeom* g = NewGeom();
        if (g == nullptr) return;
        MakeRibbon(g, a, b, z, half_width, 0.04, colour);
        g->emission = 0.25f;
      }
    }
  }
}

void FleetRenderer::DrawHud(const FrameState& state) {
  const mjrRect viewport = {0, 0, width_, height_};
  const FormationMetrics& m = state.metrics;
  // Over packets tau is the largest age of information over the links.
  const bool packets = !state.sample.network.empty();
  char values[256];
  if (HudLines(height_) == 5) {
    std::snprintf(values, sizeof(values), "%.2f s\n%.3f s\n%.2f m\n%.2f m/s\n%.2f deg", state.t,
                  state.sample.tau, m.formation_error_m, m.speed_spread_mps, m.heading_spread_deg);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport,
                packets ? "Time\nMax age of info\nFormation error\nSpeed spread\nHeading spread"
                        : "Time\nDelay tau\nFormation error\nSpeed spread\nHeading spread",
                values, &context_);
  } else {  // small frames: the same numbers on three lines
    std::snprintf(values, sizeof(values), "%.2f s, %.3f s\n%.2f m\n%.1f m/s, %.1f deg", state.t,
                  state.sample.tau, m.formation_error_m, m.speed_spread_mps, m.heading_spread_deg);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport,
                packets ? "t, age\nError\nSpread" : "t, tau\nError\nSpread", values, &context_);
  }
  if (!packets && state.selected >= 0 && state.aoi_red_s > 0) {
    // The selected drone's links, reading continuously: their age is tau(t).
    char key[160];
    std::snprintf(key, sizeof(key), "Link age: green 0 s, yellow %.3f s, red %.3f s",
                  0.5 * state.aoi_red_s, state.aoi_red_s);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, key, "", &context_);
  }
  if (packets && state.aoi_red_s > 0) {
    // The links' colour key, top right: inside the band the camera keeps free for the HUD.
    char key[160];
    if (HudLines(height_) == 5) {
      std::snprintf(key, sizeof(key),
                    "Link age: green 0 s, yellow %.3f s, red %.3f s\nWhite glow: a packet lost",
                    0.5 * state.aoi_red_s, state.aoi_red_s);
    } else {
      std::snprintf(key, sizeof(key), "Age: green 0, red %.2f s", state.aoi_red_s);
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, key, "", &context_);
  }
}

void FleetRenderer::Render(const FrameState& state) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const int n = std::min<int>(fleet_.size(), static_cast<int>(state.sample.drones.size()));
  for (int i = 0; i < n; ++i) {
    const Drone& drone = fleet_.drones[i];
    const DroneSample& s = state.sample.drones[i];
    d->qpos[drone.qpos_x] = s.x;
    d->qpos[drone.qpos_y] = s.y;
    d->qpos[drone.qpos_yaw] = s.theta;
  }
  mj_kinematics(m, d);
  mj_camlight(m, d);

  camera_.lookat[0] = state.camera.lookat.x();
  camera_.lookat[1] = state.camera.lookat.y();
  camera_.lookat[2] = n > 0 ? d->xpos[3 * fleet_.drones[0].body + 2] : 0;
  camera_.distance = state.camera.distance;
  camera_.azimuth = state.camera.azimuth_deg;
  camera_.elevation = state.camera.elevation_deg;
  mjv_updateScene(m, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  ScaleDrones(state.camera.distance);
  // A failed or parked drone is drawn grey.
  for (int g = 0; g < scene_.ngeom && !state.sample.status.empty(); ++g) {
    mjvGeom& geom = scene_.geoms[g];
    if (geom.objtype != mjOBJ_GEOM || geom.objid < 0) continue;
    const int drone = drone_of_body_[m->geom_bodyid[geom.objid]];
    if (drone < 0 || !Inactive(state, drone)) continue;
    const float alpha = geom.rgba[3];
    std::copy(kInactiveGrey.begin(), kInactiveGrey.end(), geom.rgba);
    geom.rgba[3] = alpha;
  }
  drawn_positions_.resize(n);
  drawn_radii_.resize(n);
  for (int i = 0; i < n; ++i) {
    drawn_positions_[i] = {state.sample.drones[i].x, state.sample.drones[i].y};
    drawn_radii_[i] = 1.1 * DroneScale(i, state.camera.distance) * extents_[i];
  }
  if (quality_.markers) {
    AddMarkers(state);
    AddLinks(state);
    AddCollisions(state);
  }
  AddSelection(state);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (quality_.hud) DrawHud(state);
}

void FleetRenderer::SetSize(int width, int height) {
  if (target_ != RenderTarget::kWindow) {
    throw std::logic_error("FleetRenderer::SetSize: the offscreen buffer has a fixed size");
  }
  width_ = std::max(1, width);
  height_ = std::max(1, height);
}

void FleetRenderer::Overlay(int grid, const std::string& left, const std::string& right) {
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_overlay(mjFONT_NORMAL, grid, viewport, left.c_str(), right.c_str(), &context_);
}

std::optional<Eigen::Vector2d> FleetRenderer::PlanePoint(double relx, double rely) const {
  if (fleet_.size() == 0) return std::nullopt;
  // The ray of mjv_select: from the camera's head, through the point of the near plane's
  // frustum at (relx, rely), the frustum's width matching the viewport's aspect.
  const mjvGLCamera cam = mjv_averageCamera(scene_.camera, scene_.camera + 1);
  mjtNum head[3], forward[3], up[3], left[3];
  mjv_cameraInModel(head, forward, up, &scene_);
  mju_cross(left, up, forward);
  mju_normalize3(left);
  const double aspect = static_cast<double>(width_) / std::max(1, height_);
  const double half_width = 0.5 * aspect * (cam.frustum_top - cam.frustum_bottom);
  Eigen::Vector3d ray;
  for (int a = 0; a < 3; ++a) {
    ray[a] = forward[a] * cam.frustum_near +
             up[a] * (cam.frustum_bottom + rely * (cam.frustum_top - cam.frustum_bottom)) -
             left[a] * (cam.frustum_center + (2 * relx - 1) * half_width);
  }
  const double plane_z = data_->xpos[3 * fleet_.drones[0].body + 2];
  if (!(std::abs(ray.z()) > 1e-12)) return std::nullopt;
  const double s = (plane_z - head[2]) / ray.z();
  if (!(s > 0)) return std::nullopt;
  return Eigen::Vector2d(head[0] + s * ray.x(), head[1] + s * ray.y());
}

int FleetRenderer::DroneAt(double relx, double rely) const {
  const std::optional<Eigen::Vector2d> p = PlanePoint(relx, rely);
  if (!p) return -1;
  // 12 pixels at the point's distance: the frustum's height at unit depth times the depth.
  const mjvGLCamera cam = mjv_averageCamera(scene_.camera, scene_.camera + 1);
  mjtNum head[3];
  mjv_cameraInModel(head, nullptr, nullptr, &scene_);
  const double depth = std::hypot(p->x() - head[0], p->y() - head[1],
                                  data_->xpos[3 * fleet_.drones[0].body + 2] - head[2]);
  const double metres_per_pixel =
      (cam.frustum_top - cam.frustum_bottom) / cam.frustum_near * depth / std::max(1, height_);
  int best = -1;
  double best_distance = INFINITY;
  for (size_t i = 0; i < drawn_positions_.size(); ++i) {
    const double d = (drawn_positions_[i] - *p).norm();
    if (d <= std::max(drawn_radii_[i], 12 * metres_per_pixel) && d < best_distance) {
      best = static_cast<int>(i);
      best_distance = d;
    }
  }
  return best;
}

void FleetRenderer::ReadPixels(unsigned char* rgb) {
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_readPixels(rgb, nullptr, viewport, &context_);
}

void FleetRenderer::ReadPixelsBgr(unsigned char* bgr) {
  // What mjr_readPixels does, in the other channel order: resolve the multisamples into
  // MuJoCo's resolve buffer, read, and leave the offscreen buffer bound for the next frame. A
  // window is read from its back buffer, where the frame was drawn.
  const bool resolve = target_ == RenderTarget::kOffscreen && context_.offSamples > 0;
  if (resolve) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, context_.offFBO);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, context_.offFBO_r);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, context_.offFBO_r);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);  // rows of 3 * width bytes, no padding
  if (target_ == RenderTarget::kWindow) glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width_, height_, GL_BGR, GL_UNSIGNED_BYTE, bgr);
  if (resolve) glBindFramebuffer(GL_FRAMEBUFFER, context_.offFBO);
}

}  // namespace formation
