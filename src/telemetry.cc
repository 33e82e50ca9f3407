#include "telemetry.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "parse.h"

namespace formation {
namespace {

constexpr const auto& kColumns = kDroneTelemetryColumns;
constexpr int kColumnsPerDrone = static_cast<int>(kDroneTelemetryColumns.size());

void AppendNumber(std::string& line, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  line += buffer;
}

}  // namespace

void TelemetryRecorder::Begin(const std::vector<std::string>& drone_names) {
  telemetry.drone_names = drone_names;
  telemetry.samples.clear();
}

void TelemetryFanOut::Begin(const std::vector<std::string>& drone_names) {
  for (TelemetrySink* sink : sinks_) sink->Begin(drone_names);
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

void TelemetryCsvWriter::Begin(const std::vector<std::string>& drone_names) {
  line_ = "t,tau";
  for (const std::string& name : drone_names) {
    for (const char* column : kColumns) line_ += "," + name + "_" + column;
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
  line_ += "\n";
  Write();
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
  writer.Begin(telemetry.drone_names);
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
  const int drone_columns = static_cast<int>(header.size()) - 2;
  if (header.size() < 2 || header[0] != "t" || header[1] != "tau" || drone_columns <= 0 ||
      drone_columns % kColumnsPerDrone != 0) {
    throw InputError("telemetry file '" + path +
                     "': line 1: expected the header t,tau,N_x,N_y,N_theta,N_v,N_omega,N_F,"
                     "N_torque,N_thrust_rate,... for each drone N");
  }
  for (int d = 0; d < drone_columns / kColumnsPerDrone; ++d) {
    const std::string& first = header[2 + d * kColumnsPerDrone];
    const std::string name = first.substr(0, first.size() - 2);
    for (int c = 0; c < kColumnsPerDrone; ++c) {
      if (header[2 + d * kColumnsPerDrone + c] != name + "_" + kColumns[c]) {
        throw InputError("telemetry file '" + path + "': line 1: expected column '" + name + "_" +
                         kColumns[c] + "', got '" + header[2 + d * kColumnsPerDrone + c] + "'");
      }
    }
    drone_names_.push_back(name);
  }
  columns_ = header.size();
}

TelemetryCsvReader::~TelemetryCsvReader() = default;

bool TelemetryCsvReader::Next(TelemetrySample* sample) {
  std::string line;
  while (std::getline(*in_, line)) {
    ++line_number_;
    if (line.empty()) continue;
    const std::string where = "telemetry file '" + path_ + "': line " + std::to_string(line_number_);
    const std::vector<double> values = ParseNumberList(line, ',', where);
    if (values.size() != columns_) {
      throw InputError(where + ": expected " + std::to_string(columns_) + " values, got " +
                       std::to_string(values.size()));
    }
    sample->t = values[0];
    sample->tau = values[1];
    sample->drones.resize(drone_names_.size());
    for (size_t d = 0; d < drone_names_.size(); ++d) {
      const double* v = &values[2 + d * kColumnsPerDrone];
      sample->drones[d] = DroneSample{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    }
    return true;
  }
  return false;
}

Telemetry ReadTelemetryCsv(const std::string& path) {
  TelemetryCsvReader reader(path);
  Telemetry telemetry;
  telemetry.drone_names = reader.drone_names();
  for (TelemetrySample sample; reader.Next(&sample);) telemetry.samples.push_back(sample);
  return telemetry;
}

}  // namespace formation
