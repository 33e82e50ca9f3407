// Eigenvalues of dense matrices from LAPACK (balancing, Hessenberg reduction, multishift QR with
// aggressive early deflation: dgebal/dgehrd/dhseqr, zgebal/zgehrd/zhseqr), eigenvalues only.
// Eigen's solvers are unblocked and several times slower at the sizes of large fleets (3000 x
// 3000 Hamiltonians of 500 drones).
#ifndef FORMATION_SRC_ANALYSIS_DENSE_EIGEN_H_
#define FORMATION_SRC_ANALYSIS_DENSE_EIGEN_H_

#include <Eigen/Core>

namespace formation {

// *info (when not null) gets LAPACK's info: 0 when the QR iteration converged; otherwise the
// result is NaN. Precondition (std::invalid_argument): square.
Eigen::VectorXcd DenseEigenvalues(const Eigen::MatrixXd& matrix, int* info = nullptr);
Eigen::VectorXcd DenseEigenvalues(const Eigen::MatrixXcd& matrix, int* info = nullptr);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_DENSE_EIGEN_H_
