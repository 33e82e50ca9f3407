// The fleet generator (library and `formation generate`), and the command line's validation of
// fleets and flags: exit status 2, one message naming the file or flag, no output left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <sstream>

#include "base/errors.h"
#include "fleet/fleet_generator.h"
#include "fleet/model.h"
#include "support/subprocess.h"
#include "support/temp_dir.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

const std::string kPentagon = FORMATION_SOURCE_DIR "/models/pentagon5.xml";

Fleet Compile(const std::string& xml) {
  return FleetFromModel(CompileMjcfString(xml, "generated.xml"), "generated.xml");
}

GeneratorOptions Options(int n, FleetShape shape, GeneratedTopology::Kind kind, int k = 0) {
  GeneratorOptions o;
  o.n = n;
  o.shape = shape;
  o.topology.kind = kind;
  o.topology.k = k;
  return o;
}

// Every shape with every topology, small and large, passes the loader.
TEST(GeneratorTest, EveryShapeAndTopologyLoads) {
  using Kind = GeneratedTopology::Kind;
  for (FleetShape shape :
       {FleetShape::kPolygon, FleetShape::kLine, FleetShape::kV, FleetShape::kGrid}) {
    for (int n : {2, 3, 7, 12}) {
      for (Kind kind : {Kind::kRing, Kind::kBidirectionalRing, Kind::kStar, Kind::kKnn}) {
        GeneratorOptions o = Options(n, shape, kind, kind == Kind::kKnn ? std::min(2, n - 1) : 0);
        if (kind == Kind::kKnn) o.informed = {1};
        SCOPED_TRACE(ToString(shape) + " n=" + std::to_string(n) + " " + ToString(o.topology));
        try {
          const Fleet fleet = Compile(GenerateFleetXml(o));
          EXPECT_EQ(fleet.size(), n);
          EXPECT_EQ(fleet.name, ToString(shape) + std::to_string(n));
        } catch (const InputError& error) {
          // knn on clustered offsets may cut drones off; the generator must say so itself.
          EXPECT_EQ(kind, Kind::kKnn) << error.what();
          EXPECT_NE(std::string(error.what()).find("--topology"), std::string::npos);
        }
      }
    }
  }
}

TEST(GeneratorTest, TopologiesAreWhatTheFlagsSay) {
  using Kind = GeneratedTopology::Kind;
  const Fleet ring = Compile(GenerateFleetXml(Options(5, FleetShape::kPolygon, Kind::kRing)));
  EXPECT_EQ(ring.topology.neighbours, (std::vector<std::vector<int>>{{4}, {0}, {1}, {2}, {3}}));
  const Fleet both =
      Compile(GenerateFleetXml(Options(4, FleetShape::kPolygon, Kind::kBidirectionalRing)));
  EXPECT_EQ(both.topology.neighbours,
            (std::vector<std::vector<int>>{{3, 1}, {0, 2}, {1, 3}, {2, 0}}));
  const Fleet star = Compile(GenerateFleetXml(Options(4, FleetShape::kLine, Kind::kStar)));
  EXPECT_EQ(star.topology.neighbours, (std::vector<std::vector<int>>{{1, 2, 3}, {0}, {0}, {0}}));
  // A line with spacing R: each drone's nearest are its neighbours in the line.
  const Fleet knn = Compile(GenerateFleetXml(Options(4, FleetShape::kLine, Kind::kKnn, 1)));
  EXPECT_EQ(knn.topology.neighbours, (std::vector<std::vector<int>>{{1}, {0}, {1}, {2}}));
  GeneratorOptions chords = Options(8, FleetShape::kPolygon, Kind::kRing);
  chords.chords = 2;
  chords.informed = {1, 5};
  const Fleet chorded = Compile(GenerateFleetXml(chords));
  EXPECT_EQ(chorded.topology.neighbours,
            (std::vector<std::vector<int>>{{7, 4}, {0}, {1}, {2}, {3, 0}, {4}, {5}, {6}}));
  EXPECT_EQ(chorded.topology.informed,
            (std::vector<bool>{true, false, false, false, true, false, false, false}));
}

TEST(GeneratorTest, OffsetsAreCentredAndShaped) {
  for (FleetShape shape :
       {FleetShape::kPolygon, FleetShape::kLine, FleetShape::kV, FleetShape::kGrid}) {
    GeneratorOptions o = Options(7, shape, GeneratedTopology::Kind::kBidirectionalRing);
    o.radius = 20;
    const FleetSpec spec = GenerateFleetSpec(o);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double closest = INFINITY;
    for (size_t i = 0; i < spec.drones.size(); ++i) {
      sum += spec.drones[i].offset;
      for (size_t j = 0; j < i; ++j) {
        closest = std::min(closest, (spec.drones[i].offset - spec.drones[j].offset).norm());
      }
    }
    EXPECT_LT(sum.norm(), 1e-6) << ToString(shape);
    EXPECT_GT(closest, 5.0) << ToString(shape);  // no two slots on top of each other
  }
  // Line abreast of the 45 degree course: consecutive slots 20 m apart, across the course.
  GeneratorOptions line = Options(3, FleetShape::kLine, GeneratedTopology::Kind::kRing);
  line.radius = 20;
  const FleetSpec spec = GenerateFleetSpec(line);
  const Eigen::Vector2d step = spec.drones[1].offset - spec.drones[0].offset;
  EXPECT_NEAR(step.norm(), 20, 1e-9);
  EXPECT_NEAR(step.dot(Eigen::Vector2d(1, 1).normalized()), 0, 1e-9);
}

// The one drone definition is pentagon5.xml's: a polygon of 5 at 30 m gives its offsets, and
// a spec with the pentagon's graph and initial table loads to the same masses and inertias.
TEST(GeneratorTest, ReproducesThePentagon) {
  const Fleet shipped = LoadFleet(kPentagon);
  GeneratorOptions o = Options(5, FleetShape::kPolygon, GeneratedTopology::Kind::kRing);
  FleetSpec spec = GenerateFleetSpec(o);
  spec.topology = shipped.topology;
  const double x[] = {10, 8, 6, 10, 9}, y[] = {590, 610, 700, 630, 550};
  const double v[] = {93, 98, 83, 80, 75}, h[] = {74, 51, 39, 23, 12};
  for (int i = 0; i < 5; ++i) {
    spec.drones[i].position = {x[i], y[i]};
    spec.drones[i].speed = v[i];
    spec.drones[i].heading_deg = h[i];
  }
  const Fleet generated = Compile(FleetXml(spec));
  ASSERT_EQ(generated.size(), 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR((generated.offsets[i] - shipped.offsets[i]).norm(), 0, 1e-5) << i;
    EXPECT_NEAR(generated.drones[i].mass, shipped.drones[i].mass, 1e-12) << i;
    EXPECT_NEAR(generated.drones[i].yaw_inertia, shipped.drones[i].yaw_inertia, 1e-12) << i;
  }
  EXPECT_EQ(generated.topology.neighbours, shipped.topology.neighbours);
  const mjModel* a = generated.model.get();
  const mjModel* b = shipped.model.get();
  ASSERT_EQ(a->nq, b->nq);
  for (int k = 0; k < a->nq; ++k) {
    EXPECT_NEAR(a->key_qpos[k], b->key_qpos[k], 1e-6) << k;
    EXPECT_NEAR(a->key_qvel[k], b->key_qvel[k], 1e-4) << k;
  }
}

// Twin of ReproducesThePentagon: a heavier hull is seen by the same comparison.
// Past MuJoCo 2.2's limits (500 numbers in a <numeric>, 1000 in a <key>) the generator gives
// the offsets, then the initial state, per drone; the loaded fleet is the one the spec describes.
TEST(GeneratorTest, LargeFleetsCarryOffsetsAndInitialStatePerDrone) {
  for (int n : {300, 400}) {  // 300: offsets per drone, the key in XML; 400: both per drone
    SCOPED_TRACE(n);
    GeneratorOptions o = Options(n, FleetShape::kPolygon, GeneratedTopology::Kind::kRing);
    o.radius = 500;
    o.spread = 200;  // room for n starts apart (fleet_generator.h)
    const FleetSpec spec = GenerateFleetSpec(o);
    const std::string xml = FleetXml(spec);
    EXPECT_EQ(xml.find("\"formation/offsets\""), std::string::npos);
    EXPECT_EQ(xml.find("<key name=\"initial\"") != std::string::npos, 3 * n <= 1000);
    const Fleet fleet = Compile(xml);
    ASSERT_EQ(fleet.size(), n);
    const mjModel* m = fleet.model.get();
    const int k = fleet.keyframe;
    for (int i = 0; i < n; ++i) {
      const DroneSpec& d = spec.drones[i];
      const Drone& drone = fleet.drones[i];
      const double theta = d.heading_deg * std::numbers::pi / 180;
      EXPECT_NEAR((fleet.offsets[i] - d.offset).norm(), 0, 1e-6) << d.name;
      EXPECT_NEAR(m->key_qpos[k * m->nq + drone.qpos_x], d.position.x(), 1e-6) << d.name;
      EXPECT_NEAR(m->key_qpos[k * m->nq + drone.qpos_y], d.position.y(), 1e-6) << d.name;
      EXPECT_NEAR(m->key_qpos[k * m->nq + drone.qpos_yaw], theta, 1e-6) << d.name;
      EXPECT_NEAR(m->key_qvel[k * m->nv + drone.dof_x], d.speed * std::cos(theta), 1e-6);
      EXPECT_NEAR(m->key_qvel[k * m->nv + drone.dof_y], d.speed * std::sin(theta), 1e-6);
    }
  }
}

TEST(GeneratorTest, HullMassChangesTheLoadedMassAndInertia) {
  FleetSpec spec = GenerateFleetSpec(Options(2, FleetShape::kLine, GeneratedTopology::Kind::kRing));
  spec.drones[1].hull_mass = 2.1;
  spec.drones[1].hull_half_width = 0.6;
  const Fleet fleet = Compile(FleetXml(spec));
  EXPECT_NEAR(fleet.drones[0].mass, 1.5, 1e-12);
  EXPECT_NEAR(fleet.drones[1].mass, 2.5, 1e-12);
  EXPECT_GT(fleet.drones[1].yaw_inertia, fleet.drones[0].yaw_inertia + 0.1);
}

TEST(GeneratorTest, InitialStatesComeFromTheSeedInThePapersRanges) {
  GeneratorOptions o = Options(40, FleetShape::kGrid, GeneratedTopology::Kind::kBidirectionalRing);
  o.seed = 7;
  const std::string first = GenerateFleetXml(o);
  EXPECT_EQ(first, GenerateFleetXml(o));
  o.seed = 8;
  EXPECT_NE(first, GenerateFleetXml(o));
  const FleetSpec spec = GenerateFleetSpec(o);
  double min_speed = INFINITY, max_speed = 0, min_heading = INFINITY, max_heading = 0;
  for (const DroneSpec& d : spec.drones) {
    EXPECT_LE((d.position - o.start).lpNorm<Eigen::Infinity>(), o.spread + 0.01);
    min_speed = std::min(min_speed, d.speed);
    max_speed = std::max(max_speed, d.speed);
    min_heading = std::min(min_heading, d.heading_deg);
    max_heading = std::max(max_heading, d.heading_deg);
  }
  EXPECT_GE(min_speed, 75);
  EXPECT_LE(max_speed, 100);
  EXPECT_GE(min_heading, 10);
  EXPECT_LE(max_heading, 75);
  EXPECT_GT(max_speed - min_speed, 10);  // actually varied
  EXPECT_GT(max_heading - min_heading, 30);
}

// SplitMix64 is fixed: these numbers are the same on every platform and compiler.
TEST(GeneratorTest, SeedOneGivesTheseStates) {
  const FleetSpec spec =
      GenerateFleetSpec(Options(2, FleetShape::kPolygon, GeneratedTopology::Kind::kRing));
  std::ostringstream text;
  for (const DroneSpec& d : spec.drones) {
    text << d.position.x() << " " << d.position.y() << " " << d.speed << " " << d.heading_deg
         << ";";
  }
  EXPECT_EQ(text.str(), "6.66 624.58 99.28 38.88;-5.57 626.29 96.93 44;");
}

struct BadOptions {
  std::string label;
  std::function<void(GeneratorOptions&)> edit;
  std::string flag;
};
void PrintTo(const BadOptions& c, std::ostream* os) { *os << c.label; }

class GeneratorErrorTest : public ::testing::TestWithParam<BadOptions> {};

TEST_P(GeneratorErrorTest, NamesTheFlag) {
  GeneratorOptions o;
  GetParam().edit(o);
  try {
    GenerateFleetXml(o);
    FAIL() << "accepted: " << GetParam().label;
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(GetParam().flag + ":", 0), 0u) << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GeneratorErrorTest,
    ::testing::Values(
        BadOptions{"one drone", [](auto& o) { o.n = 1; }, "--n"},
        BadOptions{"negative n", [](auto& o) { o.n = -3; }, "--n"},
        BadOptions{"1001 drones", [](auto& o) { o.n = 1001; }, "--n"},
        BadOptions{"negative radius", [](auto& o) { o.radius = -1; }, "--radius"},
        BadOptions{"zero radius", [](auto& o) { o.radius = 0; }, "--radius"},
        BadOptions{"NaN radius", [](auto& o) { o.radius = NAN; }, "--radius"},
        BadOptions{"infinite radius", [](auto& o) { o.radius = INFINITY; }, "--radius"},
        BadOptions{"knn:0",
                   [](auto& o) {
                     o.topology = {GeneratedTopology::Kind::kKnn, 0};
                   },
                   "--topology"},
        BadOptions{"knn:n",
                   [](auto& o) {
                     o.topology = {GeneratedTopology::Kind::kKnn, 5};
                   },
                   "--topology"},
        BadOptions{"informed 0", [](auto& o) { o.informed = {0}; }, "--informed"},
        BadOptions{"informed n+1", [](auto& o) { o.informed = {6}; }, "--informed"},
        BadOptions{"informed twice",
                   [](auto& o) {
                     o.informed = {2, 2};
                   },
                   "--informed"},
        BadOptions{"nobody informed", [](auto& o) { o.informed = {}; }, "--informed"},
        BadOptions{"star without the hub informed reaches all, but knn:1 on a grid cannot",
                   [](auto& o) {
                     o.n = 8;
                     o.shape = FleetShape::kGrid;
                     o.topology = {GeneratedTopology::Kind::kKnn, 1};
                   },
                   "--topology"},
        BadOptions{"too many chords", [](auto& o) { o.chords = 6; }, "--chords"},
        BadOptions{"negative spread", [](auto& o) { o.spread = -1; }, "--spread"},
        BadOptions{"zero target speed", [](auto& o) { o.target_speed = 0; }, "--target-speed"},
        BadOptions{"NaN heading", [](auto& o) { o.target_heading_deg = NAN; }, "--target-heading"},
        BadOptions{"NaN start", [](auto& o) { o.start.x() = NAN; }, "--start"},
        BadOptions{"negative gain", [](auto& o) { o.gains.k3 = -4; }, "--gains"},
        BadOptions{"bad delay", [](auto& o) { o.delay = "sin2"; }, "--delay"},
        BadOptions{"name with a quote", [](auto& o) { o.model_name = "a\"b"; }, "--name"}),
    [](const auto& info) {
      std::string name = info.param.label;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(GeneratorTest, FlagParsersNameTheFlag) {
  EXPECT_THROW(ParseFleetShape("hexagon", "--shape"), InputError);
  EXPECT_THROW(ParseGeneratedTopology("knn:", "--topology"), InputError);
  EXPECT_THROW(ParseGeneratedTopology("knn:-1", "--topology"), InputError);
  EXPECT_THROW(ParseGeneratedTopology("mesh", "--topology"), InputError);
  EXPECT_THROW(ParseDroneNumbers("1,,3", "--informed"), InputError);
  EXPECT_THROW(ParseDroneNumbers("1.5", "--informed"), InputError);
  EXPECT_EQ(ParseGeneratedTopology("knn:3", "--topology").k, 3);
  EXPECT_EQ(ParseDroneNumbers("1, 3", "--informed"), (std::vector<int>{1, 3}));
}

// ---- The command line ----------------------------------------------------------------------

using testing::Formation;
using testing::MujocoTestxmlAccepts;
using testing::Outcome;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

class GenerateCliTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // No file anywhere under the folder: no output and no temporary file. (A folder the command
  // created for its output may remain: render makes --out's folder before checking flags.)
  bool Empty() const {
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      if (!entry.is_directory()) return false;
    }
    return true;
  }
  formation::testing::TempDir tmp_{"generate_test"};  // removed after each test
  const fs::path& dir_ = tmp_.path();
};

TEST_F(GenerateCliTest, WritesAFileThatMujocoAndRunTake) {
  const Outcome outcome = Formation(
      "generate --n 6 --shape v --topology bidirectional-ring "
      "--informed 1,4 --seed 3 --out " +
      Path("v6.xml"));
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  const Fleet fleet = LoadFleet(Path("v6.xml"));
  EXPECT_EQ(fleet.size(), 6);
  EXPECT_EQ(fleet.topology.informed, (std::vector<bool>{true, false, false, true, false, false}));
  std::string output;
  EXPECT_TRUE(MujocoTestxmlAccepts(dir_.string(), "v6.xml", &output)) << output;
  const Outcome run = Formation("run --duration 60 --model " + Path("v6.xml") + " --telemetry " +
                                Path("v6.csv") + " --summary " + Path("v6.json"));
  ASSERT_EQ(run.status, 0) << run.output;
  std::ifstream in(Path("v6.json"));
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_LE(summary["final"]["formation_error_m"].get<double>(), 0.1);
  // Nothing but the outputs (and the standard drone the fleet includes): no temporary file.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos);
    ++files;
  }
  EXPECT_EQ(files, 4);
  EXPECT_EQ(Read(Path("drone.xml")), Read(FORMATION_SOURCE_DIR "/models/drone.xml"));
}

// The fleet includes drone.xml: an identical one beside --out is kept, ...
TEST_F(GenerateCliTest, KeepsAnIdenticalStandardDroneBesideTheFleet) {
  fs::copy_file(FORMATION_SOURCE_DIR "/models/drone.xml", Path("drone.xml"));
  const Outcome outcome = Formation("generate --n 3 --out " + Path("three.xml"));
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_EQ(LoadFleet(Path("three.xml")).size(), 3);
}

// ... and a different one is refused, naming --out, with nothing written.
TEST_F(GenerateCliTest, RefusesAFolderWhoseDroneXmlDiffers) {
  const std::string foreign = "<mujoco model=\"someone else's drone\"/>\n";
  std::ofstream(Path("drone.xml")) << foreign;
  const Outcome outcome = Formation("generate --n 3 --out " + Path("three.xml"));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("--out"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("drone.xml"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(Path("three.xml")));
  EXPECT_EQ(Read(Path("drone.xml")), foreign);
}

// Twin of the mujoco-testxml check: a broken file is not accepted by it.
TEST_F(GenerateCliTest, MujocoTestxmlCheckRejectsABrokenFile) {
  std::ofstream(Path("broken.xml")) << "<mujoco><worldbody><geom size='x'/></worldbody></mujoco>";
  std::string output;
  EXPECT_FALSE(MujocoTestxmlAccepts(dir_.string(), "broken.xml", &output)) << output;
}

// The shipped generated fleets are exactly what the command recorded in each writes.
TEST_F(GenerateCliTest, GeneratedFleetsAreReproducedByTheirRecordedCommands) {
  for (const std::string name : {"ring20", "swarm100", "swarm500", "swarm100_failures"}) {
    const std::string shipped = Read(FORMATION_SOURCE_DIR "/models/" + name + ".xml");
    const std::regex recorded(
        "<text name=\"generator/command\" data=\"build/formation ([^\"]*) "
        "--out models/" +
        name + ".xml\"/>");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(shipped, match, recorded)) << name;
    const Outcome outcome = Formation(match[1].str() + " --out " + Path(name + ".xml"));
    ASSERT_EQ(outcome.status, 0) << outcome.output;
    std::string regenerated = Read(Path(name + ".xml"));
    const std::string out_flag = "--out " + Path(name + ".xml");
    regenerated.replace(regenerated.find(out_flag), out_flag.size(),
                        "--out models/" + name + ".xml");
    EXPECT_EQ(regenerated, shipped) << name;
    // models/README.md gives the same command.
    EXPECT_NE(Read(FORMATION_SOURCE_DIR "/models/README.md")
                  .find("build/formation " + match[1].str() + " --out models/" + name + ".xml"),
              std::string::npos)
        << name;
  }
}

TEST_F(GenerateCliTest, BadFlagsExitTwoNamingTheFlagAndLeaveNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--n 1", "--n"},
      {"--n 1001", "--n"},
      {"--n 99999999999999", "--n"},
      {"--n x", "--n"},
      {"", "--n"},  // missing
      {"--n 5 --shape hexagon", "--shape"},
      {"--n 5 --topology mesh", "--topology"},
      {"--n 5 --topology knn:0", "--topology"},
      {"--n 5 --topology knn:5", "--topology"},
      {"--n 5 --topology knn:x", "--topology"},
      {"--n 5 --informed 0", "--informed"},
      {"--n 5 --informed 6", "--informed"},
      {"--n 5 --informed 2,2", "--informed"},
      {"--n 5 --informed 1,x", "--informed"},
      {"--n 5 --radius -1", "--radius"},
      {"--n 5 --radius nan", "--radius"},
      {"--n 5 --radius inf", "--radius"},
      {"--n 5 --seed -1", "--seed"},
      {"--n 5 --chords 9", "--chords"},
      {"--n 5 --start 1", "--start"},
      {"--n 5 --gains 1,2,3", "--gains"},
      {"--n 5 --gains 1,nan,3,4", "--gains"},
      {"--n 5 --delay const:-1", "--delay"},
      {"--n 5 --delay sin2:x", "--delay"},
      {"--n 5 --no-such-flag 3", "--no-such-flag"},
  };
  for (const auto& [args, named] : cases) {
    const Outcome outcome = Formation("generate " + args + " --out " + Path("x.xml"));
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
    // One message, one line.
    EXPECT_EQ(std::count(outcome.output.begin(), outcome.output.end(), '\n'), 1)
        << args << ": " << outcome.output;
    EXPECT_TRUE(Empty()) << args;
  }
  const Outcome no_out = Formation("generate --n 5");
  EXPECT_EQ(no_out.status, 2) << no_out.output;
  EXPECT_NE(no_out.output.find("--out"), std::string::npos) << no_out.output;
}

// The largest fleet the generator takes is written and loads; one drone more is refused, and the
// message names the flag and the limit.
TEST_F(GenerateCliTest, AThousandDronesAreAcceptedAndOneMoreIsRefused) {
  const Outcome outcome =
      Formation("generate --n 1000 --topology knn:4 --radius 900 --spread 320 --out " +
                Path("polygon1000.xml"));
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  const Fleet fleet = LoadFleet(Path("polygon1000.xml"));
  EXPECT_EQ(fleet.size(), 1000);
  EXPECT_EQ(fleet.drones.back().name, "d1000");
  const Outcome refused =
      Formation("generate --n 1001 --topology knn:4 --radius 900 --spread 320 --out " +
                Path("polygon1001.xml"));
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("--n: expected between 2 and 1000 drones, got 1001"),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(Path("polygon1001.xml")));
}

// Twin: the same command with valid flags succeeds, so the cases above fail for their flag.
TEST_F(GenerateCliTest, TheBaseCommandOfTheBadCasesSucceeds) {
  const Outcome outcome = Formation("generate --n 5 --out " + Path("x.xml"));
  EXPECT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_TRUE(fs::exists(Path("x.xml")));
}

TEST_F(GenerateCliTest, UnwritableOutExitsTwoAndLeavesNothing) {
  std::ofstream(Path("plain_file")) << "x";
  const Outcome outcome = Formation("generate --n 5 --out " + Path("plain_file/fleet.xml"));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("--out"), std::string::npos) << outcome.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  fs::create_directories(dir_ / "locked");
  fs::permissions(dir_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {  // root writes anywhere
    const Outcome locked = Formation("generate --n 5 --out " + Path("locked/fleet.xml"));
    EXPECT_EQ(locked.status, 2) << locked.output;
    EXPECT_NE(locked.output.find("--out"), std::string::npos) << locked.output;
    EXPECT_TRUE(fs::is_empty(dir_ / "locked"));
  }
  fs::permissions(dir_ / "locked", fs::perms::owner_all);
}

// A fleet file that cannot be written leaves nothing behind: not the drone.xml that it would
// include, nor the folder made for it. The name is legal (245 bytes) but its temporary file's
// is not (more than 255), so the write fails after every check passed.
TEST_F(GenerateCliTest, AFailingFleetWriteLeavesNoDroneXmlBehind) {
  const std::string name = std::string(241, 'f') + ".xml";
  const Outcome outcome = Formation("generate --n 3 --out " + Path("new/" + name));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("--out"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(Path("new/drone.xml")));
  EXPECT_FALSE(fs::exists(Path("new")));
  EXPECT_TRUE(fs::is_empty(dir_));
}

// Twin: the same folder with a shorter name gets both files.
TEST_F(GenerateCliTest, AWritableFleetNameGetsTheFleetAndItsDroneXml) {
  const std::string name = std::string(200, 'f') + ".xml";
  const Outcome outcome = Formation("generate --n 3 --out " + Path("new/" + name));
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_EQ(LoadFleet(Path("new/" + name)).size(), 3);
  EXPECT_EQ(Read(Path("new/drone.xml")), Read(FORMATION_SOURCE_DIR "/models/drone.xml"));
}

// `run` on broken fleet files: exit 2, one message naming the file and what was expected.
TEST_F(GenerateCliTest, BrokenFleetFilesExitTwoNamingFileAndElement) {
  fs::copy_file(FORMATION_SOURCE_DIR "/models/drone.xml", Path("drone.xml"));  // it includes
  const std::string good = Read(kPentagon);
  const size_t key_begin = good.find("<keyframe>");
  const std::string keyframe = good.substr(key_begin, good.find("</keyframe>") + 11 - key_begin);
  struct Case {
    std::string from, to, expected;
  };
  const std::vector<Case> cases = {
      // MuJoCo's own message first: d3_torque's joint is gone.
      {"<joint name=\"d3_yaw\" class=\"yaw\"/>", "", "'d3_yaw' for actuator"},
      {"<motor name=\"d2_torque\" class=\"torque\" joint=\"d2_yaw\"/>", "",
       "actuator 'd2_torque' not found"},
      {"<general name=\"d4_thrust_rate\" class=\"thrust_rate\" site=\"d4_thrust\"/>",
       "<general name=\"d4_thrust_rate\" class=\"thrust_rate\" joint=\"d4_x\"/>",
       "actuator 'd4_thrust_rate': expected"},
      {"<text name=\"formation/informed\" data=\"d2 d5\"/>", "", "formation/informed"},
      {"data=\"d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3\"", "data=\"d1: d2; d2: d3; d3: d4\"",
       "drones d3, d4 cannot be reached"},
      {"data=\"d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3\"",
       "data=\"d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3 d3\"", "duplicate neighbour 'd3'"},
      {"data=\"d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3\"",
       "data=\"d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d5\"", "self-loop"},
      {"data=\"d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3\"",
       "data=\"d1: d2; d2: d3 d9; d3: d4; d4: d1; d5: d3\"", "unknown drone 'd9'"},
      {"size=\"10\" data=\"0.000000 30.000000", "size=\"9\" data=\"30.000000",
       "'formation/offsets': expected 10 numbers"},
      {"<numeric name=\"formation/gains\" size=\"4\" data=\"0.3269 1.191 2.325 0.9025\"/>",
       "<numeric name=\"formation/gains\" size=\"4\" data=\"1 3 -4 4\"/>", "formation/gains"},
      {"<text name=\"formation/delay\" data=\"sin2:0.15\"/>",
       "<text name=\"formation/delay\" data=\"const:-1\"/>", "formation/delay"},
      {"size=\"1\" data=\"0.5\"", "size=\"1\" data=\"1.5\"", "formation/delay_rate_bound"},
      {"<body name=\"d2\" pos=\"0 0 10\"", "<body name=\"d2\" pos=\"5 0 10\"",
       "body 'd2': expected pos=\"0 0 z\""},
      {"act=\"0 0 0 0 0\"", "act=\"0 0 0 0\"", "invalid act size"},           // MuJoCo's message
      {"<key name=\"initial\"", "<key name=\"initial\" time=\"x\"", "line"},  // with the line
      {keyframe, "", "no <keyframe>"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    std::ofstream(Path("fleet.xml")) << text;
    const Outcome outcome =
        Formation("run --duration 1 --model " + Path("fleet.xml") + " --telemetry " +
                  Path("o.csv") + " --summary " + Path("o.json"));
    EXPECT_EQ(outcome.status, 2) << c.to << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(Path("fleet.xml")), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find(c.expected), std::string::npos) << c.to << ": " << outcome.output;
    EXPECT_FALSE(fs::exists(Path("o.csv")));
    EXPECT_FALSE(fs::exists(Path("o.json")));
  }
  const Outcome unreadable = Formation("run --model " + Path("none.xml"));
  EXPECT_EQ(unreadable.status, 2);
  EXPECT_NE(unreadable.output.find(Path("none.xml")), std::string::npos) << unreadable.output;
}

// Twin: the untouched pentagon copy runs.
TEST_F(GenerateCliTest, TheUntouchedCopyRuns) {
  fs::copy_file(FORMATION_SOURCE_DIR "/models/drone.xml", Path("drone.xml"));  // it includes
  std::ofstream(Path("fleet.xml")) << Read(kPentagon);
  const Outcome outcome =
      Formation("run --duration 1 --model " + Path("fleet.xml") + " --telemetry " + Path("o.csv") +
                " --summary " + Path("o.json"));
  EXPECT_EQ(outcome.status, 0) << outcome.output;
}

TEST_F(GenerateCliTest, RunFlagsOutOfRangeExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--duration 0", "--duration"},        {"--duration -5", "--duration"},
      {"--duration 1e9", "--duration"},      {"--duration nan", "--duration"},
      {"--gains 1,2,3,4,5", "--gains"},      {"--gains 1,inf,3,4", "--gains"},
      {"--gains 1,-2,3,4", "--gains"},       {"--gains ,", "--gains"},
      {"--delay const:inf", "--delay"},      {"--delay const:-0.1", "--delay"},
      {"--delay random:0.1:0:1", "--delay"}, {"--delay random:0.1:1:-1", "--delay"},
      {"--delay wobble", "--delay"},         {"--telemetry-rate -1", "--telemetry-rate"},
  };
  for (const auto& [args, named] : cases) {
    const Outcome outcome =
        Formation("run " + args + " --telemetry " + Path("o.csv") + " --summary " + Path("o.json"));
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
    EXPECT_TRUE(Empty()) << args;
  }
}

// The render command's numbers are checked before anything is simulated or written.
TEST_F(GenerateCliTest, RenderFlagsOutOfRangeExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--fps 0", "--fps"},
      {"--fps -30", "--fps"},
      {"--fps 1e9", "--fps"},
      {"--fps x", "--fps"},
      {"--width 0", "--width"},
      {"--width 641", "--width"},
      {"--height -2", "--height"},
      {"--height 99999", "--height"},
      {"--width 100000", "offwidth"},  // larger than the model's offscreen buffer
      {"--duration 0", "--duration"},
      {"--duration -1", "--duration"},
      {"--duration 1e12", "--duration"},
  };
  for (const auto& [args, named] : cases) {
    const Outcome outcome =
        Formation("render --model models/ring20.xml " + args + " --out " + Path("v/x.mp4"));
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
    EXPECT_TRUE(Empty()) << args;
  }
}

}  // namespace
}  // namespace formation
