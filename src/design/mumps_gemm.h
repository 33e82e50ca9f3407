// A faster dgemm_ for MUMPS, Ipopt's linear solver.
//
// Debian links MUMPS against the reference BLAS; with it, dgemm_ (the Schur-complement updates
// of MUMPS's frontal LDL' factorisation) took ~60 % of a pentagon design's CPU time. This file
// defines the Fortran symbol dgemm_ with Eigen's blocked GEMM and exports it from every
// executable that links formation_design (see CMakeLists.txt), so the dynamic linker binds
// MUMPS's (and LAPACK's) dgemm_ calls to it ahead of libblas. Same semantics as the reference
// routine (TRANSA/TRANSB N/T/C, any leading dimensions, BETA = 0 ignores C's contents); only
// the arithmetic order differs. Nothing else in the project calls the system BLAS (CSDP uses
// its private, renamed copy, analysis/CMakeLists.txt).
#ifndef FORMATION_SRC_DESIGN_MUMPS_GEMM_H_
#define FORMATION_SRC_DESIGN_MUMPS_GEMM_H_

extern "C" {
// The reference BLAS interface (column-major; Fortran's hidden string lengths are ignored).
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
}

namespace formation {

// Referenced by RunIpopt so that the archive member (and its dgemm_) is always linked in.
bool MumpsGemmLinked();

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_MUMPS_GEMM_H_
