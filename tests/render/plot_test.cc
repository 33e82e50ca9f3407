#include "plot.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "base/errors.h"
#include "flight/telemetry.h"
#include "support/temp_dir.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

// Five drones starting where the paper's do and converging onto a 20 m pentagon that flies at
// 50 m/s along 45 deg; the error decays as exp(-t / 0.6 s). Delay tau = 0.15 sin^2(2t).
FigureInputs SyntheticRun(double duration_s = 4.0, double dt = 0.02) {
  const double kPi = std::numbers::pi;
  const Eigen::Vector2d target = 50.0 * Eigen::Vector2d(std::cos(kPi / 4), std::sin(kPi / 4));
  const std::vector<Eigen::Vector2d> starts = {{10, 590}, {8, 610}, {6, 700}, {10, 630}, {9, 550}};
  const Eigen::Vector2d centre0(0, 620);
  const double decay = 0.6;
  FigureInputs in;
  in.target_velocity = target;
  // The pentagon's drone materials, as the summary carries them (255 x rgba).
  in.colours = {{230, 51, 51}, {242, 153, 26}, {51, 191, 64}, {51, 115, 242}, {179, 77, 217}};
  for (int i = 0; i < 5; ++i) {
    const double angle = kPi / 2 + 2 * kPi * i / 5;
    in.offsets.push_back(20.0 * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    in.telemetry.drone_names.push_back("d" + std::to_string(i + 1));
  }
  for (int k = 0; k * dt <= duration_s + 1e-9; ++k) {
    const double t = k * dt;
    TelemetrySample sample;
    sample.t = t;
    sample.tau = 0.15 * std::pow(std::sin(2 * t), 2);
    sample.min_clearance = std::nan("");  // unknown, as read from an old CSV: no separation.png
    for (int i = 0; i < 5; ++i) {
      const Eigen::Vector2d error0 = starts[i] - centre0 - in.offsets[i];
      const Eigen::Vector2d p =
          centre0 + target * t + in.offsets[i] + error0 * std::exp(-t / decay);
      const Eigen::Vector2d v = target - error0 / decay * std::exp(-t / decay);
      DroneSample d;
      d.x = p.x();
      d.y = p.y();
      d.v = v.norm();
      d.theta = std::atan2(v.y(), v.x());
      sample.drones.push_back(d);
    }
    in.telemetry.samples.push_back(sample);
  }
  return in;
}

using formation::testing::TempDir;

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// Width and height from the IHDR chunk; pixels decoded by ffmpeg (exits non-zero on a bad PNG).
Image DecodePng(const std::string& path) {
  Image image;
  std::ifstream file(path, std::ios::binary);
  unsigned char header[24] = {};
  file.read(reinterpret_cast<char*>(header), sizeof header);
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!file || !std::equal(signature, signature + 8, header) ||
      std::string(reinterpret_cast<char*>(header) + 12, 4) != "IHDR") {
    ADD_FAILURE() << path << ": not a PNG";
    return image;
  }
  auto be32 = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  image.width = be32(16);
  image.height = be32(20);
  const std::string command =
      "ffmpeg -nostdin -v error -i '" + path + "' -f rawvideo -pix_fmt rgb24 -";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run ffmpeg";
    return image;
  }
  unsigned char buffer[1 << 16];
  size_t got;
  while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    image.rgb.insert(image.rgb.end(), buffer, buffer + got);
  }
  EXPECT_EQ(pclose(pipe), 0) << "ffmpeg could not decode " << path;
  return image;
}

// Pixels within `tolerance` (per channel) of `colour`.
size_t CountNear(const Image& image, std::array<std::uint8_t, 3> colour, int tolerance) {
  size_t count = 0;
  for (size_t p = 0; p + 2 < image.rgb.size(); p += 3) {
    if (std::abs(image.rgb[p] - colour[0]) <= tolerance &&
        std::abs(image.rgb[p + 1] - colour[1]) <= tolerance &&
        std::abs(image.rgb[p + 2] - colour[2]) <= tolerance) {
      ++count;
    }
  }
  return count;
}

void ExpectReadableFigure(const std::string& path, bool has_drone_curves, const FigureInputs& in) {
  SCOPED_TRACE(path);
  ASSERT_TRUE(fs::is_regular_file(path));
  const Image image = DecodePng(path);
  ASSERT_EQ(image.width, kFigureWidth);
  ASSERT_EQ(image.height, kFigureHeight);
  ASSERT_EQ(image.rgb.size(), size_t{3} * kFigureWidth * kFigureHeight);
  const size_t pixels = size_t{kFigureWidth} * kFigureHeight;
  const size_t white = CountNear(image, {255, 255, 255}, 0);
  EXPECT_EQ(image.rgb[0], 255);  // white background in the corner
  EXPECT_GT(pixels - white, pixels / 50) << "almost blank";
  EXPECT_LT(pixels - white, pixels / 2) << "mostly ink";
  std::set<unsigned> colours;
  for (size_t p = 0; p + 2 < image.rgb.size(); p += 3) {
    colours.insert(image.rgb[p] << 16 | image.rgb[p + 1] << 8 | image.rgb[p + 2]);
  }
  EXPECT_GT(colours.size(), 50u);
  EXPECT_GT(CountNear(image, {0, 0, 0}, 40), 2000u) << "no axes or text";
  if (has_drone_curves) {
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_GT(CountNear(image, DroneColour(in, i), 10), 150u) << "drone " << i << "'s colour";
    }
  }
}

TEST(PlotTest, WritesFiveReadableFigures) {
  TempDir tmp{"plot_test"};
  const fs::path out = tmp.path() / "nested" / "figures";  // created on demand
  ::testing::internal::CaptureStdout();
  const FigureInputs in = SyntheticRun();
  const std::vector<std::string> paths = WriteFigures(in, out.string());
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "") << "PLplot wrote to stdout";
  const std::vector<std::string> names = {"trajectories.png", "speed.png", "heading.png",
                                          "formation_error.png", "delay.png"};
  ASSERT_EQ(paths.size(), names.size());
  for (size_t k = 0; k < names.size(); ++k) {
    EXPECT_EQ(fs::path(paths[k]), out / names[k]);
    ExpectReadableFigure(paths[k], names[k] != "delay.png", in);
  }
  // No temporary files left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 5);
}

// A run that measured separation (every CSV since the min_clearance column) gets a sixth figure:
// the clearance over time, with the margin dashed; an old CSV without the column, none (above).
TEST(PlotTest, TheClearanceColumnAddsTheSeparationFigure) {
  TempDir tmp{"plot_test"};
  FigureInputs in = SyntheticRun();
  for (TelemetrySample& sample : in.telemetry.samples) sample.min_clearance = 20 - 4 * sample.t;
  in.safety_margin_m = 0.5;
  const std::vector<std::string> paths = WriteFigures(in, tmp.path().string());
  ASSERT_EQ(paths.size(), 6u);
  EXPECT_EQ(fs::path(paths.back()), tmp.path() / "separation.png");
  ExpectReadableFigure(paths.back(), false, in);
}

// A fleet over packets at 20 Hz: each drone's age a sawtooth from 10 ms, one loss in ten.
FigureInputs SyntheticPacketRun() {
  FigureInputs in = SyntheticRun(2.0, 0.01);
  in.telemetry.packets = true;
  for (TelemetrySample& sample : in.telemetry.samples) {
    const long k = std::lround(sample.t / 0.05);
    for (int i = 0; i < 5; ++i) {
      const bool lost = (k + 2 * i) % 10 == 0;
      const double age = 0.01 + std::fmod(sample.t, 0.05) + (lost ? 0.05 : 0.0);
      sample.network.push_back({age, (k + 2 * i) / 10});
    }
  }
  in.worst_case_age_s = 0.18;
  return in;
}

TEST(PlotTest, OverPacketsASixthFigureShowsTheAgeOfInformation) {
  TempDir tmp{"plot_test"};
  const FigureInputs in = SyntheticPacketRun();
  const std::vector<std::string> paths = WriteFigures(in, tmp.path().string());
  ASSERT_EQ(paths.size(), 6u);
  EXPECT_EQ(fs::path(paths[5]), tmp.path() / "age_of_information.png");
  ExpectReadableFigure(paths[5], true, in);
  // The twin: the same flight without its network has the five figures only.
  FigureInputs continuous = in;
  continuous.telemetry.packets = false;
  for (TelemetrySample& sample : continuous.telemetry.samples) sample.network.clear();
  TempDir other{"plot_test"};
  EXPECT_EQ(WriteFigures(continuous, other.path().string()).size(), 5u);
  // A sample without its ages is refused before any figure.
  FigureInputs broken = in;
  broken.telemetry.samples[7].network.clear();
  TempDir third{"plot_test"};
  EXPECT_THROW(WriteFigures(broken, third.path().string()), InputError);
  EXPECT_TRUE(fs::is_empty(third.path()));
}

TEST(PlotTest, SerializesConcurrentCallsAndRewrites) {
  TempDir tmp{"plot_test"};
  const FigureInputs in = SyntheticRun(1.0, 0.05);
  std::vector<std::string> a, b;
  std::thread first([&] { a = WriteFigures(in, (tmp.path() / "a").string()); });
  std::thread second([&] { b = WriteFigures(in, (tmp.path() / "b").string()); });
  first.join();
  second.join();
  ASSERT_EQ(a.size(), 5u);
  ASSERT_EQ(b.size(), 5u);
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(fs::file_size(a[k]), fs::file_size(b[k])) << a[k];
  }
  // Over existing figures, again on the same thread: streams were ended cleanly.
  EXPECT_EQ(WriteFigures(in, (tmp.path() / "a").string()), a);
  EXPECT_GT(fs::file_size(a[0]), 1000u);
}

TEST(PlotTest, DivergedSamplesDoNotBreakThePlots) {
  TempDir tmp{"plot_test"};
  FigureInputs in = SyntheticRun(1.0, 0.05);
  in.telemetry.samples[5].drones[2].x = NAN;
  in.telemetry.samples[6].drones[1].v = INFINITY;
  in.telemetry.samples.back().drones[0].theta = NAN;
  const auto paths = WriteFigures(in, tmp.path().string());
  ASSERT_EQ(paths.size(), 5u);
  for (const auto& path : paths) EXPECT_GT(fs::file_size(path), 1000u) << path;
}

TEST(PlotTest, OutDirUnderARegularFileIsAnInputErrorAndWritesNothing) {
  TempDir tmp{"plot_test"};
  const fs::path file = tmp.path() / "not_a_folder";
  std::ofstream(file) << "x";
  const std::string out = (file / "figures").string();
  try {
    WriteFigures(SyntheticRun(1.0, 0.1), out);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
  }
  for (const auto& entry : fs::recursive_directory_iterator(tmp.path())) {
    EXPECT_NE(entry.path().extension(), ".png") << entry.path();
  }
}

TEST(PlotTest, InconsistentInputsAreInputErrors) {
  TempDir tmp{"plot_test"};
  FigureInputs in = SyntheticRun(1.0, 0.1);
  in.offsets.pop_back();
  EXPECT_THROW(WriteFigures(in, tmp.path().string()), InputError);
  in = SyntheticRun(1.0, 0.1);
  in.telemetry.samples[3].drones.pop_back();
  EXPECT_THROW(WriteFigures(in, tmp.path().string()), InputError);
  in.telemetry.samples.clear();
  EXPECT_THROW(WriteFigures(in, tmp.path().string()), InputError);
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

// --- The summary JSON ---------------------------------------------------------------------

std::string WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

constexpr const char* kOffsets = "[[0,20],[-19,6.2],[-11.8,-16.2],[11.8,-16.2],[19,6.2]]";

std::string Summary(const std::string& drones, const std::string& offsets,
                    const std::string& velocity = "[35.355, 35.355]") {
  std::string text = "{";
  if (!drones.empty()) text += "\"drones\": " + drones + ", ";
  if (!offsets.empty()) text += "\"offsets\": " + offsets + ", ";
  if (!velocity.empty()) text += "\"target_velocity\": " + velocity + ", ";
  return text + "\"delay\": {\"kind\": \"sin2\"}}";
}

// The InputError's message, or "" if `load` did not throw one.
template <typename F>
std::string InputErrorOf(F load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlotSummaryTest, ReadsOffsetsAndVelocityMatchingDronesByName) {
  TempDir tmp{"plot_test"};
  const std::string path = WriteText(tmp.path() / "summary.json",
                                     Summary(R"(["d5","d4","d3","d2","d1"])", kOffsets, "[3, 4]"));
  const FigureInputs in = LoadFigureInputs(SyntheticRun(0.2).telemetry, path);
  ASSERT_EQ(in.offsets.size(), 5u);
  EXPECT_EQ(in.offsets[0], Eigen::Vector2d(19, 6.2));  // d1 is listed last
  EXPECT_EQ(in.offsets[4], Eigen::Vector2d(0, 20));
  EXPECT_EQ(in.target_velocity, Eigen::Vector2d(3, 4));
  EXPECT_EQ(in.telemetry.samples.size(), SyntheticRun(0.2).telemetry.samples.size());
}

// The model's colours (the summary's "colours", in the order of "drones") colour the figures.
TEST(PlotSummaryTest, ReadsTheModelsDroneColoursMatchingDronesByName) {
  TempDir tmp{"plot_test"};
  std::string text = Summary(R"(["d5","d4","d3","d2","d1"])", kOffsets, "[3, 4]");
  text.insert(1, R"("colours": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0], [1, 1, 0.2]], )");
  const FigureInputs in =
      LoadFigureInputs(SyntheticRun(0.2).telemetry, WriteText(tmp.path() / "c.json", text));
  ASSERT_EQ(in.colours.size(), 5u);
  EXPECT_EQ(in.colours[0], (std::array<std::uint8_t, 3>{255, 255, 51}));  // d1 is listed last
  EXPECT_EQ(in.colours[4], (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(DroneColour(in, 4), (std::array<std::uint8_t, 3>{255, 0, 0}));
}

// The summary's events: each with every drone's slots after it, matched to the telemetry by name;
// the figures then mark them. Its twin: an event with too few slots is refused by name.
TEST(PlotSummaryTest, ReadsTheEventsAndTheirSlotsMatchingDronesByName) {
  TempDir tmp{"plot_test"};
  std::string text = Summary(R"(["d5","d4","d3","d2","d1"])", kOffsets, "[3, 4]");
  text.insert(1, R"("events": [{"t": 0.1, "entry": "0.1 fail d3", "offsets": [[5, 0], [4, 0],
      [3, 0], [2, 0], [1, 0]]}], )");
  const FigureInputs in =
      LoadFigureInputs(SyntheticRun(0.2).telemetry, WriteText(tmp.path() / "e.json", text));
  ASSERT_EQ(in.events.size(), 1u);
  EXPECT_EQ(in.events[0].entry, "0.1 fail d3");
  EXPECT_EQ(in.events[0].offsets[0], Eigen::Vector2d(1, 0));  // d1 is listed last
  EXPECT_EQ(in.events[0].offsets[4], Eigen::Vector2d(5, 0));
  EXPECT_EQ(WriteFigures(in, (tmp.path() / "figures").string()).size(), 5u);

  std::string short_slots = Summary(R"(["d5","d4","d3","d2","d1"])", kOffsets, "[3, 4]");
  short_slots.insert(1, R"("events": [{"t": 0.1, "entry": "0.1 fail d3", "offsets": [[5, 0]]}], )");
  EXPECT_NE(InputErrorOf([&] {
              LoadFigureInputs(SyntheticRun(0.2).telemetry,
                               WriteText(tmp.path() / "bad.json", short_slots));
            }).find("key 'events'"),
            std::string::npos);
}

TEST(PlotSummaryTest, ReadsTelemetryCsvAndTheSummaryBesideIt) {
  TempDir tmp{"plot_test"};
  FigureInputs run = SyntheticRun(0.5);
  for (TelemetrySample& s : run.telemetry.samples) s.min_clearance = 10;  // a CSV holds numbers
  const std::string csv = (tmp.path() / "run.csv").string();
  WriteTelemetryCsv(run.telemetry, csv);
  WriteText(tmp.path() / "summary.json", Summary("", kOffsets));
  EXPECT_EQ(DefaultSummaryPath(csv), (tmp.path() / "summary.json").string());
  const FigureInputs in = LoadFigureInputs(csv, "");
  EXPECT_EQ(in.telemetry.drone_names, run.telemetry.drone_names);
  EXPECT_EQ(in.offsets.size(), 5u);
  EXPECT_THROW(LoadFigureInputs(csv, (tmp.path() / "missing.json").string()), InputError);
}

// The worst-case age l_max + (K + 1) / f from the summary's delay and network.
TEST(PlotSummaryTest, ReadsTheNetworksWorstCaseAge) {
  TempDir tmp{"plot_test"};
  auto with_network = [&](const std::string& name, const std::string& loss) {
    std::string text = Summary("", kOffsets);
    text.replace(
        text.find("\"delay\": {\"kind\": \"sin2\"}"), std::string::npos,
        "\"delay\": \"const:0.01\", \"network\": {\"broadcast_rate_hz\": 20, \"loss\": \"" + loss +
            "\", \"jitter\": \"uniform:0:0.02\"}}");
    return WriteText(tmp.path() / name, text);
  };
  const Telemetry telemetry = SyntheticRun(0.2).telemetry;
  const FigureInputs capped =
      LoadFigureInputs(telemetry, with_network("a.json", "bernoulli:0.2:2"));
  ASSERT_TRUE(capped.worst_case_age_s);
  EXPECT_NEAR(*capped.worst_case_age_s, 0.01 + 0.02 + 3 / 20.0, 1e-12);
  // The twins: no burst cap, no bound; no network, no bound; a bad loss names the key.
  EXPECT_FALSE(
      LoadFigureInputs(telemetry, with_network("b.json", "bernoulli:0.2")).worst_case_age_s);
  EXPECT_FALSE(LoadFigureInputs(telemetry, WriteText(tmp.path() / "c.json", Summary("", kOffsets)))
                   .worst_case_age_s);
  // Per-link laws count: one slow link d5 -> d2 (0.3 s latency, no loss) raises the bound.
  std::string slow = Summary(R"(["d1", "d2", "d3", "d4", "d5"])", kOffsets);
  slow.replace(slow.find("\"delay\": {\"kind\": \"sin2\"}"), std::string::npos,
               R"("delay": "const:0.01", "network": {"broadcast_rate_hz": 20, "loss": )"
               R"("bernoulli:0.2:2", "jitter": "uniform:0:0.02", "link_laws": )"
               R"("d5->d2 latency=const:0.3 loss=none", "links": [{"from": "d3", "to": "d2"}, )"
               R"({"from": "d5", "to": "d2"}]}})");
  const FigureInputs own = LoadFigureInputs(telemetry, WriteText(tmp.path() / "e.json", slow));
  ASSERT_TRUE(own.worst_case_age_s);
  EXPECT_NEAR(*own.worst_case_age_s, 0.3 + 0.02 + 1 / 20.0, 1e-12);
  const std::string bad = with_network("d.json", "bernoulli:2");
  const std::string message = InputErrorOf([&] { LoadFigureInputs(telemetry, bad); });
  EXPECT_NE(message.find("'network'.loss"), std::string::npos) << message;
}

TEST(PlotSummaryTest, RejectsMissingOrMalformedKeysNamingFileAndKey) {
  TempDir tmp{"plot_test"};
  const Telemetry telemetry = SyntheticRun(0.2).telemetry;
  struct Case {
    std::string name, json, key;
  };
  const std::vector<Case> cases = {
      {"no_offsets", Summary("", ""), "'offsets'"},
      {"four_offsets", Summary("", "[[0,20],[-19,6.2],[-11.8,-16.2],[11.8,-16.2]]"), "'offsets'"},
      {"bad_offset", Summary("", "[[0,20],[-19,6.2],[-11.8],[11.8,-16.2],[19,6.2]]"),
       "'offsets'[2]"},
      {"offsets_not_list", Summary("", "7"), "'offsets'"},
      {"no_velocity", Summary("", kOffsets, ""), "'target_velocity'"},
      {"text_velocity", Summary("", kOffsets, "[\"fast\", 1]"), "'target_velocity'"},
      {"unknown_drone", Summary(R"(["d1","d2","d3","d4","x9"])", kOffsets), "'drones'"},
      {"short_drones", Summary(R"(["d1","d2"])", kOffsets), "'drones'"},
      {"not_json", "{\"offsets\": [", "not valid JSON"},
      {"colour_out_of_range",
       "{\"colours\": [[1,0,0],[1,0,0],[1,0,0],[1,0,0],[2,0,0]], " +
           Summary("", kOffsets).substr(1),
       "'colours'"},
      {"four_colours",
       "{\"colours\": [[1,0,0],[1,0,0],[1,0,0],[1,0,0]], " + Summary("", kOffsets).substr(1),
       "'colours'"},
  };
  for (const Case& c : cases) {
    const std::string path = WriteText(tmp.path() / (c.name + ".json"), c.json);
    const std::string message = InputErrorOf([&] { LoadFigureInputs(telemetry, path); });
    EXPECT_NE(message.find(path), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.key), std::string::npos) << c.name << ": " << message;
  }
  const std::string missing = (tmp.path() / "absent.json").string();
  EXPECT_NE(InputErrorOf([&] { LoadFigureInputs(telemetry, missing); }).find(missing),
            std::string::npos);
}

}  // namespace
}  // namespace formation
