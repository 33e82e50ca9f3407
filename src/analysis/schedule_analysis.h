// Every mode a schedule passes through, certified (docs/events.md).
//
// A schedule (fleet/events.h) takes the fleet through a sequence of modes: the active drones,
// their repaired graph, the informed set, the offsets. Between two changes a mode is the paper's
// linear delay system on its active drones (the reduced consensus loop of its sub-graph at the
// fleet's gains; the offsets shift the equilibrium and never its stability), so each mode gets
// the analysis of AnalyzeFleet and the verdict of delay_verdict.h for the fleet's delay law (or
// its network's ages). The schedule's verdict:
//   refused         some mode cuts an active drone off from every informed one, or has no
//                   informed drone (the target is lost): no protocol brings it to xi*;
//   certified       every mode is certified for the delay law; with a flapping link (a link_down
//                   with `every`, which switches without end) the modes it switches among also
//                   share one Lyapunov-Krasovskii functional (Theorem 2 solved jointly,
//                   analysis/switching_lmi.h), which certifies arbitrary switching among them;
//   final_certified the schedule is finite and its last mode is certified, an earlier one not:
//                   after the last change the fleet converges from wherever the earlier modes
//                   (finitely long, so with a bounded state) left it;
//   not_certified   otherwise (the last mode, or the switching, is not certified).
// What a verdict does not cover: the nonlinear flight between the linear modes (the actuation
// map's speed floor, the safety filter's corrections), the jump of the offsets at a change, and
// a mode's transient: a certified mode converges, but a change may come before it has.
#ifndef FORMATION_SRC_ANALYSIS_SCHEDULE_ANALYSIS_H_
#define FORMATION_SRC_ANALYSIS_SCHEDULE_ANALYSIS_H_

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/analyze.h"
#include "analysis/delay_verdict.h"
#include "analysis/switching_lmi.h"
#include "fleet/events.h"
#include "fleet/model.h"

namespace formation {

// Beyond this many states (of one mode's reduced loop) the joint LMI of a flapping link is not
// solved: kLmiDefaultMaxStates' reason, times the number of modes.
inline constexpr int kSwitchingLmiMaxStates = 20;

struct ModeAnalysis {
  double from_s = 0;                     // the first time the schedule enters it
  std::string opened_by;                 // the entry that first opened it ("start" for t = 0)
  FleetMode mode;                        // slots of a new shape in the order of the active drones
  std::optional<AnalysisReport> report;  // unset for a refused mode
  DelayVerdict verdict = DelayVerdict::kNotCertified;
  bool certified() const;
};

enum class ScheduleVerdict { kCertified, kFinalCertified, kNotCertified, kRefused };
std::string ToString(ScheduleVerdict verdict);

struct ScheduleAnalysis {
  std::vector<std::string> names;   // the fleet's drones
  std::vector<ModeAnalysis> modes;  // distinct modes, in the order first entered
  std::vector<int> sequence;        // the modes entered, in order (indices into modes)
  bool flapping = false;            // a link switches without end
  std::vector<int> switching;       // the modes it switches among (flapping only)
  std::optional<SwitchingLmiResult> switching_lmi;  // their joint Theorem 2 at the law's peak
  std::string switching_note;  // why the joint LMI was not solved, when it was not
  ScheduleVerdict verdict = ScheduleVerdict::kNotCertified;
  std::string reason;  // one line: why this verdict
};

// The modes of `events` for `fleet` at `gains`, d (Theorem 1's rate bound), the delay law `law`
// and, over packets, `network` (nullopt: continuous reading); `bounds(states)` gives the
// analysis options for a mode of that many states. InputError naming `what` and the entry when an
// event cannot apply.
ScheduleAnalysis AnalyzeSchedule(const Fleet& fleet, const std::vector<FleetEvent>& events,
                                 const Gains& gains, double d, const DelayLaw& law,
                                 const std::optional<NetworkSpec>& network,
                                 const std::function<AnalysisOptions(int)>& bounds,
                                 const std::string& what);

nlohmann::json ToJson(const ScheduleAnalysis& schedule);
void PrintSchedule(const ScheduleAnalysis& schedule, std::ostream& out);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_SCHEDULE_ANALYSIS_H_
