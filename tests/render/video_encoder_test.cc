// The H.264/MP4 encoder on synthetic frames (no OpenGL), decoded back with ffprobe/ffmpeg.
#include "video_encoder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "base/errors.h"
#include "image.h"
#include "support/render_test_util.h"

namespace formation {
namespace {

using testing::TempDir;

// A frame in OpenGL's row order (bottom-up): the picture's top half red, bottom half blue.
std::vector<uint8_t> RedOverBlueBottomUp(int width, int height) {
  std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row) {  // row 0 is the bottom of the picture
    const bool top_half = row >= height / 2;
    for (int x = 0; x < width; ++x) {
      uint8_t* p = &rgb[(static_cast<size_t>(row) * width + x) * 3];
      p[0] = top_half ? 220 : 20;
      p[1] = 20;
      p[2] = top_half ? 20 : 220;
    }
  }
  return rgb;
}

VideoEncoderOptions Options(const std::string& path) {
  VideoEncoderOptions options;
  options.path = path;
  options.width = 64;
  options.height = 48;
  options.fps = 30;
  return options;
}

void Encode(const VideoEncoderOptions& options, int frames, bool bottom_up) {
  VideoEncoder encoder(options);
  const std::vector<uint8_t> rgb = RedOverBlueBottomUp(options.width, options.height);
  for (int i = 0; i < frames; ++i) encoder.AddFrame(rgb.data(), bottom_up);
  encoder.Finish();
}

bool TopIsRed(const RgbImage& image) {
  const uint8_t* top = image.at(image.width / 2, 2);
  const uint8_t* bottom = image.at(image.width / 2, image.height - 3);
  return top[0] > 150 && top[2] < 80 && bottom[2] > 150 && bottom[0] < 80;
}

TEST(VideoEncoderTest, WritesH264Yuv420pMp4WithEveryFrame) {
  TempDir dir("video_encoder_test");
  Encode(Options(dir / "a.mp4"), 12, true);
  const auto probe = testing::ProbeVideo(dir / "a.mp4");
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("width"), "64");
  EXPECT_EQ(probe.at("height"), "48");
  EXPECT_EQ(probe.at("nb_read_frames"), "12");
}

TEST(VideoEncoderTest, BottomUpFramesComeOutTheRightWayUp) {
  TempDir dir("video_encoder_test");
  Encode(Options(dir / "a.mp4"), 3, /*bottom_up=*/true);
  const RgbImage frame = testing::DecodeFrame(dir / "a.mp4", 0, dir / "a.ppm");
  ASSERT_EQ(frame.width, 64);
  EXPECT_TRUE(TopIsRed(frame));
}

TEST(VideoEncoderTest, UnflippedFramesFailTheOrientationCheck) {
  TempDir dir("video_encoder_test");
  Encode(Options(dir / "a.mp4"), 3, /*bottom_up=*/false);  // GL rows taken as top-down
  const RgbImage frame = testing::DecodeFrame(dir / "a.mp4", 0, dir / "a.ppm");
  ASSERT_EQ(frame.width, 64);
  EXPECT_FALSE(TopIsRed(frame));
}

// The same picture with each pixel's bytes reversed: what FleetRenderer::ReadPixelsBgr gives.
std::vector<uint8_t> ToBgr(std::vector<uint8_t> rgb) {
  for (size_t p = 0; p < rgb.size(); p += 3) std::swap(rgb[p], rgb[p + 2]);
  return rgb;
}

RgbImage EncodeOneFrame(const TempDir& dir, PixelOrder order, const std::vector<uint8_t>& pixels) {
  VideoEncoderOptions options = Options(dir / "a.mp4");
  options.input = order;
  VideoEncoder encoder(options);
  encoder.AddFrame(pixels.data(), /*bottom_up=*/true);
  encoder.Finish();
  return testing::DecodeFrame(dir / "a.mp4", 0, dir / "a.ppm");
}

TEST(VideoEncoderTest, BgrFramesKeepTheirColours) {
  TempDir dir("video_encoder_test");
  const RgbImage frame = EncodeOneFrame(dir, PixelOrder::kBgr, ToBgr(RedOverBlueBottomUp(64, 48)));
  ASSERT_EQ(frame.width, 64);
  EXPECT_TRUE(TopIsRed(frame));
}

TEST(VideoEncoderTest, BgrFramesTakenAsRgbFailTheColourCheck) {
  TempDir dir("video_encoder_test");
  const RgbImage frame = EncodeOneFrame(dir, PixelOrder::kRgb, ToBgr(RedOverBlueBottomUp(64, 48)));
  ASSERT_EQ(frame.width, 64);
  EXPECT_FALSE(TopIsRed(frame));
}

TEST(VideoEncoderTest, OutputAppearsOnlyWhenFinished) {
  TempDir dir("video_encoder_test");
  const std::string out = dir / "a.mp4";
  std::string temp;
  {
    VideoEncoder encoder(Options(out));
    temp = encoder.temp_path();
    EXPECT_EQ(std::filesystem::path(temp).parent_path(), dir.path());
    const std::vector<uint8_t> rgb = RedOverBlueBottomUp(64, 48);
    encoder.AddFrame(rgb.data(), true);
    EXPECT_TRUE(std::filesystem::exists(temp));
    EXPECT_FALSE(std::filesystem::exists(out));
    encoder.Finish();
  }
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(temp));
}

TEST(VideoEncoderTest, AnAbandonedEncoderLeavesNoFile) {
  TempDir dir("video_encoder_test");
  { std::ofstream(dir / "a.mp4") << "an older video"; }
  {
    VideoEncoder encoder(Options(dir / "a.mp4"));
    const std::vector<uint8_t> rgb = RedOverBlueBottomUp(64, 48);
    encoder.AddFrame(rgb.data(), true);
  }                                // destroyed without Finish: a failed run
  EXPECT_EQ(dir.CountFiles(), 1);  // the old file is untouched, no temporary file is left
  std::ifstream in(dir / "a.mp4");
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "an older video");
}

TEST(VideoEncoderTest, CreatesAMissingOutputFolder) {
  TempDir dir("video_encoder_test");
  Encode(Options(dir / "out/videos/a.mp4"), 2, true);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out/videos/a.mp4"));
}

TEST(VideoEncoderTest, AFolderThatCannotBeCreatedIsAnInputError) {
  TempDir dir("video_encoder_test");
  { std::ofstream(dir / "file") << "x"; }
  const std::string out = dir / "file/a.mp4";
  try {
    VideoEncoder encoder(Options(out));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.CountFiles(), 1);
}

TEST(VideoEncoderTest, ADirectoryAsOutputIsAnInputError) {
  TempDir dir("video_encoder_test");
  std::filesystem::create_directories(dir / "a.mp4");
  EXPECT_THROW(VideoEncoder(Options(dir / "a.mp4")), InputError);
}

TEST(VideoEncoderTest, OddSizesAreInputErrorsNamingTheFlags) {
  TempDir dir("video_encoder_test");
  for (auto [w, h] : {std::pair{65, 48}, std::pair{64, 47}, std::pair{0, 48}}) {
    VideoEncoderOptions options = Options(dir / "a.mp4");
    options.width = w;
    options.height = h;
    try {
      VideoEncoder encoder(options);
      FAIL() << "expected InputError for " << w << "x" << h;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--width/--height"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(dir.CountFiles(), 0);
}

TEST(VideoEncoderTest, AMissingEncoderIsAClearError) {
  TempDir dir("video_encoder_test");
  VideoEncoderOptions options = Options(dir / "a.mp4");
  options.codec = "no_such_encoder";
  try {
    VideoEncoder encoder(options);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_encoder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not available"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.CountFiles(), 0);
}

}  // namespace
}  // namespace formation
