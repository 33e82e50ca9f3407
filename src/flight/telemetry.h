// Telemetry: the recorded run, in memory and as CSV. The renderer and the plots read only this.
//
// CSV header: t,tau, then per drone N: N_x,N_y,N_theta,N_v,N_omega,N_F,N_torque,N_thrust_rate
// (SI units; theta in radians, unwrapped; v the forward speed along the heading). A fleet flying
// over packets (link.h) adds, after every drone's columns, per drone N: N_aoi,N_lost: the largest
// age of information over N's in-links [s] and the packets lost on them since t = 0 (a running
// count, so a decimated telemetry still shows every loss as a step; the video flashes N's
// in-links at each step). Continuous-reading runs have no such columns. A flight that records
// pushes (the viewer's, SimulationOptions::record_pushes) then adds per drone N: N_push_x,N_push_y:
// the external force on N's body, mjData::xfrc_applied, from t to the next step [N, world frame;
// 0 when nothing pushes]. The last column,
// min_clearance, is the smallest |xi_i - xi_j| - r_i - r_j over the pairs of drones at t [m]
// (negative: two drones overlap; flight/separation_monitor.h); a fleet of one drone has none.
// A fleet with a schedule or reserves (fleet/events.h) has, just before it, N_status per drone: 0
// active, 1 failed, 2 reserve.
#ifndef FORMATION_SRC_FLIGHT_TELEMETRY_H_
#define FORMATION_SRC_FLIGHT_TELEMETRY_H_

#include <array>
#include <cstdint>
#include <cstdio>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace formation {

// The per-drone CSV columns, N_<column>, in DroneSample's order (thrust is `F`).
inline constexpr std::array<const char*, 8> kDroneTelemetryColumns = {
    "x", "y", "theta", "v", "omega", "F", "torque", "thrust_rate"};

struct DroneSample {
  double x = 0, y = 0, theta = 0, v = 0, omega = 0, thrust = 0, torque = 0, thrust_rate = 0;
};

// The per-drone columns of a fleet over packets, N_<column>, in DroneNetworkSample's order.
inline constexpr std::array<const char*, 2> kDroneNetworkColumns = {"aoi", "lost"};

// A drone's network state at a sample (packets only).
struct DroneNetworkSample {
  double aoi = 0;         // max over its in-links of t - the stamp it holds [s]
  std::int64_t lost = 0;  // packets lost on its in-links so far
};

// The per-drone columns of a flight that records pushes, N_<column>.
inline constexpr std::array<const char*, 2> kDronePushColumns = {"push_x", "push_y"};

// The external force on a drone at a sample (flights that record pushes only).
struct DronePushSample {
  double fx = 0, fy = 0;  // [N], world frame
};

inline constexpr const char* kClearanceColumn = "min_clearance";
// A fleet with events or reserves (fleet/events.h) adds, after the network's and the pushes'
// columns, N_status per drone: 0 active, 1 failed, 2 reserve (DroneStatus).
inline constexpr const char* kStatusColumn = "status";

struct TelemetrySample {
  double t = 0;
  double tau = 0;  // the delay in force at t (under packets: the largest age of information)
  std::vector<DroneSample> drones;
  std::vector<DroneNetworkSample> network;  // one per drone under packets, else empty
  // One per drone when pushes are recorded, else empty.
  std::vector<DronePushSample> push;
  double min_clearance = 0;          // [m]; NaN when read from a file without the column
  std::vector<std::uint8_t> status;  // per drone when the layout has statuses, else empty
};

// What the columns are: the drones, and whether the N_aoi,N_lost and N_push_x,N_push_y columns
// follow.
struct TelemetryLayout {
  std::vector<std::string> drone_names;
  bool packets = false;
  bool statuses = false;  // the N_status columns
  bool pushes = false;    // the N_push_x,N_push_y columns
};

struct Telemetry {
  std::vector<std::string> drone_names;
  bool packets = false;   // every sample has `network`
  bool statuses = false;  // every sample has `status`
  bool pushes = false;    // every sample has `push`
  std::vector<TelemetrySample> samples;
};

// Receives a run's telemetry as it is made: Begin once, then every sample in time order (with
// `network` filled exactly when the layout says packets, `push` when it says pushes).
class TelemetrySink {
 public:
  virtual ~TelemetrySink() = default;
  virtual void Begin(const TelemetryLayout& layout) = 0;
  virtual void Add(const TelemetrySample& sample) = 0;
};

// Keeps the whole telemetry in memory.
class TelemetryRecorder final : public TelemetrySink {
 public:
  void Begin(const TelemetryLayout& layout) override;
  void Add(const TelemetrySample& sample) override { telemetry.samples.push_back(sample); }
  Telemetry telemetry;
};

// Hands every sample to several sinks, in order.
class TelemetryFanOut final : public TelemetrySink {
 public:
  explicit TelemetryFanOut(std::vector<TelemetrySink*> sinks) : sinks_(std::move(sinks)) {}
  void Begin(const TelemetryLayout& layout) override;
  void Add(const TelemetrySample& sample) override;

 private:
  std::vector<TelemetrySink*> sinks_;
};

// Streams CSV rows into a temporary file beside `path` as they come, in constant memory;
// Commit() renames it onto `path`. Destroyed uncommitted, it removes the temporary file and the
// folders it created for it, so a failed run leaves nothing behind. Errors are InputErrors naming
// `what` (the flag) and the path.
class TelemetryCsvWriter final : public TelemetrySink {
 public:
  // Creates the folder of `path` if missing and opens the temporary file.
  TelemetryCsvWriter(const std::string& path, const std::string& what);
  ~TelemetryCsvWriter() override;
  TelemetryCsvWriter(const TelemetryCsvWriter&) = delete;
  TelemetryCsvWriter& operator=(const TelemetryCsvWriter&) = delete;
  void Begin(const TelemetryLayout& layout) override;
  void Add(const TelemetrySample& sample) override;
  // Flushes the rows so far and returns the temporary file they are in, readable before Commit
  // (render checks the telemetry before it writes any output).
  const std::string& Flush();
  // Flushes, closes and renames; the CSV appears whole or not at all.
  void Commit();
  const std::string& path() const { return path_; }

 private:
  void Write();
  void Discard();
  std::string path_, what_, temporary_;
  std::string created_folder_;  // the outermost folder this writer created, or ""
  std::FILE* file_ = nullptr;
  std::string line_;
  bool packets_ = false;
  bool statuses_ = false;
  bool pushes_ = false;
  bool clearance_ = true;  // the min_clearance column: two drones or more
};

// Writes atomically (temp file + rename). Throws InputError if the path cannot be written.
void WriteTelemetryCsv(const Telemetry& telemetry, const std::string& path);
// Reads a telemetry CSV one row at a time, in constant memory (the render's replay). Throws
// InputError naming the file and line on a malformed CSV: the header in the constructor, a row
// in Next.
class TelemetryCsvReader {
 public:
  explicit TelemetryCsvReader(const std::string& path);
  ~TelemetryCsvReader();
  const std::vector<std::string>& drone_names() const { return drone_names_; }
  // Whether the header has the N_aoi,N_lost columns (and every sample their `network`).
  bool packets() const { return packets_; }
  // Whether the header has the N_status columns (and every sample its `status`).
  bool statuses() const { return statuses_; }
  // Whether it has the N_push_x,N_push_y columns (and every sample its `push`).
  bool pushes() const { return pushes_; }
  // The next row into *sample; false at the end of the file.
  bool Next(TelemetrySample* sample);

 private:
  std::string path_;
  std::unique_ptr<std::ifstream> in_;
  size_t columns_ = 0;
  std::vector<std::string> drone_names_;
  bool packets_ = false;
  bool statuses_ = false;
  bool pushes_ = false;
  // The first N_aoi, N_push_x and N_status.
  size_t network_column_ = 0, push_column_ = 0, status_column_ = 0;
  bool clearance_ = false;  // the header ends with min_clearance
  int line_number_ = 1;
};

// The whole CSV in memory. Throws InputError naming the file and line on a malformed CSV.
Telemetry ReadTelemetryCsv(const std::string& path);

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_TELEMETRY_H_
