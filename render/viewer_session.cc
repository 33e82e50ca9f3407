#include "viewer_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reports/run_report.h"

namespace formation {

// The rows of the last kKeptS seconds (dropped a second at a time: the vector stays small), and
// the largest age of information seen.
class ViewerSession::Recent final : public TelemetrySink {
 public:
  void Begin(const TelemetryLayout& layout) override {
    telemetry.drone_names = layout.drone_names;
    telemetry.packets = layout.packets;
    telemetry.statuses = layout.statuses;
    telemetry.pushes = layout.pushes;
    telemetry.samples.clear();
    max_aoi_s = 0;
  }
  void Add(const TelemetrySample& sample) override {
    auto& s = telemetry.samples;
    s.push_back(sample);
    for (const DroneNetworkSample& n : sample.network) max_aoi_s = std::max(max_aoi_s, n.aoi);
    if (s.front().t < sample.t - kKeptS - 1) {
      const auto keep =
          std::lower_bound(s.begin(), s.end(), sample.t - kKeptS,
                           [](const TelemetrySample& x, double value) { return x.t < value; });
      s.erase(s.begin(), keep);
    }
  }
  Telemetry telemetry;
  double max_aoi_s = 0;
};

ViewerSession::ViewerSession(const Fleet& fleet, const SimulationOptions& options,
                             const ViewerOutputs& outputs)
    : fleet_(fleet), options_(options), outputs_(outputs) {
  options_.record_pushes = true;
  const double dt = fleet.model->opt.timestep;
  row_steps_ = std::max(1L, std::lround(1.0 / (options_.telemetry_rate_hz * dt)));
  // The links' colour scale, as render sets it: red at the network's worst-case age; reading
  // continuously, every link's age is tau(t), at most the delay law's peak.
  const NetworkSpec network = EffectiveNetwork(fleet, options_);
  aoi_red_s_ = network.sampled() ? RunWorstCaseAge(fleet, options_).value_or(0.0)
                                 : options_.delay.value_or(fleet.delay).peak();
  loss_flash_s_ = network.sampled() ? 1.0 / network.broadcast_rate_hz : kLossFlashS;
  Start();
}

ViewerSession::~ViewerSession() = default;

void ViewerSession::Start() {
  flight_.reset();
  sink_.reset();
  csv_.reset();  // uncommitted: its temporary file goes
  recent_ = std::make_unique<Recent>();
  std::vector<TelemetrySink*> sinks = {recent_.get()};
  if (!outputs_.telemetry.empty()) {
    csv_ = std::make_unique<TelemetryCsvWriter>(outputs_.telemetry, "--telemetry");
    sinks.push_back(csv_.get());
  }
  sink_ = std::make_unique<TelemetryFanOut>(sinks);
  summary_ = std::make_unique<RunSummary>();
  summary_->gains = options_.gains.value_or(fleet_.gains);
  summary_->delay = options_.delay.value_or(fleet_.delay).spec();
  flight_ = std::make_unique<Flight>(fleet_, options_, *sink_, *summary_);
  k_ = 0;
  ended_ = false;
  pushed_ = -1;
  // The state at t = 0, before any step: the first row.
  if (!flight_->Step()) ended_ = true;
  ++k_;
}

double ViewerSession::t() const {
  const auto& s = recent_->telemetry.samples;
  return s.empty() ? 0 : s.back().t;
}

long ViewerSession::Advance(long steps, double until, Clock::time_point deadline) {
  long flown = 0;
  const double dt = fleet_.model->opt.timestep;
  while (!ended_ && (steps < 0 || flown < steps) && !(t() >= until)) {
    if (flown % 16 == 15 && Clock::now() >= deadline) break;
    if (pushed_ >= 0) ApplyPush(flight_->slots()[pushed_], anchor_, k_ * dt);
    ended_ = !flight_->Step();
    ++k_;
    ++flown;
  }
  return flown;
}

FrameState ViewerSession::Frame(double t, const CameraPose& camera) const {
  const Telemetry& rows = recent_->telemetry;
  // The mode in force at t, as the video finds it (render_video.cc): its slots and, once the
  // fleet has changed, its repaired graph's links (valid until the next step).
  const EventSummary* mode = nullptr;
  for (const EventSummary& e : summary_->events) {
    if (e.t <= t + 1e-9) mode = &e;
  }
  FrameState state = MakeFrameState(rows, mode ? mode->offsets : fleet_.offsets,
                                    fleet_.target_velocity, t, camera, {});
  if (mode) state.links = &mode->neighbours;
  state.aoi_red_s = aoi_red_s_ > 0 ? aoi_red_s_ : recent_->max_aoi_s;
  state.loss_flash = LossFlash(rows, t, loss_flash_s_);
  return state;
}

CameraTarget ViewerSession::CameraTargetNow(const CameraSettings& settings) const {
  const Telemetry& rows = recent_->telemetry;
  const double now = t();
  return CameraTargetAt(rows, fleet_.offsets, now, rows.samples.front().t, now, settings);
}

void ViewerSession::Push(int drone, const PushAnchor& anchor) {
  if (pushed_ >= 0 && pushed_ != drone) StopPush();
  pushed_ = drone;
  anchor_ = anchor;
}

void ViewerSession::StopPush() {
  if (pushed_ >= 0) ReleasePush(flight_->slots()[pushed_]);
  pushed_ = -1;
}

Eigen::Vector2d ViewerSession::push_force() const {
  if (pushed_ < 0) return Eigen::Vector2d::Zero();
  const DroneSlot& slot = flight_->slots()[pushed_];
  const mjtNum* f = slot.data->xfrc_applied + 6 * slot.drone->body;
  return {f[0], f[1]};
}

void ViewerSession::Reset() { Start(); }

const RunSummary& ViewerSession::Close() {
  if (closed_) return *summary_;
  closed_ = true;
  StopPush();
  flight_->Finish();
  const RunSummary& s = *summary_;
  if (csv_) {
    WriteRunOutputs(fleet_, options_, s, *csv_, outputs_.summary);
  } else if (s.diverged) {
    std::fprintf(stderr, "%s\n", DivergedLine(s, "(none)", "(none)").c_str());
  } else {
    std::printf("%s\n", RunResultLine(fleet_, s).c_str());
  }
  std::fflush(stdout);
  return s;
}

std::string ViewerSession::FailDrone(int drone) { return flight_->FailDrone(drone); }

std::string ViewerSession::ReviveDrone(int drone) { return flight_->ReviveDrone(drone); }

}  // namespace formation
