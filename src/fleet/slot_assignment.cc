#include "fleet/slot_assignment.h"

#include <dlib/matrix.h>
#include <dlib/optimization/max_cost_assignment.h>

#include <algorithm>
#include <cmath>

#include "base/demand.h"

namespace formation {

std::vector<int> MinSquaredDistanceAssignment(const std::vector<Eigen::Vector2d>& from,
                                              const std::vector<Eigen::Vector2d>& to) {
  const long n = static_cast<long>(from.size());
  FORMATION_DEMAND(to.size() == from.size(), from.size(), to.size());
  if (n == 0) return {};
  for (const auto* points : {&from, &to}) {
    for (const Eigen::Vector2d& p : *points) FORMATION_DEMAND(p.allFinite(), p.x(), p.y());
  }
  double largest = 0;
  for (const auto& a : from) {
    for (const auto& b : to) largest = std::max(largest, (a - b).squaredNorm());
  }
  // dlib maximises integer costs; a row of n costs of at most 1e12 sums well inside a long.
  const double scale = largest > 0 ? 1e12 / largest : 0;
  dlib::matrix<long> cost(n, n);  // rows: slots, columns: drones
  for (long j = 0; j < n; ++j) {
    for (long i = 0; i < n; ++i) cost(j, i) = -std::lround((from[i] - to[j]).squaredNorm() * scale);
  }
  const std::vector<long> assignment = dlib::max_cost_assignment(cost);
  return std::vector<int>(assignment.begin(), assignment.end());
}

double AssignmentCost(const std::vector<Eigen::Vector2d>& from,
                      const std::vector<Eigen::Vector2d>& to, const std::vector<int>& sigma) {
  double sum = 0;
  for (size_t j = 0; j < to.size(); ++j) sum += (from[sigma[j]] - to[j]).squaredNorm();
  return sum;
}

}  // namespace formation
