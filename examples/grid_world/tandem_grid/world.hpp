// SPDX-License-Identifier: MIT
#pragma once
/// \file `GridWorld`: a scenario as a model of the planner's `tandem::plan::World`.
///
/// Places are cells. Agents are the robots, then the human (if any). A region's
/// proposition can be made true by a robot visiting it (the human standing in a region
/// makes nothing true, CLI.md); a task's by any agent working `duration` steps in the task's
/// region. The targets of a proposition are a few cells of its region where an agent from
/// outside first steps in: its entrances (free cells of the region with a free neighbour
/// outside it; at most `max_entrances`, spread apart, when a side is open), and for each
/// rectangle the free cell nearest its centre (for a region with no entrance, or an agent
/// already inside). So the planner's travel to a region is the travel to its nearest
/// entrance, which is where the simulation's agents start working. Travel costs are BFS
/// distances (distance fields, one cache per avoided-region set, each within a memory
/// budget: distance.hpp), divided by the agent's speed.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/plan/concepts.hpp>

#include "distance.hpp"
#include "grid.hpp"
#include "scenario.hpp"

namespace tandem::grid {

namespace detail {
std::vector<Cell> target_cells(const Grid& g, const Region& r);
}  // namespace detail

class GridWorld {
 public:
  using Place = Cell;
  /// At most this many entrances of one region are targets (an open side has many).
  static constexpr std::size_t max_entrances = 8;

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
    const TaskSpec* task = scenario.task_spec(p);
    // A task of duration d is true at the d-th step its agent stands in the region (CLI.md;
    // the arrival step is the first), that is d - 1 steps after the planner's arrival.
    const double duration = task != nullptr ? std::max(0.0, task->duration - 1.0) : 0.0;
    std::vector<plan::Target<Cell>> ts;
    for (const Cell c : detail::target_cells(g, *r)) ts.push_back({c, duration});
    targets_.emplace(p, std::move(ts));
  }
}

namespace detail {

/// The target cells of a region (see the file comment): its entrances, spread apart when
/// there are more than `GridWorld::max_entrances`, then each rectangle's free cell nearest
/// its centre; no duplicates, in a fixed order.
inline std::vector<Cell> target_cells(const Grid& g, const Region& r) {
  std::vector<Cell> entrances, centres;
  auto add = [](std::vector<Cell>& to, Cell c) {
    if (std::find(to.begin(), to.end(), c) == to.end()) to.push_back(c);
  };
  for (const Rect& rect : r.rects) {
    const double cx = (rect.x0 + rect.x1) / 2.0;
    const double cy = (rect.y0 + rect.y1) / 2.0;
    std::optional<Cell> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (int y = rect.y0; y <= rect.y1; ++y)
      for (int x = rect.x0; x <= rect.x1; ++x) {
        const Cell c{x, y};
        if (!g.free(c)) continue;
        const double d = std::abs(x - cx) + std::abs(y - cy);
        if (d < best_d) {
          best_d = d;
          best = c;
        }
        for (const Cell n : {Cell{x + 1, y}, Cell{x - 1, y}, Cell{x, y + 1}, Cell{x, y - 1}})
          if (g.free(n) && !r.contains(n)) {
            add(entrances, c);
            break;
          }
      }
    if (best) add(centres, *best);
  }
  std::vector<Cell> out;
  if (entrances.size() <= GridWorld::max_entrances) {
    out = entrances;
  } else {
    // Farthest-point sampling (Manhattan), from the entrance nearest the first centre.
    auto manhattan = [](Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); };
    const Cell anchor = centres.empty() ? entrances.front() : centres.front();
    std::vector<int> gap(entrances.size(), std::numeric_limits<int>::max());
    std::size_t pick = 0;
    for (std::size_t i = 1; i < entrances.size(); ++i)
      if (manhattan(entrances[i], anchor) < manhattan(entrances[pick], anchor)) pick = i;
    while (out.size() < GridWorld::max_entrances) {
      out.push_back(entrances[pick]);
      for (std::size_t i = 0; i < entrances.size(); ++i)
        gap[i] = std::min(gap[i], manhattan(entrances[i], entrances[pick]));
      pick = static_cast<std::size_t>(std::max_element(gap.begin(), gap.end()) - gap.begin());
      if (gap[pick] == 0) break;
    }
  }
  for (const Cell c : centres) add(out, c);
  return out;
}

}  // namespace detail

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
    it = avoiding_
             .emplace(avoid, std::make_unique<DistanceCache>(grid(), region_mask(regions),
                                                             DistanceCache::default_budget / 4))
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
