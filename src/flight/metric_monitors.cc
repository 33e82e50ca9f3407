#include "flight/metric_monitors.h"

#include <algorithm>
#include <cmath>

#include "flight/metrics.h"
#include "flight/record.h"

namespace formation {

void SideslipMonitor::Observe(FlightFrame& frame, RunSummary& summary) {
  if (frame.t < kSideslipGraceS || !std::isfinite(frame.tau)) return;
  for (const Measured& s : frame.measured) {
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
  TelemetrySample sample;
  FillSample(frame, sample);
  summary.final = ComputeMetrics(sample, fleet_.offsets, fleet_.target_velocity);
  double velocity_error = 0;
  for (const Measured& s : frame.measured) {
    velocity_error =
        std::max(velocity_error, (s.published.velocity - fleet_.target_velocity).norm());
  }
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

}  // namespace formation
