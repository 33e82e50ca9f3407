// The viewer's controls, in one table: `h` shows it in the window, `formation view --help` prints
// it after the flags (README.md's keys table is made from that, scripts/docs_figures.py), and the
// window's input handler (viewer_window.cc) implements each row.
#ifndef FORMATION_RENDER_VIEWER_CONTROLS_H_
#define FORMATION_RENDER_VIEWER_CONTROLS_H_

#include <span>
#include <string>

namespace formation {

struct ViewerControl {
  const char* input;   // a key, or a mouse gesture
  const char* action;  // what it does
};

std::span<const ViewerControl> ViewerControls();

// The table as text: one control a line, its input padded to one column (the window's `h`
// overlay takes the two columns apart; --help prints it whole under "Keys and mouse:").
std::string ViewerControlsText(const std::string& indent = "  ");

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_CONTROLS_H_
