#include "render_video.h"

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>
#include <vector>

#include "base/demand.h"
#include "base/errors.h"
#include "osmesa_context.h"
#include "video_encoder.h"

namespace formation {
namespace {

// OSMesa context creation and MuJoCo's GL loader use process-wide state: one at a time.
std::mutex& GlSetupMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string Names(const std::vector<std::string>& names) {
  std::ostringstream out;
  for (size_t i = 0; i < names.size(); ++i) out << (i ? " " : "") << names[i];
  return out.str();
}

// llvmpipe already rasterizes each frame on every core, so on two cores one render thread
// (plus the encoding thread) keeps both busy: a second context was no faster and starts later
// (docs/rendering.md). More cores: two, to hide the serial part of a frame (scene update,
// vertex work, read-back).
int DefaultRenderThreads() { return std::thread::hardware_concurrency() <= 2 ? 1 : 2; }

// Lowers the calling thread's priority (on Linux, nice values are per thread). A hint: where it
// is refused, only the speed changes.
void LowerThreadPriority(int niceness) {
  if (niceness <= 0) return;
  const pid_t thread = gettid();
  errno = 0;
  const int current = getpriority(PRIO_PROCESS, thread);
  if (errno == 0) setpriority(PRIO_PROCESS, thread, std::min(19, current + niceness));
}

double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// The shared state of the render threads and the encoding thread.
class FramePipeline {
 public:
  // `make_state` is called for frames 0, 1, 2, ... in this order (the replay reads the
  // telemetry forwards), one at a time.
  FramePipeline(int count, int capacity, size_t frame_bytes,
                std::function<FrameState(int)> make_state)
      : count_(count),
        capacity_(capacity),
        frame_bytes_(frame_bytes),
        make_state_(std::move(make_state)) {}

  // A render thread claims the next frame and its state; waits while `capacity` frames are
  // ahead of the encoder. Returns -1 when there is nothing left or the run is aborted.
  int Claim(std::vector<uint8_t>* buffer, FrameState* state) {
    std::unique_lock lock(mutex_);
    if (aborted_ || next_claim_ >= count_) return -1;
    const int k = next_claim_++;
    *state = make_state_(k);
    space_.wait(lock, [&] { return aborted_ || k < next_encode_ + capacity_; });
    if (aborted_) return -1;
    if (!pool_.empty()) {
      *buffer = std::move(pool_.back());
      pool_.pop_back();
    }
    buffer->resize(frame_bytes_);
    return k;
  }

  void Deliver(int k, std::vector<uint8_t> buffer) {
    {
      std::lock_guard lock(mutex_);
      ready_.emplace(k, std::move(buffer));
    }
    ready_cv_.notify_all();
  }

  // The encoder takes frames in order. Returns false if aborted.
  bool Take(int k, std::vector<uint8_t>* buffer) {
    std::unique_lock lock(mutex_);
    ready_cv_.wait(lock, [&] { return aborted_ || ready_.count(k) > 0; });
    if (aborted_) return false;
    auto it = ready_.find(k);
    *buffer = std::move(it->second);
    ready_.erase(it);
    return true;
  }

  void Release(std::vector<uint8_t> buffer) {
    {
      std::lock_guard lock(mutex_);
      pool_.push_back(std::move(buffer));
      ++next_encode_;
    }
    space_.notify_all();
  }

  // Render threads wait here until all of them have made their contexts: MuJoCo's OpenGL
  // loader rewrites process-wide function pointers in mjr_makeContext.
  bool AllReady(int threads) {
    std::unique_lock lock(mutex_);
    ++ready_threads_;
    space_.notify_all();
    space_.wait(lock, [&] { return aborted_ || ready_threads_ >= threads; });
    return !aborted_;
  }

  void Abort(std::exception_ptr error) {
    {
      std::lock_guard lock(mutex_);
      if (!error_ && error) error_ = error;
      aborted_ = true;
    }
    space_.notify_all();
    ready_cv_.notify_all();
  }

  std::exception_ptr error() {
    std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  const int count_;
  const int capacity_;
  const size_t frame_bytes_;
  const std::function<FrameState(int)> make_state_;
  std::mutex mutex_;
  std::condition_variable space_;
  std::condition_variable ready_cv_;
  int ready_threads_ = 0;
  int next_claim_ = 0;
  int next_encode_ = 0;
  bool aborted_ = false;
  std::exception_ptr error_;
  std::map<int, std::vector<uint8_t>> ready_;
  std::vector<std::vector<uint8_t>> pool_;
};

void CheckDroneNames(const Fleet& fleet, const std::vector<std::string>& telemetry_names) {
  std::vector<std::string> names;
  for (const Drone& d : fleet.drones) names.push_back(d.name);
  if (!telemetry_names.empty() && telemetry_names != names) {
    throw InputError("telemetry: its drones (" + Names(telemetry_names) +
                     ") are not the fleet's (" + Names(names) + ") of " + fleet.source);
  }
}

// One sample of a telemetry to render; *previous is the time of the one before it.
void CheckSample(const Fleet& fleet, const TelemetrySample& s, double* previous) {
  if (static_cast<int>(s.drones.size()) != fleet.size()) {
    throw InputError("telemetry: the sample at t = " + std::to_string(s.t) + " has " +
                     std::to_string(s.drones.size()) + " drones, the fleet " +
                     std::to_string(fleet.size()));
  }
  if (!s.network.empty() && s.network.size() != s.drones.size()) {
    throw InputError("telemetry: the sample at t = " + std::to_string(s.t) + " has " +
                     std::to_string(s.network.size()) + " drones' ages of information for " +
                     std::to_string(s.drones.size()) + " drones");
  }
  for (size_t i = 0; i < s.drones.size(); ++i) {
    const DroneSample& d = s.drones[i];
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.theta)) {
      throw InputError("telemetry: drone " + fleet.drones[i].name +
                       " has a non-finite pose at t = " + std::to_string(s.t));
    }
  }
  if (!std::isfinite(s.t) || s.t < *previous) {
    throw InputError("telemetry: sample times must be finite and non-decreasing (t = " +
                     std::to_string(s.t) + ")");
  }
  *previous = s.t;
}

void CheckSampleCount(long samples) {
  if (samples < 2) {
    throw InputError("telemetry: at least two samples are needed to render a video, got " +
                     std::to_string(samples));
  }
}

// The video's length for a telemetry of this span: --duration, or all of it.
double VideoDuration(double span, const RenderOptions& options) {
  if (options.duration < 0) throw InputError("--duration: must not be negative");
  if (options.duration > 0 && options.duration > span + 0.5 / options.fps) {
    throw InputError("--duration: " + std::to_string(options.duration) +
                     " s is longer than the telemetry (" + std::to_string(span) + " s)");
  }
  return options.duration > 0 ? options.duration : span;
}

int CheckedFrameCount(double duration, double fps) {
  const int count = FrameCount(duration, fps);
  if (count < 1) {
    throw InputError("telemetry: " + std::to_string(duration) +
                     " s is too short for one frame at " + std::to_string(fps) + " fps");
  }
  return count;
}

// One pass over the telemetry, from its start.
struct TelemetryPass {
  std::vector<std::string> drone_names;
  TelemetryWindow::Next next;
};
using OpenTelemetry = std::function<TelemetryPass()>;

OpenTelemetry InMemory(const Telemetry& telemetry) {
  const Telemetry* whole = &telemetry;
  return [whole] {
    auto at = std::make_shared<size_t>(0);
    return TelemetryPass{whole->drone_names, [whole, at](TelemetrySample* sample) {
                           if (*at >= whole->samples.size()) return false;
                           *sample = whole->samples[(*at)++];
                           return true;
                         }};
  };
}

OpenTelemetry FromCsv(const std::string& path) {
  return [path] {
    auto reader = std::make_shared<TelemetryCsvReader>(path);
    return TelemetryPass{reader->drone_names(),
                         [reader](TelemetrySample* sample) { return reader->Next(sample); }};
  };
}

// The first pass: every sample checked, the frame count and the camera of every frame.
struct ReplayPlan {
  double t0 = 0;
  int count = 0;
  std::vector<CameraPose> camera;
  double max_aoi_s = 0;  // the largest age of information in the telemetry (0 without)
};

ReplayPlan PlanReplay(const Fleet& fleet, const OpenTelemetry& open, const RenderOptions& options) {
  ValidateRenderOptions(fleet, options);
  const TelemetryPass pass = open();
  CheckDroneNames(fleet, pass.drone_names);
  double previous = -INFINITY;
  ReplayPlan plan;
  TelemetryWindow window(pass.next, [&](const TelemetrySample& s) {
    CheckSample(fleet, s, &previous);
    for (const DroneNetworkSample& n : s.network) plan.max_aoi_s = std::max(plan.max_aoi_s, n.aoi);
  });
  window.ReadPast(-INFINITY);  // the first sample
  plan.t0 = window.first_time();
  const CameraSettings settings = CameraSettingsFor(fleet, options);
  const double h = kCameraVelocityHalfWindowS;
  const int limit = options.duration > 0 ? FrameCount(options.duration, options.fps) : INT_MAX;
  std::vector<CameraTarget> targets;
  for (int k = 0; k < limit && window.samples_read() > 0; ++k) {
    const double t = plan.t0 + k / options.fps;
    window.ReadPast(t + h);
    if (window.ended()) {
      const double span = window.last_time() - plan.t0;
      if (k >= FrameCount(VideoDuration(span, options), options.fps)) break;
    }
    targets.push_back(CameraTargetAt(window.telemetry(), fleet.offsets, t, plan.t0,
                                     window.last_time(), settings));
    window.DropBefore(t - h);
  }
  window.ReadAll();  // the rest is checked too, before anything is written
  CheckSampleCount(window.samples_read());
  plan.count = CheckedFrameCount(VideoDuration(window.last_time() - plan.t0, options), options.fps);
  FORMATION_DEMAND(static_cast<int>(targets.size()) == plan.count);
  plan.camera = FollowCameraTargets(targets, options.fps, settings);
  return plan;
}

}  // namespace

CameraSettings CameraSettingsFor(const Fleet& fleet, const RenderOptions& options) {
  CameraSettings camera;
  const Eigen::Vector2d& v = fleet.target_velocity;
  camera.azimuth_deg = v.norm() > 1e-9 ? std::atan2(v.y(), v.x()) * 180 / std::numbers::pi : 90;
  camera.elevation_deg = options.camera_elevation_deg;
  camera.fovy_deg = fleet.model ? fleet.model->vis.global.fovy : 45;
  camera.aspect = options.height > 0 ? static_cast<double>(options.width) / options.height : 1;
  if (options.quality.hud) camera.top_reserved = HudHeightFraction(options.height);
  return camera;
}

void ValidateRenderOptions(const Fleet& fleet, const RenderOptions& options) {
  CheckVideoContainer(options.out_path);
  CheckVideoSize(options.width, options.height);
  if (!(options.fps > 0) || options.fps > 1000) {
    throw InputError("--fps: the frame rate must be in (0, 1000], got " +
                     std::to_string(options.fps));
  }
  if (!fleet.model || fleet.size() == 0) throw InputError(fleet.source + ": no drones to render");
  CheckOffscreenBuffer(fleet, options.width, options.height);
  if (options.duration > 0 && FrameCount(options.duration, options.fps) < 1) {
    throw InputError("--duration: " + std::to_string(options.duration) +
                     " s is too short for one frame at " + std::to_string(options.fps) + " fps");
  }
  if (!(options.loss_flash_s > 0) || !(options.aoi_red_s >= 0)) {
    throw InputError("render: the loss flash must last > 0 s and the red age be >= 0 s");
  }
  if (options.render_threads < 0 || options.max_frames_in_flight < 0) {
    throw InputError("render threads and frames in flight must not be negative");
  }
}

namespace {
RenderStats RenderReplay(const Fleet& fleet, const OpenTelemetry& open,
                         const RenderOptions& options);
}  // namespace

int ValidateRenderInput(const Fleet& fleet, const Telemetry& telemetry,
                        const RenderOptions& options) {
  ValidateRenderOptions(fleet, options);
  CheckSampleCount(static_cast<long>(telemetry.samples.size()));
  CheckDroneNames(fleet, telemetry.drone_names);
  double previous = -INFINITY;
  for (const TelemetrySample& s : telemetry.samples) CheckSample(fleet, s, &previous);
  const double span = telemetry.samples.back().t - telemetry.samples.front().t;
  return CheckedFrameCount(VideoDuration(span, options), options.fps);
}

RenderStats RenderVideo(const Fleet& fleet, const Telemetry& telemetry,
                        const RenderOptions& options) {
  ValidateRenderInput(fleet, telemetry, options);
  return RenderReplay(fleet, InMemory(telemetry), options);
}

RenderStats RenderVideoFromCsv(const Fleet& fleet, const std::string& telemetry_csv,
                               const RenderOptions& options) {
  return RenderReplay(fleet, FromCsv(telemetry_csv), options);
}

void ValidateRenderCsv(const Fleet& fleet, const std::string& telemetry_csv,
                       const RenderOptions& options) {
  PlanReplay(fleet, FromCsv(telemetry_csv), options);
}

namespace {

RenderStats RenderReplay(const Fleet& fleet, const OpenTelemetry& open,
                         const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const ReplayPlan plan = PlanReplay(fleet, open, options);
  const int count = plan.count;
  const int threads =
      std::min(count, options.render_threads > 0 ? options.render_threads : DefaultRenderThreads());
  const int capacity =
      options.max_frames_in_flight > 0 ? options.max_frames_in_flight : 2 * threads + 2;

  VideoEncoderOptions encoder_options;
  encoder_options.path = options.out_path;
  encoder_options.width = options.width;
  encoder_options.height = options.height;
  encoder_options.fps = options.fps;
  encoder_options.codec = options.codec;
  encoder_options.preset = options.preset;
  encoder_options.x264_params = options.x264_params;
  encoder_options.crf = options.crf;
  encoder_options.threads = options.encoder_threads;
  encoder_options.input = PixelOrder::kBgr;  // FleetRenderer::ReadPixelsBgr
  VideoEncoder encoder(encoder_options);     // creates the directory and the temporary file

  // The second pass draws: a window of the telemetry from the oldest trail point to the frame.
  const TelemetryPass pass = open();
  TelemetryWindow window(pass.next);
  const double t0 = plan.t0;
  // With events, the graph in force before the first change: the file's, without its reserves.
  const std::vector<std::vector<int>> initial_links =
      InitialMode(fleet.topology, fleet.offsets, fleet.policy).topology.neighbours;
  auto make_state = [&](int k) {
    const double t = t0 + k / options.fps;
    window.ReadPast(t);
    // The mode in force at t: the last change at or before it.
    const EventSummary* mode = nullptr;
    for (const EventSummary& e : options.events) {
      if (e.t <= t + 1e-9) mode = &e;
    }
    FrameState state = MakeFrameState(window.telemetry(), mode ? mode->offsets : fleet.offsets,
                                      fleet.target_velocity, t, plan.camera[k], options.trails);
    if (mode) state.links = &mode->neighbours;
    if (!mode && !options.events.empty()) state.links = &initial_links;
    state.aoi_red_s = options.aoi_red_s > 0 ? options.aoi_red_s : plan.max_aoi_s;
    state.loss_flash = LossFlash(window.telemetry(), t, options.loss_flash_s);
    window.DropBefore(t - std::max(options.trails.length_s, options.loss_flash_s));
    return state;
  };
  FramePipeline pipeline(count, capacity, static_cast<size_t>(options.width) * options.height * 3,
                         make_state);
  auto render_loop = [&] {
    std::unique_ptr<OsMesaContext> context;
    std::unique_ptr<FleetRenderer> renderer;
    try {
      {
        std::lock_guard lock(GlSetupMutex());
        context = std::make_unique<OsMesaContext>(options.width, options.height);
        renderer =
            std::make_unique<FleetRenderer>(fleet, options.width, options.height, options.quality);
      }
      std::vector<uint8_t> buffer;
      FrameState state;
      if (pipeline.AllReady(threads)) {
        for (int k; (k = pipeline.Claim(&buffer, &state)) >= 0;) {
          renderer->Render(state);
          renderer->ReadPixelsBgr(buffer.data());
          pipeline.Deliver(k, std::move(buffer));
          buffer = {};
        }
      }
    } catch (...) {
      pipeline.Abort(std::current_exception());
    }
    std::lock_guard lock(GlSetupMutex());
    renderer.reset();
    context.reset();
  };
  std::vector<std::thread> workers;
  struct Joiner {
    FramePipeline& pipeline;
    std::vector<std::thread>& workers;
    ~Joiner() {
      pipeline.Abort(nullptr);  // no-op after a normal run: every frame is claimed
      for (std::thread& w : workers) w.join();
    }
  } joiner{pipeline, workers};
  for (int i = 0; i < threads; ++i) workers.emplace_back(render_loop);

  Progress progress(count, options.progress_label, options.progress);
  auto first_frame = start;
  double encode_cpu_seconds = 0;
  std::thread encoding([&] {
    LowerThreadPriority(options.encoder_niceness);
    const double cpu_start = ThreadCpuSeconds();
    std::vector<uint8_t> frame;
    try {
      for (int k = 0; k < count; ++k) {
        if (!pipeline.Take(k, &frame)) break;
        encoder.AddFrame(frame.data(), /*bottom_up=*/true);
        pipeline.Release(std::move(frame));
        if (k == 0) first_frame = std::chrono::steady_clock::now();
        progress.Update(k + 1);
      }
    } catch (...) {
      pipeline.Abort(std::current_exception());
    }
    encode_cpu_seconds = ThreadCpuSeconds() - cpu_start;
  });
  encoding.join();
  if (std::exception_ptr error = pipeline.error()) std::rethrow_exception(error);
  encoder.Finish();
  RenderStats stats;
  stats.frames = encoder.frames();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.fps = stats.seconds > 0 ? stats.frames / stats.seconds : 0;
  stats.startup_seconds = std::chrono::duration<double>(first_frame - start).count();
  const double steady = stats.seconds - stats.startup_seconds;
  stats.steady_fps = steady > 0 && stats.frames > 1 ? (stats.frames - 1) / steady : stats.fps;
  stats.encode_cpu_seconds = encode_cpu_seconds;
  progress.Finish(options.out_path);
  return stats;
}

}  // namespace

}  // namespace formation
