// Parameter sweeps: many flights of one scenario, each with its own overrides, one table row each.
//
// A sweep (the JSON of `formation sweep --sweep FILE`, and what formation.sweep() builds) is
//   {"base": {overrides}, "grid": {"key": [values...], ...}}   every combination of the values
//   {"base": {overrides}, "cases": [{overrides}, ...]}          the cases as listed
// Overrides (every key optional; the base's, then the case's, apply):
//   model       fleet file (default models/pentagon5.xml, relative to the working folder)
//   gains       "k1,k2,k3,k4" or [k1, k2, k3, k4] (default: the model's formation/gains)
//   gain_scale  s > 0: every gain times s, applied after `gains`
//   delay       a delay law, e.g. "const:0.2" (default: the model's formation/delay)
//   seed        whole number: the SEED of a random:PEAK:RATE:SEED delay law
//   network     {"broadcast_rate": Hz, "loss": law, "jitter": law, "links": per-link laws}, each
//               optional: the flags --broadcast-rate, --loss, --jitter, --links (link.h)
//   duration    simulated seconds (default 60)
//   bounds      true: also the certified bounds of the case's gains (Theorems 1 and 2 at the
//               model's d up to 20 states, the small-gain certificate and the exact
//               constant-delay margin; analysis/analyze.h, AnalyzeFleet)
// Grid keys vary in sorted order, the last fastest. A row's network columns (broadcast_rate_hz,
// loss, jitter, link_laws, max_age_s, packets_lost) are null for a flight that reads continuously.
//
// A resolved case has every key, null where the model's value applies, and an `id`: the first
// 16 hex digits of the 64-bit FNV-1a hash of the resolved keys' canonical JSON (sorted keys,
// numbers written exactly), so the same parameters always get the same id and two cases with
// the same id are the same flight.
//
// The journal is an append-only JSON Lines file of finished rows, one write(2) per row followed
// by fsync: a sweep that is killed loses at most the flights in progress, and a rerun with the
// same journal flies only the cases whose id is not in it. A torn last line (a kill during the
// write) is cut off when the journal is opened.
#ifndef FORMATION_SRC_SWEEP_SWEEP_H_
#define FORMATION_SRC_SWEEP_SWEEP_H_

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet/model.h"

namespace formation {

inline constexpr const char* kSweepDefaultModel = "models/pentagon5.xml";
inline constexpr double kSweepDefaultDuration = 60.0;

// The keys a case may override, in order: "model, gains, ..., bounds" (for messages and --help).
std::string SweepKeys();

// Checks the sweep and lists its resolved cases (with ids), in order. Loads every model once
// to check the case against it. Throws InputError naming `what` (the file), the case and key;
// two cases with the same parameters are refused.
std::vector<nlohmann::json> ExpandSweep(const nlohmann::json& sweep, const std::string& what);

// Resolves one case's overrides (checked, defaults as null) and sets its id.
nlohmann::json ResolveCase(const nlohmann::json& overrides, const std::string& what);
std::string CaseId(const nlohmann::json& resolved);

// Flies a resolved case (and analyses it when `bounds`): its row, with the summary's final
// errors and mid_formation_error_m, the formation error of the telemetry's middle sample. `fleet`
// may be the loaded model of the case, or null to load it. Thread-safe. Divergence is a row, not an
// error.
nlohmann::json RunSweepCase(const nlohmann::json& resolved, const Fleet* fleet = nullptr);

// Flights flown by RunSweepCase in this process (for tests of resumption).
std::int64_t SweepFlightsFlown();

// The row's columns, in table order (without the bounds columns unless `bounds`).
std::vector<std::string> SweepColumns(bool bounds);

// The append-only results file (see above).
class SweepJournal {
 public:
  // Reads the finished rows and cuts off a torn last line. Creates the file (and its folder).
  // Throws InputError naming the file and line for a line that is not a row.
  explicit SweepJournal(const std::string& path);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  const std::string& path() const { return path_; }
  // Finished rows by id. Thread-safe.
  std::map<std::string, nlohmann::json> rows() const;
  bool Contains(const std::string& id) const;
  // Appends one row (with its id) as one line, then fsyncs. Thread-safe.
  void Append(const nlohmann::json& row);

 private:
  std::string path_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::map<std::string, nlohmann::json> rows_;
};

struct SweepRunOptions {
  int threads = 0;                  // 0: every core (std::thread::hardware_concurrency)
  SweepJournal* journal = nullptr;  // finished rows are appended here, cases in it skipped
  // Called after each finished case (under a lock, in completion order) with the cases done so
  // far and the total; returning false stops handing out cases (those in flight finish).
  std::function<bool(const nlohmann::json& row, int done, int total)> progress;
};

struct SweepRunResult {
  std::vector<nlohmann::json> rows;  // one per case, in case order (null for a case not run
                                     // because progress stopped the sweep)
  int flown = 0;                     // flights in this call
  int from_journal = 0;              // rows the journal already had
  bool stopped = false;              // progress returned false
};

// Runs the cases on a pool of threads (each flight is independent; MuJoCo runs unlocked).
SweepRunResult RunSweep(const std::vector<nlohmann::json>& cases, const SweepRunOptions& options);

// The table as CSV (header = columns; strings quoted when needed; null empty), atomically.
void WriteSweepCsv(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& columns,
                   const std::string& path, const std::string& what);

}  // namespace formation

#endif  // FORMATION_SRC_SWEEP_SWEEP_H_
