// Pushes (flight/pushes.h): a force written into a drone's xfrc_applied between steps acts through
// the physics, the same through the single model and the islands, and the telemetry records it.
#include "flight/pushes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "fleet/model.h"
#include "flight/flight_loop.h"
#include "flight/simulation.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

const Fleet& Pentagon() {
  static const Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5.xml");
  return fleet;
}

// Flies the pentagon for `duration` s, pushing drone `drone` with `force` [N] along +x (world)
// from t = 2 s to t = 3 s by writing its slot's xfrc_applied between steps.
Telemetry FlyPushed(PhysicsPath physics, int drone, double force, bool record = true,
                    double duration = 6) {
  const Fleet& fleet = Pentagon();
  SimulationOptions options;
  options.duration_s = duration;
  options.physics = physics;
  options.record_pushes = record;
  ValidateSimulationOptions(fleet, options);
  TelemetryRecorder sink;
  RunSummary summary;
  summary.gains = fleet.gains;
  summary.delay = fleet.delay.spec();
  Flight flight(fleet, options, sink, summary);
  long k = 0;  // the step about to run
  do {
    const DroneSlot& slot = flight.slots()[drone];
    const double t = k++ * fleet.model->opt.timestep;
    mjtNum* f = slot.data->xfrc_applied + 6 * slot.drone->body;
    f[0] = t >= 2 - 1e-9 && t < 3 - 1e-9 ? force : 0;
  } while (flight.Step());
  flight.Finish();
  return sink.telemetry;
}

bool Same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The largest distance between the positions of `drone` in two telemetries of one length [m].
double LargestGap(const Telemetry& a, const Telemetry& b, int drone) {
  double gap = 0;
  for (size_t k = 0; k < a.samples.size(); ++k) {
    const DroneSample& p = a.samples[k].drones[drone];
    const DroneSample& q = b.samples[k].drones[drone];
    gap = std::max(gap, std::hypot(p.x - q.x, p.y - q.y));
  }
  return gap;
}

TEST(PushesTest, TheTelemetryRecordsTheForceWhileItActs) {
  const Telemetry pushed = FlyPushed(PhysicsPath::kIslands, 2, 300);
  ASSERT_TRUE(pushed.pushes);
  int acting = 0;
  for (const TelemetrySample& s : pushed.samples) {
    ASSERT_EQ(s.push.size(), 5u);
    const bool on = s.t >= 2 - 1e-9 && s.t < 3 - 1e-9;
    EXPECT_EQ(s.push[2].fx, on ? 300 : 0) << "t = " << s.t;
    EXPECT_EQ(s.push[2].fy, 0);
    for (int i : {0, 1, 3, 4}) EXPECT_EQ(s.push[i].fx, 0);
    acting += on;
  }
  EXPECT_EQ(acting, 100);  // 1 s of rows at 100 Hz
}

TEST(PushesTest, APushMovesTheDroneThroughThePhysics) {
  const Telemetry pushed = FlyPushed(PhysicsPath::kIslands, 2, 300);
  const Telemetry untouched = FlyPushed(PhysicsPath::kIslands, 2, 0);
  // 300 N on 1.5 kg for a second, against the grip and the controller: metres.
  EXPECT_GT(LargestGap(pushed, untouched, 2), 1.0);
  // Before it, the two flights are the same bit for bit.
  for (const TelemetrySample& s : pushed.samples) {
    if (s.t >= 2) break;
    const size_t k = &s - pushed.samples.data();
    EXPECT_TRUE(Same(s.drones[2].x, untouched.samples[k].drones[2].x)) << "t = " << s.t;
  }
  // The twin: no force, no gap (and the record of a zero force changes nothing).
  EXPECT_EQ(LargestGap(untouched, FlyPushed(PhysicsPath::kIslands, 2, 0, false), 2), 0);
}

TEST(PushesTest, TheSingleModelAndTheIslandsFeelTheSamePush) {
  const Telemetry islands = FlyPushed(PhysicsPath::kIslands, 4, -250);
  const Telemetry single = FlyPushed(PhysicsPath::kSingle, 4, -250);
  ASSERT_EQ(islands.samples.size(), single.samples.size());
  for (size_t k = 0; k < islands.samples.size(); ++k) {
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(Same(islands.samples[k].drones[i].x, single.samples[k].drones[i].x) &&
                  Same(islands.samples[k].drones[i].y, single.samples[k].drones[i].y))
          << "drone " << i << " at t = " << islands.samples[k].t;
    }
  }
  // The twin: another drone pushed is another flight.
  EXPECT_GT(LargestGap(islands, FlyPushed(PhysicsPath::kSingle, 3, -250), 4), 0);
}

}  // namespace
}  // namespace formation
