// FORMATION_DEMAND(condition, values...): a precondition or invariant check that stays armed in
// every build (Release and RelWithDebInfo define NDEBUG, which silences assert()), like Drake's
// DRAKE_DEMAND.
//
// A failed check throws formation::DemandError (a std::logic_error, so the CLI reports it as an
// internal error, exit 1) instead of aborting: the Python binding turns it into an exception,
// atomic writes roll back, and tests can see it with EXPECT_THROW. Its message names the
// condition, the file and line, and the values listed after the condition:
//   FORMATION_DEMAND(k >= 0 && k < published_, k, published_);
//   -> "FORMATION_DEMAND failed: k >= 0 && k < published_ at src/network.cc:132 [k, published_ =
//      -1, 5]"
// The values are only evaluated when the check fails; pass plain expressions (each is printed
// with operator<<).
#ifndef FORMATION_SRC_BASE_DEMAND_H_
#define FORMATION_SRC_BASE_DEMAND_H_

#include <sstream>
#include <stdexcept>
#include <string>

namespace formation {

// A broken precondition or invariant inside the library: a bug, never bad user input.
class DemandError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {

[[noreturn]] void ThrowDemandError(const char* condition, const char* file, int line,
                                   const char* names, const std::string& values);

template <typename... Values>
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line, const char* names,
                               const Values&... values) {
  std::ostringstream text;
  [[maybe_unused]] const char* separator = "";
  ((text << separator << values, separator = ", "), ...);
  ThrowDemandError(condition, file, line, names, text.str());
}

}  // namespace internal
}  // namespace formation

#define FORMATION_DEMAND(condition, ...)                                            \
  do {                                                                              \
    if (!(condition)) [[unlikely]] {                                                \
      ::formation::internal::DemandFailed(#condition, __FILE__, __LINE__,           \
                                          #__VA_ARGS__ __VA_OPT__(, ) __VA_ARGS__); \
    }                                                                               \
  } while (false)

#endif  // FORMATION_SRC_BASE_DEMAND_H_
