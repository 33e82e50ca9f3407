// The demo video: replays a Telemetry of a fleet with MuJoCo's renderer (OSMesa, headless) and
// encodes it to H.264/MP4. Frame k shows the telemetry at t0 + k / fps, linearly interpolated.
//
// Frames are rendered on render threads (one OSMesa context each; frames depend only on the
// telemetry, so several threads can render in parallel) and encoded in order on an encoding
// thread while the next ones render, with a bounded number of frames in flight. The MP4 appears
// under options.out_path only when it is complete.
//
// The encoding thread runs niced (RenderOptions::encoder_niceness). A frame of llvmpipe has
// serial stretches (scene update, draw calls, read-back) in which its raster threads leave a
// core idle; a niced encoder works in those gaps instead of preempting a raster thread, which
// holds up the whole frame (docs/rendering.md has the paired runs of bench/render_bench.cc).
#ifndef FORMATION_RENDER_RENDER_VIDEO_H_
#define FORMATION_RENDER_RENDER_VIDEO_H_

#include <string>

#include "fleet/model.h"
#include "fleet_renderer.h"
#include "flight/run_summary.h"
#include "flight/telemetry.h"
#include "frame_plan.h"
#include "progress.h"

namespace formation {

struct RenderOptions {
  std::string out_path;   // the MP4; a missing directory is created
  double fps = 30;        // frames per second of simulated time (and of the video)
  int width = 1280;       // even, <= the model's <visual><global offwidth>
  int height = 720;       // even, <= offheight
  double duration = 0;    // seconds from the start of the telemetry; 0 = all of it
  RenderQuality quality;  // default: no multisampling, no shadows (see fleet_renderer.h)
  TrailSettings trails;
  // Over packets, the age of information drawn red on the links (fleet_renderer.h): the network's
  // worst-case age when it has one (render sets it from the flight, link.h); 0: the largest age
  // in the telemetry.
  double aoi_red_s = 0;
  // How long a receiver's in-links glow after a packet on them was lost: render sets one
  // broadcast period, 1/f, so that a link glows for the fraction of the time its loss rate says.
  double loss_flash_s = kLossFlashS;
  double camera_elevation_deg = -55;
  // The encoder competes with the renderer for two cores, so it is the cheapest x264 that
  // still looks right: ultrafast with the deblocking filter back (no blocking at crf 23),
  // Constrained Baseline (costs and sizes: docs/rendering.md).
  std::string codec = "libx264";
  std::string preset = "ultrafast";
  std::string x264_params = "deblock=1";
  int crf = 23;
  // One x264 thread, on the niced encoding thread: x264's own frame threads (3 + lookahead on
  // two cores) cost more CPU and compete with llvmpipe at normal priority.
  int encoder_threads = 1;
  int encoder_niceness = 10;     // added to the encoding thread's nice value; 0 = none
  int render_threads = 0;        // parallel OSMesa contexts; 0 = auto (1 on two cores)
  int max_frames_in_flight = 0;  // rendered but not yet encoded; 0 = 2 per render thread + 2
  ProgressMode progress = ProgressMode::kAuto;
  std::string progress_label = "render";
  // The flight's changes of mode (its summary's events): from each on, the video draws its slots
  // and its repaired graph's links, and greys the drones whose telemetry status is not active.
  std::vector<EventSummary> events;
};

struct RenderStats {
  int frames = 0;
  double seconds = 0;             // wall time, all of it
  double fps = 0;                 // frames / seconds
  double startup_seconds = 0;     // until the first frame was encoded (contexts, shaders, encoder)
  double steady_fps = 0;          // the frames after the first / the time after the first
  double encode_cpu_seconds = 0;  // CPU time of the encoding thread (conversion + x264 + MP4)
};

// Renders and encodes the video. Throws InputError for bad input (size, fps, duration, output
// path, a telemetry that does not match the fleet, a too-small offscreen buffer) before any
// work is done, std::runtime_error for internal failures (OpenGL, FFmpeg, missing encoder).
RenderStats RenderVideo(const Fleet& fleet, const Telemetry& telemetry,
                        const RenderOptions& options);

// The same from a telemetry CSV (telemetry.h), in memory that does not grow with its length:
// the file is read twice as a stream, once to check every row and plan the camera (before the
// video file is created), once to draw, keeping only the samples the trails and the camera of
// the frame being made need. The frames are those RenderVideo makes of ReadTelemetryCsv(path).
RenderStats RenderVideoFromCsv(const Fleet& fleet, const std::string& telemetry_csv,
                               const RenderOptions& options);
// The checks of RenderVideoFromCsv's first pass alone (InputError as it throws them), with no
// file made: render runs them on the flight's telemetry before it writes any output.
void ValidateRenderCsv(const Fleet& fleet, const std::string& telemetry_csv,
                       const RenderOptions& options);

// The checks of RenderVideo that need no telemetry (size, fps, the fleet, its offscreen
// buffer): a command can make them before it flies or creates any folder.
void ValidateRenderOptions(const Fleet& fleet, const RenderOptions& options);

// The input checks of RenderVideo, without rendering. Returns the number of frames.
int ValidateRenderInput(const Fleet& fleet, const Telemetry& telemetry,
                        const RenderOptions& options);

// The camera settings RenderVideo uses for this fleet and these options.
CameraSettings CameraSettingsFor(const Fleet& fleet, const RenderOptions& options);

}  // namespace formation

#endif  // FORMATION_RENDER_RENDER_VIDEO_H_
