#include "flight/protocol_stage.h"

#include "flight/protocol.h"

namespace formation {

void RunProtocol(const Fleet& fleet, const Gains& gains, FlightFrame& frame) {
  for (int i = 0; i < fleet.size(); ++i) {
    LocalView& view = frame.views[i];
    if (fleet.topology.informed[i]) view.target_velocity = fleet.target_velocity;
    frame.u[i] = ConsensusInput(gains, view);
  }
}

}  // namespace formation
