// SPDX-License-Identifier: MIT
#pragma once
/// \file The motion layer's default solver, and every solver by name.
///
/// `solve_mapf` is what the grid world plans motion with: prioritized planning first, on a
/// short leash (fast and near-optimal where it succeeds), then LaCAM* (complete: it finds a
/// solution whenever one exists and proves it when none does) with the rest of the budget.
/// When PP fails, the agents it could not route are checked first against the agents in
/// their way (blocking.hpp): a pair with no joint solution even alone proves that none
/// exists, and `MapfResult::blocked` says who blocks whom. Anytime
/// (`MapfOptions::anytime`), the first solution is improved by large-neighbourhood search
/// (lns.hpp) until the budget ends.
///
/// | name      | function            | gives                                             |
/// |-----------|---------------------|---------------------------------------------------|
/// | `default` | `solve_mapf`        | PP, then LaCAM*; complete; anytime by LNS         |
/// | `pp`      | `solve_prioritized` | prioritized planning with restarts; incomplete    |
/// | `lacam`   | `solve_lacam`       | LaCAM*; complete; anytime                         |
/// | `eecbs`   | `solve_eecbs`       | sum of costs within `suboptimality` x optimal     |
/// | `cbs`     | `solve_cbs`         | optimal sum of costs (EECBS with the bound 1)     |

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../grid.hpp"
#include "blocking.hpp"
#include "eecbs.hpp"
#include "instance.hpp"
#include "lacam.hpp"
#include "lns.hpp"
#include "prioritized.hpp"
#include "problem.hpp"

namespace tandem::grid {

/// The default solver (see the file comment).
MapfResult solve_mapf(const Grid& grid, const MapfProblem& problem,
                      const MapfOptions& options = {});

using MapfSolver = MapfResult (*)(const Grid&, const MapfProblem&, const MapfOptions&);

/// The solver called `name` (see the table), or nullopt.
std::optional<MapfSolver> find_solver(std::string_view name);

/// The names `find_solver` knows, default first.
std::vector<std::string_view> solver_names();

namespace detail {

/// The states PP's first try may expand in all: eight per unit of the lower bound and a
/// hundred per agent, within [50 k, 200 k]. Where PP succeeds it needs 3-5 per unit
/// (bench_mapf: random-32-32-10 k=150 11 k, warehouse k=100 37 k, den312d k=100 21 k);
/// 200 k is 0.2-0.5 s of searching on this machine, a cap on what a failing first try costs.
inline std::size_t pp_leash(const Instance& inst) {
  const std::size_t want = 8 * inst.lower_bound() + 100 * inst.agents();
  return std::clamp<std::size_t>(want, 50'000, 200'000);
}

}  // namespace detail

// Implementation

inline MapfResult solve_mapf(const Grid& grid, const MapfProblem& problem,
                             const MapfOptions& options) {
  using detail::Clock;
  const auto began = Clock::now();
  const auto deadline = began + options.time_budget;
  const detail::Instance inst(grid, problem);
  if (!inst.ok()) return detail::early_result(inst, began);
  // PP's leash: three priority orders and a number of expanded states (the same input
  // gives the same first try on a loaded machine as on an idle one); the wall clock, a
  // quarter of the budget and at most 500 ms, is only the outer bound.
  const auto leash =
      std::min<Clock::duration>(options.time_budget / 4, std::chrono::milliseconds(500));
  std::vector<std::size_t> failed;
  MapfResult r =
      detail::prioritized(inst, options, began, began + leash, 3, &failed, detail::pp_leash(inst));
  if (!r) {
    const std::size_t tried = r.iterations;
    // The agents PP could not route: does one of them and an agent in its way have no
    // joint solution even alone? Then neither has the instance (a fifth of the budget).
    const std::vector<Blocking> blocked = detail::find_blocking(
        inst, failed, 200'000, std::min(deadline, Clock::now() + options.time_budget / 5));
    if (!blocked.empty()) {
      r.status = MapfStatus::unsolvable;
      r.message = "no solution exists: " + detail::describe(blocked);
      r.blocked = blocked;
      r.solver = "pair search";
      r.milliseconds = detail::elapsed_ms(began);
      return r;
    }
    MapfOptions first = options;
    first.anytime = false;  // the refinement below is LNS
    detail::Lacam search(inst, first, began, deadline);
    r = search.run();
    r.iterations += tried;
    if (r.status == MapfStatus::unsolvable && inst.agents() <= 64) {
      // LaCAM exhausted the configurations: name the agents if a pair alone shows it.
      std::vector<std::size_t> all(inst.agents());
      for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
      r.blocked = detail::find_blocking(inst, all, 200'000,
                                        std::min(deadline, Clock::now() + options.time_budget / 5));
      if (!r.blocked.empty()) r.message += " (" + detail::describe(r.blocked) + ")";
    }
  }
  if (r && options.anytime && detail::Clock::now() < deadline) {
    // Anytime: large-neighbourhood search on the first solution until the budget ends.
    std::vector<std::vector<std::uint32_t>> paths(inst.agents());
    for (std::size_t i = 0; i < inst.agents(); ++i)
      for (Cell c : r.paths[i]) paths[i].push_back(static_cast<std::uint32_t>(grid.index(c)));
    detail::Lns lns(inst, paths, options.seed);
    lns.run(deadline);
    if (lns.sum_of_costs() < r.sum_of_costs) {
      detail::finish(grid, lns.paths(), r);
      r.solver += "+lns";
    }
    r.iterations += lns.iterations();
  }
  r.milliseconds = detail::elapsed_ms(began);
  return r;
}

inline std::optional<MapfSolver> find_solver(std::string_view name) {
  if (name == "default") return &solve_mapf;
  if (name == "pp") return &solve_prioritized;
  if (name == "lacam") return &solve_lacam;
  if (name == "eecbs") return &solve_eecbs;
  if (name == "cbs") return &solve_cbs;
  return std::nullopt;
}

inline std::vector<std::string_view> solver_names() {
  return {"default", "pp", "lacam", "eecbs", "cbs"};
}

}  // namespace tandem::grid
