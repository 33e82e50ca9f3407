// One BLAS thread in every process that solves an SDP (CSDP) or an NLP (Ipopt's MUMPS).
//
// The system BLAS/LAPACK is whatever libblas.so.3 / liblapack.so.3 select (scripts/setup.sh
// picks Debian's OpenBLAS, single-threaded flavour). A multi-threaded OpenBLAS splits products
// by its thread count, which depends on the machine, so the last digits of a certificate could
// change from one machine to the next; one thread makes them a function of the inputs (and of
// the CPU kernel OpenBLAS selects). The call is looked up at run time: with another BLAS it is a
// no-op.
#ifndef FORMATION_SRC_ANALYSIS_BLAS_THREADS_H_
#define FORMATION_SRC_ANALYSIS_BLAS_THREADS_H_

#include <string>

namespace formation {

// openblas_set_num_threads(1) if the process's BLAS is OpenBLAS; returns whether it is. Also run
// once before main() by every executable that links sdp.cc or ipopt_design.cc.
bool PinBlasThreads();

// openblas_get_num_threads(), or 0 when the BLAS is not OpenBLAS.
int BlasThreads();

// openblas_get_corename(): the CPU kernel OpenBLAS picked (or OPENBLAS_CORETYPE forced), e.g.
// "Haswell"; "" when the BLAS is not OpenBLAS.
std::string BlasCore();

// The file the process's dgemm_ comes from, symlinks resolved (benchmarks print it); "" if none.
std::string BlasLibrary();

}  // namespace formation

#endif  // FORMATION_SRC_ANALYSIS_BLAS_THREADS_H_
