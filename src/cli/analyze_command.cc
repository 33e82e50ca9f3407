// formation analyze: the delay margins of a fleet's closed loop (or of any linear delay system),
// with a verdict against the scenario's delay law and network (the fleet's own, or the flags').
#include <iostream>
#include <memory>

#include "analysis/analysis_report.h"
#include "analysis/analyze_request.h"
#include "cli/commands.h"
#include "cli/flight_flags.h"

namespace formation::cli {
namespace {

struct AnalyzeFlags {
  AnalyzeRequest request;
  bool json = false;
};

}  // namespace

void AddAnalyzeCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "analyze",
      "Delay margins: LMI certificates (CSDP), the small-gain certificate and the exact "
      "constant-delay margin; the verdict for the scenario's delay and network (the model's, "
      "or the flags')");
  auto flags = std::make_shared<AnalyzeFlags>();
  AnalyzeRequest& r = flags->request;
  // The scenario's flags as run takes them; no --duration: a verdict holds for any duration.
  AddScenarioFlags(*sub, r.scenario);
  sub->add_option("--d", r.d,
                  "Bound on the delay's rate for Theorem 1, 0 <= d < 1 (default: the model's "
                  "formation/delay_rate_bound)");
  sub->add_option("--system", r.system,
                  "A JSON file {\"A\": [[...]], \"B\": [[...]]}: analyse x' = A x + B x(t-tau) "
                  "instead of a fleet");
  sub->add_option("--bounds", r.bounds,
                  "Comma list of the bounds to compute: theorem1,theorem2,wirtinger,smallgain,"
                  "exact (default: all, the LMIs only up to " +
                      std::to_string(kLmiDefaultMaxStates) + " states)");
  sub->add_flag("--json", flags->json, "Print JSON instead of a table");
  commands.Add(sub, [flags] {
    AnalyzeRequest request = flags->request;
    if (request.system.empty()) {
      if (request.bounds) ParseBounds(*request.bounds);  // a bad name exits 2 before any work
      request.scenario.model = ResolveModelPath(request.scenario.model);
    }
    const AnalyzeOutcome out = RunAnalyze(request);
    if (!request.system.empty() && !out.note.empty()) std::cerr << out.note << "\n";
    if (out.schedule && out.schedule->verdict == ScheduleVerdict::kRefused) {
      // No protocol can fly it: a bad scenario, refused like bad input.
      std::cerr << "analyze: the schedule is refused: " << out.schedule->reason << "\n";
      return kExitBadInput;
    }
    if (flags->json) {
      nlohmann::json json = ToJson(out.report, out.subject);
      if (out.schedule) json["schedule"] = ToJson(*out.schedule);
      std::cout << json.dump(2) << "\n";
    } else {
      PrintReport(out.report, out.subject, std::cout);
      if (out.schedule) PrintSchedule(*out.schedule, std::cout);
    }
    return kExitOk;
  });
}

}  // namespace formation::cli
