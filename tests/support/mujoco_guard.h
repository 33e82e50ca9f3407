// Every test binary links tests/mujoco_guard.cc (formation_add_test): a MuJoCo warning or error
// on any thread fails the running test, like MujocoErrorTestGuard in MuJoCo's test/fixture.h.
// A test that provokes warnings on purpose holds an ExpectMujocoWarnings while it does.
#ifndef FORMATION_TESTS_SUPPORT_MUJOCO_GUARD_H_
#define FORMATION_TESTS_SUPPORT_MUJOCO_GUARD_H_

namespace formation::testing {

// While alive, MuJoCo warnings are counted instead of failing the test. Not nestable.
class ExpectMujocoWarnings {
 public:
  ExpectMujocoWarnings();
  ~ExpectMujocoWarnings();
  ExpectMujocoWarnings(const ExpectMujocoWarnings&) = delete;
  ExpectMujocoWarnings& operator=(const ExpectMujocoWarnings&) = delete;
  int count() const;  // warnings seen since construction
};

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUPPORT_MUJOCO_GUARD_H_
