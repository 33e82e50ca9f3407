// formation analyze: the delay margins of a fleet's closed loop (or of any linear delay system),
// with a verdict against the fleet's own delay law.
#include <iostream>
#include <memory>

#include "analysis/analysis_report.h"
#include "analysis/analyze.h"
#include "analysis/delay_system.h"
#include "analysis/delay_verdict.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "errors.h"
#include "gains.h"
#include "model.h"
#include "network.h"

namespace formation::cli {
namespace {

struct AnalyzeFlags {
  std::string model = kDefaultModel;
  std::string gains;
  std::optional<double> d;
  std::string system;
  bool json = false;
};

}  // namespace

void AddAnalyzeCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "analyze", "Delay margins: LMI certificates (CSDP) and the exact constant-delay margin");
  auto flags = std::make_shared<AnalyzeFlags>();
  sub->add_option("--model", flags->model, "Fleet MJCF file")->capture_default_str();
  sub->add_option("--gains", flags->gains, "k1,k2,k3,k4 (default: the model's)");
  sub->add_option("--d", flags->d,
                  "Bound on the delay's rate for Theorem 1, 0 <= d < 1 (default: the model's "
                  "formation/delay_rate_bound)");
  sub->add_option("--system", flags->system,
                  "A JSON file {\"A\": [[...]], \"B\": [[...]]}: analyse x' = A x + B x(t-tau) "
                  "instead of a fleet");
  sub->add_flag("--json", flags->json, "Print JSON instead of a table");
  commands.Add(sub, [flags] {
    if (flags->d && !(*flags->d >= 0 && *flags->d < 1)) {
      throw InputError("--d: expected 0 <= d < 1 (Theorem 1), got " + std::to_string(*flags->d));
    }
    AnalysisReport report;
    AnalysisSubject subject;
    if (!flags->system.empty()) {
      if (!flags->gains.empty()) throw InputError("--gains: does not apply with --system");
      report =
          Analyze(LoadDelaySystemJson(flags->system), flags->d.value_or(kDefaultDelayRateBound));
      subject.system_file = flags->system;
    } else {
      const Fleet fleet = LoadFleet(ResolveModelPath(flags->model));
      const Gains gains = flags->gains.empty() ? fleet.gains : ParseGains(flags->gains, "--gains");
      const double d = flags->d.value_or(fleet.delay_rate_bound);
      report = Analyze(ReducedConsensusSystem(fleet.topology, gains), d);
      const DelayLaw law = ParseDelayLaw(fleet.delay, fleet.source);
      subject.fleet = AnalyzedFleet{fleet.source, gains, fleet.delay, Verdict(report, law)};
    }
    if (flags->json) {
      std::cout << ToJson(report, subject).dump(2) << "\n";
    } else {
      PrintReport(report, subject, std::cout);
    }
    return kExitOk;
  });
}

}  // namespace formation::cli
