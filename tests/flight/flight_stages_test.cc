// The flight's stages one at a time (flight/flight_loop.h): each against its header's contract,
// on the inline pair of fleet_xml.h.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flight/communicate.h"
#include "flight/frame.h"
#include "flight/health_monitors.h"
#include "flight/physics.h"
#include "flight/record.h"
#include "flight/sense.h"
#include "flight/telemetry.h"
#include "network/network.h"
#include "support/fleet_xml.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

Fleet Pair() { return FleetFromModel(CompileMjcfString(testing::FleetXml(), "pair"), "pair"); }

// A frame whose drone i is published at x = 100 i + k at step k (t_k = k dt).
void PublishStep(FlightFrame& frame, long k, double dt) {
  frame.step = k;
  frame.t = k * dt;
  for (size_t i = 0; i < frame.published.size(); ++i) {
    frame.published[i].position = Eigen::Vector2d(100.0 * i + k, 0);
  }
}

TEST(FlightStagesTest, ContinuousReadingReadsEveryoneAtTheDelayedTime) {
  const Fleet fleet = Pair();
  const double dt = fleet.model->opt.timestep;
  const DelayLaw delay = ParseDelayLaw("const:0.003", "delay");  // three steps
  auto communicate = MakeCommunication(fleet, NetworkSpec{}, delay, 1.0, "delay");
  EXPECT_FALSE(communicate->packets());
  FlightFrame frame(fleet.size());
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  for (long k = 0; k <= 10; ++k) {
    PublishStep(frame, k, dt);
    communicate->Step(frame);
  }
  EXPECT_DOUBLE_EQ(frame.tau, 0.003);
  ASSERT_EQ(frame.views[0].neighbours.size(), 1u);
  EXPECT_NEAR(frame.views[0].self.state.position.x(), 7.0, 1e-9);
  EXPECT_NEAR(frame.views[0].neighbours[0].state.position.x(), 107.0, 1e-9);
  EXPECT_EQ(frame.views[0].neighbours[0].offset, fleet.offsets[1]);
  EXPECT_NEAR(frame.views[1].neighbours[0].state.position.x(), 7.0, 1e-9);
  EXPECT_TRUE(frame.views[0].self_at_stamps.empty());
  EXPECT_TRUE(frame.network.empty());
}

TEST(FlightStagesTest, PacketsHoldTheInitialStateUntilTheFirstBroadcastArrives) {
  const Fleet fleet = Pair();
  const double dt = fleet.model->opt.timestep;
  NetworkSpec network;
  network.broadcast_rate_hz = 100;                               // a packet every 10 steps
  const DelayLaw delay = ParseDelayLaw("const:0.002", "delay");  // two steps of latency
  auto communicate = MakeCommunication(fleet, network, delay, 1.0, "delay");
  EXPECT_TRUE(communicate->packets());
  FlightFrame frame(fleet.size());
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  for (long k = 0; k <= 11; ++k) {
    PublishStep(frame, k, dt);
    communicate->Step(frame);
    if (k == 11) break;
    // The packet sent at step 10 lands at step 12: until then drone a holds b's state at 0.
    EXPECT_NEAR(frame.views[0].neighbours[0].state.position.x(), 100.0, 1e-9) << "step " << k;
    EXPECT_NEAR(frame.network[0].aoi, k * dt, 1e-12) << "step " << k;
  }
  PublishStep(frame, 12, dt);
  communicate->Step(frame);
  EXPECT_NEAR(frame.views[0].neighbours[0].state.position.x(), 110.0, 1e-9);
  EXPECT_NEAR(frame.tau, 0.002, 1e-12);  // the largest age of information over the links
  // The link term compares a with itself at b's stamp (step 10).
  ASSERT_EQ(frame.views[0].self_at_stamps.size(), 1u);
  EXPECT_NEAR(frame.views[0].self_at_stamps[0].position.x(), 10.0, 1e-9);
  RunSummary summary;
  communicate->Finish(summary);
  ASSERT_EQ(summary.links.size(), 2u);
  EXPECT_EQ(summary.links[0].from, 1);
  EXPECT_EQ(summary.links[0].to, 0);
  EXPECT_EQ(summary.links[0].sent, 1);
}

TEST(FlightStagesTest, SenseMeasuresTheKeyframe) {
  const Fleet fleet = Pair();
  SingleModelPhysics physics(fleet);
  physics.Reset();
  FlightFrame frame(fleet.size());
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  Sense(physics.slots(), frame);
  // The pair's key: a at (0, 1) flying 20 m/s along x, b at (0, -1) at 21 m/s.
  EXPECT_EQ(frame.published[0].position, Eigen::Vector2d(0, 1));
  EXPECT_EQ(frame.published[1].velocity, Eigen::Vector2d(21, 0));
  EXPECT_DOUBLE_EQ(frame.measured[1].body.v, 21.0);
  EXPECT_DOUBLE_EQ(frame.measured[1].sideslip, 0.0);
}

// Divergence ends the flight past the fleet's error bound, and only there.
TEST(FlightStagesTest, DivergenceMonitorEndsTheFlightOnlyPastItsBound) {
  const Fleet fleet = Pair();
  DivergenceMonitor monitor(fleet);
  FlightFrame frame(fleet.size());
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  RunSummary summary;
  frame.errors = {fleet.divergence_error, 0};
  monitor.Observe(frame, summary);
  EXPECT_FALSE(summary.diverged);
  EXPECT_FALSE(frame.last);
  frame.errors = {fleet.divergence_error * 1.001, 0};
  monitor.Observe(frame, summary);
  EXPECT_TRUE(summary.diverged);
  EXPECT_TRUE(frame.last);
  EXPECT_NE(summary.divergence_reason.find("formation error exceeded"), std::string::npos);
}

TEST(FlightStagesTest, FiniteCheckCatchesANonFiniteCommand) {
  const Fleet fleet = Pair();
  FiniteCheck check;
  FlightFrame frame(fleet.size());
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  RunSummary summary;
  check.Observe(frame, summary);
  EXPECT_TRUE(frame.finite);
  frame.commands[1].thrust_rate = NAN;
  check.Observe(frame, summary);
  EXPECT_FALSE(frame.finite);
}

// Rows every `stride` steps and at the last step; never a row that is not finite.
TEST(FlightStagesTest, RecorderWritesEveryStrideAndTheLastStep) {
  const Fleet fleet = Pair();
  TelemetryRecorder sink;
  Recorder record(fleet, 4, false, false, false, sink);
  FlightFrame frame(fleet.size());
  const FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  frame.mode = &mode;
  for (long k = 0; k <= 9; ++k) {
    frame.step = k;
    frame.t = k * 0.001;
    frame.last = k == 9;
    frame.finite = k != 8;
    record.Step(frame);
  }
  ASSERT_EQ(sink.telemetry.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(sink.telemetry.samples[1].t, 0.004);
  EXPECT_DOUBLE_EQ(sink.telemetry.samples[2].t, 0.009);
  EXPECT_EQ(sink.telemetry.drone_names, (std::vector<std::string>{"a", "b"}));
}

}  // namespace
}  // namespace formation
