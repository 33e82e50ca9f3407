#include "flight/flight_loop.h"

#include <cmath>
#include <memory>
#include <vector>

#include "flight/actuate.h"
#include "flight/communicate.h"
#include "flight/frame.h"
#include "flight/health_monitors.h"
#include "flight/island_physics.h"
#include "flight/metric_monitors.h"
#include "flight/physics.h"
#include "flight/protocol_stage.h"
#include "flight/record.h"
#include "flight/safety.h"
#include "flight/sense.h"
#include "flight/separation_monitor.h"

namespace formation {

void FlyStages(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink,
               RunSummary& summary) {
  const double dt = fleet.model->opt.timestep;
  const long steps = std::lround(options.duration_s / dt);
  const long stride = std::lround(1.0 / (options.telemetry_rate_hz * dt));
  const std::unique_ptr<Communication> communicate = MakeCommunication(
      fleet, EffectiveNetwork(fleet, options), options.delay.value_or(fleet.delay), steps * dt,
      options.delay ? "--delay" : fleet.source + ": formation/delay");
  SafetyFilter safety(fleet, options.safety_filter.value_or(fleet.safety.filter));
  std::unique_ptr<Physics> physics;
  if (FliesIslands(fleet, options)) {
    physics = std::make_unique<IslandPhysics>(fleet, options.threads);
  } else {
    physics = std::make_unique<SingleModelPhysics>(fleet);
  }
  const std::span<const DroneSlot> slots = physics->slots();
  std::vector<std::unique_ptr<Monitor>> monitors;
  monitors.push_back(std::make_unique<FiniteCheck>());
  monitors.push_back(std::make_unique<SideslipMonitor>());
  monitors.push_back(std::make_unique<StepErrorMonitor>(fleet));
  monitors.push_back(std::make_unique<DivergenceMonitor>(fleet));
  monitors.push_back(std::make_unique<FinalMetricsMonitor>(fleet));
  monitors.push_back(std::make_unique<SettleMonitor>(dt));
  monitors.push_back(std::make_unique<SeparationMonitor>(fleet, dt, options.stop_on_collision));
  Recorder record(fleet, stride, communicate->packets(), sink);

  FlightFrame frame(fleet.size());
  physics->Reset();
  for (long k = 0;; ++k) {
    frame.step = k;
    frame.t = k * dt;
    frame.last = k == steps;
    Sense(slots, frame);
    communicate->Step(frame);
    RunProtocol(fleet, summary.gains, frame);
    safety.Step(frame, summary);
    Actuate(fleet, slots, frame);
    for (const auto& monitor : monitors) monitor->Observe(frame, summary);
    if (!frame.last) {
      const std::string warning = physics->Step(frame);
      for (const auto& monitor : monitors) monitor->AfterPhysics(frame, warning, summary);
    }
    record.Step(frame);
    if (frame.last) break;
  }
  summary.end_time_s = frame.t;
  for (const auto& monitor : monitors) monitor->Finish(frame, summary);
  communicate->Finish(summary);
}

}  // namespace formation
