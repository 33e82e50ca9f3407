#include "network/network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/errors.h"

namespace formation {
namespace {

PublishedState StateAt(double t) {
  PublishedState s;
  s.position = {t, 2 * t};
  s.velocity = {1, -t};
  s.acceleration = {t * t, 0};
  return s;
}

TEST(DelayLawTest, PaperLawIsSin2) {
  DelayLaw law = ParseDelayLaw("sin2:0.15", "--delay");
  EXPECT_EQ(law.kind(), DelayLaw::Kind::kSin2);
  EXPECT_DOUBLE_EQ(law.peak(), 0.15);
  EXPECT_NEAR(law.rate_bound(), 0.3, 1e-15);
  for (double t : {0.0, 0.3, 1.7, 12.0}) {
    EXPECT_DOUBLE_EQ(DelaySampler(law).Tau(t), 0.15 * std::pow(std::sin(2 * t), 2));
  }
}

TEST(DelayLawTest, ConstantAndNone) {
  EXPECT_DOUBLE_EQ(DelaySampler(ParseDelayLaw("const:0.2", "--delay")).Tau(3.0), 0.2);
  EXPECT_DOUBLE_EQ(DelaySampler(ParseDelayLaw("none", "--delay")).Tau(3.0), 0.0);
  EXPECT_DOUBLE_EQ(ParseDelayLaw("sin2:0.1:5", "--delay").rate_bound(), 0.5);
}

TEST(DelayLawTest, RandomIsBoundedRateLimitedAndReproducible) {
  const DelayLaw law = ParseDelayLaw("random:0.2:0.4:42", "--delay");
  DelaySampler a(law), b(law);  // two runs of one parsed law
  DelaySampler other(ParseDelayLaw("random:0.2:0.4:43", "--delay"));
  const double dt = 1e-3;
  double previous = a.Tau(0);
  bool differs = false;
  for (int k = 1; k < 20000; ++k) {
    const double tau = a.Tau(k * dt);
    EXPECT_GE(tau, 0.0);
    EXPECT_LE(tau, 0.2);
    EXPECT_LE(std::abs(tau - previous) / dt, 0.4 + 1e-9);
    EXPECT_EQ(tau, b.Tau(k * dt));
    differs = differs || tau != other.Tau(k * dt);
    previous = tau;
  }
  EXPECT_TRUE(differs);
}

TEST(DelayLawTest, MalformedSpecsNameTheFlag) {
  for (const char* bad :
       {"", "sin2", "sin2:", "const:-1", "const:nan", "random:0.1:0.2", "random:0.1:0:3",
        "random:0.1:0.2:x", "sin2:0.1:0", "bogus:1", "none:1", "const:0.1:2"}) {
    try {
      ParseDelayLaw(bad, "--delay");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("--delay"), std::string::npos) << error.what();
    }
  }
}

TEST(StateHistoryTest, InterpolatesLinearlyBetweenSteps) {
  const double dt = 0.01;
  StateHistory history(1, dt, 0.5);
  for (int k = 0; k <= 100; ++k) history.Publish({StateAt(k * dt)});
  // Position and velocity are linear in t, so interpolation is exact for them.
  const PublishedState s = history.At(0, 0.8234);
  EXPECT_NEAR(s.position.x(), 0.8234, 1e-12);
  EXPECT_NEAR(s.velocity.y(), -0.8234, 1e-12);
  // t^2 is not: the chord between 0.82 and 0.83.
  EXPECT_NEAR(s.acceleration.x(), 0.82 * 0.82 + 0.34 * (0.83 * 0.83 - 0.82 * 0.82), 1e-12);
  EXPECT_NE(s.acceleration.x(), 0.8234 * 0.8234);
}

TEST(StateHistoryTest, BeforeTimeZeroReadsTheInitialState) {
  StateHistory history(1, 0.01, 0.2);
  for (int k = 0; k < 10; ++k) history.Publish({StateAt(1.0 + k)});
  EXPECT_EQ(history.At(0, -0.05).position, StateAt(1.0).position);
  EXPECT_EQ(history.At(0, 0.0).position, StateAt(1.0).position);
}

TEST(StateHistoryTest, DelayChangingBetweenStepsReadsTheRightInstant) {
  // A receiver at t_k reads t_k - tau(t_k) with tau varying every step: the read instant moves
  // at 1 - tau', never backwards for tau' < 1, and lands between stored steps.
  const double dt = 0.001;
  const DelayLaw law = ParseDelayLaw("sin2:0.15", "--delay");
  DelaySampler sampler(law);
  StateHistory history(2, dt, law.peak());
  for (int k = 0; k < 3000; ++k) {
    const double t = k * dt;
    history.Publish({StateAt(t), StateAt(-t)});
    const double read = t - sampler.Tau(t);
    EXPECT_NEAR(history.At(0, read).position.x(), std::max(read, 0.0), 1e-12);
    EXPECT_NEAR(history.At(1, read).position.x(), -std::max(read, 0.0), 1e-12);
  }
}

TEST(StateHistoryTest, RingKeepsOnlyWhatTheDelayNeeds) {
  // The ring overwrites old steps; reads within max_delay must still be exact.
  StateHistory history(1, 0.01, 0.05);
  for (int k = 0; k < 1000; ++k) history.Publish({StateAt(k * 0.01)});
  EXPECT_NEAR(history.At(0, 9.99 - 0.05).position.x(), 9.94, 1e-12);
  EXPECT_NEAR(history.At(0, 9.99 - 0.013).position.x(), 9.977, 1e-12);
}

}  // namespace
}  // namespace formation
