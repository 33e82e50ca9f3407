#include "analysis/analyze_request.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "analysis/delay_system.h"
#include "analysis/delay_verdict.h"
#include "base/errors.h"
#include "fleet/gains.h"
#include "fleet/model.h"
#include "flight/events_stage.h"
#include "flight/simulation.h"
#include "network/network.h"

namespace formation {
namespace {

// --bounds if given; else every bound, without the LMIs past kLmiDefaultMaxStates (*note says
// so).
AnalysisOptions BoundsFor(const AnalyzeRequest& request, int states, std::string* note) {
  if (request.bounds) return ParseBounds(*request.bounds);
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

namespace {

// The first scenario flag given (none applies to a system file); empty if none.
std::string ScenarioFlagGiven(const Scenario& scenario) {
  if (!scenario.gains.empty()) return "--gains";
  if (!scenario.delay.empty()) return "--delay";
  if (scenario.broadcast_rate_hz >= 0) return "--broadcast-rate";
  if (!scenario.loss.empty()) return "--loss";
  if (!scenario.jitter.empty()) return "--jitter";
  if (!scenario.links.empty()) return "--links";
  return "";
}

// `fleet` null: loaded from the scenario's model once every flag that needs none has passed.
AnalyzeOutcome Run(const AnalyzeRequest& request, const Fleet* fleet) {
  if (request.d && !(*request.d >= 0 && *request.d < 1)) {
    throw InputError("--d: expected 0 <= d < 1 (Theorem 1), got " + std::to_string(*request.d));
  }
  if (request.bounds) ParseBounds(*request.bounds);  // a bad name fails before any work
  AnalyzeOutcome out;
  if (!request.system.empty()) {
    if (const std::string flag = ScenarioFlagGiven(request.scenario); !flag.empty()) {
      throw InputError(flag + ": does not apply with --system");
    }
    const DelaySystem system = LoadDelaySystemJson(request.system);
    out.report = Analyze(system, request.d.value_or(kDefaultDelayRateBound),
                         BoundsFor(request, system.size(), &out.note));
    out.subject.system_file = request.system;
    return out;
  }
  const SimulationOptions options = ScenarioOptions(request.scenario);
  std::optional<Fleet> loaded;
  if (!fleet) fleet = &loaded.emplace(LoadFleet(request.scenario.model));
  ValidateScenario(*fleet, options);  // the network against the graph, as a flight checks it
  const Gains gains = options.gains.value_or(fleet->gains);
  const double d = request.d.value_or(fleet->delay_rate_bound);
  // The drones active at t = 0 (every drone, for a fleet without reserves).
  const FleetMode initial = InitialMode(fleet->topology, fleet->offsets, fleet->policy);
  const Topology topology = ActiveTopology(initial);
  out.report =
      AnalyzeFleet(topology, gains, d, BoundsFor(request, 3 * topology.size() - 1, &out.note));
  // The scenario's delay law and network: the fleet's with the overrides, as it would fly.
  const DelayLaw& law = ScenarioDelay(*fleet, options);
  AnalyzedFleet subject;
  subject.model = fleet->source;
  subject.gains = gains;
  subject.delay = law.spec();
  subject.verdict = Verdict(out.report, law);
  subject.note = out.note;
  subject.delay_overridden = options.delay.has_value();
  subject.network_overridden =
      options.broadcast_rate_hz || options.loss || options.jitter || options.links;
  const NetworkSpec network = EffectiveNetwork(*fleet, options);
  if (network.sampled()) {
    const NetworkAge age = NetworkAgeBound(fleet->topology, gains, law, network);
    subject.network = age;
    subject.network_spec = network;
    subject.verdict = Verdict(out.report, age);
  }
  out.subject.fleet = std::move(subject);
  std::string what;
  const std::vector<FleetEvent> events = FlightEvents(*fleet, options.events, &what);
  if (!events.empty()) {
    std::string ignored;
    out.schedule = AnalyzeSchedule(
        *fleet, events, gains, d, law,
        network.sampled() ? std::optional<NetworkSpec>(network) : std::nullopt,
        [&](int states) { return BoundsFor(request, states, &ignored); }, what);
  }
  return out;
}

}  // namespace

AnalyzeOutcome RunAnalyze(const AnalyzeRequest& request) { return Run(request, nullptr); }

AnalyzeOutcome RunAnalyze(const AnalyzeRequest& request, const Fleet& fleet) {
  return Run(request, &fleet);
}

}  // namespace formation
