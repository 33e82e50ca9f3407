// The command line as a user meets it: exit statuses, messages, files left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/fleet_xml.h"
#include "support/subprocess.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

using formation::testing::Formation;
using formation::testing::Outcome;
using formation::testing::Shell;

class CliTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Outputs(const std::string& stem) const {
    return " --telemetry " + Path(stem + ".csv") + " --summary " + Path(stem + ".json");
  }
  // Every file and folder under dir_, to show that a refused command left nothing behind.
  std::vector<std::string> Contents() const {
    std::vector<std::string> entries;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      entries.push_back(entry.path().string());
    }
    std::sort(entries.begin(), entries.end());
    return entries;
  }
  formation::testing::TempDir tmp_{"cli_test"};  // removed after each test
  const fs::path& dir_ = tmp_.path();
};

TEST_F(CliTest, RunConvergesAndWritesBothFiles) {
  const Outcome outcome = Formation("run --duration 60" + Outputs("ok"));
  EXPECT_EQ(outcome.status, 0) << outcome.output;
  std::ifstream in(Path("ok.json"));
  const nlohmann::json summary = nlohmann::json::parse(in);
  for (const char* key : {"model", "drones", "duration_s", "gains", "delay", "offsets",
                          "target_velocity", "final", "settle_time_s", "diverged"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  for (const char* key :
       {"formation_error_m", "velocity_error_mps", "heading_error_deg", "max_sideslip_mps"}) {
    EXPECT_TRUE(summary["final"].contains(key)) << key;
  }
  EXPECT_EQ(summary["delay"], "sin2:0.15");
  EXPECT_FALSE(summary["diverged"].get<bool>());
  EXPECT_TRUE(summary["converged"].get<bool>());
  EXPECT_LE(summary["final"]["formation_error_m"].get<double>(), 0.1);
}

TEST_F(CliTest, PapersGainsExitThreeWithSummary) {
  const Outcome outcome = Formation("run --gains 2,2,2.5,4" + Outputs("bad"));
  EXPECT_EQ(outcome.status, 3) << outcome.output;
  EXPECT_NE(outcome.output.find("diverged"), std::string::npos);
  std::ifstream in(Path("bad.json"));
  EXPECT_TRUE(nlohmann::json::parse(in)["diverged"].get<bool>());
  std::ifstream csv(Path("bad.csv"));
  const std::string text((std::istreambuf_iterator<char>(csv)), {});
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
}

// A diverged run is still filmed up to where it stopped, and exits 3 like `run`.
TEST_F(CliTest, RenderOfADivergedRunFilmsWhatFlewAndExitsThree) {
  const Outcome outcome = Formation(
      "render --gains 2,2,2.5,4 --fps 10 --width 160 --height 120 "
      "--out " +
      Path("bad.mp4"));
  EXPECT_EQ(outcome.status, 3) << outcome.output;
  ASSERT_TRUE(fs::exists(Path("bad.mp4"))) << outcome.output;
  EXPECT_TRUE(fs::exists(Path("summary.json")));
  std::ifstream in(Path("summary.json"));
  const double end_s = nlohmann::json::parse(in)["end_time_s"].get<double>();
  ASSERT_LT(end_s, 60.0);
  FILE* probe = popen(("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                       "stream=nb_read_frames -of csv=p=0 " +
                       Path("bad.mp4"))
                          .c_str(),
                      "r");
  int frames = 0;
  ASSERT_EQ(fscanf(probe, "%d", &frames), 1);
  pclose(probe);
  EXPECT_NEAR(frames, end_s * 10, 2.0);
}

TEST_F(CliTest, BadInputExitsTwoNamingTheFlag) {
  const std::array<std::pair<std::string, std::string>, 12> cases{{
      {"run --broadcast-rate 20 --loss bernoulli:1.5", "--loss: P must be in [0, 1]"},
      {"run --broadcast-rate 300", "--broadcast-rate: expected a rate whose period"},
      {"run --loss bernoulli:0.1", "--loss: needs packets"},
      {"run --broadcast-rate 20 --jitter uniform:-1:0", "--jitter: LO must be >= 0"},
      {"run --gains 1,2,3", "--gains"},
      {"run --gains 1,nan,3,4", "--gains"},
      {"run --delay sin2:x", "--delay"},
      {"run --duration 0", "--duration"},
      {"run --duration abc", "--duration"},
      {"run --telemetry-rate 7", "--telemetry-rate"},
      {"run --no-such-flag", "--no-such-flag"},
      {"run --model /no/such.xml", "/no/such.xml"},
  }};
  for (const auto& [args, named] : cases) {
    const Outcome outcome = Formation(args + Outputs("x"));
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
    EXPECT_FALSE(fs::exists(Path("x.csv"))) << args;
    EXPECT_FALSE(fs::exists(Path("x.json"))) << args;
  }
}

// Issue 24: bad schedules exit 2 naming the entry and leave nothing, for run, render and analyze;
// a schedule that cuts a drone off is refused by analyze (exit 2) and reported by run.
TEST_F(CliTest, BadEventsExitTwoNamingTheEntry) {
  const std::pair<std::string, std::string> cases[] = {
      {"--events '20 fail d9'", "--events: entry '20 fail d9': unknown drone 'd9'"},
      {"--events '90 fail d3' --duration 60", "entry '90 fail d3': at 90 s, after the flight's end"},
      {"--events '20 join d3'", "entry '20 join d3': drone 'd3' is not a reserve"},
      {"--events '20 land d3'", "entry '20 land d3': unknown action 'land'"},
  };
  for (const auto& [args, named] : cases) {
    for (const std::string& command : {std::string("run"), "render --out " + Path("x.mp4")}) {
      const Outcome outcome = Formation(command + " " + args + Outputs("x"));
      EXPECT_EQ(outcome.status, 2) << command << args << ": " << outcome.output;
      EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
    }
    EXPECT_TRUE(Contents().empty()) << args;
  }
  const Outcome analyze = Formation("analyze --bounds exact --events '20 fail d9'");
  EXPECT_EQ(analyze.status, 2) << analyze.output;
  EXPECT_NE(analyze.output.find("entry '20 fail d9'"), std::string::npos) << analyze.output;
}

TEST_F(CliTest, ACutOffScheduleIsRefusedByAnalyzeAndReportedByRun) {
  const std::string cut = " --events '20 link_down d2->d1'";
  const Outcome analyze = Formation("analyze --bounds exact" + cut);
  EXPECT_EQ(analyze.status, 2) << analyze.output;
  EXPECT_NE(analyze.output.find("refused: '20 link_down d2->d1' at 20 s cuts d1 d3 d4 off"),
            std::string::npos)
      << analyze.output;
  const Outcome run = Formation("run --duration 30" + cut + Outputs("cut"));
  EXPECT_NE(run.output.find("CUT OFF"), std::string::npos) << run.output;
  std::ifstream in(Path("cut.json"));
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary["cut_off"].get<bool>());
  // Its twin: the same link down for 5 s is analysed (its last mode is the pentagon's).
  const Outcome brief = Formation("analyze --bounds exact --events '20 link_down d3->d2 5'");
  EXPECT_EQ(brief.status, 0) << brief.output;
  EXPECT_NE(brief.output.find("schedule verdict: "), std::string::npos) << brief.output;
}

// Issue 12: the network flags override the fleet's fields, and the summary reports the packets.
TEST_F(CliTest, NetworkFlagsOverrideTheModel) {
  const Outcome lossy = Formation(
      "run --duration 2 --broadcast-rate 50 --loss bernoulli:0.5:1 --jitter uniform:0:0.005" +
      Outputs("lossy"));
  ASSERT_EQ(lossy.status, 0) << lossy.output;
  std::ifstream in(Path("lossy.json"));
  const nlohmann::json network = nlohmann::json::parse(in)["network"];
  EXPECT_EQ(network["broadcast_rate_hz"], 50.0);
  EXPECT_EQ(network["loss"], "bernoulli:0.5:1");
  EXPECT_EQ(network["packets_sent"], 6 * 100);
  EXPECT_GT(network["packets_lost"].get<int>(), 0);
  // 0.15 s (sin2:0.15 peak) + 5 ms + (1 + 1) / 50: the worst-case age bound.
  EXPECT_LE(network["max_age_s"].get<double>(), 0.15 + 0.005 + 2.0 / 50 + 1e-9);
  // The twin: --broadcast-rate 0 turns the shipped lossy fleet back to continuous reading.
  const Outcome continuous =
      Formation("run --duration 1 --model models/pentagon5_lossy.xml --broadcast-rate 0" +
                Outputs("continuous"));
  ASSERT_EQ(continuous.status, 0) << continuous.output;
  std::ifstream in2(Path("continuous.json"));
  EXPECT_FALSE(nlohmann::json::parse(in2).contains("network"));
}

// Bad video flags are refused before anything is flown or made: not even the missing folder of
// --out is created. (RenderTest.DemoVideoDecodesToTheExpectedFrames shows a good render does.)
TEST_F(CliTest, BadVideoFlagsExitTwoAndCreateNoFolder) {
  const std::array<std::pair<std::string, std::string>, 4> cases{{
      {"--width 1281", "--width/--height"},
      {"--height 0", "--width/--height"},
      {"--fps 0", "--fps"},
      {"--width 4000 --height 2000", "offwidth"},
  }};
  for (const auto& [args, named] : cases) {
    const Outcome outcome = Formation("render " + args + " --out " + Path("new/a.mp4"));
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
    EXPECT_FALSE(fs::exists(Path("new"))) << args;
  }
}

TEST_F(CliTest, UnwritableOutputExitsTwoAndLeavesNothing) {
  std::ofstream(Path("plain_file")) << "x";
  const Outcome outcome = Formation("run --duration 1 --telemetry " + Path("ok.csv") +
                                    " --summary " + Path("plain_file/summary.json"));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("--summary"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(Path("ok.csv")));
}

// Outputs that cannot be written are refused before any work (no flight, no render, no
// Ipopt): exit 2, the flag named, and nothing created, not even a telemetry file or a folder.
TEST_F(CliTest, OutputsThatCannotBeWrittenExitTwoBeforeTheWork) {
  fs::create_directories(dir_ / "folder");
  std::ofstream(Path("plain_file")) << "x";
  ASSERT_EQ(::mkfifo(Path("fifo").c_str(), 0600), 0);
  const std::string good = " --telemetry " + Path("new/t.csv") + " --summary " + Path("new/s.json");
  const std::vector<std::pair<std::string, std::string>> cases = {
      // A folder given as the summary (the issue's `--summary /tmp`).
      {"run --telemetry " + Path("new/t.csv") + " --summary " + Path("folder"), "--summary"},
      {"run --telemetry " + Path("folder") + " --summary " + Path("new/s.json"), "--telemetry"},
      {"run --telemetry " + Path("new/t.csv") + " --summary " + Path("new/"), "--summary"},
      // Not a regular file (a FIFO here; never a device such as /dev/null, which a binary
      // without the check would replace by renaming its output over it).
      {"run --telemetry " + Path("fifo") + " --summary " + Path("new/s.json"), "--telemetry"},
      // One path for two outputs, also when spelled differently.
      {"run --telemetry " + Path("new/x") + " --summary " + Path("new/x"), "--summary"},
      {"run --telemetry " + Path("new/x") + " --summary " + Path("new/../new/./x"), "--summary"},
      {"render --fps 10 --width 160 --height 120 --out " + Path("new/v.mp4") + " --telemetry " +
           Path("new/v.mp4"),
       "--telemetry"},
      {"render --fps 10 --width 160 --height 120 --out " + Path("new/v.mp4") + " --summary " +
           Path("new/run.csv"),
       "--summary"},
      {"render --out " + Path("folder") + good, "--out"},
      {"render --out " + Path("plain_file/v.mp4") + good, "--out"},
      {"generate --n 5 --out " + Path("folder"), "--out"},
      {"plot --telemetry " + Path("new/t.csv") + " --out-dir " + Path("plain_file"), "--out-dir"},
      {"design --write-model " + Path("folder"), "--write-model"},
  };
  const std::vector<std::string> before = Contents();
  for (const auto& [args, named] : cases) {
    const Outcome outcome = Formation(args);
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named + " '"), std::string::npos)
        << args << ": " << outcome.output;
    EXPECT_EQ(outcome.output.find("Success"), std::string::npos) << args << ": " << outcome.output;
    EXPECT_EQ(std::count(outcome.output.begin(), outcome.output.end(), '\n'), 1)
        << args << ": " << outcome.output;
    EXPECT_EQ(Contents(), before) << args;
  }
}

// Twin: the same outputs in writable places are written (the folder `new` is created then).
TEST_F(CliTest, TheSameOutputsInWritablePlacesAreWritten) {
  const Outcome outcome = Formation("run --duration 1 --telemetry " + Path("new/t.csv") +
                                    " --summary " + Path("new/s.json"));
  EXPECT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_TRUE(fs::is_regular_file(Path("new/t.csv")));
  EXPECT_TRUE(fs::is_regular_file(Path("new/s.json")));
}

// The encoder writes MP4 whatever the name: any other extension is refused before the flight.
TEST_F(CliTest, RenderRefusesAVideoNameThatIsNotMp4) {
  for (const std::string name : {"x.avi", "x.mkv", "x", "x.mp4.partial"}) {
    const Outcome outcome =
        Formation("render --width 160 --height 120 --out " + Path("new/" + name));
    EXPECT_EQ(outcome.status, 2) << name << ": " << outcome.output;
    EXPECT_NE(outcome.output.find("--out '"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find(".mp4"), std::string::npos) << outcome.output;
    EXPECT_FALSE(fs::exists(Path("new"))) << name;
  }
}

// The default --model is the shipped pentagon from any working directory, and a shipped fleet
// can be named as in the README; a missing one says where it was looked for.
TEST_F(CliTest, ShippedModelsAreFoundOutsideTheRepository) {
  const std::string in_dir = "cd " + dir_.string() + " && " FORMATION_BINARY_DIR "/formation ";
  const Outcome outcome = Shell(in_dir + "run --duration 1 --telemetry t.csv --summary s.json");
  ASSERT_EQ(outcome.status, 0) << outcome.output;
  std::ifstream in(Path("s.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["model"].get<std::string>(),
            FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  const Outcome ring = Shell(
      in_dir + "run --model models/ring20.xml --duration 1 --telemetry r.csv --summary r.json");
  EXPECT_EQ(ring.status, 0) << ring.output;
  const Outcome missing = Shell(in_dir + "run --model models/nope.xml --duration 1");
  EXPECT_EQ(missing.status, 2) << missing.output;
  for (const std::string& part : {std::string("--model 'models/nope.xml'"), dir_.string(),
                                  std::string(FORMATION_SOURCE_DIR "/models")}) {
    EXPECT_NE(missing.output.find(part), std::string::npos) << part << ": " << missing.output;
  }
  // A fleet file in the working directory comes first.
  fs::create_directories(dir_ / "models");
  fs::copy_file(FORMATION_SOURCE_DIR "/models/line4.xml", dir_ / "models/pentagon5.xml");
  const Outcome local = Shell(in_dir + "run --duration 1 --telemetry t.csv --summary s.json");
  EXPECT_EQ(local.status, 0) << local.output;
  std::ifstream local_in(Path("s.json"));
  EXPECT_EQ(nlohmann::json::parse(local_in)["model"].get<std::string>(), "models/pentagon5.xml");
}

// A delay longer than the flight needs none of its past (it ended in std::bad_alloc, exit 1);
// a history that cannot fit in memory is refused before the flight, naming --delay.
TEST_F(CliTest, HugeDelayFliesOrExitsTwoNamingTheFlag) {
  const Outcome flies = Formation("run --delay const:1e9 --duration 1" + Outputs("long"));
  EXPECT_EQ(flies.status, 0) << flies.output;
  EXPECT_TRUE(fs::exists(Path("long.csv")));
  const std::vector<std::string> before = Contents();
  // Into folders that do not exist yet: the refusal must not leave them behind either.
  const Outcome refused =
      Formation("run --delay const:1e9 --duration 86400" + Outputs("new/deeper/huge"));
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("--delay"), std::string::npos) << refused.output;
  EXPECT_EQ(refused.output.find("internal error"), std::string::npos) << refused.output;
  EXPECT_EQ(Contents(), before) << "only long.csv and long.json";
}

// MuJoCo's warnings are errors: a pair whose grip blows up MuJoCo's acceleration (bad qacc,
// after which MuJoCo resets its state) stops with exit 3 and the reason in the summary; the
// warning goes to stderr, not into a MUJOCO_LOG.TXT in the working directory.
std::string GripFleetXml(const std::string& damping) {
  formation::testing::FleetXmlParts parts;
  parts.custom +=
      R"(<numeric name="formation/sideslip_damping" size="1" data=")" + damping + R"("/>)";
  parts.keyframe = R"(<key name="initial" qpos="0 1 0 0 -1 0" qvel="20 3 0 21 0 0"/>)";
  return formation::testing::FleetXml(parts);
}

TEST_F(CliTest, MujocoWarningExitsThreeWithTheReason) {
  std::ofstream(Path("stiff.xml")) << GripFleetXml("1e12");
  const Outcome outcome = formation::testing::Shell(
      "cd " + dir_.string() +
      " && " FORMATION_BINARY_DIR "/formation run --model stiff.xml --duration 5" +
      Outputs("stiff"));
  EXPECT_EQ(outcome.status, 3) << outcome.output;
  EXPECT_NE(outcome.output.find("MuJoCo"), std::string::npos) << outcome.output;
  std::ifstream in(Path("stiff.json"));
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary["diverged"].get<bool>());
  EXPECT_NE(summary["divergence_reason"].get<std::string>().find("MuJoCo"), std::string::npos);
  EXPECT_LT(summary["end_time_s"].get<double>(), 5.0);
  EXPECT_FALSE(fs::exists(Path("MUJOCO_LOG.TXT")));
}

// Twin: the same pair with the default grip flies the whole run.
TEST_F(CliTest, OrdinaryGripExitsZero) {
  std::ofstream(Path("grip.xml")) << GripFleetXml("400");
  const Outcome outcome = formation::testing::Shell(
      "cd " + dir_.string() +
      " && " FORMATION_BINARY_DIR "/formation run --model grip.xml --duration 5" + Outputs("grip"));
  EXPECT_EQ(outcome.status, 0) << outcome.output;
  EXPECT_EQ(outcome.output.find("MuJoCo"), std::string::npos) << outcome.output;
}

// A pair that starts 5 m from its slots with a divergence threshold of 1 m: its flight stops at
// once, before render has two telemetry rows to film.
TEST_F(CliTest, RenderOfAFlightTooShortToFilmExitsTwoAndLeavesNoOutputs) {
  formation::testing::FleetXmlParts parts;
  parts.custom += R"(<numeric name="formation/divergence_error" size="1" data="1"/>)";
  std::ofstream(Path("short.xml")) << formation::testing::FleetXml(parts);
  const std::vector<std::string> before = Contents();
  const Outcome outcome =
      Formation("render --model " + Path("short.xml") +
                " --fps 10 --width 160 --height 120 --out " + Path("video/v.mp4"));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("telemetry: "), std::string::npos) << outcome.output;
  // Neither run.csv nor summary.json nor the video, nor their folder.
  EXPECT_EQ(Contents(), before) << outcome.output;
  // The twin: `run` flies the same fleet and writes both (exit 3, diverged).
  const Outcome run = Formation("run --model " + Path("short.xml") + Outputs("short"));
  EXPECT_EQ(run.status, 3) << run.output;
  EXPECT_TRUE(fs::exists(Path("short.csv")) && fs::exists(Path("short.json")));
}

// The pentagon with `fields` in place of its formation/delay, in the test's folder (beside a copy
// of drone.xml, which it includes).
std::string PentagonWith(const fs::path& dir, const std::string& name, const std::string& fields) {
  std::ifstream in(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), {});
  const std::string delay = R"(<text name="formation/delay" data="sin2:0.15"/>)";
  const size_t at = xml.find(delay);
  EXPECT_NE(at, std::string::npos);
  xml.replace(at, delay.size(), fields);
  fs::copy_file(FORMATION_SOURCE_DIR "/models/drone.xml", dir / "drone.xml",
                fs::copy_options::skip_existing);
  std::ofstream(dir / name) << xml;
  return (dir / name).string();
}

nlohmann::json AnalyzeJson(const std::string& args) {
  const Outcome outcome = Formation("analyze --json --bounds smallgain,exact " + args, false);
  EXPECT_EQ(outcome.status, 0) << args << ": " << outcome.output;
  return nlohmann::json::parse(outcome.output, nullptr, false);
}

// What a verdict rests on: the verdict, the law, and for a network its ages and certificate.
void ExpectSameVerdict(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"verdict", "delay", "gains", "status"}) EXPECT_EQ(a[key], b[key]) << key;
  for (const char* key : {"exact_margin_s", "smallgain_tmax_s"}) {
    EXPECT_NEAR(a[key].get<double>(), b[key].get<double>(), 1e-9 * b[key].get<double>()) << key;
  }
  ASSERT_EQ(a.contains("network"), b.contains("network"));
  if (!b.contains("network")) return;
  const nlohmann::json &x = a["network"], &y = b["network"];
  for (const char* key : {"certificate", "channels", "self_terms", "broadcast_rate_hz", "loss",
                          "jitter", "link_laws", "exceedance_per_link_hour"}) {
    EXPECT_EQ(x.value(key, nlohmann::json()), y.value(key, nlohmann::json())) << key;
  }
  for (const char* key : {"worst_case_age_s", "certified_per_link_s", "age_margin"}) {
    EXPECT_NEAR(x[key].get<double>(), y[key].get<double>(), 1e-9 * y[key].get<double>()) << key;
  }
}

// Issue 22: analyze takes the scenario's flags and judges that scenario: a network (and a delay
// law) given by flags gets the verdict of the same network written in the fleet file.
TEST_F(CliTest, AnalyzeJudgesTheNetworkOfTheFlagsAsTheSameNetworkInTheFile) {
  const std::string in_file = PentagonWith(dir_, "net.xml", R"(
    <text name="formation/delay" data="const:0.01"/>
    <numeric name="formation/broadcast_rate" size="1" data="50"/>
    <text name="formation/loss" data="bernoulli:0.2:1"/>
    <text name="formation/jitter" data="uniform:0:0.01"/>
    <text name="formation/links" data="d5->d2 latency=const:0.05 loss=none"/>)");
  const std::string network =
      "--delay const:0.01 --broadcast-rate 50 --loss bernoulli:0.2:1 --jitter uniform:0:0.01 "
      "--links 'd5->d2 latency=const:0.05 loss=none'";
  const nlohmann::json file = AnalyzeJson("--model " + in_file);
  const nlohmann::json flags = AnalyzeJson("--model models/pentagon5.xml " + network);
  ASSERT_TRUE(file.contains("network")) << file.dump(2);
  EXPECT_EQ(file["verdict"], "certified_network") << file.dump(2);
  // d5 -> d2, the slowest link: 0.05 s latency + 0.01 s jitter + (0 + 1) / 50 s without loss.
  EXPECT_NEAR(file["network"]["worst_case_age_s"].get<double>(), 0.08, 1e-12);
  ExpectSameVerdict(flags, file);
  // The twin: a slower broadcast by flags is a different network, with a larger age and another
  // verdict (the other links' 0.01 + 0.01 + 2 / 10 s is past the per-link certificate).
  const nlohmann::json slow = AnalyzeJson("--model " + in_file + " --broadcast-rate 10");
  EXPECT_NEAR(slow["network"]["worst_case_age_s"].get<double>(), 0.22, 1e-12);
  EXPECT_EQ(slow["verdict"], "not_certified") << slow.dump(2);
  // And --broadcast-rate 0 reads continuously: the verdict is the delay law's again.
  const nlohmann::json continuous = AnalyzeJson("--model " + in_file + " --broadcast-rate 0");
  EXPECT_FALSE(continuous.contains("network"));
  EXPECT_EQ(continuous["verdict"], "certified_smallgain") << continuous.dump(2);
}

// The same for a delay law given by --delay, and its twin: a delay past the exact margin.
TEST_F(CliTest, AnalyzeJudgesTheDelayOfTheFlagsAsTheSameDelayInTheFile) {
  const std::string in_file =
      PentagonWith(dir_, "const.xml", R"(<text name="formation/delay" data="const:0.3"/>)");
  const nlohmann::json file = AnalyzeJson("--model " + in_file);
  const nlohmann::json flags = AnalyzeJson("--model models/pentagon5.xml --delay const:0.3");
  EXPECT_EQ(file["verdict"], "certified_smallgain") << file.dump(2);
  ExpectSameVerdict(flags, file);
  const nlohmann::json late = AnalyzeJson("--model models/pentagon5.xml --delay const:0.5");
  EXPECT_EQ(late["delay"], "const:0.5");
  EXPECT_EQ(late["verdict"], "not_certified") << late.dump(2);
  // The table says which law it judged.
  const Outcome table = Formation("analyze --bounds smallgain --delay const:0.3");
  EXPECT_NE(table.output.find("verdict for the delay const:0.3: certified_smallgain"),
            std::string::npos)
      << table.output;
}

// Bad scenario flags exit 2 naming the flag, as in run; analyze has no duration.
TEST_F(CliTest, AnalyzeRefusesBadScenarioFlagsByName) {
  const std::array<std::pair<std::string, std::string>, 6> cases{{
      {"--loss bernoulli:0.1", "--loss: needs packets"},
      {"--broadcast-rate 20 --loss bernoulli:1.5", "--loss: P must be in [0, 1]"},
      {"--broadcast-rate 300", "--broadcast-rate: expected a rate whose period"},
      {"--broadcast-rate 20 --links 'd4->d2 loss=none'", "--links: entry 'd4->d2 loss=none'"},
      {"--delay sin2:x", "--delay"},
      {"--duration 10", "--duration"},
  }};
  for (const auto& [args, named] : cases) {
    const Outcome outcome = Formation("analyze --bounds smallgain " + args);
    EXPECT_EQ(outcome.status, 2) << args << ": " << outcome.output;
    EXPECT_NE(outcome.output.find(named), std::string::npos) << args << ": " << outcome.output;
  }
  const Outcome system = Formation("analyze --system x.json --delay const:0.1");
  EXPECT_EQ(system.status, 2) << system.output;
  EXPECT_NE(system.output.find("--delay: does not apply with --system"), std::string::npos)
      << system.output;
}

}  // namespace
