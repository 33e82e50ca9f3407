#include "analysis/schedule_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "analysis/analysis_report.h"
#include "base/errors.h"
#include "base/format.h"

namespace formation {
namespace {

// A mode's identity: the statuses and the repaired graph (the offsets never change stability).
std::string ModeKey(const FleetMode& mode) {
  std::string key;
  for (DroneStatus s : mode.status) key += static_cast<char>('0' + static_cast<int>(s));
  for (int i = 0; i < mode.topology.size(); ++i) {
    key += mode.topology.informed[i] ? "|*" : "|";
    for (int j : mode.topology.neighbours[i]) key += std::to_string(j) + ",";
  }
  return key;
}

// The network's per-link laws re-indexed to the active drones' sub-topology.
NetworkSpec ActiveNetwork(const NetworkSpec& network, const FleetMode& mode) {
  NetworkSpec sub = network;
  std::map<int, int> index;
  for (int i : mode.active_drones()) index[i] = static_cast<int>(index.size());
  sub.links.clear();
  for (const LinkOverride& link : network.links) {
    if (!index.contains(link.from) || !index.contains(link.to)) continue;
    LinkOverride moved = link;
    moved.from = index.at(link.from);
    moved.to = index.at(link.to);
    sub.links.push_back(moved);
  }
  return sub;
}

bool Covered(DelayVerdict verdict) {
  return verdict != DelayVerdict::kNotCertified && verdict != DelayVerdict::kUnstableWithoutDelay;
}

std::string Names(const std::vector<int>& drones, const std::vector<std::string>& names) {
  std::string text;
  for (int i : drones) text += (text.empty() ? "" : " ") + names[i];
  return text;
}

std::string GraphText(const FleetMode& mode, const std::vector<std::string>& names) {
  std::string text;
  for (int i : mode.active_drones()) {
    text += (text.empty() ? "" : "; ") + names[i] + ":";
    for (int j : mode.topology.neighbours[i]) text += " " + names[j];
  }
  return text;
}

std::vector<int> Informed(const FleetMode& mode) {
  std::vector<int> informed;
  for (int i = 0; i < mode.topology.size(); ++i) {
    if (mode.topology.informed[i]) informed.push_back(i);
  }
  return informed;
}

}  // namespace

bool ModeAnalysis::certified() const { return report && Covered(verdict); }

std::string ToString(ScheduleVerdict verdict) {
  switch (verdict) {
    case ScheduleVerdict::kCertified:
      return "certified";
    case ScheduleVerdict::kFinalCertified:
      return "final_certified";
    case ScheduleVerdict::kNotCertified:
      return "not_certified";
    case ScheduleVerdict::kRefused:
      return "refused";
  }
  return "?";
}

ScheduleAnalysis AnalyzeSchedule(const Fleet& fleet, const std::vector<FleetEvent>& events,
                                 const Gains& gains, double d, const DelayLaw& law,
                                 const std::optional<NetworkSpec>& network,
                                 const std::function<AnalysisOptions(int)>& bounds,
                                 const std::string& what) {
  ScheduleAnalysis out;
  out.names = fleet.names();
  const std::vector<std::string>& names = out.names;
  const double heading = std::atan2(fleet.target_velocity.y(), fleet.target_velocity.x()) * 180.0 /
                         3.14159265358979323846;
  // A flapping link switches forever: expand far enough to pass through every mode it visits
  // after the last one-off change.
  double last = 0, period = 0;
  for (const FleetEvent& e : events) {
    last = std::max(last, e.t + e.seconds);
    if (e.every > 0) {
      out.flapping = true;
      period = std::max(period, e.every);
    }
  }
  const double horizon = last + 3 * period;
  const std::vector<ModeChange> changes = ExpandSchedule(events, horizon);
  double steady_from = 0;  // the flapping part: after every one-off change
  for (const ModeChange& c : changes) {
    const FleetEvent& e = events[c.event];
    if (e.every == 0) steady_from = std::max(steady_from, c.t);
  }
  FleetMode mode = InitialMode(fleet.topology, fleet.offsets, fleet.policy);
  std::map<std::string, int> seen;
  std::vector<bool> in_steady;
  double last_t = 0;
  std::string last_by;
  const auto enter = [&](double t, const std::string& by) {
    last_t = t;
    last_by = by;
    const std::string key = ModeKey(mode);
    auto it = seen.find(key);
    if (it == seen.end()) {
      ModeAnalysis m;
      m.from_s = t;
      m.opened_by = by;
      m.mode = mode;
      it = seen.emplace(key, static_cast<int>(out.modes.size())).first;
      out.modes.push_back(std::move(m));
      in_steady.push_back(false);
    }
    out.sequence.push_back(it->second);
    if (out.flapping && t >= steady_from) in_steady[it->second] = true;
  };
  enter(0, "start");
  for (const ModeChange& c : changes) {
    try {
      ApplyChange(fleet.topology, fleet.policy, events, c, names, nullptr, heading, mode);
    } catch (const InputError& error) {
      throw InputError(what + ": " + error.what());
    }
    enter(c.t, events[c.event].entry + (c.link_back ? " (end)" : ""));
  }
  // Each distinct mode: refused, or analysed on its active drones.
  for (ModeAnalysis& m : out.modes) {
    const std::vector<int> active = m.mode.active_drones();
    if (m.mode.target_lost || !m.mode.cut_off.empty()) {
      if (out.verdict != ScheduleVerdict::kRefused) {
        out.verdict = ScheduleVerdict::kRefused;
        out.reason =
            "'" + m.opened_by + "' at " + FormatNumber(m.from_s) + " s " +
            (m.mode.target_lost
                 ? std::string("leaves no informed drone: the target is lost")
                 : "cuts " + Names(m.mode.cut_off, names) + " off from every informed drone") +
            " and no repair is possible";
      }
      continue;
    }
    const Topology sub = ActiveTopology(m.mode);
    const int states = 3 * static_cast<int>(active.size()) - 1;
    m.report = AnalyzeFleet(sub, gains, d, bounds(states));
    if (network) {
      const NetworkSpec sub_network = ActiveNetwork(*network, m.mode);
      m.verdict = Verdict(*m.report, NetworkAgeBound(sub, gains, law, sub_network));
    } else {
      m.verdict = Verdict(*m.report, law);
    }
  }
  if (out.verdict == ScheduleVerdict::kRefused) return out;
  bool every = true;
  for (const ModeAnalysis& m : out.modes) every = every && m.certified();
  const ModeAnalysis& final_mode = out.modes[out.sequence.back()];
  if (out.flapping) {
    for (int i = 0; i < static_cast<int>(out.modes.size()); ++i) {
      if (in_steady[i]) out.switching.push_back(i);
    }
    std::vector<Topology> topologies;
    int states = 0;
    bool same = true;
    for (int i : out.switching) {
      topologies.push_back(ActiveTopology(out.modes[i].mode));
      if (states && states != 3 * topologies.back().size() - 1) same = false;
      states = 3 * topologies.back().size() - 1;
    }
    if (!same) {
      out.switching_note = "the flapping modes have different drones";
    } else if (states > kSwitchingLmiMaxStates) {
      out.switching_note = std::to_string(states) + " states: beyond " +
                           std::to_string(kSwitchingLmiMaxStates) + ", the joint LMI is not solved";
    } else if (!(law.peak() > 0)) {
      out.switching_note = "no delay: nothing to certify";
    } else {
      out.switching_lmi = SolveSwitchingConsensusLmi(topologies, gains, law.peak());
    }
    const bool switching = out.switching_lmi && out.switching_lmi->certified();
    if (every && switching) {
      out.verdict = ScheduleVerdict::kCertified;
      out.reason = "every mode certified, and the " + std::to_string(out.switching.size()) +
                   " modes of the flapping link share one Lyapunov-Krasovskii functional "
                   "(Theorem 2 jointly at " +
                   FormatNumber(law.peak()) + " s)";
    } else {
      out.verdict = ScheduleVerdict::kNotCertified;
      out.reason = !every ? "some mode is not certified"
                   : out.switching_lmi
                       ? "the modes of the flapping link share no Theorem 2 functional at " +
                             FormatNumber(law.peak()) + " s (each alone may be certified)"
                       : "the flapping link's switching is not certified: " + out.switching_note;
    }
    return out;
  }
  if (every) {
    out.verdict = ScheduleVerdict::kCertified;
    out.reason = "every one of the " + std::to_string(out.modes.size()) +
                 " modes is certified for the delay law";
  } else if (final_mode.certified()) {
    out.verdict = ScheduleVerdict::kFinalCertified;
    out.reason = "the final mode is certified; an earlier one (finitely long) is not";
  } else {
    out.verdict = ScheduleVerdict::kNotCertified;
    out.reason = "the final mode (mode " + std::to_string(out.sequence.back()) + ", from " +
                 FormatNumber(last_t) + " s, '" + last_by +
                 "') is not certified: " + ToString(final_mode.verdict);
  }
  return out;
}

nlohmann::json ToJson(const ScheduleAnalysis& schedule) {
  const std::vector<std::string>& names = schedule.names;
  nlohmann::json modes = nlohmann::json::array();
  for (const ModeAnalysis& m : schedule.modes) {
    nlohmann::json offsets = nlohmann::json::array();
    for (int i : m.mode.active_drones()) {
      offsets.push_back({m.mode.offsets[i].x(), m.mode.offsets[i].y()});
    }
    nlohmann::json mode = {{"from_s", m.from_s},
                           {"opened_by", m.opened_by},
                           {"active", Names(m.mode.active_drones(), names)},
                           {"graph", GraphText(m.mode, names)},
                           {"informed", Names(Informed(m.mode), names)},
                           {"offsets", offsets},
                           {"cut_off", Names(m.mode.cut_off, names)},
                           {"target_lost", m.mode.target_lost},
                           {"verdict", m.report ? ToString(m.verdict) : "refused"}};
    if (m.report) mode["analysis"] = ToJson(*m.report);
    modes.push_back(mode);
  }
  nlohmann::json out = {{"verdict", ToString(schedule.verdict)},
                        {"reason", schedule.reason},
                        {"modes", modes},
                        {"sequence", schedule.sequence},
                        {"flapping", schedule.flapping}};
  if (schedule.flapping) {
    out["switching_modes"] = schedule.switching;
    if (schedule.switching_lmi) {
      out["switching_lmi"] = {{"status", ToString(schedule.switching_lmi->status)},
                              {"t_s", schedule.switching_lmi->t},
                              {"normalized_margin", schedule.switching_lmi->normalized_margin}};
    } else {
      out["switching_lmi"] = nullptr;
      out["switching_note"] = schedule.switching_note;
    }
  }
  return out;
}

void PrintSchedule(const ScheduleAnalysis& schedule, std::ostream& out) {
  const std::vector<std::string>& names = schedule.names;
  out << "\nschedule: " << schedule.modes.size() << " mode"
      << (schedule.modes.size() == 1 ? "" : "s")
      << (schedule.flapping ? " (a link flaps without end)" : "") << "\n";
  for (size_t k = 0; k < schedule.modes.size(); ++k) {
    const ModeAnalysis& m = schedule.modes[k];
    out << "  mode " << k << " from " << FormatNumber(m.from_s) << " s (" << m.opened_by
        << "): " << m.mode.active_count() << " active, informed " << Names(Informed(m.mode), names)
        << "\n    graph " << GraphText(m.mode, names) << "\n    ";
    if (!m.report) {
      out << "refused: "
          << (m.mode.target_lost ? "no informed drone" : "cut off: " + Names(m.mode.cut_off, names))
          << "\n";
      continue;
    }
    const AnalysisReport& r = *m.report;
    out << "spectral abscissa " << FormatNumber(r.spectral_abscissa) << ", small-gain T "
        << (r.smallgain ? FormatNumber(r.smallgain->t_max_s) + " s" : std::string("not run"))
        << ", exact margin "
        << (std::isfinite(r.exact_margin.tau_s) ? FormatNumber(r.exact_margin.tau_s) + " s"
                                                : std::string("none"))
        << ", Theorem 2 T_max "
        << (r.theorem2 ? FormatNumber(r.theorem2->t_max_s) + " s" : std::string("not run"))
        << " -> " << ToString(m.verdict) << "\n";
  }
  if (schedule.flapping) {
    out << "  switching among modes";
    for (int i : schedule.switching) out << " " << i;
    out << ": "
        << (schedule.switching_lmi ? ToString(schedule.switching_lmi->status)
                                   : "not solved (" + schedule.switching_note + ")")
        << "\n";
  }
  out << "schedule verdict: " << ToString(schedule.verdict) << " (" << schedule.reason << ")\n";
}

}  // namespace formation
