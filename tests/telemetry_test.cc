#include "telemetry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "errors.h"
#include "temp_dir.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

class TelemetryTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  void Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
  }
  formation::testing::TempDir tmp_{"telemetry_test"};  // removed after each test
  const fs::path& dir_ = tmp_.path();
};

Telemetry Sample() {
  Telemetry t;
  t.drone_names = {"d1", "d2"};
  for (int k = 0; k < 3; ++k) {
    TelemetrySample s{k * 0.01, 0.1 * k, {}};
    s.drones.push_back({1.0 * k, 2, 0.5, 50, 0.01, -3, 0.25, 100.5});
    s.drones.push_back({-1.0 * k, 4, 0.7, 49, -0.02, 3, -0.25, -1e-7});
    t.samples.push_back(s);
  }
  return t;
}

TEST_F(TelemetryTest, HeaderNamesEveryDroneColumn) {
  WriteTelemetryCsv(Sample(), Path("run.csv"));
  std::ifstream in(Path("run.csv"));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "t,tau,d1_x,d1_y,d1_theta,d1_v,d1_omega,d1_F,d1_torque,d1_thrust_rate,"
            "d2_x,d2_y,d2_theta,d2_v,d2_omega,d2_F,d2_torque,d2_thrust_rate");
}

TEST_F(TelemetryTest, RoundTrips) {
  WriteTelemetryCsv(Sample(), Path("run.csv"));
  const Telemetry back = ReadTelemetryCsv(Path("run.csv"));
  EXPECT_EQ(back.drone_names, Sample().drone_names);
  ASSERT_EQ(back.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(back.samples[2].drones[1].x, -2.0);
  EXPECT_DOUBLE_EQ(back.samples[2].drones[1].thrust_rate, -1e-7);
  EXPECT_DOUBLE_EQ(back.samples[1].tau, 0.1);
}

TEST_F(TelemetryTest, WritesIntoAMissingFolder) {
  WriteTelemetryCsv(Sample(), Path("new/deeper/run.csv"));
  EXPECT_TRUE(fs::exists(Path("new/deeper/run.csv")));
}

TEST_F(TelemetryTest, UnwritablePathLeavesNoFile) {
  Write("file", "x");
  EXPECT_THROW(WriteTelemetryCsv(Sample(), Path("file/run.csv")), InputError);
  EXPECT_FALSE(fs::exists(Path("file/run.csv")));
}

TEST_F(TelemetryTest, MalformedFilesNameTheLine) {
  Write("bad_header.csv", "time,tau\n0,0\n");
  EXPECT_THROW(ReadTelemetryCsv(Path("bad_header.csv")), InputError);
  WriteTelemetryCsv(Sample(), Path("run.csv"));
  std::ifstream in(Path("run.csv"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  Write("short.csv", text + "0.03,0,1\n");
  try {
    ReadTelemetryCsv(Path("short.csv"));
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("line 5"), std::string::npos) << error.what();
  }
  EXPECT_THROW(ReadTelemetryCsv(Path("missing.csv")), InputError);
}

}  // namespace
}  // namespace formation
