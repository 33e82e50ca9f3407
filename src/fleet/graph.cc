#include "fleet/graph.h"

#include <deque>

namespace formation {

Eigen::MatrixXd InNeighbourLaplacian(const Topology& topology) {
  const int n = topology.size();
  Eigen::MatrixXd laplacian = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j : topology.neighbours[i]) {
      laplacian(i, i) += 1.0;
      laplacian(i, j) -= 1.0;
    }
  }
  return laplacian;
}

Eigen::MatrixXd InformedMatrix(const Topology& topology) {
  const int n = topology.size();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) h(i, i) = topology.informed[i] ? 1.0 : 0.0;
  return h;
}

std::vector<int> UnreachableFromInformed(const Topology& topology) {
  const int n = topology.size();
  // Information flows j -> i when j is in N_i; walk those edges forward from the informed set.
  std::vector<std::vector<int>> hears_me(n);
  for (int i = 0; i < n; ++i) {
    for (int j : topology.neighbours[i]) hears_me[j].push_back(i);
  }
  std::vector<bool> reached(n, false);
  std::deque<int> frontier;
  for (int i = 0; i < n; ++i) {
    if (topology.informed[i]) {
      reached[i] = true;
      frontier.push_back(i);
    }
  }
  while (!frontier.empty()) {
    const int j = frontier.front();
    frontier.pop_front();
    for (int i : hears_me[j]) {
      if (!reached[i]) {
        reached[i] = true;
        frontier.push_back(i);
      }
    }
  }
  std::vector<int> cut_off;
  for (int i = 0; i < n; ++i) {
    if (!reached[i]) cut_off.push_back(i);
  }
  return cut_off;
}

}  // namespace formation
