// The report of a flight (`formation run`, `formation render`, a sweep's row): the summary JSON,
// the one-line result and the writing of both outputs. The one place they are made.
#ifndef FORMATION_SRC_REPORTS_RUN_REPORT_H_
#define FORMATION_SRC_REPORTS_RUN_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "fleet/model.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"

namespace formation {

// The summary JSON of a run (keys documented in README.md).
nlohmann::json SummaryJson(const Fleet& fleet, const SimulationOptions& options,
                           const RunSummary& summary);
nlohmann::json SummaryJson(const Fleet& fleet, const SimulationOptions& options,
                           const RunResult& result);

// The one-line result on stdout: "NAME: t = ..., formation error ..., settled at ...".
std::string RunResultLine(const Fleet& fleet, const RunSummary& summary);
// The summary's "safety" object: the closest pass, the collisions, the filter's counters.
nlohmann::json SafetyJson(const Fleet& fleet, const SafetySummary& safety);
// The line on stderr of a diverged run: when, why, and where its outputs are.
std::string DivergedLine(const RunSummary& summary, const std::string& telemetry_path,
                         const std::string& summary_path);

// After a flight streamed into `telemetry`: writes the summary JSON to `summary_path` and commits
// the telemetry CSV, both or neither (the summary is written whole to a temporary file first, so
// a summary that cannot be written leaves an older CSV at the telemetry path as it was), then
// prints RunResultLine on stdout or, for a diverged run, DivergedLine on stderr. Throws
// InputError naming --summary or --telemetry.
void WriteRunOutputs(const Fleet& fleet, const SimulationOptions& options,
                     const RunSummary& summary, TelemetryCsvWriter& telemetry,
                     const std::string& summary_path);

}  // namespace formation

#endif  // FORMATION_SRC_REPORTS_RUN_REPORT_H_
