// Which drones are near which, in O(n) per step for a fleet spread over the plane: a uniform
// grid of square cells, each point compared only with the points of the cells around its own.
// Used by the separation monitor (every pair closer than a radius) and the safety filter (every
// drone a range sensor sees). Deterministic: cells in the order of their (column, row), points
// in index order inside a cell, so the same positions give the same calls in the same order.
#ifndef FORMATION_SRC_FLIGHT_PROXIMITY_H_
#define FORMATION_SRC_FLIGHT_PROXIMITY_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace formation {

class ProximityGrid {
 public:
  // Sorts `points` into cells of side `cell` > 0. From one step to the next the points barely
  // move, so the previous order is kept and insertion-sorted: O(n) when few points change cell.
  void Build(std::span<const Eigen::Vector2d> points, double cell);
  double cell() const { return cell_; }

  // f(i, j, distance^2) for every pair i < j (indices into the points) closer than `radius`.
  // Precondition: radius <= cell.
  void ForEachPair(double radius, const std::function<void(int, int, double)>& f) const;
  // f(j, distance^2) for every point j closer than `radius` to q. Precondition: radius <= cell.
  void ForEachNear(const Eigen::Vector2d& q, double radius,
                   const std::function<void(int, double)>& f) const;

 private:
  std::uint64_t Key(const Eigen::Vector2d& p) const;
  static std::uint64_t Key(std::int64_t column, std::int64_t row);
  // The range [begin, end) of sorted_ in cell `key`, empty if none.
  std::pair<int, int> Cell(std::uint64_t key) const;

  double cell_ = 0;
  std::span<const Eigen::Vector2d> points_;
  std::vector<int> order_;            // point indices, sorted by (key, index)
  std::vector<std::uint64_t> keys_;   // keys_[i]: point i's cell
  std::vector<std::uint64_t> cells_;  // distinct keys, ascending
  std::vector<int> starts_;           // cells_[c] holds order_[starts_[c] .. starts_[c + 1])
};

}  // namespace formation

#endif  // FORMATION_SRC_FLIGHT_PROXIMITY_H_
