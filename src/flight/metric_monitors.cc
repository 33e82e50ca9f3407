#include "flight/metric_monitors.h"

#include <algorithm>
#include <cmath>

#include "flight/metrics.h"
#include "flight/record.h"

namespace formation {

void SideslipMonitor::Observe(FlightFrame& frame, RunSummary& summary) {
  if (frame.t < kSideslipGraceS || !std::isfinite(frame.tau)) return;
  for (size_t i = 0; i < frame.measured.size(); ++i) {
    if (!frame.mode->active(i)) continue;
    const Measured& s = frame.measured[i];
    summary.max_sideslip_mps = std::max(summary.max_sideslip_mps, std::abs(s.sideslip));
    summary.max_sideslip_ratio =
        std::max(summary.max_sideslip_ratio, std::abs(s.sideslip) / std::abs(s.body.v));
  }
}

void FinalMetricsMonitor::Finish(const FlightFrame& frame, RunSummary& summary) {
  if (!frame.finite) {
    summary.final = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
    summary.final_velocity_error_mps = INFINITY;
    return;
  }
  TelemetrySample all, sample;
  FillSample(frame, all);
  // The active drones and their slots.
  const FleetMode& mode = *frame.mode;
  std::vector<Eigen::Vector2d> offsets;
  double velocity_error = 0;
  for (size_t i = 0; i < all.drones.size(); ++i) {
    if (!mode.active(i)) continue;
    sample.drones.push_back(all.drones[i]);
    offsets.push_back(mode.offsets[i]);
    velocity_error = std::max(
        velocity_error, (frame.measured[i].published.velocity - fleet_.target_velocity).norm());
  }
  summary.final = ComputeMetrics(sample, offsets, fleet_.target_velocity);
  summary.final_velocity_error_mps = velocity_error;
}

void SettleMonitor::Observe(FlightFrame& frame, RunSummary&) {
  if (frame.errors.formation_error_m >= kSettleErrorM || !frame.finite) last_unsettled_ = frame.t;
}

void SettleMonitor::Finish(const FlightFrame&, RunSummary& summary) {
  if (!summary.diverged && summary.final.formation_error_m < kSettleErrorM) {
    summary.settle_time_s = last_unsettled_ + dt_;
  }
}

void ReformMonitor::Close(RunSummary& summary) const {
  if (!(last_error_ < kSettleErrorM)) return;
  for (size_t e = first_; e < tracked_; ++e) {
    EventSummary& event = summary.events[e];
    event.reform_time_s = std::max(0.0, last_unsettled_ + dt_ - event.t);
  }
}

void ReformMonitor::Observe(FlightFrame& frame, RunSummary& summary) {
  if (summary.events.size() != tracked_) {
    Close(summary);
    first_ = tracked_;
    tracked_ = summary.events.size();
    last_unsettled_ = -1;
  }
  if (tracked_ == 0) return;
  if (frame.errors.formation_error_m >= kSettleErrorM || !frame.finite) last_unsettled_ = frame.t;
  last_error_ = frame.finite ? frame.errors.formation_error_m : INFINITY;
}

void ReformMonitor::Finish(const FlightFrame&, RunSummary& summary) {
  if (!summary.diverged) Close(summary);
}

}  // namespace formation
