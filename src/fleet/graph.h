// The communication network's topology: who hears whom, and who knows the target velocity.
//
// Drones are indexed 0..n-1 in the order the model lists them. neighbours[i] is N_i, the set of
// drones whose (delayed) state drone i receives: an edge j -> i of the paper's directed graph.
// The in-neighbour Laplacian is L = D - A with a_ij = 1 for j in N_i and l_ii = |N_i|, so
// L 1 = 0 and (L xi)_i = sum_{j in N_i} (xi_i - xi_j).
#ifndef FORMATION_SRC_FLEET_GRAPH_H_
#define FORMATION_SRC_FLEET_GRAPH_H_

#include <Eigen/Core>
#include <vector>

namespace formation {

struct Topology {
  std::vector<std::vector<int>> neighbours;  // N_i, by drone index
  std::vector<bool> informed;                // h_i = 1: drone i knows xi*
  int size() const { return static_cast<int>(neighbours.size()); }
};

// L (n x n). Precondition: every index in neighbours is in [0, n), no self-loops.
Eigen::MatrixXd InNeighbourLaplacian(const Topology& topology);

// H = diag(h_1..h_n).
Eigen::MatrixXd InformedMatrix(const Topology& topology);

// Drones from which no informed drone's information can flow (no directed path from an
// informed drone to them). Empty when every drone is reachable.
std::vector<int> UnreachableFromInformed(const Topology& topology);

}  // namespace formation

#endif  // FORMATION_SRC_FLEET_GRAPH_H_
