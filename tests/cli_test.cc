// The command line as a user meets it: exit statuses, messages, files left behind.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "subprocess.h"

namespace {

namespace fs = std::filesystem;

using formation::testing::Formation;
using formation::testing::Outcome;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cli_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Outputs(const std::string& stem) const {
    return " --telemetry " + Path(stem + ".csv") + " --summary " + Path(stem + ".json");
  }
  fs::path dir_;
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
  const std::array<std::pair<std::string, std::string>, 8> cases{{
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

}  // namespace
