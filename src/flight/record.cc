#include "flight/record.h"

#include <string>
#include <vector>

namespace formation {

void FillSample(const FlightFrame& frame, TelemetrySample& sample) {
  sample.t = frame.t;
  sample.tau = frame.tau;
  sample.drones.resize(frame.measured.size());
  for (size_t i = 0; i < frame.measured.size(); ++i) {
    const Measured& s = frame.measured[i];
    sample.drones[i] = {s.published.position.x(),
                        s.published.position.y(),
                        s.body.theta,
                        s.body.v,
                        s.body.omega,
                        s.body.thrust,
                        frame.commands[i].torque,
                        frame.commands[i].thrust_rate};
  }
  sample.network = frame.network;
  sample.push = frame.push;
  sample.min_clearance = frame.min_clearance;
}

Recorder::Recorder(const Fleet& fleet, long stride, bool packets, bool statuses, bool pushes,
                   TelemetrySink& sink)
    : stride_(stride), statuses_(statuses), sink_(sink) {
  TelemetryLayout layout;
  layout.drone_names.reserve(fleet.size());
  for (const Drone& drone : fleet.drones) layout.drone_names.push_back(drone.name);
  layout.packets = packets;
  layout.statuses = statuses;
  layout.pushes = pushes;
  sink_.Begin(layout);
}

void Recorder::Step(const FlightFrame& frame) {
  if ((frame.step % stride_ != 0 && !frame.last) || !frame.finite) return;
  FillSample(frame, sample_);
  sample_.status.clear();
  if (statuses_) {
    for (DroneStatus status : frame.mode->status) {
      sample_.status.push_back(static_cast<std::uint8_t>(status));
    }
  }
  sink_.Add(sample_);
}

}  // namespace formation
