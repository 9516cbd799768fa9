// SPDX-License-Identifier: MIT
#pragma once
/// \file The executor's state (simulate.hpp): what a run knows between ticks, the caches by
/// closed set, and what each agent waits for. One `Executor` runs one simulation; its
/// phases are defined in executor_replan.hpp (taking on a plan, replanning),
/// executor_targets.hpp (targets and closed regions), executor_motion.hpp (motion, the
/// shield, the stuck check) and simulate.hpp (the tick loop, work and the trace).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <tandem/automata/dfa.hpp>
#include <tandem/plan/disturbance.hpp>
#include <tandem/plan/execution.hpp>
#include <tandem/plan/mission.hpp>
#include <tandem/plan/plan.hpp>
#include <tandem/plan/preferences.hpp>

#include "distance.hpp"
#include "grid.hpp"
#include "map_search.hpp"
#include "mapf.hpp"
#include "motion_schedule.hpp"
#include "simulation_options.hpp"
#include "world.hpp"

namespace tandem::grid::detail {

/// "agent 3" in a motion message -> the agent's name.
inline std::string name_agents(std::string message, const std::vector<std::string>& names) {
  for (std::size_t i = names.size(); i-- > 0;) {
    const std::string key = "agent " + std::to_string(i);
    for (std::size_t p = message.find(key); p != std::string::npos; p = message.find(key, p)) {
      const std::size_t end = p + key.size();
      if (end < message.size() && message[end] >= '0' && message[end] <= '9') {
        p = end;
        continue;
      }
      message.replace(p, key.size(), names[i]);
      p += names[i].size();
    }
  }
  return message;
}

/// What an agent's forbidden cells are made of: the regions closed to it (none: no cell is
/// forbidden), but the regions it stands in (by index) and one cell (its goal).
struct Forbidden {
  std::uint64_t closed = 0;
  std::vector<std::size_t> inside;
  std::size_t open_cell = 0;
  bool operator==(const Forbidden&) const = default;
};

/// One assignment an agent still has to do.
struct Job {
  std::size_t step = 0;
  std::string prop;
  Cell place;
  int need = 0;  ///< ticks of work (0: a visit)
  const Region* region = nullptr;
  std::uint64_t region_bit = 0;  ///< the region's bit in the execution's letters (0: none)
  std::uint64_t prop_bit = 0;
};

/// One run of the executor: its state between ticks (plain members: it lives inside
/// `simulate` only), the per-tick values its phases hand on, and the phases.
struct Executor {
  using Clock = std::chrono::steady_clock;
  using Letter = plan::Execution::Letter;

  Executor(const GridWorld& w, const plan::Plan<Cell>& first_plan, const SimulationOptions& o);
  /// The whole run, from `start_mission` in its states and `first_plan`.
  SimulationResult run(const plan::Mission& start_mission, const plan::Plan<Cell>& first_plan);

  // The phases of a tick (false: the run ends, `res` says why).
  bool complete(std::size_t t);            ///< 1. work, completions, the trace (simulate.hpp)
  bool replan_phase(std::size_t t);        ///< 2. replanning (executor_replan.hpp)
  void choose_targets();                   ///< 3. targets, closed regions (executor_targets.hpp)
  bool plan_motion(std::size_t t);         ///< 4. motion (executor_motion.hpp)
  bool move(std::size_t t);                ///< 5. the move, the shield (executor_motion.hpp)
  void replan_after_delay(std::size_t t);  ///< a delay that makes the plan late
  bool keeps_going(std::size_t t);         ///< the stuck check (executor_motion.hpp)

  // Taking on a plan, replanning (executor_replan.hpp).
  std::string adopt(plan::Mission mission, const plan::Plan<Cell>& p);
  plan::Situation<Cell> situation_at(plan::Mission mission, std::size_t at) const;
  std::string switch_to(plan::Mission mission, const plan::Plan<Cell>& p, std::size_t at);
  std::string replan_at(plan::Mission mission, std::size_t at, const std::string& why);

  // Regions, areas and masks, cached by closed set (below).
  Letter occupied_letter(const std::vector<Cell>& at) const;
  const std::shared_ptr<const std::vector<std::uint8_t>>& closed_mask(Letter closed);
  const Areas& areas(Letter closed);
  std::int32_t area_of(const Areas& lab, Cell c) const;
  std::optional<Cell> staging_cell(Cell target, Letter closed, std::int32_t in_area);
  bool forbids(const Forbidden& f, std::size_t c) const;
  std::vector<std::uint8_t> mask_cells(const Forbidden& f);
  bool in_named_region(std::size_t c) const;
  void clear_caches();
  /// Per agent, the heuristic field of its goal avoiding its forbidden cells (null: none
  /// forbidden, the solver's shared field serves), kept while goal and mask stay.
  std::vector<std::shared_ptr<const DistanceField>> heuristic_fields();
  // Stepping aside (executor_targets.hpp).
  bool passes(std::size_t a, const std::vector<Cell>& goals, const std::vector<Forbidden>& masks,
              std::size_t c) const;
  std::optional<Cell> aside_cell(std::size_t k, std::size_t a, const std::vector<Cell>& goals,
                                 const std::vector<Forbidden>& masks) const;
  /// What each agent with work waits for (the stop messages).
  std::string describe_waits() const;

  const GridWorld& world;
  const Grid& g;
  const Scenario& sc;
  const SimulationOptions& options;
  const std::size_t n, robots;
  const Clock::time_point began = Clock::now();
  SimulationResult res;
  const plan::Disturbances& dist;
  std::size_t max_ticks = 0;
  plan::DisturbanceRun disturbance;
  plan::Preferences preferences;
  const std::vector<std::string>& vocab;
  std::optional<plan::Execution> ex;
  plan::Plan<Cell> current;
  std::vector<std::deque<Job>> jobs;
  std::vector<int> work;  // ticks worked in a row in the current job's region
  // Region bits in the execution's letters, by region index.
  std::vector<Letter> region_bit;
  std::vector<Cell> pos;
  // Caches by closed set, built once each and kept while the letters mean the same
  // regions (`adopt` empties them when a new plan gives the regions other bits).
  // The closed regions' cells, as a mask by cell index (the motion layer's form).
  std::map<Letter, std::shared_ptr<const std::vector<std::uint8_t>>> mask_cache;
  // The connected areas of the open map (free cells outside the closed regions), per
  // closed set: a robot waits, and looks for a goal, only where it can get to.
  std::map<Letter, Areas> areas_cache;
  std::map<std::tuple<std::size_t, Letter, std::int32_t>, std::optional<Cell>> staging;

  MotionSchedule motion;
  std::vector<Cell> planned_goals;
  std::vector<std::vector<std::uint8_t>> planned_masks;  // as the motion layer took them
  std::vector<Forbidden> planned_forbidden;              // what they were made of
  // Per agent: the goal and forbidden cells of its kept heuristic field, and the field.
  std::vector<std::pair<std::pair<std::size_t, Forbidden>, std::shared_ptr<const DistanceField>>>
      kept_field;
  std::uint64_t seed;
  std::size_t failed_motion = 0, quiet_ticks = 0, last_replan = 0;
  std::vector<std::size_t> blocked;
  // Whom each agent waited for at its last blocked move (the dependency or the cell's
  // holder), and whether the shield held it back.
  std::vector<std::optional<std::size_t>> blocker;
  std::vector<char> shielded;
  // Where an idle robot waits after stepping out of another's way (none: where it stands).
  std::vector<std::optional<Cell>> aside;
  double lateness = 0.0;
  std::optional<Clock::time_point> last_progress;  // the last progress line's time
  bool replan_now = false;
  std::string replan_why;

  // This tick's values, handed from phase to phase.
  Letter regions_now = 0;  // regions occupied by robots at the tick
  bool on_plan = true;     // the letter read keeps to the plan
  bool progressed = false, working = false;
  Letter all_regions = 0, closed_now = 0;
  std::vector<Cell> goal;
  std::vector<Forbidden> mask;  // the cells each agent may not enter
  std::vector<int> rank;        // goal conflicts: open work first, then waiting, then idle
  std::vector<std::int32_t> area;
  std::vector<Letter> closed_to;
  std::vector<const Areas*> lab_of;
  bool new_goals = false;
  std::vector<char> held;  // held by a delay
  bool moved = false;
};

// Implementation

inline Executor::Executor(const GridWorld& w, const plan::Plan<Cell>& first_plan,
                          const SimulationOptions& o)
    : world(w),
      g(w.grid()),
      sc(w.scenario()),
      options(o),
      n(w.agent_count()),
      robots(w.scenario().robots.size()),
      dist(o.disturbances),
      max_ticks(o.max_ticks),
      disturbance(o.disturbances, n, sc.human ? std::optional<std::size_t>(n - 1) : std::nullopt),
      preferences(o.preferences),
      vocab(w.propositions()),
      jobs(n),
      work(n, 0),
      region_bit(sc.regions.size(), 0),
      pos(n),
      kept_field(n),
      seed(o.seed),
      blocked(n, 0),
      blocker(n),
      shielded(n, 0),
      aside(n) {
  for (std::size_t i = 0; i < n; ++i) res.agents.push_back(world.agent_name(i));
  res.planned_makespan = res.final_planned_makespan = first_plan.makespan;
  res.plans.emplace_back(0, first_plan);
  if (max_ticks == 0) {
    double base = 3.0 * std::max(0.0, first_plan.makespan) + 4.0 * (g.width() + g.height()) + 200;
    if (dist.stops.probability > 0.0)
      base *= 1.0 + 2.0 * dist.stops.probability * static_cast<double>(dist.stops.ticks);
    if (dist.human_pace < 1.0) base /= dist.human_pace;
    for (const auto& s : dist.slowdowns) base += static_cast<double>(s.until - s.from);
    for (const auto& ov : dist.overruns) base += 4.0 * static_cast<double>(ov.extra);
    max_ticks = static_cast<std::size_t>(std::min(base, 1e8));
  }
  for (std::size_t i = 0; i < n; ++i) pos[i] = world.start(i);
}

inline Executor::Letter Executor::occupied_letter(const std::vector<Cell>& at) const {
  Letter l = 0;
  for (std::size_t r = 0; r < sc.regions.size(); ++r) {
    if (region_bit[r] == 0) continue;
    for (std::size_t i = 0; i < robots; ++i)
      if (sc.regions[r].contains(at[i])) {
        l |= region_bit[r];
        break;
      }
  }
  return l;
}

inline const std::shared_ptr<const std::vector<std::uint8_t>>& Executor::closed_mask(
    Letter closed) {
  auto it = mask_cache.find(closed);
  if (it != mask_cache.end()) return it->second;
  std::vector<std::string> names;
  for (std::size_t r = 0; r < sc.regions.size(); ++r)
    if ((region_bit[r] & closed) != 0) names.push_back(sc.regions[r].name);
  return mask_cache
      .emplace(closed, std::make_shared<const std::vector<std::uint8_t>>(world.region_mask(names)))
      .first->second;
}

inline const Areas& Executor::areas(Letter closed) {
  auto it = areas_cache.find(closed);
  if (it != areas_cache.end()) return it->second;
  return areas_cache.emplace(closed, Areas(g, closed == 0 ? nullptr : closed_mask(closed)))
      .first->second;
}

inline std::int32_t Executor::area_of(const Areas& lab, Cell c) const {
  if (lab.at(g.index(c)) >= 0) return lab.at(g.index(c));
  // Inside a closed region (it may leave): the area of the nearest open cell.
  auto near = nearest(g, c, [&](std::size_t x) { return lab.at(x) >= 0; });
  return near ? lab.at(g.index(*near)) : -1;
}

/// Staging: the cell of `in_area` nearest to `target` (by moves over free cells; ties to the
/// lowest cell index).
inline std::optional<Cell> Executor::staging_cell(Cell target, Letter closed,
                                                  std::int32_t in_area) {
  auto key = std::make_tuple(g.index(target), closed, in_area);
  auto it = staging.find(key);
  if (it != staging.end()) return it->second;
  const auto& lab = areas(closed);
  const std::optional<Cell> best =
      nearest_lowest(g, target, [&](std::size_t c) { return lab.at(c) == in_area; });
  return staging.emplace(key, best).first->second;
}

/// A robot's forbidden cells: the closed regions', but those of the regions it stands in
/// and its goal cell (none when nothing is closed to it).
inline bool Executor::forbids(const Forbidden& f, std::size_t c) const {
  if (f.closed == 0 || c == f.open_cell) return false;
  const Cell at = g.cell(c);
  for (std::size_t r : f.inside)
    if (sc.regions[r].contains(at)) return false;
  for (std::size_t r = 0; r < sc.regions.size(); ++r)
    if ((region_bit[r] & f.closed) != 0 && sc.regions[r].contains(at)) return true;
  return false;
}

inline std::vector<std::uint8_t> Executor::mask_cells(const Forbidden& f) {
  std::vector<std::uint8_t> m;
  if (f.closed == 0) return m;
  m = *closed_mask(f.closed);
  for (std::size_t r : f.inside)
    for (const Rect& rect : sc.regions[r].rects)
      for (int y = rect.y0; y <= rect.y1; ++y)
        for (int x = rect.x0; x <= rect.x1; ++x) m[g.index(Cell{x, y})] = 0;
  m[f.open_cell] = 0;
  return m;
}

/// Is cell `c` in a region the execution's letters name?
inline bool Executor::in_named_region(std::size_t c) const {
  const Cell at = g.cell(c);
  for (std::size_t r = 0; r < sc.regions.size(); ++r)
    if (region_bit[r] != 0 && sc.regions[r].contains(at)) return true;
  return false;
}

inline void Executor::clear_caches() {
  mask_cache.clear();
  areas_cache.clear();
  staging.clear();
  planned_forbidden.clear();  // its letters meant other regions
  for (auto& k : kept_field) k = {};
}

inline std::vector<std::shared_ptr<const DistanceField>> Executor::heuristic_fields() {
  std::vector<std::shared_ptr<const DistanceField>> fields(n);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (i >= planned_masks.size() || planned_masks[i].empty()) continue;
    auto key = std::make_pair(g.index(goal[i]), planned_forbidden[i]);
    if (!kept_field[i].second || kept_field[i].first != key) {
      kept_field[i].second.reset();  // the old one goes before the new one is made
      kept_field[i] = {std::move(key),
                       std::make_shared<const DistanceField>(g, goal[i], &planned_masks[i])};
    }
    fields[i] = kept_field[i].second;
    any = true;
  }
  if (!any) fields.clear();
  return fields;
}

inline std::string Executor::describe_waits() const {
  std::string s;
  const Letter now_l = occupied_letter(pos);
  for (std::size_t i = 0; i < n; ++i) {
    if (jobs[i].empty()) continue;
    const Job& j = jobs[i].front();
    std::string why;
    const Letter closed = ex->closed(now_l, j.region_bit | j.prop_bit);
    if ((closed & (j.region_bit | j.prop_bit)) != 0) {
      std::vector<std::string> before;
      for (std::size_t k = 0; k < j.step; ++k)
        if (!ex->done(k))
          for (const auto& a : current.steps[k].assignments) before.push_back(a.proposition);
      std::string list;
      for (const auto& b : before) list += (list.empty() ? "" : ", ") + b;
      why = world.agent_name(i) + " waits to make " + j.prop + " true until the task allows it" +
            (list.empty() ? "" : " (steps before it not done: " + list + ")");
    } else if (blocked[i] > 0) {
      why = world.agent_name(i) + " is blocked on its way to " + j.prop;
      if (shielded[i] != 0)
        why += " (held back: moving now would take the task off the plan)";
      else if (blocker[i])
        why += " by " + world.agent_name(*blocker[i]) + " at " + to_string(pos[*blocker[i]]);
    } else if (!motion.empty() && motion.more(i)) {
      why = world.agent_name(i) + " is on its way to " + j.prop;
    } else {
      // Not "cannot reach": a motion search that ran out of time proves nothing, and one
      // that proved unreachability says so in its own message, which comes first.
      why = world.agent_name(i) + " has no motion plan to " + j.prop;
    }
    s += (s.empty() ? "" : "; ") + why;
  }
  return s.empty() ? std::string("no agent has work left") : s;
}

}  // namespace tandem::grid::detail
