#include "fleet/drone_colours.h"

#include <algorithm>

namespace formation {
namespace {

double Saturation(const float* rgb) {
  const double hi = std::max({rgb[0], rgb[1], rgb[2]});
  const double lo = std::min({rgb[0], rgb[1], rgb[2]});
  return hi > 0 ? (hi - lo) / hi : 0;
}

}  // namespace

std::vector<Rgba> DroneColours(const Fleet& fleet) {
  const mjModel* m = fleet.model.get();
  std::vector<Rgba> colours;
  for (const Drone& drone : fleet.drones) {
    Rgba best = {0.8f, 0.8f, 0.8f, 1.0f};
    double best_saturation = -1;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != drone.body) continue;
      const int mat = m->geom_matid[g];
      const float* rgba = mat >= 0 ? m->mat_rgba + 4 * mat : m->geom_rgba + 4 * g;
      const double s = Saturation(rgba);
      if (s > best_saturation) {
        best_saturation = s;
        best = {rgba[0], rgba[1], rgba[2], 1.0f};
      }
    }
    colours.push_back(best);
  }
  return colours;
}

}  // namespace formation
