// A telemetry without the simulation, for the renderer's tests and benchmark: the drones start
// at the fleet's keyframe and converge, critically damped, onto their slots of a formation that
// flies at the target velocity.
#ifndef FORMATION_RENDER_SYNTHETIC_TELEMETRY_H_
#define FORMATION_RENDER_SYNTHETIC_TELEMETRY_H_

#include "fleet/model.h"
#include "flight/telemetry.h"

namespace formation {

// Samples at 0, 1/rate_hz, ..., duration_s; converges with time constant settle_s; tau(t) =
// 0.15 sin^2(t).
Telemetry SyntheticConvergingTelemetry(const Fleet& fleet, double duration_s, double rate_hz = 100,
                                       double settle_s = 1.5);

}  // namespace formation

#endif  // FORMATION_RENDER_SYNTHETIC_TELEMETRY_H_
