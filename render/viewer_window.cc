#include "viewer_window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "base/errors.h"
#include "fleet_renderer.h"
#include "flight/metrics.h"
#include "render_video.h"
#include "viewer_camera.h"
#include "viewer_clock.h"
#include "viewer_controls.h"
#include "viewer_recording.h"

namespace formation {
namespace {

using Clock = std::chrono::steady_clock;

// glfwTerminate unloads the libraries GLFW opened (libGL and Mesa's GLX driver, the X extension
// libraries). Under AddressSanitizer they are left loaded until the process ends: once unloaded,
// the blocks their static data still pointed to look leaked to LeakSanitizer, which cannot name
// an unloaded module, so no suppression of those libraries could match; left loaded, they need
// none (the view_* tests pass scripts/sanitize.sh's leak check).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnloadGlfw = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kUnloadGlfw = false;
#else
constexpr bool kUnloadGlfw = true;
#endif
#else
constexpr bool kUnloadGlfw = true;
#endif

void TerminateGlfw() {
  if (kUnloadGlfw) glfwTerminate();
}

// The stepping budget of one frame, and the shortest frame (60 a second).
constexpr auto kStepBudget = std::chrono::milliseconds(25);
constexpr auto kShortestFrame = std::chrono::microseconds(16667);
// Two left presses this close in time [s] and space [px] are a double-click (as simulate's).
constexpr double kDoubleClickS = 0.35, kDoubleClickPx = 6;

// GLFW reports its errors through a callback; the last one explains a failed call.
std::string& LastGlfwError() {
  static std::string error;
  return error;
}

void OnGlfwError(int, const char* description) { LastGlfwError() = description; }

std::string NoDisplayHelp() {
  const char* display = std::getenv("DISPLAY");
  return std::string(" (DISPLAY is ") + (display ? std::string("'") + display + "'" : "unset") +
         "). view needs a display; on a machine without one, run it under Xvfb: xvfb-run -a "
         "build/formation view ... (README.md, \"view\")";
}

void Log(const std::string& line) {
  std::printf("view: %s\n", line.c_str());
  std::fflush(stdout);
}

std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f s", t);
  return text;
}

// The selected drone's numbers, for the panel at the bottom left: its distance from its slot,
// speed and heading, thrust and yaw rate, the age of what it hears (tau, or under packets its
// largest age of information and its losses), the push on it.
void SelectedDroneText(const Fleet& fleet, const FrameState& state, int i,
                       const Eigen::Vector2d& push, std::string* names, std::string* values) {
  const DroneSample& d = state.sample.drones[i];
  const bool packets = state.sample.network.size() == state.sample.drones.size();
  const double slot_error = i < static_cast<int>(state.slots.size())
                                ? (Eigen::Vector2d(d.x, d.y) - state.slots[i]).norm()
                                : NAN;
  char age[64];
  if (packets) {
    std::snprintf(age, sizeof(age), "%.3f s, %lld lost", state.sample.network[i].aoi,
                  static_cast<long long>(state.sample.network[i].lost));
  } else {
    std::snprintf(age, sizeof(age), "%.3f s", state.sample.tau);
  }
  char text[256];
  std::snprintf(text, sizeof(text),
                "%s, %.2f m from its slot\n%.2f m/s, %.1f deg\n%.2f N, %.3f rad/s\n%s\n%.0f N",
                fleet.drones[i].name.c_str(), slot_error, d.v,
                WrapAngle(d.theta) * 180 / std::numbers::pi, d.thrust, d.omega, age, push.norm());
  *names = std::string("Selected\nSpeed, heading\nThrust, yaw rate\n") +
           (packets ? "Age of info" : "Delay tau") + "\nPush";
  *values = text;
}

}  // namespace

void CheckWindowSize(int width, int height) {
  if (width < 2 || height < 2 || width > 8192 || height > 8192) {
    throw InputError("--width/--height: the window must be 2 to 8192 pixels each way, got " +
                     std::to_string(width) + "x" + std::to_string(height));
  }
}

struct ViewerWindow::State {
  const Fleet& fleet;
  ViewerOptions options;
  GLFWwindow* window = nullptr;
  std::unique_ptr<FleetRenderer> renderer;
  std::unique_ptr<ViewerRecording> recording;
  std::unique_ptr<ViewerCamera> camera;
  std::unique_ptr<ViewerClock> clock;
  ViewerSession* session = nullptr;

  // Input.
  bool help = false;
  bool step_once = false;
  bool reset = false;
  int selected = -1;
  bool left = false, right = false, middle = false;
  double mouse_x = 0, mouse_y = 0;  // window coordinates, from the top left
  double last_click_s = -1, last_click_x = 0, last_click_y = 0;
  // The push: where the drone was and the ground under the mouse when the drag began.
  bool pushing = false;
  Eigen::Vector2d push_start = Eigen::Vector2d::Zero(), push_ground = Eigen::Vector2d::Zero();
  double push_began_s = 0, push_peak_n = 0;
  FrameState last_frame;
  bool drawn = false;

  State(const Fleet& f, const ViewerOptions& o) : fleet(f), options(o) {}

  // The window's point as (relx, rely) from the bottom left, as FleetRenderer picks.
  std::pair<double, double> Relative(double x, double y) const {
    int w = 1, h = 1;
    glfwGetWindowSize(window, &w, &h);
    return {x / std::max(1, w), 1 - y / std::max(1, h)};
  }
  double WindowHeight() const {
    int w = 1, h = 1;
    glfwGetWindowSize(window, &w, &h);
    return std::max(1, h);
  }

  void OnKey(int key, int action) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    switch (key) {
      case GLFW_KEY_H:
        help = !help;
        break;
      case GLFW_KEY_SPACE:
        clock->TogglePause();
        Log(std::string(clock->paused() ? "paused" : "resumed") +
            " at t = " + Seconds(session->t()));
        break;
      case GLFW_KEY_RIGHT:
        if (clock->paused()) step_once = true;
        break;
      case GLFW_KEY_EQUAL:
      case GLFW_KEY_KP_ADD:
        clock->Faster();
        Log("speed " + clock->SpeedLabel());
        break;
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT:
        clock->Slower();
        Log("speed " + clock->SpeedLabel());
        break;
      case GLFW_KEY_1:
        clock->RealTime();
        Log("speed " + clock->SpeedLabel());
        break;
      case GLFW_KEY_F:
        clock->ToggleMax();
        Log("speed " + clock->SpeedLabel());
        break;
      case GLFW_KEY_C:
        camera->ToggleFollow();
        Log(std::string("camera ") + (camera->following() ? "follows the fleet" : "free"));
        break;
      case GLFW_KEY_R:
        reset = true;
        break;
      case GLFW_KEY_ESCAPE:
      case GLFW_KEY_Q:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
      case GLFW_KEY_K:
      case GLFW_KEY_V:
        if (selected < 0) {
          Log("select a drone first (double-click)");
          break;
        }
        try {
          Log(key == GLFW_KEY_K ? session->FailDrone(selected) : session->ReviveDrone(selected));
        } catch (const InputError& error) {
          Log(error.what());
        }
        break;
      default:
        break;
    }
  }

  void OnButton(int button, int action, int mods) {
    const bool press = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) left = press;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) right = press;
    if (button == GLFW_MOUSE_BUTTON_MIDDLE) middle = press;
    if (!press) {
      if (pushing && !left && !right) StopPush();
      return;
    }
    const auto [relx, rely] = Relative(mouse_x, mouse_y);
    if ((mods & GLFW_MOD_CONTROL) && selected >= 0 && drawn &&
        (button == GLFW_MOUSE_BUTTON_LEFT || button == GLFW_MOUSE_BUTTON_RIGHT)) {
      if (const auto ground = renderer->PlanePoint(relx, rely)) {
        const DroneSample& d = last_frame.sample.drones[selected];
        push_start = {d.x, d.y};
        push_ground = *ground;
        pushing = true;
        push_began_s = session->t();
        push_peak_n = 0;
        Log("push on " + fleet.drones[selected].name + " began at t = " + Seconds(push_began_s));
      }
      return;
    }
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    const double now = glfwGetTime();
    const bool double_click =
        now - last_click_s < kDoubleClickS &&
        std::hypot(mouse_x - last_click_x, mouse_y - last_click_y) < kDoubleClickPx;
    last_click_s = double_click ? -1 : now;
    last_click_x = mouse_x;
    last_click_y = mouse_y;
    if (double_click && drawn) {
      if (pushing) StopPush();
      const int drone = renderer->DroneAt(relx, rely);
      if (drone != selected) {
        selected = drone;
        Log(drone >= 0 ? "selected " + fleet.drones[drone].name : std::string("selection cleared"));
      }
    }
  }

  void OnMove(double x, double y) {
    const double h = WindowHeight();
    const double dx = (x - mouse_x) / h, dy = -(y - mouse_y) / h;  // up is positive
    mouse_x = x;
    mouse_y = y;
    if (pushing) return;  // the anchor follows the mouse at the next frame
    if (left) {
      camera->Rotate(dx, dy);
    } else if (right) {
      if (camera->following()) Log("camera free");
      camera->Pan(dx, dy);
    } else if (middle) {
      camera->Zoom(10 * dy);
    }
  }

  void StopPush() {
    pushing = false;
    session->StopPush();
    Log("push on " + fleet.drones[selected >= 0 ? selected : 0].name + " ended at t = " +
        Seconds(session->t()) + ", peak " + std::to_string(std::lround(push_peak_n)) + " N");
  }

  // The push's anchor at this frame: the drone's place when the drag began, moved as far as the
  // ground under the mouse has moved since, in the camera of the last frame (so that a camera
  // that follows the fleet carries the anchor with it), moving on at the camera's velocity.
  void UpdatePush() {
    if (!pushing) return;
    const auto [relx, rely] = Relative(mouse_x, mouse_y);
    const auto ground = renderer->PlanePoint(relx, rely);
    if (!ground) return;
    PushAnchor anchor;
    anchor.position = push_start + (*ground - push_ground);
    anchor.velocity = camera->velocity();
    anchor.t0 = last_frame.t;  // the time of the camera PlanePoint looked through
    session->Push(selected, anchor);
  }
};

ViewerWindow::ViewerWindow(const Fleet& fleet, const ViewerOptions& options)
    : state_(std::make_unique<State>(fleet, options)) {
  CheckWindowSize(options.width, options.height);
  if (options.speed != 0 &&
      std::find(kViewerSpeeds.begin(), kViewerSpeeds.end(), options.speed) == kViewerSpeeds.end()) {
    throw InputError("--speed: expected one of x0.1 to x10 or max");
  }
  if (!options.record.empty()) CheckVideoContainer(options.record, "--record");
  glfwSetErrorCallback(&OnGlfwError);
  if (!glfwInit()) {
    throw InputError("view: cannot open a window: " + LastGlfwError() + NoDisplayHelp());
  }
  glfwWindowHint(GLFW_SAMPLES, 0);  // llvmpipe: multisampling halves the frame rate
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, options.record.empty() ? GLFW_TRUE : GLFW_FALSE);
  const std::string title = "formation view: " + fleet.name;
  state_->window = glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (state_->window == nullptr) {
    const std::string error = LastGlfwError();
    TerminateGlfw();
    throw InputError("view: cannot open a window with OpenGL: " + error + NoDisplayHelp());
  }
  glfwMakeContextCurrent(state_->window);
  glfwSwapInterval(options.record.empty() ? 1 : 0);
  int width = 0, height = 0;
  glfwGetFramebufferSize(state_->window, &width, &height);
  try {
    if (!options.record.empty() && (width != options.width || height != options.height)) {
      throw InputError("--record: the window's framebuffer is " + std::to_string(width) + "x" +
                       std::to_string(height) + ", not the " + std::to_string(options.width) + "x" +
                       std::to_string(options.height) +
                       " asked (a window manager or a scaled display changed it): record at that "
                       "--width and --height");
    }
    state_->renderer = std::make_unique<FleetRenderer>(fleet, width, height, RenderQuality{},
                                                       RenderTarget::kWindow);
    if (!options.record.empty()) {
      state_->recording = std::make_unique<ViewerRecording>(options.record, width, height,
                                                            options.fps, options.duration);
    }
  } catch (...) {
    state_->renderer.reset();
    glfwDestroyWindow(state_->window);
    TerminateGlfw();
    throw;
  }
  glfwSetWindowUserPointer(state_->window, state_.get());
  glfwSetKeyCallback(state_->window, [](GLFWwindow* w, int key, int, int action, int) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->OnKey(key, action);
  });
  glfwSetMouseButtonCallback(state_->window, [](GLFWwindow* w, int button, int action, int mods) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->OnButton(button, action, mods);
  });
  glfwSetCursorPosCallback(state_->window, [](GLFWwindow* w, double x, double y) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->OnMove(x, y);
  });
  glfwSetScrollCallback(state_->window, [](GLFWwindow* w, double, double y) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->camera->Zoom(y);
  });
}

ViewerWindow::~ViewerWindow() {
  state_->recording.reset();  // unfinished: its temporary file goes
  state_->renderer.reset();   // its MuJoCo context, while the window's GL context is current
  if (state_->window != nullptr) glfwDestroyWindow(state_->window);
  TerminateGlfw();
}

RunSummary ViewerWindow::Run(ViewerSession& session) {
  State& s = *state_;
  s.session = &session;
  const Fleet& fleet = session.fleet();
  RenderOptions framing;  // the video's camera settings, for this window
  framing.width = s.renderer->width();
  framing.height = s.renderer->height();
  s.camera = std::make_unique<ViewerCamera>(CameraSettingsFor(fleet, framing));
  s.clock = std::make_unique<ViewerClock>(fleet.model->opt.timestep, s.options.speed);
  double pause_at = s.options.pause_at;
  if (s.options.paused) s.clock->Pause();
  Log("window " + std::to_string(framing.width) + "x" + std::to_string(framing.height) + ", " +
      fleet.source + ", speed " + s.clock->SpeedLabel() + (s.clock->paused() ? ", paused" : "") +
      "; h lists the keys");
  s.camera->Follow(session.CameraTargetNow(s.camera->settings()), 0);
  double shown_t = session.t();
  bool ended_logged = false;
  std::vector<std::uint8_t> pixels;
  auto last = Clock::now();
  while (!glfwWindowShouldClose(s.window)) {
    const auto frame_start = Clock::now();
    glfwPollEvents();
    if (s.reset) {
      s.reset = false;
      if (s.pushing) s.StopPush();
      session.Reset();
      s.camera->Restart();
      if (s.recording) s.recording->NewFlight();
      s.camera->Follow(session.CameraTargetNow(s.camera->settings()), 0);
      shown_t = session.t();
      ended_logged = false;
      pause_at = s.options.pause_at;
      Log("reset: the flight again from t = 0");
    }
    // The physics steps this frame owes, up to the next recorded frame or the pause time.
    const double wall = std::chrono::duration<double>(frame_start - last).count();
    last = frame_start;
    long owed = s.clock->Owed(wall);
    if (s.step_once) {
      s.step_once = false;
      owed = session.row_steps();
    }
    const double record_t = s.recording ? s.recording->next_t() : INFINITY;
    s.UpdatePush();
    const long flown =
        owed != 0 ? session.Advance(owed, std::min(record_t, pause_at), frame_start + kStepBudget)
                  : 0;
    s.clock->Flown(flown, wall);
    const double t = session.t();
    if (s.pushing) s.push_peak_n = std::max(s.push_peak_n, session.push_force().norm());
    if (t >= pause_at) {
      pause_at = INFINITY;
      s.clock->Pause();
      Log("paused at t = " + Seconds(t));
    }
    if (session.ended() && !ended_logged) {
      ended_logged = true;
      Log("flight ended at t = " + Seconds(t) + " (r resets, Esc closes)");
      if (s.options.close_at_end) glfwSetWindowShouldClose(s.window, GLFW_TRUE);
    }
    // The camera follows in simulated time: paused, it holds still.
    s.camera->SetAspect(static_cast<double>(s.renderer->width()) / s.renderer->height());
    s.camera->Follow(session.CameraTargetNow(s.camera->settings()), t - shown_t);
    shown_t = t;

    int width = 0, height = 0;
    glfwGetFramebufferSize(s.window, &width, &height);
    if (width <= 0 || height <= 0) {  // minimised
      std::this_thread::sleep_until(frame_start + kShortestFrame);
      continue;
    }
    const bool record = s.recording && t >= record_t;
    if (record && (width != s.recording->width() || height != s.recording->height())) {
      throw std::runtime_error("--record: the window was resized while recording");
    }
    if (width != s.renderer->width() || height != s.renderer->height()) {
      s.renderer->SetSize(width, height);
    }
    FrameState state = session.Frame(record ? record_t : t, s.camera->pose());
    state.selected = s.selected;
    if (s.pushing && session.pushed() >= 0) {
      const auto [relx, rely] = s.Relative(s.mouse_x, s.mouse_y);
      if (const auto ground = s.renderer->PlanePoint(relx, rely)) {
        state.push_anchor = s.push_start + (*ground - s.push_ground);
      }
    }
    s.renderer->Render(state);
    s.last_frame = state;
    s.drawn = true;
    // The overlays: the selected drone's numbers and the status at the bottom left, the keys at
    // the bottom right.
    std::string status = s.clock->Label();
    if (!s.clock->paused() && s.clock->achieved_speed() > 0) {
      char achieved[48];
      std::snprintf(achieved, sizeof(achieved), " (x%.2g achieved)", s.clock->achieved_speed());
      status += achieved;
    }
    status += std::string(", camera ") + (s.camera->following() ? "follows" : "free");
    if (session.ended()) status += ", flight ended: r resets";
    if (s.recording) status += ", recording " + std::to_string(s.recording->frames()) + " frames";
    std::string names, values;
    if (s.selected >= 0) {
      SelectedDroneText(
          fleet, state, s.selected,
          session.pushed() == s.selected ? session.push_force() : Eigen::Vector2d(0, 0), &names,
          &values);
      names += "\n";
      values += "\n";
    }
    s.renderer->Overlay(mjGRID_BOTTOMLEFT, names + "View",
                        values + status + (s.help ? "" : ", h: keys"));
    if (s.help) {
      std::string inputs, actions;
      for (const ViewerControl& c : ViewerControls()) {
        inputs += std::string(inputs.empty() ? "" : "\n") + c.input;
        actions += std::string(actions.empty() ? "" : "\n") + c.action;
      }
      s.renderer->Overlay(mjGRID_BOTTOMRIGHT, inputs, actions);
    }
    if (record) {
      pixels.resize(static_cast<size_t>(width) * height * 3);
      s.renderer->ReadPixelsBgr(pixels.data());
      s.recording->Add(pixels.data());
    }
    glfwSwapBuffers(s.window);
    // Nothing to catch up on: hold the frame rate to 60 a second.
    const bool behind = (s.clock->max() && !s.clock->paused() && !session.ended()) ||
                        (s.recording && s.recording->next_t() <= t);
    if (!behind) std::this_thread::sleep_until(frame_start + kShortestFrame);
  }
  const RunSummary summary = session.Close();
  if (s.recording) {
    s.recording->Finish();
    Log("recorded " + std::to_string(s.recording->frames()) + " frames into " + s.options.record);
  }
  return summary;
}

}  // namespace formation
