#include "network/link.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "base/errors.h"

namespace formation {
namespace {

constexpr int kPackets = 100000;

int CountLosses(const std::string& spec, std::uint64_t seed, int packets = kPackets) {
  LossProcess process(ParseLossSpec(spec, "test"), seed);
  int lost = 0;
  for (int k = 0; k < packets; ++k) lost += process.NextLost();
  return lost;
}

// |count - N p| within 3 sigma of a binomial(N, p).
bool WithinThreeSigma(int count, double p, int n = kPackets) {
  return std::abs(count - n * p) <= 3.0 * std::sqrt(n * p * (1.0 - p));
}

TEST(LossSpecTest, ParsesTheForms) {
  EXPECT_EQ(ParseLossSpec("none", "f").kind, LossSpec::Kind::kNone);
  const LossSpec b = ParseLossSpec("bernoulli:0.2:2", "f");
  EXPECT_EQ(b.kind, LossSpec::Kind::kBernoulli);
  EXPECT_DOUBLE_EQ(b.p, 0.2);
  EXPECT_EQ(b.max_burst, 2);
  EXPECT_EQ(ParseLossSpec("bernoulli:0.2", "f").max_burst, -1);
  const LossSpec g = ParseLossSpec("gilbert:0.05:0.25:0:1", "f");
  EXPECT_EQ(g.kind, LossSpec::Kind::kGilbertElliott);
  EXPECT_NEAR(g.StationaryLossRate(), 0.05 / 0.3, 1e-15);
}

TEST(LossSpecTest, BadSpecsNameTheFieldAndTheRule) {
  auto message = [](const std::string& spec) {
    try {
      ParseLossSpec(spec, "formation/loss");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("bernoulli:1.5").find("formation/loss: P must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(message("bernoulli:-0.1").find("P must be in [0, 1]"), std::string::npos);
  EXPECT_NE(message("gilbert:0.1:2:0:1").find("PBG must be in [0, 1]"), std::string::npos);
  EXPECT_NE(message("bernoulli:0.2:1.5").find("K must be a whole number"), std::string::npos);
  EXPECT_NE(message("bernoulli:0.2:-1").find("K must be a whole number"), std::string::npos);
  EXPECT_NE(message("drop:0.2").find("unknown loss law"), std::string::npos);
  EXPECT_NE(message("bernoulli").find("expected none, bernoulli:P[:K]"), std::string::npos);
  EXPECT_NE(message("bernoulli:x").find("formation/loss"), std::string::npos);
}

TEST(LossProcessTest, BernoulliRateMatchesPWithinThreeSigma) {
  const int lost = CountLosses("bernoulli:0.2", 7);
  EXPECT_TRUE(WithinThreeSigma(lost, 0.2)) << lost;
  // The twin: the same check rejects a process whose rate is not p.
  EXPECT_FALSE(WithinThreeSigma(CountLosses("bernoulli:0.22", 7), 0.2));
  EXPECT_EQ(CountLosses("bernoulli:0", 7), 0);
  EXPECT_EQ(CountLosses("bernoulli:1", 7), kPackets);
}

TEST(LossProcessTest, SameSeedSameLossesOtherSeedOthers) {
  auto pattern = [](std::uint64_t seed) {
    LossProcess process(ParseLossSpec("gilbert:0.1:0.3:0.01:0.9", "f"), seed);
    std::string bits;
    for (int k = 0; k < 2000; ++k) bits += process.NextLost() ? '1' : '0';
    return bits;
  };
  EXPECT_EQ(pattern(11), pattern(11));
  EXPECT_NE(pattern(11), pattern(12));
}

// Lengths of the runs of consecutive losses.
std::vector<int> Bursts(const std::string& spec, std::uint64_t seed) {
  LossProcess process(ParseLossSpec(spec, "test"), seed);
  std::vector<int> bursts;
  int run = 0;
  for (int k = 0; k < kPackets; ++k) {
    if (process.NextLost()) {
      ++run;
    } else if (run > 0) {
      bursts.push_back(run);
      run = 0;
    }
  }
  return bursts;
}

TEST(LossProcessTest, GilbertMeanBurstIsOneOverPbg) {
  // Gilbert's channel (LG = 0, LB = 1): a burst is a stay in the bad state, geometric with
  // success probability PBG: mean 1 / PBG, variance (1 - PBG) / PBG^2.
  const double pbg = 0.25;
  const std::vector<int> bursts = Bursts("gilbert:0.05:0.25:0:1", 3);
  ASSERT_GT(bursts.size(), 1000u);
  double mean = 0;
  for (int b : bursts) mean += b;
  mean /= bursts.size();
  const double sigma = std::sqrt((1 - pbg) / (pbg * pbg) / bursts.size());
  EXPECT_NEAR(mean, 1.0 / pbg, 3 * sigma);
  // The twin: a chain that leaves the bad state twice as fast has bursts half as long.
  const std::vector<int> short_bursts = Bursts("gilbert:0.05:0.5:0:1", 3);
  double short_mean = 0;
  for (int b : short_bursts) short_mean += b;
  short_mean /= short_bursts.size();
  EXPECT_GT(std::abs(short_mean - 1.0 / pbg), 3 * sigma);
  // And the loss rate is the stationary one.
  const int lost = CountLosses("gilbert:0.05:0.25:0:1", 3);
  EXPECT_NEAR(lost, kPackets * 0.05 / 0.3, 0.01 * kPackets);
}

TEST(LossProcessTest, BurstCapHolds) {
  auto longest = [](const std::string& spec) {
    const std::vector<int> bursts = Bursts(spec, 5);
    return bursts.empty() ? 0 : *std::max_element(bursts.begin(), bursts.end());
  };
  EXPECT_EQ(longest("bernoulli:0.6:2"), 2);
  EXPECT_GT(longest("bernoulli:0.6"), 2);  // the twin: uncapped bursts are longer
  EXPECT_EQ(longest("gilbert:0.2:0.1:0:1:3"), 3);
  EXPECT_EQ(CountLosses("bernoulli:1:0", 5), 0);
}

TEST(JitterTest, ParsesAndBounds) {
  EXPECT_DOUBLE_EQ(ParseJitterSpec("uniform:0.01:0.02", "f").UpperBound(), 0.02);
  EXPECT_DOUBLE_EQ(ParseJitterSpec("shexp:0.005:0.01:0.05", "f").UpperBound(), 0.05);
  EXPECT_DOUBLE_EQ(ParseJitterSpec("none", "f").UpperBound(), 0.0);
  for (const char* bad : {"uniform:-0.1:0.2", "uniform:0.2:0.1", "shexp:0:0:1", "shexp:0.1:1:0.05",
                          "gauss:1", "uniform:0.1"}) {
    EXPECT_THROW(ParseJitterSpec(bad, "formation/jitter"), InputError) << bad;
  }
  try {
    ParseJitterSpec("uniform:-0.1:0.2", "formation/jitter");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("formation/jitter: LO must be >= 0"), std::string::npos);
  }
}

TEST(JitterTest, SamplesStayInsideTheLawAndMatchItsMean) {
  JitterSampler uniform(ParseJitterSpec("uniform:0.01:0.03", "f"), 1);
  JitterSampler shexp(ParseJitterSpec("shexp:0.005:0.01:1", "f"), 1);
  double sum_u = 0, sum_e = 0;
  for (int k = 0; k < kPackets; ++k) {
    const double u = uniform.Next(), e = shexp.Next();
    ASSERT_TRUE(u >= 0.01 && u <= 0.03) << u;
    ASSERT_TRUE(e >= 0.005 && e <= 1.0) << e;
    sum_u += u;
    sum_e += e;
  }
  EXPECT_NEAR(sum_u / kPackets, 0.02, 3 * 0.02 / std::sqrt(12.0 * kPackets));
  EXPECT_NEAR(sum_e / kPackets, 0.015, 3 * 0.01 / std::sqrt(double(kPackets)));
  JitterSampler capped(ParseJitterSpec("shexp:0:0.01:0.012", "f"), 2);
  for (int k = 0; k < 1000; ++k) ASSERT_LE(capped.Next(), 0.012);
}

TEST(LinkReceiverTest, AnOlderStampNeverReplacesANewerOne) {
  LinkReceiver receiver;
  EXPECT_FALSE(receiver.has_packet());
  EXPECT_TRUE(receiver.Offer(0.10));
  EXPECT_TRUE(receiver.Offer(0.20));
  EXPECT_FALSE(receiver.Offer(0.15));  // overtaken in flight: dropped as late
  EXPECT_FALSE(receiver.Offer(0.20));  // a duplicate is not newer either
  EXPECT_DOUBLE_EQ(receiver.held_stamp(), 0.20);
  EXPECT_EQ(receiver.late(), 2);
}

PublishedState Stamped(double t) {
  PublishedState s;
  s.position = {t, -t};
  return s;
}

TEST(LinkTest, ReorderedPacketsKeepTheNewestAndItsState) {
  Link link(ParseLossSpec("none", "f"), ParseJitterSpec("none", "f"), 1);
  link.Send(0.0, 0.30, Stamped(0.0));  // arrives at 0.30
  link.Send(0.1, 0.05, Stamped(0.1));  // arrives at 0.15, before the older one
  EXPECT_FALSE(link.Deliver(0.10));
  EXPECT_TRUE(std::isinf(link.Observe(0.10)));
  EXPECT_TRUE(link.Deliver(0.20));
  EXPECT_DOUBLE_EQ(link.held().position.x(), 0.1);
  EXPECT_FALSE(link.Deliver(0.35));  // the stamp-0 packet arrives late and is dropped
  EXPECT_DOUBLE_EQ(link.held().position.x(), 0.1);
  EXPECT_EQ(link.receiver().late(), 1);
  EXPECT_NEAR(link.Observe(0.35), 0.25, 1e-15);
  EXPECT_EQ(link.sent(), 2);
  EXPECT_EQ(link.lost(), 0);
}

// Flies one link: broadcasts at `rate` for `seconds`, observed every millisecond; the max age.
double MaxAge(const std::string& loss, const std::string& jitter, double latency, double rate,
              double seconds, std::uint64_t seed) {
  Link link(ParseLossSpec(loss, "f"), ParseJitterSpec(jitter, "f"), seed);
  const long period_ms = std::lround(1000.0 / rate);
  for (long ms = 0; ms <= std::lround(seconds * 1000); ++ms) {
    const double now = ms * 1e-3;
    if (ms % period_ms == 0) link.Send(now, latency, Stamped(now));
    link.Deliver(now);
    if (link.receiver().has_packet()) link.Observe(now);
  }
  return link.max_age();
}

TEST(LinkTest, AgeStaysWithinTheWorstCaseBoundAndReachesIt) {
  // 20 Hz, bursts capped at K = 2, latency 10 ms + jitter up to 20 ms: a_max = 0.03 + 3 / 20.
  const double bound = WorstCaseAge(0.03, 2, 20.0);
  EXPECT_NEAR(bound, 0.18, 1e-15);
  const double age = MaxAge("bernoulli:0.5:2", "uniform:0:0.02", 0.01, 20.0, 200.0, 9);
  EXPECT_LE(age, bound + 1e-12);
  EXPECT_GT(age, 0.9 * bound);  // the bound is tight: bursts of 2 with late arrivals happen
  // The twin: without the cap the age passes the bound.
  EXPECT_GT(MaxAge("bernoulli:0.5", "uniform:0:0.02", 0.01, 20.0, 200.0, 9), bound);
}

TEST(AgeExceedanceTest, UnionBound) {
  // T = 0.21 s at 20 Hz with no latency: k = floor(0.21 * 20) = 4 consecutive losses needed.
  EXPECT_NEAR(AgeExceedanceBound(0.1, 0.21, 0.0, 20.0, 1200), 1200 * 1e-4, 1e-15);
  EXPECT_DOUBLE_EQ(AgeExceedanceBound(0.1, 0.04, 0.0, 20.0, 1200), 1.0);  // below 1/f
  EXPECT_DOUBLE_EQ(AgeExceedanceBound(0.0, 0.21, 0.0, 20.0, 1200), 0.0);
  EXPECT_DOUBLE_EQ(AgeExceedanceBound(0.9, 0.21, 0.0, 20.0, 1200), 1.0);  // capped at 1
}

}  // namespace
}  // namespace formation

namespace formation {
namespace {

const std::vector<std::string> kDrones{"d1", "d2", "d3"};
const std::vector<std::vector<int>> kHeard{{1}, {0, 2}, {1}};  // d1 hears d2; d2 d1, d3; d3 d2

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string OverrideError(const std::string& spec) {
  try {
    ParseLinkOverrides(spec, kDrones, kHeard, "--links");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LinkOverrideTest, ParsesEachLinksOwnLaws) {
  const auto links = ParseLinkOverrides(
      "d2->d1 latency=sin2:0.1 ;d3->d2 loss=gilbert:0.1:0.5:0:1:3;", kDrones, kHeard, "--links");
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0].from, 1);
  EXPECT_EQ(links[0].to, 0);
  EXPECT_DOUBLE_EQ(links[0].latency->peak(), 0.1);
  EXPECT_FALSE(links[0].loss.has_value());
  EXPECT_EQ(links[1].loss->max_burst, 3);
  EXPECT_FALSE(links[1].latency.has_value());
}

TEST(LinkOverrideTest, BadEntriesNameTheFlagTheEntryAndTheRule) {
  EXPECT_PRED2(Contains, OverrideError("d2-d1 loss=none"),
               "--links: entry 'd2-d1 loss=none': expected \"FROM->TO");
  EXPECT_PRED2(Contains, OverrideError("d2->d1"), "entry 'd2->d1': expected");
  EXPECT_PRED2(Contains, OverrideError("d9->d1 loss=none"),
               "drone 'd9' is not in formation/drones");
  EXPECT_PRED2(Contains, OverrideError("d3->d1 loss=none"), "d1 does not hear d3");
  EXPECT_PRED2(Contains, OverrideError("d2->d1 loss=none; d2->d1 jitter=none"),
               "link d2->d1 is given twice");
  EXPECT_PRED2(Contains, OverrideError("d2->d1 delay=const:1"), "key 'delay' unknown");
  EXPECT_PRED2(Contains, OverrideError("d2->d1 loss=none loss=none"), "repeated");
  EXPECT_PRED2(Contains, OverrideError("d2->d1 loss"), "expected key=VALUE, got 'loss'");
  EXPECT_PRED2(Contains, OverrideError("d2->d1 loss=bernoulli:2"), "--links link d2->d1 loss");
  EXPECT_EQ(OverrideError("d2->d1 jitter=uniform:0:0.01"), "");
}

TEST(LinkOverrideTest, UncappedLossHasNoWorstAge) {
  NetworkSpec network;
  network.broadcast_rate_hz = 10;
  network.links = ParseLinkOverrides("d2->d1 loss=bernoulli:0.1", kDrones, kHeard, "test");
  EXPECT_TRUE(std::isinf(network.WorstLinkAge(1, 0, 0.0)));
  EXPECT_DOUBLE_EQ(network.WorstLinkAge(0, 1, 0.02), 0.12);
}

}  // namespace
}  // namespace formation
