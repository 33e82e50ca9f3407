#include "render_video.h"

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>
#include <vector>

#include "errors.h"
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
  FramePipeline(int count, int capacity, size_t frame_bytes)
      : count_(count), capacity_(capacity), frame_bytes_(frame_bytes) {}

  // A render thread claims the next frame; waits while `capacity` frames are ahead of the
  // encoder. Returns -1 when there is nothing left or the run is aborted.
  int Claim(std::vector<uint8_t>* buffer) {
    std::unique_lock lock(mutex_);
    if (aborted_ || next_claim_ >= count_) return -1;
    const int k = next_claim_++;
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
  if (options.render_threads < 0 || options.max_frames_in_flight < 0) {
    throw InputError("render threads and frames in flight must not be negative");
  }
}

int ValidateRenderInput(const Fleet& fleet, const Telemetry& telemetry,
                        const RenderOptions& options) {
  ValidateRenderOptions(fleet, options);
  if (telemetry.samples.size() < 2) {
    throw InputError("telemetry: at least two samples are needed to render a video, got " +
                     std::to_string(telemetry.samples.size()));
  }
  std::vector<std::string> names;
  for (const Drone& d : fleet.drones) names.push_back(d.name);
  if (!telemetry.drone_names.empty() && telemetry.drone_names != names) {
    throw InputError("telemetry: its drones (" + Names(telemetry.drone_names) +
                     ") are not the fleet's (" + Names(names) + ") of " + fleet.source);
  }
  double previous = -INFINITY;
  for (const TelemetrySample& s : telemetry.samples) {
    if (static_cast<int>(s.drones.size()) != fleet.size()) {
      throw InputError("telemetry: the sample at t = " + std::to_string(s.t) + " has " +
                       std::to_string(s.drones.size()) + " drones, the fleet " +
                       std::to_string(fleet.size()));
    }
    for (size_t i = 0; i < s.drones.size(); ++i) {
      const DroneSample& d = s.drones[i];
      if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.theta)) {
        throw InputError("telemetry: drone " + names[i] +
                         " has a non-finite pose at t = " + std::to_string(s.t));
      }
    }
    if (!std::isfinite(s.t) || s.t < previous) {
      throw InputError("telemetry: sample times must be finite and non-decreasing (t = " +
                       std::to_string(s.t) + ")");
    }
    previous = s.t;
  }
  const double span = telemetry.samples.back().t - telemetry.samples.front().t;
  double duration = span;
  if (options.duration > 0) {
    if (options.duration > span + 0.5 / options.fps) {
      throw InputError("--duration: " + std::to_string(options.duration) +
                       " s is longer than the telemetry (" + std::to_string(span) + " s)");
    }
    duration = options.duration;
  } else if (options.duration < 0) {
    throw InputError("--duration: must not be negative");
  }
  const int count = FrameCount(duration, options.fps);
  if (count < 1) {
    throw InputError("telemetry: " + std::to_string(duration) +
                     " s is too short for one frame at " + std::to_string(options.fps) + " fps");
  }
  return count;
}

RenderStats RenderVideo(const Fleet& fleet, const Telemetry& telemetry,
                        const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int count = ValidateRenderInput(fleet, telemetry, options);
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

  const double t0 = telemetry.samples.front().t;
  const std::vector<CameraPose> camera = PlanCamera(telemetry, fleet.offsets, t0, options.fps,
                                                    count, CameraSettingsFor(fleet, options));

  FramePipeline pipeline(count, capacity, static_cast<size_t>(options.width) * options.height * 3);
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
      if (pipeline.AllReady(threads)) {
        for (int k; (k = pipeline.Claim(&buffer)) >= 0;) {
          const double t = t0 + k / options.fps;
          renderer->Render(MakeFrameState(telemetry, fleet.offsets, fleet.target_velocity, t,
                                          camera[k], options.trails));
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

}  // namespace formation
