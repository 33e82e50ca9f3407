#include "flight/actuation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace formation {
namespace {

// The ideal model's jerk xi''' for given inputs, by differentiating xi'' = (F/m) h + v w n along
// the model: written independently of actuation.cc (product rule on each factor).
Eigen::Vector2d ModelJerk(const BodyState& s, double m, double j, double torque, double alpha) {
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const double v_dot = s.thrust / m, w_dot = torque / j, f_dot = alpha;
  // d/dt [(F/m) cos th - v w sin th], d/dt [(F/m) sin th + v w cos th]
  const double jx = f_dot / m * c - s.thrust / m * sn * s.omega - v_dot * s.omega * sn -
                    s.v * w_dot * sn - s.v * s.omega * c * s.omega;
  const double jy = f_dot / m * sn + s.thrust / m * c * s.omega + v_dot * s.omega * c +
                    s.v * w_dot * c - s.v * s.omega * sn * s.omega;
  return {jx, jy};
}

TEST(ActuationTest, IsTheExactInverseOfTheModelJerk) {
  const double m = 1.5, j = 0.8;
  for (const BodyState& s : {BodyState{0.3, 50, 0.2, 3}, BodyState{-2.0, 93, -1.1, -40},
                             BodyState{3.0, 12, 0.0, 0}, BodyState{1.0, 2, 4.0, 100}}) {
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(1, -2), Eigen::Vector2d(-300, 250)}) {
      const ActuatorCommand cmd = MapToActuators(u, s, m, j, 1.0);
      const Eigen::Vector2d jerk = ModelJerk(s, m, j, cmd.torque, cmd.thrust_rate);
      EXPECT_NEAR((jerk - u).norm(), 0.0, 1e-9 * (1 + u.norm())) << "theta " << s.theta;
    }
  }
}

TEST(ActuationTest, WrongMassBreaksTheInverse) {
  // Twin: the check above can fail. A map told the wrong mass does not invert the model.
  const BodyState s{0.3, 50, 0.2, 3};
  const Eigen::Vector2d u(1, -2);
  const ActuatorCommand cmd = MapToActuators(u, s, 1.6, 0.8, 1.0);
  EXPECT_GT((ModelJerk(s, 1.5, 0.8, cmd.torque, cmd.thrust_rate) - u).norm(), 1e-3);
}

TEST(ActuationTest, ModelAccelerationHasThrustAndTurnParts) {
  const Eigen::Vector2d a = ModelAcceleration(BodyState{0, 10, 0.5, 3}, 1.5);
  EXPECT_NEAR(a.x(), 2.0, 1e-15);
  EXPECT_NEAR(a.y(), 5.0, 1e-15);
}

TEST(ActuationTest, SlowSpeedIsGuardedByMinSpeed) {
  const Eigen::Vector2d u(0, 1);
  const ActuatorCommand at_rest = MapToActuators(u, BodyState{0, 0, 0, 0}, 1.5, 0.8, 2.0);
  EXPECT_TRUE(std::isfinite(at_rest.torque));
  EXPECT_DOUBLE_EQ(at_rest.torque, 0.8 * 1.0 / 2.0);
  const ActuatorCommand reversing = MapToActuators(u, BodyState{0, -0.5, 0, 0}, 1.5, 0.8, 2.0);
  EXPECT_DOUBLE_EQ(reversing.torque, -0.8 * 1.0 / 2.0);
  // Above min_speed the exact map applies.
  EXPECT_DOUBLE_EQ(MapToActuators(u, BodyState{0, 4, 0, 0}, 1.5, 0.8, 2.0).torque, 0.8 / 4);
}

}  // namespace
}  // namespace formation
