// SPDX-License-Identifier: MIT
#pragma once
/// \file Prioritized planning (PP) with restarts: the fast first try of the motion layer.
///
/// Agents are planned one after another by the space-time A* (space_time_search.hpp) over
/// a reservation table of the paths already planned (vertex and swap conflicts; an agent
/// that has reached its goal for good occupies it for ever after). Shortest distance first.
/// When an agent finds no path, the search restarts with that agent first and the others
/// reshuffled, until the time budget (or `max_restarts`) ends. Agents already at their goals
/// are planned like the others, so they step aside for the agents before them and come back.
/// PP is fast and near-optimal on open maps, but incomplete: it can fail on solvable
/// instances and can never prove that none exists (lacam.hpp can).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "../grid.hpp"
#include "instance.hpp"
#include "problem.hpp"
#include "reservation_table.hpp"
#include "space_time_search.hpp"

namespace tandem::grid {

/// Prioritized planning with restarts (see the file comment).
MapfResult solve_prioritized(const Grid& grid, const MapfProblem& problem,
                             const MapfOptions& options = {});

namespace detail {

/// One run of prioritized planning in `order` on a prepared instance: the paths, or the
/// agent that found none (and whether a budget, the deadline or the expansions, ended its
/// search rather than the search space).
struct PpAttempt {
  std::optional<std::size_t> failed;
  bool out_of_time = false;
};

inline PpAttempt plan_in_order(const Instance& inst, const std::vector<std::size_t>& order,
                               ReservationTable& table,
                               std::vector<std::vector<std::uint32_t>>& paths,
                               std::size_t max_expansions, Clock::time_point deadline,
                               std::size_t* budget = nullptr) {
  const Grid& grid = inst.grid();
  const auto span = static_cast<std::uint32_t>(grid.width() + grid.height());
  std::vector<std::uint32_t> found;
  for (std::size_t a : order) {
    if (Clock::now() > deadline) return {a, true};
    const std::uint32_t rest_from = table.free_from(inst.goal(a));
    if (rest_from == none) return {a, false};
    auto blocked = [&](std::uint32_t u, std::uint32_t v, std::uint32_t t) {
      if (u != v && !inst.may_move(a, t)) return true;
      return table.blocked(u, v, t);
    };
    const auto dist = static_cast<std::uint32_t>(inst.dist(a, inst.start(a)));
    const std::uint32_t max_t = std::max(rest_from, table.horizon()) + dist + span + 64;
    // `budget`: what is left of the expansions of every search of this call.
    const std::size_t cap = budget == nullptr ? max_expansions : std::min(max_expansions, *budget);
    std::size_t used = 0;
    const auto end =
        space_time_astar(grid, inst.start(a), inst.goal(a), inst.field(a), inst.forbidden_mask(a),
                         blocked, rest_from, max_t, cap, deadline, found, &used);
    if (budget != nullptr) *budget -= std::min(*budget, used);
    const bool spent = budget != nullptr && cap < max_expansions && used > cap;
    if (end != SearchEnd::found) return {a, end == SearchEnd::out_of_time || spent};
    paths[a] = found;
    table.reserve(static_cast<std::uint32_t>(a), paths[a]);
  }
  return {};
}

/// Prioritized planning with restarts on a prepared instance, until `deadline`,
/// `max_restarts` orders (0: no limit) or `max_total_expansions` states expanded over all
/// its searches (0: no limit; the same input then gives the same answer on any machine
/// unless the deadline comes first); the agents that found no path go to `failed`.
inline MapfResult prioritized(const Instance& inst, const MapfOptions& options,
                              Clock::time_point began, Clock::time_point deadline,
                              std::size_t max_restarts = 0,
                              std::vector<std::size_t>* failed = nullptr,
                              std::size_t max_total_expansions = 0) {
  MapfResult result;
  result.solver = "pp";
  result.lower_bound = inst.lower_bound();
  const std::size_t n = inst.agents();
  // Shortest distance first: near agents are done (and parked) early, far ones route
  // around them.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return inst.dist(a, inst.start(a)) < inst.dist(b, inst.start(b));
  });
  std::mt19937_64 rng(options.seed);
  ReservationTable table(inst.grid().size());
  std::vector<std::vector<std::uint32_t>> paths(n);
  std::size_t left = max_total_expansions;
  std::size_t* budget = max_total_expansions == 0 ? nullptr : &left;
  for (result.iterations = 1;; ++result.iterations) {
    table.clear();
    const PpAttempt attempt =
        plan_in_order(inst, order, table, paths, options.max_expansions, deadline, budget);
    if (attempt.failed && !attempt.out_of_time && failed != nullptr &&
        std::find(failed->begin(), failed->end(), *attempt.failed) == failed->end())
      failed->push_back(*attempt.failed);
    if (!attempt.failed) {
      finish(inst.grid(), std::move(paths), result);
      result.first_solution_ms = elapsed_ms(began);
      result.first_sum_of_costs = result.sum_of_costs;
      break;
    }
    if (attempt.out_of_time || Clock::now() > deadline || (budget != nullptr && left == 0) ||
        (max_restarts != 0 && result.iterations >= max_restarts)) {
      result.status = MapfStatus::budget_exhausted;
      result.message = "no solution found within the time budget of " +
                       std::to_string(options.time_budget.count()) + " ms (" +
                       std::to_string(result.iterations) + " priority orders tried)";
      break;
    }
    // Restart: the agent that failed goes first; the others keep their order the first
    // time, then are shuffled.
    auto pos = std::find(order.begin(), order.end(), *attempt.failed);
    std::rotate(order.begin(), pos, pos + 1);
    if (result.iterations > 1) std::shuffle(order.begin() + 1, order.end(), rng);
  }
  result.milliseconds = elapsed_ms(began);
  return result;
}

}  // namespace detail

// Implementation

inline MapfResult solve_prioritized(const Grid& grid, const MapfProblem& problem,
                                    const MapfOptions& options) {
  const auto began = detail::Clock::now();
  const detail::Instance inst(grid, problem);
  if (!inst.ok()) return detail::early_result(inst, began);
  return detail::prioritized(inst, options, began, began + options.time_budget);
}

}  // namespace tandem::grid
