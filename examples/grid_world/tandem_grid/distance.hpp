// SPDX-License-Identifier: MIT
#pragma once
/// \file Distance fields: 4-connected BFS distances to one target, on an Eigen array.
///
/// A field gives every free cell its number of moves to the target (or `unreachable`),
/// avoiding obstacles and, optionally, a mask of forbidden cells. It is the travel cost
/// the planner sees, the admissible heuristic of the space-time search, and the gradient
/// the paper's navigation follows (`downhill`). `DistanceCache` keeps one field per target.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "grid.hpp"

namespace tandem::grid {

class DistanceField {
 public:
  /// Distances in moves; row-major so that `data()[index(cell)]` is the cell's value.
  using Array = Eigen::Array<std::int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// The value of cells that cannot reach the target (and of obstacles).
  static constexpr std::int32_t unreachable = std::numeric_limits<std::int32_t>::max() / 4;

  /// BFS from `target` over free cells that are not set in `forbidden` (by index; may be
  /// null or empty). A forbidden or blocked target gives an all-unreachable field.
  DistanceField(const Grid& grid, Cell target,
                const std::vector<std::uint8_t>* forbidden = nullptr);

  Cell target() const noexcept { return target_; }
  std::int32_t at(Cell c) const noexcept { return values_(c.y, c.x); }
  std::int32_t at(std::size_t index) const noexcept { return values_.data()[index]; }
  bool reachable(Cell c) const noexcept { return at(c) < unreachable; }
  /// rows = height, columns = width: `values()(y, x)`.
  const Array& values() const noexcept { return values_; }

  /// The paper's gradient step: a free 4-neighbour of `from` that is one move closer to the
  /// target (the first in the order left, right, up, down), or nullopt at the target or
  /// when `from` cannot reach it.
  std::optional<Cell> downhill(const Grid& grid, Cell from) const;

 private:
  Cell target_;
  Array values_;
};

/// One distance field per target cell, computed on first use (one forbidden mask for all).
class DistanceCache {
 public:
  explicit DistanceCache(const Grid& grid, std::vector<std::uint8_t> forbidden = {})
      : grid_(&grid), forbidden_(std::move(forbidden)) {}
  /// The cache keeps a pointer to the grid: never to a temporary.
  explicit DistanceCache(Grid&&, std::vector<std::uint8_t> = {}) = delete;
  const DistanceField& field(Cell target);
  std::int32_t distance(Cell from, Cell to) { return field(to).at(from); }
  const Grid& grid() const noexcept { return *grid_; }
  const std::vector<std::uint8_t>& forbidden() const noexcept { return forbidden_; }
  std::size_t size() const noexcept { return fields_.size(); }

 private:
  const Grid* grid_;
  std::vector<std::uint8_t> forbidden_;
  std::unordered_map<std::size_t, std::unique_ptr<DistanceField>> fields_;
};

// Implementation

inline DistanceField::DistanceField(const Grid& grid, Cell target,
                                    const std::vector<std::uint8_t>* forbidden)
    : target_(target), values_(Array::Constant(grid.height(), grid.width(), unreachable)) {
  auto allowed = [&](std::size_t i) {
    return grid.free(i) && (forbidden == nullptr || forbidden->empty() || (*forbidden)[i] == 0);
  };
  if (!grid.in_bounds(target) || !allowed(grid.index(target))) return;
  std::int32_t* d = values_.data();
  std::vector<std::size_t> queue;
  queue.reserve(grid.size());
  queue.push_back(grid.index(target));
  d[queue.front()] = 0;
  std::array<std::size_t, 4> nb{};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t u = queue[head];
    const std::size_t n = grid.neighbors(u, nb);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t v = nb[k];
      if (d[v] != unreachable || !allowed(v)) continue;
      d[v] = d[u] + 1;
      queue.push_back(v);
    }
  }
}

inline std::optional<Cell> DistanceField::downhill(const Grid& grid, Cell from) const {
  if (!grid.in_bounds(from) || !reachable(from) || at(from) == 0) return std::nullopt;
  std::array<std::size_t, 4> nb{};
  const std::size_t n = grid.neighbors(grid.index(from), nb);
  for (std::size_t k = 0; k < n; ++k)
    if (at(nb[k]) == at(from) - 1) return grid.cell(nb[k]);
  return std::nullopt;
}

inline const DistanceField& DistanceCache::field(Cell target) {
  const std::size_t key = grid_->in_bounds(target) ? grid_->index(target) : grid_->size();
  auto it = fields_.find(key);
  if (it == fields_.end())
    it = fields_.emplace(key, std::make_unique<DistanceField>(*grid_, target, &forbidden_)).first;
  return *it->second;
}

}  // namespace tandem::grid
