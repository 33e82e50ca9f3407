// The simulation loop: MuJoCo steps the fleet while the delayed protocol drives it.
//
// Each physics step k (t_k = k dt, dt = the model's timestep) is also a control step:
//  1. measure every drone: xi (slide qpos), xi' (slide qvel, world frame), heading th, forward
//     speed v = xi'.h, yaw rate w, thrust F (the integrator's activation), and
//     xi'' = (F/m) h + v w n (actuation.h: the model's acceleration from F and w);
//  2. publish (xi, xi', xi'') into the StateHistory;
//  3. each drone reads its own and its neighbours' states at t_k - tau(t_k) and computes u_i
//     (protocol.h), then maps u_i to (tau_i, alpha_i) with its *current* own state
//     (actuation.h) into ctrl;
//  4. mj_step. A passive force models the lateral grip the paper's kinematics assume: in the
//     body frame the side-slip speed v_lat = xi'.n is damped by F_lat = -c v_lat n, with c the
//     model's formation/sideslip_damping.
// The run stops early, as diverged, when the formation error exceeds the model's
// formation/divergence_error, the velocity error its formation/divergence_velocity_error
// (default 5 |xi*|: an unstable loop saturates the actuators and can wander at hundreds of
// metres of error without blowing up), any state is not finite, or MuJoCo raises a warning
// (d->warning): on a bad qpos, qvel or qacc MuJoCo resets mjData, which leaves a finite state
// that is not the flight, so the run ends at the last step before the warning.
//
// The delay history keeps min(delay peak, duration) seconds: nothing older can be read (before
// t = 0 the initial state stands in). A law that would need more than 256 MB is refused.
//
// Packets (the fleet's formation/broadcast_rate f > 0; link.h). Step 3 then reads packets
// instead of the history: every 1/f seconds (from t = 1/f) each drone j broadcasts its state
// stamped t_k on each link j -> i, with latency tau(t_k) (the fleet's delay law, one law for every
// link) plus the link's jitter, lost by the link's loss process (seeded per link from
// formation/network_seed and the link's index); before the first packet arrives, a receiver
// holds the initial state stamped 0 (as continuous reading holds it before t = 0). Drone i's
// link term with j uses j's state and its own state at the packet's stamp (from its history);
// the self terms read its own state at the newest stamp it holds (`delayed`) or its current
// state (`local`). The history then keeps min(worst-case age, duration) seconds: the worst-case
// age is the AoI bound of link.h with K = 0 for a lossless network, the whole flight when the
// loss has no cap K. The telemetry's tau column holds the largest age of information over every
// link at t, and the summary gains a `network` object with each link's counters and ages.
#ifndef FORMATION_SRC_SIMULATION_H_
#define FORMATION_SRC_SIMULATION_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gains.h"
#include "metrics.h"
#include "model.h"
#include "telemetry.h"

namespace formation {

// Side slip is judged after the initial transient: from this time on.
inline constexpr double kSideslipGraceS = 5.0;
// The formation counts as settled once its error stays below this.
inline constexpr double kSettleErrorM = 1.0;

struct SimulationOptions {
  double duration_s = 60.0;
  double telemetry_rate_hz = 100.0;
  std::optional<Gains> gains;        // overrides the model's
  std::optional<DelayLaw> delay;  // overrides the model's delay law (parsed once)
  // Override the model's network fields (--broadcast-rate, --loss, --jitter, --links; link.h).
  std::optional<double> broadcast_rate_hz;
  std::optional<LossSpec> loss;
  std::optional<JitterSpec> jitter;
  // Replaces the model's formation/links (per-link laws, link.h); checked against the fleet.
  std::optional<std::string> links;
};

// Checks `options` against `fleet` as Simulate does before flying (InputError naming the flag).
void ValidateSimulationOptions(const Fleet& fleet, const SimulationOptions& options);

// The fleet's network with the options' overrides.
NetworkSpec EffectiveNetwork(const Fleet& fleet, const SimulationOptions& options);

// The hard bound on every link's age of information in a flight over packets (link.h's
// WorstCaseAge with the flight's delay law and network); nullopt for continuous reading and for a
// loss without a burst cap. Throws InputError on a delay spec that does not parse.
std::optional<double> RunWorstCaseAge(const Fleet& fleet, const SimulationOptions& options);

// Parses --broadcast-rate, --loss and --jitter into `options` (empty text: the model's; a
// negative rate: the model's). InputError naming the flag.
void ParseNetworkOptions(double broadcast_rate_hz, const std::string& loss,
                         const std::string& jitter, SimulationOptions& options);

// One link's counters over a sampled flight (link.h).
struct LinkSummary {
  int from = 0, to = 0;  // drone indices, j -> i
  std::int64_t sent = 0, lost = 0, late = 0;
  double max_age_s = 0, mean_age_s = 0;
};

struct RunSummary {
  Gains gains;
  std::string delay;
  double end_time_s = 0;
  FormationMetrics final;
  double final_velocity_error_mps = 0;  // from the true world velocity, side slip included
  double max_sideslip_mps = 0;          // max |v_lat| for t >= kSideslipGraceS
  double max_sideslip_ratio = 0;        // max |v_lat| / |v| for t >= kSideslipGraceS
  std::optional<double> settle_time_s;
  bool diverged = false;
  std::string divergence_reason;
  std::vector<LinkSummary> links;  // sampled networks only, in the order of formation/neighbours
};

struct RunResult {
  Telemetry telemetry;
  RunSummary summary;
};

// The options of `run`'s flags (--duration, --telemetry-rate, --gains k1,k2,k3,k4, --delay
// SPEC; empty gains or delay: the model's). Throws InputError naming the flag.
SimulationOptions ParseSimulationOptions(double duration_s, double telemetry_rate_hz,
                                         const std::string& gains, const std::string& delay);

// Validates options (InputError naming the flag), then flies, handing each telemetry row to
// `sink` as it is made: the loop's own memory is O(drones + delay history), whatever the
// duration, and the summary is computed on line. Deterministic. Safe to call from several
// threads at once (each flight has its own mjData; the passive force is per thread).
RunSummary Simulate(const Fleet& fleet, const SimulationOptions& options, TelemetrySink& sink);
// The same, keeping the telemetry in memory.
RunResult Simulate(const Fleet& fleet, const SimulationOptions& options);

// Its summary JSON and one-line result: reports/run_report.h.

}  // namespace formation

#endif  // FORMATION_SRC_SIMULATION_H_
