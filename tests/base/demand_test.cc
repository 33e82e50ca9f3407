#include "base/demand.h"

#include <gtest/gtest.h>

#include <string>

#include "flight/actuation.h"
#include "network/network.h"

namespace formation {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

std::string FailureOf(int k, int published) {
  try {
    FORMATION_DEMAND(k >= 0 && k < published, k, published);
  } catch (const DemandError& error) {
    return error.what();
  }
  return "";
}

TEST(DemandTest, HoldingConditionPassesAndEvaluatesNoValue) {
  int evaluated = 0;
  auto count = [&] { return ++evaluated; };
  FORMATION_DEMAND(1 + 1 == 2, count());
  FORMATION_DEMAND(true);
  EXPECT_EQ(evaluated, 0);
  EXPECT_EQ(FailureOf(2, 5), "");
}

// The twin: a broken condition throws, naming the condition, the file and the values.
TEST(DemandTest, BrokenConditionThrowsWithTheConditionAndValues) {
  const std::string message = FailureOf(-1, 5);
  EXPECT_TRUE(Contains(message, "FORMATION_DEMAND failed: k >= 0 && k < published"));
  EXPECT_TRUE(Contains(message, "tests/base/demand_test.cc:"));
  EXPECT_TRUE(Contains(message, "[k, published = -1, 5]"));
  EXPECT_THROW(FORMATION_DEMAND(false), DemandError);
  EXPECT_THROW(FORMATION_DEMAND(false), std::logic_error);
}

// Release builds define NDEBUG (which empties assert()); the library's checks stay armed there.
TEST(DemandTest, LibraryPreconditionsAreArmedInThisBuild) {
#ifdef NDEBUG
  SUCCEED() << "built with NDEBUG";
#endif
  EXPECT_THROW(StateHistory(0, 0.001, 0.1), DemandError);
  StateHistory history(2, 0.001, 0.1);
  EXPECT_THROW(history.At(0, 0.0), DemandError);                   // nothing published yet
  EXPECT_THROW(history.Publish({PublishedState{}}), DemandError);  // one state for two drones
  try {
    MapToActuators({0, 0}, BodyState{}, -1.5, 0.3, 1.0);
    ADD_FAILURE() << "a negative mass was accepted";
  } catch (const DemandError& error) {
    EXPECT_TRUE(Contains(std::string(error.what()), "src/flight/actuation.cc"));
    EXPECT_TRUE(Contains(std::string(error.what()), "= -1.5, 0.3, 1]"));
  }
}

}  // namespace
}  // namespace formation
