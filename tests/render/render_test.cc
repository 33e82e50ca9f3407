// The demo video end to end: a 3 s, 320x240, 30 fps render of the pentagon fleet, decoded back
// with ffprobe/ffmpeg. Each check has a twin that shows it fails on a broken input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "base/errors.h"
#include "fleet/model.h"
#include "fleet_renderer.h"
#include "flight/telemetry.h"
#include "image.h"
#include "osmesa_context.h"
#include "render_video.h"
#include "support/render_test_util.h"
#include "synthetic_telemetry.h"

namespace formation {
namespace {

using testing::CountPixels;
using testing::DecodeFrame;
using testing::Hsv;
using testing::TempDir;

const std::string kModel = std::string(FORMATION_SOURCE_DIR) + "/models/pentagon5.xml";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RenderOptions SmallOptions(const std::string& out) {
  RenderOptions options;
  options.out_path = out;
  options.width = 320;
  options.height = 240;
  options.fps = 30;
  options.progress = ProgressMode::kNone;
  return options;
}

double HueOf(const Rgba& c) { return testing::ToHsv(c[0], c[1], c[2]).h; }

std::vector<int> DronePixels(const RgbImage& image, const std::vector<Rgba>& colours) {
  std::vector<int> counts;
  for (const Rgba& c : colours) {
    const double hue = HueOf(c);
    counts.push_back(CountPixels(image, 0, 0, image.width, image.height,
                                 [&](const Hsv& p) { return testing::IsDronePixel(p, hue); }));
  }
  return counts;
}

int TintPixels(const RgbImage& image, const std::vector<Rgba>& colours) {
  int n = 0;
  for (const Rgba& c : colours) {
    const double hue = HueOf(c);
    n += CountPixels(image, 0, 0, image.width, image.height,
                     [&](const Hsv& p) { return testing::IsTintPixel(p, hue); });
  }
  return n;
}

std::string Counts(const std::vector<int>& counts) {
  std::string s;
  for (int c : counts) s += std::to_string(c) + " ";
  return s;
}

// The fleet and a synthetic 3 s telemetry of it, shared by the tests. (ctest runs each test in
// its own process, so the one expensive render, the demo video, is a single test.)
class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fleet_ = new Fleet(LoadFleet(kModel));
    telemetry_ = new Telemetry(SyntheticConvergingTelemetry(*fleet_, 3.0));
  }
  static void TearDownTestSuite() {
    delete telemetry_;
    delete fleet_;
  }

  TempDir dir_{"render_test"};
  static inline Fleet* fleet_ = nullptr;
  static inline Telemetry* telemetry_ = nullptr;
};

TEST_F(RenderTest, DemoVideoDecodesToTheExpectedFrames) {
  const std::string video = dir_ / "out/demo.mp4";  // out/ does not exist yet
  RenderVideo(*fleet_, *telemetry_, SmallOptions(video));

  {
    SCOPED_TRACE("ffprobe: h264, yuv420p, 320x240, 90 frames");
    const auto probe = testing::ProbeVideo(video);
    EXPECT_EQ(probe.count("codec_name") ? probe.at("codec_name") : "", "h264");
    EXPECT_EQ(probe.count("pix_fmt") ? probe.at("pix_fmt") : "", "yuv420p");
    EXPECT_EQ(probe.count("width") ? probe.at("width") : "", "320");
    EXPECT_EQ(probe.count("height") ? probe.at("height") : "", "240");
    EXPECT_EQ(probe.count("nb_read_frames") ? probe.at("nb_read_frames") : "", "90");
  }
  {
    SCOPED_TRACE("the missing folder was created and holds only the video");
    int entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "out")) {
      EXPECT_EQ(e.path().filename(), "demo.mp4");
      ++entries;
    }
    EXPECT_EQ(entries, 1);
  }
  const RgbImage first = DecodeFrame(video, 0, dir_ / "first.ppm");
  const RgbImage last = DecodeFrame(video, 89, dir_ / "last.ppm");
  ASSERT_EQ(first.width, 320);
  ASSERT_EQ(last.width, 320);
  {
    SCOPED_TRACE("not blank");
    EXPECT_TRUE(testing::LooksRendered(first));
    EXPECT_TRUE(testing::LooksRendered(last));
  }
  const std::vector<Rgba> colours = DroneColours(*fleet_);
  {
    SCOPED_TRACE("every drone is visible in the first and the last frame");
    const std::vector<int> in_first = DronePixels(first, colours);
    const std::vector<int> in_last = DronePixels(last, colours);
    for (size_t i = 0; i < colours.size(); ++i) {
      EXPECT_GE(in_first[i], 30) << fleet_->drones[i].name << ", first: " << Counts(in_first);
      EXPECT_GE(in_last[i], 30) << fleet_->drones[i].name << ", last: " << Counts(in_last);
    }
  }
  {
    SCOPED_TRACE("the right way up: the HUD is at the top-left");
    EXPECT_TRUE(testing::HudAtTopLeft(first));
    EXPECT_TRUE(testing::HudAtTopLeft(last));
  }
  {
    SCOPED_TRACE("the trails grow");
    const int in_first = TintPixels(first, colours), in_last = TintPixels(last, colours);
    EXPECT_GT(in_last, in_first + 400) << "tint pixels: first " << in_first << ", last " << in_last;
  }
}

// The replay from a CSV streams it (constant memory) and makes the frames of the same
// telemetry read whole: the first, a middle and the last frame decode to the same pixels.
TEST_F(RenderTest, ReplayFromTheCsvMakesTheFramesOfTheWholeTelemetry) {
  const std::string csv = dir_ / "run.csv";
  WriteTelemetryCsv(*telemetry_, csv);
  RenderOptions options = SmallOptions(dir_ / "streamed.mp4");
  options.width = 160;
  options.height = 120;
  options.fps = 10;
  RenderVideoFromCsv(*fleet_, csv, options);
  options.out_path = dir_ / "whole.mp4";
  RenderVideo(*fleet_, ReadTelemetryCsv(csv), options);
  for (int frame : {0, 15, 29}) {
    const RgbImage streamed =
        DecodeFrame(dir_ / "streamed.mp4", frame, dir_ / ("s" + std::to_string(frame) + ".ppm"));
    const RgbImage whole =
        DecodeFrame(dir_ / "whole.mp4", frame, dir_ / ("w" + std::to_string(frame) + ".ppm"));
    ASSERT_FALSE(whole.pixels.empty()) << frame;
    EXPECT_TRUE(streamed.pixels == whole.pixels) << "frame " << frame;
  }
}

// Twin: a CSV whose rows go back in time is refused, naming it, before the video is created.
TEST_F(RenderTest, ReplayFromABrokenCsvIsRefusedBeforeTheVideo) {
  Telemetry broken = *telemetry_;
  std::swap(broken.samples[100], broken.samples[200]);
  const std::string csv = dir_ / "run.csv";
  WriteTelemetryCsv(broken, csv);
  RenderOptions options = SmallOptions(dir_ / "v.mp4");
  try {
    RenderVideoFromCsv(*fleet_, csv, options);
    ADD_FAILURE() << "rendered a CSV whose times go back";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-decreasing"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "v.mp4"));
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_.path()))
    entries += !e.is_directory();
  EXPECT_EQ(entries, 1);  // the CSV alone
}

// The synthetic flight as if over packets: every drone's age at `aoi` s, and each drone's loss
// count rising at t = loss_at (none if negative).
Telemetry WithNetwork(const Telemetry& telemetry, double aoi, double loss_at) {
  Telemetry out = telemetry;
  out.packets = true;
  for (TelemetrySample& s : out.samples) {
    s.network.assign(s.drones.size(), {aoi, loss_at >= 0 && s.t >= loss_at ? 1 : 0});
  }
  return out;
}

// Saturated yellow to orange pixels (hues 42 to 75 degrees): the links at half the red age.
int LinkPixels(const RgbImage& image) {
  return CountPixels(image, 0, 0, image.width, image.height, [](const Hsv& p) {
    return p.h >= 42 && p.h <= 75 && p.s > 0.6 && p.v > 0.45;
  });
}

int WhitePixels(const RgbImage& image) {
  return CountPixels(image, 0, 0, image.width, image.height,
                     [](const Hsv& p) { return p.v > 0.9 && p.s < 0.12; });
}

// Over packets each in-link is drawn in its age's colour, and glows after a loss; without the
// network (the twin) there are no links.
TEST_F(RenderTest, LinksShowTheAgeOfInformationAndFlashOnALoss) {
  RenderOptions options = SmallOptions("");
  options.fps = 10;
  options.duration = 1.0;
  options.aoi_red_s = 0.2;
  options.loss_flash_s = 0.05;
  auto frame = [&](const Telemetry& telemetry, const std::string& name) {
    options.out_path = dir_ / (name + ".mp4");
    RenderVideo(*fleet_, telemetry, options);
    return DecodeFrame(options.out_path, 5, dir_ / (name + ".ppm"));
  };
  const double t5 = telemetry_->samples.front().t + 0.5;  // frame 5
  const RgbImage plain = frame(*telemetry_, "plain");
  const RgbImage links = frame(WithNetwork(*telemetry_, 0.1, -1), "links");
  const RgbImage flash = frame(WithNetwork(*telemetry_, 0.1, t5 - 0.01), "flash");
  ASSERT_FALSE(plain.pixels.empty() || links.pixels.empty() || flash.pixels.empty());
  EXPECT_GT(LinkPixels(links), LinkPixels(plain) + 150)
      << "link pixels " << LinkPixels(links) << " against " << LinkPixels(plain);
  EXPECT_GT(WhitePixels(flash), WhitePixels(links) + 150)
      << "white pixels " << WhitePixels(flash) << " against " << WhitePixels(links);
  EXPECT_EQ(AgeColour(0)[1], AgeColour(-1)[1]);  // fresh and clamped below
  EXPECT_GT(AgeColour(0)[1], AgeColour(0)[0]);   // green ...
  EXPECT_GT(AgeColour(1)[0], AgeColour(1)[1]);   // ... to red
}

// Saturated red pixels (hue within 12 degrees of 0): the collision markers.
int RedPixels(const RgbImage& image) {
  return CountPixels(image, 0, 0, image.width, image.height, [](const Hsv& p) {
    return (p.h <= 12 || p.h >= 348) && p.s > 0.7 && p.v > 0.5;
  });
}

// Two drones closer than the sum of their collision radii are marked in red; the twin, the same
// frame with every drone apart, has no such marks.
TEST_F(RenderTest, ACollidingPairIsMarkedInRed) {
  RenderOptions options = SmallOptions("");
  options.fps = 10;
  options.duration = 1.0;
  auto frame = [&](const Telemetry& telemetry, const std::string& name) {
    options.out_path = dir_ / (name + ".mp4");
    RenderVideo(*fleet_, telemetry, options);
    return DecodeFrame(options.out_path, 5, dir_ / (name + ".ppm"));
  };
  Telemetry colliding = *telemetry_;
  for (TelemetrySample& s : colliding.samples) {
    s.drones[1].x = s.drones[0].x + 1.5;  // 1.5 m apart: the standard drones overlap below 4.7 m
    s.drones[1].y = s.drones[0].y;
  }
  const RgbImage plain = frame(*telemetry_, "plain");
  const RgbImage marked = frame(colliding, "marked");
  ASSERT_FALSE(plain.pixels.empty() || marked.pixels.empty());
  EXPECT_GT(RedPixels(marked), RedPixels(plain) + 100)
      << "red pixels " << RedPixels(marked) << " against " << RedPixels(plain);
}

// One frame of the renderer on an OSMesa context, read back (rows bottom-up, as drawn).
RgbImage RenderOne(FleetRenderer& renderer, const FrameState& state) {
  renderer.Render(state);
  RgbImage image;
  image.width = renderer.width();
  image.height = renderer.height();
  image.pixels.resize(static_cast<size_t>(image.width) * image.height * 3);
  renderer.ReadPixels(image.pixels.data());
  return image;
}

// The viewer's selection (FrameState::selected), drawn by the video's renderer: a white ring and,
// reading continuously, the selected drone's in-links in the colour of tau(t). The twin, the same
// frame with nothing selected, has neither.
TEST_F(RenderTest, ASelectedDroneIsRingedAndItsInLinksAreDrawnWithoutPackets) {
  OsMesaContext context(320, 240);
  FleetRenderer renderer(*fleet_, 320, 240);
  RenderOptions options = SmallOptions("");
  Telemetry telemetry = *telemetry_;
  for (TelemetrySample& s : telemetry.samples) s.tau = 0.1;  // yellow at a red age of 0.2 s
  const double t = telemetry.samples.front().t + 1.0;
  const auto camera =
      PlanCamera(telemetry, fleet_->offsets, t, 30, 1, CameraSettingsFor(*fleet_, options));
  FrameState state = MakeFrameState(telemetry, fleet_->offsets, fleet_->target_velocity, t,
                                    camera[0], options.trails);
  state.aoi_red_s = 0.2;
  const RgbImage plain = RenderOne(renderer, state);
  state.selected = 1;  // d2 hears d3 and d5
  const RgbImage selected = RenderOne(renderer, state);
  EXPECT_GT(LinkPixels(selected), LinkPixels(plain) + 50)
      << "link pixels " << LinkPixels(selected) << " against " << LinkPixels(plain);
  EXPECT_GT(WhitePixels(selected), WhitePixels(plain) + 50)
      << "white pixels " << WhitePixels(selected) << " against " << WhitePixels(plain);
}

// A flight with events: a drone whose status is failed is drawn grey (its colour gone, the others
// kept), and the mode's graph is drawn without packets. The twin: with every drone active, its
// colour is there and no link is drawn.
TEST_F(RenderTest, AFailedDroneIsGreyAndTheRepairedLinksAreDrawn) {
  OsMesaContext context(320, 240);
  FleetRenderer renderer(*fleet_, 320, 240);
  RenderOptions options = SmallOptions("");
  Telemetry telemetry = *telemetry_;
  for (TelemetrySample& s : telemetry.samples) s.tau = 0.1;  // yellow links at a red age of 0.2 s
  const double t = telemetry.samples.front().t + 1.0;
  const auto camera =
      PlanCamera(telemetry, fleet_->offsets, t, 30, 1, CameraSettingsFor(*fleet_, options));
  FrameState state = MakeFrameState(telemetry, fleet_->offsets, fleet_->target_velocity, t,
                                    camera[0], options.trails);
  state.aoi_red_s = 0.2;
  const RgbImage active = RenderOne(renderer, state);
  const std::vector<int> before = DronePixels(active, DroneColours(*fleet_));
  state.sample.status.assign(5, 0);
  state.sample.status[2] = 1;  // d3 failed
  const RgbImage failed = RenderOne(renderer, state);
  const std::vector<int> after = DronePixels(failed, DroneColours(*fleet_));
  EXPECT_GT(before[2], 30) << Counts(before);
  EXPECT_LT(after[2], 0.1 * before[2]) << Counts(after);
  EXPECT_GT(after[0], 0.5 * before[0]) << Counts(after);
  // The pentagon's graph after d3 fails: d2 and d5 hear d4.
  const std::vector<std::vector<int>> repaired = {{1}, {4, 3}, {}, {0}, {3}};
  state.links = &repaired;
  const RgbImage linked = RenderOne(renderer, state);
  EXPECT_GT(LinkPixels(linked), LinkPixels(failed) + 50)
      << "link pixels " << LinkPixels(linked) << " against " << LinkPixels(failed);
}

// Picking: the ray through the picture's centre meets the drones' plane at the camera's look-at
// point, and a drone there is the one DroneAt finds; the twin, the camera on empty ground, finds
// none.
TEST_F(RenderTest, PickingFindsTheDroneUnderThePoint) {
  OsMesaContext context(320, 240);
  FleetRenderer renderer(*fleet_, 320, 240);
  RenderOptions options = SmallOptions("");
  const double t = telemetry_->samples.front().t + 1.0;
  auto camera =
      PlanCamera(*telemetry_, fleet_->offsets, t, 30, 1, CameraSettingsFor(*fleet_, options))[0];
  FrameState state = MakeFrameState(*telemetry_, fleet_->offsets, fleet_->target_velocity, t,
                                    camera, options.trails);
  for (int drone : {0, 3}) {
    state.camera.lookat = {state.sample.drones[drone].x, state.sample.drones[drone].y};
    renderer.Render(state);
    const std::optional<Eigen::Vector2d> centre = renderer.PlanePoint(0.5, 0.5);
    ASSERT_TRUE(centre.has_value());
    EXPECT_LT((*centre - state.camera.lookat).norm(), 1e-3 * state.camera.distance);
    EXPECT_EQ(renderer.DroneAt(0.5, 0.5), drone);
  }
  state.camera.lookat += Eigen::Vector2d(400, -400);
  renderer.Render(state);
  EXPECT_EQ(renderer.DroneAt(0.5, 0.5), -1);
  // Above the horizon the ray never meets the plane.
  state.camera.elevation_deg = -5;
  renderer.Render(state);
  EXPECT_FALSE(renderer.PlanePoint(0.5, 1.0).has_value());
}

TEST_F(RenderTest, ProbeCheckFailsOnAFileThatIsNoVideo) {
  { std::ofstream(dir_ / "not_a_video.mp4") << "not a video"; }
  EXPECT_EQ(testing::ProbeVideo(dir_ / "not_a_video.mp4").count("codec_name"), 0u);
  EXPECT_TRUE(DecodeFrame(dir_ / "not_a_video.mp4", 0, dir_ / "nav.ppm").pixels.empty());
}

TEST_F(RenderTest, BlankCheckFailsOnAUniformFrame) {
  RgbImage grey;
  grey.width = 320;
  grey.height = 240;
  grey.pixels.assign(320 * 240 * 3, 128);
  EXPECT_FALSE(testing::LooksRendered(grey));
}

TEST_F(RenderTest, OrientationCheckFailsOnTheUnflippedReadPixels) {
  // A frame as mjr_readPixels returns it (rows bottom-up) fails the check; flipped, it passes.
  OsMesaContext context(320, 240);
  FleetRenderer renderer(*fleet_, 320, 240);
  RenderOptions options = SmallOptions("");
  const auto camera =
      PlanCamera(*telemetry_, fleet_->offsets, 0, 30, 1, CameraSettingsFor(*fleet_, options));
  renderer.Render(MakeFrameState(*telemetry_, fleet_->offsets, fleet_->target_velocity, 0,
                                 camera[0], options.trails));
  RgbImage frame;
  frame.width = 320;
  frame.height = 240;
  frame.pixels.resize(320 * 240 * 3);
  renderer.ReadPixels(frame.pixels.data());
  EXPECT_TRUE(testing::LooksRendered(frame));
  EXPECT_FALSE(testing::HudAtTopLeft(frame));
  FlipRows(frame);
  EXPECT_TRUE(testing::HudAtTopLeft(frame));
}

TEST_F(RenderTest, BgrReadBackIsTheRgbReadBackWithRedAndBlueSwapped) {
  // 322 px rows are 966 bytes, not a multiple of OpenGL's default 4-byte row alignment; with
  // multisamples the buffer has to be resolved first, as mjr_readPixels does.
  constexpr int kWidth = 322, kHeight = 240;
  for (int multisamples : {0, 4}) {
    SCOPED_TRACE("multisamples " + std::to_string(multisamples));
    OsMesaContext context(kWidth, kHeight);
    RenderQuality quality;
    quality.multisamples = multisamples;
    FleetRenderer renderer(*fleet_, kWidth, kHeight, quality);
    RenderOptions options = SmallOptions("");
    options.width = kWidth;
    const auto camera =
        PlanCamera(*telemetry_, fleet_->offsets, 0, 30, 1, CameraSettingsFor(*fleet_, options));
    renderer.Render(MakeFrameState(*telemetry_, fleet_->offsets, fleet_->target_velocity, 0,
                                   camera[0], options.trails));
    const size_t bytes = static_cast<size_t>(kWidth) * kHeight * 3;
    std::vector<unsigned char> rgb(bytes + 3, 0xAB), bgr(bytes + 3, 0xAB);  // + a guard pixel
    renderer.ReadPixels(rgb.data());
    renderer.ReadPixelsBgr(bgr.data());
    std::vector<unsigned char> swapped = bgr;
    for (size_t p = 0; p < bytes; p += 3) std::swap(swapped[p], swapped[p + 2]);
    EXPECT_TRUE(swapped == rgb) << "the BGR read-back is not the RGB one with R and B swapped";
    EXPECT_EQ(bgr[bytes], 0xAB) << "the read-back wrote past the frame";
    // The twin: without the swap they differ (the frame has colour), so the check can fail.
    EXPECT_FALSE(bgr == rgb);
  }
}

TEST_F(RenderTest, DroneCheckFailsWhenTheDronesAreGrey) {
  // The same fleet with every material grey: no pixel has a drone's colour.
  std::string xml = ReadFile(kModel);
  for (int i = 1; i <= 5; ++i) {
    const std::string name = "<material name=\"d" + std::to_string(i) + "\" rgba=\"";
    const size_t at = xml.find(name);
    ASSERT_NE(at, std::string::npos);
    xml.replace(at + name.size(), xml.find('"', at + name.size()) - at - name.size(),
                "0.5 0.5 0.5 1");
  }
  const Fleet grey = FleetFromModel(CompileMjcfString(xml, "grey.xml"), "grey.xml");
  RenderOptions options = SmallOptions(dir_ / "grey.mp4");
  options.duration = 1.0 / 30;
  RenderVideo(grey, *telemetry_, options);
  const RgbImage frame = DecodeFrame(options.out_path, 0, dir_ / "grey.ppm");
  ASSERT_TRUE(testing::LooksRendered(frame));
  const std::vector<int> counts = DronePixels(frame, DroneColours(*fleet_));
  for (size_t i = 0; i < counts.size(); ++i) {
    EXPECT_LT(counts[i], 30) << fleet_->drones[i].name << ": " << Counts(counts);
  }
}

TEST_F(RenderTest, TrailCheckFailsWithoutTrails) {
  RenderOptions options = SmallOptions(dir_ / "no_trails.mp4");
  options.trails.length_s = 0;
  options.fps = 3;  // 9 frames over the same 3 s: the last one at 2.67 s
  RenderVideo(*fleet_, *telemetry_, options);
  const RgbImage first = DecodeFrame(options.out_path, 0, dir_ / "nt_first.ppm");
  const RgbImage last = DecodeFrame(options.out_path, 8, dir_ / "nt_last.ppm");
  ASSERT_EQ(last.width, 320);
  const std::vector<Rgba> colours = DroneColours(*fleet_);
  EXPECT_LE(TintPixels(last, colours), TintPixels(first, colours) + 400);
}

int DifferentValues(const RgbImage& a, const RgbImage& b) {
  if (a.pixels.size() != b.pixels.size()) return 1 << 30;
  int n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) n += std::abs(a.pixels[i] - b.pixels[i]) > 8;
  return n;
}

TEST_F(RenderTest, ParallelRenderThreadsKeepTheFramesInOrder) {
  // Two OSMesa contexts render alternate frames; the encoder must still get them in order.
  RenderOptions one = SmallOptions(dir_ / "one_thread.mp4");
  one.duration = 0.5;
  one.render_threads = 1;
  RenderOptions two = one;
  two.out_path = dir_ / "two_threads.mp4";
  two.render_threads = 2;
  RenderVideo(*fleet_, *telemetry_, one);
  RenderVideo(*fleet_, *telemetry_, two);
  EXPECT_EQ(testing::ProbeVideo(two.out_path).at("nb_read_frames"), "15");
  const RgbImage one7 = DecodeFrame(one.out_path, 7, dir_ / "one7.ppm");
  const RgbImage one8 = DecodeFrame(one.out_path, 8, dir_ / "one8.ppm");
  const RgbImage two8 = DecodeFrame(two.out_path, 8, dir_ / "two8.ppm");
  ASSERT_EQ(one8.width, 320);
  EXPECT_LT(DifferentValues(one8, two8), 50);
  // The twin: neighbouring frames do differ, so a swap would be seen.
  EXPECT_GT(DifferentValues(one7, one8), 500);
}

TEST_F(RenderTest, OutputUnderARegularFileIsAnInputErrorAndWritesNothing) {
  TempDir dir("render_test_unwritable");
  { std::ofstream(dir / "file") << "not a folder"; }
  const std::string out = dir / "file/videos/demo.mp4";
  try {
    RenderVideo(*fleet_, *telemetry_, SmallOptions(out));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.CountFiles(), 1);  // only "file"
}

TEST_F(RenderTest, ModelWithATooSmallOffscreenBufferIsRejected) {
  std::string xml = ReadFile(kModel);
  const std::string global = "offwidth=\"1920\" offheight=\"1080\"";
  ASSERT_NE(xml.find(global), std::string::npos);
  xml.replace(xml.find(global), global.size(), "offwidth=\"640\" offheight=\"480\"");
  const Fleet small =
      FleetFromModel(CompileMjcfString(xml, "small_buffer.xml"), "small_buffer.xml");
  TempDir dir("render_test_small");
  RenderOptions options = SmallOptions(dir / "demo.mp4");
  options.width = 1280;
  options.height = 720;
  try {
    RenderVideo(small, *telemetry_, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("small_buffer.xml"), std::string::npos) << message;
    EXPECT_NE(message.find("offwidth"), std::string::npos) << message;
    EXPECT_NE(message.find("1280x720"), std::string::npos) << message;
  }
  EXPECT_EQ(dir.CountFiles(), 0);
  // Its twin: the same model renders at a size that fits its buffer.
  options.width = 640;
  options.height = 480;
  options.duration = 1.0 / 30;
  RenderVideo(small, *telemetry_, options);
  EXPECT_TRUE(std::filesystem::is_regular_file(options.out_path));
}

TEST_F(RenderTest, OddSizeIsAnInputErrorNamingTheFlags) {
  TempDir dir("render_test_odd");
  RenderOptions options = SmallOptions(dir / "demo.mp4");
  options.width = 321;
  try {
    RenderVideo(*fleet_, *telemetry_, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--width/--height"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.CountFiles(), 0);
}

TEST_F(RenderTest, TelemetryOfAnotherFleetIsAnInputError) {
  Telemetry other = *telemetry_;
  other.drone_names = {"a", "b", "c", "d", "e"};
  TempDir dir("render_test_other");
  EXPECT_THROW(RenderVideo(*fleet_, other, SmallOptions(dir / "demo.mp4")), InputError);
  other = *telemetry_;
  for (auto& sample : other.samples) sample.drones.pop_back();
  EXPECT_THROW(RenderVideo(*fleet_, other, SmallOptions(dir / "demo.mp4")), InputError);
  EXPECT_EQ(dir.CountFiles(), 0);
}

TEST_F(RenderTest, DurationLongerThanTheTelemetryIsAnInputError) {
  TempDir dir("render_test_duration");
  RenderOptions options = SmallOptions(dir / "demo.mp4");
  options.duration = 10;
  EXPECT_THROW(RenderVideo(*fleet_, *telemetry_, options), InputError);
  EXPECT_EQ(dir.CountFiles(), 0);
}

}  // namespace
}  // namespace formation
