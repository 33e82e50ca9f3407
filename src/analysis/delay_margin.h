// The exact delay margin of  x'(t) = A x(t) + B x(t - tau)  for a CONSTANT delay tau (every term
// of B delayed by the same tau), from the characteristic equation
//
//    det(s I - A - B e^{-s tau}) = 0.
//
// Preconditions: A + B Hurwitz (otherwise status unstable_without_delay, margin 0). The margin is
// the smallest tau > 0 at which a characteristic root reaches the imaginary axis, s = j omega;
// for smaller delays every root is in the open left half plane (the system is retarded, so
// roots enter from Re s = -inf as tau leaves 0, and can only reach the right half plane through
// the axis). s = 0 is a root for no tau (det(-A - B) != 0).
//
// Method (frequency sweep + refinement). For s = j omega and z = e^{-j omega tau} on the unit
// circle, det(j omega I - A - z B) = 0 iff mu = 1/z is an eigenvalue of
// M(omega) = (j omega I - A)^{-1} B with |mu| = 1; then tau = arg(mu) / omega (mod 2 pi / omega).
// |mu| <= |B| / (omega - |A|) < 1 beyond omega_max = |A| + |B|, so every crossing frequency lies
// in (0, omega_max]. The number of eigenvalues of M(omega) outside the unit circle is counted on
// a logarithmic grid over [omega_max 1e-6, omega_max]; each change of the count is located by
// bisection to machine precision (cells whose count changes by more than one, or whose
// eigenvalues come close to the circle without a change, are subdivided first). Each crossing
// root is polished by Newton's method on det(sI - A - B e^{-s tau}) (step -1 / tr(T^{-1} T'),
// T(s) = sI - A - B e^{-s tau}, T' = I + tau B e^{-s tau}), and its direction d Re s / d tau is
// measured. The smallest crossing delay is the margin.
//
// Independent check: the spectrum at a given tau from a pseudospectral (Chebyshev collocation)
// discretisation of the DDE's infinitesimal generator (Breda, Maset & Vermiglio, SIAM J. Sci.
// Comput. 27(2), 2005), the rightmost approximations refined by the same Newton iteration.
#ifndef FORMATION_SRC_ANALYSIS_DELAY_MARGIN_H_
#define FORMATION_SRC_ANALYSIS_DELAY_MARGIN_H_

#include <Eigen/Core>
#include <complex>
#include <limits>
#include <string>

#include "analysis/delay_system.h"
#include "fleet/gains.h"
#include "fleet/graph.h"

namespace formation {

enum class DelayMarginStatus { kFound, kStableForAllDelays, kUnstableWithoutDelay };
std::string ToString(DelayMarginStatus status);

struct DelayMarginOptions {
  int points_per_decade = 200;  // sweep grid density
  double decades = 6.0;         // sweep over [omega_max 10^-decades, omega_max]
  // Locate only the count changes that can hold the smallest delay (estimated from the cell's
  // eigenvalues, see delay_margin.cc): large fleets have hundreds of crossing frequencies, of
  // which only the first matters. crossing_frequencies then counts the located ones.
  bool prioritised = false;
};

struct DelayMarginResult {
  DelayMarginStatus status = DelayMarginStatus::kStableForAllDelays;
  double tau_s = std::numeric_limits<double>::infinity();  // margin (0 if unstable at tau=0)
  double omega_rad_s = 0.0;                                // crossing frequency at the margin
  double direction = 0.0;          // d Re s / d tau there (> 0: the root moves right)
  double spectral_abscissa = 0.0;  // max Re eig(A + B)
  int crossing_frequencies = 0;    // how many crossing frequencies the sweep found
};

// Preconditions: ValidateDelaySystem (InputError otherwise).
DelayMarginResult ExactDelayMargin(const DelaySystem& system,
                                   const DelayMarginOptions& options = {});

// Approximate characteristic roots at constant delay tau >= 0 (eig(A + B) for tau = 0): the
// eigenvalues of the pseudospectral discretisation with `nodes` + 1 Chebyshev nodes
// (n (nodes + 1) of them; the rightmost are spectrally accurate).
Eigen::VectorXcd PseudospectralRoots(const DelaySystem& system, double tau, int nodes);

// Newton's method on det(sI - A - B e^{-s tau}) from s0; *converged tells whether it met
// |step| <= 1e-13 (1 + |s|) within max_iterations.
std::complex<double> RefineRoot(const DelaySystem& system, double tau, std::complex<double> s0,
                                bool* converged = nullptr, int max_iterations = 50);

// The rightmost characteristic root at tau: pseudospectral approximations, the `candidates`
// rightmost refined by Newton.
std::complex<double> RightmostRoot(const DelaySystem& system, double tau, int nodes = 16,
                                   int candidates = 8);

// ---- The formation loop at scale: the n x n characteristic matrix ----
//
// For the formation loop (delay_system.h) the companion structure gives
//
//    det(sI - A - B e^{-s tau}) = det(s^3 I + e^{-s tau} Q(s)) = s det(sI - Ar - Br e^{-s tau}),
//    Q(s) = k3 s^2 I + s (k2 L + k4 H) + k1 L,
//
// so for s = j omega != 0 the roots of the reduced (3n - 1) loop are those of the n x n matrix,
// and the sweep runs on mu = eig(M(omega)), M(omega) = -Q(j omega) / (j omega)^3 (the nonzero
// eigenvalues of (j omega I - A)^{-1} B; LAPACK zhseqr), prioritised. The same argument bounds the
// sweep: |mu| <= (k3 w^2 + |k2 L + k4 H| w + k1 |L|) / w^3 < 1 above the positive root omega_max of
// w^3 = k3 w^2 + |k2 L + k4 H| w + k1 |L| (2-norms bounded by sqrt(|.|_1 |.|_inf)). The zero mode
// (s = 0, a root for every tau) is never on the sweep (omega > 0). Newton's method works on det of
// the n x n matrix (step -1 / tr(T^-1 T'), T' = 3 s^2 I + e^{-s tau} (Q'(s) - tau Q(s))).
// Cost: O(n^3) per frequency instead of O((3n)^3).
//
// Check at scale (VerifyConsensusMargin), replacing the O((17 n)^3) pseudospectral spectrum: the
// crossing root, refined by Newton at (1 -+ 1e-3) tau*, lies left of the axis below tau* and right
// of it above (so tau* is a genuine crossing, in the unstabilising direction: a root in the right
// half plane above tau*), and the argument principle along the imaginary axis counts no root of
// det T(s) / det(s^3 I + Q(s)) in the open right half plane at (1 - 1e-3) tau* (stable below),
// the phase tracked with steps that keep each change below pi / 8 (an independent count, not the
// sweep's).
DelayMarginResult ExactConsensusMargin(const Topology& topology, const Gains& gains,
                                       DelayMarginOptions options = {});

std::complex<double> RefineConsensusRoot(const Topology& topology, const Gains& gains, double tau,
                                         std::complex<double> s0, bool* converged = nullptr,
                                         int max_iterations = 50);

// The crossing root of a kFound margin followed from tau* to tau* (1 + 1e-3 direction), direction
// -1 or +1, by Newton in four steps of 2.5e-4 tau*: near the axis the roots of a 500-drone fleet
// lie about 0.02 rad/s apart, and Newton started from j omega* at the end point converges to a
// neighbour. *converged is false when a step did not converge.
std::complex<double> FollowConsensusRoot(const Topology& topology, const Gains& gains,
                                         const DelayMarginResult& margin, int direction,
                                         bool* converged);
// The same from `root`, the crossing root already refined at `tau` = tau* (so that both
// directions can start from one refinement).
std::complex<double> FollowConsensusRootFrom(const Topology& topology, const Gains& gains,
                                             double tau, std::complex<double> root, int direction,
                                             bool* converged);

// Roots of det(s^3 I + e^{-s tau} Q(s)) in Re s > 0, by the argument principle (see above);
// -1 when the phase could not be tracked (a root on the axis or too many steps).
int ConsensusRightHalfPlaneRoots(const Topology& topology, const Gains& gains, double tau);

// The check above for a kFound margin (true when it holds).
bool VerifyConsensusMargin(const Topology& topology, const Gains& gains,
                           const DelayMarginResult& margin);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_DELAY_MARGIN_H_
