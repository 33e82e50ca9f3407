#include "analysis/analyze_request.h"

#include <algorithm>

#include "analysis/delay_system.h"
#include "analysis/delay_verdict.h"
#include "base/errors.h"
#include "fleet/gains.h"
#include "fleet/model.h"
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

AnalyzeOutcome RunAnalyze(const AnalyzeRequest& request) {
  if (request.d && !(*request.d >= 0 && *request.d < 1)) {
    throw InputError("--d: expected 0 <= d < 1 (Theorem 1), got " + std::to_string(*request.d));
  }
  if (request.bounds) ParseBounds(*request.bounds);  // a bad name fails before any work
  AnalyzeOutcome out;
  if (!request.system.empty()) {
    if (!request.gains.empty()) throw InputError("--gains: does not apply with --system");
    const DelaySystem system = LoadDelaySystemJson(request.system);
    out.report = Analyze(system, request.d.value_or(kDefaultDelayRateBound),
                         BoundsFor(request, system.size(), &out.note));
    out.subject.system_file = request.system;
  } else {
    const Fleet fleet = LoadFleet(request.model);
    const Gains gains = request.gains.empty() ? fleet.gains : ParseGains(request.gains, "--gains");
    const double d = request.d.value_or(fleet.delay_rate_bound);
    out.report =
        AnalyzeFleet(fleet.topology, gains, d, BoundsFor(request, 3 * fleet.size() - 1, &out.note));
    const DelayLaw& law = fleet.delay;
    out.subject.fleet =
        AnalyzedFleet{fleet.source, gains, law.spec(), Verdict(out.report, law), out.note, {}};
    if (fleet.network.sampled()) {
      const NetworkAge age = NetworkAgeBound(fleet.topology, gains, law, fleet.network);
      out.subject.fleet->network = age;
      out.subject.fleet->verdict = Verdict(out.report, age);
    }
  }
  return out;
}

}  // namespace formation
