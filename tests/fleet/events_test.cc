// The schedule's grammar and the mode logic: graph repair, informed hand-off, cut-off, slots.
#include "fleet/events.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "base/errors.h"
#include "fleet/slot_assignment.h"

namespace formation {
namespace {

const std::vector<std::string> kNames = {"d1", "d2", "d3", "d4", "d5"};

// The pentagon's graph (models/pentagon5.xml): d1: d2; d2: d3 d5; d3: d4; d4: d1; d5: d3.
Topology Pentagon() {
  Topology t;
  t.neighbours = {{1}, {2, 4}, {3}, {0}, {2}};
  t.informed = {false, true, false, false, true};
  return t;
}

EventPolicy AllActive(int n = 5) {
  EventPolicy policy;
  policy.initial.assign(n, DroneStatus::kActive);
  return policy;
}

std::string ErrorOf(const std::string& text, const EventPolicy& policy = AllActive()) {
  try {
    ParseEventSchedule(text, kNames, policy, "--events");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(EventsTest, ParsesEveryActionSortedByTime) {
  EventPolicy policy = AllActive();
  policy.initial[4] = DroneStatus::kReserve;
  const auto events = ParseEventSchedule(
      "50 join d5; 20 fail d3; 35 link_down d1->d2 5; 40 link_down d3->d2 2 every 10; "
      "60 link_up d1->d2; 70 shape line 12; 80 shape offsets 1,0 -1,0 0,2 0,-2;",
      kNames, policy, "--events");
  ASSERT_EQ(events.size(), 7u);
  EXPECT_EQ(events[0].kind, FleetEvent::Kind::kFail);
  EXPECT_EQ(events[0].drone, 2);
  EXPECT_EQ(events[1].kind, FleetEvent::Kind::kLinkDown);
  EXPECT_EQ(events[1].from, 0);
  EXPECT_EQ(events[1].to, 1);
  EXPECT_EQ(events[1].seconds, 5);
  EXPECT_EQ(events[2].every, 10);
  EXPECT_EQ(events[3].kind, FleetEvent::Kind::kJoin);
  EXPECT_EQ(events[5].shape.shape, FleetShape::kLine);
  EXPECT_EQ(events[6].shape.offsets.size(), 4u);
}

TEST(EventsTest, BadEntriesAreNamed) {
  EXPECT_NE(ErrorOf("20 fail d9").find("entry '20 fail d9': unknown drone 'd9'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("20 join d3").find("'d3' is not a reserve"), std::string::npos);
  EXPECT_NE(ErrorOf("-1 fail d3").find("TIME"), std::string::npos);
  EXPECT_NE(ErrorOf("20 explode d3").find("unknown action 'explode'"), std::string::npos);
  EXPECT_NE(ErrorOf("20 link_down d1-d2").find("FROM->TO"), std::string::npos);
  EXPECT_NE(ErrorOf("20 link_down d1->d2 5 every 3").find("PERIOD"), std::string::npos);
  EXPECT_NE(ErrorOf("20 shape star 3").find("unknown shape 'star'"), std::string::npos);
  EXPECT_EQ(ErrorOf("20 fail d3"), "");
}

TEST(EventsTest, AFailedDronesListenersInheritItsInNeighbours) {
  FleetMode mode = InitialMode(Pentagon(), std::vector<Eigen::Vector2d>(5), AllActive());
  EXPECT_EQ(mode.topology.neighbours, Pentagon().neighbours);  // all active: the file's graph
  const auto events = ParseEventSchedule("20 fail d3", kNames, AllActive(), "--events");
  const std::string text =
      ApplyChange(Pentagon(), AllActive(), events, {20, 0, false}, kNames, nullptr, 45, mode);
  // d2 and d5 heard d3, which heard d4: they hear d4 now; d3 hears and is heard by nobody.
  EXPECT_EQ(mode.topology.neighbours[1], (std::vector<int>{4, 3}));
  EXPECT_EQ(mode.topology.neighbours[4], (std::vector<int>{3}));
  EXPECT_TRUE(mode.topology.neighbours[2].empty());
  EXPECT_TRUE(mode.cut_off.empty());
  EXPECT_FALSE(mode.target_lost);
  EXPECT_NE(text.find("d2 hears d4"), std::string::npos) << text;
}

TEST(EventsTest, TheBackupTakesTheInformedRoleAndWithoutOneTheTargetIsLost) {
  Topology file = Pentagon();
  file.informed = {false, true, false, false, false};  // d2 alone
  EventPolicy policy = AllActive();
  const auto events = ParseEventSchedule("20 fail d2", kNames, policy, "--events");
  FleetMode lost = InitialMode(file, std::vector<Eigen::Vector2d>(5), policy);
  ApplyChange(file, policy, events, {20, 0, false}, kNames, nullptr, 45, lost);
  EXPECT_TRUE(lost.target_lost);
  policy.informed_backup = {3};  // d4
  FleetMode handed = InitialMode(file, std::vector<Eigen::Vector2d>(5), policy);
  const std::string text =
      ApplyChange(file, policy, events, {20, 0, false}, kNames, nullptr, 45, handed);
  EXPECT_FALSE(handed.target_lost);
  EXPECT_TRUE(handed.topology.informed[3]);
  EXPECT_TRUE(handed.cut_off.empty());
  EXPECT_NE(text.find("d4 takes the informed role"), std::string::npos) << text;
}

TEST(EventsTest, ALinkDownThatCutsADroneOffIsReported) {
  const auto events = ParseEventSchedule("20 link_down d2->d1 5", kNames, AllActive(), "--events");
  const auto changes = ExpandSchedule(events, 100);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[1].t, 25);
  EXPECT_TRUE(changes[1].link_back);
  FleetMode mode = InitialMode(Pentagon(), std::vector<Eigen::Vector2d>(5), AllActive());
  ApplyChange(Pentagon(), AllActive(), events, changes[0], kNames, nullptr, 45, mode);
  EXPECT_EQ(mode.cut_off, (std::vector<int>{0, 2, 3}));  // d1, and d4, d3 that hear through it
  ApplyChange(Pentagon(), AllActive(), events, changes[1], kNames, nullptr, 45, mode);
  EXPECT_TRUE(mode.cut_off.empty());
  EXPECT_EQ(mode.topology.neighbours, Pentagon().neighbours);
}

TEST(EventsTest, AFlappingLinkRepeatsUntilTheHorizon) {
  const auto events =
      ParseEventSchedule("20 link_down d3->d2 2 every 10", kNames, AllActive(), "--events");
  const auto changes = ExpandSchedule(events, 45);
  // Down at 20, 30, 40; back at 22, 32, 42.
  ASSERT_EQ(changes.size(), 6u);
  EXPECT_EQ(changes[4].t, 40);
  EXPECT_EQ(changes[5].t, 42);
}

TEST(EventsTest, AShapesSlotsGoToTheDronesByLeastSquaredDistance) {
  std::vector<Eigen::Vector2d> at = {{0, 10}, {10, 0}, {0, -10}, {-10, 0}, {50, 50}};
  const auto events =
      ParseEventSchedule("1 fail d5; 2 shape polygon 10", kNames, AllActive(), "--events");
  FleetMode mode = InitialMode(Pentagon(), std::vector<Eigen::Vector2d>(5), AllActive());
  for (int c = 0; c < 2; ++c) {
    ApplyChange(Pentagon(), AllActive(), events, {events[c].t, c, false}, kNames, &at, 90, mode);
  }
  // Four slots of a square for the four active drones; each drone takes the slot at its own
  // place (the polygon starts ahead-left: at heading 90 deg its slots are these very points).
  const auto slots = *events[1].shape.Slots(4, 90);
  std::vector<Eigen::Vector2d> from(at.begin(), at.begin() + 4), to;
  for (int i = 0; i < 4; ++i) to.push_back(mode.offsets[i]);
  std::vector<int> identity(4);
  std::iota(identity.begin(), identity.end(), 0);
  // Optimal against every permutation.
  double best = INFINITY;
  std::vector<int> p = identity;
  do {
    best = std::min(best, AssignmentCost(from, slots, p));
  } while (std::next_permutation(p.begin(), p.end()));
  EXPECT_NEAR(AssignmentCost(from, to, identity), best, 1e-9);
  // An explicit shape of the wrong size is refused.
  const auto wrong =
      ParseEventSchedule("2 shape offsets 1,0 -1,0", kNames, AllActive(), "--events");
  EXPECT_THROW(ApplyChange(Pentagon(), AllActive(), wrong, {2, 0, false}, kNames, &at, 90, mode),
               InputError);
}

// A revived drone rejoins the graph it left; reviving an active drone is refused.
TEST(EventsTest, ARevivedDroneRejoinsItsGraph) {
  const auto events =
      ParseEventSchedule("20 fail d3; 30 revive d3; 40 revive d1", kNames, AllActive(), "e");
  FleetMode mode = InitialMode(Pentagon(), std::vector<Eigen::Vector2d>(5), AllActive());
  ApplyChange(Pentagon(), AllActive(), events, {20, 0, false}, kNames, nullptr, 45, mode);
  const std::string text =
      ApplyChange(Pentagon(), AllActive(), events, {30, 1, false}, kNames, nullptr, 45, mode);
  EXPECT_EQ(text, "d3 revived");
  EXPECT_EQ(mode.topology.neighbours, Pentagon().neighbours);
  EXPECT_THROW(
      ApplyChange(Pentagon(), AllActive(), events, {40, 2, false}, kNames, nullptr, 45, mode),
      InputError);
}

// The last active drone cannot fail: the formation's metrics need one drone.
TEST(EventsTest, TheLastActiveDroneCannotFail) {
  const auto events = ParseEventSchedule("1 fail d1; 2 fail d2; 3 fail d3; 4 fail d4; 5 fail d5",
                                         kNames, AllActive(), "e");
  FleetMode mode = InitialMode(Pentagon(), std::vector<Eigen::Vector2d>(5), AllActive());
  for (int c = 0; c < 4; ++c) {
    ApplyChange(Pentagon(), AllActive(), events, {events[c].t, c, false}, kNames, nullptr, 45,
                mode);
  }
  EXPECT_THROW(
      ApplyChange(Pentagon(), AllActive(), events, {5, 4, false}, kNames, nullptr, 45, mode),
      InputError);
  EXPECT_EQ(mode.active_count(), 1);
}

TEST(EventsTest, ActiveTopologyReindexesTheActiveDrones) {
  FleetMode mode = InitialMode(Pentagon(), std::vector<Eigen::Vector2d>(5), AllActive());
  const auto events = ParseEventSchedule("20 fail d3", kNames, AllActive(), "--events");
  ApplyChange(Pentagon(), AllActive(), events, {20, 0, false}, kNames, nullptr, 45, mode);
  const Topology sub = ActiveTopology(mode);
  ASSERT_EQ(sub.size(), 4);
  EXPECT_EQ(sub.neighbours[1], (std::vector<int>{3, 2}));  // d2 hears d5, d4 -> 3, 2
  EXPECT_TRUE(UnreachableFromInformed(sub).empty());
}

}  // namespace
}  // namespace formation
