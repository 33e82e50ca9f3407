// `formation analyze` as a library call, shared by the CLI and the Python binding: its flags,
// their checks (InputError naming the flag) and the analysis of a fleet or a system file.
#ifndef FORMATION_SRC_ANALYSIS_ANALYZE_REQUEST_H_
#define FORMATION_SRC_ANALYSIS_ANALYZE_REQUEST_H_

#include <optional>
#include <string>

#include "analysis/analysis_report.h"
#include "analysis/analyze.h"

namespace formation {

// Beyond this many states the three LMIs take more than about a minute (hexagon6, 17 states:
// seconds; ring20, 59 states: 10 to 30 CPU-minutes), so by default they are skipped.
inline constexpr int kLmiDefaultMaxStates = 20;

// A fleet file (its reduced loop at `gains`, default the model's) or a system file {"A", "B"};
// d defaults to the model's formation/delay_rate_bound (0.5 for a system).
struct AnalyzeRequest {
  std::string model;  // a fleet file's path (the CLI resolves shipped names first)
  std::string gains;  // "k1,k2,k3,k4"; empty: the model's
  std::optional<double> d;
  std::string system;  // non-empty: analyse this file instead of the fleet
  // --bounds theorem1,theorem2,wirtinger,smallgain,exact; none: every bound, the LMIs only up
  // to kLmiDefaultMaxStates states.
  std::optional<std::string> bounds;
};

struct AnalyzeOutcome {
  AnalysisReport report;
  AnalysisSubject subject;  // ToJson(report, subject) is what `analyze --json` prints
  std::string note;         // why bounds were skipped by default; empty if none were
};

// --bounds's list as options; InputError naming --bounds on an unknown name.
AnalysisOptions ParseBounds(const std::string& list);

// Checks every flag before any work, then analyses.
AnalyzeOutcome RunAnalyze(const AnalyzeRequest& request);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_ANALYZE_REQUEST_H_
