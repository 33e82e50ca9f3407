// Record stage: the telemetry rows (telemetry.h), handed to the flight's sink as they are made.
//
// Reads: frame.measured, frame.commands, frame.tau, (packets) frame.network and (pushes)
// frame.push, after physics:
// the row at t_k is the state measured at t_k and the commands computed for it.
// Writes: one TelemetrySample to the sink every `stride` steps and at the last step, except for
// a frame that is not finite (a non-finite row would poison every reader; the summary says why
// the run stopped).
#ifndef FORMATION_SRC_FLIGHT_RECORD_H_
#define FORMATION_SRC_FLIGHT_RECORD_H_

#include "fleet/model.h"
#include "flight/frame.h"
#include "flight/telemetry.h"

namespace formation {

// The frame as a telemetry row; sample's vectors are resized to the frame's.
void FillSample(const FlightFrame& frame, TelemetrySample& sample);

class Recorder {
 public:
  // `statuses`: the N_status columns (a fleet with a schedule or reserves); `pushes`: the
  // N_push_x,N_push_y columns (the viewer's flights).
  Recorder(const Fleet& fleet, long stride, bool packets, bool statuses, bool pushes,
           TelemetrySink& sink);
  void Step(const FlightFrame& frame);

 private:
  long stride_;
  bool statuses_;
  TelemetrySink& sink_;
  TelemetrySample sample_;
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_RECORD_H_
