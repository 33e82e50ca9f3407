#include "analysis/blas_threads.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <strings.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "analysis/tmax.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

int ThreadsAsked(int n) {
  reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))(n);
  return BlasThreads();
}

bool MultiThreadedFlavour() {
  const auto parallel = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
  return parallel != nullptr && parallel() != 0;
}

// Debian's OpenBLAS is the system BLAS (scripts/setup.sh), and a process that solves SDPs runs
// it on one thread from before main(), whatever the flavour and the machine's cores.
TEST(BlasThreadsTest, OpenBlasRunsOnOneThreadFromTheStart) {
  ASSERT_NE(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"), nullptr)
      << "the system BLAS is not OpenBLAS: " << BlasLibrary()
      << " (update-alternatives --display libblas.so.3-x86_64-linux-gnu)";
  EXPECT_EQ(BlasThreads(), 1);  // nothing solved yet: pinned at start-up
  EXPECT_NE(BlasLibrary().find("openblas"), std::string::npos) << BlasLibrary();
  const TmaxResult result = FindTmax(testing::Benchmark(), DelayLmi::kTheorem2, 0.0);
  EXPECT_EQ(result.status, TmaxStatus::kCertified);
  EXPECT_EQ(BlasThreads(), 1);
}

// Twin: the count is read back from OpenBLAS, so a BLAS left on two threads is seen (by the
// multi-threaded flavour; the serial one has one thread whatever is asked), and pinned back.
TEST(BlasThreadsTest, AnotherThreadCountIsSeenAndPinnedBack) {
  ASSERT_NE(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"), nullptr);
  EXPECT_EQ(ThreadsAsked(2), MultiThreadedFlavour() ? 2 : 1);
  EXPECT_TRUE(PinBlasThreads());
  EXPECT_EQ(BlasThreads(), 1);
}

// The kernel variants of tests/CMakeLists.txt (label blas) set OPENBLAS_CORETYPE: OpenBLAS must
// run that kernel, for OpenBLAS silently falls back to the CPU's own on a name it does not know
// (the variant blas_unknown_kernel_is_seen shows this test fails then).
TEST(BlasThreadsTest, RunsTheKernelThatOpenBlasCoreTypeForces) {
  const std::string core = BlasCore();
  ASSERT_FALSE(core.empty()) << "the system BLAS is not OpenBLAS: " << BlasLibrary();
  const char* forced = std::getenv("OPENBLAS_CORETYPE");
  if (forced == nullptr || *forced == '\0') {
    std::printf("OpenBLAS kernel: %s (the CPU's default)\n", core.c_str());
    return;
  }
  std::printf("OpenBLAS kernel: %s (OPENBLAS_CORETYPE=%s)\n", core.c_str(), forced);
  EXPECT_EQ(strcasecmp(core.c_str(), forced), 0)
      << "OPENBLAS_CORETYPE=" << forced << " runs " << core;
}

}  // namespace
}  // namespace formation
