// Sweeps (src/sweep.h): case expansion and ids, rows equal to single flights, threads equal to a
// serial loop, the journal that resumes without flying a case twice, and `formation sweep`.
#include "sweep/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "base/errors.h"
#include "fleet/model.h"
#include "flight/simulation.h"
#include "support/subprocess.h"

namespace formation {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPentagon = FORMATION_SOURCE_DIR "/models/pentagon5.xml";

// A fresh folder per test, removed after it.
class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("formation_sweep_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// 2 x 3 short flights of the pentagon: constant delays on both sides of its 0.39 s margin.
json SmallGrid() {
  return {
      {"base", {{"model", kPentagon}, {"duration", 0.4}}},
      {"grid", {{"delay", {"const:0.05", "const:0.2", "const:0.6"}}, {"gain_scale", {1.0, 1.5}}}}};
}

TEST_F(SweepTest, GridExpandsInSortedKeyOrderWithStableIds) {
  const std::vector<json> cases = ExpandSweep(SmallGrid(), "grid.json");
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0]["delay"], "const:0.05");
  EXPECT_EQ(cases[1]["delay"], "const:0.05");  // gain_scale after delay: it varies fastest
  EXPECT_EQ(cases[1]["gain_scale"], 1.5);
  std::set<std::string> ids;
  for (const json& c : cases) ids.insert(c["id"].get<std::string>());
  EXPECT_EQ(ids.size(), 6u);
  // The id is a function of the parameters alone.
  EXPECT_EQ(
      ResolveCase(
          {{"model", kPentagon}, {"duration", 0.4}, {"delay", "const:0.6"}, {"gain_scale", 1.5}},
          "again")["id"],
      cases[5]["id"]);
  EXPECT_NE(
      ResolveCase(
          {{"model", kPentagon}, {"duration", 0.41}, {"delay", "const:0.6"}, {"gain_scale", 1.5}},
          "again")["id"],
      cases[5]["id"]);
}

TEST_F(SweepTest, BadSweepsNameTheCaseAndKey) {
  auto message = [](json sweep) {
    sweep["base"] = {{"model", kPentagon}};
    try {
      ExpandSweep(sweep, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"cases", {{{"gain", "1,2,3,4"}}}}}),
            "s.json: case 0: unknown key 'gain' (expected model, gains, gain_scale, delay, seed, "
            "network, duration, bounds, events)");
  // The network: its own keys, laws and the fleet's graph, named with the case.
  EXPECT_EQ(message({{"cases", {{{"network", {{"rate", 20}}}}}}}),
            "s.json: case 0: network: unknown key 'rate' (expected broadcast_rate, loss, jitter, "
            "links)");
  EXPECT_NE(message({{"cases", {{{"network", {{"broadcast_rate", 20}, {"loss", "bernoulli:2"}}}}}}})
                .find("case 0: network: loss"),
            std::string::npos);
  EXPECT_NE(
      message({{"cases", {{{"network", {{"broadcast_rate", 20}, {"links", "d4->d2 loss=none"}}}}}}})
          .find("case 0: --links: entry 'd4->d2 loss=none': d2 does not hear d4"),
      std::string::npos);
  EXPECT_NE(message({{"cases", {{{"network", {{"loss", "bernoulli:0.1"}}}}}}})
                .find("case 0: --loss: needs packets"),
            std::string::npos);
  EXPECT_NE(message({{"cases", {{{"duration", 0.1}}, {{"duration", 0.1}}}}})
                .find("s.json: case 1: the same parameters as case 0"),
            std::string::npos);
  EXPECT_NE(message({{"cases", {{{"gain_scale", -1}}}}}).find("case 0: gain_scale"),
            std::string::npos);
  EXPECT_NE(message({{"cases", {{{"seed", 3}}}}}).find("seed applies only to a random"),
            std::string::npos);
  EXPECT_NE(message({{"grid", {{"duration", {0.1}}}}, {"cases", {json::object()}}})
                .find("exactly one of"),
            std::string::npos);
}

TEST_F(SweepTest, RowIsTheFlightsSummary) {
  const json c = ResolveCase(
      {{"model", kPentagon}, {"duration", 0.4}, {"delay", "const:0.2"}, {"gain_scale", 1.5}},
      "case");
  const json row = RunSweepCase(c);
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 0.4;
  options.delay = ParseDelayLaw("const:0.2", "test");
  options.gains =
      Gains{fleet.gains.k1 * 1.5, fleet.gains.k2 * 1.5, fleet.gains.k3 * 1.5, fleet.gains.k4 * 1.5};
  const RunResult alone = Simulate(fleet, options);
  EXPECT_EQ(row["formation_error_m"].get<double>(), alone.summary.final.formation_error_m);
  EXPECT_EQ(row["velocity_error_mps"].get<double>(), alone.summary.final_velocity_error_mps);
  EXPECT_EQ(row["k3"].get<double>(), fleet.gains.k3 * 1.5);
  EXPECT_EQ(row["diverged"].get<bool>(), alone.summary.diverged);
  EXPECT_EQ(row["id"], c["id"]);
}

// A case over packets (issue 12) is the flight with those flags; a case without a network keeps
// the id it had before the key existed (the stability map's CSV quotes ids).
TEST_F(SweepTest, NetworkCaseIsTheFlightOverThosePackets) {
  const json c = ResolveCase({{"model", kPentagon},
                              {"duration", 2},
                              {"delay", "const:0.01"},
                              {"network", {{"loss", "bernoulli:0.2:2"}, {"broadcast_rate", 20}}}},
                             "case");
  const json row = RunSweepCase(c);
  const Fleet fleet = LoadFleet(kPentagon);
  SimulationOptions options;
  options.duration_s = 2;
  options.delay = ParseDelayLaw("const:0.01", "test");
  options.broadcast_rate_hz = 20;
  options.loss = ParseLossSpec("bernoulli:0.2:2", "test");
  const RunResult alone = Simulate(fleet, options);
  EXPECT_EQ(row["formation_error_m"].get<double>(), alone.summary.final.formation_error_m);
  EXPECT_EQ(row["broadcast_rate_hz"], 20.0);
  EXPECT_EQ(row["loss"], "bernoulli:0.2:2");
  EXPECT_GT(row["packets_lost"].get<int>(), 0);
  EXPECT_LE(row["max_age_s"].get<double>(), 0.01 + 3 / 20.0 + 1e-9);
  const json plain = RunSweepCase(
      ResolveCase({{"model", kPentagon}, {"duration", 2}, {"delay", "const:0.01"}}, "plain"));
  EXPECT_TRUE(plain["packets_lost"].is_null());
  EXPECT_NE(plain["formation_error_m"], row["formation_error_m"]);
  EXPECT_EQ(ResolveCase(
                {{"model", "models/pentagon5.xml"}, {"gain_scale", 0.6}, {"delay", "const:0.528"}},
                "map")["id"],
            "349730937a6ca541");  // docs/stability_map.csv, line 35
}

// A case's events (issue 24) are the flight with that schedule; its twin without them differs, and
// keeps the id it had before the key existed.
TEST_F(SweepTest, EventsCaseIsTheFlightWithThatSchedule) {
  const json c = ResolveCase({{"model", kPentagon}, {"duration", 25}, {"events", "20 fail d3"}},
                             "case");
  const json row = RunSweepCase(c);
  SimulationOptions options;
  options.duration_s = 25;
  options.events = "20 fail d3";
  const RunResult alone = Simulate(LoadFleet(kPentagon), options);
  EXPECT_EQ(row["formation_error_m"].get<double>(), alone.summary.final.formation_error_m);
  const json plain = ResolveCase({{"model", kPentagon}, {"duration", 25}}, "plain");
  EXPECT_NE(plain["id"], c["id"]);
  EXPECT_NE(RunSweepCase(plain)["formation_error_m"], row["formation_error_m"]);
  EXPECT_THROW(ResolveCase({{"model", kPentagon}, {"events", 3}}, "case"), InputError);
}

TEST_F(SweepTest, ThreadsGiveTheRowsOfASerialLoop) {
  const std::vector<json> cases = ExpandSweep(SmallGrid(), "grid.json");
  SweepRunOptions serial, pool;
  serial.threads = 1;
  pool.threads = 3;
  const SweepRunResult a = RunSweep(cases, serial);
  const SweepRunResult b = RunSweep(cases, pool);
  ASSERT_EQ(a.rows.size(), cases.size());
  for (size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(a.rows[i], b.rows[i]) << i;
  EXPECT_EQ(b.flown, 6);
}

TEST_F(SweepTest, InterruptedSweepResumesWithoutFlyingACaseTwice) {
  const std::vector<json> cases = ExpandSweep(SmallGrid(), "grid.json");
  const std::string path = (dir_ / "j" / "journal.jsonl").string();
  const std::int64_t before = SweepFlightsFlown();
  SweepRunResult first;
  {
    SweepJournal journal(path);
    SweepRunOptions options;
    options.threads = 2;
    options.journal = &journal;
    options.progress = [](const json&, int done, int) { return done < 2; };  // "Ctrl-C"
    first = RunSweep(cases, options);
  }
  EXPECT_TRUE(first.stopped);
  EXPECT_GE(first.flown, 2);
  EXPECT_LT(first.flown, 6);
  // A kill during a write leaves a torn line: cut off when the journal is opened again.
  { std::ofstream(path, std::ios::app) << "{\"id\": \"torn"; }
  SweepJournal journal(path);
  EXPECT_EQ(static_cast<int>(journal.rows().size()), first.flown);
  SweepRunOptions options;
  options.threads = 2;
  options.journal = &journal;
  const SweepRunResult second = RunSweep(cases, options);
  EXPECT_EQ(second.from_journal, first.flown);
  EXPECT_EQ(first.flown + second.flown, 6);
  EXPECT_EQ(SweepFlightsFlown() - before, 6);  // no case flown twice
  SweepRunOptions one_thread;
  one_thread.threads = 1;
  const SweepRunResult serial = RunSweep(cases, one_thread);
  for (size_t i = 0; i < cases.size(); ++i) EXPECT_EQ(second.rows[i], serial.rows[i]) << i;
  // Every line of the journal is one whole row, each case once.
  std::ifstream in(path);
  std::set<std::string> ids;
  int lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    ids.insert(json::parse(line)["id"].get<std::string>());
  }
  EXPECT_EQ(lines, 6);
  EXPECT_EQ(ids.size(), 6u);
}

TEST_F(SweepTest, JournalLineThatIsNotARowIsRefused) {
  const std::string path = (dir_ / "bad.jsonl").string();
  { std::ofstream(path) << "{\"id\": \"a\"}\n[1, 2]\n"; }
  try {
    SweepJournal journal(path);
    FAIL() << "accepted a journal with a non-row line";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "journal " + path + ": line 2: expected a row (a JSON object with an \"id\")");
  }
}

TEST_F(SweepTest, CommandWritesTheTableAndResumesFromItsJournal) {
  const std::string sweep = (dir_ / "sweep.json").string();
  const std::string out = (dir_ / "out" / "table.csv").string();
  { std::ofstream(sweep) << SmallGrid().dump(); }
  const auto first = testing::Formation("sweep --sweep " + sweep + " --out " + out);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("6 cases (0 from the journal"), std::string::npos) << first.output;
  std::ifstream table(out);
  std::string header;
  std::getline(table, header);
  EXPECT_EQ(
      header.rfind(
          "id,model,k1,k2,k3,k4,gain_scale,delay,seed,broadcast_rate_hz,loss,jitter,link_laws,"
          "duration_s,",
          0),
      0u);
  int rows = 0;
  for (std::string line; std::getline(table, line);) ++rows;
  EXPECT_EQ(rows, 6);
  const auto again = testing::Formation("sweep --sweep " + sweep + " --out " + out);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("6 cases (6 from the journal " + out + ".jsonl, 0 flown)"),
            std::string::npos)
      << again.output;
}

TEST_F(SweepTest, CommandRefusesABadSweepBeforeAnyOutput) {
  const std::string sweep = (dir_ / "sweep.json").string();
  const std::string out = (dir_ / "out" / "table.csv").string();
  { std::ofstream(sweep) << R"({"cases": [{"gains": "1,2,3"}]})"; }
  const auto bad = testing::Formation("sweep --sweep " + sweep + " --out " + out);
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find(sweep + ": case 0: gains"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  { std::ofstream(sweep) << SmallGrid().dump(); }
  const auto folder = testing::Formation("sweep --sweep " + sweep + " --out " + dir_.string());
  EXPECT_EQ(folder.status, 2) << folder.output;
  EXPECT_NE(folder.output.find("--out"), std::string::npos) << folder.output;
  EXPECT_FALSE(fs::exists(dir_.string() + ".jsonl"));
}

// --help lists every key a case takes (it had left out network); a key it does not take is
// refused naming the same list.
TEST_F(SweepTest, HelpListsEveryKeyACaseTakes) {
  const auto help = testing::Formation("sweep --help");
  ASSERT_EQ(help.status, 0) << help.output;
  for (const char* key : {"model", "gains", "gain_scale", "delay", "seed", "network", "duration",
                          "bounds", "broadcast_rate, loss, jitter, links"}) {
    EXPECT_NE(help.output.find(key), std::string::npos) << key << ": " << help.output;
  }
  EXPECT_THROW(ResolveCase({{"networks", nlohmann::json::object()}}, "x"), InputError);
  try {
    ResolveCase({{"networks", nlohmann::json::object()}}, "x");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(expected " + SweepKeys() + ")"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace formation
