// Eigen's own dense decompositions behind plain functions, compiled in one file. Each template
// (JacobiSVD, EigenSolver, ComplexEigenSolver, SelfAdjointEigenSolver) costs 13 to 23 s of compile
// time per file that instantiates it under the sanitizers, and several analysis files did.
// The results are Eigen's, bit for bit: only where the code is compiled changes.
#ifndef FORMATION_SRC_ANALYSIS_EIGEN_SOLVERS_H_
#define FORMATION_SRC_ANALYSIS_EIGEN_SOLVERS_H_

#include <Eigen/Core>

namespace formation {

// Eigenvalues of a square matrix (Eigen::EigenSolver / ComplexEigenSolver, no vectors).
Eigen::VectorXcd EigenEigenvalues(const Eigen::MatrixXd& a);
Eigen::VectorXcd EigenEigenvalues(const Eigen::MatrixXcd& a);

// Eigenvalues (ascending) of a symmetric matrix, from its lower triangle
// (Eigen::SelfAdjointEigenSolver); *vectors (when not null) gets the orthonormal eigenvectors.
Eigen::VectorXd SymmetricEigenvalues(const Eigen::MatrixXd& a, Eigen::MatrixXd* vectors = nullptr);

// Singular values (descending) by one-sided Jacobi (Eigen::JacobiSVD, column-pivoting QR first).
Eigen::VectorXd JacobiSingularValues(const Eigen::MatrixXd& m);
Eigen::VectorXd JacobiSingularValues(const Eigen::MatrixXcd& m);

// sigma_max(M) with its left and right singular vectors (JacobiSVD, thin U and V).
double JacobiTopSingularTriplet(const Eigen::MatrixXcd& m, Eigen::VectorXcd* u,
                                Eigen::VectorXcd* v);

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_EIGEN_SOLVERS_H_
