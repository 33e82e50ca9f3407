// Helpers for the video tests: temporary folders, ffprobe/ffmpeg as subprocesses, and pixel
// classes (drone colour, trail tint, HUD text) of decoded frames.
#ifndef FORMATION_TESTS_SUPPORT_RENDER_TEST_UTIL_H_
#define FORMATION_TESTS_SUPPORT_RENDER_TEST_UTIL_H_

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "image.h"
#include "support/temp_dir.h"

namespace formation::testing {

// Runs a shell command; returns its stdout, and its exit status in *status.
inline std::string RunCommand(const std::string& command, int* status) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    *status = -1;
    return output;
  }
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  *status = pclose(pipe);
  return output;
}

inline std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// ffprobe's view of the first video stream: codec_name, pix_fmt, width, height, nb_read_frames.
inline std::map<std::string, std::string> ProbeVideo(const std::string& path) {
  int status = 0;
  const std::string out = RunCommand(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=noprint_wrappers=1 " +
          Quote(path) + " 2>/dev/null",
      &status);
  std::map<std::string, std::string> fields;
  if (status != 0) return fields;
  size_t start = 0;
  while (start < out.size()) {
    size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string line = out.substr(start, end - start);
    const size_t eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
    start = end + 1;
  }
  return fields;
}

// Decodes frame `index` of a video to RGB with ffmpeg. Empty image on failure.
inline RgbImage DecodeFrame(const std::string& video, int index, const std::string& ppm) {
  int status = 0;
  RunCommand("ffmpeg -v error -y -i " + Quote(video) + " -vf " +
                 Quote("select=eq(n\\," + std::to_string(index) + ")") +
                 " -fps_mode passthrough -frames:v 1 -pix_fmt rgb24 -c:v ppm -f image2 " +
                 Quote(ppm) + " 2>&1",
             &status);
  if (status != 0 || !std::filesystem::exists(ppm)) return {};
  return ReadPpm(ppm);
}

struct Hsv {
  double h = 0;  // degrees [0, 360)
  double s = 0;  // [0, 1]
  double v = 0;  // [0, 1]
};

inline Hsv ToHsv(double r, double g, double b) {
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b}), d = hi - lo;
  Hsv out;
  out.v = hi;
  out.s = hi > 0 ? d / hi : 0;
  if (d <= 0) return out;
  if (hi == r) {
    out.h = 60 * std::fmod((g - b) / d + 6, 6);
  } else if (hi == g) {
    out.h = 60 * ((b - r) / d + 2);
  } else {
    out.h = 60 * ((r - g) / d + 4);
  }
  return out;
}

inline Hsv PixelHsv(const uint8_t* p) { return ToHsv(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0); }

inline double HueDistance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360);
  return std::min(d, 360 - d);
}

// The drone's own colour (its body and the marker disc under it): its hue, saturated.
inline bool IsDronePixel(const Hsv& p, double hue) {
  return HueDistance(p.h, hue) < 15 && p.s > 0.6 && p.v > 0.35;
}

// The trail's and ghost's lighter tint of the drone's hue.
inline bool IsTintPixel(const Hsv& p, double hue) {
  return HueDistance(p.h, hue) < 20 && p.s > 0.15 && p.s <= 0.6 && p.v > 0.45;
}

template <typename Predicate>
int CountPixels(const RgbImage& image, int x0, int y0, int x1, int y1, Predicate predicate) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      if (predicate(PixelHsv(image.at(x, y)))) ++n;
    }
  }
  return n;
}

// The HUD (mjr_overlay) is light text on a dark translucent box. Nothing else in the scene
// (a mid-grey checker ground under a bright sun) is that dark.
inline bool IsHudBackgroundPixel(const Hsv& p) { return p.v < 0.35; }
inline bool IsTextPixel(const Hsv& p) { return p.v > 0.6 && p.s < 0.15; }

// The HUD sits at the top-left: a box at the top-left corner (a fifth of the width, an eighth
// of the height: inside the HUD at every font scale the renderer picks) is mostly dark with
// light text in it, and the same box at the bottom-left is not.
inline bool HudAtTopLeft(const RgbImage& image) {
  const int w = image.width / 5, h = image.height / 8, area = w * h;
  const int dark_top = CountPixels(image, 0, 0, w, h, IsHudBackgroundPixel);
  const int text_top = CountPixels(image, 0, 0, w, h, IsTextPixel);
  const int dark_bottom =
      CountPixels(image, 0, image.height - h, w, image.height, IsHudBackgroundPixel);
  return dark_top > area / 2 && text_top > area / 50 && dark_bottom < area / 10;
}

// Not a blank frame: many distinct colours and some contrast.
inline bool LooksRendered(const RgbImage& image) {
  if (image.pixels.empty()) return false;
  std::map<int, int> colours;
  double sum = 0, sum2 = 0;
  const size_t n = image.pixels.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = &image.pixels[3 * i];
    colours[(p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3)]++;
    const double y = 0.3 * p[0] + 0.59 * p[1] + 0.11 * p[2];
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / n, deviation = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  return colours.size() > 50 && deviation > 8;
}

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUPPORT_RENDER_TEST_UTIL_H_
