#include "design/ipopt_design.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpJournalist.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include "analysis/blas_threads.h"

namespace formation {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kTrackViolation = 1e-6;

class DesignTnlp : public Ipopt::TNLP {
 public:
  DesignTnlp(const DesignNlp& nlp, const std::vector<double>& x0,
             const IpoptRunOptions& options, IpoptRunResult* result)
      : nlp_(nlp),
        x0_(x0),
        options_(options),
        deadline_(std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(options.max_seconds))),
        result_(result),
        g_(nlp.num_constraints()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac_g = nlp_.jacobian_nonzeros();
    nnz_h_lag = nlp_.hessian_nonzeros();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::vector<double> lo, hi;
    nlp_.Bounds(&lo, &hi);
    std::copy(lo.begin(), lo.end(), x_l);
    std::copy(hi.begin(), hi.end(), x_u);
    std::fill(g_l, g_l + m, 0.0);
    std::fill(g_u, g_u + m, 0.0);
    (void)n;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    std::copy(x0_.begin(), x0_.begin() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = nlp_.Objective(x);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    nlp_.ObjectiveGradient(x, grad_f);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    nlp_.Constraints(x, g);
    double violation = 0.0;
    for (Index i = 0; i < m; ++i) {
      if (!std::isfinite(g[i])) return false;
      violation = std::max(violation, std::abs(g[i]));
    }
    if (violation <= kTrackViolation && x[4] > best_) {
      best_ = x[4];
      result_->best_feasible_x.assign(x, x + n);
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {
      nlp_.JacobianStructure(i_row, j_col);
    } else {
      nlp_.JacobianValues(x, values);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {
      nlp_.HessianStructure(i_row, j_col);
    } else {
      nlp_.HessianValues(x, obj_factor, lambda, values);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_->x.assign(x, x + n);
    nlp_.Constraints(x, g_.data());
    double violation = 0.0;
    for (Index i = 0; i < m; ++i) violation = std::max(violation, std::abs(g_[i]));
    result_->max_violation = violation;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number, Number,
                             Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_->iterations = iter;
    if (std::chrono::steady_clock::now() >= deadline_) {
      result_->timed_out = true;
      return false;
    }
    // Stall: the objective (-x[4]) has moved by less than stall_relative over the window, and a
    // near-feasible point at least as good (to 1e-4) has been seen.
    objectives_.push_back(obj_value);
    const int window = options_.stall_iterations;
    if (window > 0 && static_cast<int>(objectives_.size()) > window) {
      const auto first = objectives_.end() - window - 1;
      const auto [lo, hi] = std::minmax_element(first, objectives_.end());
      const double scale = std::max(std::abs(obj_value), 1e-12);
      if (*hi - *lo <= options_.stall_relative * scale && best_ >= -obj_value - 1e-4 * scale) {
        result_->stalled = true;
        return false;
      }
    }
    return true;
  }

 private:
  const DesignNlp& nlp_;
  const std::vector<double>& x0_;
  const IpoptRunOptions& options_;
  std::vector<double> objectives_;  // after each iteration
  std::chrono::steady_clock::time_point deadline_;
  IpoptRunResult* result_;
  std::vector<double> g_;
  double best_ = -1e300;
};

}  // namespace

std::string IpoptStatusName(int status_code) {
  switch (status_code) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Status_" + std::to_string(status_code);
}

IpoptRunResult RunIpopt(const DesignNlp& nlp, const std::vector<double>& x0,
                        const IpoptRunOptions& options) {
  IpoptRunResult result;
  const auto start = std::chrono::steady_clock::now();
  PinBlasThreads();  // MUMPS calls the system BLAS
  if (static_cast<int>(x0.size()) != nlp.num_variables()) {
    throw std::invalid_argument("RunIpopt: x0 has the wrong size");
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
  // Silent: no console output, no banner. Verbose: Ipopt's iteration log on stderr (stdout stays
  // for the command's own output, e.g. JSON).
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");
  o->SetIntegerValue("max_iter", std::max(0, options.max_iterations));
  o->SetNumericValue("max_cpu_time", std::max(1e-3, 2.0 * options.max_seconds));
  o->SetNumericValue("tol", options.tolerance);
  o->SetNumericValue("constr_viol_tol", 1e-8);
  o->SetNumericValue("acceptable_tol", 1e-5);
  o->SetIntegerValue("acceptable_iter", 10);
  o->SetStringValue("mu_strategy", "adaptive");
  // The filter's cap on the constraint violation (theta_max_fact * max(1, theta(x0)), 1e4 by
  // default). The start is feasible; letting the iterates leave the factorised LMIs far behind
  // (violations ~1e-2) led them where the factors are nearly singular and the multipliers blew
  // up (dual infeasibility 1e8 and more). 1e-2 kept every pentagon run on track; 1e-3 stalls.
  o->SetNumericValue("theta_max_fact", 1e-2);
  o->SetStringValue("linear_solver", "mumps");
  // MUMPS's default workspace (1000 % of its estimate) is zeroed on every factorisation: a third
  // of the run time for the pentagon. It grows the workspace itself when 100 % is short.
  o->SetIntegerValue("mumps_mem_percent", 100);
  o->SetStringValue("hessian_approximation", options.exact_hessian ? "exact" : "limited-memory");
  // No options file from the working directory: every option is set here.
  Ipopt::ApplicationReturnStatus status = app->Initialize("");
  if (status == Ipopt::Solve_Succeeded && !options.extra_options.empty()) {
    std::istringstream extra(options.extra_options);
    status = app->Initialize(extra);
  }
  if (status == Ipopt::Solve_Succeeded && options.verbose) {
    Ipopt::SmartPtr<Ipopt::StreamJournal> journal =
        new Ipopt::StreamJournal("formation_stderr", Ipopt::J_ITERSUMMARY);
    journal->SetOutputStream(&std::cerr);
    app->Jnlst()->AddJournal(Ipopt::GetRawPtr(journal));
  }
  if (status == Ipopt::Solve_Succeeded) {
    Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new DesignTnlp(nlp, x0, options, &result);
    status = app->OptimizeTNLP(tnlp);
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
      result.iterations = stats->IterationCount();
    }
  }
  result.status_code = static_cast<int>(status);
  result.status = IpoptStatusName(result.status_code);
  result.succeeded =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace formation
