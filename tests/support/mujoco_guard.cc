#include "support/mujoco_guard.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace formation::testing {
namespace {

std::atomic<bool> expecting{false};
std::atomic<int> expected_count{0};

void FailOnWarning(const char* message) {
  if (expecting) {
    ++expected_count;
    return;
  }
  ADD_FAILURE() << "MuJoCo warning: " << message;
}

// MuJoCo must not continue after an error: fail the test and unwind out of MuJoCo.
void FailOnError(const char* message) {
  ADD_FAILURE() << "MuJoCo error: " << message;
  throw std::runtime_error(std::string("MuJoCo error: ") + message);
}

class MujocoGuard : public ::testing::Environment {
 public:
  void SetUp() override {
    mju_user_warning = &FailOnWarning;
    mju_user_error = &FailOnError;
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    mju_user_error = nullptr;
  }
};

// Registered before main() runs the tests; gtest owns the environment.
[[maybe_unused]] ::testing::Environment* const guard =
    ::testing::AddGlobalTestEnvironment(new MujocoGuard);

}  // namespace

ExpectMujocoWarnings::ExpectMujocoWarnings() {
  expected_count = 0;
  expecting = true;
}
ExpectMujocoWarnings::~ExpectMujocoWarnings() { expecting = false; }
int ExpectMujocoWarnings::count() const { return expected_count; }

}  // namespace formation::testing
