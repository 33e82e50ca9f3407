#include "flight/communicate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/errors.h"
#include "base/format.h"
#include "flight/continuous_reading.h"
#include "flight/packet_network.h"

namespace formation {
namespace {

// The delay history's memory limit: a delay law whose reach over the flight needs more is
// refused (--delay) instead of failing in the allocator.
constexpr double kMaxHistoryBytes = 256.0 * (1 << 20);

}  // namespace

double HistoryReach(const Fleet& fleet, const NetworkSpec& network, const DelayLaw& delay,
                    double flight_s, const std::string& what) {
  double peak = delay.peak();
  if (network.sampled()) peak = WorstCaseAge(network, delay.peak()).value_or(flight_s);
  const double reach = std::min(peak, flight_s);
  const double dt = fleet.model->opt.timestep;
  const double bytes = (std::ceil(reach / dt) + 3) * fleet.size() * sizeof(PublishedState);
  if (bytes > kMaxHistoryBytes) {
    throw InputError(what + ": a delay (or packet age) of up to " + FormatNumber(peak) +
                     " s over a " + FormatNumber(flight_s) + " s flight of " +
                     std::to_string(fleet.size()) + " drones needs " +
                     FormatNumber(bytes / (1 << 20)) + " MB of state history (at most " +
                     FormatNumber(kMaxHistoryBytes / (1 << 20)) +
                     " MB): use a smaller delay peak or a shorter --duration");
  }
  return reach;
}

std::unique_ptr<Communication> MakeCommunication(const Fleet& fleet, const NetworkSpec& network,
                                                 const DelayLaw& delay, double flight_s,
                                                 const std::string& what) {
  const double reach = HistoryReach(fleet, network, delay, flight_s, what);
  if (network.sampled()) return std::make_unique<PacketNetwork>(fleet, network, delay, reach);
  return std::make_unique<ContinuousReading>(fleet, delay, reach);
}

}  // namespace formation
