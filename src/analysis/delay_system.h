// Linear delay systems  eps'(t) = A eps(t) + B eps(t - tau(t))  and the formation closed loop.
//
// Closed loop (one axis; x and y decouple). State eps = [xt_1..xt_n, xt'_1..xt'_n, xt''_1..xt''_n]
// (3n), xt_i the formation error of drone i (paper, "error states"). With L the in-neighbour
// Laplacian and H = diag(h_i) (graph.h):
//
//        [ 0  I  0 ]        [    0          0         0    ]
//    A = [ 0  0  I ],   B = [    0          0         0    ]
//        [ 0  0  0 ]        [ -k1 L   -(k2 L + k4 H)  -k3 I ]
//
// These are the STABILISING signs. The paper prints "-k2 L + k4 H" and "+k3 I": positive feedback
// on the own velocity and acceleration; with its gains (2, 2, 2.5, 4) the delay-free A + B then
// has an eigenvalue at +3.11.
//
// Reduction. L 1 = 0, so A [1;0;0] = B [1;0;0] = 0: a common translation of all drones is an
// equilibrium for every delay, det(sI - A - B e^{-s tau}) has the root s = 0 for every tau, and
// the full-state LMIs are infeasible for every T (V' = d 1'Q1 >= 0 along that mode). Stability of
// the formation means stability of the disagreement system: positions relative to drone 1,
// delta_i = xt_i - xt_1 (i = 2..n), and all velocity and acceleration errors, z = [delta; v; a]
// of dimension 3n - 1. With E = [-1 | I_{n-1}] (delta = E xt) and S = [0; I_{n-1}] one has
// L = L S E (because L 1 = 0), so with Tr = diag(E, I, I):
//
//          [ 0  E  0 ]          [    0          0         0    ]
//    Ar =  [ 0  0  I ],   Br =  [    0          0         0    ],   Tr A = Ar Tr,  Tr B = Br Tr,
//          [ 0  0  0 ]          [ -k1 L S  -(k2 L + k4 H)  -k3 I ]
//
// exactly: z = Tr eps obeys z' = Ar z + Br z(t - tau), and det(sI - A - B e^{-s tau}) =
// s det(sI - Ar - Br e^{-s tau}). Any other choice of basis for the quotient (e.g. deviations
// from the mean) is Ar, Br under a change of coordinates z -> M z; the LMIs of lmi.h are
// invariant under it (P -> M'PM, Q -> M'QM, R -> M'RM), so T_max does not depend on the choice.
#ifndef FORMATION_SRC_ANALYSIS_DELAY_SYSTEM_H_
#define FORMATION_SRC_ANALYSIS_DELAY_SYSTEM_H_

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "fleet/gains.h"
#include "fleet/graph.h"

namespace formation {

// eps'(t) = A eps(t) + B eps(t - tau(t)); A and B square, same size, finite.
struct DelaySystem {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;
  int size() const { return static_cast<int>(A.rows()); }
};

// The full 3n closed loop above. Preconditions (std::invalid_argument): n >= 1, informed has n
// entries, every neighbour index in [0, n) and not i itself, gains finite.
DelaySystem FullConsensusSystem(const Topology& topology, const Gains& gains);

// The (3n - 1) disagreement system (Ar, Br) above; same preconditions, and n >= 2.
DelaySystem ReducedConsensusSystem(const Topology& topology, const Gains& gains);

// max Re eig(A + B): the delay-free (tau = 0) spectral abscissa.
double SpectralAbscissa(const DelaySystem& system);

// Delay-free asymptotic stability: SpectralAbscissa < -1e-9 (1 + |A + B|_F). Eigenvalues within
// rounding of the imaginary axis (e.g. the structural zero of the full consensus loop, computed as
// +-1e-17) count as on it: unstable_without_delay.
bool StableWithoutDelay(const DelaySystem& system);

// Throws InputError "<source>: ..." unless A, B are non-empty, square, of one size and finite.
void ValidateDelaySystem(const DelaySystem& system, const std::string& source);

// {"A": [[...], ...], "B": [[...], ...]}: row-major arrays of numbers. Throws InputError naming
// `source` (a file name), the field and what was expected: missing key, not an array of rows,
// ragged or empty rows, non-numbers, non-finite entries, non-square A, B of another size.
// No reduction is applied to a generic system.
DelaySystem DelaySystemFromJson(const nlohmann::json& json, const std::string& source);

// Reads and parses `path` (InputError naming the file when it cannot be read or parsed).
DelaySystem LoadDelaySystemJson(const std::string& path);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_DELAY_SYSTEM_H_
