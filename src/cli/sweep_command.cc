// formation sweep: a sweep file (JSON, src/sweep.h) in, the table (CSV) out, on local cores.
// Finished rows go to the journal as they come, so a rerun resumes an interrupted sweep.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "base/atomic_file.h"
#include "base/errors.h"
#include "base/output_paths.h"
#include "cli/commands.h"
#include "reports/command_reports.h"
#include "sweep/sweep.h"

namespace formation::cli {
namespace {

struct SweepFlags {
  std::string sweep;
  std::string out = "out/sweep.csv";
  std::string journal;  // empty: <out>.jsonl
  int threads = 0;
};

nlohmann::json ReadSweepFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--sweep " + path + ": cannot be read (missing or no access)");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json sweep = nlohmann::json::parse(text.str(), nullptr, false);
  if (sweep.is_discarded()) throw InputError("--sweep " + path + ": not valid JSON");
  return sweep;
}

}  // namespace

void AddSweepCommand(CLI::App& app, Commands& commands) {
  auto* sub = app.add_subcommand(
      "sweep", "Fly every case of a sweep file on all cores; write the table as CSV");
  auto f = std::make_shared<SweepFlags>();
  sub->add_option("--sweep", f->sweep,
                  "Sweep JSON: {\"base\": {overrides}, \"grid\": {key: [values]}} or "
                  "{\"base\", \"cases\": [{overrides}]}; keys " +
                      SweepKeys() + " (network: {broadcast_rate, loss, jitter, links})")
      ->required();
  sub->add_option("--out", f->out, "Table CSV, one row per case")->capture_default_str();
  sub->add_option("--journal", f->journal,
                  "Append-only JSON Lines of finished rows; a rerun flies only the cases not "
                  "in it (default: --out with .jsonl appended)");
  sub->add_option("--threads", f->threads, "Flights at once (default 0: every core)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  commands.Add(sub, [f] {
    const std::vector<nlohmann::json> cases = ExpandSweep(ReadSweepFile(f->sweep), f->sweep);
    const std::string journal_path = f->journal.empty() ? f->out + ".jsonl" : f->journal;
    CheckOutputPaths({{f->out, "--out"}, {journal_path, "--journal"}});
    SweepJournal journal(journal_path);
    bool bounds = false;
    for (const nlohmann::json& c : cases) bounds = bounds || c["bounds"].get<bool>();
    SweepRunOptions options;
    options.threads = f->threads;
    options.journal = &journal;
    const bool terminal = isatty(fileno(stderr));
    int last_tenth = -1;
    options.progress = [&](const nlohmann::json&, int done, int total) {
      const int tenth = 10 * done / total;
      if (terminal) {
        std::fprintf(stderr, "\rsweep %d/%d", done, total);
      } else if (tenth != last_tenth) {
        std::fprintf(stderr, "sweep %d/%d\n", done, total);
      }
      last_tenth = tenth;
      return true;
    };
    const SweepRunResult result = RunSweep(cases, options);
    if (terminal) std::fprintf(stderr, "\n");
    WriteSweepCsv(result.rows, SweepColumns(bounds), f->out, "--out");
    SweepCounts counts{cases.size(), result.from_journal, result.flown, 0};
    for (const nlohmann::json& row : result.rows) counts.diverged += row["diverged"].get<bool>();
    PrintSweepReport(counts, journal.path(), f->out, std::cout);
    return kExitOk;
  });
}

}  // namespace formation::cli
