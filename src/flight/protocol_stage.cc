#include "flight/protocol_stage.h"

#include "flight/protocol.h"

namespace formation {

void RunProtocol(const Fleet& fleet, const Gains& gains, FlightFrame& frame) {
  const FleetMode& mode = *frame.mode;
  for (int i = 0; i < fleet.size(); ++i) {
    if (!mode.active(i)) {
      frame.u[i].setZero();
      continue;
    }
    LocalView& view = frame.views[i];
    if (mode.topology.informed[i]) view.target_velocity = fleet.target_velocity;
    frame.u[i] = ConsensusInput(gains, view);
  }
}

}  // namespace formation
