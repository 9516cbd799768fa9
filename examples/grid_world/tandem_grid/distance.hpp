// SPDX-License-Identifier: MIT
#pragma once
/// \file Distance fields: 4-connected BFS distances to one target, two bytes a cell.
///
/// A field gives every free cell its number of moves to the target (or `unreachable`),
/// avoiding obstacles and, optionally, a mask of forbidden cells. It is the travel cost
/// the planner sees, the admissible heuristic of the space-time search, and the gradient
/// the paper's navigation follows (`downhill`). `DistanceCache` keeps fields within a
/// memory budget, and `shared_field` lets every user of one grid share a target's field.
///
/// A field holds two bytes a cell while every distance is below 65,535 (an open 10,000 x
/// 10,000 map: 200 MB a field, not 400 MB) and widens to four bytes a cell when the BFS goes
/// further (a long maze). Only the BFS frontier is held while it runs, not a queue of every
/// cell.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <list>
#include <memory>
#include <mutex>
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

/// The field of `target` on `grid` without forbidden cells, shared: while any holder keeps
/// it (a `DistanceCache`, a motion problem's instance, or the registry, which keeps the two
/// newest fields, more while they take at most 256 MiB), every other request for it gets
/// the same field instead of a new BFS and another two bytes a cell. Thread-safe.
std::shared_ptr<const DistanceField> shared_field(const Grid& grid, Cell target);

/// Distance fields of one grid (one forbidden mask for all), computed on demand and kept
/// within a memory budget: past it the least recently used field is dropped (at least
/// `min_fields` stay). Distances between two cells are remembered, so a dropped field is
/// computed again only for a pair not asked before. On a 4-connected grid the distance is
/// symmetric, so `distance(from, to)` uses the field of either end when one is kept, and
/// otherwise computes the field of `from` (the planner asks from an agent's place to every
/// target: one field answers them all).
class DistanceCache {
 public:
  /// The bytes of fields kept by default (an open 10,000 x 10,000 map: 2 fields of 200 MB).
  static constexpr std::size_t default_budget = std::size_t{512} << 20;
  /// Fields kept whatever their size: a reference from `field()` stays valid while fewer
  /// than this many other fields are asked for.
  static constexpr std::size_t min_fields = 2;

  explicit DistanceCache(const Grid& grid, std::vector<std::uint8_t> forbidden = {},
                         std::size_t budget = default_budget)
      : grid_(&grid), forbidden_(std::move(forbidden)), budget_(budget) {}
  /// The cache keeps a pointer to the grid: never to a temporary.
  explicit DistanceCache(Grid&&, std::vector<std::uint8_t> = {}, std::size_t = 0) = delete;
  /// The field of `target` (valid until `min_fields` other fields have been asked for).
  const DistanceField& field(Cell target);
  /// Moves from `from` to `to` avoiding obstacles and forbidden cells (unreachable: none).
  std::int32_t distance(Cell from, Cell to);
  const Grid& grid() const noexcept { return *grid_; }
  const std::vector<std::uint8_t>& forbidden() const noexcept { return forbidden_; }
  /// Fields kept now.
  std::size_t size() const noexcept { return fields_.size(); }
  /// Bytes of the fields kept now.
  std::size_t memory_bytes() const noexcept { return bytes_; }
  /// Fields computed (or taken from `shared_field`) so far, dropped ones counted.
  std::size_t fields_made() const noexcept { return made_; }

 private:
  struct Kept {
    std::size_t key;
    std::shared_ptr<const DistanceField> field;
  };
  /// The kept field of `key` (moved to the front), or null.
  const DistanceField* find(std::size_t key);
  std::size_t key_of(Cell c) const { return grid_->in_bounds(c) ? grid_->index(c) : grid_->size(); }
  bool allowed(Cell c) const {
    return grid_->free(c) && (forbidden_.empty() || forbidden_[grid_->index(c)] == 0);
  }

  const Grid* grid_;
  std::vector<std::uint8_t> forbidden_;
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::size_t made_ = 0;
  std::list<Kept> lru_;  ///< most recently used first
  std::unordered_map<std::size_t, std::list<Kept>::iterator> fields_;
  /// Distances asked before, by (from, to) index (cleared when it grows past a bound).
  std::unordered_map<std::uint64_t, std::int32_t> pairs_;
};

namespace detail {

/// The registry behind `shared_field`: (grid identity, target) to a field some holder keeps.
class FieldRegistry {
 public:
  static FieldRegistry& instance() {
    static FieldRegistry r;
    return r;
  }
  std::shared_ptr<const DistanceField> get(const Grid& grid, Cell target) {
    const Key key{grid.identity(), grid.in_bounds(target) ? grid.index(target) : grid.size()};
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (auto it = live_.find(key); it != live_.end())
        if (auto f = it->second.lock()) {
          remember(f);
          return f;
        }
    }
    auto made = std::make_shared<const DistanceField>(grid, target);
    const std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = live_[key];
    if (auto other = slot.lock()) return other;  // another thread was faster
    slot = made;
    remember(made);
    // Forget the fields nobody keeps any more, now and then.
    if (live_.size() > 2 * swept_ + 64) {
      for (auto it = live_.begin(); it != live_.end();)
        it = it->second.expired() ? live_.erase(it) : std::next(it);
      swept_ = live_.size();
    }
    return made;
  }

 private:
  struct Key {
    std::uint64_t grid;
    std::size_t target;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      return std::hash<std::uint64_t>{}(k.grid * 0x9E3779B97F4A7C15ULL ^ k.target);
    }
  };
  /// Fields the registry itself keeps, the newest first: at least `recent_min`, more while
  /// they take at most `recent_budget` bytes.
  static constexpr std::size_t recent_min = 2;
  static constexpr std::size_t recent_budget = std::size_t{256} << 20;
  std::mutex mutex_;
  std::unordered_map<Key, std::weak_ptr<const DistanceField>, KeyHash> live_;
  std::list<std::shared_ptr<const DistanceField>> recent_;
  std::size_t recent_bytes_ = 0;
  std::size_t swept_ = 0;

  /// Puts `f` first among the fields kept here: a motion problem solved again and again (a
  /// replan every few steps) shares its goals' fields instead of a BFS each time.
  void remember(const std::shared_ptr<const DistanceField>& f) {
    if (!recent_.empty() && recent_.front() == f) return;
    for (auto it = recent_.begin(); it != recent_.end(); ++it)
      if (*it == f) {
        recent_.splice(recent_.begin(), recent_, it);
        return;
      }
    recent_.push_front(f);
    recent_bytes_ += f->memory_bytes();
    while (recent_.size() > recent_min && recent_bytes_ > recent_budget) {
      recent_bytes_ -= recent_.back()->memory_bytes();
      recent_.pop_back();
    }
  }
};

}  // namespace detail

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

inline std::shared_ptr<const DistanceField> shared_field(const Grid& grid, Cell target) {
  return detail::FieldRegistry::instance().get(grid, target);
}

inline const DistanceField* DistanceCache::find(std::size_t key) {
  auto it = fields_.find(key);
  if (it == fields_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second);
  return it->second->field.get();
}

inline const DistanceField& DistanceCache::field(Cell target) {
  const std::size_t key = key_of(target);
  if (const DistanceField* f = find(key)) return *f;
  std::shared_ptr<const DistanceField> made =
      forbidden_.empty() ? shared_field(*grid_, target)
                         : std::make_shared<const DistanceField>(*grid_, target, &forbidden_);
  ++made_;
  bytes_ += made->memory_bytes();
  lru_.push_front(Kept{key, std::move(made)});
  fields_.emplace(key, lru_.begin());
  while (lru_.size() > min_fields && bytes_ > budget_) {
    bytes_ -= lru_.back().field->memory_bytes();
    fields_.erase(lru_.back().key);
    lru_.pop_back();
  }
  return *lru_.front().field;
}

inline std::int32_t DistanceCache::distance(Cell from, Cell to) {
  const std::size_t a = key_of(from);
  const std::size_t b = key_of(to);
  // The BFS of either end never enters a cell that is off the map, blocked or forbidden.
  if (!allowed(from) || !allowed(to)) return DistanceField::unreachable;
  if (a == b) return 0;
  // Symmetric: one entry for (a, b) and (b, a).
  const auto n = static_cast<std::uint64_t>(grid_->size()) + 1;
  const std::uint64_t pair = static_cast<std::uint64_t>(std::min(a, b)) * n + std::max(a, b);
  if (auto it = pairs_.find(pair); it != pairs_.end()) return it->second;
  std::int32_t d = 0;
  if (const DistanceField* f = find(b)) {
    d = f->at(from);
  } else if (const DistanceField* g = find(a)) {
    d = g->at(to);
  } else {
    d = field(from).at(to);
  }
  if (pairs_.size() >= (std::size_t{1} << 20)) pairs_.clear();
  pairs_.emplace(pair, d);
  return d;
}

}  // namespace tandem::grid
