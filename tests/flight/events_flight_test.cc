// A fleet that changes in flight, flown in MuJoCo (flight/events_stage.h, fleet/events.h): a
// failure re-formed, the informed role handed on, a join absorbed, a link lost and back, a cut-off
// reported; and physics against the schedule's verdict (analysis/schedule_analysis.h).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "analysis/schedule_analysis.h"
#include "base/errors.h"
#include "flight/events_stage.h"
#include "flight/simulation.h"
#include "support/mujoco_guard.h"

namespace formation {
namespace {

const std::string kModels = FORMATION_SOURCE_DIR "/models/";

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A shipped fleet file with its custom fields edited: `replace` pairs of (old, new) text.
Fleet Edited(const std::string& file,
             const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string xml = Read(kModels + file);
  for (const auto& [from, to] : edits) {
    const size_t at = xml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  }
  return FleetFromModel(CompileMjcfString(xml, file), file);
}

RunSummary Fly(const Fleet& fleet, double duration, const std::string& events = "",
               const std::string& delay = "") {
  SimulationOptions options;
  options.duration_s = duration;
  if (!events.empty()) options.events = events;
  if (!delay.empty()) options.delay = ParseDelayLaw(delay, "--delay");
  return Simulate(fleet, options).summary;
}

TEST(EventsFlightTest, ThePentagonLosesD3AndTheFourReformASquare) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5_failure.xml");
  const RunResult result = Simulate(fleet, {.duration_s = 80});
  const RunSummary& s = result.summary;
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].entry, "20 fail d3");
  EXPECT_EQ(s.events[0].active, 4);
  ASSERT_TRUE(s.events[0].reform_time_s);
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_LE(s.final.formation_error_m, 0.1);  // over the four active drones, square slots
  EXPECT_EQ(s.safety.collisions, 0);
  // The telemetry's statuses: d3 failed from 20 s on, the others active throughout.
  const Telemetry& t = result.telemetry;
  ASSERT_TRUE(t.statuses);
  EXPECT_EQ(t.samples.front().status[2], 0);
  EXPECT_EQ(t.samples.back().status[2], 1);
  EXPECT_EQ(t.samples.back().status[0], 0);
  // The four end on a square of circumradius 30 m: every drone 30 m from their centroid.
  const auto& last = t.samples.back().drones;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (int i : {0, 1, 3, 4}) centroid += Eigen::Vector2d(last[i].x, last[i].y) / 4;
  for (int i : {0, 1, 3, 4}) {
    EXPECT_NEAR((Eigen::Vector2d(last[i].x, last[i].y) - centroid).norm(), 30.0, 0.2) << i;
  }
}

// Twin: the same failure two seconds before the end has not re-formed by then.
TEST(EventsFlightTest, AFailureJustBeforeTheEndHasNotReformed) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5_failure.xml");
  const RunSummary s = Fly(fleet, 80, "78 fail d3");
  EXPECT_GT(s.final.formation_error_m, 0.1);
  EXPECT_FALSE(s.events.at(0).reform_time_s);
}

// One informed drone, d2, with d4 as its backup: d2 fails, d4 takes the role, and the fleet
// keeps xi*. Its twin without a backup reports that the target is lost.
TEST(EventsFlightTest, TheInformedDronesFailureHandsTheRoleToTheBackup) {
  const std::pair<std::string, std::string> one_informed = {
      "<text name=\"formation/informed\" data=\"d2 d5\"/>",
      "<text name=\"formation/informed\" data=\"d2\"/>"};
  const Fleet backed =
      Edited("pentagon5.xml",
             {one_informed,
              {"<custom>", "<custom><text name=\"formation/informed_backup\" data=\"d4\"/>"}});
  const RunSummary s = Fly(backed, 100, "20 fail d2");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_NE(s.events[0].change.find("d4 takes the informed role"), std::string::npos)
      << s.events[0].change;
  EXPECT_FALSE(s.events[0].target_lost);
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_LE(s.final_velocity_error_mps, 0.05);
  EXPECT_LE(s.final.formation_error_m, 0.1);

  const Fleet alone = Edited("pentagon5.xml", {one_informed});
  const RunSummary lost = Fly(alone, 100, "20 fail d2");
  ASSERT_EQ(lost.events.size(), 1u);
  EXPECT_TRUE(lost.events[0].target_lost);
  EXPECT_NE(lost.events[0].change.find("target lost"), std::string::npos);
}

// A reserve drone joins at 10 s and is absorbed: six drones in formation at the end. Its twin,
// never joining, stays a reserve: five in formation, the sixth's status 2 throughout.
TEST(EventsFlightTest, AReserveJoinsAndIsAbsorbed) {
  const Fleet fleet = Edited(
      "hexagon6.xml", {{"<custom>", "<custom><text name=\"formation/reserve\" data=\"d6\"/>"}});
  const RunResult joined = Simulate(fleet, {.duration_s = 100, .events = "10 join d6"});
  ASSERT_EQ(joined.summary.events.size(), 1u);
  EXPECT_EQ(joined.summary.events[0].active, 6);
  EXPECT_LE(joined.summary.final.formation_error_m, 0.1);
  EXPECT_EQ(joined.telemetry.samples.back().status[5], 0);
  const RunResult parked = Simulate(fleet, {.duration_s = 100});
  EXPECT_TRUE(parked.summary.events.empty());
  EXPECT_EQ(parked.telemetry.samples.back().status[5], 2);
  EXPECT_LE(parked.summary.final.formation_error_m, 0.1);  // the five, without d6
}

// A link lost for 5 s and back, read continuously and over packets (the packet network rebuilds
// its links: the link that comes back starts again from the sender's delayed state).
TEST(EventsFlightTest, ALinkDownForFiveSecondsComesBack) {
  for (const std::string file : {"pentagon5.xml", "pentagon5_lossy.xml"}) {
    const Fleet fleet = LoadFleet(kModels + file);
    const RunSummary s = Fly(fleet, 90, "30 link_down d3->d2 5");
    ASSERT_EQ(s.events.size(), 2u) << file;
    EXPECT_EQ(s.events[1].t, 35) << file;
    EXPECT_NE(s.events[1].change.find("link d3->d2 back"), std::string::npos) << file;
    EXPECT_FALSE(s.diverged) << file << s.divergence_reason;
    EXPECT_LE(s.final.formation_error_m, 0.1) << file;
    ASSERT_TRUE(s.events[1].reform_time_s) << file;
  }
}

TEST(EventsFlightTest, ACutOffIsReportedByTheFlight) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5.xml");
  const RunSummary s = Fly(fleet, 40, "20 link_down d2->d1");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_TRUE(s.events[0].cut_off);
  EXPECT_NE(s.events[0].change.find("cut off, no repair possible: d1"), std::string::npos)
      << s.events[0].change;
}

// The file's own schedule is the scenario's: a shorter flight flies what it reaches and lists the
// rest as not flown. Its twin: the same entry given for this flight (--events) is refused.
TEST(EventsFlightTest, AShorterFlightOfTheFilesScheduleListsWhatItDidNotReach) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5_failure.xml");
  const RunSummary s = Fly(fleet, 10);
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(s.events_not_flown, std::vector<std::string>{"20 fail d3"});
  EXPECT_THROW(Fly(fleet, 10, "20 fail d3"), InputError);
}

TEST(EventsFlightTest, BadSchedulesAreInputErrorsNamingTheEntry) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5.xml");
  const auto message = [&](const std::string& events) -> std::string {
    try {
      Fly(fleet, 60, events);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  EXPECT_NE(message("20 fail d9").find("'20 fail d9': unknown drone 'd9'"), std::string::npos);
  EXPECT_NE(message("90 fail d3").find("'90 fail d3': at 90 s, after the flight's end"),
            std::string::npos);
  EXPECT_NE(message("20 join d3").find("'20 join d3': drone 'd3' is not a reserve"),
            std::string::npos);
  EXPECT_NE(message("20 fail d3; 30 fail d3").find("'30 fail d3' at 30 s: drone 'd3' is failed"),
            std::string::npos);
  EXPECT_EQ(message(""), "");
}

// Physics against theory. At a constant delay of 0.43 s the pentagon's full graph is unstable
// (exact margin 0.4086 s) and the graph without d3 -> d2 is not (0.4445 s). A schedule that ends
// in the full graph diverges, and the analysis said its final mode is not certified; its twin,
// ending without the link, re-forms, and the analysis certified its final mode.
TEST(EventsFlightTest, AScheduleEndsAsItsFinalModesVerdictSays) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5.xml");
  const DelayLaw law = ParseDelayLaw("const:0.43", "--delay");
  AnalysisOptions exact;
  exact.theorem1 = exact.theorem2 = exact.wirtinger = false;
  const auto judge = [&](const std::string& text) {
    return AnalyzeSchedule(
        fleet, ParseEventSchedule(text, fleet.names(), fleet.policy, "--events"), fleet.gains, 0.5,
        law, std::nullopt, [&](int) { return exact; }, "--events");
  };
  const std::string back = "0 link_down d3->d2; 20 link_up d3->d2";
  const ScheduleAnalysis unstable = judge(back);
  EXPECT_EQ(unstable.verdict, ScheduleVerdict::kNotCertified) << unstable.reason;
  const ModeAnalysis& full = unstable.modes.at(unstable.sequence.back());
  EXPECT_LT(full.report->exact_margin.tau_s, 0.43);
  const RunSummary diverges = Fly(fleet, 200, back, "const:0.43");
  EXPECT_TRUE(diverges.diverged);

  const std::string stays = "0 link_down d3->d2";
  const ScheduleAnalysis stable = judge(stays);
  EXPECT_EQ(stable.verdict, ScheduleVerdict::kFinalCertified) << stable.reason;
  EXPECT_TRUE(stable.modes.at(stable.sequence.back()).certified());
  const RunSummary forms = Fly(fleet, 200, stays, "const:0.43");
  EXPECT_FALSE(forms.diverged) << forms.divergence_reason;
  EXPECT_LE(forms.final.formation_error_m, 0.1);
}

// A mode whose certificate holds re-forms in MuJoCo: the failure pentagon's every mode is
// certified for its delay law, and it flies into the square (above).
TEST(EventsFlightTest, TheFailurePentagonsEveryModeIsCertified) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5_failure.xml");
  AnalysisOptions options;
  options.wirtinger = false;
  const ScheduleAnalysis s = AnalyzeSchedule(
      fleet, fleet.events, fleet.gains, fleet.delay_rate_bound, fleet.delay, std::nullopt,
      [&](int) { return options; }, "events");
  EXPECT_EQ(s.verdict, ScheduleVerdict::kCertified) << s.reason;
  ASSERT_EQ(s.modes.size(), 2u);
  EXPECT_EQ(s.modes[1].mode.active_count(), 4);
}

// A flapping link (down 2 s every 10 s) switches without end: certified only if its modes share
// one functional; at a delay near each mode's own Theorem 2 T_max they do not.
TEST(EventsFlightTest, AFlappingLinkNeedsACommonFunctional) {
  const Fleet fleet = LoadFleet(kModels + "pentagon5.xml");
  AnalysisOptions options;
  options.wirtinger = false;
  const auto judge = [&](const std::string& delay) {
    return AnalyzeSchedule(
        fleet,
        ParseEventSchedule("20 link_down d3->d2 2 every 10", fleet.names(), fleet.policy, "e"),
        fleet.gains, 0.5, ParseDelayLaw(delay, "--delay"), std::nullopt,
        [&](int) { return options; }, "e");
  };
  const ScheduleAnalysis low = judge("sin2:0.15");
  EXPECT_TRUE(low.flapping);
  EXPECT_EQ(low.switching.size(), 2u);
  ASSERT_TRUE(low.switching_lmi);
  EXPECT_EQ(low.verdict, ScheduleVerdict::kCertified) << low.reason;
  // 0.37 s: each mode alone has Theorem 2 T_max above it (0.390, 0.408 s), the pair 0.3465 s.
  const ScheduleAnalysis high = judge("random:0.37:0.5:1");
  ASSERT_TRUE(high.switching_lmi);
  EXPECT_FALSE(high.switching_lmi->certified());
  EXPECT_EQ(high.verdict, ScheduleVerdict::kNotCertified) << high.reason;
}

// The shipped swarm scenario: 100 drones, a reserve joining at 10 s and ten failures from 50 s to
// 140 s, one every 10 s, the filter on. It re-forms after the last (and reports each re-form
// time) with no collision, the failed drones coasting through it as obstacles.
TEST(EventsFlightTest, TheSwarmLosesTenDronesAndReforms) {
  const Fleet fleet = LoadFleet(kModels + "swarm100_failures.xml");
  SimulationOptions options;
  options.duration_s = 200;
  options.telemetry_rate_hz = 1;
  const RunSummary s = Simulate(fleet, options).summary;
  ASSERT_EQ(s.events.size(), 11u);
  int failures = 0;
  for (const EventSummary& e : s.events) failures += e.entry.find(" fail ") != std::string::npos;
  EXPECT_EQ(failures, 10);
  EXPECT_EQ(s.events.back().active, 90);
  ASSERT_TRUE(s.events.back().reform_time_s);
  EXPECT_FALSE(s.diverged) << s.divergence_reason;
  EXPECT_LE(s.final.formation_error_m, 0.1);
  EXPECT_EQ(s.safety.collisions, 0);
  for (const EventSummary& e : s.events) {
    std::printf(
        "%6.1f s  %-16s re-formed in %s\n", e.t, e.entry.c_str(),
        e.reform_time_s ? std::to_string(*e.reform_time_s).c_str() : "(not before the next)");
  }
}

}  // namespace
}  // namespace formation
