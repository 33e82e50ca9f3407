// `formation analyze` as a library call, shared by the CLI and the Python binding: its flags,
// their checks (InputError naming the flag) and the analysis of a fleet or a system file.
#ifndef FORMATION_SRC_ANALYSIS_ANALYZE_REQUEST_H_
#define FORMATION_SRC_ANALYSIS_ANALYZE_REQUEST_H_

#include <optional>
#include <string>

#include "analysis/analysis_report.h"
#include "analysis/analyze.h"
#include "analysis/schedule_analysis.h"
#include "fleet/model.h"
#include "flight/scenario.h"

namespace formation {

// Beyond this many states the three LMIs take more than about a minute (hexagon6, 17 states:
// seconds; ring20, 59 states: 10 to 30 CPU-minutes), so by default they are skipped.
inline constexpr int kLmiDefaultMaxStates = 20;

// A scenario (scenario.h: its fleet's reduced loop at its gains, judged against its delay law and
// its effective network) or a system file {"A", "B"}; d defaults to the model's
// formation/delay_rate_bound (0.5 for a system).
struct AnalyzeRequest {
  Scenario scenario;  // its model: a fleet file's path (the CLI resolves shipped names first)
  std::optional<double> d;
  std::string system;  // non-empty: analyse this file instead of the fleet
  // --bounds theorem1,theorem2,wirtinger,smallgain,exact; none: every bound, the LMIs only up
  // to kLmiDefaultMaxStates states.
  std::optional<std::string> bounds;
};

struct AnalyzeOutcome {
  // A fleet with a schedule or reserves: its initial mode's (the active drones at t = 0).
  AnalysisReport report;
  AnalysisSubject subject;  // ToJson(report, subject) is what `analyze --json` prints
  std::string note;         // why bounds were skipped by default; empty if none were
  // A fleet with a schedule (--events or formation/events): every mode it passes through.
  std::optional<ScheduleAnalysis> schedule;
};

// --bounds's list as options; InputError naming --bounds on an unknown name.
AnalysisOptions ParseBounds(const std::string& list);

// Checks every flag before any work, then analyses (the fleet loaded from the scenario's model).
AnalyzeOutcome RunAnalyze(const AnalyzeRequest& request);
// The same for a fleet already loaded (Python's Fleet); the scenario's model is not read.
AnalyzeOutcome RunAnalyze(const AnalyzeRequest& request, const Fleet& fleet);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_ANALYZE_REQUEST_H_
