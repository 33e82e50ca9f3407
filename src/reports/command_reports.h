// The reports of the commands that do not fly: what `generate`, `plot` and `sweep` print. With
// run_report.h (run, render), analysis/analysis_report.h (analyze) and design/design_report.h
// (design), every command's output is written in one place and the CLI only calls it.
#ifndef FORMATION_SRC_REPORTS_COMMAND_REPORTS_H_
#define FORMATION_SRC_REPORTS_COMMAND_REPORTS_H_

#include <ostream>
#include <string>
#include <vector>

#include "fleet/fleet_generator.h"
#include "fleet/model.h"

namespace formation {

// `generate`: "OUT: N drones (SHAPE, TOPOLOGY), model 'NAME', with drone.xml beside it".
void PrintGenerateReport(const std::string& out_path, const Fleet& fleet,
                         const GeneratorOptions& options, std::ostream& out);

// `plot`: the figures written, one path a line.
void PrintPlotReport(const std::vector<std::string>& figures, std::ostream& out);

// `sweep`: the counts of a finished sweep.
struct SweepCounts {
  size_t cases = 0;
  int from_journal = 0;
  int flown = 0;
  int diverged = 0;
};
// "C cases (J from the journal PATH, F flown), D diverged: OUT".
void PrintSweepReport(const SweepCounts& counts, const std::string& journal_path,
                      const std::string& out_path, std::ostream& out);

}  // namespace formation

#endif  // FORMATION_SRC_REPORTS_COMMAND_REPORTS_H_
