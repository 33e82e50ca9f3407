// render_bench: frame rate of the demo-video pipeline (parallel render + read-back + H.264
// encode, exactly as RenderVideo runs it) against bare rendering of the same scene (scene
// update, mjr_render and mjr_readPixels in a loop on one OSMesa context, nothing encoded).
//
//   build-render/bench/render_bench [--frames 900] [--repeats 3] [--width 1280 --height 720]
//
// The two are measured alternately, --repeats times; each pipeline run is compared with the bare
// run before it and the median ratio reported (with the ratio of the medians). Besides wall
// frame rates it reports CPU time per frame (all threads): on a machine busy with other work the
// wall rates only show the share of the CPU this process got, while CPU time per frame still
// shows the work done. Timing is reported, never asserted.
#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "base/errors.h"
#include "fleet/model.h"
#include "fleet_renderer.h"
#include "flight/simulation.h"
#include "frame_plan.h"
#include "osmesa_context.h"
#include "render_video.h"
#include "synthetic_telemetry.h"

namespace formation {
namespace {

// CPU time of the whole process (all threads) [s].
double ProcessCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// CPU time of the calling thread [s].
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double LoadAverage() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct Measurement {
  double fps = 0;            // wall
  double cpu_ms = 0;         // CPU time per frame, all threads
  double caller_cpu_ms = 0;  // of which on the calling thread
  double steady_fps = 0;     // pipeline: after the first frame
  double startup_s = 0;      // pipeline: until the first frame
  double encode_cpu_ms = 0;  // pipeline: of which on the encoding thread
  double read_rgb_ms = 0;    // bare: mjr_readPixels of one frame
  double read_bgr_ms = 0;    // bare: FleetRenderer::ReadPixelsBgr of the same frame
};

// Bare rendering: one context, frames rendered and read back, nothing else. The context and
// the first frame (llvmpipe compiles its shaders) are not timed.
Measurement Bare(const Fleet& fleet, const Telemetry& telemetry, const RenderOptions& options,
                 int frames) {
  OsMesaContext context(options.width, options.height);
  FleetRenderer renderer(fleet, options.width, options.height, options.quality);
  const double t0 = telemetry.samples.front().t;
  const std::vector<CameraPose> camera = PlanCamera(telemetry, fleet.offsets, t0, options.fps,
                                                    frames, CameraSettingsFor(fleet, options));
  std::vector<unsigned char> rgb(static_cast<size_t>(options.width) * options.height * 3);
  auto frame = [&](int k) {
    renderer.Render(MakeFrameState(telemetry, fleet.offsets, fleet.target_velocity,
                                   t0 + k / options.fps, camera[k], options.trails));
    renderer.ReadPixels(rgb.data());
  };
  frame(0);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ProcessCpuSeconds(), caller_start = ThreadCpuSeconds();
  for (int k = 1; k < frames; ++k) frame(k);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Measurement m;
  m.fps = (frames - 1) / seconds;
  m.cpu_ms = 1e3 * (ProcessCpuSeconds() - cpu_start) / (frames - 1);
  m.caller_cpu_ms = 1e3 * (ThreadCpuSeconds() - caller_start) / (frames - 1);
  m.steady_fps = m.fps;
  // The pipeline reads back BGR instead (ReadPixelsBgr): time both on the last frame, so that
  // the comparison shows the pipeline's read-back is no cheaper than the bare one.
  constexpr int kReads = 50;
  const auto rgb_start = std::chrono::steady_clock::now();
  for (int i = 0; i < kReads; ++i) renderer.ReadPixels(rgb.data());
  const auto bgr_start = std::chrono::steady_clock::now();
  for (int i = 0; i < kReads; ++i) renderer.ReadPixelsBgr(rgb.data());
  const auto end = std::chrono::steady_clock::now();
  m.read_rgb_ms = 1e3 * std::chrono::duration<double>(bgr_start - rgb_start).count() / kReads;
  m.read_bgr_ms = 1e3 * std::chrono::duration<double>(end - bgr_start).count() / kReads;
  return m;
}

Measurement Pipeline(const Fleet& fleet, const Telemetry& telemetry, const RenderOptions& options) {
  const double cpu_start = ProcessCpuSeconds();
  const RenderStats stats = RenderVideo(fleet, telemetry, options);
  Measurement m;
  m.fps = stats.fps;
  m.cpu_ms = 1e3 * (ProcessCpuSeconds() - cpu_start) / stats.frames;
  m.steady_fps = stats.steady_fps;
  m.startup_s = stats.startup_seconds;
  m.encode_cpu_ms = 1e3 * stats.encode_cpu_seconds / stats.frames;
  return m;
}

int Main(int argc, char** argv) {
  CLI::App app{"Frame rate of the demo-video pipeline against bare mjr_render + mjr_readPixels"};
  std::string model = std::string(FORMATION_SOURCE_DIR) + "/models/pentagon5.xml";
  RenderOptions options;
  options.progress = ProgressMode::kNone;
  int frames = 900;
  int repeats = 3;
  bool synthetic = false;
  bool skip_bare = false, skip_pipeline = false;
  std::string out;
  app.add_option("--model", model, "Fleet MJCF")->capture_default_str();
  app.add_option("--width", options.width)->capture_default_str();
  app.add_option("--height", options.height)->capture_default_str();
  app.add_option("--fps", options.fps)->capture_default_str();
  app.add_option("--frames", frames, "Frames in each measurement")->capture_default_str();
  app.add_option("--repeats", repeats, "Alternating bare/pipeline measurements")
      ->capture_default_str();
  app.add_option("--render-threads", options.render_threads, "0 = auto")->capture_default_str();
  app.add_option("--frames-in-flight", options.max_frames_in_flight, "0 = auto")
      ->capture_default_str();
  app.add_option("--multisamples", options.quality.multisamples)->capture_default_str();
  app.add_flag("--shadows", options.quality.shadows);
  app.add_flag("--skybox", options.quality.skybox);
  app.add_flag("--trilinear", options.quality.trilinear_textures);
  app.add_flag("!--no-markers", options.quality.markers, "No trails, ghosts, marker discs");
  app.add_flag("!--no-hud", options.quality.hud);
  app.add_option("--trail-length", options.trails.length_s, "Trail history [s]")
      ->capture_default_str();
  app.add_option("--preset", options.preset, "x264 preset")->capture_default_str();
  app.add_option("--crf", options.crf, "x264 constant rate factor")->capture_default_str();
  app.add_option("--x264-params", options.x264_params, "x264 options on top of the preset")
      ->capture_default_str();
  app.add_option("--encoder-threads", options.encoder_threads, "x264 threads; 0 = x264's choice")
      ->capture_default_str();
  app.add_option("--encoder-niceness", options.encoder_niceness,
                 "Added to the encoding thread's nice value")
      ->capture_default_str();
  app.add_flag("--synthetic", synthetic, "Synthetic telemetry instead of the simulation");
  app.add_flag("--skip-bare", skip_bare, "Only measure the pipeline");
  app.add_flag("--skip-pipeline", skip_pipeline, "Only measure bare rendering");
  app.add_option("--out", out, "Keep the pipeline's video here (default: a temporary file)");
  CLI11_PARSE(app, argc, argv);
  if (frames < 2 || repeats < 1) {
    std::cerr << "render_bench: --frames must be >= 2 and --repeats >= 1\n";
    return 2;
  }

  const Fleet fleet = LoadFleet(model);
  const double seconds = frames / options.fps + 0.1;
  Telemetry telemetry;
  if (synthetic) {
    telemetry = SyntheticConvergingTelemetry(fleet, seconds);
  } else {
    SimulationOptions simulation;
    simulation.duration_s = seconds;
    telemetry = Simulate(fleet, simulation).telemetry;
  }
  options.duration = frames / options.fps;
  const std::string temp =
      (std::filesystem::temp_directory_path() / "formation_render_bench.mp4").string();
  options.out_path = out.empty() ? temp : out;
  const char* lp = std::getenv("LP_NUM_THREADS");

  std::printf(
      "render_bench: %s, %dx%d, %d frames x %d, multisamples %d, shadows %s, x264 %s "
      "crf %d %s, %d encoder thread(s) at nice +%d, %s telemetry, LP_NUM_THREADS=%s, %u cores, "
      "load average %.2f\n",
      model.c_str(), options.width, options.height, frames, repeats, options.quality.multisamples,
      options.quality.shadows ? "on" : "off", options.preset.c_str(), options.crf,
      options.x264_params.c_str(), options.encoder_threads, options.encoder_niceness,
      synthetic ? "synthetic" : "simulated", lp ? lp : "(unset)",
      std::thread::hardware_concurrency(), LoadAverage());
  std::vector<double> bare_fps, bare_cpu, pipe_fps, pipe_steady, pipe_cpu;
  for (int r = 0; r < repeats; ++r) {
    if (!skip_bare) {
      const Measurement m = Bare(fleet, telemetry, options, frames);
      bare_fps.push_back(m.fps);
      bare_cpu.push_back(m.cpu_ms);
      std::printf(
          "  bare     #%d: %6.1f fps  %5.1f ms CPU/frame (%.1f on the rendering thread, "
          "%.1f on llvmpipe's); read-back RGB %.2f ms, BGR %.2f ms\n",
          r + 1, m.fps, m.cpu_ms, m.caller_cpu_ms, m.cpu_ms - m.caller_cpu_ms, m.read_rgb_ms,
          m.read_bgr_ms);
    }
    if (!skip_pipeline) {
      const Measurement m = Pipeline(fleet, telemetry, options);
      pipe_fps.push_back(m.fps);
      pipe_steady.push_back(m.steady_fps);
      pipe_cpu.push_back(m.cpu_ms);
      std::printf(
          "  pipeline #%d: %6.1f fps  %5.1f ms CPU/frame (%.1f on the encoding thread)  (%.1f fps "
          "after a %.2f s start)\n",
          r + 1, m.fps, m.cpu_ms, m.encode_cpu_ms, m.steady_fps, m.startup_s);
    }
    std::fflush(stdout);
  }
  if (!skip_bare) {
    std::printf(
        "bare     (mjv_updateScene + mjr_render + mjr_readPixels, 1 context): "
        "%6.1f fps  %5.1f ms CPU/frame\n",
        Median(bare_fps), Median(bare_cpu));
  }
  if (!skip_pipeline) {
    std::printf(
        "pipeline (RenderVideo: parallel render + read-back + encode, to MP4):  "
        "%6.1f fps  %5.1f ms CPU/frame; %.1f fps after set-up\n",
        Median(pipe_fps), Median(pipe_cpu), Median(pipe_steady));
  }
  if (!skip_bare && !skip_pipeline) {
    // This VM's speed drifts by a third over minutes: each pipeline run is compared with the
    // bare run just before it, and the median of those ratios is the figure. Bare rendering
    // leaves its set-up (context, shader compilation, first frame) untimed; the like-for-like
    // pipeline rate is the one after its first frame.
    std::vector<double> steady, overall;
    for (int r = 0; r < repeats; ++r) {
      steady.push_back(100 * pipe_steady[r] / bare_fps[r]);
      overall.push_back(100 * pipe_fps[r] / bare_fps[r]);
    }
    auto range = [](const std::vector<double>& v) {
      return std::pair(*std::min_element(v.begin(), v.end()),
                       *std::max_element(v.begin(), v.end()));
    };
    std::printf(
        "pipeline / bare, both after set-up: %.0f %% (median of %d adjacent pairs, %.0f-%.0f %%)\n",
        Median(steady), repeats, range(steady).first, range(steady).second);
    std::printf("pipeline / bare, pipeline set-up included: %.0f %% (median, %.0f-%.0f %%)\n",
                Median(overall), range(overall).first, range(overall).second);
  }
  std::printf("load average at the end: %.2f\n", LoadAverage());
  if (out.empty()) std::filesystem::remove(temp);
  return 0;
}

}  // namespace
}  // namespace formation

int main(int argc, char** argv) {
  try {
    return formation::Main(argc, argv);
  } catch (const formation::InputError& e) {
    std::cerr << "render_bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "render_bench: " << e.what() << "\n";
    return 1;
  }
}
