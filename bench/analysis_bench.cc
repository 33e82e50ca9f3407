// Timing of the stability analysis (never run by CTest; nothing is asserted).
//
//   analysis_bench               reference figures (Analyze JSON), pentagon T_max timings
//   analysis_bench --ring        also the 20-drone ring: exact margin, one Theorem 1 SDP at
//                                T = tau*/2 and at tau* (minutes)
//   analysis_bench --ring-tmax   also the 20-drone Theorem 1 T_max search (tens of minutes)
//   analysis_bench --smallgain [FLEET.xml ...]
//                                the small-gain certificate (small_gain.h) on the pentagon
//                                (1, 3, 4, 4) and the classic system against their Theorem 2
//                                figures, then on each fleet file: unscaled and scaled T with
//                                wall/CPU times, and the exact margin by the n x n sweep with
//                                its check (targets: ring20 < 5 s and < 2 s, 100 drones < 60 s)
#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/analysis_report.h"
#include "analysis/analyze.h"
#include "analysis/blas_threads.h"
#include "analysis/delay_margin.h"
#include "analysis/lmi.h"
#include "analysis/small_gain.h"
#include "analysis/tmax.h"
#include "fleet/model.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

double CpuNow() {
  timespec now;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return now.tv_sec + 1e-9 * now.tv_nsec;
}

// Wall time of f; *cpu (if given) gets the process CPU time, which other jobs on a shared
// machine do not inflate.
double Seconds(const std::function<void()>& f, double* cpu = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = CpuNow();
  f();
  if (cpu != nullptr) *cpu = CpuNow() - cpu_start;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// 20 drones, each hearing its predecessor; drones 0, 4, 8, 12, 16 also hear drone i + 5;
// drones 0 and 10 know the target velocity.
Topology RingWithChords() {
  Topology topology;
  topology.neighbours.resize(20);
  topology.informed.assign(20, false);
  for (int i = 0; i < 20; ++i) {
    topology.neighbours[i].push_back((i + 19) % 20);
    if (i % 4 == 0) topology.neighbours[i].push_back((i + 5) % 20);
  }
  topology.informed[0] = topology.informed[10] = true;
  return topology;
}

void BenchTmax(const char* name, const DelaySystem& system, DelayLmi kind, double d, double bound,
               int repeats) {
  std::vector<double> times, cpu_times;
  TmaxResult result;
  TmaxOptions options;
  options.upper_bound_s = bound;
  for (int r = 0; r < repeats; ++r) {
    double cpu = 0.0;
    times.push_back(Seconds([&] { result = FindTmax(system, kind, d, options); }, &cpu));
    cpu_times.push_back(cpu);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu_times.begin(), cpu_times.end());
  std::printf(
      "%-44s T_max %.5f s  %-9s %2d SDPs  wall min %.3f s median %.3f s  cpu min %.3f s "
      "(%.1f ms/SDP)\n",
      name, result.t_max_s, ToString(result.status).c_str(), result.solves, times.front(),
      times[times.size() / 2], cpu_times.front(),
      1e3 * cpu_times.front() / std::max(1, result.solves));
}

void Figures() {
  const DelaySystem benchmark = testing::Benchmark();
  std::printf("benchmark d=0   %s\n", ToJson(Analyze(benchmark, 0.0)).dump().c_str());
  std::printf("benchmark d=0.5 %s\n", ToJson(Analyze(benchmark, 0.5)).dump().c_str());
  for (const Gains& g : {Gains{0.5, 2, 4, 4}, Gains{1, 3, 4, 4}, Gains{2, 2, 2.5, 4}}) {
    const AnalysisReport report = Analyze(ReducedConsensusSystem(testing::Pentagon(), g), 0.5);
    std::printf("pentagon (%g, %g, %g, %g) d=0.5 %s\n", g.k1, g.k2, g.k3, g.k4,
                ToJson(report).dump().c_str());
  }
}

void Pentagons() {
  const struct {
    const char* label;
    Gains gains;
  } cases[] = {{"gains (0.5, 2, 4, 4)", {0.5, 2, 4, 4}}, {"gains (1, 3, 4, 4)", {1, 3, 4, 4}}};
  for (const auto& c : cases) {
    const DelaySystem system = ReducedConsensusSystem(testing::Pentagon(), c.gains);
    DelayMarginResult margin;
    const double margin_s = Seconds([&] { margin = ExactDelayMargin(system); });
    std::printf("pentagon %s: 14 states, spectral abscissa %+.4f, exact margin %.5f s (%.3f s)\n",
                c.label, SpectralAbscissa(system), margin.tau_s, margin_s);
    char name[96];
    std::snprintf(name, sizeof(name), "  Theorem 1 d=0.5, bracket closed by margin");
    BenchTmax(name, system, DelayLmi::kTheorem1, 0.5, margin.tau_s, 5);
    std::snprintf(name, sizeof(name), "  Theorem 1 d=0.5, no bound (doubling)");
    BenchTmax(name, system, DelayLmi::kTheorem1, 0.5, std::numeric_limits<double>::infinity(), 3);
    std::snprintf(name, sizeof(name), "  Theorem 2");
    BenchTmax(name, system, DelayLmi::kTheorem2, 0.0, margin.tau_s, 5);
    std::snprintf(name, sizeof(name), "  Wirtinger (constant delay)");
    BenchTmax(name, system, DelayLmi::kWirtinger, 0.0, margin.tau_s, 1);
  }
}

void Ring(bool full_search) {
  const DelaySystem system = ReducedConsensusSystem(RingWithChords(), Gains{1, 3, 4, 4});
  DelayMarginResult margin;
  double margin_cpu = 0.0;
  const double margin_s = Seconds([&] { margin = ExactDelayMargin(system); }, &margin_cpu);
  std::printf(
      "ring of 20 with 5 chords, gains (1, 3, 4, 4): %d states (Omega %dx%d), spectral abscissa "
      "%+.4f, exact margin %.5f s (wall %.2f s, cpu %.2f s)\n",
      system.size(), 2 * system.size(), 2 * system.size(), SpectralAbscissa(system), margin.tau_s,
      margin_s, margin_cpu);
  for (double fraction : {0.5, 1.0}) {
    LmiSolution solution;
    const double t = fraction * margin.tau_s;
    double cpu = 0.0;
    const double s =
        Seconds([&] { solution = SolveDelayLmi(system, DelayLmi::kTheorem1, t, 0.5); }, &cpu);
    std::printf("  one Theorem 1 SDP at T = %.4f s: %s (%s), wall %.1f s, cpu %.1f s\n", t,
                solution.certified() ? "certified" : "not certified",
                ToString(solution.sdp_status).c_str(), s, cpu);
  }
  if (full_search) {
    BenchTmax("  Theorem 1 d=0.5 T_max", system, DelayLmi::kTheorem1, 0.5, margin.tau_s, 1);
  }
}

void PrintSmallGain(const char* name, const SmallGainResult& r, double wall, double cpu,
                    double reference) {
  std::printf(
      "%-28s small-gain %-13s T %.5f s (unscaled %.5f s, scaling %s)  wall %.2f s cpu %.2f s "
      "(scaling %.2f s, verify %.2f s, %d Hamiltonian tests of %dx%d)",
      name, ToString(r.status).c_str(), r.t_max_s, r.unscaled_t_s, ToString(r.scaling).c_str(),
      wall, cpu, r.scaling_seconds, r.verify_seconds, r.hamiltonian_tests, 2 * r.states,
      2 * r.states);
  if (reference > 0.0) {
    std::printf("  vs Theorem 2 %.4f s: %+.2f %%", reference, 100.0 * (r.t_max_s / reference - 1));
  }
  std::printf("\n");
}

void SmallGain(const std::vector<std::string>& fleets) {
  SmallGainResult result;
  double cpu = 0.0, wall = 0.0;
  wall = Seconds([&] { result = SmallGainTmax(testing::Pentagon(), Gains{1, 3, 4, 4}); }, &cpu);
  PrintSmallGain("pentagon (1, 3, 4, 4)", result, wall, cpu, 0.2235);
  wall = Seconds([&] { result = SmallGainTmax(testing::Benchmark()); }, &cpu);
  PrintSmallGain("classic A, B", result, wall, cpu, 0.9946);
  for (const std::string& path : fleets) {
    const Fleet fleet = LoadFleet(path);
    wall = Seconds([&] { result = SmallGainTmax(fleet.topology, fleet.gains); }, &cpu);
    PrintSmallGain(path.c_str(), result, wall, cpu, 0.0);
    DelayMarginResult margin;
    double margin_cpu = 0.0, check_cpu = 0.0;
    const double margin_wall =
        Seconds([&] { margin = ExactConsensusMargin(fleet.topology, fleet.gains); }, &margin_cpu);
    bool checked = false;
    const double check_wall = Seconds(
        [&] { checked = VerifyConsensusMargin(fleet.topology, fleet.gains, margin); }, &check_cpu);
    std::printf(
        "%-28s exact margin %.5f s at %.4f rad/s (%d crossings located)  wall %.2f s cpu %.2f s; "
        "check %s wall %.2f s cpu %.2f s\n",
        "", margin.tau_s, margin.omega_rad_s, margin.crossing_frequencies, margin_wall, margin_cpu,
        checked ? "passed" : "FAILED", check_wall, check_cpu);
    // Issue 11's wall-time targets: ring20 5 s / 2 s, 100 drones 60 s each, 500 drones 10 min.
    const double sg_target = fleet.size() <= 20 ? 5.0 : fleet.size() <= 100 ? 60.0 : 600.0;
    const double margin_target = fleet.size() <= 20 ? 2.0 : fleet.size() <= 100 ? 60.0 : 600.0;
    std::printf(
        "%-28s small-gain %.5f s %s exact margin %.5f s; targets: small-gain %s (< %.0f s), "
        "exact margin %s (< %.0f s)\n",
        "", result.t_max_s, result.t_max_s <= margin.tau_s ? "<=" : "ABOVE", margin.tau_s,
        wall < sg_target ? "met" : "MISSED", sg_target,
        margin_wall < margin_target ? "met" : "MISSED", margin_target);
    bool below_ok = false, above_ok = false;
    const auto below = FollowConsensusRoot(fleet.topology, fleet.gains, margin, -1, &below_ok);
    const auto above = FollowConsensusRoot(fleet.topology, fleet.gains, margin, 1, &above_ok);
    // The two phase trackings cost as much as the check (minutes at 500 drones): up to 100.
    const bool counts = fleet.size() <= 100;
    std::printf(
        "%-28s check parts: direction %.4g; root followed to 0.999 tau* %.3g%+.6gj (%s), to 1.001 "
        "tau* %.3g%+.6gj (%s); right-half-plane roots %d below, %d above%s\n",
        "", margin.direction, below.real(), below.imag(), below_ok ? "converged" : "not converged",
        above.real(), above.imag(), above_ok ? "converged" : "not converged",
        counts ? ConsensusRightHalfPlaneRoots(fleet.topology, fleet.gains, 0.999 * margin.tau_s)
               : -1,
        counts ? ConsensusRightHalfPlaneRoots(fleet.topology, fleet.gains, 1.001 * margin.tau_s)
               : -1,
        counts ? "" : " (not recounted past 100 drones: -1)");
    if (fleet.size() <= 20) {
      DelayMarginResult generic;
      const double generic_wall = Seconds(
          [&] { generic = ExactDelayMargin(ReducedConsensusSystem(fleet.topology, fleet.gains)); });
      std::printf("%-28s (3n-1)-state sweep: %.5f s, wall %.2f s\n", "", generic.tau_s,
                  generic_wall);
    }
  }
}

}  // namespace
}  // namespace formation

int main(int argc, char** argv) {
  const bool ring_tmax = argc > 1 && std::strcmp(argv[1], "--ring-tmax") == 0;
  const bool ring = ring_tmax || (argc > 1 && std::strcmp(argv[1], "--ring") == 0);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("BLAS: %s, %d thread(s)\n", formation::BlasLibrary().c_str(),
              formation::BlasThreads());
  if (argc > 1 && std::strcmp(argv[1], "--smallgain") == 0) {
    formation::SmallGain(std::vector<std::string>(argv + 2, argv + argc));
    return 0;
  }
  formation::Figures();
  formation::Pentagons();
  if (ring) formation::Ring(ring_tmax);
  return 0;
}
