#include "simulation.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "actuation.h"
#include "errors.h"
#include "gains.h"
#include "link.h"
#include "network.h"
#include "protocol.h"

namespace formation {
namespace {

constexpr double kMaxDurationS = 24 * 3600.0;
// The delay history's memory limit: a delay law whose reach over the flight needs more is
// refused (--delay) instead of failing in the allocator.
constexpr double kMaxHistoryBytes = 256.0 * (1 << 20);

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// The lateral grip (simulation.h, step 4), as MuJoCo's passive-force callback.
//
// mjcb_passive is one function pointer for the whole process, while several flights may step
// at once on different threads (python's sweeps). Each thread points a thread_local slot at the
// flight it is stepping; the callback reads that slot, so the per-step path takes no lock, and
// flights on other threads, even of the same mjModel, never see each other's forces.
// The heading of each drone as last measured: at the measured qpos (every call of an Euler
// step) the callback reuses it instead of calling sin and cos again; the bits are the same.
struct MeasuredHeading {
  bool known = false;
  double theta = 0;
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();  // (cos theta, sin theta)
};

struct SideslipGrip {
  const Fleet* fleet = nullptr;
  double damping = 0;
  std::vector<MeasuredHeading> headings;  // one per drone
};
thread_local const SideslipGrip* active_grip = nullptr;

void SideslipPassiveForce(const mjModel* m, mjData* d) {
  const SideslipGrip* grip = active_grip;
  if (!grip || grip->fleet->model.get() != m) return;
  const double damping = grip->damping;
  const std::vector<Drone>& drones = grip->fleet->drones;
  for (size_t i = 0; i < drones.size(); ++i) {
    const Drone& drone = drones[i];
    const double theta = d->qpos[drone.qpos_yaw];
    const MeasuredHeading& known = grip->headings[i];
    const bool same = known.known && std::bit_cast<std::uint64_t>(theta) ==
                                         std::bit_cast<std::uint64_t>(known.theta);
    const double s = same ? known.heading.y() : std::sin(theta);
    const double c = same ? known.heading.x() : std::cos(theta);
    const double v_lat = -d->qvel[drone.dof_x] * s + d->qvel[drone.dof_y] * c;
    d->qfrc_passive[drone.dof_x] += damping * v_lat * s;
    d->qfrc_passive[drone.dof_y] -= damping * v_lat * c;
  }
}

// Makes `grip` the calling thread's passive force while in scope.
class ScopedGrip {
 public:
  explicit ScopedGrip(const SideslipGrip* grip) : previous_(active_grip) {
    static std::once_flag installed;
    std::call_once(installed, [] { mjcb_passive = &SideslipPassiveForce; });
    active_grip = grip;
  }
  ~ScopedGrip() { active_grip = previous_; }
  ScopedGrip(const ScopedGrip&) = delete;
  ScopedGrip& operator=(const ScopedGrip&) = delete;

 private:
  const SideslipGrip* previous_;
};

struct Measured {
  BodyState body;
  PublishedState published;
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();  // (cos th, sin th)
  double sideslip = 0;                                // v_lat [m/s]
};

Measured Measure(const Drone& drone, const mjData* d) {
  Measured out;
  const double theta = d->qpos[drone.qpos_yaw];
  const Eigen::Vector2d heading = Heading(theta);
  const Eigen::Vector2d normal(-heading.y(), heading.x());
  const Eigen::Vector2d velocity(d->qvel[drone.dof_x], d->qvel[drone.dof_y]);
  out.body = {theta, velocity.dot(heading), d->qvel[drone.dof_yaw], d->act[drone.thrust_act]};
  out.heading = heading;
  out.sideslip = velocity.dot(normal);
  out.published.position = Eigen::Vector2d(d->qpos[drone.qpos_x], d->qpos[drone.qpos_y]);
  out.published.velocity = velocity;
  out.published.acceleration = ModelAcceleration(out.body, heading, drone.mass);
  return out;
}

void ValidateOptions(const Fleet& fleet, const SimulationOptions& options) {
  if (!(options.duration_s > 0) || !(options.duration_s <= kMaxDurationS)) {
    throw InputError("--duration: expected seconds in (0, 86400], got " +
                     std::to_string(options.duration_s));
  }
  const double dt = fleet.model->opt.timestep;
  const double stride = 1.0 / (options.telemetry_rate_hz * dt);
  if (!(options.telemetry_rate_hz > 0) || !std::isfinite(stride) || stride < 1.0 - 1e-9 ||
      std::abs(stride - std::round(stride)) > 1e-6) {
    throw InputError("--telemetry-rate: expected a rate in Hz that divides the model's step rate " +
                     std::to_string(1.0 / dt) + " Hz (e.g. 100), got " +
                     std::to_string(options.telemetry_rate_hz));
  }
  const NetworkSpec network = EffectiveNetwork(fleet, options);
  if (network.sampled()) {
    const double steps = 1.0 / (network.broadcast_rate_hz * dt);
    if (!(steps >= 1.0 - 1e-9) || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
      throw InputError((options.broadcast_rate_hz ? "--broadcast-rate"
                                                  : fleet.source + ": formation/broadcast_rate") +
                       std::string(": expected a rate whose period is a whole number of the "
                                   "model's timesteps (") +
                       FormatNumber(dt) + " s, e.g. 20, 50 or 100 Hz), got " +
                       FormatNumber(network.broadcast_rate_hz));
    }
  } else if (options.loss || options.jitter || options.links) {
    throw InputError(std::string(options.loss     ? "--loss"
                                 : options.jitter ? "--jitter"
                                                  : "--links") +
                     ": needs packets: a --broadcast-rate > 0 or a model with "
                     "formation/broadcast_rate");
  }
}

// How far back the flight can ever read: tau <= the law's peak, and nothing before t = 0 (the
// initial state stands in for it). Refuses a reach whose history would not fit in memory.
double HistoryReach(const Fleet& fleet, const NetworkSpec& network, const DelayLaw& delay,
                    double flight_s, const std::string& what) {
  double peak = delay.peak();
  if (network.sampled()) peak = WorstCaseAge(network, delay.peak()).value_or(flight_s);
  const double reach = std::min(peak, flight_s);
  const double dt = fleet.model->opt.timestep;
  const double bytes = (std::ceil(reach / dt) + 3) * fleet.size() * sizeof(PublishedState);
  if (bytes > kMaxHistoryBytes) {
    throw InputError(what + ": a delay (or packet age) of up to " + FormatNumber(peak) +
                     " s over a " + FormatNumber(flight_s) + " s flight of " +
                     std::to_string(fleet.size()) + " drones needs " +
                     FormatNumber(bytes / (1 << 20)) + " MB of state history (at most " +
                     FormatNumber(kMaxHistoryBytes / (1 << 20)) +
                     " MB): use a smaller delay peak or a shorter --duration");
  }
  return reach;
}

// The first MuJoCo warning raised in d since its last reset, as text; empty if none.
std::string MujocoWarning(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) return mju_warningText(i, d->warning[i].lastinfo);
  }
  return "";
}

// The formation and velocity errors of metrics.h from the measured states, every step (the
// divergence and settling checks); the same arithmetic as ComputeMetrics, so the same bits.
struct StepErrors {
  double formation_error_m = 0;
  double velocity_error_mps = 0;
};

StepErrors ComputeStepErrors(const std::vector<Measured>& measured, const Fleet& fleet) {
  const size_t n = measured.size();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < n; ++i) sum += measured[i].published.position - fleet.offsets[i];
  const Eigen::Vector2d centroid = sum / static_cast<double>(n);
  StepErrors e;
  for (size_t i = 0; i < n; ++i) {
    const Measured& s = measured[i];
    const Eigen::Vector2d velocity = s.body.v * s.heading;
    e.formation_error_m =
        std::max(e.formation_error_m, (s.published.position - fleet.offsets[i] - centroid).norm());
    e.velocity_error_mps =
        std::max(e.velocity_error_mps, (velocity - fleet.target_velocity).norm());
  }
  return e;
}

// One flight: the state the loop carries from step to step, O(n + history).
class Flight {
 public:
  Flight(const Fleet& fleet, const SimulationOptions& options, RunSummary& summary)
      : fleet_(fleet),
        m_(fleet.model.get()),
        n_(fleet.size()),
        dt_(m_->opt.timestep),
        steps_(std::lround(options.duration_s / dt_)),
        stride_(std::lround(1.0 / (options.telemetry_rate_hz * dt_))),
        summary_(summary),
        network_(EffectiveNetwork(fleet, options)),
        delay_(options.delay.value_or(fleet.delay)),
        history_(n_, dt_,
                 HistoryReach(fleet, network_, delay_.law(), steps_ * dt_,
                              options.delay ? "--delay" : fleet.source + ": formation/delay")),
        data_(mj_makeData(m_)),
        grip_{&fleet, fleet.sideslip_damping, std::vector<MeasuredHeading>(n_)},
        measured_(n_),
        published_(n_),
        delayed_(n_),
        commands_(n_) {
    sample_.drones.resize(n_);
    if (network_.sampled()) {
      MakeLinks();
      sample_.network.resize(n_);
      drone_aoi_.assign(n_, 0.0);
    }
  }

  void Fly(TelemetrySink& sink) {
    mjData* d = data_.get();
    std::vector<std::string> names;
    names.reserve(n_);
    for (const Drone& drone : fleet_.drones) names.push_back(drone.name);
    sink.Begin({names, network_.sampled()});
    ScopedGrip grip(&grip_);
    mj_resetDataKeyframe(m_, d, fleet_.keyframe);
    mj_forward(m_, d);
    for (long k = 0;; ++k) {
      const double t = k * dt_;
      const double tau = MeasureAndControl(k, t);
      const bool finite = std::isfinite(tau) && CheckFiniteAndSideslip(t);
      const StepErrors errors =
          finite ? ComputeStepErrors(measured_, fleet_) : StepErrors{INFINITY, INFINITY};
      JudgeDivergence(finite, errors);
      if (errors.formation_error_m >= kSettleErrorM || !finite) last_unsettled_ = t;
      bool last = k == steps_ || summary_.diverged;
      if (!last) {
        mj_step(m_, d);
        // MuJoCo resets mjData after a bad qpos/qvel/qacc: what follows would not be the flight.
        if (const std::string warning = MujocoWarning(d); !warning.empty()) {
          summary_.diverged = true;
          summary_.divergence_reason =
              "MuJoCo warned after this step (its state is then reset): " + warning;
          last = true;
        }
      }
      // A non-finite row would poison every reader; the summary says why the run stopped.
      if ((k % stride_ == 0 || last) && finite) sink.Add(Sample(t, tau));
      if (last) {
        Finish(t, tau, finite);
        return;
      }
    }
  }

 private:
  // One Link per directed edge j -> i, drone i's in-links contiguous from link_begin_[i].
  void MakeLinks() {
    const NetworkSpec& network = network_;
    broadcast_stride_ = std::lround(1.0 / (network.broadcast_rate_hz * dt_));
    for (int i = 0; i < n_; ++i) {
      link_begin_.push_back(static_cast<int>(links_.size()));
      for (int j : fleet_.topology.neighbours[i]) {
        SplitMix64 mix(network.seed ^ (0x9e3779b97f4a7c15ULL * (links_.size() + 1)));
        const LinkLaws laws = network.Laws(j, i);
        links_.emplace_back(*laws.loss, *laws.jitter, mix.Next());
        link_latency_.push_back(laws.latency ? std::optional(DelaySampler(*laws.latency))
                                             : std::nullopt);
        summary_.links.push_back({j, i});
      }
    }
    link_begin_.push_back(static_cast<int>(links_.size()));
  }

  // Step 3 under packets: broadcast, deliver, and each drone's view from what it holds.
  // Returns the largest age of information over the links.
  double ControlFromPackets(long k, double t, double tau) {
    if (k == 0) {
      for (int i = 0; i < n_; ++i) {
        for (int l = link_begin_[i]; l < link_begin_[i + 1]; ++l) {
          links_[l].Prime(0.0, published_[summary_.links[l].from]);
        }
      }
    } else if (k % broadcast_stride_ == 0) {
      for (size_t l = 0; l < links_.size(); ++l) {
        const double latency = link_latency_[l] ? link_latency_[l]->Tau(t) : tau;
        links_[l].Send(t, latency, published_[summary_.links[l].from]);
      }
    }
    double oldest = 0.0;
    mjData* d = data_.get();
    for (int i = 0; i < n_; ++i) {
      drone_aoi_[i] = 0.0;
      received_.clear();
      self_at_stamps_.clear();
      double newest =
          t - tau;  // a drone that hears nobody reads itself as under continuous reading
      if (link_begin_[i] < link_begin_[i + 1]) newest = -INFINITY;
      for (int l = link_begin_[i]; l < link_begin_[i + 1]; ++l) {
        Link& link = links_[l];
        link.Deliver(t);
        drone_aoi_[i] = std::max(drone_aoi_[i], link.Observe(t));
        oldest = std::max(oldest, drone_aoi_[i]);
        const double stamp = link.receiver().held_stamp();
        received_.push_back({link.held(), fleet_.offsets[summary_.links[l].from]});
        self_at_stamps_.push_back(history_.At(i, stamp));
        newest = std::max(newest, stamp);
      }
      const PublishedState self = network_.self_terms == NetworkSpec::SelfTerms::kLocal
                                      ? published_[i]
                                      : history_.At(i, newest);
      LocalView view{{self, fleet_.offsets[i]}, received_, std::nullopt, self_at_stamps_};
      Command(i, view, d);
    }
    return oldest;
  }

  // u_i from the view, mapped to the actuators with the drone's current state (step 3).
  void Command(int i, LocalView& view, mjData* d) {
    if (fleet_.topology.informed[i]) view.target_velocity = fleet_.target_velocity;
    const Eigen::Vector2d u = ConsensusInput(summary_.gains, view);
    const Drone& drone = fleet_.drones[i];
    commands_[i] = MapToActuators(u, measured_[i].body, measured_[i].heading, drone.mass,
                                  drone.yaw_inertia, fleet_.min_speed);
    d->ctrl[drone.torque_actuator] = commands_[i].torque;
    d->ctrl[drone.thrust_actuator] = commands_[i].thrust_rate;
  }

  // Steps 1-3 of simulation.h: measure, publish, read the delayed states, command. Returns tau
  // (under packets, the largest age of information).
  double MeasureAndControl(long k, double t) {
    mjData* d = data_.get();
    for (int i = 0; i < n_; ++i) {
      measured_[i] = Measure(fleet_.drones[i], d);
      published_[i] = measured_[i].published;
      grip_.headings[i] = {true, measured_[i].body.theta, measured_[i].heading};
    }
    history_.Publish(published_);
    const double tau = delay_.Tau(t);
    if (network_.sampled()) return ControlFromPackets(k, t, tau);
    history_.AtAll(t - tau, delayed_);
    for (int i = 0; i < n_; ++i) {
      received_.clear();
      for (int j : fleet_.topology.neighbours[i]) {
        received_.push_back({delayed_[j], fleet_.offsets[j]});
      }
      LocalView view{{delayed_[i], fleet_.offsets[i]}, received_, std::nullopt, {}};
      Command(i, view, d);
    }
    return tau;
  }

  // Whether every state and command is finite; updates the side-slip maxima.
  bool CheckFiniteAndSideslip(double t) {
    bool finite = true;
    for (int i = 0; i < n_; ++i) {
      const Measured& s = measured_[i];
      finite = finite && s.published.position.allFinite() && s.published.velocity.allFinite() &&
               std::isfinite(s.body.theta) && std::isfinite(s.body.thrust) &&
               std::isfinite(commands_[i].torque) && std::isfinite(commands_[i].thrust_rate);
      if (t >= kSideslipGraceS) {
        summary_.max_sideslip_mps = std::max(summary_.max_sideslip_mps, std::abs(s.sideslip));
        summary_.max_sideslip_ratio =
            std::max(summary_.max_sideslip_ratio, std::abs(s.sideslip) / std::abs(s.body.v));
      }
    }
    return finite;
  }

  void JudgeDivergence(bool finite, const StepErrors& errors) {
    if (!finite) {
      summary_.diverged = true;
      summary_.divergence_reason = "a state or command is not finite";
    } else if (errors.formation_error_m > fleet_.divergence_error) {
      summary_.diverged = true;
      summary_.divergence_reason =
          "the formation error exceeded " + FormatNumber(fleet_.divergence_error) + " m";
    } else if (errors.velocity_error_mps > fleet_.divergence_velocity_error) {
      summary_.diverged = true;
      summary_.divergence_reason =
          "the velocity error exceeded " + FormatNumber(fleet_.divergence_velocity_error) + " m/s";
    }
  }

  const TelemetrySample& Sample(double t, double tau) {
    sample_.t = t;
    sample_.tau = tau;
    for (int i = 0; i < n_; ++i) {
      const Measured& s = measured_[i];
      sample_.drones[i] = {s.published.position.x(),
                           s.published.position.y(),
                           s.body.theta,
                           s.body.v,
                           s.body.omega,
                           s.body.thrust,
                           commands_[i].torque,
                           commands_[i].thrust_rate};
    }
    for (int i = 0; i < static_cast<int>(sample_.network.size()); ++i) {
      std::int64_t lost = 0;
      for (int l = link_begin_[i]; l < link_begin_[i + 1]; ++l) lost += links_[l].lost();
      sample_.network[i] = {drone_aoi_[i], lost};
    }
    return sample_;
  }

  void Finish(double t, double tau, bool finite) {
    summary_.end_time_s = t;
    summary_.final = finite ? ComputeMetrics(Sample(t, tau), fleet_.offsets, fleet_.target_velocity)
                            : FormationMetrics{INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
    double velocity_error = 0;
    for (const Measured& s : measured_) {
      velocity_error =
          std::max(velocity_error, (s.published.velocity - fleet_.target_velocity).norm());
    }
    summary_.final_velocity_error_mps = finite ? velocity_error : INFINITY;
    if (!summary_.diverged && summary_.final.formation_error_m < kSettleErrorM) {
      summary_.settle_time_s = last_unsettled_ + dt_;
    }
    for (size_t l = 0; l < links_.size(); ++l) {
      LinkSummary& s = summary_.links[l];
      s.sent = links_[l].sent();
      s.lost = links_[l].lost();
      s.late = links_[l].receiver().late();
      s.max_age_s = links_[l].max_age();
      s.mean_age_s = links_[l].mean_age();
    }
  }

  const Fleet& fleet_;
  const mjModel* m_;
  const int n_;
  const double dt_;
  const long steps_;
  const long stride_;
  RunSummary& summary_;
  const NetworkSpec network_;
  DelaySampler delay_;
  StateHistory history_;
  DataPtr data_;
  SideslipGrip grip_;
  std::vector<Measured> measured_;
  std::vector<PublishedState> published_, delayed_;
  std::vector<ActuatorCommand> commands_;
  std::vector<ReceivedState> received_;
  std::vector<Link> links_;  // sampled networks only
  // A link's own latency law (formation/links); nullopt: the fleet's.
  std::vector<std::optional<DelaySampler>> link_latency_;
  std::vector<int> link_begin_;  // n + 1 offsets into links_
  long broadcast_stride_ = 0;    // control steps per broadcast
  std::vector<PublishedState> self_at_stamps_;
  std::vector<double> drone_aoi_;  // per drone, this step's largest age over its in-links
  TelemetrySample sample_;
  double last_unsettled_ = 0;
};

}  // namespace

SimulationOptions ParseSimulationOptions(double duration_s, double telemetry_rate_hz,
                                         const std::string& gains, const std::string& delay) {
  SimulationOptions options;
  options.duration_s = duration_s;
  options.telemetry_rate_hz = telemetry_rate_hz;
  if (!gains.empty()) options.gains = ParseGains(gains, "--gains");
  if (!delay.empty()) options.delay = ParseDelayLaw(delay, "--delay");
  return options;
}

std::optional<double> RunWorstCaseAge(const Fleet& fleet, const SimulationOptions& options) {
  return WorstCaseAge(EffectiveNetwork(fleet, options), options.delay.value_or(fleet.delay).peak());
}

void ValidateSimulationOptions(const Fleet& fleet, const SimulationOptions& options) {
  ValidateOptions(fleet, options);
}

NetworkSpec EffectiveNetwork(const Fleet& fleet, const SimulationOptions& options) {
  NetworkSpec network = fleet.network;
  if (options.broadcast_rate_hz) network.broadcast_rate_hz = *options.broadcast_rate_hz;
  if (options.loss) network.loss = *options.loss;
  if (options.jitter) network.jitter = *options.jitter;
  if (options.links) {
    std::vector<std::string> names;
    for (const Drone& drone : fleet.drones) names.push_back(drone.name);
    network.links = ParseLinkOverrides(*options.links, names, fleet.topology.neighbours, "--links");
    network.links_spec = *options.links;
  }
  return network;
}

void ParseNetworkOptions(double broadcast_rate_hz, const std::string& loss,
                         const std::string& jitter, SimulationOptions& options) {
  if (broadcast_rate_hz >= 0) {
    if (!std::isfinite(broadcast_rate_hz)) {
      throw InputError("--broadcast-rate: expected a finite rate >= 0 Hz (0: continuous reading)");
    }
    options.broadcast_rate_hz = broadcast_rate_hz;
  }
  if (!loss.empty()) options.loss = ParseLossSpec(loss, "--loss");
  if (!jitter.empty()) options.jitter = ParseJitterSpec(jitter, "--jitter");
}

RunSummary Simulate(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink) {
  ValidateOptions(fleet, options);
  RunSummary summary;
  summary.gains = options.gains.value_or(fleet.gains);
  summary.delay = options.delay.value_or(fleet.delay).spec();
  Flight(fleet, options, summary).Fly(sink);
  return summary;
}

RunResult Simulate(const Fleet& fleet, const SimulationOptions& options) {
  TelemetryRecorder recorder;
  RunResult result;
  result.summary = Simulate(fleet, options, recorder);
  result.telemetry = std::move(recorder.telemetry);
  return result;
}

}  // namespace formation
