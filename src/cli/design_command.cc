// formation design: gains that maximise a certified delay bound (Theorem 1 by Ipopt, or the
// small-gain certificate by Nelder-Mead) at a required decay rate, re-certified
// (src/design/gain_design.h).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "design/design_report.h"
#include "design/gain_design.h"
#include "design/model_gains.h"
#include "errors.h"
#include "model.h"
#include "output_paths.h"
#include "parse.h"

namespace formation::cli {
namespace {

// --bound auto: Theorem 1 (Ipopt on the LMI, O(n^6) per solve) up to this many drones, the
// small-gain certificate above.
constexpr int kAutoTheorem1MaxDrones = 6;

struct DesignFlags {
  std::string model = kDefaultModel;
  std::string d;  // empty: the model's formation/delay_rate_bound
  std::string min_decay = "0.15";
  std::string gain_bounds = "0.05:20";
  std::string starts = "4";
  std::string seed = "1";
  std::string start_gains;  // empty: the model's
  std::string max_iterations = "300";
  std::string time_limit = "1200";
  std::string bound = "auto";
  bool json = false;
  bool verbose = false;
  bool limited_memory = false;
  std::string write_model;
};

int ParseCount(const std::string& text, const std::string& what, int min) {
  const double value = ParseNumber(text, what);
  if (value != std::floor(value) || value < min || value > 1e6) {
    throw InputError(what + ": expected a whole number >= " + std::to_string(min) + ", got '" +
                     text + "'");
  }
  return static_cast<int>(value);
}

GainDesignOptions ToOptions(const DesignFlags& f, const Fleet& fleet) {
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
  o.bound = f.bound == "auto"
                ? (fleet.topology.size() <= kAutoTheorem1MaxDrones ? DesignBound::kTheorem1
                                                                   : DesignBound::kSmallGain)
                : ParseDesignBound(f.bound, "--bound");
  o.exact_hessian = !f.limited_memory;
  o.verbose = f.verbose;
  return o;
}

}  // namespace

void AddDesignCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "design", "Design gains maximising the certified delay bound at a required decay rate");
  auto f = std::make_shared<DesignFlags>();
  sub->add_option("--model", f->model, "Fleet MJCF file")->capture_default_str();
  sub->add_option("--d", f->d,
                  "Bound d on the delay's rate of Theorem 1, 0 <= d < 1 (default: the model's "
                  "formation/delay_rate_bound)");
  sub->add_option("--min-decay", f->min_decay,
                  "Required delay-free decay rate [1/s]: every closed-loop eigenvalue has "
                  "Re <= -min-decay")
      ->capture_default_str();
  sub->add_option("--gain-bounds", f->gain_bounds, "LO:HI bounds of every gain, 0 < LO < HI")
      ->capture_default_str();
  sub->add_option("--starts", f->starts, "Ipopt starts: the start gains, then seeded random ones")
      ->capture_default_str();
  sub->add_option("--seed", f->seed, "Seed of the random starts")->capture_default_str();
  sub->add_option("--start-gains", f->start_gains,
                  "k1,k2,k3,k4 of the first start (default: the model's formation/gains)");
  sub->add_option("--max-iterations", f->max_iterations, "Ipopt iterations per run")
      ->capture_default_str();
  sub->add_option("--time-limit", f->time_limit, "Wall-clock limit of all Ipopt runs [s]")
      ->capture_default_str();
  sub->add_option("--bound", f->bound,
                  "Delay bound to maximise: theorem1 (tau' <= d, Ipopt on the LMI), smallgain "
                  "(any tau(t), Nelder-Mead on the small-gain certificate), or auto (theorem1 up "
                  "to 6 drones, smallgain above)")
      ->capture_default_str();
  sub->add_flag("--limited-memory", f->limited_memory,
                "Ipopt's quasi-Newton Hessian instead of the exact one");
  sub->add_flag("--json", f->json, "Print the result as JSON");
  sub->add_flag("--verbose", f->verbose, "Ipopt's own output and per-start progress");
  sub->add_option("--write-model", f->write_model,
                  "Write a copy of the model with the designed gains in formation/gains");
  commands.Add(sub, [f] {
    const std::string model = ResolveModelPath(f->model);
    const Fleet fleet = LoadFleet(model);
    GainDesignOptions options = ToOptions(*f, fleet);
    if (!f->write_model.empty()) CheckOutputPaths({{f->write_model, "--write-model"}});
    if (f->verbose) {
      options.progress = [](const std::string& line) { std::cerr << line << std::endl; };
    }
    const GainDesignResult result = DesignGains(fleet.topology, options);
    const bool designed = result.status == GainDesignStatus::kDesignedAndCertified;
    if (designed && !f->write_model.empty()) {
      WriteModelWithGains(model, result.gains, f->write_model, "--write-model");
    }
    DesignSubject subject{model, fleet.name, ""};
    if (designed && !f->write_model.empty()) subject.written_model = f->write_model;
    if (f->json) {
      std::cout << ToJson(result, options, subject).dump(2) << std::endl;
    } else {
      PrintReport(result, options, subject, std::cout);
    }
    if (!designed && !f->write_model.empty()) {
      std::fprintf(stderr, "formation: no certified design; %s not written\n",
                   f->write_model.c_str());
    }
    return designed ? kExitOk : kExitNoDesign;
  });
}

}  // namespace formation::cli
