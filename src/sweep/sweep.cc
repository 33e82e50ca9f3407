#include "sweep/sweep.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <set>
#include <thread>

#include "analysis/analysis_report.h"
#include "analysis/analyze.h"
#include "analysis/analyze_request.h"
#include "analysis/delay_system.h"
#include "base/atomic_file.h"
#include "base/errors.h"
#include "base/parse.h"
#include "fleet/gains.h"
#include "flight/metrics.h"
#include "flight/scenario.h"
#include "flight/simulation.h"
#include "network/link.h"
#include "network/network.h"
#include "reports/run_report.h"

namespace formation {
namespace {

constexpr double kMaxDurationS = 24 * 3600.0;
const char* const kKeys[] = {"model",   "gains",    "gain_scale", "delay", "seed",
                             "network", "duration", "bounds",     "events"};
const char* const kNetworkKeys = "broadcast_rate, loss, jitter, links";

const char* const kBoundColumns[] = {"d",
                                     "spectral_abscissa",
                                     "exact_margin_s",
                                     "theorem1_tmax_s",
                                     "theorem2_tmax_s",
                                     "smallgain_tmax_s",
                                     "analysis_status"};

std::atomic<std::int64_t> flights_flown{0};

double Number(const nlohmann::json& value, const std::string& what) {
  if (!value.is_number()) throw InputError(what + ": expected a number, got " + value.dump());
  return value.get<double>();
}

// gains as in --gains: the text, or the numbers joined as that text would be.
Gains CaseGains(const nlohmann::json& value, const std::string& what) {
  if (value.is_string()) return ParseGains(value.get<std::string>(), what);
  if (!value.is_array()) {
    throw InputError(what + ": expected \"k1,k2,k3,k4\" or [k1, k2, k3, k4], got " + value.dump());
  }
  std::vector<double> k;
  for (const nlohmann::json& item : value) k.push_back(Number(item, what));
  return GainsFromValues(k, what);
}

// The delay law with its SEED replaced (random:PEAK:RATE:SEED only).
std::string SeededDelay(const std::string& delay, std::uint64_t seed, const std::string& what) {
  const size_t last = delay.rfind(':');
  if (ParseDelayLaw(delay, what).kind() != DelayLaw::Kind::kRandom || last == std::string::npos) {
    throw InputError(what +
                     ": seed applies only to a random:PEAK:RATE:SEED delay law, the delay "
                     "is '" +
                     delay + "'");
  }
  return delay.substr(0, last + 1) + std::to_string(seed);
}

std::string Hex64(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// A case's network overrides, checked, with only the keys given (canonical: sorted).
nlohmann::json CaseNetwork(const nlohmann::json& network, const std::string& what) {
  if (!network.is_object()) {
    throw InputError(what + ": expected an object with any of " + std::string(kNetworkKeys) +
                     ", got " + network.dump());
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : network.items()) {
    const std::string where = what + ": " + key;
    if (key == "broadcast_rate") {
      const double f = Number(value, where);
      if (!(f >= 0) || !std::isfinite(f)) {
        throw InputError(where + ": expected a rate >= 0 Hz (0: continuous reading), got " +
                         value.dump());
      }
      out[key] = f;
    } else if (key == "loss" || key == "jitter" || key == "links") {
      if (!value.is_string()) throw InputError(where + ": expected a text, got " + value.dump());
      const std::string text = value.get<std::string>();
      if (key == "loss") ParseLossSpec(text, where);
      if (key == "jitter") ParseJitterSpec(text, where);
      out[key] = text;
    } else {
      throw InputError(what + ": unknown key '" + key + "' (expected " + kNetworkKeys + ")");
    }
  }
  return out;
}

// A resolved case's scenario (scenario.h): its model, delay law (seeded) and network keys.
Scenario CaseScenario(const nlohmann::json& c, const Fleet& fleet, const std::string& what) {
  Scenario scenario;
  scenario.model = c["model"].get<std::string>();
  scenario.delay = c["delay"].is_null() ? fleet.delay.spec() : c["delay"].get<std::string>();
  if (!c["seed"].is_null()) {
    scenario.delay = SeededDelay(scenario.delay, c["seed"].get<std::uint64_t>(), what);
  }
  ParseDelayLaw(scenario.delay, what + ": delay");  // named by the case's key, not --delay
  if (c.contains("network")) {
    const nlohmann::json& network = c["network"];
    scenario.broadcast_rate_hz = network.value("broadcast_rate", -1.0);
    scenario.loss = network.value("loss", "");
    scenario.jitter = network.value("jitter", "");
    scenario.links = network.value("links", "");
  }
  if (c.contains("events")) scenario.events = c["events"].get<std::string>();
  return scenario;
}

// What a resolved case flies with this fleet: its scenario, with the gains (array or text, then
// times gain_scale) that only a sweep has.
SimulationOptions CaseOptions(const nlohmann::json& c, const Fleet& fleet,
                              const std::string& what) {
  SimulationOptions options =
      ScenarioOptions(CaseScenario(c, fleet, what), c["duration"].get<double>());
  Gains gains = c["gains"].is_null() ? fleet.gains : CaseGains(c["gains"], what + ": gains");
  if (!c["gain_scale"].is_null()) {
    const double s = c["gain_scale"].get<double>();
    gains = Gains{gains.k1 * s, gains.k2 * s, gains.k3 * s, gains.k4 * s};
  }
  options.gains = gains;
  return options;
}

std::string CsvField(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (!value.is_string()) return value.dump();
  const std::string text = value.get<std::string>();
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace

std::string SweepKeys() {
  std::string list;
  for (const char* key : kKeys) list += (list.empty() ? "" : ", ") + std::string(key);
  return list;
}

std::string CaseId(const nlohmann::json& resolved) {
  nlohmann::json keys = resolved;
  keys.erase("id");
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char byte : keys.dump()) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  return Hex64(hash);
}

nlohmann::json ResolveCase(const nlohmann::json& overrides, const std::string& what) {
  if (!overrides.is_object()) {
    throw InputError(what + ": expected an object of overrides, got " + overrides.dump());
  }
  for (const auto& [key, value] : overrides.items()) {
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      throw InputError(what + ": unknown key '" + key + "' (expected " + SweepKeys() + ")");
    }
  }
  auto get = [&](const char* key) { return overrides.value(key, nlohmann::json()); };
  nlohmann::json c;
  const nlohmann::json model = get("model");
  if (!model.is_null() && !model.is_string()) {
    throw InputError(what + ": model: expected a fleet file path, got " + model.dump());
  }
  c["model"] = model.is_null() ? std::string(kSweepDefaultModel) : model.get<std::string>();
  const nlohmann::json gains = get("gains");
  c["gains"] = nullptr;
  if (!gains.is_null()) c["gains"] = CaseGains(gains, what + ": gains").AsArray();
  const nlohmann::json scale = get("gain_scale");
  c["gain_scale"] = nullptr;
  if (!scale.is_null()) {
    const double s = Number(scale, what + ": gain_scale");
    if (!(s > 0) || !std::isfinite(s)) {
      throw InputError(what + ": gain_scale: expected a finite number > 0, got " + scale.dump());
    }
    c["gain_scale"] = s;
  }
  const nlohmann::json delay = get("delay");
  c["delay"] = nullptr;
  if (!delay.is_null()) {
    if (!delay.is_string()) {
      throw InputError(what + ": delay: expected a delay law such as \"const:0.2\", got " +
                       delay.dump());
    }
    ParseDelayLaw(delay.get<std::string>(), what + ": delay");
    c["delay"] = delay;
  }
  const nlohmann::json seed = get("seed");
  c["seed"] = nullptr;
  if (!seed.is_null()) {
    if (!seed.is_number_unsigned() &&
        !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0)) {
      throw InputError(what + ": seed: expected a whole number >= 0, got " + seed.dump());
    }
    c["seed"] = seed.get<std::uint64_t>();
  }
  const nlohmann::json duration = get("duration");
  const double duration_s =
      duration.is_null() ? kSweepDefaultDuration : Number(duration, what + ": duration");
  if (!(duration_s > 0) || !(duration_s <= kMaxDurationS)) {
    throw InputError(what + ": duration: expected seconds in (0, 86400], got " + duration.dump());
  }
  c["duration"] = duration_s;
  const nlohmann::json bounds = get("bounds");
  if (!bounds.is_null() && !bounds.is_boolean()) {
    throw InputError(what + ": bounds: expected true or false, got " + bounds.dump());
  }
  c["bounds"] = bounds.is_boolean() && bounds.get<bool>();
  // Only when given: the ids of the cases without a network stay what they were.
  const nlohmann::json network = get("network");
  if (!network.is_null()) c["network"] = CaseNetwork(network, what + ": network");
  const nlohmann::json events = get("events");
  if (!events.is_null()) {
    if (!events.is_string()) {
      throw InputError(what +
                       ": events: expected a schedule \"T ACTION ...; ...\" (the text of "
                       "--events), got " +
                       events.dump());
    }
    c["events"] = events;
  }
  c["id"] = CaseId(c);
  return c;
}

std::vector<nlohmann::json> ExpandSweep(const nlohmann::json& sweep, const std::string& what) {
  if (!sweep.is_object())
    throw InputError(what + ": expected a JSON object {\"base\", \"grid\" or \"cases\"}");
  for (const auto& [key, value] : sweep.items()) {
    if (key != "base" && key != "grid" && key != "cases") {
      throw InputError(what + ": unknown key '" + key + "' (expected base, grid or cases)");
    }
  }
  const nlohmann::json base = sweep.value("base", nlohmann::json::object());
  if (!base.is_object()) throw InputError(what + ": base: expected an object of overrides");
  if (sweep.contains("grid") == sweep.contains("cases")) {
    throw InputError(what + ": expected exactly one of \"grid\" and \"cases\"");
  }
  std::vector<nlohmann::json> overrides;
  if (sweep.contains("cases")) {
    const nlohmann::json& cases = sweep["cases"];
    if (!cases.is_array() || cases.empty()) {
      throw InputError(what + ": cases: expected a non-empty list of objects");
    }
    for (const nlohmann::json& c : cases) overrides.push_back(c);
  } else {
    const nlohmann::json& grid = sweep["grid"];
    if (!grid.is_object() || grid.empty()) {
      throw InputError(what + ": grid: expected an object of key: [values]");
    }
    overrides.push_back(nlohmann::json::object());
    for (const auto& [key, values] : grid.items()) {
      if (!values.is_array() || values.empty()) {
        throw InputError(what + ": grid: " + key + ": expected a non-empty list of values");
      }
      std::vector<nlohmann::json> next;
      for (const nlohmann::json& partial : overrides) {
        for (const nlohmann::json& value : values) {
          nlohmann::json o = partial;
          o[key] = value;
          next.push_back(std::move(o));
        }
      }
      overrides = std::move(next);
    }
  }
  std::vector<nlohmann::json> resolved;
  std::map<std::string, size_t> ids;
  std::map<std::string, std::unique_ptr<Fleet>> fleets;
  for (size_t i = 0; i < overrides.size(); ++i) {
    const std::string name = what + ": case " + std::to_string(i);
    if (!overrides[i].is_object()) {
      throw InputError(name + ": expected an object of overrides, got " + overrides[i].dump());
    }
    nlohmann::json merged = base;
    merged.update(overrides[i]);
    nlohmann::json c = ResolveCase(merged, name);
    const std::string model = c["model"].get<std::string>();
    auto& fleet = fleets[model];
    if (!fleet) fleet = std::make_unique<Fleet>(LoadFleet(model));
    try {  // the seed against the model's own delay law, the network against its graph
      ValidateSimulationOptions(*fleet, CaseOptions(c, *fleet, name));
    } catch (const InputError& e) {
      throw InputError(name + ": " + e.what());
    }
    const auto [it, fresh] = ids.emplace(c["id"].get<std::string>(), i);
    if (!fresh) {
      throw InputError(name + ": the same parameters as case " + std::to_string(it->second) +
                       " (id " + it->first + ")");
    }
    resolved.push_back(std::move(c));
  }
  return resolved;
}

nlohmann::json RunSweepCase(const nlohmann::json& c, const Fleet* fleet) {
  std::unique_ptr<Fleet> loaded;
  if (!fleet) {
    loaded = std::make_unique<Fleet>(LoadFleet(c.at("model").get<std::string>()));
    fleet = loaded.get();
  }
  const std::string what = "case " + c.at("id").get<std::string>();
  const SimulationOptions options = CaseOptions(c, *fleet, what);
  const RunResult result = Simulate(*fleet, options);
  ++flights_flown;
  const nlohmann::json summary = SummaryJson(*fleet, options, result);
  const Gains& k = result.summary.gains;
  nlohmann::json row = {
      {"id", c["id"]},
      {"model", c["model"]},
      {"k1", k.k1},
      {"k2", k.k2},
      {"k3", k.k3},
      {"k4", k.k4},
      {"gain_scale", c["gain_scale"]},
      {"delay", summary["delay"]},
      {"seed", c["seed"]},
      {"broadcast_rate_hz", nullptr},
      {"loss", nullptr},
      {"jitter", nullptr},
      {"link_laws", nullptr},
      {"duration_s", summary["duration_s"]},
      {"end_time_s", summary["end_time_s"]},
      {"settle_time_s", summary["settle_time_s"]},
      {"diverged", summary["diverged"]},
      {"converged", summary["converged"]},
      {"divergence_reason", summary.value("divergence_reason", "")},
  };
  for (const auto& [key, value] : summary["final"].items()) row[key] = value;
  row["max_age_s"] = row["packets_lost"] = nullptr;
  if (summary.contains("network")) {
    const nlohmann::json& network = summary["network"];
    row["broadcast_rate_hz"] = network["broadcast_rate_hz"];
    row["loss"] = network["loss"];
    row["jitter"] = network["jitter"];
    row["link_laws"] = network.value("link_laws", nlohmann::json());
    row["max_age_s"] = network["max_age_s"];
    row["packets_lost"] = network["packets_lost"];
  }
  // Half-way through, for the trend: a slowly converging flight has shrunk since then.
  const std::vector<TelemetrySample>& samples = result.telemetry.samples;
  row["mid_formation_error_m"] = nullptr;
  if (!samples.empty()) {
    const double mid =
        ComputeMetrics(samples[samples.size() / 2], fleet->offsets, fleet->target_velocity)
            .formation_error_m;
    if (std::isfinite(mid)) row["mid_formation_error_m"] = mid;
  }
  if (c["bounds"].get<bool>()) {
    AnalysisOptions analysis;
    analysis.wirtinger = false;  // a constant-delay bound; the others cover any tau(t)
    // The n x n methods of `analyze` for fleets; the LMIs only where analyze computes them.
    if (3 * fleet->size() - 1 > kLmiDefaultMaxStates) analysis.theorem1 = analysis.theorem2 = false;
    const AnalysisReport report =
        AnalyzeFleet(fleet->topology, k, fleet->delay_rate_bound, analysis);
    const nlohmann::json bounds = ToJson(report);
    for (const char* key : kBoundColumns) {
      row[key] = std::string(key) == "analysis_status" ? bounds["status"] : bounds[key];
    }
  }
  return row;
}

std::int64_t SweepFlightsFlown() { return flights_flown.load(); }

std::vector<std::string> SweepColumns(bool bounds) {
  std::vector<std::string> columns = {"id",
                                      "model",
                                      "k1",
                                      "k2",
                                      "k3",
                                      "k4",
                                      "gain_scale",
                                      "delay",
                                      "seed",
                                      "broadcast_rate_hz",
                                      "loss",
                                      "jitter",
                                      "link_laws",
                                      "duration_s",
                                      "end_time_s",
                                      "mid_formation_error_m",
                                      "formation_error_m",
                                      "velocity_error_mps",
                                      "heading_error_deg",
                                      "max_sideslip_mps",
                                      "max_sideslip_ratio",
                                      "settle_time_s",
                                      "diverged",
                                      "converged",
                                      "divergence_reason",
                                      "max_age_s",
                                      "packets_lost"};
  if (bounds) {
    for (const char* key : kBoundColumns) columns.push_back(key);
  }
  return columns;
}

SweepJournal::SweepJournal(const std::string& path) : path_(path) {
  EnsureParentDirectory(path, "journal");
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError("journal " + path + ": cannot open: " + std::strerror(errno));
  }
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::pread(fd_, buffer, sizeof buffer, static_cast<off_t>(text.size()));
    if (got < 0) throw std::runtime_error("journal " + path + ": read: " + std::strerror(errno));
    if (got == 0) break;
    text.append(buffer, static_cast<size_t>(got));
  }
  const size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (complete < text.size() && ::ftruncate(fd_, static_cast<off_t>(complete)) != 0) {
    throw std::runtime_error("journal " + path +
                             ": cannot cut the torn last line: " + std::strerror(errno));
  }
  size_t start = 0;
  for (int line = 1; start < complete; ++line) {
    const size_t end = text.find('\n', start);
    nlohmann::json row = nlohmann::json::parse(text.substr(start, end - start), nullptr, false);
    if (row.is_discarded() || !row.is_object() || !row.contains("id") || !row["id"].is_string()) {
      throw InputError("journal " + path + ": line " + std::to_string(line) +
                       ": expected a row (a JSON object with an \"id\")");
    }
    const std::string id = row["id"].get<std::string>();
    rows_.emplace(id, std::move(row));
    start = end + 1;
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);
}

std::map<std::string, nlohmann::json> SweepJournal::rows() const {
  std::lock_guard lock(mutex_);
  return rows_;
}

bool SweepJournal::Contains(const std::string& id) const {
  std::lock_guard lock(mutex_);
  return rows_.count(id) > 0;
}

void SweepJournal::Append(const nlohmann::json& row) {
  const std::string line = row.dump() + "\n";
  std::lock_guard lock(mutex_);
  // One write(2) with O_APPEND: the line lands whole or (killed mid-call) torn at the end.
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("journal " + path_ + ": write: " + std::strerror(errno));
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd_) != 0) {
    throw std::runtime_error("journal " + path_ + ": fsync: " + std::strerror(errno));
  }
  rows_[row.at("id").get<std::string>()] = row;
}

SweepRunResult RunSweep(const std::vector<nlohmann::json>& cases, const SweepRunOptions& options) {
  SweepRunResult out;
  out.rows.assign(cases.size(), nullptr);
  std::vector<size_t> todo;
  const std::map<std::string, nlohmann::json> done =
      options.journal ? options.journal->rows() : std::map<std::string, nlohmann::json>{};
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto it = done.find(cases[i].at("id").get<std::string>());
    if (it != done.end()) {
      out.rows[i] = it->second;
      ++out.from_journal;
    } else {
      todo.push_back(i);
    }
  }
  // One loaded model per file, shared by the flights (Simulate only reads it).
  std::map<std::string, std::unique_ptr<Fleet>> fleets;
  for (size_t i : todo) {
    auto& fleet = fleets[cases[i]["model"].get<std::string>()];
    if (!fleet) fleet = std::make_unique<Fleet>(LoadFleet(cases[i]["model"].get<std::string>()));
  }
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min<int>(threads, static_cast<int>(todo.size())));
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr error;
  int finished = out.from_journal;
  const int total = static_cast<int>(cases.size());
  auto work = [&] {
    while (!stop) {
      const size_t k = next++;
      if (k >= todo.size()) return;
      const nlohmann::json& c = cases[todo[k]];
      try {
        nlohmann::json row = RunSweepCase(c, fleets.at(c["model"].get<std::string>()).get());
        std::lock_guard lock(mutex);
        if (options.journal) options.journal->Append(row);
        out.rows[todo[k]] = row;
        ++out.flown;
        ++finished;
        if (options.progress && !options.progress(row, finished, total)) {
          stop = true;
          out.stopped = true;
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
  return out;
}

void WriteSweepCsv(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& columns,
                   const std::string& path, const std::string& what) {
  std::string text;
  for (size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + columns[c];
  text += "\n";
  for (const nlohmann::json& row : rows) {
    if (row.is_null()) continue;
    for (size_t c = 0; c < columns.size(); ++c) {
      if (c) text += ",";
      text += CsvField(row.value(columns[c], nlohmann::json()));
    }
    text += "\n";
  }
  WriteFileAtomically(path, text, what);
}

}  // namespace formation
