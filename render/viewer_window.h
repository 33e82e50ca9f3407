// `formation view`'s window: GLFW (Debian's libglfw3) with the context MuJoCo's mjr draws into,
// the video's FleetRenderer drawing the flight of a ViewerSession live, paced by a ViewerClock,
// looked at through a ViewerCamera, with the controls of viewer_controls.h and, with --record,
// every frame of the video (viewer_recording.h) read back from the window before it is shown.
//
// One thread: each turn of the loop polls the input, flies the steps the clock owes (within a
// 25 ms budget), moves the camera, draws the frame and swaps, at most 60 frames a second (the
// swap waits for the display's refresh where there is one; while recording it does not, so that
// the recording is not held to the refresh rate).
#ifndef FORMATION_RENDER_VIEWER_WINDOW_H_
#define FORMATION_RENDER_VIEWER_WINDOW_H_

#include <cmath>
#include <memory>
#include <string>

#include "fleet/model.h"
#include "flight/run_summary.h"
#include "viewer_session.h"

namespace formation {

struct ViewerOptions {
  int width = 1280, height = 720;  // the window's size (the recording's, with --record)
  double speed = 1;                // one of kViewerSpeeds; 0: as fast as possible
  bool paused = false;             // start paused
  double pause_at = INFINITY;      // pause once the flight reaches this time [s]
  bool close_at_end = false;       // close the window when the flight ends
  std::string record;              // --record: the MP4; empty: none
  double fps = 30;                 // --record's frames per simulated second
  double duration = 60;            // the flight's (--record: FrameCount(duration, fps) a flight)
};

class ViewerWindow {
 public:
  // Opens the window on the display and makes its context. Throws InputError naming the problem
  // (no DISPLAY, a display that cannot be opened, no OpenGL there) and how to run under Xvfb;
  // InputError for a bad --record, --width, --height or --fps, before any file is made.
  ViewerWindow(const Fleet& fleet, const ViewerOptions& options);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  // Runs until the window is closed (Esc, q, or the window manager), then closes the session
  // (its outputs written) and finishes the recording. Returns the flight's summary.
  RunSummary Run(ViewerSession& session);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Checks --width and --height of the window (2 to 8192 pixels), naming the flags.
void CheckWindowSize(int width, int height);

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_WINDOW_H_
