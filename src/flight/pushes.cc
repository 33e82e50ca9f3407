#include "flight/pushes.h"

namespace formation {

void ReadPushes(std::span<const DroneSlot> slots, FlightFrame& frame) {
  for (size_t i = 0; i < slots.size(); ++i) {
    const mjtNum* f = slots[i].data->xfrc_applied + 6 * slots[i].drone->body;
    frame.push[i] = {f[0], f[1]};
  }
}

}  // namespace formation
