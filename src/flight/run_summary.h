// What a flight reports when it ends: the summary that `run` writes as JSON
// (reports/run_report.h) and the monitors fill (flight/monitors.h).
#ifndef FORMATION_SRC_FLIGHT_RUN_SUMMARY_H_
#define FORMATION_SRC_FLIGHT_RUN_SUMMARY_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fleet/gains.h"
#include "flight/metrics.h"

namespace formation {

// Side slip is judged after the initial transient: from this time on.
inline constexpr double kSideslipGraceS = 5.0;
// The formation counts as settled once its error stays below this.
inline constexpr double kSettleErrorM = 1.0;

// One link's counters over a sampled flight (link.h).
struct LinkSummary {
  int from = 0, to = 0;  // drone indices, j -> i
  std::int64_t sent = 0, lost = 0, late = 0;
  double max_age_s = 0, mean_age_s = 0;
};

struct RunSummary {
  Gains gains;
  std::string delay;
  double end_time_s = 0;
  FormationMetrics final;
  double final_velocity_error_mps = 0;  // from the true world velocity, side slip included
  double max_sideslip_mps = 0;          // max |v_lat| for t >= kSideslipGraceS
  double max_sideslip_ratio = 0;        // max |v_lat| / |v| for t >= kSideslipGraceS
  std::optional<double> settle_time_s;
  bool diverged = false;
  std::string divergence_reason;
  std::vector<LinkSummary> links;  // sampled networks only, in the order of formation/neighbours
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_RUN_SUMMARY_H_
