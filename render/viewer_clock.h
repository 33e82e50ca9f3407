// The viewer's pace: how many physics steps each frame of the window advances the flight.
//
// At speed s the flight keeps s seconds of simulated time per second of wall time: a frame that
// comes dt_wall after the last one owes s dt_wall / dt physics steps (dt the model's timestep),
// the fraction carried to the next frame. What a frame owes is capped at kMaxCatchUpS of wall
// time, so that a stall (the window dragged, a slow frame, a breakpoint) makes the flight lag
// rather than jump; the window's loop also stops stepping when its frame's wall budget is spent,
// and the clock then forgets what was not flown (achieved_speed() says how fast it really went).
// "As fast as possible" owes without bound: the loop steps until its budget is spent. Paused, a
// frame owes nothing; a single step owes the steps of one telemetry row.
#ifndef FORMATION_RENDER_VIEWER_CLOCK_H_
#define FORMATION_RENDER_VIEWER_CLOCK_H_

#include <array>
#include <string>

namespace formation {

inline constexpr std::array<double, 7> kViewerSpeeds = {0.1, 0.2, 0.5, 1, 2, 5, 10};
// The most wall time one frame makes up for [s].
inline constexpr double kMaxCatchUpS = 0.25;

// --speed: one of kViewerSpeeds (as written: 0.1, 1, 10, ...) or "max"; InputError naming
// `flag` otherwise.
double ParseViewerSpeed(const std::string& text, const std::string& flag);  // "max": 0

class ViewerClock {
 public:
  // `timestep`: the model's dt [s]; `speed`: one of kViewerSpeeds, or 0 for as fast as possible.
  ViewerClock(double timestep, double speed);

  // The physics steps owed after `wall_s` seconds since the last call (-1: no bound).
  long Owed(double wall_s);
  // The loop flew `steps` of them (fewer when its budget ran out: the rest is forgotten).
  void Flown(long steps, double wall_s);

  void TogglePause();
  void Pause();
  bool paused() const { return paused_; }
  void Faster();
  void Slower();
  void RealTime();
  void ToggleMax();
  bool max() const { return speed_ == 0; }
  double speed() const { return speed_; }  // 0: as fast as possible
  // "x1", "x0.1", "max".
  std::string SpeedLabel() const;
  // SpeedLabel, or "paused" when paused.
  std::string Label() const;
  // Simulated over wall seconds, over about the last second flown (0 before).
  double achieved_speed() const { return achieved_; }

 private:
  void Changed();  // a new speed: the achieved speed is measured afresh

  double timestep_;
  double speed_;
  double before_max_ = 1;  // the speed `f` returns to
  bool paused_ = false;
  double owed_steps_ = 0;  // fractional steps carried over
  // For achieved_speed: steps and wall time since the window began.
  long window_steps_ = 0;
  double window_wall_ = 0;
  double achieved_ = 0;
};

}  // namespace formation

#endif  // FORMATION_RENDER_VIEWER_CLOCK_H_
