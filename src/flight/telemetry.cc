#include "flight/telemetry.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "base/atomic_file.h"
#include "base/errors.h"
#include "base/parse.h"

namespace formation {
namespace {

constexpr const auto& kColumns = kDroneTelemetryColumns;
constexpr int kColumnsPerDrone = static_cast<int>(kDroneTelemetryColumns.size());

void AppendNumber(std::string& line, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  line += buffer;
}

std::string FormatValue(double value) {
  std::string text;
  AppendNumber(text, value);
  return text;
}

}  // namespace

void TelemetryRecorder::Begin(const TelemetryLayout& layout) {
  telemetry.drone_names = layout.drone_names;
  telemetry.packets = layout.packets;
  telemetry.statuses = layout.statuses;
  telemetry.pushes = layout.pushes;
  telemetry.samples.clear();
}

void TelemetryFanOut::Begin(const TelemetryLayout& layout) {
  for (TelemetrySink* sink : sinks_) sink->Begin(layout);
}

void TelemetryFanOut::Add(const TelemetrySample& sample) {
  for (TelemetrySink* sink : sinks_) sink->Add(sample);
}

TelemetryCsvWriter::TelemetryCsvWriter(const std::string& path, const std::string& what)
    : path_(path), what_(what), created_folder_(FirstMissingFolder(path)) {
  EnsureParentDirectory(path, what);
  temporary_ = TemporaryPathFor(path);
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (!file_) {
    const std::string reason = std::strerror(errno);
    RemoveCreatedFolders(path_, created_folder_);
    throw InputError(what + " '" + path + "': cannot write it: " + reason);
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
}

TelemetryCsvWriter::~TelemetryCsvWriter() { Discard(); }

void TelemetryCsvWriter::Discard() {
  if (!file_) return;
  std::fclose(file_);
  file_ = nullptr;
  std::remove(temporary_.c_str());
  RemoveCreatedFolders(path_, created_folder_);
}

void TelemetryCsvWriter::Write() {
  if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size()) {
    const std::string reason = std::strerror(errno);
    Discard();
    throw InputError(what_ + " '" + path_ + "': cannot write it: " + reason);
  }
}

void TelemetryCsvWriter::Begin(const TelemetryLayout& layout) {
  line_ = "t,tau";
  for (const std::string& name : layout.drone_names) {
    for (const char* column : kColumns) line_ += "," + name + "_" + column;
  }
  packets_ = layout.packets;
  if (packets_) {
    for (const std::string& name : layout.drone_names) {
      for (const char* column : kDroneNetworkColumns) line_ += "," + name + "_" + column;
    }
  }
  pushes_ = layout.pushes;
  if (pushes_) {
    for (const std::string& name : layout.drone_names) {
      for (const char* column : kDronePushColumns) line_ += "," + name + "_" + column;
    }
  }
  statuses_ = layout.statuses;
  if (statuses_) {
    for (const std::string& name : layout.drone_names) line_ += "," + name + "_" + kStatusColumn;
  }
  // One drone has no pair: no clearance column (the reader gives NaN, as for an old file).
  clearance_ = layout.drone_names.size() >= 2;
  if (clearance_) {
    line_ += ",";
    line_ += kClearanceColumn;
  }
  line_ += "\n";
  Write();
}

void TelemetryCsvWriter::Add(const TelemetrySample& sample) {
  line_.clear();
  AppendNumber(line_, sample.t);
  line_ += ",";
  AppendNumber(line_, sample.tau);
  for (const DroneSample& d : sample.drones) {
    for (double value : {d.x, d.y, d.theta, d.v, d.omega, d.thrust, d.torque, d.thrust_rate}) {
      line_ += ",";
      AppendNumber(line_, value);
    }
  }
  if (packets_) {
    for (const DroneNetworkSample& n : sample.network) {
      line_ += ",";
      AppendNumber(line_, n.aoi);
      line_ += ",";
      line_ += std::to_string(n.lost);
    }
  }
  if (pushes_) {
    for (const DronePushSample& p : sample.push) {
      line_ += ",";
      AppendNumber(line_, p.fx);
      line_ += ",";
      AppendNumber(line_, p.fy);
    }
  }
  if (statuses_) {
    for (std::uint8_t status : sample.status) {
      line_ += ",";
      line_ += std::to_string(status);
    }
  }
  if (clearance_) {
    line_ += ",";
    AppendNumber(line_, sample.min_clearance);
  }
  line_ += "\n";
  Write();
}

const std::string& TelemetryCsvWriter::Flush() {
  if (!file_) throw InputError(what_ + " '" + path_ + "': cannot write it");
  if (std::fflush(file_) != 0) {
    const std::string reason = std::strerror(errno);
    Discard();
    throw InputError(what_ + " '" + path_ + "': cannot write it: " + reason);
  }
  return temporary_;
}

void TelemetryCsvWriter::Commit() {
  if (!file_) throw InputError(what_ + " '" + path_ + "': cannot write it");
  const bool flushed = std::fflush(file_) == 0 && !std::ferror(file_);
  const std::string reason = std::strerror(errno);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    std::remove(temporary_.c_str());
    RemoveCreatedFolders(path_, created_folder_);
    throw InputError(what_ + " '" + path_ + "': cannot write it: " + reason);
  }
  try {
    CommitTemporaryFile(temporary_, path_, what_);
  } catch (...) {
    RemoveCreatedFolders(path_, created_folder_);
    throw;
  }
}

void WriteTelemetryCsv(const Telemetry& telemetry, const std::string& path) {
  TelemetryCsvWriter writer(path, "--telemetry");
  TelemetryLayout layout;
  layout.drone_names = telemetry.drone_names;
  layout.packets = telemetry.packets;
  layout.statuses = telemetry.statuses;
  layout.pushes = telemetry.pushes;
  writer.Begin(layout);
  for (const TelemetrySample& sample : telemetry.samples) writer.Add(sample);
  writer.Commit();
}

TelemetryCsvReader::TelemetryCsvReader(const std::string& path)
    : path_(path), in_(std::make_unique<std::ifstream>(path)) {
  if (!*in_) throw InputError("telemetry file '" + path + "': cannot be read");
  std::string line;
  if (!std::getline(*in_, line)) throw InputError("telemetry file '" + path + "': it is empty");
  std::vector<std::string> header;
  {
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) header.push_back(field);
  }
  const std::string where = "telemetry file '" + path + "': line 1: ";
  if (header.size() < 2 || header[0] != "t" || header[1] != "tau") {
    throw InputError(where +
                     "expected the header t,tau,N_x,N_y,N_theta,N_v,N_omega,N_F,N_torque,"
                     "N_thrust_rate,... for each drone N (then N_aoi,N_lost for each drone N "
                     "under packets)");
  }
  // The drones' groups of columns, each starting with N_x; then, under packets, N_aoi,N_lost;
  // then, with pushes, N_push_x,N_push_y (whose first column, FIRST_push_x, also ends in _x).
  size_t at = 2;
  while (
      at + kColumnsPerDrone <= header.size() && header[at].size() > 2 &&
      header[at].ends_with("_x") &&
      (drone_names_.empty() || header[at] != drone_names_.front() + "_" + kDronePushColumns[0])) {
    const std::string name = header[at].substr(0, header[at].size() - 2);
    for (int c = 0; c < kColumnsPerDrone; ++c) {
      if (header[at + c] != name + "_" + kColumns[c]) {
        throw InputError(where + "expected column '" + name + "_" + kColumns[c] + "', got '" +
                         header[at + c] + "'");
      }
    }
    drone_names_.push_back(name);
    at += kColumnsPerDrone;
  }
  // The last column, min_clearance (files written before it was added have none).
  clearance_ = header.back() == kClearanceColumn;
  const size_t n = drone_names_.size();
  size_t rest = header.size() - at - (clearance_ ? 1 : 0);
  // Then N_status per drone, just before min_clearance.
  if (n > 0 && rest >= n) {
    statuses_ = true;
    for (size_t d = 0; d < n && statuses_; ++d) {
      statuses_ = header[at + rest - n + d] == drone_names_[d] + "_" + kStatusColumn;
    }
    if (statuses_) rest -= n;
  }
  if (n == 0) {
    throw InputError(where +
                     "expected the header t,tau,N_x,N_y,N_theta,N_v,N_omega,N_F,N_torque,"
                     "N_thrust_rate,... for each drone N");
  }
  // Between the drones' and the statuses, the optional groups, in order: N_aoi,N_lost (packets),
  // then N_push_x,N_push_y (pushes), each told by its first column's name.
  const size_t groups_end = at + rest;
  status_column_ = groups_end;
  auto group = [&](const auto& columns, const std::string& what) {
    if (at >= groups_end || header[at] != drone_names_[0] + "_" + columns[0]) return false;
    if (groups_end - at < columns.size() * n) {
      throw InputError(where + "expected " + what + " for each drone N (" + std::to_string(n) +
                       " drones), got " + std::to_string(groups_end - at) + " columns from '" +
                       header[at] + "'");
    }
    for (size_t d = 0; d < n; ++d) {
      for (size_t c = 0; c < columns.size(); ++c) {
        const std::string expected = drone_names_[d] + "_" + columns[c];
        const std::string& got = header[at + d * columns.size() + c];
        if (got != expected) {
          throw InputError(where + "expected column '" + expected + "', got '" + got + "'");
        }
      }
    }
    at += columns.size() * n;
    return true;
  };
  packets_ = rest != 0 && group(kDroneNetworkColumns, "N_aoi,N_lost");
  network_column_ = at - (packets_ ? kDroneNetworkColumns.size() * n : 0);
  pushes_ = rest != 0 && group(kDronePushColumns, "N_push_x,N_push_y");
  push_column_ = at - (pushes_ ? kDronePushColumns.size() * n : 0);
  if (at != groups_end) {
    throw InputError(where + "after the " + std::to_string(n) +
                     " drones' columns expected nothing, N_aoi,N_lost for each drone N (a "
                     "fleet over packets) or N_push_x,N_push_y (pushes), got " +
                     std::to_string(groups_end - at) + " more columns from '" + header[at] + "'");
  }
  columns_ = header.size();
}

TelemetryCsvReader::~TelemetryCsvReader() = default;

bool TelemetryCsvReader::Next(TelemetrySample* sample) {
  std::string line;
  while (std::getline(*in_, line)) {
    ++line_number_;
    if (line.empty()) continue;
    const std::string where =
        "telemetry file '" + path_ + "': line " + std::to_string(line_number_);
    const std::vector<double> values = ParseNumberList(line, ',', where);
    if (values.size() != columns_) {
      throw InputError(where + ": expected " + std::to_string(columns_) + " values, got " +
                       std::to_string(values.size()));
    }
    sample->t = values[0];
    sample->tau = values[1];
    sample->min_clearance = clearance_ ? values.back() : std::numeric_limits<double>::quiet_NaN();
    sample->drones.resize(drone_names_.size());
    for (size_t d = 0; d < drone_names_.size(); ++d) {
      const double* v = &values[2 + d * kColumnsPerDrone];
      sample->drones[d] = DroneSample{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    }
    sample->network.resize(packets_ ? drone_names_.size() : 0);
    for (size_t d = 0; d < sample->network.size(); ++d) {
      const size_t column = network_column_ + 2 * d;
      const double aoi = values[column], lost = values[column + 1];
      if (!(aoi >= 0) || !std::isfinite(aoi)) {
        throw InputError(where + ": column " + drone_names_[d] +
                         "_aoi: expected an age of information >= 0 s, got " + FormatValue(aoi));
      }
      if (!(lost >= 0) || lost != std::floor(lost) || lost > 9e15) {
        throw InputError(where + ": column " + drone_names_[d] +
                         "_lost: expected a whole number of packets >= 0, got " +
                         FormatValue(lost));
      }
      sample->network[d] = {aoi, static_cast<std::int64_t>(lost)};
    }
    sample->push.resize(pushes_ ? drone_names_.size() : 0);
    for (size_t d = 0; d < sample->push.size(); ++d) {
      const double* f = &values[push_column_ + 2 * d];  // finite: ParseNumberList says so
      sample->push[d] = {f[0], f[1]};
    }
    sample->status.resize(statuses_ ? drone_names_.size() : 0);
    for (size_t d = 0; d < sample->status.size(); ++d) {
      const double status = values[status_column_ + d];
      if (!(status == 0 || status == 1 || status == 2)) {
        throw InputError(where + ": column " + drone_names_[d] + "_" + kStatusColumn +
                         ": expected 0 (active), 1 (failed) or 2 (reserve), got " +
                         FormatValue(status));
      }
      sample->status[d] = static_cast<std::uint8_t>(status);
    }
    return true;
  }
  return false;
}

Telemetry ReadTelemetryCsv(const std::string& path) {
  TelemetryCsvReader reader(path);
  Telemetry telemetry;
  telemetry.drone_names = reader.drone_names();
  telemetry.packets = reader.packets();
  telemetry.statuses = reader.statuses();
  telemetry.pushes = reader.pushes();
  for (TelemetrySample sample; reader.Next(&sample);) telemetry.samples.push_back(sample);
  return telemetry;
}

}  // namespace formation
