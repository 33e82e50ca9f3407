#include "analysis/blas_threads.h"

#include <dlfcn.h>

#include <cstdlib>

namespace formation {
namespace {

template <typename F>
F Lookup(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_DEFAULT, name));
}

// Before main(), hence before the first BLAS call of any thread.
[[maybe_unused]] const bool kPinnedAtStart = PinBlasThreads();

}  // namespace

bool PinBlasThreads() {
  static const auto set = Lookup<void (*)(int)>("openblas_set_num_threads");
  if (set == nullptr) return false;
  set(1);
  return true;
}

std::string BlasLibrary() {
  Dl_info info;
  void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
  if (dgemm == nullptr || dladdr(dgemm, &info) == 0 || info.dli_fname == nullptr) return "";
  // The alternatives' symlinks resolved: which BLAS it really is.
  char* real = realpath(info.dli_fname, nullptr);
  const std::string path = real != nullptr ? real : info.dli_fname;
  std::free(real);
  return path;
}

std::string BlasCore() {
  static const auto get = Lookup<const char* (*)()>("openblas_get_corename");
  const char* core = get == nullptr ? nullptr : get();
  return core == nullptr ? "" : core;
}

int BlasThreads() {
  static const auto get = Lookup<int (*)()>("openblas_get_num_threads");
  return get == nullptr ? 0 : get();
}

}  // namespace formation
