// Each drone's identifying colour, read from the model: the video (render/) and the figures
// (plot) draw drone i in the same colour, the one its MJCF gives it.
#ifndef FORMATION_SRC_FLEET_DRONE_COLOURS_H_
#define FORMATION_SRC_FLEET_DRONE_COLOURS_H_

#include <array>
#include <vector>

#include "fleet/model.h"

namespace formation {

using Rgba = std::array<float, 4>;  // components in [0, 1]

// The most saturated colour among the geoms of each drone's body (a geom's material rgba when
// it has a material, else its own rgba), opaque; light grey for a drone without any colour.
// In drone order (Fleet::drones).
std::vector<Rgba> DroneColours(const Fleet& fleet);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_DRONE_COLOURS_H_
