#include "viewer_controls.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace formation {
namespace {

constexpr std::array<ViewerControl, 16> kControls = {{
    {"h", "show or hide these keys"},
    {"space", "pause, resume"},
    {"right arrow", "paused: one telemetry row on"},
    {"+ / -", "faster, slower: x0.1 to x10"},
    {"1", "real time"},
    {"f", "as fast as possible, or back"},
    {"c", "camera: follow the fleet, or free"},
    {"r", "reset to the initial state"},
    {"Esc, q", "close and write the outputs"},
    {"left drag", "rotate"},
    {"right drag", "pan (the camera becomes free)"},
    {"scroll, middle drag", "zoom"},
    {"double-click", "select a drone (the ground: none)"},
    {"ctrl + drag", "push the selected drone"},
    {"k", "fail the selected drone: its controller off, it coasts (grey)"},
    {"v", "revive the selected failed drone"},
}};

}  // namespace

std::span<const ViewerControl> ViewerControls() { return kControls; }

std::string ViewerControlsText(const std::string& indent) {
  size_t width = 0;
  for (const ViewerControl& c : kControls) width = std::max(width, std::strlen(c.input));
  std::string text;
  for (const ViewerControl& c : kControls) {
    text += indent + c.input + std::string(width + 2 - std::strlen(c.input), ' ') + c.action + "\n";
  }
  return text;
}

}  // namespace formation
