#include "viewer_clock.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/errors.h"

namespace formation {
namespace {

int SpeedIndex(double speed) {
  for (size_t i = 0; i < kViewerSpeeds.size(); ++i) {
    if (std::abs(kViewerSpeeds[i] - speed) < 1e-9) return static_cast<int>(i);
  }
  return -1;
}

std::string SpeedText(double speed) {
  char text[16];
  std::snprintf(text, sizeof(text), "x%g", speed);
  return text;
}

}  // namespace

double ParseViewerSpeed(const std::string& text, const std::string& flag) {
  if (text == "max") return 0;
  for (double speed : kViewerSpeeds) {
    char written[16];
    std::snprintf(written, sizeof(written), "%g", speed);
    if (text == written) return speed;
  }
  std::string choices;
  for (double speed : kViewerSpeeds) choices += SpeedText(speed).substr(1) + ", ";
  throw InputError(flag + ": expected one of " + choices + "or max, got '" + text + "'");
}

ViewerClock::ViewerClock(double timestep, double speed) : timestep_(timestep), speed_(speed) {}

long ViewerClock::Owed(double wall_s) {
  if (paused_) return 0;
  if (max()) return -1;
  owed_steps_ += speed_ * std::clamp(wall_s, 0.0, kMaxCatchUpS) / timestep_;
  return static_cast<long>(std::floor(owed_steps_));
}

void ViewerClock::Flown(long steps, double wall_s) {
  // What the budget left unflown is forgotten: the flight lags instead of racing to catch up.
  owed_steps_ = max() ? 0 : std::clamp(owed_steps_ - static_cast<double>(steps), 0.0, 1.0);
  if (paused_) return;
  window_steps_ += steps;
  window_wall_ += wall_s;
  if (window_wall_ >= 1.0) {
    achieved_ = window_steps_ * timestep_ / window_wall_;
    window_steps_ = 0;
    window_wall_ = 0;
  }
}

void ViewerClock::Changed() {
  window_steps_ = 0;
  window_wall_ = 0;
  achieved_ = 0;
}

void ViewerClock::TogglePause() {
  paused_ = !paused_;
  Changed();
}

void ViewerClock::Pause() {
  paused_ = true;
  Changed();
}

void ViewerClock::Faster() {
  const int i = SpeedIndex(speed_);
  if (i >= 0 && i + 1 < static_cast<int>(kViewerSpeeds.size())) speed_ = kViewerSpeeds[i + 1];
  Changed();
}

void ViewerClock::Slower() {
  const int i = SpeedIndex(speed_);
  if (i > 0) speed_ = kViewerSpeeds[i - 1];
  if (max()) speed_ = kViewerSpeeds.back();
  Changed();
}

void ViewerClock::RealTime() {
  speed_ = 1;
  Changed();
}

void ViewerClock::ToggleMax() {
  if (max()) {
    speed_ = before_max_;
  } else {
    before_max_ = speed_;
    speed_ = 0;
  }
  owed_steps_ = 0;
  Changed();
}

std::string ViewerClock::SpeedLabel() const { return max() ? "max" : SpeedText(speed_); }

std::string ViewerClock::Label() const { return paused_ ? "paused" : SpeedLabel(); }

}  // namespace formation
