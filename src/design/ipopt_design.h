// Ipopt on a DesignNlp (design_nlp.h): options, silence, wall-time limit, the returned iterate.
#ifndef FORMATION_SRC_DESIGN_IPOPT_DESIGN_H_
#define FORMATION_SRC_DESIGN_IPOPT_DESIGN_H_

#include <string>
#include <vector>

#include "design/design_nlp.h"

namespace formation {

struct IpoptRunOptions {
  int max_iterations = 500;
  double max_seconds = 60.0;  // wall clock; the run stops (User_Requested_Stop) when exceeded
  bool exact_hessian = true;  // else Ipopt's limited-memory quasi-Newton approximation
  double tolerance = 1e-7;    // Ipopt tol; constr_viol_tol is 1e-8
  bool verbose = false;  // Ipopt's iteration log on stderr; silent (print_level 0, sb) otherwise
  // Stop (User_Requested_Stop, `stalled`) once the objective has moved by less than
  // stall_relative * |objective| over the last stall_iterations iterations and a near-feasible
  // point within 1e-4 of it has been evaluated (best_feasible_x); 0 turns this off. Ipopt's last
  // digits do not matter: the design is re-certified.
  int stall_iterations = 0;
  double stall_relative = 1e-5;
  // Extra Ipopt options in ipopt.opt syntax ("name value" per line), applied last (experiments).
  std::string extra_options;
};

struct IpoptRunResult {
  std::string status;      // Ipopt's ApplicationReturnStatus, e.g. "Solve_Succeeded"
  int status_code = -199;  // its numeric value
  bool succeeded = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
  bool stalled = false;    // stopped by the stall rule
  bool timed_out = false;  // stopped by max_seconds
  int iterations = 0;
  double seconds = 0.0;
  std::vector<double> x;   // final iterate (empty if Ipopt never returned one)
  double max_violation = 0.0;  // max |c(x)| at x
  // The evaluated point with the largest x[4] (T or gamma) whose max |c| <= 1e-6, if any: the
  // fallback when Ipopt stops without converging.
  std::vector<double> best_feasible_x;
};

std::string IpoptStatusName(int status_code);

// Runs Ipopt from x0 (size num_variables). Never throws for solver failures (status says).
IpoptRunResult RunIpopt(const DesignNlp& nlp, const std::vector<double>& x0,
                        const IpoptRunOptions& options);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_IPOPT_DESIGN_H_
