#include "flight/protocol.h"

#include <gtest/gtest.h>

#include <vector>

namespace formation {
namespace {

const Gains kGains{1.0, 3.0, 4.0, 4.0};
const Eigen::Vector2d kZero = Eigen::Vector2d::Zero();

ReceivedState At(Eigen::Vector2d position, Eigen::Vector2d velocity = kZero,
                 Eigen::Vector2d acceleration = kZero, Eigen::Vector2d offset = kZero) {
  ReceivedState r;
  r.state.position = position;
  r.state.velocity = velocity;
  r.state.acceleration = acceleration;
  r.offset = offset;
  return r;
}

TEST(ProtocolTest, PositionTermPullsTowardsTheNeighboursSlot) {
  std::vector<ReceivedState> neighbours{At({10, 0})};
  const Eigen::Vector2d u = ConsensusInput(kGains, {At({0, 0}), neighbours, std::nullopt, {}});
  EXPECT_EQ(u, Eigen::Vector2d(kGains.k1 * 10, 0));
}

TEST(ProtocolTest, OffsetsCancelInAFormedPair) {
  // Neighbour 10 m east and its slot is 10 m east of ours: nothing to correct.
  std::vector<ReceivedState> neighbours{At({10, 0}, kZero, kZero, {10, 0})};
  const Eigen::Vector2d u = ConsensusInput(kGains, {At({0, 0}), neighbours, std::nullopt, {}});
  EXPECT_EQ(u, Eigen::Vector2d(0, 0));
}

TEST(ProtocolTest, VelocityTermMatchesTheNeighbour) {
  std::vector<ReceivedState> neighbours{At({0, 0}, {0, 2})};
  const Eigen::Vector2d u = ConsensusInput(kGains, {At({0, 0}), neighbours, std::nullopt, {}});
  EXPECT_EQ(u, Eigen::Vector2d(0, kGains.k2 * 2));
}

TEST(ProtocolTest, AccelerationTermIsNegativeFeedback) {
  // The paper prints +k3: that would push further along the acceleration.
  const Eigen::Vector2d u =
      ConsensusInput(kGains, {At({0, 0}, kZero, {1, 0}), {}, std::nullopt, {}});
  EXPECT_EQ(u, Eigen::Vector2d(-kGains.k3, 0));
}

TEST(ProtocolTest, TrackingTermIsNegativeFeedbackForInformedDrones) {
  // Faster than xi*: an informed drone brakes (the printed +k4 would accelerate).
  const ReceivedState self = At({0, 0}, {52, 0});
  const Eigen::Vector2d u = ConsensusInput(kGains, {self, {}, Eigen::Vector2d(50, 0), {}});
  EXPECT_EQ(u, Eigen::Vector2d(-kGains.k4 * 2, 0));
}

TEST(ProtocolTest, UninformedDroneIgnoresItsAbsoluteVelocity) {
  // Without xi* only differences matter: a drone alone at any velocity gets no input.
  const Eigen::Vector2d u = ConsensusInput(kGains, {At({5, 5}, {80, -3}), {}, std::nullopt, {}});
  EXPECT_EQ(u, Eigen::Vector2d(0, 0));
}

TEST(ProtocolTest, SumsOverEveryNeighbour) {
  std::vector<ReceivedState> neighbours{At({1, 0}), At({0, 2})};
  const Eigen::Vector2d u = ConsensusInput(kGains, {At({0, 0}), neighbours, std::nullopt, {}});
  EXPECT_EQ(u, Eigen::Vector2d(1, 2));
}

}  // namespace
}  // namespace formation
