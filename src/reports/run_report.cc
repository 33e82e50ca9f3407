#include "reports/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

#include "base/atomic_file.h"
#include "base/output_paths.h"
#include "fleet/drone_colours.h"
#include "flight/convergence.h"
#include "network/link.h"

namespace formation {

nlohmann::json SafetyJson(const Fleet& fleet, const SafetySummary& s) {
  const auto name = [&](int i) { return fleet.drones[i].name; };
  auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; };
  nlohmann::json closest = nullptr;
  if (s.closest_a >= 0) {
    closest = {{"t_s", s.closest_time_s},
               {"drones", {name(s.closest_a), name(s.closest_b)}},
               {"distance_m", s.closest_distance_m},
               {"clearance_m", s.closest_clearance_m},
               {"safety_distance_m", s.closest_safety_distance_m}};
  }
  nlohmann::json first = nullptr;
  if (s.first_collision_time_s) {
    first = {{"t_s", *s.first_collision_time_s}, {"drones", {name(s.first_a), name(s.first_b)}}};
  }
  nlohmann::json json = {
      {"margin_m", fleet.safety.margin},
      {"closest_pass", closest},
      {"collisions", s.collisions},
      {"first_collision", first},
      {"collision_time_s", s.collision_time_s},
      {"unsafe_time_s", s.unsafe_time_s},
      {"stopped_at_collision", s.stopped},
      {"filter",
       {{"on", s.filter},
        {"active_steps", s.filter_active_steps},
        {"corrections", s.filter_corrections},
        {"fallback_steps", s.filter_fallback_steps},
        {"saturations", s.filter_saturations}}},
  };
  if (s.has_obstacles) {
    json["obstacles"] = {
        {"clearance_m", finite_or_null(s.obstacle_clearance_m)},
        {"t_s", s.obstacle_time_s},
        {"drone", s.obstacle_drone >= 0 ? nlohmann::json(name(s.obstacle_drone)) : nullptr},
        {"obstacle",
         s.obstacle >= 0 ? nlohmann::json(fleet.safety.obstacles[s.obstacle].name) : nullptr},
        {"collisions", s.obstacle_collisions}};
  }
  return json;
}

nlohmann::json SummaryJson(const Fleet& fleet, const SimulationOptions& options,
                           const RunResult& result) {
  return SummaryJson(fleet, options, result.summary);
}

nlohmann::json SummaryJson(const Fleet& fleet, const SimulationOptions& options,
                           const RunSummary& s) {
  std::vector<std::string> drones;
  for (const Drone& drone : fleet.drones) drones.push_back(drone.name);
  nlohmann::json offsets = nlohmann::json::array();
  for (const Eigen::Vector2d& offset : fleet.offsets) offsets.push_back({offset.x(), offset.y()});
  auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; };
  nlohmann::json colours = nlohmann::json::array();
  for (const Rgba& c : DroneColours(fleet)) colours.push_back({c[0], c[1], c[2]});
  nlohmann::json summary = {
      {"model", fleet.source},
      {"drones", drones},
      {"duration_s", options.duration_s},
      {"end_time_s", s.end_time_s},
      {"gains", s.gains.AsArray()},
      {"delay", s.delay},
      {"offsets", offsets},
      {"colours", colours},
      {"target_velocity", {fleet.target_velocity.x(), fleet.target_velocity.y()}},
      {"final",
       {{"formation_error_m", finite_or_null(s.final.formation_error_m)},
        {"velocity_error_mps", finite_or_null(s.final_velocity_error_mps)},
        {"heading_error_deg", finite_or_null(s.final.heading_error_deg)},
        {"max_sideslip_mps", s.max_sideslip_mps},
        {"max_sideslip_ratio", s.max_sideslip_ratio}}},
      {"settle_time_s", s.settle_time_s ? nlohmann::json(*s.settle_time_s) : nullptr},
      {"diverged", s.diverged},
      {"converged", Converged(s)},  // flight/convergence.h: the one criterion
  };
  if (s.diverged) summary["divergence_reason"] = s.divergence_reason;
  if (!s.events.empty()) {
    nlohmann::json events = nlohmann::json::array();
    for (const EventSummary& e : s.events) {
      nlohmann::json slots = nlohmann::json::array();
      for (const Eigen::Vector2d& slot : e.offsets) slots.push_back({slot.x(), slot.y()});
      events.push_back(
          {{"t", e.t},
           {"offsets", slots},
           {"entry", e.entry},
           {"change", e.change},
           {"active", e.active},
           {"cut_off", e.cut_off},
           {"target_lost", e.target_lost},
           {"reform_time_s", e.reform_time_s ? nlohmann::json(*e.reform_time_s) : nullptr}});
    }
    summary["events"] = events;
    summary["target_lost"] = s.events.back().target_lost;
    summary["cut_off"] = s.events.back().cut_off;
  }
  if (!s.events_not_flown.empty()) summary["events_not_flown"] = s.events_not_flown;
  summary["safety"] = SafetyJson(fleet, s.safety);
  if (const NetworkSpec network = EffectiveNetwork(fleet, options); network.sampled()) {
    nlohmann::json links = nlohmann::json::array();
    std::int64_t sent = 0, lost = 0, late = 0;
    double max_age = 0;
    for (const LinkSummary& link : s.links) {
      links.push_back({{"from", drones[link.from]},
                       {"to", drones[link.to]},
                       {"sent", link.sent},
                       {"lost", link.lost},
                       {"late", link.late},
                       {"max_age_s", link.max_age_s},
                       {"mean_age_s", link.mean_age_s}});
      sent += link.sent;
      lost += link.lost;
      late += link.late;
      max_age = std::max(max_age, link.max_age_s);
    }
    summary["network"] = {{"broadcast_rate_hz", network.broadcast_rate_hz},
                          {"loss", network.loss.spec},
                          {"jitter", network.jitter.spec},
                          {"self_terms", ToString(network.self_terms)},
                          {"seed", network.seed},
                          {"packets_sent", sent},
                          {"packets_lost", lost},
                          {"packets_late", late},
                          {"max_age_s", max_age},
                          {"links", links}};
    if (!network.links_spec.empty()) summary["network"]["link_laws"] = network.links_spec;
  }
  return summary;
}

std::string SafetyLine(const SafetySummary& s) {
  if (s.closest_a < 0) return ", one drone: no pair to collide";
  char line[160];
  std::snprintf(line, sizeof line,
                ", %lld collision%s, closest pass %.3g m (safety distance %.3g m)",
                static_cast<long long>(s.collisions + s.obstacle_collisions),
                s.collisions + s.obstacle_collisions == 1 ? "" : "s", s.closest_distance_m,
                s.closest_safety_distance_m);
  std::string text = line;
  if (s.stopped) text += ", stopped at the first collision";
  return text;
}

std::string RunResultLine(const Fleet& fleet, const RunSummary& s) {
  char settled[40] = "not settled";
  if (s.settle_time_s) {
    std::snprintf(settled, sizeof settled, "settled at %.2f s", *s.settle_time_s);
  }
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%s: t = %.1f s, formation error %.3g m, velocity error %.3g m/s, heading error %.3g deg, "
      "%s, max side slip %.3g m/s (%.2g %% of speed) after %.0f s",
      fleet.name.c_str(), s.end_time_s, s.final.formation_error_m, s.final_velocity_error_mps,
      s.final.heading_error_deg, settled, s.max_sideslip_mps, 100 * s.max_sideslip_ratio,
      kSideslipGraceS);
  std::string text = line + SafetyLine(s.safety);
  if (!s.events.empty()) {
    int reformed = 0;
    double worst = 0;
    for (const EventSummary& e : s.events) {
      if (!e.reform_time_s) continue;
      ++reformed;
      worst = std::max(worst, *e.reform_time_s);
    }
    char events[160];
    std::snprintf(events, sizeof events, ", %zu event%s (%d re-formed, the slowest in %.3g s)",
                  s.events.size(), s.events.size() == 1 ? "" : "s", reformed, worst);
    text += events;
    if (s.events.back().target_lost) text += ", TARGET LOST: no informed drone is active";
    if (s.events.back().cut_off) text += ", CUT OFF: some drone hears no informed drone";
  }
  return text;
}

std::string DivergedLine(const RunSummary& s, const std::string& telemetry_path,
                         const std::string& summary_path) {
  char time[32];
  std::snprintf(time, sizeof time, "%.3f", s.end_time_s);
  return "formation: diverged at t = " + std::string(time) + " s: " + s.divergence_reason +
         " (telemetry " + telemetry_path + ", summary " + summary_path + ")";
}

void WriteRunOutputs(const Fleet& fleet, const SimulationOptions& options, const RunSummary& s,
                     TelemetryCsvWriter& telemetry, const std::string& summary_path) {
  // Nothing is renamed into place until both files are whole and both names still take a file
  // (checked again: the flight may have taken minutes), so a summary that cannot be written
  // never replaces, or removes, an older CSV.
  const std::string created = FirstMissingFolder(summary_path);
  std::string temporary;
  try {
    temporary = WriteTemporaryFile(summary_path, SummaryJson(fleet, options, s).dump(2) + "\n",
                                   "--summary");
    CheckOutputPaths({{telemetry.path(), "--telemetry"}, {summary_path, "--summary"}});
    CommitTemporaryFile(temporary, summary_path, "--summary");
  } catch (...) {
    std::error_code ignored;
    if (!temporary.empty()) std::filesystem::remove(temporary, ignored);
    RemoveCreatedFolders(summary_path, created);
    throw;
  }
  try {
    telemetry.Commit();
  } catch (...) {
    // Take the new summary back rather than leave one output without the other.
    std::error_code ignored;
    std::filesystem::remove(summary_path, ignored);
    throw;
  }
  if (s.diverged) {
    std::fprintf(stderr, "%s\n", DivergedLine(s, telemetry.path(), summary_path).c_str());
  } else {
    std::printf("%s\n", RunResultLine(fleet, s).c_str());
  }
}

}  // namespace formation
