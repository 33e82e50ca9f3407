// Linear matrix inequalities in a decision vector y, and a small semidefinite-program front end
// to CSDP 6.2.
//
// An LMI block is an affine symmetric matrix function F(y) = F0 + sum_k y_k F_k (size N, stored
// sparse as its upper-triangle entries). The SDP solved is
//
//     minimise c'y   subject to   F_b(y) >= 0 (positive semidefinite) for every block b.
//
// It maps directly onto CSDP's dual form  min a'y  s.t.  sum_k y_k A_k - C = Z >= 0
// (a = c, A_k = F_k, C = -F0, block-diagonal Z). A 1x1 block, or a block declared diagonal, is a
// CSDP DIAG block (scalar inequalities).
//
// CSDP is used through its sdp() entry point with parameters set here (never param.csdp from
// the working directory) and printlevel 0 (no output on stdout). It is linked from a private
// copy of CSDP's archive whose user_exit() hook is ours (SdpOptions::stop_early); its BLAS/LAPACK
// is the system's, one thread (blas_threads.h). Every call is serialised by a
// process-wide mutex: CSDP keeps static state and is not documented thread-safe. All CSDP memory
// is freed before returning. The problem is validated first (CSDP calls exit() on bad input).
#ifndef FORMATION_SRC_ANALYSIS_SDP_H_
#define FORMATION_SRC_ANALYSIS_SDP_H_

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace formation {

// One symmetric-matrix coefficient entry: `value` at (row, col) and (col, row), row <= col,
// multiplying y_var (var == kConstant for F0).
struct LmiEntry {
  static constexpr int kConstant = -1;
  int var;
  int row;
  int col;
  double value;
};

class AffineSymmetricMatrix {
 public:
  // size x size symmetric; `diagonal`: only diagonal entries allowed (a CSDP DIAG block).
  explicit AffineSymmetricMatrix(int size, bool diagonal = false);

  int size() const { return size_; }
  bool diagonal() const { return diagonal_; }

  // Adds `value` to the symmetric element {row, col} (both (row, col) and (col, row)) of F_var;
  // var = LmiEntry::kConstant for F0. Entries accumulate; zeros are skipped.
  void Add(int var, int row, int col, double value);
  void AddConstant(int row, int col, double value) { Add(LmiEntry::kConstant, row, col, value); }

  // Adds value * I to F_var.
  void AddIdentity(int var, double value);

  // Entries sorted by (var, col, row) with duplicates merged; constant entries first.
  const std::vector<LmiEntry>& entries() const;

  // F(y) as a dense matrix (y.size() must exceed every var used).
  Eigen::MatrixXd Evaluate(const Eigen::VectorXd& y) const;

  // Largest var index used, or -1.
  int MaxVar() const;

 private:
  int size_;
  bool diagonal_;
  mutable std::vector<LmiEntry> entries_;
  mutable bool merged_ = true;
};

struct SdpProblem {
  int num_vars = 0;
  std::vector<AffineSymmetricMatrix> blocks;  // F_b(y) >= 0
  Eigen::VectorXd objective;                  // minimise objective' y
};

enum class SdpStatus {
  kSolved,           // CSDP 0: optimal to the requested tolerances
  kReducedAccuracy,  // CSDP 3: solved, but not to full accuracy
  kInfeasible,       // CSDP 2: no y satisfies the LMIs (certificate found)
  kUnbounded,        // CSDP 1: objective unbounded below
  kFailed,           // CSDP 4..10: iteration limit, stuck, singular, NaN, signal
  kStoppedEarly,     // SdpOptions::stop_early returned true on the returned iterate
};

std::string ToString(SdpStatus status);

struct SdpResult {
  SdpStatus status = SdpStatus::kFailed;
  int csdp_code = -1;      // sdp()'s return code
  Eigen::VectorXd y;       // CSDP's (best) dual iterate, even on failure
  double objective = 0.0;  // c'y
  double seconds = 0.0;    // wall time of the call, including set-up
};

// CSDP's interior-point parameters (its documented defaults, see the CSDP user's guide).
struct SdpOptions {
  double axtol = 1e-8;
  double atytol = 1e-8;
  double objtol = 1e-8;
  double pinftol = 1e8;
  double dinftol = 1e8;
  int maxiter = 100;
  double minstepfrac = 0.90;
  double maxstepfrac = 0.97;
  double minstepp = 1e-8;
  double minstepd = 1e-8;
  int usexzgap = 1;
  int tweakgap = 0;
  int affine = 0;
  double perturbobj = 1;
  int fastmode = 0;
  int printlevel = 0;  // CSDP's own progress output on stdout; keep 0 outside debugging
  // Called at the start of every interior-point iteration with CSDP's current (dual) iterate y;
  // returning true stops CSDP, and the result is kStoppedEarly with that y. (Used to stop as
  // soon as an iterate is already a checked certificate.) Must not call SolveSdp.
  std::function<bool(const Eigen::VectorXd& y)> stop_early;
};

// Solves the SDP. Preconditions (std::invalid_argument): num_vars >= 1, objective has num_vars
// entries, at least one block, every entry index in range, every variable appears in at least
// one block, all numbers finite, off-diagonal entries only in non-diagonal blocks.
SdpResult SolveSdp(const SdpProblem& problem, const SdpOptions& options = {});

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_SDP_H_
