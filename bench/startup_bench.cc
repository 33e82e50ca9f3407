// startup_bench: what a flight costs before its first step, per fleet size: MuJoCo's parse and
// compile of the fleet file (mj_loadXML), our validation of it (FleetFromModel: name lookups,
// fields, the inertias at the keyframe) and mj_makeData.
//
//   build/bench/startup_bench [--repeats 5] [--sizes 200,500,1000] [MODEL.xml ...]
//
// The shipped pentagon5 and ring20 are measured, then generated polygons of --sizes drones
// (knn:4, radius 10 m per drone / 2 pi, written with drone.xml to a temporary folder and loaded
// from it like a shipped one). Median wall times of --repeats loads; reported, never asserted.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fleet/fleet_generator.h"
#include "fleet/model.h"

namespace formation {
namespace {

using Clock = std::chrono::steady_clock;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void Measure(const std::string& label, const std::string& path, int repeats) {
  std::vector<double> compile, fleet, data;
  int drones = 0, geoms = 0;
  for (int r = 0; r < repeats; ++r) {
    auto start = Clock::now();
    ModelPtr model = CompileMjcfFile(path);
    compile.push_back(MsSince(start));
    start = Clock::now();
    const Fleet loaded = FleetFromModel(std::move(model), path);
    fleet.push_back(MsSince(start));
    start = Clock::now();
    DataPtr d(mj_makeData(loaded.model.get()));
    data.push_back(MsSince(start));
    drones = loaded.size();
    geoms = loaded.model->ngeom;
  }
  std::printf(
      "%-12s %5d drones %6d geoms  compile %8.1f ms  FleetFromModel %7.1f ms  "
      "mj_makeData %6.1f ms  total %8.1f ms\n",
      label.c_str(), drones, geoms, Median(compile), Median(fleet), Median(data),
      Median(compile) + Median(fleet) + Median(data));
  std::fflush(stdout);
}

int Main(int argc, char** argv) {
  CLI::App app{"Model load, compile and validation time per fleet size"};
  int repeats = 5;
  std::vector<int> sizes = {200, 500, 1000};
  std::vector<std::string> models = {FORMATION_SOURCE_DIR "/models/pentagon5.xml",
                                     FORMATION_SOURCE_DIR "/models/ring20.xml"};
  app.add_option("--repeats", repeats, "Loads per model (the median is reported)")
      ->capture_default_str();
  app.add_option("--sizes", sizes, "Generated polygons of these many drones")->delimiter(',');
  app.add_option("models", models, "Fleet files (default: pentagon5 and ring20)");
  CLI11_PARSE(app, argc, argv);
  for (const std::string& model : models) {
    Measure(std::filesystem::path(model).stem().string(), model, repeats);
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("startup_bench_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  for (int n : sizes) {
    GeneratorOptions options;
    options.n = n;
    options.radius = 10.0 * n / (2 * std::numbers::pi);  // 10 m between neighbours
    options.topology = {GeneratedTopology::Kind::kKnn, 4};
    const auto start = Clock::now();
    const std::string xml = GenerateFleetXml(options);
    const double generate_ms = MsSince(start);
    const std::string path = (dir / ("startup_bench_" + std::to_string(n) + ".xml")).string();
    std::ofstream(path) << xml;
    WriteStandardDroneBeside(path, "startup_bench");  // the fleet includes it
    std::printf("polygon%-5d generated in %.1f ms (%zu kB of MJCF)\n", n, generate_ms,
                xml.size() / 1024);
    Measure("polygon" + std::to_string(n), path, repeats);
    std::filesystem::remove(path);
  }
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace
}  // namespace formation

int main(int argc, char** argv) { return formation::Main(argc, argv); }
