// The report of `formation analyze`, JSON and text: the one place both are written.
#ifndef FORMATION_SRC_ANALYSIS_ANALYSIS_REPORT_H_
#define FORMATION_SRC_ANALYSIS_ANALYSIS_REPORT_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "analysis/analyze.h"
#include "analysis/delay_verdict.h"
#include "fleet/gains.h"

namespace formation {

// A fleet analysed with the delay law and network of its scenario (its own, or overridden).
struct AnalyzedFleet {
  std::string model;  // the MJCF file
  Gains gains;
  std::string delay;  // the delay law's spec
  DelayVerdict verdict = DelayVerdict::kNotCertified;
  std::string note;                         // e.g. which bounds were skipped by default, and why
  std::optional<NetworkAge> network;        // a fleet flying over packets
  std::optional<NetworkSpec> network_spec;  // the network judged then (the effective one)
  bool delay_overridden = false;            // the delay law is not the model's
  bool network_overridden = false;          // the network fields are not all the model's
};

// What was analysed: a fleet, or the {"A", "B"} system of a JSON file.
struct AnalysisSubject {
  std::optional<AnalyzedFleet> fleet;
  std::string system_file;  // used when fleet is unset
};

// {"spectral_abscissa", "theorem1_tmax_s", "theorem2_tmax_s", "wirtinger_tmax_s",
//  "smallgain_tmax_s", "exact_margin_s", "d", "status", "seconds": {"theorem1", "theorem2",
//  "wirtinger", "smallgain", "exact"}}: numbers in s; a T_max is 0 when not certified and null when
// not run (a T_max certified up to TmaxOptions::max_s, "capped", is only a lower bound: possible
// only when no finite exact margin exists); exact_margin_s is null when the loop is stable for
// every constant delay or the margin was not computed; a "seconds" entry is null when not run.
nlohmann::json ToJson(const AnalysisReport& report);

// ToJson(report) with the subject: {"model", "gains", "delay", "verdict"} (and "note" when
// set, and "network" over packets: the network judged and its ages) for a fleet, {"system"} for
// a system file.
nlohmann::json ToJson(const AnalysisReport& report, const AnalysisSubject& subject);

// A small human-readable table of the same figures.
void PrintReport(const AnalysisReport& report, std::ostream& out);

// The table, then for a fleet the verdict for its delay law.
void PrintReport(const AnalysisReport& report, const AnalysisSubject& subject, std::ostream& out);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_ANALYSIS_REPORT_H_
