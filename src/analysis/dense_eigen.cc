#include "analysis/dense_eigen.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

extern "C" {
// LAPACK (Fortran calling convention, hidden character lengths last).
void dgebal_(const char* job, const int* n, double* a, const int* lda, int* ilo, int* ihi,
             double* scale, int* info, size_t job_len);
void dgehrd_(const int* n, const int* ilo, const int* ihi, double* a, const int* lda, double* tau,
             double* work, const int* lwork, int* info);
void dhseqr_(const char* job, const char* compz, const int* n, const int* ilo, const int* ihi,
             double* h, const int* ldh, double* wr, double* wi, double* z, const int* ldz,
             double* work, const int* lwork, int* info, size_t job_len, size_t compz_len);
void zgebal_(const char* job, const int* n, std::complex<double>* a, const int* lda, int* ilo,
             int* ihi, double* scale, int* info, size_t job_len);
void zgehrd_(const int* n, const int* ilo, const int* ihi, std::complex<double>* a, const int* lda,
             std::complex<double>* tau, std::complex<double>* work, const int* lwork, int* info);
void zhseqr_(const char* job, const char* compz, const int* n, const int* ilo, const int* ihi,
             std::complex<double>* h, const int* ldh, std::complex<double>* w,
             std::complex<double>* z, const int* ldz, std::complex<double>* work, const int* lwork,
             int* info, size_t job_len, size_t compz_len);
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv,
             int* info);
void zgesv_(const int* n, const int* nrhs, std::complex<double>* a, const int* lda, int* ipiv,
            std::complex<double>* b, const int* ldb, int* info);
void zgesdd_(const char* jobz, const int* m, const int* n, std::complex<double>* a, const int* lda,
             double* s, std::complex<double>* u, const int* ldu, std::complex<double>* vt,
             const int* ldvt, std::complex<double>* work, const int* lwork, double* rwork,
             int* iwork, int* info, size_t jobz_len);
}

namespace formation {

using Complex = std::complex<double>;

Eigen::VectorXcd DenseEigenvalues(const Eigen::MatrixXd& matrix, int* info) {
  if (matrix.rows() != matrix.cols()) throw std::invalid_argument("DenseEigenvalues: not square");
  const int n = static_cast<int>(matrix.rows());
  Eigen::VectorXcd out(n);
  if (n == 0) {
    if (info != nullptr) *info = 0;
    return out;
  }
  Eigen::MatrixXd a = matrix;
  int ilo = 1, ihi = n, status = 0;
  std::vector<double> scale(n), tau(std::max(1, n - 1)), wr(n), wi(n);
  dgebal_("B", &n, a.data(), &n, &ilo, &ihi, scale.data(), &status, 1);
  double query = 0.0;
  int lwork = -1;
  if (status == 0) dgehrd_(&n, &ilo, &ihi, a.data(), &n, tau.data(), &query, &lwork, &status);
  std::vector<double> work(std::max<size_t>(n, static_cast<size_t>(query)));
  lwork = static_cast<int>(work.size());
  if (status == 0) dgehrd_(&n, &ilo, &ihi, a.data(), &n, tau.data(), work.data(), &lwork, &status);
  double z = 0.0;
  const int ldz = 1;
  if (status == 0) {
    lwork = -1;
    dhseqr_("E", "N", &n, &ilo, &ihi, a.data(), &n, wr.data(), wi.data(), &z, &ldz, &query, &lwork,
            &status, 1, 1);
  }
  if (status == 0) {
    work.resize(std::max<size_t>(work.size(), static_cast<size_t>(query)));
    lwork = static_cast<int>(work.size());
    dhseqr_("E", "N", &n, &ilo, &ihi, a.data(), &n, wr.data(), wi.data(), &z, &ldz, work.data(),
            &lwork, &status, 1, 1);
  }
  for (int i = 0; i < n; ++i) out(i) = Complex(wr[i], wi[i]);
  if (info != nullptr) *info = status;
  if (status != 0) out.setConstant(Complex(std::nan(""), std::nan("")));
  return out;
}

Eigen::VectorXcd DenseEigenvalues(const Eigen::MatrixXcd& matrix, int* info) {
  if (matrix.rows() != matrix.cols()) throw std::invalid_argument("DenseEigenvalues: not square");
  const int n = static_cast<int>(matrix.rows());
  Eigen::VectorXcd out(n);
  if (n == 0) {
    if (info != nullptr) *info = 0;
    return out;
  }
  Eigen::MatrixXcd a = matrix;
  int ilo = 1, ihi = n, status = 0;
  std::vector<double> scale(n);
  std::vector<Complex> tau(std::max(1, n - 1));
  zgebal_("B", &n, a.data(), &n, &ilo, &ihi, scale.data(), &status, 1);
  Complex query = 0.0;
  int lwork = -1;
  if (status == 0) zgehrd_(&n, &ilo, &ihi, a.data(), &n, tau.data(), &query, &lwork, &status);
  std::vector<Complex> work(std::max<size_t>(n, static_cast<size_t>(query.real())));
  lwork = static_cast<int>(work.size());
  if (status == 0) zgehrd_(&n, &ilo, &ihi, a.data(), &n, tau.data(), work.data(), &lwork, &status);
  Complex z = 0.0;
  const int ldz = 1;
  if (status == 0) {
    lwork = -1;
    zhseqr_("E", "N", &n, &ilo, &ihi, a.data(), &n, out.data(), &z, &ldz, &query, &lwork, &status,
            1, 1);
  }
  if (status == 0) {
    work.resize(std::max<size_t>(work.size(), static_cast<size_t>(query.real())));
    lwork = static_cast<int>(work.size());
    zhseqr_("E", "N", &n, &ilo, &ihi, a.data(), &n, out.data(), &z, &ldz, work.data(), &lwork,
            &status, 1, 1);
  }
  if (info != nullptr) *info = status;
  if (status != 0) out.setConstant(Complex(std::nan(""), std::nan("")));
  return out;
}

Eigen::MatrixXcd DenseSolve(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b, int* info) {
  if (a.rows() != a.cols() || b.rows() != a.rows()) {
    throw std::invalid_argument("DenseSolve: A square, B with as many rows");
  }
  const int n = static_cast<int>(a.rows()), nrhs = static_cast<int>(b.cols());
  Eigen::MatrixXcd lu = a, x = b;
  int status = 0;
  if (n > 0 && nrhs > 0) {
    std::vector<int> pivots(n);
    zgesv_(&n, &nrhs, lu.data(), &n, pivots.data(), x.data(), &n, &status);
  }
  if (info != nullptr) *info = status;
  if (status != 0) x.setConstant(Complex(std::nan(""), std::nan("")));
  return x;
}

Complex DenseLogDeterminant(const Eigen::MatrixXcd& a) {
  if (a.rows() != a.cols()) throw std::invalid_argument("DenseLogDeterminant: not square");
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXcd lu = a;
  std::vector<int> pivots(std::max(1, n));
  int status = 0;
  if (n > 0) zgetrf_(&n, &n, lu.data(), &n, pivots.data(), &status);
  if (status != 0) return Complex(std::nan(""), std::nan(""));
  Complex sum = 0.0;
  bool odd = false;
  for (int i = 0; i < n; ++i) {
    sum += std::log(lu(i, i));
    odd ^= pivots[i] != i + 1;  // each row interchange flips the sign
  }
  return odd ? sum + Complex(0.0, std::acos(-1.0)) : sum;
}

double LargestSingularValue(const Eigen::MatrixXcd& matrix) {
  const int m = static_cast<int>(matrix.rows()), n = static_cast<int>(matrix.cols());
  if (m == 0 || n == 0) return 0.0;
  Eigen::MatrixXcd a = matrix;
  const int k = std::min(m, n);
  std::vector<double> s(k), rwork(7 * k);
  std::vector<int> iwork(8 * k);
  Complex dummy = 0.0, query = 0.0;
  const int one = 1;
  int lwork = -1, status = 0;
  zgesdd_("N", &m, &n, a.data(), &m, s.data(), &dummy, &one, &dummy, &one, &query, &lwork,
          rwork.data(), iwork.data(), &status, 1);
  if (status != 0) return std::nan("");
  std::vector<Complex> work(std::max<size_t>(1, static_cast<size_t>(query.real())));
  lwork = static_cast<int>(work.size());
  zgesdd_("N", &m, &n, a.data(), &m, s.data(), &dummy, &one, &dummy, &one, work.data(), &lwork,
          rwork.data(), iwork.data(), &status, 1);
  return status == 0 ? s[0] : std::nan("");
}

double LargestSingularTriplet(const Eigen::MatrixXcd& matrix, Eigen::VectorXcd* u,
                              Eigen::VectorXcd* v) {
  const int m = static_cast<int>(matrix.rows()), n = static_cast<int>(matrix.cols());
  if (m == 0 || n == 0) return 0.0;
  Eigen::MatrixXcd a = matrix;
  const int k = std::min(m, n);
  std::vector<double> s(k), rwork(static_cast<size_t>(k) * std::max(5 * k + 7, 2 * std::max(m, n) + 2 * k + 1));
  std::vector<int> iwork(8 * k);
  Eigen::MatrixXcd left(m, k), right_h(k, n);
  Complex query = 0.0;
  int lwork = -1, status = 0;
  zgesdd_("S", &m, &n, a.data(), &m, s.data(), left.data(), &m, right_h.data(), &k, &query,
          &lwork, rwork.data(), iwork.data(), &status, 1);
  if (status != 0) return std::nan("");
  std::vector<Complex> work(std::max<size_t>(1, static_cast<size_t>(query.real())));
  lwork = static_cast<int>(work.size());
  zgesdd_("S", &m, &n, a.data(), &m, s.data(), left.data(), &m, right_h.data(), &k, work.data(),
          &lwork, rwork.data(), iwork.data(), &status, 1);
  if (status != 0) return std::nan("");
  *u = left.col(0);
  *v = right_h.row(0).adjoint();
  return s[0];
}

}  // namespace formation
