#include "flight/flight_loop.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "flight/actuate.h"
#include "flight/communicate.h"
#include "flight/events_stage.h"
#include "flight/frame.h"
#include "flight/health_monitors.h"
#include "flight/island_physics.h"
#include "flight/metric_monitors.h"
#include "flight/physics.h"
#include "flight/protocol_stage.h"
#include "flight/pushes.h"
#include "flight/record.h"
#include "flight/safety.h"
#include "flight/sense.h"
#include "flight/separation_monitor.h"

namespace formation {

struct Flight::Stages {
  std::optional<EventStage> events;
  std::unique_ptr<Communication> communicate;
  std::optional<SafetyFilter> safety;
  std::unique_ptr<Physics> physics;
  std::vector<std::unique_ptr<Monitor>> monitors;
  std::optional<Recorder> record;
};

Flight::Flight(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink,
               RunSummary& summary)
    : fleet_(fleet),
      summary_(summary),
      steps_(std::lround(options.duration_s / fleet.model->opt.timestep)),
      frame_(fleet.size()),
      stages_(std::make_unique<Stages>()) {
  const double dt = fleet.model->opt.timestep;
  const long stride = std::lround(1.0 / (options.telemetry_rate_hz * dt));
  Stages& s = *stages_;
  std::string what;
  std::vector<FleetEvent> events = FlightEvents(fleet, options.events, &what);
  s.events.emplace(fleet, std::move(events), what, steps_ * dt, options.events.has_value());
  summary.events_not_flown = s.events->late();
  frame_.mode = &s.events->mode();
  s.communicate = MakeCommunication(fleet, EffectiveNetwork(fleet, options),
                                    options.delay.value_or(fleet.delay), steps_ * dt,
                                    options.delay ? "--delay" : fleet.source + ": formation/delay");
  s.safety.emplace(fleet, options.safety_filter.value_or(fleet.safety.filter));
  if (FliesIslands(fleet, options)) {
    s.physics = std::make_unique<IslandPhysics>(fleet, options.threads);
  } else {
    s.physics = std::make_unique<SingleModelPhysics>(fleet);
  }
  s.monitors.push_back(std::make_unique<FiniteCheck>());
  s.monitors.push_back(std::make_unique<SideslipMonitor>());
  s.monitors.push_back(std::make_unique<StepErrorMonitor>(fleet));
  s.monitors.push_back(std::make_unique<DivergenceMonitor>(fleet));
  s.monitors.push_back(std::make_unique<FinalMetricsMonitor>(fleet));
  s.monitors.push_back(std::make_unique<SettleMonitor>(dt));
  s.monitors.push_back(std::make_unique<ReformMonitor>(dt));
  s.monitors.push_back(std::make_unique<SeparationMonitor>(fleet, dt, options.stop_on_collision));
  // An interactive flight (the viewer's, recording pushes) can fail and revive drones any time.
  const bool statuses = !s.events->schedule().empty() || options.record_pushes ||
                        std::find(fleet.policy.initial.begin(), fleet.policy.initial.end(),
                                  DroneStatus::kReserve) != fleet.policy.initial.end();
  s.record.emplace(fleet, stride, s.communicate->packets(), statuses, options.record_pushes, sink);
  if (options.record_pushes) frame_.push.resize(fleet.size());
  s.physics->Reset();
}

Flight::~Flight() = default;

std::span<const DroneSlot> Flight::slots() const { return stages_->physics->slots(); }

std::string Flight::FailDrone(int drone) { return Inject(FleetEvent::Kind::kFail, drone, "fail"); }

std::string Flight::ReviveDrone(int drone) {
  return Inject(FleetEvent::Kind::kRevive, drone, "revive");
}

std::string Flight::Inject(FleetEvent::Kind kind, int drone, const std::string& action) {
  FleetEvent event;
  event.kind = kind;
  event.drone = drone;
  event.entry = action + " " + fleet_.drones.at(drone).name + " (viewer)";
  stages_->events->Inject(event, k_ * fleet_.model->opt.timestep);
  return event.entry;
}

bool Flight::Step() {
  Stages& s = *stages_;
  const std::span<const DroneSlot> slots = s.physics->slots();
  FlightFrame& frame = frame_;
  frame.step = k_;
  frame.t = k_ * fleet_.model->opt.timestep;
  frame.last = k_ == steps_;
  Sense(slots, frame);
  s.events->Step(frame, summary_);
  if (!frame.push.empty()) ReadPushes(slots, frame);
  s.communicate->Step(frame);
  RunProtocol(fleet_, summary_.gains, frame);
  s.safety->Step(frame, summary_);
  Actuate(fleet_, slots, frame);
  for (const auto& monitor : s.monitors) monitor->Observe(frame, summary_);
  if (!frame.last) {
    const std::string warning = s.physics->Step(frame);
    for (const auto& monitor : s.monitors) monitor->AfterPhysics(frame, warning, summary_);
  }
  s.record->Step(frame);
  ++k_;
  return !frame.last;
}

void Flight::Finish() {
  summary_.end_time_s = frame_.t;
  for (const auto& monitor : stages_->monitors) monitor->Finish(frame_, summary_);
  stages_->communicate->Finish(summary_);
}

void FlyStages(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink,
               RunSummary& summary) {
  Flight flight(fleet, options, sink, summary);
  while (flight.Step()) {
  }
  flight.Finish();
}

}  // namespace formation
