#include "flight/proximity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace formation {
namespace {

constexpr std::int64_t kBias = std::int64_t{1} << 31;  // cell indices are kept in 32 bits

}  // namespace

std::uint64_t ProximityGrid::Key(std::int64_t column, std::int64_t row) {
  return (static_cast<std::uint64_t>(column + kBias) << 32) |
         static_cast<std::uint64_t>((row + kBias) & 0xffffffff);
}

std::uint64_t ProximityGrid::Key(const Eigen::Vector2d& p) const {
  const auto clamp = [](double x) {
    return static_cast<std::int64_t>(std::clamp(std::floor(x), -2.0e9, 2.0e9));
  };
  return Key(clamp(p.x() / cell_), clamp(p.y() / cell_));
}

void ProximityGrid::Build(std::span<const Eigen::Vector2d> points, double cell) {
  if (!(cell > 0) || !std::isfinite(cell)) throw std::invalid_argument("ProximityGrid: cell");
  const bool reuse = cell == cell_ && order_.size() == points.size();
  cell_ = cell;
  points_ = points;
  const int n = static_cast<int>(points.size());
  keys_.resize(n);
  for (int i = 0; i < n; ++i) keys_[i] = Key(points[i]);
  const auto less = [this](int a, int b) {
    return keys_[a] != keys_[b] ? keys_[a] < keys_[b] : a < b;
  };
  if (reuse) {
    for (int i = 1; i < n; ++i) {  // insertion sort: the previous order is almost right
      const int x = order_[i];
      int j = i;
      for (; j > 0 && less(x, order_[j - 1]); --j) order_[j] = order_[j - 1];
      order_[j] = x;
    }
  } else {
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), less);
  }
  cells_.clear();
  starts_.clear();
  for (int s = 0; s < n; ++s) {
    if (s == 0 || keys_[order_[s]] != cells_.back()) {
      cells_.push_back(keys_[order_[s]]);
      starts_.push_back(s);
    }
  }
  starts_.push_back(n);
}

std::pair<int, int> ProximityGrid::Cell(std::uint64_t key) const {
  const auto it = std::lower_bound(cells_.begin(), cells_.end(), key);
  if (it == cells_.end() || *it != key) return {0, 0};
  const auto c = it - cells_.begin();
  return {starts_[c], starts_[c + 1]};
}

void ProximityGrid::ForEachPair(double radius,
                                const std::function<void(int, int, double)>& f) const {
  if (radius > cell_) throw std::invalid_argument("ProximityGrid::ForEachPair: radius > cell");
  const double r2 = radius * radius;
  auto visit = [&](int a, int b) {
    const double d2 = (points_[a] - points_[b]).squaredNorm();
    if (d2 < r2) f(std::min(a, b), std::max(a, b), d2);
  };
  // Each pair once: a cell with itself, then with the four cells after it in (column, row) order
  // among its eight neighbours.
  constexpr std::int64_t kAfter[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
  for (size_t c = 0; c < cells_.size(); ++c) {
    const std::int64_t column = static_cast<std::int64_t>(cells_[c] >> 32) - kBias;
    const std::int64_t row = static_cast<std::int64_t>(cells_[c] & 0xffffffff) - kBias;
    for (int s = starts_[c]; s < starts_[c + 1]; ++s) {
      for (int t = s + 1; t < starts_[c + 1]; ++t) visit(order_[s], order_[t]);
    }
    for (const auto& offset : kAfter) {
      const auto [begin, end] = Cell(Key(column + offset[0], row + offset[1]));
      for (int s = starts_[c]; s < starts_[c + 1]; ++s) {
        for (int t = begin; t < end; ++t) visit(order_[s], order_[t]);
      }
    }
  }
}

void ProximityGrid::ForEachNear(const Eigen::Vector2d& q, double radius,
                                const std::function<void(int, double)>& f) const {
  if (radius > cell_) throw std::invalid_argument("ProximityGrid::ForEachNear: radius > cell");
  const double r2 = radius * radius;
  const std::uint64_t key = Key(q);
  const std::int64_t column = static_cast<std::int64_t>(key >> 32) - kBias;
  const std::int64_t row = static_cast<std::int64_t>(key & 0xffffffff) - kBias;
  for (std::int64_t dc = -1; dc <= 1; ++dc) {
    for (std::int64_t dr = -1; dr <= 1; ++dr) {
      const auto [begin, end] = Cell(Key(column + dc, row + dr));
      for (int s = begin; s < end; ++s) {
        const double d2 = (points_[order_[s]] - q).squaredNorm();
        if (d2 < r2) f(order_[s], d2);
      }
    }
  }
}

}  // namespace formation
