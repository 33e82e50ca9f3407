#include "plot.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "base/errors.h"
#include "flight/metrics.h"
#include "network/link.h"
#include "network/network.h"
#include "plstream.h"

namespace formation {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// For summaries without the model's "colours": Tableau 10, distinct on white and for the
// common colour-vision deficiencies.
constexpr std::array<std::array<std::uint8_t, 3>, 10> kPalette = {{{31, 119, 180},
                                                                   {255, 127, 14},
                                                                   {44, 160, 44},
                                                                   {214, 39, 40},
                                                                   {148, 103, 189},
                                                                   {140, 86, 75},
                                                                   {227, 119, 194},
                                                                   {127, 127, 127},
                                                                   {188, 189, 34},
                                                                   {23, 190, 207}}};

// cmap0 indices.
constexpr PLINT kBackground = 0;  // white
constexpr PLINT kInk = 1;         // black: axes, labels, reference curves
constexpr PLINT kGrid = 2;        // light grey
constexpr PLINT kMuted = 3;       // mid grey: reference lines, zoom box
constexpr PLINT kHalo = 4;        // pale grey-blue under a highlighted curve
constexpr PLINT kFirstDrone = 5;

// Character heights relative to PLplot's default.
constexpr double kTextScale = 0.8;
constexpr double kTitleScale = 1.0;
constexpr double kLegendScale = 0.75;

// Drone i is cmap0 entry kFirstDrone + i, set to DroneColour(in, i) by Figure.
PLINT DroneColourIndex(size_t i) { return kFirstDrone + static_cast<PLINT>(i); }

// PLplot's state is global (current stream, driver table); one figure at a time.
std::mutex& PlplotMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// ---------------------------------------------------------------------------------------------
// Summary JSON.

std::string SummaryName(const std::string& path) { return "summary file '" + path + "'"; }

json ReadJsonFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    throw InputError(SummaryName(path) + ": cannot be read (" + std::strerror(errno) +
                     "); pass the run's summary with --summary");
  }
  try {
    return json::parse(file);
  } catch (const json::exception& e) {
    throw InputError(SummaryName(path) + ": not valid JSON: " + e.what());
  }
}

double JsonNumber(const json& value, const std::string& where) {
  if (!value.is_number()) throw InputError(where + ": expected a number, got " + value.dump());
  const double number = value.get<double>();
  if (!std::isfinite(number)) throw InputError(where + ": expected a finite number");
  return number;
}

Eigen::Vector2d JsonPoint(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 2) {
    throw InputError(where + ": expected [x, y], got " + value.dump());
  }
  return {JsonNumber(value[0], where), JsonNumber(value[1], where)};
}

// The network's worst-case age of information from the summary's `network` and `delay`.
std::optional<double> WorstCaseAgeOf(const json& network, const json& summary,
                                     const std::string& file) {
  const std::string where = file + ": key 'network'";
  auto text = [&](const json& object, const char* name, const std::string& at) {
    const auto it = object.find(name);
    if (it == object.end() || !it->is_string()) {
      throw InputError(at + ": expected the text '" + name + "'");
    }
    return it->get<std::string>();
  };
  if (!network.is_object() || !network.contains("broadcast_rate_hz")) {
    throw InputError(where + ": expected an object with 'broadcast_rate_hz', 'loss' and 'jitter'");
  }
  NetworkSpec spec;
  spec.broadcast_rate_hz = JsonNumber(network["broadcast_rate_hz"], where + ".broadcast_rate_hz");
  spec.loss = ParseLossSpec(text(network, "loss", where), where + ".loss");
  spec.jitter = ParseJitterSpec(text(network, "jitter", where), where + ".jitter");
  if (network.contains("link_laws")) {
    // Per-link laws name drones and links: the graph is the summary's list of links.
    const auto drones = summary.find("drones");
    const auto links = network.find("links");
    if (drones == summary.end() || !drones->is_array() || links == network.end() ||
        !links->is_array()) {
      throw InputError(where +
                       ": 'link_laws' needs the summary's 'drones' and the network's "
                       "'links'");
    }
    std::vector<std::string> names;
    for (const json& name : *drones)
      names.push_back(name.is_string() ? name.get<std::string>() : "");
    std::vector<std::vector<int>> heard(names.size());
    auto index = [&](const json& link, const char* key) {
      const auto it = std::find(names.begin(), names.end(), text(link, key, where + ".links"));
      if (it == names.end()) throw InputError(where + ".links: a link names an unknown drone");
      return static_cast<int>(it - names.begin());
    };
    for (const json& link : *links) heard[index(link, "to")].push_back(index(link, "from"));
    spec.links =
        ParseLinkOverrides(text(network, "link_laws", where), names, heard, where + ".link_laws");
  }
  const DelayLaw delay = ParseDelayLaw(text(summary, "delay", file), file + ": key 'delay'");
  return WorstCaseAge(spec, delay.peak());
}

// ---------------------------------------------------------------------------------------------
// Data helpers.

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool Empty() const { return !(lo <= hi); }
  // Pads by `fraction` of the span; a degenerate span gets a unit-ish half-width.
  Range Padded(double fraction) const {
    if (Empty()) return {-1, 1};
    double pad = (hi - lo) * fraction;
    if (pad <= 0) pad = std::max(1.0, std::abs(lo) * 0.05);
    return {lo - pad, hi + pad};
  }
};

Range RangeOf(const std::vector<double>& values) {
  Range r;
  for (double v : values) r.Add(v);
  return r;
}

// plline over each run of finite points (a diverged run may hold inf/nan).
void DrawPolyline(plstream& pls, const std::vector<double>& x, const std::vector<double>& y) {
  size_t begin = 0;
  const size_t n = std::min(x.size(), y.size());
  while (begin < n) {
    while (begin < n && !(std::isfinite(x[begin]) && std::isfinite(y[begin]))) ++begin;
    size_t end = begin;
    while (end < n && std::isfinite(x[end]) && std::isfinite(y[end])) ++end;
    if (end - begin >= 2) {
      pls.line(static_cast<PLINT>(end - begin), x.data() + begin, y.data() + begin);
    } else if (end - begin == 1) {
      pls.string(1, x.data() + begin, y.data() + begin, "·");
    }
    begin = end;
  }
}

void DrawGlyph(plstream& pls, double x, double y, const char* glyph) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  pls.string(1, &x, &y, glyph);
}

// What the figures plot, pulled out of the telemetry once.
struct Series {
  std::vector<double> t, tau_ms, formation_error, min_clearance;
  std::vector<std::vector<double>> x, y, v, theta_deg, slot_error;
  // Over packets: per drone, the largest age of information in each of about kAgeBins bins of
  // time (a 100 Hz sawtooth of five drones is a solid band), at the bins' centres; the fleet's
  // mean age per bin.
  std::vector<double> age_t, mean_age_ms;
  std::vector<std::vector<double>> max_age_ms;
  std::vector<Eigen::Vector2d> final_slots;  // slot positions at the last sample
};

void Validate(const FigureInputs& in) {
  const Telemetry& tel = in.telemetry;
  const size_t n = tel.drone_names.size();
  if (tel.samples.empty()) throw InputError("telemetry: no samples to plot");
  if (n == 0) throw InputError("telemetry: no drones to plot");
  if (in.offsets.size() != n) {
    throw InputError("figures: " + std::to_string(in.offsets.size()) + " offsets for " +
                     std::to_string(n) + " drones");
  }
  for (size_t k = 0; k < tel.samples.size(); ++k) {
    const size_t ages = tel.samples[k].network.size();
    if (ages != (tel.packets ? n : 0)) {
      std::ostringstream message;
      message << "telemetry: sample " << k << " (t=" << tel.samples[k].t << ") has " << ages
              << " drones' ages of information, expected " << (tel.packets ? n : 0);
      throw InputError(message.str());
    }
    if (tel.samples[k].drones.size() != n) {
      std::ostringstream message;
      message << "telemetry: sample " << k << " (t=" << tel.samples[k].t << ") has "
              << tel.samples[k].drones.size() << " drones, expected " << n;
      throw InputError(message.str());
    }
  }
}

constexpr int kAgeBins = 120;

void BinAges(const Telemetry& tel, Series& s) {
  const size_t n = tel.drone_names.size();
  const double t0 = tel.samples.front().t, span = tel.samples.back().t - t0;
  const int bins = span > 0 ? std::min<int>(kAgeBins, tel.samples.size()) : 1;
  const double width = span > 0 ? span / bins : 1.0;
  s.max_age_ms.assign(n, std::vector<double>(bins, NAN));
  std::vector<double> sum(bins, 0.0);
  std::vector<int> count(bins, 0);
  for (const TelemetrySample& sample : tel.samples) {
    const int b = std::clamp(static_cast<int>((sample.t - t0) / width), 0, bins - 1);
    for (size_t i = 0; i < n; ++i) {
      const double age_ms = sample.network[i].aoi * 1e3;
      double& top = s.max_age_ms[i][b];
      top = std::isnan(top) ? age_ms : std::max(top, age_ms);
      sum[b] += age_ms;
      ++count[b];
    }
  }
  for (int b = 0; b < bins; ++b) {
    s.age_t.push_back(t0 + (b + 0.5) * width);
    s.mean_age_ms.push_back(count[b] ? sum[b] / count[b] : NAN);
  }
}

Series Extract(const FigureInputs& in) {
  const Telemetry& tel = in.telemetry;
  const size_t n = tel.drone_names.size();
  Series s;
  s.x.resize(n);
  s.y.resize(n);
  s.v.resize(n);
  s.theta_deg.resize(n);
  s.slot_error.resize(n);
  if (tel.packets) BinAges(tel, s);
  // The slots in force at a sample: the last event's at or before it, else the file's.
  size_t next_event = 0;
  const std::vector<Eigen::Vector2d>* slots = &in.offsets;
  TelemetrySample active;
  std::vector<Eigen::Vector2d> active_slots;
  for (const TelemetrySample& sample : tel.samples) {
    while (next_event < in.events.size() && in.events[next_event].t <= sample.t + 1e-9) {
      slots = &in.events[next_event++].offsets;
    }
    s.t.push_back(sample.t);
    s.tau_ms.push_back(sample.tau * 1e3);
    s.min_clearance.push_back(sample.min_clearance);
    // Over the active drones (all, without statuses): a failed or parked drone has no slot.
    active.drones.clear();
    active_slots.clear();
    for (size_t i = 0; i < n; ++i) {
      if (!sample.status.empty() && sample.status[i] != 0) continue;
      active.drones.push_back(sample.drones[i]);
      active_slots.push_back((*slots)[i]);
    }
    const bool any = !active_slots.empty();
    s.formation_error.push_back(
        any ? ComputeMetrics(active, active_slots, in.target_velocity).formation_error_m : NAN);
    const Eigen::Vector2d centroid =
        any ? SlotCentroid(active, active_slots) : Eigen::Vector2d::Zero();
    for (size_t i = 0; i < n; ++i) {
      const DroneSample& d = sample.drones[i];
      const bool on = sample.status.empty() || sample.status[i] == 0;
      s.x[i].push_back(d.x);
      s.y[i].push_back(d.y);
      s.v[i].push_back(d.v);
      s.theta_deg[i].push_back(d.theta * kRadToDeg);
      s.slot_error[i].push_back(
          on && any ? (Eigen::Vector2d(d.x, d.y) - (*slots)[i] - centroid).norm() : NAN);
    }
  }
  const Eigen::Vector2d centroid =
      active_slots.empty() ? Eigen::Vector2d::Zero() : SlotCentroid(active, active_slots);
  for (size_t i = 0; i < n; ++i) s.final_slots.push_back(centroid + (*slots)[i]);
  return s;
}

// ---------------------------------------------------------------------------------------------
// One PNG: a PLplot stream on the pngcairo device writing a temp file in the output folder,
// renamed into place by Commit(). Destruction without Commit() ends the stream and removes it.

bool HavePngCairo() {
  constexpr int kMaxDevices = 128;
  const char* menus[kMaxDevices];
  const char* names[kMaxDevices];
  const char** menus_ptr = menus;
  const char** names_ptr = names;
  int count = kMaxDevices;
  plgDevs(&menus_ptr, &names_ptr, &count);
  for (int i = 0; i < count; ++i) {
    if (names[i] != nullptr && std::strcmp(names[i], "pngcairo") == 0) return true;
  }
  return false;
}

class Figure {
 public:
  Figure(const FigureInputs& in, const fs::path& out_dir, const std::string& name)
      : final_path_(out_dir / name) {
    std::string pattern = (out_dir / ("." + name + ".XXXXXX")).string();
    const int fd = mkstemp(pattern.data());
    if (fd < 0) {
      throw InputError("--out-dir '" + out_dir.string() +
                       "': cannot create a file in it: " + std::strerror(errno));
    }
    fchmod(fd, 0644);
    close(fd);
    temp_path_ = pattern;
    // PLplot reopens the file itself; it never prompts since device and file name are set.
    pls_ = std::make_unique<plstream>();
    pls_->sdev("pngcairo");
    pls_->sfnam(temp_path_.c_str());
    pls_->spage(0, 0, kFigureWidth, kFigureHeight, 0, 0);
    pls_->spause(false);
    pls_->scolbg(255, 255, 255);
    pls_->init();
    const size_t drones = in.telemetry.drone_names.size();
    pls_->scmap0n(kFirstDrone + static_cast<PLINT>(drones));
    pls_->scol0(kBackground, 255, 255, 255);
    pls_->scol0(kInk, 0, 0, 0);
    pls_->scol0(kGrid, 220, 220, 220);
    pls_->scol0(kMuted, 110, 110, 110);
    pls_->scol0(kHalo, 195, 200, 210);
    for (size_t i = 0; i < drones; ++i) {
      const std::array<std::uint8_t, 3> c = DroneColour(in, i);
      pls_->scol0(DroneColourIndex(i), c[0], c[1], c[2]);
    }
    pls_->adv(0);
    pls_->schr(0, kTextScale);
  }

  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  ~Figure() {
    pls_.reset();
    if (!temp_path_.empty()) unlink(temp_path_.c_str());
  }

  plstream& pls() { return *pls_; }

  // Ends the stream (the PNG is written at end of page) and renames the file into place.
  std::string Commit() {
    pls_.reset();
    std::error_code ec;
    if (fs::file_size(temp_path_, ec) == 0 || ec) {
      throw std::runtime_error("plot: PLplot wrote no PNG to " + temp_path_);
    }
    fs::rename(temp_path_, final_path_, ec);
    if (ec) {
      throw InputError("--out-dir '" + final_path_.parent_path().string() + "': cannot write " +
                       final_path_.filename().string() + ": " + ec.message());
    }
    temp_path_.clear();
    return final_path_.string();
  }

 private:
  fs::path final_path_;
  std::string temp_path_;
  std::unique_ptr<plstream> pls_;
};

// ---------------------------------------------------------------------------------------------
// Drawing.

struct LegendEntry {
  std::string text;
  PLINT colour = kInk;
  bool line = true;
  PLINT line_style = 1;
  double line_width = 2.0;
  const char* symbol = nullptr;  // UTF-8 glyph, drawn in `colour`
};

// A framed legend of `columns` columns (filled column by column) spanning [x0, x1] in normalized
// device coordinates, its top at y_top. Laid out by hand: pllegend sizes its columns from
// Hershey metrics, which underestimate cairo's text, so long names ran out of the frame.
void DrawLegend(plstream& pls, const std::vector<LegendEntry>& entries, double x0, double x1,
                double y_top, int columns = 1) {
  PLFLT default_mm, char_mm, page_x0, page_x1, page_y0, page_y1;
  pls.schr(0, kLegendScale);
  pls.gchr(default_mm, char_mm);
  pls.gspa(page_x0, page_x1, page_y0, page_y1);
  const double row = 2.1 * char_mm / (page_y1 - page_y0);  // NDC
  const double em = char_mm / (page_x1 - page_x0);         // NDC, horizontally
  const int rows = static_cast<int>((entries.size() + columns - 1) / columns);
  const double y_bottom = y_top - (rows + 0.5) * row;
  // A hair wider than the frame: lines on the clip boundary would be half clipped away.
  constexpr double kSlack = 0.004;
  pls.vpor(x0 - kSlack, x1 + kSlack, y_bottom - kSlack, y_top + kSlack);
  pls.wind(x0 - kSlack, x1 + kSlack, y_bottom - kSlack, y_top + kSlack);
  const double frame_x[5] = {x0, x1, x1, x0, x0};
  const double frame_y[5] = {y_bottom, y_bottom, y_top, y_top, y_bottom};
  pls.col0(kBackground);
  pls.fill(4, frame_x, frame_y);
  pls.col0(kInk);
  pls.lsty(1);
  pls.width(1.0);
  pls.line(5, frame_x, frame_y);
  const double column_width = (x1 - x0) / columns;
  const double sample = 2.8 * em;
  for (size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry& e = entries[k];
    const double left = x0 + static_cast<double>(k / rows) * column_width + 0.8 * em;
    const double y = y_top - (static_cast<double>(k % rows) + 0.75) * row;
    pls.col0(e.colour);
    if (e.line) {
      pls.lsty(e.line_style);
      pls.width(e.line_width);
      pls.join(left, y, left + sample, y);
      pls.lsty(1);
      pls.width(1.0);
    }
    if (e.symbol) DrawGlyph(pls, left + 0.5 * sample, y, e.symbol);
    pls.col0(kInk);
    pls.ptex(left + sample + 0.8 * em, y, 1, 0, 0.0, e.text.c_str());
  }
  pls.schr(0, kTextScale);
}

// Frame, ticks, grid and labels of the current viewport/window.
void DrawAxes(plstream& pls, const char* xlabel, const char* ylabel, const char* title,
              bool log_y = false) {
  pls.col0(kGrid);
  pls.width(1.0);
  pls.lsty(1);
  pls.box("g", 0, 0, log_y ? "gl" : "g", 0, 0);
  pls.col0(kInk);
  pls.width(1.5);
  pls.box("bcnst", 0, 0, log_y ? "bclnstv" : "bcnstv", 0, 0);
  pls.width(1.0);
  pls.mtex("b", 3.0, 0.5, 0.5, xlabel);
  pls.mtex("l", log_y ? 5.4 : 4.2, 0.5, 0.5, ylabel);
  pls.schr(0, kTitleScale);
  pls.mtex("t", 1.0, 0.5, 0.5, title);
  pls.schr(0, kTextScale);
}

// Widens [x] or [y] so one metre is as long on both axes in the current viewport.
void EqualAspect(plstream& pls, Range& x, Range& y) {
  PLFLT vx0, vx1, vy0, vy1;
  pls.gvpd(vx0, vx1, vy0, vy1);
  const double view = ((vx1 - vx0) * kFigureWidth) / ((vy1 - vy0) * kFigureHeight);
  const double data = (x.hi - x.lo) / (y.hi - y.lo);
  if (data < view) {
    const double half = 0.5 * (y.hi - y.lo) * view, mid = 0.5 * (x.lo + x.hi);
    x = {mid - half, mid + half};
  } else {
    const double half = 0.5 * (x.hi - x.lo) / view, mid = 0.5 * (y.lo + y.hi);
    y = {mid - half, mid + half};
  }
}

// The final slots as a closed polygon, ordered by angle around their centroid.
void DrawSlotPolygon(plstream& pls, const std::vector<Eigen::Vector2d>& slots) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : slots) centre += p;
  centre /= static_cast<double>(slots.size());
  std::vector<Eigen::Vector2d> ring = slots;
  std::sort(ring.begin(), ring.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.y() - centre.y(), a.x() - centre.x()) <
           std::atan2(b.y() - centre.y(), b.x() - centre.x());
  });
  std::vector<double> xs, ys;
  for (const auto& p : ring) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  xs.push_back(ring.front().x());
  ys.push_back(ring.front().y());
  pls.col0(kInk);
  pls.lsty(2);
  pls.width(1.5);
  DrawPolyline(pls, xs, ys);
  pls.lsty(1);
  for (const auto& p : slots) DrawGlyph(pls, p.x(), p.y(), "+");
}

constexpr const char* kStartGlyph = "○";
constexpr const char* kFinalGlyph = "●";
constexpr const char* kSlotGlyph = "+";

void DrawTrajectoryPanel(plstream& pls, const Series& s, bool marks_at_start) {
  const size_t n = s.x.size();
  for (size_t i = 0; i < n; ++i) {
    pls.col0(DroneColourIndex(i));
    pls.width(2.0);
    DrawPolyline(pls, s.x[i], s.y[i]);
  }
  DrawSlotPolygon(pls, s.final_slots);
  for (size_t i = 0; i < n; ++i) {
    pls.col0(DroneColourIndex(i));
    if (marks_at_start) DrawGlyph(pls, s.x[i].front(), s.y[i].front(), kStartGlyph);
    DrawGlyph(pls, s.x[i].back(), s.y[i].back(), kFinalGlyph);
  }
}

std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

// Four significant digits, no trailing zeros: 50, 45, 35.36.
std::string Compact(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

std::string TrajectoryFigure(const FigureInputs& in, const Series& s, const fs::path& dir) {
  Figure figure(in, dir, "trajectories.png");
  plstream& pls = figure.pls();
  const size_t n = s.x.size();

  // Left: the whole flight. Right: the final formation, zoomed.
  Range x_all, y_all, x_end, y_end;
  for (size_t i = 0; i < n; ++i) {
    for (double v : s.x[i]) x_all.Add(v);
    for (double v : s.y[i]) y_all.Add(v);
    x_end.Add(s.x[i].back());
    y_end.Add(s.y[i].back());
  }
  for (const auto& p : s.final_slots) {
    x_all.Add(p.x());
    y_all.Add(p.y());
    x_end.Add(p.x());
    y_end.Add(p.y());
  }
  x_all = x_all.Padded(0.05);
  y_all = y_all.Padded(0.05);
  x_end = x_end.Padded(0.2);
  y_end = y_end.Padded(0.2);

  pls.vpor(0.085, 0.5, 0.1, 0.92);
  EqualAspect(pls, x_all, y_all);
  pls.wind(x_all.lo, x_all.hi, y_all.lo, y_all.hi);
  DrawAxes(pls, "x [m]", "y [m]", "Trajectories");
  DrawTrajectoryPanel(pls, s, true);
  // Where the zoomed panel looks.
  pls.col0(kMuted);
  pls.lsty(3);
  pls.width(1.0);
  const std::vector<double> bx = {x_end.lo, x_end.hi, x_end.hi, x_end.lo, x_end.lo};
  const std::vector<double> by = {y_end.lo, y_end.lo, y_end.hi, y_end.hi, y_end.lo};
  pls.line(5, bx.data(), by.data());
  pls.lsty(1);

  pls.vpor(0.6, 0.98, 0.42, 0.92);
  EqualAspect(pls, x_end, y_end);
  pls.wind(x_end.lo, x_end.hi, y_end.lo, y_end.hi);
  const std::string zoom_title = "Final formation, t = " + Fixed(s.t.back(), 2) + " s";
  DrawAxes(pls, "x [m]", "y [m]", zoom_title.c_str());
  DrawTrajectoryPanel(pls, s, false);
  // Each final position joined to its slot: what the formation error measures.
  for (size_t i = 0; i < n; ++i) {
    pls.col0(DroneColourIndex(i));
    pls.lsty(1);
    pls.width(1.0);
    const double lx[2] = {s.x[i].back(), s.final_slots[i].x()};
    const double ly[2] = {s.y[i].back(), s.final_slots[i].y()};
    if (std::isfinite(lx[0]) && std::isfinite(ly[0])) pls.line(2, lx, ly);
  }

  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < n; ++i) {
    legend.push_back({in.telemetry.drone_names[i], DroneColourIndex(i), true, 1, 2.0, nullptr});
  }
  legend.push_back({"start", kInk, false, 1, 1.0, kStartGlyph});
  legend.push_back({"final position", kInk, false, 1, 1.0, kFinalGlyph});
  legend.push_back({"final slots", kInk, true, 2, 1.5, kSlotGlyph});
  DrawLegend(pls, legend, 0.6, 0.98, 0.3, 2);
  return figure.Commit();
}

struct TimePlot {
  std::string file, title, ylabel;
  const std::vector<double>* t = nullptr;  // the curves' times; nullptr: the samples'
  const std::vector<std::vector<double>>* per_drone = nullptr;  // one curve per drone
  std::vector<double> overlay;                                  // optional black curve
  std::string overlay_label;
  bool overlay_as_halo = false;     // drawn wide and grey under the drones' curves
  std::optional<double> reference;  // optional dashed horizontal line
  std::string reference_label;
  bool log_y = false;
  std::vector<std::pair<double, std::string>> marks;  // dotted vertical lines, labelled
};

TimePlot NewTimePlot(std::string file, std::string title, std::string ylabel) {
  TimePlot plot;
  plot.file = std::move(file);
  plot.title = std::move(title);
  plot.ylabel = std::move(ylabel);
  return plot;
}

std::string TimeFigure(const FigureInputs& in, const Series& s, const TimePlot& plot,
                       const fs::path& dir) {
  Figure figure(in, dir, plot.file);
  plstream& pls = figure.pls();
  const size_t n = plot.per_drone ? plot.per_drone->size() : 0;

  // Curves as drawn (log10 of the values on a log axis).
  std::vector<std::vector<double>> curves;
  if (plot.per_drone) curves = *plot.per_drone;
  if (!plot.overlay.empty()) curves.push_back(plot.overlay);
  Range y;
  if (plot.log_y) {
    double max = 0, min_positive = INFINITY;
    for (const auto& c : curves) {
      for (double v : c) {
        if (!std::isfinite(v)) continue;
        max = std::max(max, v);
        if (v > 0) min_positive = std::min(min_positive, v);
      }
    }
    if (!(max > 0)) max = min_positive = 1.0;
    // At most 12 decades: exact zeros sit on the floor instead of pulling it to 1e-300.
    const double floor_value = std::max(min_positive, max * 1e-12);
    for (auto& c : curves) {
      for (double& v : c) v = std::isfinite(v) ? std::log10(std::max(v, floor_value)) : v;
    }
    y = {std::floor(std::log10(floor_value)), std::ceil(std::log10(max))};
    if (y.hi <= y.lo) y.hi = y.lo + 1;
  } else {
    for (const auto& c : curves) {
      for (double v : c) y.Add(v);
    }
    if (plot.reference) y.Add(*plot.reference);
    y = y.Padded(0.05);
  }
  const std::vector<double>& times = plot.t ? *plot.t : s.t;
  Range t = RangeOf(s.t);
  if (t.Empty() || t.hi <= t.lo) t = t.Padded(0);

  pls.vpor(0.09, 0.79, 0.1, 0.92);
  pls.wind(t.lo, t.hi, y.lo, y.hi);
  DrawAxes(pls, "time t [s]", plot.ylabel.c_str(), plot.title.c_str(), plot.log_y);

  std::vector<LegendEntry> legend;
  if (plot.reference) {
    pls.col0(kMuted);
    pls.lsty(2);
    pls.width(1.5);
    const double rx[2] = {t.lo, t.hi};
    const double ry[2] = {*plot.reference, *plot.reference};
    pls.line(2, rx, ry);
    pls.lsty(1);
  }
  for (const auto& [when, label] : plot.marks) {
    pls.col0(kMuted);
    pls.lsty(3);
    pls.width(1.5);
    const double mx[2] = {when, when}, my[2] = {y.lo, y.hi};
    pls.line(2, mx, my);
    pls.lsty(1);
    pls.schr(0, 0.7);
    // Written upwards beside the line, from the bottom of the plot.
    pls.ptex(when, y.lo + 0.02 * (y.hi - y.lo), 0, 1, 0, (" " + label).c_str());
    pls.schr(0, 1.0);
  }
  const bool halo = !plot.overlay.empty() && plot.overlay_as_halo;
  if (halo) {
    pls.col0(kHalo);
    pls.width(9.0);
    DrawPolyline(pls, times, curves.back());
  }
  for (size_t i = 0; i < n; ++i) {
    pls.col0(DroneColourIndex(i));
    pls.width(2.0);
    DrawPolyline(pls, times, curves[i]);
    legend.push_back({in.telemetry.drone_names[i], DroneColourIndex(i), true, 1, 2.0, nullptr});
  }
  if (halo) {
    legend.push_back({plot.overlay_label, kHalo, true, 1, 9.0, nullptr});
  } else if (!plot.overlay.empty()) {
    pls.col0(kInk);
    pls.width(2.0);
    DrawPolyline(pls, times, curves.back());
    legend.push_back({plot.overlay_label, kInk, true, 1, 2.0, nullptr});
  }
  if (plot.reference) legend.push_back({plot.reference_label, kMuted, true, 2, 1.5, nullptr});
  pls.width(1.0);
  DrawLegend(pls, legend, 0.805, 0.99, 0.92);
  return figure.Commit();
}

}  // namespace

std::array<std::uint8_t, 3> DroneColour(const FigureInputs& in, size_t i) {
  return i < in.colours.size() ? in.colours[i] : kPalette[i % kPalette.size()];
}

std::string DefaultSummaryPath(const std::string& telemetry_csv) {
  return (fs::path(telemetry_csv).parent_path() / "summary.json").string();
}

FigureInputs LoadFigureInputs(Telemetry telemetry, const std::string& summary_json) {
  const json summary = ReadJsonFile(summary_json);
  const std::string file = SummaryName(summary_json);
  if (!summary.is_object()) throw InputError(file + ": expected a JSON object");
  auto key = [&](const char* name, const char* expected) -> const json& {
    const auto it = summary.find(name);
    if (it == summary.end()) {
      throw InputError(file + ": key '" + name + "' is missing (expected " + expected + ")");
    }
    return *it;
  };
  const std::string where_offsets = file + ": key 'offsets'";
  const json& offsets = key("offsets", "[[x, y], ...], one per drone");
  if (!offsets.is_array()) {
    throw InputError(where_offsets + ": expected [[x, y], ...], got " + offsets.dump());
  }
  std::vector<Eigen::Vector2d> listed;
  for (size_t i = 0; i < offsets.size(); ++i) {
    listed.push_back(JsonPoint(offsets[i], where_offsets + "[" + std::to_string(i) + "]"));
  }
  const size_t n = telemetry.drone_names.size();
  if (listed.size() != n) {
    throw InputError(where_offsets + ": has " + std::to_string(listed.size()) +
                     " entries, but the telemetry has " + std::to_string(n) + " drones");
  }

  // The model's drone colours (optional: older summaries have none), in the order of 'drones'.
  std::vector<std::array<std::uint8_t, 3>> colours;
  if (const auto found = summary.find("colours"); found != summary.end()) {
    const std::string where = file + ": key 'colours'";
    if (!found->is_array() || found->size() != listed.size()) {
      throw InputError(where + ": expected " + std::to_string(listed.size()) +
                       " [r, g, b] in [0, 1], one per entry of 'offsets', got " + found->dump());
    }
    for (const json& c : *found) {
      if (!c.is_array() || c.size() != 3 || !std::all_of(c.begin(), c.end(), [](const json& v) {
            return v.is_number() && v.get<double>() >= 0 && v.get<double>() <= 1;
          })) {
        throw InputError(where + ": expected [r, g, b] in [0, 1], got " + c.dump());
      }
      std::array<std::uint8_t, 3> rgb;
      for (int k = 0; k < 3; ++k) {
        rgb[k] = static_cast<std::uint8_t>(std::lround(255 * c[k].get<double>()));
      }
      colours.push_back(rgb);
    }
  }

  FigureInputs in;
  const auto drones = summary.find("drones");
  if (drones != summary.end()) {
    // Match by name: the telemetry's column order need not be the summary's.
    const std::string where = file + ": key 'drones'";
    if (!drones->is_array() || drones->size() != listed.size()) {
      throw InputError(where + ": expected " + std::to_string(listed.size()) +
                       " names, one per entry of 'offsets', got " + drones->dump());
    }
    for (const std::string& name : telemetry.drone_names) {
      auto found = std::find(drones->begin(), drones->end(), json(name));
      if (found == drones->end()) {
        throw InputError(where + ": has no drone " + Quote(name) +
                         ", which the telemetry has; the summary is of another run?");
      }
      const auto k = static_cast<size_t>(found - drones->begin());
      in.offsets.push_back(listed[k]);
      if (!colours.empty()) in.colours.push_back(colours[k]);
    }
  } else {
    in.offsets = listed;
    in.colours = colours;
  }
  in.target_velocity =
      JsonPoint(key("target_velocity", "[vx, vy] in m/s"), file + ": key 'target_velocity'");
  if (const auto network = summary.find("network"); network != summary.end()) {
    in.worst_case_age_s = WorstCaseAgeOf(*network, summary, file);
  }
  if (const auto safety = summary.find("safety"); safety != summary.end()) {
    const auto margin = safety->find("margin_m");
    if (margin == safety->end() || !margin->is_number() || !(margin->get<double>() >= 0)) {
      throw InputError(file + ": key 'safety.margin_m': expected a distance >= 0 m");
    }
    in.safety_margin_m = margin->get<double>();
  }
  if (const auto events = summary.find("events"); events != summary.end()) {
    const std::string where = file + ": key 'events'";
    if (!events->is_array()) throw InputError(where + ": expected a list");
    // The summary's drone order for each event's slots, mapped to the telemetry's.
    std::vector<size_t> order;
    for (const std::string& name : telemetry.drone_names) {
      size_t k = order.size();
      if (drones != summary.end()) {
        k = static_cast<size_t>(std::find(drones->begin(), drones->end(), json(name)) -
                                drones->begin());
      }
      order.push_back(k);
    }
    for (const json& e : *events) {
      PlotEvent event;
      const auto t = e.find("t"), entry = e.find("entry"), slots = e.find("offsets");
      if (t == e.end() || !t->is_number() || entry == e.end() || !entry->is_string() ||
          slots == e.end() || !slots->is_array() || slots->size() != listed.size()) {
        throw InputError(where +
                         ": expected entries {\"t\", \"entry\", \"offsets\": one [x, y] "
                         "per drone}, got " +
                         e.dump());
      }
      event.t = t->get<double>();
      event.entry = entry->get<std::string>();
      for (size_t k : order) {
        event.offsets.push_back(JsonPoint((*slots)[k], where + ": offsets"));
      }
      in.events.push_back(std::move(event));
    }
  }
  in.telemetry = std::move(telemetry);
  return in;
}

FigureInputs LoadFigureInputs(const std::string& telemetry_csv, const std::string& summary_json) {
  Telemetry telemetry = ReadTelemetryCsv(telemetry_csv);
  return LoadFigureInputs(std::move(telemetry),
                          summary_json.empty() ? DefaultSummaryPath(telemetry_csv) : summary_json);
}

std::vector<std::string> WriteFigures(const FigureInputs& in, const std::string& out_dir) {
  Validate(in);
  const fs::path dir(out_dir.empty() ? "." : out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--out-dir '" + out_dir +
                     "': cannot create the folder: " + (ec ? ec.message() : "not a folder"));
  }
  const Series s = Extract(in);

  std::lock_guard<std::mutex> lock(PlplotMutex());
  if (!HavePngCairo()) {
    throw std::runtime_error("plot: PLplot has no pngcairo device (install plplot-driver-cairo)");
  }
  std::vector<std::string> paths;
  paths.push_back(TrajectoryFigure(in, s, dir));

  const double speed = in.target_velocity.norm();
  TimePlot speed_plot = NewTimePlot("speed.png", "Speeds", "speed v [m/s]");
  speed_plot.per_drone = &s.v;
  speed_plot.reference = speed;
  speed_plot.reference_label = "target " + Compact(speed) + " m/s";
  paths.push_back(TimeFigure(in, s, speed_plot, dir));

  TimePlot heading_plot = NewTimePlot("heading.png", "Headings", "heading θ [deg]");
  heading_plot.per_drone = &s.theta_deg;
  if (speed > 0) {
    const double heading = std::atan2(in.target_velocity.y(), in.target_velocity.x()) * kRadToDeg;
    // theta is unwrapped: draw the target at the turn the fleet ended on.
    double final_mean = 0;
    for (const auto& theta : s.theta_deg) final_mean += theta.back() / s.theta_deg.size();
    const double turns = std::isfinite(final_mean) ? std::round((final_mean - heading) / 360) : 0;
    heading_plot.reference = heading + 360 * turns;
    heading_plot.reference_label = "target " + Compact(*heading_plot.reference) + "°";
  }
  paths.push_back(TimeFigure(in, s, heading_plot, dir));

  TimePlot error_plot =
      NewTimePlot("formation_error.png", "Formation error (log scale)", "distance to slot [m]");
  error_plot.per_drone = &s.slot_error;
  error_plot.overlay = s.formation_error;
  error_plot.overlay_label = "e (max)";
  error_plot.overlay_as_halo = true;
  error_plot.log_y = true;
  for (const PlotEvent& event : in.events) error_plot.marks.push_back({event.t, event.entry});
  paths.push_back(TimeFigure(in, s, error_plot, dir));

  TimePlot delay_plot = NewTimePlot("delay.png", "Communication delay", "delay τ [ms]");
  delay_plot.overlay = s.tau_ms;
  delay_plot.overlay_label = "τ(t)";
  paths.push_back(TimeFigure(in, s, delay_plot, dir));

  if (!s.max_age_ms.empty()) {
    const double bin = s.age_t.size() > 1 ? s.age_t[1] - s.age_t[0] : 0;
    TimePlot aoi_plot = NewTimePlot(
        "age_of_information.png",
        "Age of information: each drone's largest over its in-links per " + Fixed(bin, 2) + " s",
        "age of information [ms]");
    aoi_plot.t = &s.age_t;
    aoi_plot.per_drone = &s.max_age_ms;
    aoi_plot.overlay = s.mean_age_ms;
    aoi_plot.overlay_label = "fleet mean";
    if (in.worst_case_age_s) {
      aoi_plot.reference = *in.worst_case_age_s * 1e3;
      aoi_plot.reference_label = "bound " + Compact(*aoi_plot.reference) + " ms";
      // l_max + (K + 1) / f, link.h
    }
    paths.push_back(TimeFigure(in, s, aoi_plot, dir));
  }
  const bool clearance = std::all_of(s.min_clearance.begin(), s.min_clearance.end(),
                                     [](double c) { return std::isfinite(c); });
  if (clearance && !s.min_clearance.empty()) {
    TimePlot separation = NewTimePlot(
        "separation.png", "Smallest clearance between two drones (below 0: a collision)",
        "clearance [m]");
    separation.overlay = s.min_clearance;
    separation.overlay_label = "clearance";
    if (in.safety_margin_m) {
      separation.reference = *in.safety_margin_m;
      separation.reference_label = "margin " + Compact(*in.safety_margin_m) + " m";
    }
    paths.push_back(TimeFigure(in, s, separation, dir));
  }
  return paths;
}

}  // namespace formation
