// formation analyze: the delay margins of a fleet's closed loop (or of any linear delay system),
// with a verdict against the fleet's own delay law.
#include <algorithm>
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
  std::optional<std::string> bounds;
  bool json = false;
};

// Beyond this many states the three LMIs take more than about a minute (hexagon6, 17 states:
// seconds; ring20, 59 states: 10 to 30 CPU-minutes), so by default they are skipped.
constexpr int kLmiDefaultMaxStates = 20;

// --bounds theorem1,theorem2,wirtinger,smallgain,exact: the bounds to compute.
AnalysisOptions ParseBounds(const std::string& list) {
  AnalysisOptions options;
  options.theorem1 = options.theorem2 = options.wirtinger = false;
  options.smallgain = options.exact = false;
  size_t begin = 0;
  while (begin <= list.size()) {
    const size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    if (name == "theorem1") {
      options.theorem1 = true;
    } else if (name == "theorem2") {
      options.theorem2 = true;
    } else if (name == "wirtinger") {
      options.wirtinger = true;
    } else if (name == "smallgain") {
      options.smallgain = true;
    } else if (name == "exact") {
      options.exact = true;
    } else {
      throw InputError("--bounds: unknown bound \"" + name +
                       "\"; expected a comma list of theorem1, theorem2, wirtinger, smallgain, "
                       "exact");
    }
    begin = end + 1;
  }
  return options;
}

// --bounds if given; else every bound, without the LMIs past kLmiDefaultMaxStates (*note says
// so).
AnalysisOptions BoundsFor(const AnalyzeFlags& flags, int states, std::string* note) {
  if (flags.bounds) return ParseBounds(*flags.bounds);
  AnalysisOptions options;
  if (states > kLmiDefaultMaxStates) {
    options.theorem1 = options.theorem2 = options.wirtinger = false;
    *note = "LMIs skipped: " + std::to_string(states) + " states (beyond " +
            std::to_string(kLmiDefaultMaxStates) +
            " they take minutes); ask for them with --bounds theorem1,theorem2,wirtinger";
  }
  return options;
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "analyze",
      "Delay margins: LMI certificates (CSDP), the small-gain certificate and the exact "
      "constant-delay margin");
  auto flags = std::make_shared<AnalyzeFlags>();
  sub->add_option("--model", flags->model, "Fleet MJCF file")->capture_default_str();
  sub->add_option("--gains", flags->gains, "k1,k2,k3,k4 (default: the model's)");
  sub->add_option("--d", flags->d,
                  "Bound on the delay's rate for Theorem 1, 0 <= d < 1 (default: the model's "
                  "formation/delay_rate_bound)");
  sub->add_option("--system", flags->system,
                  "A JSON file {\"A\": [[...]], \"B\": [[...]]}: analyse x' = A x + B x(t-tau) "
                  "instead of a fleet");
  sub->add_option("--bounds", flags->bounds,
                  "Comma list of the bounds to compute: theorem1,theorem2,wirtinger,smallgain,"
                  "exact (default: all, the LMIs only up to " +
                      std::to_string(kLmiDefaultMaxStates) + " states)");
  sub->add_flag("--json", flags->json, "Print JSON instead of a table");
  commands.Add(sub, [flags] {
    if (flags->d && !(*flags->d >= 0 && *flags->d < 1)) {
      throw InputError("--d: expected 0 <= d < 1 (Theorem 1), got " + std::to_string(*flags->d));
    }
    if (flags->bounds) ParseBounds(*flags->bounds);  // a bad name exits 2 before any work
    AnalysisReport report;
    AnalysisSubject subject;
    std::string note;
    if (!flags->system.empty()) {
      if (!flags->gains.empty()) throw InputError("--gains: does not apply with --system");
      const DelaySystem system = LoadDelaySystemJson(flags->system);
      report = Analyze(system, flags->d.value_or(kDefaultDelayRateBound),
                       BoundsFor(*flags, system.size(), &note));
      subject.system_file = flags->system;
      if (!note.empty()) std::cerr << note << "\n";
    } else {
      const Fleet fleet = LoadFleet(ResolveModelPath(flags->model));
      const Gains gains = flags->gains.empty() ? fleet.gains : ParseGains(flags->gains, "--gains");
      const double d = flags->d.value_or(fleet.delay_rate_bound);
      report =
          AnalyzeFleet(fleet.topology, gains, d, BoundsFor(*flags, 3 * fleet.size() - 1, &note));
      const DelayLaw law = ParseDelayLaw(fleet.delay, fleet.source);
      subject.fleet = AnalyzedFleet{fleet.source, gains, fleet.delay, Verdict(report, law), note};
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
