#include "flight/continuous_reading.h"

namespace formation {

ContinuousReading::ContinuousReading(const Fleet& fleet, const DelayLaw& delay, double reach)
    : fleet_(fleet),
      delay_(delay),
      history_(fleet.size(), fleet.model->opt.timestep, reach),
      delayed_(fleet.size()) {}

void ContinuousReading::Rebuild(const FleetMode& mode) {
  received_.clear();
  begin_.clear();
  for (int i = 0; i < fleet_.size(); ++i) {
    begin_.push_back(static_cast<int>(received_.size()));
    for (int j : mode.topology.neighbours[i]) received_.push_back({{}, mode.offsets[j]});
  }
  begin_.push_back(static_cast<int>(received_.size()));
}

void ContinuousReading::Step(FlightFrame& frame) {
  const FleetMode& mode = *frame.mode;
  if (frame.mode_version != mode_version_) {
    Rebuild(mode);
    mode_version_ = frame.mode_version;
  }
  history_.Publish(frame.published);
  frame.tau = delay_.Tau(frame.t);
  history_.AtAll(frame.t - frame.tau, delayed_);
  const std::span<const ReceivedState> all(received_);
  for (int i = 0; i < fleet_.size(); ++i) {
    const std::vector<int>& neighbours = mode.topology.neighbours[i];
    for (size_t s = 0; s < neighbours.size(); ++s) {
      received_[begin_[i] + s].state = delayed_[neighbours[s]];
    }
    frame.views[i] = {{delayed_[i], mode.offsets[i]},
                      all.subspan(begin_[i], begin_[i + 1] - begin_[i]),
                      std::nullopt,
                      {}};
  }
}

}  // namespace formation
