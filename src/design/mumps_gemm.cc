#include "design/mumps_gemm.h"

#include <Eigen/Core>

namespace {

using Stride = Eigen::OuterStride<>;
using ConstMatrix = Eigen::Map<const Eigen::MatrixXd, 0, Stride>;
using Matrix = Eigen::Map<Eigen::MatrixXd, 0, Stride>;

bool Transposed(const char* trans) {
  return *trans == 'T' || *trans == 't' || *trans == 'C' || *trans == 'c';
}

}  // namespace

extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc) {
  const int rows = *m, cols = *n, inner = *k;
  if (rows <= 0 || cols <= 0) return;
  Matrix out(c, rows, cols, Stride(*ldc));
  if (*beta == 0.0) {
    out.setZero();
  } else if (*beta != 1.0) {
    out *= *beta;
  }
  if (inner <= 0 || *alpha == 0.0) return;
  const bool ta = Transposed(transa), tb = Transposed(transb);
  const ConstMatrix x(a, ta ? inner : rows, ta ? rows : inner, Stride(*lda));
  const ConstMatrix y(b, tb ? cols : inner, tb ? inner : cols, Stride(*ldb));
  const double s = *alpha;
  if (!ta && !tb) {
    out.noalias() += s * x * y;
  } else if (ta && !tb) {
    out.noalias() += s * x.transpose() * y;
  } else if (!ta && tb) {
    out.noalias() += s * x * y.transpose();
  } else {
    out.noalias() += s * x.transpose() * y.transpose();
  }
}

namespace formation {

bool MumpsGemmLinked() { return true; }

}  // namespace formation
