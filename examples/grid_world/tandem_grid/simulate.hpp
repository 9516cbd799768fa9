// SPDX-License-Identifier: MIT
#pragma once
/// \file Running a plan in the grid world: targets from the plan, collision-free motion,
/// the DFA monitor, and the trace of CLI.md.
///
/// Each tick:
///  1. Work and events: an agent whose current assignment is a task and who stands in the
///     task's region works one step; an assignment completes when its plan step is the
///     next one (all earlier steps done, at an earlier tick) and every assignment of that
///     step is ready (a task worked `duration` steps, a visit stands in its region); all
///     assignments of one step complete at the same tick.
///  2. The letter of the tick (regions occupied by robots, tasks finished now) is read by
///     the DFA; the rejecting sink is a violation (the run stops and says so).
///  3. Targets: a robot goes to the place of its next assignment; while its step is not yet
///     due it may enter that region only if occupying it leaves the DFA state unchanged,
///     else it waits at the nearest cell outside ("staging"). Idle robots keep their place,
///     or leave a region whose occupation would change the DFA state. Regions whose
///     occupation would change the state ("unsafe" regions, which include every forbidden
///     one) are closed to every robot that has no business there. The human has no region
///     constraints (it makes no region true) and moves at its own speed.
///  4. Motion: when a target or a closed set changes, prioritized planning (`mapf.hpp`)
///     replans every agent from where it stands; agents follow their paths one cell per
///     tick. If no motion plan is found within its budget everyone waits a tick (always
///     collision-free) and planning is retried with another seed.
/// The run ends when the DFA accepts (satisfied) or with a failure message; it never runs
/// past `max_ticks`.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <tandem/automata/dfa.hpp>
#include <tandem/plan/plan.hpp>

#include "distance.hpp"
#include "grid.hpp"
#include "mapf.hpp"
#include "world.hpp"

namespace tandem::grid {

struct SimStep {
  std::vector<Cell> positions;     ///< per agent: robots, then the human
  std::vector<std::string> props;  ///< true at this step (vocabulary order)
  std::vector<std::string> events;
  std::optional<automata::State> state;  ///< DFA state after this letter (nullopt: the sink)
};

struct SimulationResult {
  bool satisfied = false;
  std::string failure;  ///< why not (empty when satisfied)
  std::vector<std::string> agents;
  std::vector<SimStep> steps;
  std::size_t makespan = 0;  ///< the last step's index
  std::size_t distance = 0;  ///< cells moved by all robots
  std::size_t motion_plans = 0;
  double milliseconds = 0;
};

struct SimulationOptions {
  /// 0: 3 x the plan's makespan + 4 (width + height) + 200.
  std::size_t max_ticks = 0;
  std::chrono::milliseconds motion_budget{1000};
  std::uint64_t seed = 1;
  /// Progress lines (every 200 ticks), when set.
  std::ostream* progress = nullptr;
};

/// Runs `plan` (made for `dfa` from time 0) in `world`.
SimulationResult simulate(const GridWorld& world, const automata::Dfa& dfa,
                          const plan::Plan<Cell>& plan, const SimulationOptions& options = {});

// Implementation

namespace detail {

struct Job {
  std::size_t step = 0;
  std::string prop;
  Cell place;
  int duration = 0;  ///< 0: a visit
  const Region* region = nullptr;
  int work = 0;
};

/// The nearest cell to `from` (BFS over free cells) with `ok(index)`.
template <class Ok>
std::optional<Cell> nearest(const Grid& g, Cell from, Ok&& ok) {
  std::vector<std::uint8_t> seen(g.size(), 0);
  std::deque<std::size_t> q{g.index(from)};
  seen[q.front()] = 1;
  std::array<std::size_t, 4> nb{};
  while (!q.empty()) {
    const std::size_t u = q.front();
    q.pop_front();
    if (ok(u)) return g.cell(u);
    const std::size_t n = g.neighbors(u, nb);
    for (std::size_t k = 0; k < n; ++k)
      if (seen[nb[k]] == 0) {
        seen[nb[k]] = 1;
        q.push_back(nb[k]);
      }
  }
  return std::nullopt;
}

}  // namespace detail

inline SimulationResult simulate(const GridWorld& world, const automata::Dfa& dfa,
                                 const plan::Plan<Cell>& plan, const SimulationOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  const Grid& g = world.grid();
  const Scenario& sc = world.scenario();
  const std::size_t n = world.agent_count();
  const std::size_t robots = sc.robots.size();
  SimulationResult res;
  for (std::size_t i = 0; i < n; ++i) res.agents.push_back(world.agent_name(i));
  const std::size_t max_ticks =
      options.max_ticks != 0 ? options.max_ticks
                             : 3 * static_cast<std::size_t>(std::max(0.0, plan.makespan)) +
                                   4 * static_cast<std::size_t>(g.width() + g.height()) + 200;

  // The assignments, per agent, in plan order.
  std::vector<std::deque<detail::Job>> jobs(n);
  std::vector<std::size_t> remaining(plan.steps.size(), 0);
  for (std::size_t k = 0; k < plan.steps.size(); ++k)
    for (const auto& a : plan.steps[k].assignments) {
      detail::Job j;
      j.step = k;
      j.prop = a.proposition;
      j.place = a.place;
      const TaskSpec* task = sc.task_spec(a.proposition);
      j.duration = task != nullptr ? task->duration : 0;
      j.region = world.region_of(a.proposition);
      if (j.region == nullptr || a.agent >= n) {
        res.failure = "the plan names an unknown proposition or agent";
        return res;
      }
      jobs[a.agent].push_back(j);
      ++remaining[k];
    }
  std::size_t next_step = 0;  // the first step not done
  while (next_step < remaining.size() && remaining[next_step] == 0) ++next_step;
  std::optional<std::size_t> last_event_tick;

  std::vector<Cell> pos(n);
  for (std::size_t i = 0; i < n; ++i) pos[i] = world.start(i);
  std::optional<automata::State> state = dfa.initial();
  const auto& vocab = world.propositions();

  // Regions whose occupation alone would move the DFA out of `s`.
  auto unsafe_regions = [&](automata::State s) {
    std::vector<std::string> out;
    for (const Region& r : sc.regions) {
      const auto next = dfa.successor(s, dfa.letter({r.name}));
      if (!next || *next != s) out.push_back(r.name);
    }
    return out;
  };
  auto in_regions = [&](Cell c, const std::vector<std::string>& names) {
    for (const std::string& name : names)
      if (sc.region(name)->contains(c)) return true;
    return false;
  };

  // Motion plan in force.
  std::vector<Path> paths;
  std::size_t path_from = 0;  // tick at which paths[i][0] holds
  std::vector<Cell> planned_goals;
  std::vector<std::vector<std::uint8_t>> planned_masks;
  std::size_t stuck = 0;
  std::uint64_t seed = options.seed;
  std::map<std::pair<std::size_t, std::vector<std::string>>, std::optional<Cell>> staging;

  for (std::size_t t = 0;; ++t) {
    SimStep step;
    step.positions = pos;
    // 1. Work, then completions.
    for (std::size_t i = 0; i < n; ++i) {
      if (jobs[i].empty()) continue;
      detail::Job& j = jobs[i].front();
      if (j.duration > 0 && j.region->contains(pos[i]) && j.work < j.duration) ++j.work;
    }
    auto ready = [&](std::size_t i) {
      if (jobs[i].empty()) return false;
      const detail::Job& j = jobs[i].front();
      return j.duration > 0 ? j.work >= j.duration : j.region->contains(pos[i]);
    };
    std::vector<std::string> finished_tasks;
    if (next_step < remaining.size() && (!last_event_tick || *last_event_tick < t)) {
      bool all = true;
      std::size_t count = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (!jobs[i].empty() && jobs[i].front().step == next_step) {
          ++count;
          all = all && ready(i);
        }
      if (all && count == remaining[next_step]) {
        for (std::size_t i = 0; i < n; ++i) {
          if (jobs[i].empty() || jobs[i].front().step != next_step) continue;
          const detail::Job& j = jobs[i].front();
          if (j.duration > 0) {
            finished_tasks.push_back(j.prop);
            step.events.push_back(world.agent_name(i) + " finished " + j.prop);
          } else {
            step.events.push_back(world.agent_name(i) + " reached " + j.prop);
          }
          jobs[i].pop_front();
        }
        remaining[next_step] = 0;
        last_event_tick = t;
        while (next_step < remaining.size() && remaining[next_step] == 0) ++next_step;
      }
    }
    // 2. The letter.
    for (const std::string& p : vocab) {
      bool on = false;
      if (world.is_task(p)) {
        on = std::find(finished_tasks.begin(), finished_tasks.end(), p) != finished_tasks.end();
      } else {
        const Region* r = sc.region(p);
        for (std::size_t i = 0; i < robots && !on; ++i) on = r->contains(pos[i]);
      }
      if (on) step.props.push_back(p);
    }
    state = dfa.successor(*state, dfa.letter(step.props));
    step.state = state;
    res.steps.push_back(std::move(step));
    if (!state) {
      res.failure = "the task was violated at step " + std::to_string(t) +
                    " (the DFA reached its rejecting sink)";
      break;
    }
    if (dfa.accepting(*state) && next_step >= remaining.size()) {
      res.satisfied = true;
      break;
    }
    if (t >= max_ticks) {
      res.failure = "the plan did not complete within " + std::to_string(max_ticks) + " steps";
      break;
    }
    if (options.progress != nullptr && t % 200 == 0 && t > 0)
      *options.progress << "simulate: step " << t << ", " << next_step << "/" << remaining.size()
                        << " plan steps done\n";

    // 3. Targets and closed regions.
    const std::vector<std::string> unsafe = unsafe_regions(*state);
    std::vector<std::string> soft = unsafe;
    if (next_step < plan.steps.size())
      for (const std::string& f : plan.steps[next_step].forbidden)
        if (sc.region(f) != nullptr && std::find(soft.begin(), soft.end(), f) == soft.end())
          soft.push_back(f);
    // The targets and closed cells of every agent, for a set of closed regions.
    auto targets = [&](const std::vector<std::string>& closed, std::vector<Cell>& goal,
                       std::vector<std::vector<std::uint8_t>>& mask) {
      const std::vector<std::uint8_t> closed_mask = world.region_mask(closed);
      goal.assign(n, Cell{});
      mask.assign(n, {});
      std::vector<int> rank(n, 2);  // goal-conflict order: due work, waiting work, idle
      for (std::size_t i = 0; i < n; ++i) {
        const bool human = world.is_human(i);
        std::vector<std::uint8_t> m = human ? std::vector<std::uint8_t>{} : closed_mask;
        // A robot may always leave the regions it stands in.
        if (!m.empty())
          for (const Region& r : sc.regions)
            if (r.contains(pos[i]))
              for (const Rect& rect : r.rects)
                for (int y = rect.y0; y <= rect.y1; ++y)
                  for (int x = rect.x0; x <= rect.x1; ++x) m[g.index(Cell{x, y})] = 0;
        if (jobs[i].empty()) {
          goal[i] = pos[i];
          if (!human && in_regions(pos[i], closed))
            if (auto out =
                    detail::nearest(g, pos[i], [&](std::size_t c) { return closed_mask[c] == 0; }))
              goal[i] = *out;
        } else {
          const detail::Job& j = jobs[i].front();
          const bool due = j.step == next_step;
          const bool harmless = human || !in_regions(j.place, closed);
          rank[i] = due ? 0 : 1;
          if (due || harmless) {
            goal[i] = j.region->contains(pos[i]) ? pos[i] : j.place;
            if (!m.empty())
              for (const Rect& rect : j.region->rects)
                for (int y = rect.y0; y <= rect.y1; ++y)
                  for (int x = rect.x0; x <= rect.x1; ++x) m[g.index(Cell{x, y})] = 0;
          } else {
            // Staging: the free cell outside the closed regions nearest the target.
            auto key = std::make_pair(g.index(j.place), closed);
            auto it = staging.find(key);
            if (it == staging.end()) {
              const DistanceField& f = world.field(j.place);
              std::optional<Cell> best;
              std::int32_t best_d = DistanceField::unreachable;
              for (std::size_t c = 0; c < g.size(); ++c)
                if (g.free(c) && closed_mask[c] == 0 && f.at(c) < best_d) {
                  best_d = f.at(c);
                  best = g.cell(c);
                }
              it = staging.emplace(std::move(key), best).first;
            }
            goal[i] = it->second ? *it->second : pos[i];
          }
        }
        mask[i] = std::move(m);
      }
      // Distinct goals: due work first, then waiting work, then idle agents.
      {
        std::vector<std::size_t> order(n);
        for (std::size_t i = 0; i < n; ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
        std::vector<std::uint8_t> taken(g.size(), 0);
        for (std::size_t i : order) {
          const std::size_t gi = g.index(goal[i]);
          if (taken[gi] == 0) {
            taken[gi] = 1;
            continue;
          }
          const Region* want = jobs[i].empty() ? nullptr : jobs[i].front().region;
          auto ok_in = [&](std::size_t c) {
            return taken[c] == 0 && (mask[i].empty() || mask[i][c] == 0) &&
                   (want == nullptr || want->contains(g.cell(c)));
          };
          auto ok_any = [&](std::size_t c) {
            return taken[c] == 0 && (mask[i].empty() || mask[i][c] == 0);
          };
          std::optional<Cell> alt = detail::nearest(g, goal[i], ok_in);
          if (!alt) alt = detail::nearest(g, goal[i], ok_any);
          if (alt) goal[i] = *alt;
          taken[g.index(goal[i])] = 1;
        }
      }
    };
    // Soft: every unsafe region is closed; hard: only those whose occupation is a violation.
    std::vector<std::string> hard;
    for (const Region& r : sc.regions)
      if (!dfa.successor(*state, dfa.letter({r.name}))) hard.push_back(r.name);
    if (next_step < plan.steps.size())
      for (const std::string& f : plan.steps[next_step].forbidden)
        if (sc.region(f) != nullptr && std::find(hard.begin(), hard.end(), f) == hard.end())
          hard.push_back(f);
    std::vector<Cell> goal;
    std::vector<std::vector<std::uint8_t>> mask;
    targets(soft, goal, mask);
    // 4. Motion.
    const bool same = !paths.empty() && goal == planned_goals && mask == planned_masks &&
                      t + 1 - path_from < paths.front().size();
    if (!same) {
      planned_goals = goal;
      planned_masks = mask;
      MapfProblem mp;
      mp.starts = pos;
      mp.goals = goal;
      mp.agent_forbidden = mask;
      mp.time_offset = t;
      mp.speeds.resize(n, 1.0);
      for (std::size_t i = 0; i < n; ++i) mp.speeds[i] = world.speed(i);
      MapfOptions mo;
      mo.time_budget = options.motion_budget;
      mo.seed = seed;
      MapfResult r = solve_prioritized(g, mp, mo);
      ++res.motion_plans;
      if (r.status == MapfStatus::unreachable && hard.size() < soft.size()) {
        // A closed region cuts a robot off: keep only the regions that must stay closed.
        targets(hard, mp.goals, mp.agent_forbidden);
        r = solve_prioritized(g, mp, mo);
        ++res.motion_plans;
      }
      if (!r) {
        // Nobody moves this tick; try again (another seed) next tick.
        paths.clear();
        ++seed;
        if (++stuck > 50) {
          res.failure = "the robots are stuck: " + r.message;
          break;
        }
        continue;
      }
      stuck = 0;
      paths = std::move(r.paths);
      path_from = t;
    }
    const std::size_t k = t + 1 - path_from;
    for (std::size_t i = 0; i < n; ++i) {
      const Cell next = k < paths[i].size() ? paths[i][k] : paths[i].back();
      if (i < robots && next != pos[i]) ++res.distance;
      pos[i] = next;
    }
  }
  res.makespan = res.steps.empty() ? 0 : res.steps.size() - 1;
  res.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - began).count();
  return res;
}

}  // namespace tandem::grid
