// SPDX-License-Identifier: MIT
#pragma once
/// \file Distance fields: 4-connected BFS distances to one target, two bytes a cell.
///
/// A field gives every free cell its number of moves to the target (or `unreachable`),
/// avoiding obstacles and, optionally, a mask of forbidden cells. It is the travel cost
/// the planner sees, the admissible heuristic of the space-time search, and the gradient
/// the paper's navigation follows (`downhill`). `DistanceCache` keeps one field per target.
///
/// A field holds two bytes a cell while every distance is below 65,535 (an open 10,000 x
/// 10,000 map: 200 MB a field, not 400 MB) and widens to four bytes a cell when the BFS goes
/// further (a long maze). Only the BFS frontier is held while it runs, not a queue of every
/// cell.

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
  /// Distances in moves, rows = height and columns = width (`values()(y, x)`).
  using Array = Eigen::Array<std::int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// The value of cells that cannot reach the target (and of obstacles).
  static constexpr std::int32_t unreachable = std::numeric_limits<std::int32_t>::max() / 4;

  /// BFS from `target` over free cells that are not set in `forbidden` (by index; may be
  /// null or empty). A forbidden or blocked target gives an all-unreachable field.
  DistanceField(const Grid& grid, Cell target,
                const std::vector<std::uint8_t>* forbidden = nullptr);

  Cell target() const noexcept { return target_; }
  std::int32_t at(Cell c) const noexcept {
    return at(static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
              static_cast<std::size_t>(c.x));
  }
  std::int32_t at(std::size_t index) const noexcept {
    if (wide_.empty()) {
      const std::uint16_t v = narrow_[index];
      return v == narrow_unreachable ? unreachable : static_cast<std::int32_t>(v);
    }
    return wide_[index];
  }
  bool reachable(Cell c) const noexcept { return at(c) < unreachable; }
  /// The whole field as an Eigen array (a copy, four bytes a cell: built when asked).
  Array values() const;
  /// The bytes the distances take (two a cell, or four once widened).
  std::size_t memory_bytes() const noexcept {
    return narrow_.size() * sizeof(std::uint16_t) + wide_.size() * sizeof(std::int32_t);
  }

  /// The paper's gradient step: a free 4-neighbour of `from` that is one move closer to the
  /// target (the first in the order left, right, up, down), or nullopt at the target or
  /// when `from` cannot reach it.
  std::optional<Cell> downhill(const Grid& grid, Cell from) const;

 private:
  static constexpr std::uint16_t narrow_unreachable = 0xFFFF;
  /// From two bytes a cell to four (when a distance reaches 65,535).
  void widen();

  Cell target_;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint16_t> narrow_;  ///< while every distance is below 65,535
  std::vector<std::int32_t> wide_;     ///< after: `narrow_` is then empty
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
    : target_(target),
      width_(grid.width()),
      height_(grid.height()),
      narrow_(grid.size(), narrow_unreachable) {
  auto allowed = [&](std::size_t i) {
    return grid.free(i) && (forbidden == nullptr || forbidden->empty() || (*forbidden)[i] == 0);
  };
  if (!grid.in_bounds(target) || !allowed(grid.index(target))) return;
  // Level by level: only the frontier is held (a few rows' worth of cells), not a queue of
  // every cell (8 bytes a cell, 800 MB on a 10,000 x 10,000 map).
  std::vector<std::size_t> frontier{grid.index(target)};
  std::vector<std::size_t> next;
  narrow_[frontier.front()] = 0;
  std::array<std::size_t, 4> nb{};
  for (std::int32_t level = 1; !frontier.empty(); ++level) {
    if (wide_.empty() && level >= static_cast<std::int32_t>(narrow_unreachable)) widen();
    next.clear();
    for (const std::size_t u : frontier) {
      const std::size_t n = grid.neighbors(u, nb);
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t v = nb[k];
        if (wide_.empty()) {
          if (narrow_[v] != narrow_unreachable || !allowed(v)) continue;
          narrow_[v] = static_cast<std::uint16_t>(level);
        } else {
          if (wide_[v] != unreachable || !allowed(v)) continue;
          wide_[v] = level;
        }
        next.push_back(v);
      }
    }
    frontier.swap(next);
  }
}

inline void DistanceField::widen() {
  wide_.resize(narrow_.size());
  for (std::size_t i = 0; i < narrow_.size(); ++i)
    wide_[i] = narrow_[i] == narrow_unreachable ? unreachable : narrow_[i];
  std::vector<std::uint16_t>().swap(narrow_);
}

inline DistanceField::Array DistanceField::values() const {
  Array a(height_, width_);
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.size()); ++i) a.data()[i] = at(i);
  return a;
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
