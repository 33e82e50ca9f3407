// Reference delay systems and the pentagon graph, shared by the analysis tests and
// bench/analysis_bench.cc.
#ifndef FORMATION_TESTS_SUPPORT_DELAY_SYSTEMS_H_
#define FORMATION_TESTS_SUPPORT_DELAY_SYSTEMS_H_

#include <Eigen/Core>

#include "analysis/delay_system.h"
#include "fleet/graph.h"

namespace formation::testing {

// The classic benchmark x' = A x + B x(t - tau) (exact constant-delay margin 6.1726).
inline DelaySystem Benchmark() {
  DelaySystem system;
  system.A = (Eigen::MatrixXd(2, 2) << -2, 0, 0, -0.9).finished();
  system.B = (Eigen::MatrixXd(2, 2) << -1, 0, -1, -1).finished();
  return system;
}

// The paper's graph, zero-based: N = {{1}, {2,4}, {3}, {0}, {2}}, informed {1, 4}.
inline Topology Pentagon() {
  return Topology{{{1}, {2, 4}, {3}, {0}, {2}}, {false, true, false, false, true}};
}

}  // namespace formation::testing

#endif  // FORMATION_TESTS_SUPPORT_DELAY_SYSTEMS_H_
