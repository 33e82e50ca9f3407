#include "analysis/eigen_solvers.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace formation {

Eigen::VectorXcd EigenEigenvalues(const Eigen::MatrixXd& a) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, /*computeEigenvectors=*/false).eigenvalues();
}

Eigen::VectorXcd EigenEigenvalues(const Eigen::MatrixXcd& a) {
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(a, /*computeEigenvectors=*/false)
      .eigenvalues();
}

Eigen::VectorXd SymmetricEigenvalues(const Eigen::MatrixXd& a, Eigen::MatrixXd* vectors) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
      a, vectors != nullptr ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
  if (vectors != nullptr) *vectors = eig.eigenvectors();
  return eig.eigenvalues();
}

Eigen::VectorXd JacobiSingularValues(const Eigen::MatrixXd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
}

Eigen::VectorXd JacobiSingularValues(const Eigen::MatrixXcd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues();
}

double JacobiTopSingularTriplet(const Eigen::MatrixXcd& m, Eigen::VectorXcd* u,
                                Eigen::VectorXcd* v) {
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  *u = svd.matrixU().col(0);
  *v = svd.matrixV().col(0);
  return svd.singularValues()(0);
}

}  // namespace formation
