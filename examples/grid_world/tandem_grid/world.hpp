// SPDX-License-Identifier: MIT
#pragma once
/// \file `GridWorld`: a scenario as a model of the planner's `tandem::plan::World`.
///
/// Places are cells. Agents are the robots, then the human (if any). A region's
/// proposition can be made true by a robot visiting it (the human standing in a region
/// makes nothing true, CLI.md); a task's by any agent working `duration` steps in the task's
/// region. The targets of a proposition are a few representative cells of its region: for
/// each rectangle, the free cell nearest its centre. Travel costs are BFS distances (distance
/// fields, cached per target and avoided-region set), divided by the agent's speed.

#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/plan/concepts.hpp>

#include "distance.hpp"
#include "grid.hpp"
#include "scenario.hpp"

namespace tandem::grid {

class GridWorld {
 public:
  using Place = Cell;

  explicit GridWorld(const Scenario& scenario);

  const Scenario& scenario() const noexcept { return *scenario_; }
  const Grid& grid() const noexcept { return scenario_->grid; }

  std::size_t agent_count() const noexcept { return agents_.size(); }
  const std::string& agent_name(std::size_t i) const { return agents_[i].name; }
  bool is_human(std::size_t i) const { return scenario_->human && i == agents_.size() - 1; }
  Cell start(std::size_t i) const { return agents_[i].start; }
  double speed(std::size_t i) const { return agents_[i].speed; }

  const std::vector<std::string>& propositions() const noexcept { return props_; }
  const std::vector<plan::Target<Cell>>& targets(std::string_view p) const;
  bool can_do(std::size_t i, std::string_view p) const;
  double travel_cost(std::size_t i, Cell from, Cell to) const;
  double travel_cost(std::size_t i, Cell from, Cell to,
                     const std::vector<std::string>& avoid) const;
  std::vector<std::string> regions_at(Cell c) const;

  /// The region a proposition is made true in (its own region, or its task's).
  const Region* region_of(std::string_view p) const;
  /// Is `p` a task (true when finished) rather than a region (true while occupied)?
  bool is_task(std::string_view p) const { return scenario_->task_spec(p) != nullptr; }
  /// Cells of the named regions, as a mask by cell index.
  std::vector<std::uint8_t> region_mask(const std::vector<std::string>& names) const;
  /// BFS moves from `from` to `to` (DistanceField::unreachable when none).
  std::int32_t distance(Cell from, Cell to) const { return cache_->distance(from, to); }
  /// The cached distance field of `to` (no avoided regions).
  const DistanceField& field(Cell to) const { return cache_->field(to); }

 private:
  const Scenario* scenario_;
  std::vector<AgentSpec> agents_;
  std::vector<std::string> props_;
  std::map<std::string, std::vector<plan::Target<Cell>>, std::less<>> targets_;
  std::unique_ptr<DistanceCache> cache_;
  mutable std::map<std::vector<std::string>, std::unique_ptr<DistanceCache>> avoiding_;
};

static_assert(plan::World<GridWorld>, "GridWorld must model tandem::plan::World");

// Implementation

inline GridWorld::GridWorld(const Scenario& scenario)
    : scenario_(&scenario), cache_(std::make_unique<DistanceCache>(scenario.grid)) {
  agents_ = scenario.robots;
  if (scenario.human) agents_.push_back(*scenario.human);
  props_ = scenario.vocabulary();
  const Grid& g = scenario.grid;
  for (const std::string& p : props_) {
    const Region* r = region_of(p);
    std::vector<plan::Target<Cell>> ts;
    const TaskSpec* task = scenario.task_spec(p);
    const double duration = task != nullptr ? static_cast<double>(task->duration) : 0.0;
    for (const Rect& rect : r->rects) {
      const double cx = (rect.x0 + rect.x1) / 2.0;
      const double cy = (rect.y0 + rect.y1) / 2.0;
      std::optional<Cell> best;
      double best_d = std::numeric_limits<double>::infinity();
      for (int y = rect.y0; y <= rect.y1; ++y)
        for (int x = rect.x0; x <= rect.x1; ++x) {
          if (!g.free(Cell{x, y})) continue;
          const double d = std::abs(x - cx) + std::abs(y - cy);
          if (d < best_d) {
            best_d = d;
            best = Cell{x, y};
          }
        }
      if (!best) continue;
      bool dup = false;
      for (const auto& t : ts) dup = dup || t.place == *best;
      if (!dup) ts.push_back({*best, duration});
    }
    targets_.emplace(p, std::move(ts));
  }
}

inline const Region* GridWorld::region_of(std::string_view p) const {
  if (const TaskSpec* t = scenario_->task_spec(p)) return scenario_->region(t->region);
  return scenario_->region(p);
}

inline const std::vector<plan::Target<Cell>>& GridWorld::targets(std::string_view p) const {
  static const std::vector<plan::Target<Cell>> none;
  auto it = targets_.find(p);
  return it == targets_.end() ? none : it->second;
}

inline bool GridWorld::can_do(std::size_t i, std::string_view p) const {
  if (is_task(p)) return true;
  return !is_human(i) && scenario_->region(p) != nullptr;  // only robots make regions true
}

inline double GridWorld::travel_cost(std::size_t i, Cell from, Cell to) const {
  const std::int32_t d = cache_->distance(from, to);
  if (d >= DistanceField::unreachable) return std::numeric_limits<double>::infinity();
  return static_cast<double>(d) / agents_[i].speed;
}

inline double GridWorld::travel_cost(std::size_t i, Cell from, Cell to,
                                     const std::vector<std::string>& avoid) const {
  if (avoid.empty()) return travel_cost(i, from, to);
  auto it = avoiding_.find(avoid);
  if (it == avoiding_.end()) {
    std::vector<std::string> regions;
    for (const std::string& p : avoid)
      if (scenario_->region(p) != nullptr) regions.push_back(p);
    it = avoiding_.emplace(avoid, std::make_unique<DistanceCache>(grid(), region_mask(regions)))
             .first;
  }
  DistanceCache& cache = *it->second;
  const Grid& g = grid();
  // The two ends are exempt: the target may lie in an avoided region (then plain travel
  // inside it is the only way), and so may the start (leaving it).
  const auto& mask = cache.forbidden();
  if (!mask.empty() && (mask[g.index(to)] != 0)) return travel_cost(i, from, to);
  std::int32_t d = cache.distance(from, to);
  if (d >= DistanceField::unreachable && !mask.empty() && mask[g.index(from)] != 0) {
    std::array<std::size_t, 4> nb{};
    const std::size_t n = g.neighbors(g.index(from), nb);
    const DistanceField& f = cache.field(to);
    for (std::size_t k = 0; k < n; ++k) d = std::min(d, f.at(nb[k]) + 1);
  }
  if (d >= DistanceField::unreachable) return std::numeric_limits<double>::infinity();
  return static_cast<double>(d) / agents_[i].speed;
}

inline std::vector<std::string> GridWorld::regions_at(Cell c) const {
  std::vector<std::string> out;
  for (const Region& r : scenario_->regions)
    if (r.contains(c)) out.push_back(r.name);
  return out;
}

inline std::vector<std::uint8_t> GridWorld::region_mask(
    const std::vector<std::string>& names) const {
  const Grid& g = grid();
  std::vector<std::uint8_t> mask(g.size(), 0);
  for (const std::string& n : names) {
    const Region* r = scenario_->region(n);
    if (r == nullptr) continue;
    for (const Rect& rect : r->rects)
      for (int y = rect.y0; y <= rect.y1; ++y)
        for (int x = rect.x0; x <= rect.x1; ++x) mask[g.index(Cell{x, y})] = 1;
  }
  return mask;
}

}  // namespace tandem::grid
