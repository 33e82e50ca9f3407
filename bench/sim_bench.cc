// sim_bench: the closed loop (Simulate: measure, delayed reads, protocol, actuation map, grip,
// checks, telemetry) against bare mj_step on the same compiled model in the same process, for
// generated polygon fleets (knn:4, radius growing with n so the spacing stays ~6 m, past the
// standard drones' safety distance of 5.2 m that the generator keeps between slots).
//
//   build/bench/sim_bench [--n 5,50,200,500,1000] [--repeats 5] [--drone-steps 400000]
//                         [--safety-filter off|on] [--csv]
//                         [--physics single,islands] [--threads 1,2] [--max-single-n 2000]
//
// Per fleet: start-up (MJCF text -> compiled model -> Fleet), then --repeats alternating pairs
// of bare mj_step (constant small controls, no grip) and the closed loop (telemetry at 100 Hz into
// a sink that drops it, so the loop and not the CSV is timed; `csv` adds the streamed CSV to a
// file), each over about --drone-steps / n steps. Times are the calling thread's CPU time (the
// machine is shared: wall time would show the share of the CPU this process got), reported as
// medians; the ratio is the median of the per-pair ratios. Timing is reported, never asserted.
//
// Then, per --physics path and --threads count (islands only; the single model is one thread),
// the closed loop's wall time per drone-step (wall, since the islands' workers are other threads;
// the CPU column is the calling thread's alone), median of --repeats. The single model is skipped
// past --max-single-n drones: its dense actuator moments alone take nu x nv doubles (10 000
// drones: 4.8 GB).
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "base/parse.h"
#include "fleet/fleet_generator.h"
#include "fleet/model.h"
#include "flight/simulation.h"
#include "flight/telemetry.h"

namespace formation {
namespace {

double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

class DropSink final : public TelemetrySink {
 public:
  void Begin(const TelemetryLayout&) override {}
  void Add(const TelemetrySample&) override { ++rows; }
  long rows = 0;
};

std::string FleetText(int n) {
  GeneratorOptions o;
  o.n = n;
  o.topology.kind = GeneratedTopology::Kind::kKnn;
  o.topology.k = 4;
  o.radius = std::max(30.0, 6.0 * n / (2 * std::numbers::pi));
  o.spread = std::max(50.0, o.radius);
  return GenerateFleetXml(o);
}

// Bare mj_step over `steps`, from the fleet's keyframe [s of thread CPU]. The controls are a
// small constant, not 0: MuJoCo 2.2.2 skips the zero rows of its dense actuator_moment when it
// forms qfrc_actuator (mju_mulMatTVec), so a zero-control step is cheaper than any flight's,
// by O(actuators x dofs).
double BareSeconds(const Fleet& fleet, long steps) {
  const mjModel* m = fleet.model.get();
  DataPtr data(mj_makeData(m));
  mj_resetDataKeyframe(m, data.get(), fleet.keyframe);
  for (int i = 0; i < m->nu; ++i) data->ctrl[i] = 1e-3;
  mj_forward(m, data.get());
  const double start = ThreadCpuSeconds();
  for (long k = 0; k < steps; ++k) mj_step(m, data.get());
  return ThreadCpuSeconds() - start;
}

double LoopSeconds(const Fleet& fleet, long steps, TelemetrySink& sink, bool safety_filter,
                   PhysicsPath physics = PhysicsPath::kSingle, int threads = 1,
                   double* wall = nullptr, long* flown = nullptr) {
  SimulationOptions options;
  options.physics = physics;
  options.threads = threads;
  options.duration_s = steps * fleet.model->opt.timestep;
  options.safety_filter = safety_filter;
  const double start = ThreadCpuSeconds();
  const auto wall_start = std::chrono::steady_clock::now();
  const RunSummary summary = Simulate(fleet, options, sink);
  const double seconds = ThreadCpuSeconds() - start;
  if (wall) {
    *wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }
  if (flown) *flown = std::lround(summary.end_time_s / fleet.model->opt.timestep);
  if (summary.diverged)
    std::fprintf(stderr, "  (diverged: %s)\n", summary.divergence_reason.c_str());
  return seconds;
}

// The per-path table: n, path, threads, steps, wall and CPU ns per drone-step (medians).
int PathTable(const std::vector<double>& sizes, const std::vector<std::string>& paths,
              const std::vector<double>& thread_counts, int repeats, double drone_steps,
              double max_single_n, bool safety_filter) {
  std::printf("%6s %8s %7s %9s %7s %12s %12s%s\n", "n", "physics", "threads", "startup_s", "steps",
              "wall_ns/ds", "cpu_ns/ds", "  (ns per drone-step; medians)");
  for (double value : sizes) {
    const int n = static_cast<int>(value);
    const auto t0 = std::chrono::steady_clock::now();
    const Fleet fleet = FleetFromModel(CompileMjcfString(FleetText(n), "bench.xml"), "bench.xml");
    const double startup =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long steps = std::max(200L, std::lround(drone_steps / n));
    for (const std::string& path : paths) {
      const bool islands = path == "islands";
      if (!islands && n > max_single_n) {
        std::printf("%6d %8s %7s %9s  (skipped: past --max-single-n)\n", n, path.c_str(), "-", "-");
        continue;
      }
      for (double threads : islands ? thread_counts : std::vector<double>{1}) {
        std::vector<double> wall, cpu;
        long flown = steps;
        for (int r = 0; r < repeats; ++r) {
          DropSink drop;
          double w = 0;
          // Per step flown: a flight that diverges ends early.
          const double c = LoopSeconds(fleet, steps, drop, safety_filter,
                                       islands ? PhysicsPath::kIslands : PhysicsPath::kSingle,
                                       static_cast<int>(threads), &w, &flown);
          const double per = 1e9 / (static_cast<double>(std::max(1L, flown)) * n);
          cpu.push_back(c * per);
          wall.push_back(w * per);
        }
        const double per = 1;
        std::printf("%6d %8s %7d %9.3f %7ld %12.1f %12.1f\n", n, path.c_str(),
                    static_cast<int>(threads), startup, flown, Median(wall) * per,
                    Median(cpu) * per);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

}  // namespace
}  // namespace formation

int main(int argc, char** argv) {
  using namespace formation;
  CLI::App app{"Closed loop vs bare mj_step, per drone count"};
  std::string n_text = "5,50,200,500,1000";
  int repeats = 5;
  double drone_steps = 400000;
  bool csv = false;
  std::string safety_filter = "off";
  app.add_option("--n", n_text, "Fleet sizes")->capture_default_str();
  app.add_option("--repeats", repeats, "Alternating bare/loop pairs per size")
      ->capture_default_str();
  app.add_option("--drone-steps", drone_steps, "Steps x drones per measurement")
      ->capture_default_str();
  app.add_option("--safety-filter", safety_filter,
                 "off|on: the loop with the barrier filter (flight/safety.h); the separation "
                 "monitor runs in both")
      ->check(CLI::IsMember({"off", "on"}))
      ->capture_default_str();
  app.add_flag("--csv", csv, "Also time the loop with the telemetry streamed to a CSV file");
  std::string physics_text = "";
  std::string threads_text = "1,2";
  double max_single_n = 2000;
  app.add_option("--physics", physics_text,
                 "Physics paths to time per drone-step, e.g. single,islands (empty: none; the "
                 "bare/loop table alone)")
      ->capture_default_str();
  app.add_option("--threads", threads_text, "Thread counts for the islands")->capture_default_str();
  app.add_option("--max-single-n", max_single_n, "Largest fleet the single model flies")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::vector<std::string> physics_paths;
  {
    std::stringstream list(physics_text);
    for (std::string p; std::getline(list, p, ',');) {
      if (p.empty()) continue;
      if (p != "single" && p != "islands") {
        std::fprintf(stderr, "--physics: expected single and/or islands, got '%s'\n", p.c_str());
        return 2;
      }
      physics_paths.push_back(p);
    }
  }
  const std::vector<double> thread_counts = ParseNumberList(threads_text, ',', "--threads");
  if (!physics_paths.empty()) {
    return PathTable(ParseNumberList(n_text, ',', "--n"), physics_paths, thread_counts, repeats,
                     drone_steps, max_single_n, safety_filter == "on");
  }

  std::printf("%6s %9s %7s %11s %11s %11s %7s %12s %12s%s\n", "n", "startup_s", "steps", "bare_us",
              "loop_us", "csv_us", "ratio", "bare_ns/ds", "loop_ns/ds",
              "  (us per step, ns per drone-step; thread CPU; medians)");
  for (double value : ParseNumberList(n_text, ',', "--n")) {
    const int n = static_cast<int>(value);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string xml = FleetText(n);
    const Fleet fleet = FleetFromModel(CompileMjcfString(xml, "bench.xml"), "bench.xml");
    const double startup =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long steps = std::max(200L, std::lround(drone_steps / n));
    std::vector<double> bare, loop, with_csv, ratio;
    const std::string csv_path =
        (std::filesystem::temp_directory_path() / "sim_bench_telemetry.csv").string();
    for (int r = 0; r < repeats; ++r) {
      bare.push_back(BareSeconds(fleet, steps));
      DropSink drop;
      loop.push_back(LoopSeconds(fleet, steps, drop, safety_filter == "on"));
      ratio.push_back(loop.back() / bare.back());
      if (csv) {
        TelemetryCsvWriter writer(csv_path, "csv");
        with_csv.push_back(LoopSeconds(fleet, steps, writer, safety_filter == "on"));
        writer.Commit();
      }
    }
    std::filesystem::remove(csv_path);
    const double per_step = 1e6 / steps;
    std::printf("%6d %9.3f %7ld %11.2f %11.2f %11.2f %7.3f %12.1f %12.1f\n", n, startup, steps,
                Median(bare) * per_step, Median(loop) * per_step,
                csv ? Median(with_csv) * per_step : 0.0, Median(ratio),
                Median(bare) * per_step * 1e3 / n, Median(loop) * per_step * 1e3 / n);
    std::fflush(stdout);
  }
  return 0;
}
