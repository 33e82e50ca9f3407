#include "viewer_recording.h"

#include <climits>
#include <cmath>

#include "base/errors.h"
#include "frame_plan.h"

namespace formation {

ViewerRecording::ViewerRecording(const std::string& path, int width, int height, double fps,
                                 double duration)
    : width_(width),
      height_(height),
      fps_(fps),
      per_flight_(std::isfinite(duration) ? FrameCount(duration, fps) : INT_MAX) {
  CheckVideoContainer(path, "--record");
  if (width % 2 != 0 || height % 2 != 0) {
    throw InputError(
        "--width/--height: a recorded window must have an even size (H.264 in "
        "yuv420p), got " +
        std::to_string(width) + "x" + std::to_string(height));
  }
  if (!(fps > 0) || fps > 1000) {
    throw InputError("--fps: the frame rate must be in (0, 1000], got " + std::to_string(fps));
  }
  VideoEncoderOptions options;  // the video's encoder settings (render_video.h)
  options.path = path;
  options.width = width;
  options.height = height;
  options.fps = fps;
  options.threads = 1;
  options.input = PixelOrder::kBgr;
  encoder_ = std::make_unique<VideoEncoder>(options);
}

double ViewerRecording::next_t() const { return k_ < per_flight_ ? k_ / fps_ : INFINITY; }

void ViewerRecording::Add(const std::uint8_t* bgr) {
  encoder_->AddFrame(bgr, /*bottom_up=*/true);
  ++k_;
}

void ViewerRecording::Finish() { encoder_->Finish(); }

}  // namespace formation
