#include "reports/command_reports.h"

#include "fleet/standard_drone.h"

namespace formation {

void PrintGenerateReport(const std::string& out_path, const Fleet& fleet,
                         const GeneratorOptions& options, std::ostream& out) {
  out << out_path << ": " << fleet.size() << " drones (" << ToString(options.shape) << ", "
      << ToString(options.topology) << "), model '" << fleet.name << "', with "
      << kStandardDroneFile << " beside it\n";
}

void PrintPlotReport(const std::vector<std::string>& figures, std::ostream& out) {
  for (const std::string& path : figures) out << path << "\n";
}

void PrintSweepReport(const SweepCounts& c, const std::string& journal_path,
                      const std::string& out_path, std::ostream& out) {
  out << c.cases << " cases (" << c.from_journal << " from the journal " << journal_path << ", "
      << c.flown << " flown), " << c.diverged << " diverged: " << out_path << "\n";
}

}  // namespace formation
