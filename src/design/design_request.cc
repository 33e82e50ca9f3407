#include "design/design_request.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/errors.h"
#include "base/output_paths.h"
#include "base/parse.h"
#include "design/model_gains.h"
#include "fleet/gains.h"

namespace formation {
namespace {

int ParseCount(const std::string& text, const std::string& what, int min) {
  const double value = ParseNumber(text, what);
  if (value != std::floor(value) || value < min || value > 1e6) {
    throw InputError(what + ": expected a whole number >= " + std::to_string(min) + ", got '" +
                     text + "'");
  }
  return static_cast<int>(value);
}

}  // namespace

GainDesignOptions ToDesignOptions(const DesignRequest& f, const Fleet& fleet) {
  GainDesignOptions o;
  o.d = f.d.empty() ? fleet.delay_rate_bound : ParseNumber(f.d, "--d");
  if (!(o.d >= 0.0 && o.d < 1.0)) {
    throw InputError("--d: expected 0 <= d < 1 (bound on the delay's rate), got '" + f.d + "'");
  }
  o.min_decay = ParseNumber(f.min_decay, "--min-decay");
  if (!(o.min_decay >= 0.0)) {
    throw InputError("--min-decay: expected a decay rate >= 0 [1/s], got '" + f.min_decay + "'");
  }
  o.bounds = ParseGainBounds(f.gain_bounds, "--gain-bounds");
  o.starts = ParseCount(f.starts, "--starts", 1);
  o.seed = static_cast<std::uint64_t>(ParseCount(f.seed, "--seed", 0));
  o.start_gains = f.start_gains.empty() ? fleet.gains : ParseGains(f.start_gains, "--start-gains");
  o.max_iterations = ParseCount(f.max_iterations, "--max-iterations", 1);
  o.max_total_seconds = ParseNumber(f.time_limit, "--time-limit");
  if (!(o.max_total_seconds > 0.0)) {
    throw InputError("--time-limit: expected seconds > 0, got '" + f.time_limit + "'");
  }
  o.max_run_seconds = std::min(o.max_run_seconds, o.max_total_seconds);
  if (f.bound == "auto") {
    o.bound = fleet.topology.size() <= kAutoTheorem1MaxDrones ? DesignBound::kTheorem1
                                                              : DesignBound::kSmallGain;
  } else if (f.bound == "theorem1" || f.bound == "smallgain") {
    o.bound = ParseDesignBound(f.bound, "--bound");
  } else {
    throw InputError("--bound: expected auto, theorem1 or smallgain, got '" + f.bound + "'");
  }
  o.exact_hessian = !f.limited_memory;
  o.verbose = f.verbose;
  return o;
}

DesignOutcome RunDesign(const DesignRequest& request,
                        std::function<void(const std::string&)> progress) {
  const Fleet fleet = LoadFleet(request.model);
  DesignOutcome out;
  out.options = ToDesignOptions(request, fleet);
  out.options.progress = std::move(progress);
  if (!request.write_model.empty()) CheckOutputPaths({{request.write_model, "--write-model"}});
  out.result = DesignGains(fleet.topology, out.options);
  out.designed = out.result.status == GainDesignStatus::kDesignedAndCertified;
  out.subject = {request.model, fleet.name, ""};
  if (out.designed && !request.write_model.empty()) {
    WriteModelWithGains(request.model, out.result.gains, request.write_model, "--write-model");
    out.subject.written_model = request.write_model;
  }
  return out;
}

}  // namespace formation
