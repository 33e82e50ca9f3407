// H.264 in MP4 (yuv420p, faststart) with FFmpeg's libraries, written atomically: frames go to a
// hidden temporary file beside the output, renamed over the output by Finish(). An encoder that
// is destroyed before Finish() (an exception, a failed run) deletes its temporary file, so the
// requested name never holds a broken MP4.
#ifndef FORMATION_RENDER_VIDEO_ENCODER_H_
#define FORMATION_RENDER_VIDEO_ENCODER_H_

#include <cstdint>
#include <memory>
#include <string>

namespace formation {

// The byte order of the 3-byte pixels given to VideoEncoder::AddFrame.
enum class PixelOrder { kRgb, kBgr };

struct VideoEncoderOptions {
  std::string path;  // the final MP4
  int width = 1280;  // even
  int height = 720;  // even
  double fps = 30;
  std::string codec = "libx264";
  std::string preset = "ultrafast";       // x264 preset
  std::string x264_params = "deblock=1";  // x264 options on top of the preset
  int crf = 23;                           // x264 constant rate factor: 0 lossless .. 51 worst
  int threads = 0;                        // encoder threads; 0 = let the encoder choose
  PixelOrder input = PixelOrder::kRgb;
};

// Checks the video size: positive and even (yuv420p halves the chroma planes). Throws
// InputError naming --width/--height.
void CheckVideoSize(int width, int height);

// The encoder writes H.264 in an MP4 container, whatever the name says: a name that does not end
// in .mp4 (any case) would be a lie (an .avi holding MP4), so it is refused. Throws InputError
// naming `flag`.
void CheckVideoContainer(const std::string& path, const std::string& flag = "--out");

// Creates the output's directory if it is missing and returns the temporary path beside the
// output. Throws InputError naming the path when the directory cannot be created or the path
// is a directory.
std::string PrepareOutputPath(const std::string& path);

class VideoEncoder {
 public:
  // Opens the encoder and the temporary file. Throws InputError for a bad size or output path,
  // std::runtime_error when FFmpeg lacks the codec or fails.
  explicit VideoEncoder(const VideoEncoderOptions& options);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Encodes one frame of width * height * 3 bytes in the options' pixel order. bottom_up: rows
  // are in OpenGL's order (the last row is the top of the picture); they are flipped on the way
  // into the encoder.
  void AddFrame(const uint8_t* pixels, bool bottom_up);
  // Flushes the encoder, finishes the MP4 and renames it to the output path.
  void Finish();

  int frames() const;
  const std::string& temp_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace formation

#endif  // FORMATION_RENDER_VIDEO_ENCODER_H_
