// --record: the window's frames into an MP4 through the video's encoder (video_encoder.h: the
// same H.264, written to a temporary file and renamed when complete).
//
// The video runs in simulated time, like `render`'s: frame k of a flight shows it at t = k / fps,
// for k < FrameCount(duration, fps), so a flight flown to its end is FrameCount(duration, fps)
// frames whatever the speed it was watched at; paused, nothing is recorded; a reset starts the
// next flight's frames at its t = 0, after the last one's. The window is drawn at each of those
// times (and read back before it is shown), so what is recorded is what the window showed; at a
// speed the renderer cannot keep up with, the flight slows down rather than drop frames.
#ifndef FORMATION_RENDER_VIEWER_RECORDING_H_
#define FORMATION_RENDER_VIEWER_RECORDING_H_

#include <cstdint>
#include <memory>
#include <string>

#include "video_encoder.h"

namespace formation {

class ViewerRecording {
 public:
  // Checks --record's name (.mp4) and the size (even), opens the encoder. InputError naming the
  // flag.
  ViewerRecording(const std::string& path, int width, int height, double fps, double duration);
  // The time of the next frame in the current flight [s]; infinite once it has all its frames.
  double next_t() const;
  // Frame next_t(): width * height * 3 bytes of BGR, rows bottom-up (FleetRenderer::ReadPixelsBgr).
  void Add(const std::uint8_t* bgr);
  // A reset: the next flight's frames start at its t = 0.
  void NewFlight() { k_ = 0; }
  // Finishes the MP4 and renames it into place.
  void Finish();
  int frames() const { return encoder_->frames(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  double fps_;
  int per_flight_;  // FrameCount(duration, fps)
  int k_ = 0;       // the next frame of this flight
  std::unique_ptr<VideoEncoder> encoder_;
};

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_RECORDING_H_
