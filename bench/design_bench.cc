// Gain design (Ipopt, re-certified) against random search over the same gain bounds for the same
// wall time, and against the best hand-picked gains, on a fleet (default: the pentagon).
//
//   build/bench/design_bench [--model models/pentagon5.xml] [--d 0.5] [--min-decay 0.15]
//                            [--gain-bounds 0.05:20] [--starts 4] [--seed 1] [--json]
//   build/bench/design_bench --sweep 0,0.05,0.1,...    the trade-off table of docs/gain_design.md:
//                                                      one design per required decay rate sigma
//   build/bench/design_bench --bound smallgain [--model models/ring20.xml]
//                            the small-gain design against the hand-picked gains' certificate
//                            (no random search: its baseline is Theorem 1's)
//
// Every T_max printed is the CSDP-certified Theorem 1 bound (tmax.h) at the printed gains.
// Timing is reported, never asserted.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/blas_threads.h"
#include "base/parse.h"
#include "design/gain_design.h"
#include "design/model_gains.h"
#include "design/random_search.h"
#include "fleet/model.h"

namespace {

using formation::GainCertificate;

nlohmann::json Entry(const GainCertificate& c, double wall_s) {
  return {{"gains", {c.gains.k1, c.gains.k2, c.gains.k3, c.gains.k4}},
          {"theorem1_tmax_s", c.certified() ? c.tmax.t_max_s : 0.0},
          {"decay_rate", -c.spectral_abscissa},
          {"exact_margin_s", c.exact_margin.tau_s},
          {"wall_s", wall_s}};
}

std::string Short(const formation::Gains& g) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4g %.4g %.4g %.4g", g.k1, g.k2, g.k3, g.k4);
  return text;
}

void Print(const char* what, const GainCertificate& c, double wall_s) {
  std::printf("%-34s %-30s %9.4f %9.4f %9.4f %8.1f\n", what, Short(c.gains).c_str(),
              c.certified() ? c.tmax.t_max_s : 0.0, -c.spectral_abscissa, c.exact_margin.tau_s,
              wall_s);
}

// Certified T_max against the required decay rate: one design (from the hand-picked start) per
// sigma, as a Markdown table.
void Sweep(const formation::Fleet& fleet, formation::GainDesignOptions design,
           const std::string& sigmas) {
  std::printf(
      "| sigma [1/s] | status | gains k1..k4 | certified T_max [s] | decay rate [1/s] | "
      "exact margin [s] | wall [s] |\n|---|---|---|---|---|---|---|\n");
  std::stringstream list(sigmas);
  for (std::string item; std::getline(list, item, ',');) {
    design.min_decay = formation::ParseNumber(item, "--sweep");
    const formation::GainDesignResult r = formation::DesignGains(fleet.topology, design);
    if (r.status != formation::GainDesignStatus::kDesignedAndCertified) {
      std::printf("| %g | %s | - | - | - | - | %.1f |\n", design.min_decay,
                  formation::ToString(r.status).c_str(), r.wall_s);
    } else {
      const GainCertificate& c = r.certificate;
      std::printf("| %g | %s | %s | %.4f | %.4f | %.4f | %.1f |\n", design.min_decay,
                  formation::ToString(r.status).c_str(),
                  formation::FormatGainsField(r.gains).c_str(), c.tmax.t_max_s,
                  -c.spectral_abscissa, c.exact_margin.tau_s, r.wall_s);
    }
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Gain design vs random search at equal wall time"};
  std::string model = std::string(FORMATION_SOURCE_DIR) + "/models/pentagon5.xml";
  std::string d_text, bounds_text = "0.05:20";
  double min_decay = 0.15;
  int starts = 4;
  unsigned seed = 1;
  bool json = false;
  std::string sweep;
  std::string bound_text = "theorem1";
  app.add_option("--model", model, "Fleet MJCF file")->capture_default_str();
  app.add_option("--d", d_text, "tau' bound (default: the model's)");
  app.add_option("--min-decay", min_decay, "Required decay rate [1/s]")->capture_default_str();
  app.add_option("--gain-bounds", bounds_text, "LO:HI")->capture_default_str();
  app.add_option("--starts", starts, "Design starts")->capture_default_str();
  app.add_option("--seed", seed, "Seed of the design's random starts and of the random search")
      ->capture_default_str();
  app.add_flag("--json", json, "JSON instead of the table");
  app.add_option(
      "--sweep", sweep,
      "Comma-separated decay rates: the T_max-vs-sigma table instead (no random search)");
  app.add_option("--bound", bound_text, "theorem1 or smallgain")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::fprintf(stderr, "BLAS: %s, %d thread(s)\n", formation::BlasLibrary().c_str(),
               formation::BlasThreads());
  const formation::Fleet fleet = formation::LoadFleet(model);
  const double d = d_text.empty() ? fleet.delay_rate_bound : formation::ParseNumber(d_text, "--d");
  const formation::GainBounds bounds = formation::ParseGainBounds(bounds_text, "--gain-bounds");

  // The best hand-picked set known; also the design's first start, whatever the model's gains.
  const formation::Gains hand{1.0, 3.0, 4.0, 4.0};
  const GainCertificate hand_certificate =
      formation::CertifyGains(fleet.topology, hand, d, min_decay);

  formation::GainDesignOptions design;
  design.d = d;
  design.min_decay = min_decay;
  design.bounds = bounds;
  design.starts = starts;
  design.seed = seed;
  design.start_gains = hand;
  if (!sweep.empty()) {
    Sweep(fleet, design, sweep);
    return 0;
  }
  design.progress = [](const std::string& line) { std::cerr << line << std::endl; };
  design.bound = formation::ParseDesignBound(bound_text, "--bound");
  if (design.bound == formation::DesignBound::kSmallGain) {
    const GainCertificate start = formation::CertifySmallGain(fleet.topology, hand, min_decay);
    const formation::GainDesignResult r = formation::DesignGains(fleet.topology, design);
    std::printf("%s, small-gain bound, min decay %g /s, gains in [%g, %g], %d starts\n",
                fleet.name.c_str(), min_decay, bounds.lo, bounds.hi, starts);
    std::printf("%-34s %-30s %9s %9s %9s %8s\n", "method", "gains k1..k4", "T_sg [s]", "decay",
                "margin", "wall [s]");
    auto row = [](const char* what, const GainCertificate& c, double wall_s) {
      std::printf("%-34s %-30s %9.4f %9.4f %9.4f %8.1f\n", what, Short(c.gains).c_str(),
                  c.certified() ? c.t_max_s() : 0.0, -c.spectral_abscissa, c.exact_margin.tau_s,
                  wall_s);
    };
    row("hand-picked", start, 0.0);
    row(("design (" + formation::ToString(r.status) + ")").c_str(), r.certificate, r.wall_s);
    int evaluations = 0;
    for (const auto& s : r.starts) evaluations += s.search_evaluations;
    std::printf("design: %d starts, %d small-gain certificates in the searches\n", starts,
                evaluations);
    return 0;
  }
  const formation::GainDesignResult designed = formation::DesignGains(fleet.topology, design);

  formation::RandomSearchOptions random;
  random.d = d;
  random.min_decay = min_decay;
  random.bounds = bounds;
  random.wall_s = designed.wall_s;
  random.seed = seed;
  const formation::RandomSearchResult searched =
      formation::RandomSearchGains(fleet.topology, random);

  if (json) {
    nlohmann::json out;
    out["model"] = model;
    out["d"] = d;
    out["min_decay"] = min_decay;
    out["gain_bounds"] = {bounds.lo, bounds.hi};
    out["hand_picked"] = Entry(hand_certificate, 0.0);
    out["design"] = Entry(designed.certificate, designed.wall_s);
    out["design"]["status"] = formation::ToString(designed.status);
    out["design"]["ipopt_iterations"] = designed.total_iterations;
    out["design"]["ipopt_seconds"] = designed.ipopt_seconds;
    out["random_search"] = Entry(searched.best, searched.wall_s);
    out["random_search"]["found"] = searched.found;
    out["random_search"]["samples"] = searched.samples;
    out["random_search"]["decay_rejected"] = searched.decay_rejected;
    out["random_search"]["pruned"] = searched.pruned;
    out["random_search"]["bisections"] = searched.certified;
    std::cout << out.dump(2) << std::endl;
    return 0;
  }
  std::printf("%s, d = %g, min decay %g /s, gains in [%g, %g]\n", fleet.name.c_str(), d, min_decay,
              bounds.lo, bounds.hi);
  std::printf("%-34s %-30s %9s %9s %9s %8s\n", "method", "gains k1..k4", "T_max [s]", "decay",
              "margin", "wall [s]");
  Print("hand-picked", hand_certificate, 0.0);
  Print(("design (" + formation::ToString(designed.status) + ")").c_str(), designed.certificate,
        designed.wall_s);
  Print("random search", searched.best, searched.wall_s);
  std::printf("design: %d starts, %d Ipopt iterations, %.1f s in Ipopt\n", starts,
              designed.total_iterations, designed.ipopt_seconds);
  std::printf("random search: %d samples, %d below the decay rate, %d pruned, %d bisections%s\n",
              searched.samples, searched.decay_rejected, searched.pruned, searched.certified,
              searched.found ? "" : " (nothing certified)");
  return 0;
}
