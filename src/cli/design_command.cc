// formation design: gains that maximise a certified delay bound (Theorem 1 by Ipopt, or the
// small-gain certificate by Nelder-Mead) at a required decay rate, re-certified
// (src/design/gain_design.h).
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/flight_flags.h"
#include "design/design_report.h"
#include "design/design_request.h"

namespace formation::cli {
namespace {

// Text flags, checked by ToDesignOptions with the flag's name; --json is the CLI's own.
struct DesignFlags {
  DesignFlags() { request.model = kDefaultModel; }
  DesignRequest request;
  bool json = false;
};

}  // namespace

void AddDesignCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "design", "Design gains maximising the certified delay bound at a required decay rate");
  auto f = std::make_shared<DesignFlags>();
  sub->add_option("--model", f->request.model, "Fleet MJCF file")->capture_default_str();
  sub->add_option("--d", f->request.d,
                  "Bound d on the delay's rate of Theorem 1, 0 <= d < 1 (default: the model's "
                  "formation/delay_rate_bound)");
  sub->add_option("--min-decay", f->request.min_decay,
                  "Required delay-free decay rate [1/s]: every closed-loop eigenvalue has "
                  "Re <= -min-decay")
      ->capture_default_str();
  sub->add_option("--gain-bounds", f->request.gain_bounds,
                  "LO:HI bounds of every gain, 0 < LO < HI")
      ->capture_default_str();
  sub->add_option("--starts", f->request.starts,
                  "Ipopt starts: the start gains, then seeded random ones")
      ->capture_default_str();
  sub->add_option("--seed", f->request.seed, "Seed of the random starts")->capture_default_str();
  sub->add_option("--start-gains", f->request.start_gains,
                  "k1,k2,k3,k4 of the first start (default: the model's formation/gains)");
  sub->add_option("--max-iterations", f->request.max_iterations, "Ipopt iterations per run")
      ->capture_default_str();
  sub->add_option("--time-limit", f->request.time_limit, "Wall-clock limit of all Ipopt runs [s]")
      ->capture_default_str();
  sub->add_option("--bound", f->request.bound,
                  "Delay bound to maximise: theorem1 (tau' <= d, Ipopt on the LMI), smallgain "
                  "(any tau(t), Nelder-Mead on the small-gain certificate), or auto (theorem1 up "
                  "to 6 drones, smallgain above)")
      ->capture_default_str();
  sub->add_flag("--limited-memory", f->request.limited_memory,
                "Ipopt's quasi-Newton Hessian instead of the exact one");
  sub->add_flag("--json", f->json, "Print the result as JSON");
  sub->add_flag("--verbose", f->request.verbose, "Ipopt's own output and per-start progress");
  sub->add_option("--write-model", f->request.write_model,
                  "Write a copy of the model with the designed gains in formation/gains");
  commands.Add(sub, [f] {
    std::function<void(const std::string&)> progress;
    if (f->request.verbose) {
      progress = [](const std::string& line) { std::cerr << line << std::endl; };
    }
    DesignRequest request = f->request;
    request.model = ResolveModelPath(request.model);
    const DesignOutcome outcome = RunDesign(request, progress);
    if (f->json) {
      std::cout << ToJson(outcome.result, outcome.options, outcome.subject).dump(2) << std::endl;
    } else {
      PrintReport(outcome.result, outcome.options, outcome.subject, std::cout);
    }
    if (!outcome.designed && !f->request.write_model.empty()) {
      std::fprintf(stderr, "formation: no certified design; %s not written\n",
                   f->request.write_model.c_str());
    }
    return outcome.designed ? kExitOk : kExitNoDesign;
  });
}

}  // namespace formation::cli
