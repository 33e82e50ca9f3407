// The rate-free small-gain delay certificate: a delay bound T that holds for EVERY delay law
// 0 <= tau(t) <= T (any variation, no bound on tau'), from an H-infinity norm.
//
// Loop. The delay system x' = A x + B x(t - tau(t)) (delay_system.h) with the delayed term
// factored as B = E K (E: the columns of I selecting the rows of B that are not identically 0,
// K: those rows; for the formation loop E = [0; 0; I] and K = [-k1 L, -(k2 L + k4 H), -k3 I],
// the protocol's n channels). With A_cl = A + B (the delay-free loop) and
//
//    B x(t - tau) = B x(t) - E Delta(K x'),   Delta(v)(t) = integral_{t - tau(t)}^{t} v(s) ds,
//
// the loop is x' = A_cl x - E w, v = K x', w = Delta(v): the delay-free loop in feedback with the
// operator Delta, through the m x m transfer matrix (m = rows of K)
//
//    G(s) = -K s (sI - A_cl)^{-1} E = D + C (sI - A_cl)^{-1} E,   D = -K E,  C = -K A_cl
//
// (s (sI - A_cl)^{-1} = I + A_cl (sI - A_cl)^{-1}). For the formation loop, per axis, with
// Q(s) = k3 s^2 I + s (k2 L + k4 H) + k1 L: G(s) = s Q(s) (s^3 I + Q(s))^{-1} (plus sign; the
// n x n evaluation used on frequency grids, ConsensusFrequencyResponse).
//
// Gain of Delta. By Cauchy-Schwarz, |Delta(v)(t)|^2 <= tau(t) int_{t-tau(t)}^t |v|^2 <= T
// int_{t-T}^t |v(s)|^2 ds, and integrating over t (each s is counted on an interval of length
// T) gives ||Delta v||_2 <= T ||v||_2 for every measurable 0 <= tau(t) <= T. Delta acts on each
// channel alike, so W Delta W^{-1} = Delta for every constant invertible W. Small gain: if
// A_cl is Hurwitz and
//
//    T ||W G W^{-1}||_inf < 1,   X = W'W > 0 constant (the scaling),                      (SG)
//
// the loop is stable for every such delay (L2-stable; with the initial function as an input
// that decays, asymptotically stable). ||W G W^{-1}||_inf < gamma iff G(jw)* X G(jw) < gamma^2 X
// for every w: the scaling only moves the bound towards its best over constant X.
//
// Consensus zero mode. For the formation loop A_cl [1; 0; 0] = 0 (a common translation is an
// equilibrium), so A_cl is not Hurwitz, yet C [1; 0; 0] = -K A_cl [1; 0; 0] = 0: the mode is
// unobservable and G has no pole at s = 0. The realisation used is the one of the disagreement
// system (Ar, Br) of delay_system.h (ReducedConsensusSystem): Tr A = Ar Tr, Tr B = Br Tr, and
// Br = E Kr with K = Kr Tr, so G(s) = -Kr s (sI - Ar - Br)^{-1} E exactly, with Ar + Br Hurwitz
// when the formation is delay-free stable (3n - 1 states).
//
// Guaranteed test (Boyd, Balakrishnan & Kabamba, Math. Control Signals Systems 2, 1989). For A
// Hurwitz and gamma > sigma_max(D), ||G||_inf < gamma iff the Hamiltonian (R = gamma^2 I - D'D)
//
//    H(gamma) = [ A + E R^-1 D'C            E R^-1 E'             ]
//               [ -C'(I + D R^-1 D')C       -(A + E R^-1 D'C)'     ]
//
// has no eigenvalue on the imaginary axis; its imaginary eigenvalues j w are exactly the w at
// which gamma is a singular value of G(jw). Eigenvalues from LAPACK (dgehrd + dhseqr, 2(3n-1)
// square for the formation). HinfNormBelow says "below" only when every eigenvalue has
// |Re| > kAxisTolerance (|lambda| + |H|_1 1e-3) AND sigma_max(G(j Im lambda)) < gamma at every
// eigenvalue with |Re| < 1e-3 |lambda| (a witness search around the axis); otherwise the largest
// sigma_max found is returned as a witness (a lower bound on the norm).
//
// Norm (Bruinsma & Steinbuch, Systems & Control Letters 14, 1990). A lower bound gamma_lb from a
// logarithmic frequency grid (refined by golden-section search around its highest local maxima);
// then repeat: test gamma = (1 + tolerance) gamma_lb; if below, ||G||_inf lies in
// [gamma_lb, gamma] and gamma is the certified upper bound; else the imaginary eigenvalues of
// H(gamma) bracket frequencies where sigma_max >= gamma: gamma_lb = max sigma_max at their
// midpoints (and the witnesses), and again. The certified T = 1 / gamma: never from the grid.
//
// Scaling X (on the grid's frequencies, re-verified by the guaranteed test above):
//  - full symmetric X (m <= options.full_scaling_max_channels): the generalised-eigenvalue
//    problem min gamma s.t. G_k* X G_k <= gamma^2 X on the grid, by bisection on gamma with a
//    CSDP margin SDP (maximise t: gamma^2 X - G_k* X G_k >= t I (real 2m embedding of each
//    Hermitian block), X >= t I, tr X = 1);
//  - diagonal X = diag(e^{2 d}) otherwise: log sigma_max(e^D G e^-D) is convex in d; the
//    soft-max over the grid of it is minimised by BFGS, with the gradient of each term
//    |u_i|^2 - |v_i|^2 (u, v the top singular vectors, from power iteration), on the grid
//    frequencies where the unscaled gain is at least 30 % of its peak (the 60 highest at most);
//    each smoothing level stops when ten iterations gain less than 0.01 %;
//  - none: X = I.
// The grid optimum is only a candidate: the bound reported is the guaranteed norm of the scaled
// system, and the unscaled (X = I) bound is certified too; the larger certified T is reported.
#ifndef FORMATION_SRC_ANALYSIS_SMALL_GAIN_H_
#define FORMATION_SRC_ANALYSIS_SMALL_GAIN_H_

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/delay_system.h"
#include "fleet/gains.h"
#include "fleet/graph.h"

namespace formation {

// G(s) = D + C (sI - A)^{-1} B: the state-space realisation of a transfer matrix.
struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
  int states() const { return static_cast<int>(A.rows()); }
  int channels() const { return static_cast<int>(D.rows()); }
};

// The small-gain loop G of `system` (the header's B = E K factoring; A = A_cl). Preconditions:
// ValidateDelaySystem (InputError), B not zero (std::invalid_argument).
StateSpace SmallGainLoop(const DelaySystem& system);

// G(j omega) of a realisation (one complex LU of size states()).
Eigen::MatrixXcd FrequencyResponse(const StateSpace& g, double omega);

// G(j omega) = s Q(s) (s^3 I + Q(s))^{-1}, s = j omega > 0, of the formation loop (n x n; equal
// to FrequencyResponse of SmallGainLoop(ReducedConsensusSystem(...))).
Eigen::MatrixXcd ConsensusFrequencyResponse(const Topology& topology, const Gains& gains,
                                            double omega);

// Relative distance from the imaginary axis below which an eigenvalue of H(gamma) counts as on
// it (see the header comment).
inline constexpr double kAxisTolerance = 1e-8;

enum class HinfTestStatus { kBelow, kNotBelow, kSolverFailed };
std::string ToString(HinfTestStatus status);

struct HinfTest {
  HinfTestStatus status = HinfTestStatus::kSolverFailed;
  double gamma = 0.0;
  // kNotBelow: frequencies where H(gamma) has (near-)imaginary eigenvalues, and the largest
  // sigma_max(G(j w)) measured at them (>= gamma means a proven witness; 0 if none measured).
  std::vector<double> axis_frequencies;
  double witness_gain = 0.0;
  double witness_frequency = 0.0;
  double min_axis_distance = 0.0;  // min |Re lambda| / (|lambda| + |H|_1 1e-3) over eig H
};

// sigma_max(G(j omega)) for omega > 0 (any evaluator: realisation or n x n formula).
using GainResponse = std::function<Eigen::MatrixXcd(double omega)>;

// The guaranteed test ||G||_inf < gamma (gamma > 0). Precondition, not checked here: A Hurwitz
// (the callers below check it). `response` evaluates G(j omega) for the witness search (default:
// FrequencyResponse(g, .)).
HinfTest HinfNormBelow(const StateSpace& g, double gamma, const GainResponse& response = nullptr);

struct HinfNormOptions {
  double tolerance = 1e-4;     // certified upper bound <= (1 + tolerance) lower bound
  int points_per_decade = 30;  // the starting grid
  int max_iterations = 12;     // Hamiltonian tests
  // Give up (kAbove) once the measured lower bound reaches this: the norm is at least that.
  double stop_above = std::numeric_limits<double>::infinity();
};

enum class HinfNormStatus { kConverged, kSolverFailed, kAbove };

struct HinfNormResult {
  HinfNormStatus status = HinfNormStatus::kSolverFailed;
  double lower = 0.0;  // a measured sigma_max(G(j w)) (at peak_frequency)
  double upper = std::numeric_limits<double>::infinity();  // certified by HinfNormBelow
  double peak_frequency = 0.0;
  int hamiltonian_tests = 0;
  int frequency_evaluations = 0;
};

// ||G||_inf of a stable realisation (Bruinsma-Steinbuch, see the header comment); `response`
// evaluates G(j omega) (default: FrequencyResponse(g, .)), e.g. faster for the formation loop.
// `grid` gives the starting frequencies (empty: automatic from the poles of g).
HinfNormResult HinfNorm(const StateSpace& g, const HinfNormOptions& options = {},
                        const GainResponse& response = nullptr,
                        const std::vector<double>& grid = {});

enum class SmallGainScaling { kAuto, kNone, kDiagonal, kFull };
std::string ToString(SmallGainScaling scaling);

struct SmallGainOptions {
  SmallGainScaling scaling = SmallGainScaling::kAuto;  // auto: full up to the limit, else diagonal
  int full_scaling_max_channels = 8;
  HinfNormOptions norm;
  int scaling_points_per_decade = 20;  // grid of the scaling search
  int diagonal_iterations = 60;        // BFGS iterations of the diagonal search
};

enum class SmallGainStatus { kCertified, kNotCertified, kSolverFailed, kUnstableWithoutDelay };
std::string ToString(SmallGainStatus status);

struct SmallGainResult {
  SmallGainStatus status = SmallGainStatus::kNotCertified;
  double t_max_s = 0.0;       // certified T of (SG) (0 unless certified)
  double unscaled_t_s = 0.0;  // certified T with X = I (0 unless certified)
  double gain_upper = std::numeric_limits<double>::infinity();  // certified ||W G W^-1||_inf
  double gain_lower = 0.0;      // measured sigma_max there: 1/gain_lower >= the (SG) optimum
  double peak_frequency = 0.0;  // rad/s
  SmallGainScaling scaling = SmallGainScaling::kNone;  // the one that gave t_max_s
  Eigen::MatrixXd x;  // the scaling X (m x m, normalised to tr X = m)
  int channels = 0, states = 0;
  int hamiltonian_tests = 0;
  double seconds = 0.0, scaling_seconds = 0.0, verify_seconds = 0.0;
  std::string reason;  // why not certified / failed
};

// The certificate for a generic delay system (G evaluated by its realisation).
// Preconditions: ValidateDelaySystem (InputError); B != 0 (std::invalid_argument).
SmallGainResult SmallGainTmax(const DelaySystem& system, const SmallGainOptions& options = {});

// The certificate for a given loop G (stable A; evaluated by its realisation), e.g. one whose
// channels carry independent delays (network_certificate.h: there only kNone or kDiagonal apply).
SmallGainResult SmallGainTmax(const StateSpace& g, const SmallGainOptions& options);

// The certificate for the formation loop (per axis) of `topology` with `gains`: the reduced
// realisation for the Hamiltonian, the n x n formula on grids. Fast for ring20 (~1 s).
// Preconditions: those of ReducedConsensusSystem (std::invalid_argument).
SmallGainResult SmallGainTmax(const Topology& topology, const Gains& gains,
                              const SmallGainOptions& options = {});

// The guaranteed re-check of (SG) for a given scaling X (m x m, symmetric positive definite) and
// delay bound t > 0: A Hurwitz and HinfNormBelow(W G W^-1, 1 / t). Returns true iff certified.
bool VerifySmallGain(const StateSpace& g, const Eigen::MatrixXd& x, double t,
                     HinfTest* test = nullptr);

// W G W^{-1} for X = W'W (W the upper Cholesky factor).
StateSpace ScaledLoop(const StateSpace& g, const Eigen::MatrixXd& x);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_SMALL_GAIN_H_
