// Slot assignment: which drone flies to which slot, so that the drones travel least.
//
// Given points a_1..a_n (where the drones are) and b_1..b_n (the slots), find the permutation
// sigma minimising  sum_j |a_sigma(j) - b_j|^2  (the linear assignment problem, solved exactly by
// the Hungarian algorithm of dlib, O(n^3)). Expanding the square, the sum is
// sum |a|^2 + sum |b|^2 - 2 sum_j a_sigma(j) . b_j, so the optimum ignores a common translation of
// either set: assigning a scatter to a formation's offsets (centroid 0) needs no guess of where
// the formation will be. For synchronised straight paths this assignment is also the one whose
// paths do not cross (Turpin, Michael and Kumar, "CAPT: Concurrent assignment and planning of
// trajectories for multiple robots", IJRR 2014), which is why the generator uses it for starts
// (docs/safety.md).
#ifndef FORMATION_SRC_FLEET_SLOT_ASSIGNMENT_H_
#define FORMATION_SRC_FLEET_SLOT_ASSIGNMENT_H_

#include <Eigen/Core>
#include <vector>

namespace formation {

// sigma: result[j] is the index into `from` assigned to slot `to[j]`. Preconditions: the same
// number of points in each, every coordinate finite. Deterministic. The costs are rounded to
// integers for dlib at a resolution of 1e-12 of the largest squared distance, so a returned
// assignment's cost is within n * 1e-12 of that largest term of the optimum.
std::vector<int> MinSquaredDistanceAssignment(const std::vector<Eigen::Vector2d>& from,
                                              const std::vector<Eigen::Vector2d>& to);

// sum_j |from[sigma[j]] - to[j]|^2.
double AssignmentCost(const std::vector<Eigen::Vector2d>& from,
                      const std::vector<Eigen::Vector2d>& to, const std::vector<int>& sigma);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_SLOT_ASSIGNMENT_H_
