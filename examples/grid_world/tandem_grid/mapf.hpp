// SPDX-License-Identifier: MIT
#pragma once
/// \file One-shot multi-agent path finding on a grid: prioritized planning and a CBS baseline.
///
/// Given the grid, one start and one goal per agent, and cells no agent may enter, find one
/// path per agent such that at every step each agent moves to a free 4-neighbour or waits,
/// no two agents share a cell, no two agents swap cells, and every agent ends at its goal.
///
/// - `solve_prioritized`: prioritized planning. Agents are planned one after another by a
///   space-time A* (states are cell x time, the BFS distance field is the heuristic) over a
///   reservation table of the paths already planned (vertex and swap conflicts; an agent
///   that has reached its goal for good occupies it for ever after). When an agent finds no
///   path, the search restarts with that agent first and the others reshuffled, until the
///   time budget ends. Agents already at their goals are planned like the others, so they
///   step aside for the agents before them and come back.
/// - `solve_cbs`: conflict-based search (Sharon et al. 2015), optimal in sum of costs; a
///   node and a time budget make it give up instead of hanging.
///
/// Both check the instance first: an invalid instance (a start or goal off the map, on an
/// obstacle, shared by two agents) or a goal that cannot be reached from its start is
/// reported before any search, with the agent named. A budget that ends first gives
/// `MapfStatus::budget_exhausted` and a message; neither solver ever runs past its budget.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <queue>
#include <random>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "distance.hpp"
#include "grid.hpp"

namespace tandem::grid {

using Path = std::vector<Cell>;

struct MapfProblem {
  std::vector<Cell> starts;
  std::vector<Cell> goals;
  /// Cells no agent may enter, by cell index (empty: none). A goal may not be forbidden;
  /// an agent may start on a forbidden cell only to leave it.
  std::vector<std::uint8_t> forbidden;
  /// Per-agent forbidden cells: when not empty, one mask per
  /// agent (an empty mask: none), used instead of `forbidden`.
  std::vector<std::vector<std::uint8_t>> agent_forbidden;
  /// Per-agent speed in (0, 1] (empty: all 1). An agent of speed
  /// s may move between steps t and t + 1 only when floor((t0 + t + 1) s) > floor((t0 + t) s),
  /// t0 = `time_offset`; it waits at the other steps.
  std::vector<double> speeds;
  std::size_t time_offset = 0;
  /// The forbidden mask of agent `i`.
  const std::vector<std::uint8_t>& forbidden_of(std::size_t i) const {
    return agent_forbidden.empty() ? forbidden : agent_forbidden[i];
  }
  /// May agent `i` move between steps t and t + 1?
  bool may_move(std::size_t i, std::size_t t) const {
    if (speeds.empty() || speeds[i] >= 1.0) return true;
    const auto a = static_cast<double>(time_offset + t);
    return std::floor((a + 1.0) * speeds[i]) > std::floor(a * speeds[i]);
  }
};

enum class MapfStatus { solved, invalid, unreachable, budget_exhausted };

inline const char* to_string(MapfStatus s) {
  switch (s) {
    case MapfStatus::solved:
      return "solved";
    case MapfStatus::invalid:
      return "invalid";
    case MapfStatus::unreachable:
      return "unreachable";
    case MapfStatus::budget_exhausted:
      return "budget_exhausted";
  }
  return "?";
}

struct MapfResult {
  MapfStatus status = MapfStatus::budget_exhausted;
  /// Why there is no solution (empty when solved).
  std::string message;
  /// When solved: one path per agent, all of length makespan + 1, `paths[i][t]` the cell
  /// of agent i at step t; each ends at its goal.
  std::vector<Path> paths;
  /// Sum over agents of the step from which the agent stays at its goal.
  std::size_t sum_of_costs = 0;
  std::size_t makespan = 0;
  /// Sum of single-agent shortest distances (a lower bound on sum_of_costs).
  std::size_t lower_bound = 0;
  double milliseconds = 0;
  /// Prioritized planning: priority orders tried; CBS: high-level nodes expanded.
  std::size_t iterations = 0;
  explicit operator bool() const noexcept { return status == MapfStatus::solved; }
};

struct MapfOptions {
  std::chrono::milliseconds time_budget{1000};
  std::uint64_t seed = 1;
  /// Bound on the states one space-time A* expands.
  std::size_t max_expansions = 2'000'000;
  /// Bound on CBS's high-level nodes.
  std::size_t max_cbs_nodes = 200'000;
};

/// Prioritized planning with restarts (see the file comment).
MapfResult solve_prioritized(const Grid& grid, const MapfProblem& problem,
                             const MapfOptions& options = {});

/// Conflict-based search, optimal in sum of costs, within the budget.
MapfResult solve_cbs(const Grid& grid, const MapfProblem& problem, const MapfOptions& options = {});

/// Why the instance is invalid or a goal unreachable, or nullopt when it is well-formed
/// and every goal is reachable from its start (avoiding obstacles and forbidden cells).
std::optional<std::pair<MapfStatus, std::string>> check_problem(const Grid& grid,
                                                                const MapfProblem& problem);

/// Why `paths` is not a solution of `problem`, or nullopt when it is one.
std::optional<std::string> validate_solution(const Grid& grid, const MapfProblem& problem,
                                             const std::vector<Path>& paths);

/// Sum over paths of the step from which each stays at its last cell.
std::size_t sum_of_costs(const std::vector<Path>& paths);

// Implementation

namespace detail {

using Clock = std::chrono::steady_clock;
inline constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

/// An open-addressing set of 64-bit keys (never holding ~0).
class KeySet {
 public:
  explicit KeySet(std::size_t capacity = 1024) { slots_.assign(round_up(capacity * 2), empty); }
  /// Inserts `key`; false when it was there already.
  bool insert(std::uint64_t key) {
    if ((size_ + 1) * 2 > slots_.size()) grow();
    return place(key);
  }
  bool contains(std::uint64_t key) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == key) return true;
      if (slots_[i] == empty) return false;
    }
  }
  void clear() {
    std::fill(slots_.begin(), slots_.end(), empty);
    size_ = 0;
  }

 private:
  static constexpr std::uint64_t empty = ~std::uint64_t{0};
  static std::size_t round_up(std::size_t n) {
    std::size_t p = 16;
    while (p < n) p *= 2;
    return p;
  }
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  bool place(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == key) return false;
      if (slots_[i] == empty) {
        slots_[i] = key;
        ++size_;
        return true;
      }
    }
  }
  void grow() {
    std::vector<std::uint64_t> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, empty);
    size_ = 0;
    for (std::uint64_t k : old)
      if (k != empty) place(k);
  }
  std::vector<std::uint64_t> slots_;
  std::size_t size_ = 0;
};

struct StNode {
  std::uint32_t cell;
  std::uint32_t t;
  std::uint32_t f;
  std::uint32_t parent;
};

enum class SearchEnd { found, exhausted, out_of_time };

/// Space-time A* for one agent. `blocked(u, v, t)`: may the agent not move from cell u at
/// step t to cell v at step t + 1 (u == v: wait)? The agent may stop at `goal` at any step
/// >= `rest_from`. Cells set in `forbidden` are never entered. Returns cell indices by step.
template <class Blocked>
SearchEnd space_time_astar(const Grid& grid, std::uint32_t start, std::uint32_t goal,
                           const DistanceField& h, const std::vector<std::uint8_t>& forbidden,
                           Blocked&& blocked, std::uint32_t rest_from, std::uint32_t max_t,
                           std::size_t max_expansions, Clock::time_point deadline,
                           std::vector<std::uint32_t>& out) {
  out.clear();
  std::array<std::size_t, 4> nb{};
  // A start on a forbidden cell has no BFS value: one more than its best neighbour.
  std::int32_t h0 = h.at(start);
  if (h0 >= DistanceField::unreachable) {
    const std::size_t n = grid.neighbors(start, nb);
    for (std::size_t k = 0; k < n; ++k) h0 = std::min(h0, h.at(nb[k]) + 1);
    if (h0 >= DistanceField::unreachable) return SearchEnd::exhausted;
  }
  auto hval = [&](std::uint32_t v) { return v == start ? h0 : h.at(v); };
  const auto n_cells = static_cast<std::uint64_t>(grid.size());
  std::vector<StNode> nodes;
  nodes.reserve(4096);
  auto worse = [&nodes](std::uint32_t a, std::uint32_t b) {
    const StNode& x = nodes[a];
    const StNode& y = nodes[b];
    if (x.f != y.f) return x.f > y.f;
    return x.t < y.t;  // ties: deeper first
  };
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, decltype(worse)> open(worse);
  KeySet closed(4096);
  nodes.push_back({start, 0, static_cast<std::uint32_t>(h0), none});
  open.push(0);
  std::size_t expansions = 0;
  while (!open.empty()) {
    const std::uint32_t id = open.top();
    open.pop();
    const StNode cur = nodes[id];
    if (!closed.insert(static_cast<std::uint64_t>(cur.t) * n_cells + cur.cell)) continue;
    if (cur.cell == goal && cur.t >= rest_from) {
      for (std::uint32_t k = id; k != none; k = nodes[k].parent) out.push_back(nodes[k].cell);
      std::reverse(out.begin(), out.end());
      return SearchEnd::found;
    }
    if (++expansions > max_expansions) return SearchEnd::exhausted;
    if ((expansions & 1023U) == 0 && Clock::now() > deadline) return SearchEnd::out_of_time;
    if (cur.t >= max_t) continue;
    const std::size_t n = grid.neighbors(cur.cell, nb);
    for (std::size_t k = 0; k <= n; ++k) {
      const auto v = static_cast<std::uint32_t>(k < n ? nb[k] : cur.cell);
      if (v != cur.cell && !forbidden.empty() && forbidden[v] != 0) continue;
      const std::int32_t hv = hval(v);
      if (hv >= DistanceField::unreachable) continue;
      const std::uint32_t t1 = cur.t + 1;
      if (closed.contains(static_cast<std::uint64_t>(t1) * n_cells + v)) continue;
      if (blocked(cur.cell, v, cur.t)) continue;
      nodes.push_back({v, t1, t1 + static_cast<std::uint32_t>(hv), id});
      open.push(static_cast<std::uint32_t>(nodes.size() - 1));
    }
  }
  return SearchEnd::exhausted;
}

/// The paths planned so far, by cell: who is where at which step.
class ReservationTable {
 public:
  explicit ReservationTable(std::size_t cells)
      : at_(cells), parked_agent_(cells, none), parked_since_(cells, none) {}

  std::uint32_t occupant(std::uint32_t cell, std::uint32_t t) const {
    if (parked_agent_[cell] != none && t >= parked_since_[cell]) return parked_agent_[cell];
    for (const auto& [time, agent] : at_[cell])
      if (time == t) return agent;
    return none;
  }
  /// The first step from which nobody passes through `cell` any more (none if parked).
  std::uint32_t free_from(std::uint32_t cell) const {
    if (parked_agent_[cell] != none) return none;
    std::uint32_t last = 0;
    for (const auto& entry : at_[cell]) last = std::max(last, entry.first + 1);
    return last;
  }
  std::uint32_t horizon() const noexcept { return horizon_; }

  void reserve(std::uint32_t agent, const std::vector<std::uint32_t>& path) {
    for (std::size_t t = 0; t + 1 < path.size(); ++t) {
      if (at_[path[t]].empty()) touched_.push_back(path[t]);
      at_[path[t]].emplace_back(static_cast<std::uint32_t>(t), agent);
    }
    const std::uint32_t last = path.back();
    parked_agent_[last] = agent;
    parked_since_[last] = static_cast<std::uint32_t>(path.size() - 1);
    touched_.push_back(last);
    horizon_ = std::max(horizon_, static_cast<std::uint32_t>(path.size()));
  }
  void clear() {
    for (std::uint32_t c : touched_) {
      at_[c].clear();
      parked_agent_[c] = none;
      parked_since_[c] = none;
    }
    touched_.clear();
    horizon_ = 0;
  }

 private:
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> at_;
  std::vector<std::uint32_t> parked_agent_;
  std::vector<std::uint32_t> parked_since_;
  std::vector<std::uint32_t> touched_;
  std::uint32_t horizon_ = 0;
};

inline double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

/// Pads the index paths to one length and fills the result.
inline void finish(const Grid& grid, std::vector<std::vector<std::uint32_t>>& index_paths,
                   MapfResult& result) {
  std::size_t len = 1;
  for (const auto& p : index_paths) len = std::max(len, p.size());
  result.paths.clear();
  for (auto& p : index_paths) {
    p.resize(len, p.back());
    Path cells;
    cells.reserve(len);
    for (std::uint32_t c : p) cells.push_back(grid.cell(c));
    result.paths.push_back(std::move(cells));
  }
  result.status = MapfStatus::solved;
  result.message.clear();
  result.makespan = len - 1;
  result.sum_of_costs = sum_of_costs(result.paths);
}

inline std::string agent_name(std::size_t i) { return "agent " + std::to_string(i); }

}  // namespace detail

inline std::size_t sum_of_costs(const std::vector<Path>& paths) {
  std::size_t total = 0;
  for (const auto& p : paths) {
    if (p.empty()) continue;
    std::size_t t = p.size() - 1;
    while (t > 0 && p[t - 1] == p.back()) --t;
    total += t;
  }
  return total;
}

namespace detail {
/// check_problem, keeping the BFS field of every goal in `fields` when not null.
inline std::optional<std::pair<MapfStatus, std::string>> check_problem(
    const Grid& grid, const MapfProblem& p, std::vector<std::unique_ptr<DistanceField>>* fields) {
  using R = std::pair<MapfStatus, std::string>;
  if (p.starts.size() != p.goals.size())
    return R{MapfStatus::invalid, std::to_string(p.starts.size()) + " starts but " +
                                      std::to_string(p.goals.size()) + " goals"};
  if (!p.forbidden.empty() && p.forbidden.size() != grid.size())
    return R{MapfStatus::invalid, "the forbidden mask has " + std::to_string(p.forbidden.size()) +
                                      " cells, the grid " + std::to_string(grid.size())};
  if (!p.agent_forbidden.empty() && p.agent_forbidden.size() != p.starts.size())
    return R{MapfStatus::invalid, "one forbidden mask per agent is needed"};
  for (const auto& m : p.agent_forbidden)
    if (!m.empty() && m.size() != grid.size())
      return R{MapfStatus::invalid, "a per-agent forbidden mask has the wrong size"};
  if (!p.speeds.empty() && p.speeds.size() != p.starts.size())
    return R{MapfStatus::invalid, "one speed per agent is needed"};
  for (double sp : p.speeds)
    if (!(sp > 0.0 && sp <= 1.0)) return R{MapfStatus::invalid, "speeds must be in (0, 1]"};
  std::unordered_map<std::size_t, std::size_t> start_of;
  std::unordered_map<std::size_t, std::size_t> goal_of;
  for (std::size_t i = 0; i < p.starts.size(); ++i) {
    const std::string who = detail::agent_name(i);
    for (const auto& [what, c] : {std::pair{"start", p.starts[i]}, std::pair{"goal", p.goals[i]}}) {
      if (!grid.in_bounds(c))
        return R{MapfStatus::invalid, who + ": " + what + " " + to_string(c) + " is off the " +
                                          std::to_string(grid.width()) + "x" +
                                          std::to_string(grid.height()) + " map"};
      if (!grid.free(c))
        return R{MapfStatus::invalid, who + ": " + what + " " + to_string(c) + " is an obstacle"};
    }
    if (auto [it, fresh] = start_of.emplace(grid.index(p.starts[i]), i); !fresh)
      return R{MapfStatus::invalid, who + " and " + detail::agent_name(it->second) +
                                        " both start at " + to_string(p.starts[i])};
    if (auto [it, fresh] = goal_of.emplace(grid.index(p.goals[i]), i); !fresh)
      return R{MapfStatus::invalid, who + " and " + detail::agent_name(it->second) +
                                        " have the same goal " + to_string(p.goals[i])};
    if (!p.forbidden_of(i).empty() && p.forbidden_of(i)[grid.index(p.goals[i])] != 0)
      return R{MapfStatus::unreachable,
               who + ": goal " + to_string(p.goals[i]) + " is in a forbidden region"};
  }
  // Reachability: one BFS per goal, over free, non-forbidden cells; a start on a forbidden
  // cell may step out of it.
  for (std::size_t i = 0; i < p.starts.size(); ++i) {
    const auto& mask = p.forbidden_of(i);
    auto field = std::make_unique<DistanceField>(grid, p.goals[i], &mask);
    const DistanceField& d = *field;
    if (fields != nullptr) fields->push_back(std::move(field));
    bool ok = d.reachable(p.starts[i]);
    if (!ok && !mask.empty() && mask[grid.index(p.starts[i])] != 0) {
      std::array<std::size_t, 4> nb{};
      const std::size_t n = grid.neighbors(grid.index(p.starts[i]), nb);
      for (std::size_t k = 0; k < n && !ok; ++k) ok = d.at(nb[k]) < DistanceField::unreachable;
    }
    if (!ok)
      return R{MapfStatus::unreachable, detail::agent_name(i) + ": goal " + to_string(p.goals[i]) +
                                            " cannot be reached from " + to_string(p.starts[i])};
  }
  return std::nullopt;
}
}  // namespace detail

inline std::optional<std::pair<MapfStatus, std::string>> check_problem(const Grid& grid,
                                                                       const MapfProblem& p) {
  return detail::check_problem(grid, p, nullptr);
}

inline std::optional<std::string> validate_solution(const Grid& grid, const MapfProblem& p,
                                                    const std::vector<Path>& paths) {
  if (paths.size() != p.starts.size()) return "wrong number of paths";
  std::size_t len = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Path& path = paths[i];
    const std::string who = detail::agent_name(i);
    if (path.empty()) return who + ": empty path";
    if (i == 0) len = path.size();
    if (path.size() != len) return who + ": paths of different lengths";
    if (path.front() != p.starts[i]) return who + ": does not begin at its start";
    if (path.back() != p.goals[i]) return who + ": does not end at its goal";
    for (std::size_t t = 0; t < path.size(); ++t) {
      if (!grid.free(path[t])) return who + ": on an obstacle at step " + std::to_string(t);
      if (t > 0 && !adjacent_or_same(path[t - 1], path[t]))
        return who + ": jumps at step " + std::to_string(t);
      if (t > 0 && path[t] != path[t - 1] && !p.forbidden_of(i).empty() &&
          p.forbidden_of(i)[grid.index(path[t])] != 0)
        return who + ": enters a forbidden cell at step " + std::to_string(t);
      if (t > 0 && path[t] != path[t - 1] && !p.may_move(i, t - 1))
        return who + ": moves faster than its speed at step " + std::to_string(t);
    }
  }
  std::unordered_map<std::size_t, std::size_t> where;
  for (std::size_t t = 0; t < len; ++t) {
    where.clear();
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (auto [it, fresh] = where.emplace(grid.index(paths[i][t]), i); !fresh)
        return detail::agent_name(i) + " and " + detail::agent_name(it->second) + " share " +
               to_string(paths[i][t]) + " at step " + std::to_string(t);
    }
    if (t == 0) continue;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (paths[i][t] == paths[i][t - 1]) continue;
      // Who stood at step t-1 where agent i stands at step t?
      for (std::size_t j = 0; j < paths.size(); ++j)
        if (j != i && paths[j][t - 1] == paths[i][t] && paths[j][t] == paths[i][t - 1])
          return detail::agent_name(i) + " and " + detail::agent_name(j) +
                 " swap cells between steps " + std::to_string(t - 1) + " and " + std::to_string(t);
    }
  }
  return std::nullopt;
}

inline MapfResult solve_prioritized(const Grid& grid, const MapfProblem& problem,
                                    const MapfOptions& options) {
  using detail::Clock;
  const auto began = Clock::now();
  const auto deadline = began + options.time_budget;
  MapfResult result;
  std::vector<std::unique_ptr<DistanceField>> h;
  if (auto bad = detail::check_problem(grid, problem, &h)) {
    result.status = bad->first;
    result.message = bad->second;
    result.milliseconds = detail::elapsed_ms(began);
    return result;
  }
  const std::size_t n = problem.starts.size();
  std::vector<std::uint32_t> start(n);
  std::vector<std::uint32_t> goal(n);
  for (std::size_t i = 0; i < n; ++i) {
    start[i] = static_cast<std::uint32_t>(grid.index(problem.starts[i]));
    goal[i] = static_cast<std::uint32_t>(grid.index(problem.goals[i]));
    // A start on a forbidden cell has no BFS value; it counts 1 in the bound.
    result.lower_bound += static_cast<std::size_t>(
        h[i]->reachable(problem.starts[i]) ? h[i]->at(problem.starts[i]) : 1);
  }
  // Longest distance first: far agents are the hardest to route around the others.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return h[a]->at(start[a]) < h[b]->at(start[b]);
  });
  std::mt19937_64 rng(options.seed);
  detail::ReservationTable table(grid.size());
  std::vector<std::vector<std::uint32_t>> paths(n);
  const auto span = static_cast<std::uint32_t>(grid.width() + grid.height());
  std::vector<std::uint32_t> found;
  for (result.iterations = 1;; ++result.iterations) {
    table.clear();
    std::optional<std::size_t> failed;
    bool out_of_time = false;
    for (std::size_t k = 0; k < n && !failed; ++k) {
      const std::size_t a = order[k];
      if (Clock::now() > deadline) {
        failed = a;
        out_of_time = true;
        break;
      }
      const std::uint32_t rest_from = table.free_from(goal[a]);
      if (rest_from == detail::none) {
        failed = a;
        break;
      }
      auto blocked = [&](std::uint32_t u, std::uint32_t v, std::uint32_t t) {
        if (u != v && !problem.may_move(a, t)) return true;
        if (table.occupant(v, t + 1) != detail::none) return true;
        if (u != v) {
          const std::uint32_t other = table.occupant(v, t);
          if (other != detail::none && table.occupant(u, t + 1) == other) return true;
        }
        return false;
      };
      const std::int32_t d0 = h[a]->at(start[a]);
      const std::uint32_t dist =
          d0 < DistanceField::unreachable ? static_cast<std::uint32_t>(d0) : span;
      const std::uint32_t max_t = std::max(rest_from, table.horizon()) + dist + span + 64;
      const auto end =
          detail::space_time_astar(grid, start[a], goal[a], *h[a], problem.forbidden_of(a), blocked,
                                   rest_from, max_t, options.max_expansions, deadline, found);
      if (end == detail::SearchEnd::found) {
        paths[a] = found;
        table.reserve(static_cast<std::uint32_t>(a), paths[a]);
      } else {
        failed = a;
        out_of_time = end == detail::SearchEnd::out_of_time;
      }
    }
    if (!failed) {
      detail::finish(grid, paths, result);
      break;
    }
    if (out_of_time || Clock::now() > deadline) {
      result.status = MapfStatus::budget_exhausted;
      result.message = "no solution found within the time budget of " +
                       std::to_string(options.time_budget.count()) + " ms (" +
                       std::to_string(result.iterations) + " priority orders tried)";
      break;
    }
    // Restart: the agent that failed goes first; the others keep their order the first
    // time, then are shuffled.
    auto pos = std::find(order.begin(), order.end(), *failed);
    std::rotate(order.begin(), pos, pos + 1);
    if (result.iterations > 1) std::shuffle(order.begin() + 1, order.end(), rng);
  }
  result.milliseconds = detail::elapsed_ms(began);
  return result;
}

inline MapfResult solve_cbs(const Grid& grid, const MapfProblem& problem,
                            const MapfOptions& options) {
  using detail::Clock;
  const auto began = Clock::now();
  const auto deadline = began + options.time_budget;
  MapfResult result;
  std::vector<std::unique_ptr<DistanceField>> h;
  if (auto bad = detail::check_problem(grid, problem, &h)) {
    result.status = bad->first;
    result.message = bad->second;
    result.milliseconds = detail::elapsed_ms(began);
    return result;
  }
  const std::size_t n = problem.starts.size();
  const auto n_cells = static_cast<std::uint64_t>(grid.size());
  std::vector<std::uint32_t> start(n);
  std::vector<std::uint32_t> goal(n);
  for (std::size_t i = 0; i < n; ++i) {
    start[i] = static_cast<std::uint32_t>(grid.index(problem.starts[i]));
    goal[i] = static_cast<std::uint32_t>(grid.index(problem.goals[i]));
    result.lower_bound += static_cast<std::size_t>(
        h[i]->reachable(problem.starts[i]) ? h[i]->at(problem.starts[i]) : 1);
  }
  // A constraint: agent may not be at cell v at step t (u == none), or may not move u -> v
  // between steps t and t + 1.
  struct Constraint {
    std::uint32_t agent;
    std::uint32_t t;
    std::uint32_t u;
    std::uint32_t v;
  };
  struct Node {
    std::vector<Constraint> constraints;
    std::vector<std::vector<std::uint32_t>> paths;
    std::size_t cost = 0;
  };
  auto cost_of = [](const std::vector<std::uint32_t>& p) {
    std::size_t t = p.size() - 1;
    while (t > 0 && p[t - 1] == p.back()) --t;
    return t;
  };
  const auto span = static_cast<std::uint32_t>(grid.width() + grid.height());
  std::vector<std::uint32_t> found;
  bool out_of_time = false;
  // Low level: agent a's shortest path under the node's constraints.
  auto replan = [&](const std::vector<Constraint>& cs, std::size_t a) -> bool {
    std::unordered_set<std::uint64_t> vertex;
    std::unordered_set<std::uint64_t> edge;
    std::uint32_t rest_from = 0;
    std::uint32_t latest = 0;
    for (const Constraint& c : cs) {
      if (c.agent != a) continue;
      latest = std::max(latest, c.t + 1);
      if (c.u == detail::none) {
        vertex.insert(static_cast<std::uint64_t>(c.t) * n_cells + c.v);
        if (c.v == goal[a]) rest_from = std::max(rest_from, c.t + 1);
      } else {
        edge.insert((static_cast<std::uint64_t>(c.t) * n_cells + c.u) * n_cells + c.v);
      }
    }
    auto blocked = [&](std::uint32_t u, std::uint32_t v, std::uint32_t t) {
      if (u != v && !problem.may_move(a, t)) return true;
      if (!vertex.empty() && vertex.count(static_cast<std::uint64_t>(t + 1) * n_cells + v) != 0)
        return true;
      return !edge.empty() &&
             edge.count((static_cast<std::uint64_t>(t) * n_cells + u) * n_cells + v) != 0;
    };
    const std::int32_t d0 = h[a]->at(start[a]);
    const std::uint32_t dist =
        d0 < DistanceField::unreachable ? static_cast<std::uint32_t>(d0) : span;
    const auto end = detail::space_time_astar(
        grid, start[a], goal[a], *h[a], problem.forbidden_of(a), blocked, rest_from,
        latest + dist + span + 64, options.max_expansions, deadline, found);
    if (end == detail::SearchEnd::out_of_time) out_of_time = true;
    return end == detail::SearchEnd::found;
  };
  auto at = [](const std::vector<std::uint32_t>& p, std::size_t t) {
    return t < p.size() ? p[t] : p.back();
  };
  // The first conflict of a node: {a, b, t, kind, cell or from-cell of a, to-cell of a}.
  struct Conflict {
    std::size_t a, b;
    std::uint32_t t;
    bool is_edge;
    std::uint32_t u, v;
  };
  auto first_conflict = [&](const Node& node) -> std::optional<Conflict> {
    std::size_t len = 0;
    for (const auto& p : node.paths) len = std::max(len, p.size());
    std::unordered_map<std::uint32_t, std::size_t> where;
    for (std::size_t t = 0; t < len; ++t) {
      where.clear();
      for (std::size_t i = 0; i < n; ++i) {
        auto [it, fresh] = where.emplace(at(node.paths[i], t), i);
        if (!fresh)
          return Conflict{it->second,           i, static_cast<std::uint32_t>(t), false,
                          at(node.paths[i], t), 0};
      }
      if (t + 1 >= len) continue;
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t u = at(node.paths[i], t);
        const std::uint32_t v = at(node.paths[i], t + 1);
        if (u == v) continue;
        auto it = where.find(v);
        if (it != where.end() && it->second != i && at(node.paths[it->second], t + 1) == u)
          return Conflict{i, it->second, static_cast<std::uint32_t>(t), true, u, v};
      }
    }
    return std::nullopt;
  };

  std::vector<std::unique_ptr<Node>> pool;
  auto root = std::make_unique<Node>();
  root->paths.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!replan(root->constraints, i)) {
      result.status = MapfStatus::budget_exhausted;
      result.message = "no solution found within the budget (single-agent search)";
      result.milliseconds = detail::elapsed_ms(began);
      return result;
    }
    root->paths[i] = found;
    root->cost += cost_of(found);
  }
  using Entry = std::pair<std::size_t, std::size_t>;  // cost, node id (FIFO among equals)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  pool.push_back(std::move(root));
  open.push({pool.front()->cost, 0});
  while (!open.empty()) {
    if (Clock::now() > deadline || out_of_time || result.iterations >= options.max_cbs_nodes) {
      result.status = MapfStatus::budget_exhausted;
      result.message = "no solution found within the budget of " +
                       std::to_string(options.time_budget.count()) + " ms and " +
                       std::to_string(options.max_cbs_nodes) + " CBS nodes (" +
                       std::to_string(result.iterations) + " expanded)";
      result.milliseconds = detail::elapsed_ms(began);
      return result;
    }
    const std::size_t id = open.top().second;
    open.pop();
    ++result.iterations;
    Node& node = *pool[id];
    const auto conflict = first_conflict(node);
    if (!conflict) {
      detail::finish(grid, node.paths, result);
      result.milliseconds = detail::elapsed_ms(began);
      return result;
    }
    for (int side = 0; side < 2; ++side) {
      auto child = std::make_unique<Node>();
      child->constraints = node.constraints;
      const Conflict& c = *conflict;
      const std::size_t agent = side == 0 ? c.a : c.b;
      if (!c.is_edge) {
        child->constraints.push_back({static_cast<std::uint32_t>(agent), c.t, detail::none, c.u});
      } else if (side == 0) {
        child->constraints.push_back({static_cast<std::uint32_t>(agent), c.t, c.u, c.v});
      } else {
        child->constraints.push_back({static_cast<std::uint32_t>(agent), c.t, c.v, c.u});
      }
      if (!replan(child->constraints, agent)) continue;
      child->paths = node.paths;
      child->paths[agent] = found;
      for (const auto& p : child->paths) child->cost += cost_of(p);
      pool.push_back(std::move(child));
      open.push({pool.back()->cost, pool.size() - 1});
    }
    // The expanded node's paths are no longer needed.
    node.paths.clear();
    node.paths.shrink_to_fit();
  }
  result.status = MapfStatus::budget_exhausted;
  result.message = "no solution exists under the search's step bound";
  result.milliseconds = detail::elapsed_ms(began);
  return result;
}

}  // namespace tandem::grid
