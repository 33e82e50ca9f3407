// Golden telemetry: short runs of every shipped fleet (and a generated 50-drone one) hash to the
// values recorded from the loop as it was before its speed work (tests/golden/telemetry.txt; the
// two packet runs recorded at 477ccae, before the loop became stages), so
// "bit-for-bit identical" is checked, not assumed. The hash covers every double of every
// telemetry sample (bit patterns, not printed digits) and the summary JSON.
//
// The goldens hold for this platform (Debian 12 x86-64, GCC 12 -O3, MuJoCo 2.2.2). A change that
// is meant to move the physics must say so and record new lines: the failure message prints them.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "fleet/fleet_generator.h"
#include "fleet/model.h"
#include "flight/simulation.h"
#include "reports/run_report.h"

namespace formation {
namespace {

const std::string kModels = FORMATION_SOURCE_DIR "/models/";
const std::string kGoldens = FORMATION_SOURCE_DIR "/tests/golden/telemetry.txt";

// FNV-1a, 64 bit.
class Hash {
 public:
  void Add(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) value_ = (value_ ^ bytes[i]) * 0x100000001b3ULL;
  }
  void Add(double x) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    Add(&bits, sizeof bits);
  }
  std::string Hex() const {
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value_));
    return buffer;
  }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ULL;
};

std::string RunHash(const Fleet& fleet, const SimulationOptions& options) {
  const RunResult result = Simulate(fleet, options);
  Hash hash;
  for (const TelemetrySample& s : result.telemetry.samples) {
    hash.Add(s.t);
    hash.Add(s.tau);
    for (const DroneSample& d : s.drones) {
      for (double v : {d.x, d.y, d.theta, d.v, d.omega, d.thrust, d.torque, d.thrust_rate}) {
        hash.Add(v);
      }
    }
    for (const DroneNetworkSample& n : s.network) {  // packets only: empty, the hash is unchanged
      hash.Add(n.aoi);
      hash.Add(&n.lost, sizeof n.lost);
    }
  }
  nlohmann::json json = SummaryJson(fleet, options, result);
  json.erase("model");      // the fleet file's path depends on where the checkout is
  json.erase("colours");    // the model's drone colours: presentation, recorded after the goldens
  json.erase("safety");     // separation, measured since: it judges the flight, never changes it
  json.erase("converged");  // flight/convergence.h, a verdict on the summary's other keys
  const std::string summary = json.dump();
  hash.Add(summary.data(), summary.size());
  return hash.Hex() + " " + std::to_string(result.telemetry.samples.size());
}

Fleet Generated50() {
  GeneratorOptions o;
  o.n = 50;
  o.topology.kind = GeneratedTopology::Kind::kKnn;
  o.topology.k = 4;
  o.radius = 120;
  return FleetFromModel(CompileMjcfString(GenerateFleetXml(o), "polygon50.xml"), "polygon50.xml");
}

// The goldens were recorded from the single model; islands (flight/island_physics.h) must give
// the same bits.
SimulationOptions Options(PhysicsPath physics, double duration_s, double rate_hz,
                          const char* delay = nullptr) {
  SimulationOptions options;
  options.physics = physics;
  options.duration_s = duration_s;
  options.telemetry_rate_hz = rate_hz;
  options.safety_filter = false;  // the loop as recorded: the protocol's u_i, unfiltered
  if (delay) options.delay = ParseDelayLaw(delay, "test");
  return options;
}

// The runs and their "hash samples" lines.
std::map<std::string, std::string> Goldens() {
  std::map<std::string, std::string> goldens;
  std::ifstream in(kGoldens);
  std::string name, line;
  while (in >> name && std::getline(in, line))
    goldens[name] = line.substr(line.find_first_not_of(' '));
  return goldens;
}

std::map<std::string, std::string> Runs(PhysicsPath physics) {
  std::map<std::string, std::string> runs;
  const Fleet pentagon = LoadFleet(kModels + "pentagon5.xml");
  runs["pentagon5"] = RunHash(pentagon, Options(physics, 10, 100));
  runs["pentagon5_random_1000hz"] =
      RunHash(pentagon, Options(physics, 3, 1000, "random:0.15:0.5:9"));
  SimulationOptions papers = Options(physics, 60, 10);
  papers.gains = Gains{2, 2, 2.5, 4};
  runs["pentagon5_papers_gains_diverged"] = RunHash(pentagon, papers);
  runs["hexagon6"] = RunHash(LoadFleet(kModels + "hexagon6.xml"), Options(physics, 5, 100));
  runs["line4"] = RunHash(LoadFleet(kModels + "line4.xml"), Options(physics, 5, 100));
  runs["ring20"] = RunHash(LoadFleet(kModels + "ring20.xml"), Options(physics, 3, 100));
  runs["polygon50_knn4"] = RunHash(Generated50(), Options(physics, 1, 100));
  // Packets: the lossy pentagon's own network, and one link with its own laws.
  const Fleet lossy = LoadFleet(kModels + "pentagon5_lossy.xml");
  runs["pentagon5_lossy"] = RunHash(lossy, Options(physics, 10, 100));
  SimulationOptions links = Options(physics, 5, 100);
  links.links = "d5->d2 latency=const:0.1 loss=bernoulli:0.5:2";
  runs["pentagon5_lossy_link_laws"] = RunHash(lossy, links);
  return runs;
}

void ExpectRunsMatchTheGoldens(PhysicsPath physics) {
  const std::map<std::string, std::string> goldens = Goldens();
  ASSERT_FALSE(goldens.empty()) << "cannot read " << kGoldens;
  std::ostringstream lines;
  const std::map<std::string, std::string> runs = Runs(physics);
  for (const auto& [name, hash] : runs) lines << name << " " << hash << "\n";
  for (const auto& [name, hash] : runs) {
    ASSERT_TRUE(goldens.count(name)) << name << " has no golden; the runs give:\n" << lines.str();
    EXPECT_EQ(hash, goldens.at(name)) << name << "; the runs give:\n" << lines.str();
  }
  EXPECT_EQ(goldens.size(), runs.size());
}

TEST(GoldenTelemetryTest, RunsMatchTheRecordedLoopBitForBit) {
  ExpectRunsMatchTheGoldens(PhysicsPath::kSingle);
}

TEST(GoldenTelemetryTest, IslandsMatchTheRecordedLoopBitForBit) {
  ExpectRunsMatchTheGoldens(PhysicsPath::kIslands);
}

// Twin: one ulp on one gain moves the hash, so the comparison can fail.
TEST(GoldenTelemetryTest, OneUlpOfGainChangesTheHash) {
  const std::map<std::string, std::string> goldens = Goldens();
  ASSERT_TRUE(goldens.count("pentagon5"));
  Fleet pentagon = LoadFleet(kModels + "pentagon5.xml");
  EXPECT_EQ(RunHash(pentagon, Options(PhysicsPath::kSingle, 10, 100)), goldens.at("pentagon5"));
  pentagon.gains.k1 = std::nextafter(pentagon.gains.k1, INFINITY);
  EXPECT_NE(RunHash(pentagon, Options(PhysicsPath::kSingle, 10, 100)), goldens.at("pentagon5"));
}

}  // namespace
}  // namespace formation
