// The report of `formation design`, JSON and text: the one place both are written.
#ifndef FORMATION_SRC_DESIGN_DESIGN_REPORT_H_
#define FORMATION_SRC_DESIGN_DESIGN_REPORT_H_

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "design/gain_design.h"

namespace formation {

// What was designed for, and where the result went.
struct DesignSubject {
  std::string model;          // the fleet file
  std::string fleet_name;     // <mujoco model="...">
  std::string written_model;  // the copy with the designed gains ("" when none was written)
};

// {"status", "gains", "theorem1_tmax_s", "spectral_abscissa", "decay_rate", "exact_margin_s",
//  "ipopt_status", "stop_reason", "iterations", "total_iterations", "ipopt_seconds", "wall_s",
//  "d", "min_decay", "gain_bounds", "best_start", "message", "starts": [...]}. Numbers in s and
//  1/s; exact_margin_s is null when the loop is stable for every constant delay.
nlohmann::json ToJson(const GainDesignResult& result, const GainDesignOptions& options);

// ToJson(result, options) with "model" and, when a copy was written, "written_model".
nlohmann::json ToJson(const GainDesignResult& result, const GainDesignOptions& options,
                      const DesignSubject& subject);

// The human-readable summary: status, certified figures, Ipopt, one row per start, the copy
// written.
void PrintReport(const GainDesignResult& result, const GainDesignOptions& options,
                 const DesignSubject& subject, std::ostream& out);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_DESIGN_REPORT_H_
