// Theorem 2 of lmi.h solved jointly for several modes with ONE Lyapunov-Krasovskii functional: a
// certificate for arbitrary switching among the modes under any delay tau(t) in [0, T].
//
// System. Modes (A_m, B_m), m = 1..M, all of one state dimension n, and the switched delay system
//
//    x'(t) = A_s(t) x(t) + B_s(t) x(t - tau(t)),    0 <= tau(t) <= T,
//
// for ANY switching signal s(t) in {1..M} (piecewise constant, no dwell time: switches may come
// arbitrarily fast) and any delay law in [0, T] (no bound on tau'). The mode active at time t
// acts on the delayed state: a drone that changes its neighbour set at t reads its NEW
// neighbours' states of t - tau(t).
//
// Conditions (Theorem 2, Jensen, with the scaling R = T Rt of lmi.h). With w = [x; x(t - tau)],
// e1 = [I 0], e2 = [0 I] and F_m = [A_m B_m]:
//
//    Omega_m(P, Rt) = He(e1' P F_m) + T^2 F_m' Rt F_m - (e1 - e2)' Rt (e1 - e2),
//
// and the SDP, with the SAME P and Rt in every mode (trace normalisation as in lmi.h):
//
//    maximise t   s.t.   Omega_m(P, Rt) <= -t I  (m = 1..M),   P, Rt >= t I,   tr P + tr Rt = 1.
//
// The LMIs are homogeneous in (P, Rt), so the joint problem is Theorem2Omega's variables with the
// block-diagonal omega = diag(Omega_1, .., Omega_M), wrapped by BuildMarginSdp; its omega block
// is then handed to CSDP as M blocks of size 2n (the same SDP, with CSDP's block structure).
// One mode is exactly SolveDelayLmi(kTheorem2): the same SDP, the same verdict.
//
// What a certificate guarantees. V(x_t) = x(t)' P x(t) + int_{-T}^0 int_{t+th}^t x'(s)' R x'(s)
// ds dth does not depend on the mode, and is continuous in t across switches (x is continuous,
// x' enters only under an integral). Along mode m, Jensen's inequality gives
// V' <= w' Omega_m w <= -t |w|^2 < 0 (w != 0), whichever mode is active, so V decreases along
// every solution of the switched system: uniform asymptotic stability for every
// switching signal, with any dwell time, and every delay tau(t) in [0, T] (the same argument as
// for one mode, lmi.h; P, R checked > 0 and each Omega_m < 0 by dense Eigen before it says so).
// By a Schur complement (Rt > 0) Omega_m < 0 iff
//    [ He(e1' P F_m) - (e1-e2)' Rt (e1-e2)    T F_m' Rt ]
//    [ T Rt F_m                                -Rt       ]  < 0,
// which is affine in F_m: the same P, R also certify every convex combination of the modes, also
// time-varying (e.g. links whose weights vary in [0, 1] between listed link sets, since the
// consensus B is affine in the Laplacian).
//
// What it does not guarantee: modes outside the convex hull of those listed (with independently
// switching links, every combination that can occur must be listed); one delay per link (the
// loop has one tau(t)); switches that jump the state; anything about the nonlinear flight or
// packets (docs/analysis.md). Not certified is not instability: a common functional of this
// form may not exist although every switching is stable, and the joint T_max is at most the
// smallest of the modes' own Theorem 2 T_max.
//
// Fleets. The consensus modes are ReducedConsensusSystem (delay_system.h), as AnalyzeFleet uses:
// the full loop is never certified (its translation mode). The reduced coordinates
// z = [xt_i - xt_1 (i >= 2); v; a] do not depend on the graph, only on its size, so a common
// functional in z is a common functional of the formation errors of every topology.
#ifndef FORMATION_SRC_ANALYSIS_SWITCHING_LMI_H_
#define FORMATION_SRC_ANALYSIS_SWITCHING_LMI_H_

#include <span>
#include <string>
#include <vector>

#include "analysis/delay_system.h"
#include "analysis/lmi.h"
#include "analysis/sdp.h"
#include "analysis/tmax.h"
#include "fleet/gains.h"
#include "fleet/graph.h"

namespace formation {

enum class SwitchingLmiStatus {
  kCertified,     // every mode's Omega_m < 0 with the shared P, R > 0, margin > kMarginTolerance
  kNotCertified,  // the returned iterate fails the check (solver done, or infeasible)
  kSolverFailed,  // not certified and CSDP failed (SdpStatus::kFailed)
};
std::string ToString(SwitchingLmiStatus status);

struct SwitchingLmiResult {
  SwitchingLmiStatus status = SwitchingLmiStatus::kNotCertified;
  double t = 0.0;  // delay bound T
  SdpStatus sdp_status = SdpStatus::kFailed;
  double margin = 0.0;             // the solver's t of the returned iterate
  double normalized_margin = 0.0;  // Eigen's: the minimum of mode_checks' normalized_margin
  LyapunovMatrices matrices;       // the shared P and R = T Rt (Q empty)
  std::vector<CertificateCheck> mode_checks;  // CheckCertificate(mode m, kTheorem2) of matrices
  std::string reason;                         // why not certified ("mode 1: ...")
  double seconds = 0.0;
  bool certified() const { return status == SwitchingLmiStatus::kCertified; }
};

// The joint homogeneous LMI: variables P, Rt (handles 0, 1) and omega = diag(Omega_1..Omega_M)
// of size 2 n M. Preconditions as SolveSwitchingLmi's, T >= 0.
HomogeneousLmi SwitchingTheorem2Omega(std::span<const DelaySystem> modes, double t);

// Solves the joint SDP at delay bound t and checks the iterate per mode with dense Eigen. As
// SolveDelayLmi, CSDP is stopped early once an iterate passes the full check (options.stop_early
// is replaced). Preconditions (std::invalid_argument): at least one mode; every mode's A, B
// square, of one size and finite; all modes of one state dimension (the message names the mode
// that differs); t > 0 finite.
SwitchingLmiResult SolveSwitchingLmi(std::span<const DelaySystem> modes, double t,
                                     const SdpOptions& options = {});

// ReducedConsensusSystem(topologies[m], gains) for every m. Preconditions
// (std::invalid_argument): at least one topology, all of one size (the message names the
// topology that differs), those of ReducedConsensusSystem.
std::vector<DelaySystem> SwitchingConsensusModes(std::span<const Topology> topologies,
                                                 const Gains& gains);

// SolveSwitchingLmi(SwitchingConsensusModes(topologies, gains), t, options).
SwitchingLmiResult SolveSwitchingConsensusLmi(std::span<const Topology> topologies,
                                              const Gains& gains, double t,
                                              const SdpOptions& options = {});

// The largest jointly certified T (SearchTmax of tmax.h on SolveSwitchingLmi): unstable_without_
// delay when some mode's A_m + B_m is not stable (no SDP solved). options.upper_bound_s may be
// any mode's exact delay margin (a common certificate certifies each mode). Preconditions:
// SolveSwitchingLmi's.
TmaxResult FindSwitchingTmax(std::span<const DelaySystem> modes, const TmaxOptions& options = {});

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_SWITCHING_LMI_H_
