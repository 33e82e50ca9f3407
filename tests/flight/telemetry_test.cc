#include "flight/telemetry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/errors.h"
#include "support/temp_dir.h"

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
    TelemetrySample s;
    s.t = k * 0.01;
    s.tau = 0.1 * k;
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
            "d2_x,d2_y,d2_theta,d2_v,d2_omega,d2_F,d2_torque,d2_thrust_rate,min_clearance");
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

// A fleet over packets: the same samples with each drone's age of information and losses.
Telemetry PacketSample() {
  Telemetry t = Sample();
  t.packets = true;
  for (int k = 0; k < 3; ++k) {
    t.samples[k].network = {{0.01 + 0.05 * k, k}, {0.125, 2 * k + 1}};
  }
  return t;
}

std::string FirstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST_F(TelemetryTest, PacketsAddTheAgeColumnsAfterEveryDrone) {
  WriteTelemetryCsv(PacketSample(), Path("run.csv"));
  EXPECT_EQ(FirstLine(Path("run.csv")),
            "t,tau,d1_x,d1_y,d1_theta,d1_v,d1_omega,d1_F,d1_torque,d1_thrust_rate,"
            "d2_x,d2_y,d2_theta,d2_v,d2_omega,d2_F,d2_torque,d2_thrust_rate,"
            "d1_aoi,d1_lost,d2_aoi,d2_lost,min_clearance");
  const Telemetry back = ReadTelemetryCsv(Path("run.csv"));
  EXPECT_TRUE(back.packets);
  ASSERT_EQ(back.samples.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(back.samples[k].network.size(), 2u);
    EXPECT_DOUBLE_EQ(back.samples[k].network[0].aoi, 0.01 + 0.05 * k);
    EXPECT_EQ(back.samples[k].network[0].lost, k);
    EXPECT_DOUBLE_EQ(back.samples[k].network[1].aoi, 0.125);
    EXPECT_EQ(back.samples[k].network[1].lost, 2 * k + 1);
  }
  EXPECT_DOUBLE_EQ(back.samples[2].drones[1].thrust_rate, -1e-7);
}

TEST_F(TelemetryTest, ContinuousReadingHasNoAgeColumns) {
  // The twin: without packets the file is today's, and reads back without network samples.
  WriteTelemetryCsv(Sample(), Path("run.csv"));
  EXPECT_EQ(FirstLine(Path("run.csv")).find("aoi"), std::string::npos);
  const Telemetry back = ReadTelemetryCsv(Path("run.csv"));
  EXPECT_FALSE(back.packets);
  for (const TelemetrySample& s : back.samples) EXPECT_TRUE(s.network.empty());
}

// The header of PacketSample with its age columns replaced by `tail`.
std::string PacketHeader(const std::string& tail) {
  return "t,tau,d1_x,d1_y,d1_theta,d1_v,d1_omega,d1_F,d1_torque,d1_thrust_rate,"
         "d2_x,d2_y,d2_theta,d2_v,d2_omega,d2_F,d2_torque,d2_thrust_rate" +
         tail + "\n";
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadTelemetryCsv(path);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST_F(TelemetryTest, MalformedAgeColumnsAreRefusedNamingTheColumn) {
  const std::string row = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
  Write("renamed.csv", PacketHeader(",d1_aoi,d1_lost,d2_age,d2_lost") + row + ",0,0,0,0\n");
  EXPECT_NE(ErrorOf(Path("renamed.csv")).find("line 1: expected column 'd2_aoi', got 'd2_age'"),
            std::string::npos)
      << ErrorOf(Path("renamed.csv"));
  Write("half.csv", PacketHeader(",d1_aoi,d1_lost") + row + ",0,0\n");
  EXPECT_NE(ErrorOf(Path("half.csv")).find("N_aoi,N_lost for each drone"), std::string::npos)
      << ErrorOf(Path("half.csv"));
  const std::string header = PacketHeader(",d1_aoi,d1_lost,d2_aoi,d2_lost");
  Write("negative.csv", header + row + ",0.01,0,-0.5,0\n");
  EXPECT_NE(ErrorOf(Path("negative.csv")).find("line 2: column d2_aoi: expected an age"),
            std::string::npos)
      << ErrorOf(Path("negative.csv"));
  Write("fraction.csv", header + row + ",0.01,1.5,0.01,0\n");
  EXPECT_NE(ErrorOf(Path("fraction.csv")).find("line 2: column d1_lost: expected a whole number"),
            std::string::npos)
      << ErrorOf(Path("fraction.csv"));
  // The twin: the same header and a well-formed row read.
  Write("good.csv", header + row + ",0.01,1,0.01,0\n");
  EXPECT_EQ(ErrorOf(Path("good.csv")), "");
}

// The viewer's flights record the force that pushed each drone, after the age columns.
TEST_F(TelemetryTest, PushesAddTheForceColumnsAfterTheAgesAndRoundTrip) {
  Telemetry t = PacketSample();
  t.pushes = true;
  for (int k = 0; k < 3; ++k) t.samples[k].push = {{0, 0}, {-12.5 * k, 3e-3}};
  WriteTelemetryCsv(t, Path("run.csv"));
  EXPECT_EQ(FirstLine(Path("run.csv")),
            "t,tau,d1_x,d1_y,d1_theta,d1_v,d1_omega,d1_F,d1_torque,d1_thrust_rate,"
            "d2_x,d2_y,d2_theta,d2_v,d2_omega,d2_F,d2_torque,d2_thrust_rate,"
            "d1_aoi,d1_lost,d2_aoi,d2_lost,d1_push_x,d1_push_y,d2_push_x,d2_push_y,min_clearance");
  const Telemetry back = ReadTelemetryCsv(Path("run.csv"));
  EXPECT_TRUE(back.packets);
  EXPECT_TRUE(back.pushes);
  ASSERT_EQ(back.samples.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(back.samples[k].push.size(), 2u);
    EXPECT_EQ(back.samples[k].push[1].fx, -12.5 * k);
    EXPECT_EQ(back.samples[k].push[1].fy, 3e-3);
    EXPECT_EQ(back.samples[k].network[1].lost, 2 * k + 1);  // the ages are where they were
  }
  // Without packets the force columns follow the drones'.
  t.packets = false;
  for (TelemetrySample& s : t.samples) s.network.clear();
  WriteTelemetryCsv(t, Path("continuous.csv"));
  const Telemetry continuous = ReadTelemetryCsv(Path("continuous.csv"));
  EXPECT_FALSE(continuous.packets);
  EXPECT_TRUE(continuous.pushes);
  EXPECT_EQ(continuous.samples[2].push[1].fx, -25);
  // Five drones: the force columns are as many as a drone's would be, and are not taken for one.
  Telemetry five;
  five.pushes = true;
  for (int i = 1; i <= 5; ++i) five.drone_names.push_back("d" + std::to_string(i));
  TelemetrySample row;
  row.drones.resize(5);
  row.push.assign(5, {});
  row.push[4] = {7, -8};
  five.samples = {row, row};
  WriteTelemetryCsv(five, Path("five.csv"));
  const Telemetry five_back = ReadTelemetryCsv(Path("five.csv"));
  EXPECT_EQ(five_back.drone_names.size(), 5u);
  EXPECT_EQ(five_back.samples[1].push[4].fy, -8);
  // With the events' statuses too: the forces come first, the statuses just before the clearance.
  t.statuses = true;
  for (TelemetrySample& s : t.samples) s.status = {0, 1};
  WriteTelemetryCsv(t, Path("statuses.csv"));
  EXPECT_EQ(
      FirstLine(Path("statuses.csv")).substr(FirstLine(Path("statuses.csv")).find("d1_push_x")),
      "d1_push_x,d1_push_y,d2_push_x,d2_push_y,d1_status,d2_status,min_clearance");
  const Telemetry both = ReadTelemetryCsv(Path("statuses.csv"));
  EXPECT_TRUE(both.pushes && both.statuses);
  EXPECT_EQ(both.samples[2].push[1].fx, -25);
  EXPECT_EQ(both.samples[2].status[1], 1);
  // The twin: a flight that does not record pushes has no such columns.
  WriteTelemetryCsv(Sample(), Path("plain.csv"));
  EXPECT_EQ(FirstLine(Path("plain.csv")).find("push"), std::string::npos);
  EXPECT_FALSE(ReadTelemetryCsv(Path("plain.csv")).pushes);
}

TEST_F(TelemetryTest, MalformedForceColumnsAreRefusedNamingTheColumn) {
  const std::string row = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
  Write("renamed.csv",
        PacketHeader(",d1_push_x,d1_push_y,d2_push_x,d2_pull_y") + row + ",0,0,0,0\n");
  EXPECT_NE(ErrorOf(Path("renamed.csv")).find("expected column 'd2_push_y', got 'd2_pull_y'"),
            std::string::npos)
      << ErrorOf(Path("renamed.csv"));
  Write("half.csv", PacketHeader(",d1_push_x,d1_push_y") + row + ",0,0\n");
  EXPECT_NE(ErrorOf(Path("half.csv")).find("N_push_x,N_push_y for each drone"), std::string::npos)
      << ErrorOf(Path("half.csv"));
  // The twin: the same header, well formed, reads.
  Write("good.csv", PacketHeader(",d1_push_x,d1_push_y,d2_push_x,d2_push_y") + row + ",0,0,1,0\n");
  EXPECT_EQ(ErrorOf(Path("good.csv")), "");
}

TEST_F(TelemetryTest, TheClearanceColumnRoundTripsAndOldFilesStillRead) {
  Telemetry t = Sample();
  for (size_t k = 0; k < t.samples.size(); ++k) t.samples[k].min_clearance = 1.5 - k;
  WriteTelemetryCsv(t, Path("run.csv"));
  const Telemetry back = ReadTelemetryCsv(Path("run.csv"));
  for (size_t k = 0; k < t.samples.size(); ++k) {
    EXPECT_EQ(back.samples[k].min_clearance, 1.5 - k);
  }
  // A file written before the column: the same rows, the clearance unknown.
  const std::string row = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0";
  Write("old.csv", PacketHeader("") + row + "\n");
  const Telemetry old = ReadTelemetryCsv(Path("old.csv"));
  ASSERT_EQ(old.samples.size(), 1u);
  EXPECT_TRUE(std::isnan(old.samples[0].min_clearance));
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
