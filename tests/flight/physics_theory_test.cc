// Physics agrees with theory: the exact constant-delay margin that the analysis computes from the
// model's graph and gains separates the MuJoCo runs that form from those that diverge, on the
// pentagon and on the 100-drone swarm; and a delay law whose peak is the small-gain certificate
// (any tau(t) up to it) lets the swarm form. The swarm flies as shipped, with the safety filter
// on (flight/safety.h); the pentagon both ways: the filter changes neither verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "analysis/delay_margin.h"
#include "analysis/delay_system.h"
#include "analysis/delay_verdict.h"
#include "analysis/small_gain.h"
#include "fleet/model.h"
#include "flight/simulation.h"

namespace formation {
namespace {

const std::string kPentagon = FORMATION_SOURCE_DIR "/models/pentagon5.xml";
const std::string kSwarm100 = FORMATION_SOURCE_DIR "/models/swarm100.xml";

double ExactMargin(const Fleet& fleet) {
  const DelayMarginResult margin =
      ExactDelayMargin(ReducedConsensusSystem(fleet.topology, fleet.gains));
  EXPECT_EQ(margin.status, DelayMarginStatus::kFound);
  return margin.tau_s;
}

// The n x n method of fleets (the 3n-1-state sweep is slow at 100 drones), checked.
double ExactFleetMargin(const Fleet& fleet) {
  const DelayMarginResult margin = ExactConsensusMargin(fleet.topology, fleet.gains);
  EXPECT_EQ(margin.status, DelayMarginStatus::kFound);
  return margin.tau_s;
}

RunSummary FlyWithDelay(const Fleet& fleet, const std::string& delay,
                        std::optional<bool> safety_filter = std::nullopt) {
  SimulationOptions options;
  options.duration_s = 60;
  options.delay = ParseDelayLaw(delay, "test");
  options.safety_filter = safety_filter;
  return Simulate(fleet, options).summary;
}

RunSummary FlyWithConstantDelay(const Fleet& fleet, double tau,
                                std::optional<bool> safety_filter = std::nullopt) {
  char spec[64];
  std::snprintf(spec, sizeof spec, "const:%.6f", tau);
  return FlyWithDelay(fleet, spec, safety_filter);
}

TEST(PhysicsTheoryTest, FormsBelowTheExactMargin) {
  const Fleet fleet = LoadFleet(kPentagon);
  for (bool filter : {false, true}) {
    const RunSummary s = FlyWithConstantDelay(fleet, 0.9 * ExactMargin(fleet), filter);
    EXPECT_FALSE(s.diverged) << s.divergence_reason;
    EXPECT_LE(s.final.formation_error_m, 0.1) << filter;
    EXPECT_LE(s.final_velocity_error_mps, 0.05) << filter;
    EXPECT_LE(s.final.heading_error_deg, 0.1) << filter;
    // Near its margin the loop rings, and the pentagon without the filter collides on the way.
    if (filter) {
      EXPECT_EQ(s.safety.collisions, 0);
    } else {
      EXPECT_GE(s.safety.collisions, 1);
    }
  }
}

TEST(PhysicsTheoryTest, DivergesAboveTheExactMargin) {
  const Fleet fleet = LoadFleet(kPentagon);
  for (bool filter : {false, true}) {
    const RunSummary s = FlyWithConstantDelay(fleet, 1.15 * ExactMargin(fleet), filter);
    EXPECT_TRUE(s.diverged) << filter;
    EXPECT_LT(s.end_time_s, 60.0) << filter;
  }
}

// Issue 12: a sampled, lossy, jittery network whose worst-case age of information (link.h:
// latency 10 ms + jitter 20 ms + (K + 1) / f with K = 2 at 20 Hz: 0.18 s) is within the
// pentagon's per-link certificate (network_certificate.h, self terms local) forms the pentagon ...
TEST(PhysicsTheoryTest, LossyNetworkWithinTheCertifiedAgeForms) {
  Fleet fleet = LoadFleet(kPentagon);
  fleet.network.broadcast_rate_hz = 20;
  fleet.network.loss = ParseLossSpec("bernoulli:0.2:2", "test");
  fleet.network.jitter = ParseJitterSpec("uniform:0:0.02", "test");
  fleet.network.self_terms = NetworkSpec::SelfTerms::kLocal;
  fleet.network.seed = 3;
  const double worst_age = WorstCaseAge(0.01 + 0.02, 2, 20);
  const NetworkAge age = NetworkAgeBound(fleet.topology, fleet.gains,
                                         ParseDelayLaw("const:0.01", "test"), fleet.network);
  ASSERT_DOUBLE_EQ(age.worst_age_s, worst_age);
  ASSERT_EQ(age.certificate.status, SmallGainStatus::kCertified) << age.certificate.reason;
  const RunSummary s = FlyWithDelay(fleet, "const:0.01");
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_LE(s.final.formation_error_m, 0.1);
  EXPECT_LE(s.final_velocity_error_mps, 0.05);
  for (const LinkSummary& link : s.links) EXPECT_LE(link.max_age_s, worst_age + 1e-9);
}

// Heterogeneous links: models/pentagon5_lossy.xml with one slow link d5 -> d2 (0.5 s latency, no
// loss: its age reaches 0.57 s, past T_link = 0.296 s, which the uniform worst case would need)
// is certified channel by channel and forms the pentagon.
TEST(PhysicsTheoryTest, OneSlowLinkWithinTheStructuredCertificateForms) {
  Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5_lossy.xml");
  fleet.network.links =
      ParseLinkOverrides("d5->d2 latency=const:0.5 loss=none", {"d1", "d2", "d3", "d4", "d5"},
                         fleet.topology.neighbours, "test");
  const DelayLaw latency = fleet.delay;
  const NetworkAge age = NetworkAgeBound(fleet.topology, fleet.gains, latency, fleet.network);
  ASSERT_NEAR(age.worst_age_s, 0.57, 1e-12);
  ASSERT_LT(age.certified_t_s, age.worst_age_s);
  ASSERT_EQ(age.certificate.status, SmallGainStatus::kCertified) << age.certificate.reason;
  const RunSummary s = FlyWithDelay(fleet, fleet.delay.spec());
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_LE(s.final.formation_error_m, 0.1);
  EXPECT_LE(s.final_velocity_error_mps, 0.05);
  for (const LinkSummary& link : s.links) {
    EXPECT_LE(link.max_age_s,
              fleet.network.WorstLinkAge(link.from, link.to, latency.peak()) + 1e-9);
  }
}

// Twin of the test above: the same age, 0.57 s, on every link of the same fleet is not certified
// (docs/network.md: each channel carries its own bound, so one slow link is not all links slow).
TEST(PhysicsTheoryTest, TheSlowLinksAgeOnEveryLinkIsNotCertified) {
  Fleet fleet = LoadFleet(FORMATION_SOURCE_DIR "/models/pentagon5_lossy.xml");
  std::string every_link;
  for (const char* link : {"d2->d1", "d3->d2", "d5->d2", "d4->d3", "d1->d4", "d3->d5"}) {
    every_link += std::string(every_link.empty() ? "" : "; ") + link +
                  " latency=const:0.5 loss=none";
  }
  fleet.network.links = ParseLinkOverrides(every_link, {"d1", "d2", "d3", "d4", "d5"},
                                           fleet.topology.neighbours, "test");
  const NetworkAge age = NetworkAgeBound(fleet.topology, fleet.gains, fleet.delay, fleet.network);
  ASSERT_NEAR(age.worst_age_s, 0.57, 1e-12);
  EXPECT_NE(age.certificate.status, SmallGainStatus::kCertified);
  EXPECT_EQ(Verdict(AnalysisReport{}, age), DelayVerdict::kNotCertified);
}

// ... and a 100 Hz network whose constant latency is 1.15 x the exact constant-delay margin
// does not.
TEST(PhysicsTheoryTest, NetworkAboveTheExactMarginDiverges) {
  Fleet fleet = LoadFleet(kPentagon);
  fleet.network.broadcast_rate_hz = 100;
  const RunSummary s = FlyWithConstantDelay(fleet, 1.15 * ExactMargin(fleet));
  EXPECT_TRUE(s.diverged);
  EXPECT_LT(s.end_time_s, 60.0);
}

// The swarm under `delay` forms without the filter in 60 s and with it (no collision) in 120 s:
// the filter's barriers slow the transient near the delay bounds.
void ExpectFormsBothWays(const Fleet& fleet, const std::string& delay) {
  for (bool filter : {false, true}) {
    SimulationOptions options;
    options.duration_s = filter ? 120 : 60;
    options.delay = ParseDelayLaw(delay, "test");
    options.safety_filter = filter;
    const RunSummary s = Simulate(fleet, options).summary;
    EXPECT_FALSE(s.diverged) << s.divergence_reason;
    EXPECT_TRUE(s.settle_time_s.has_value()) << filter;
    EXPECT_LE(s.final.formation_error_m, 0.1) << filter;
    EXPECT_LE(s.final_velocity_error_mps, 0.05) << filter;
    if (filter) {
      EXPECT_EQ(s.safety.collisions, 0);
    }
  }
}

// Both ways, as the random-delay test below: near the margin the filter's barriers slow the
// transient (0.52 m left at 60 s), so the filtered flight gets 120 s.
TEST(PhysicsTheoryTest, SwarmFormsBelowTheExactMargin) {
  const Fleet fleet = LoadFleet(kSwarm100);
  const double margin = ExactFleetMargin(fleet);
  char spec[64];
  std::snprintf(spec, sizeof spec, "const:%.6f", 0.9 * margin);
  ExpectFormsBothWays(fleet, spec);
}

// Twin. At 1.15 x the margin the crossing mode grows slowly (its real part is small), so after
// 60 s the swarm has not yet tripped the divergence check but is far from any formation: flying
// at a target speed of 50 m/s, its velocity error exceeds 10 m/s.
TEST(PhysicsTheoryTest, SwarmDoesNotFormAboveTheExactMargin) {
  const Fleet fleet = LoadFleet(kSwarm100);
  const RunSummary s = FlyWithConstantDelay(fleet, 1.15 * ExactFleetMargin(fleet));
  EXPECT_FALSE(s.settle_time_s.has_value());
  EXPECT_GT(s.final.formation_error_m, 10.0);
  EXPECT_GT(s.final_velocity_error_mps, 10.0);
}

// Both ways: the certificate is the protocol's, and the filter (on in the shipped file) only
// slows the transient here, where its barriers meet the delay's larger swings: the swarm settles
// at 33 s without it and at 61 s with it, so the filtered flight gets 120 s.
TEST(PhysicsTheoryTest, SwarmFormsUnderARandomDelayPeakingAtTheSmallGainBound) {
  const Fleet fleet = LoadFleet(kSwarm100);
  ASSERT_TRUE(fleet.safety.filter);
  const SmallGainResult bound = SmallGainTmax(fleet.topology, fleet.gains);
  ASSERT_EQ(bound.status, SmallGainStatus::kCertified) << bound.reason;
  char spec[64];
  // Rounded down: the peak never exceeds the certified bound.
  std::snprintf(spec, sizeof spec, "random:%.6f:0.5:1", std::floor(bound.t_max_s * 1e6) / 1e6);
  ExpectFormsBothWays(fleet, spec);
}

}  // namespace
}  // namespace formation
