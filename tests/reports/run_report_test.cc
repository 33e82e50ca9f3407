#include "reports/run_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/errors.h"
#include "support/fleet_xml.h"
#include "support/mujoco_guard.h"
#include "support/temp_dir.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class WriteRunOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fleet_ = FleetFromModel(CompileMjcfString(testing::FleetXml(), "pair.xml"), "pair.xml");
    options_.duration_s = 0.05;
    std::ofstream(tmp_ / "run.csv") << "an older run\n";
  }
  // Flies into a CSV writer at run.csv, then writes the outputs with the summary at `summary`.
  void FlyAndWrite(const std::string& summary) {
    TelemetryCsvWriter csv(tmp_ / "run.csv", "--telemetry");
    const RunSummary result = Simulate(fleet_, options_, csv);
    WriteRunOutputs(fleet_, options_, result, csv, summary);
  }
  testing::TempDir tmp_{"run_report_test"};
  Fleet fleet_;
  SimulationOptions options_;
};

// A summary that cannot be written (its name became a folder during the flight) leaves the
// older run.csv as it was, and no temporary file.
TEST_F(WriteRunOutputsTest, AFailedSummaryKeepsTheOlderTelemetry) {
  fs::create_directory(tmp_ / "summary.json");
  EXPECT_THROW(FlyAndWrite(tmp_ / "summary.json"), InputError);
  EXPECT_EQ(Read(tmp_ / "run.csv"), "an older run\n");
  EXPECT_TRUE(fs::is_empty(tmp_ / "summary.json"));
  EXPECT_EQ(tmp_.CountFiles(), 2);  // run.csv and the folder
}

// Twin: a writable summary replaces the older run with both outputs.
TEST_F(WriteRunOutputsTest, AWritableSummaryReplacesTheOlderRun) {
  FlyAndWrite(tmp_ / "summary.json");
  EXPECT_EQ(Read(tmp_ / "run.csv").rfind("t,tau,", 0), 0u);
  const nlohmann::json summary = nlohmann::json::parse(Read(tmp_ / "summary.json"));
  EXPECT_EQ(summary["drones"].size(), 2u);
  EXPECT_EQ(tmp_.CountFiles(), 2);
}

}  // namespace
}  // namespace formation
