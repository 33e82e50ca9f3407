// Eigenvalues of dense matrices from LAPACK (balancing, Hessenberg reduction, multishift QR with
// aggressive early deflation: dgebal/dgehrd/dhseqr, zgebal/zgehrd/zhseqr), eigenvalues only; and
// the complex kernels of frequency responses (zgesv, zgesdd). Eigen's solvers
// are unblocked (and its complex products not vectorised for AVX here) and several times slower at
// the sizes of large fleets (3000 x 3000 Hamiltonians, 500 x 500 responses of 500 drones).
#ifndef FORMATION_SRC_ANALYSIS_DENSE_EIGEN_H_
#define FORMATION_SRC_ANALYSIS_DENSE_EIGEN_H_

#include <Eigen/Core>
#include <complex>

namespace formation {

// *info (when not null) gets LAPACK's info: 0 when the QR iteration converged; otherwise the
// result is NaN. Precondition (std::invalid_argument): square.
Eigen::VectorXcd DenseEigenvalues(const Eigen::MatrixXd& matrix, int* info = nullptr);
Eigen::VectorXcd DenseEigenvalues(const Eigen::MatrixXcd& matrix, int* info = nullptr);

// A^{-1} B by LU with partial pivoting (zgesv). Preconditions (std::invalid_argument): A square,
// B with as many rows. A singular: the result is NaN (*info, when not null, gets LAPACK's info).
Eigen::MatrixXcd DenseSolve(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b,
                            int* info = nullptr);

// log det A (imaginary part: the phase, up to 2 pi) from zgetrf; NaN if A is singular.
// Precondition (std::invalid_argument): square.
std::complex<double> DenseLogDeterminant(const Eigen::MatrixXcd& a);

// sigma_max(M) (zgesdd, singular values only); NaN if LAPACK fails, 0 for an empty M.
double LargestSingularValue(const Eigen::MatrixXcd& matrix);

// sigma_max(M) with its left and right singular vectors u, v (M v = sigma u; zgesdd, thin
// vectors); NaN if LAPACK fails (u, v untouched), 0 for an empty M.
double LargestSingularTriplet(const Eigen::MatrixXcd& matrix, Eigen::VectorXcd* u,
                              Eigen::VectorXcd* v);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_DENSE_EIGEN_H_
