// SPDX-License-Identifier: MIT
#pragma once
/// \file The anytime strategy (the default of the `tandem` tool): greedy, then improved by
/// rollouts, large-neighbourhood search and a bounded exact search within a budget.
///
/// 1. Greedy (the paper's Algorithm 1) gives the first plan: the anytime plan is never
///    worse than greedy's, and exists whenever greedy's does.
/// 2. Rollouts (the pilot method): from the start, each of the `width` best next steps
///    (greedy's ranking under the Cost policy) is completed by greedy, and the one whose
///    completed plan is best is taken; then the same from there, until the task accepts.
///    This is what fixes greedy's typical losses: it sends the nearest robot to the
///    nearest goal and the same robot on to a far one while another stays idle, where a
///    rollout sees that starting every robot at once ends sooner. It also gets around
///    greedy's dead ends (`F c & F d & G(c -> G c)`), since a first step whose completion
///    fails is never taken.
/// 3. Large-neighbourhood search: the best plan so far is cut at a seeded random step, a
///    different step is taken there, greedy completes it, and the result is kept when it is
///    better; until `patience` tries in a row improve nothing.
/// 4. The exact phase: the optimal strategy's A*, seeded with the best plan so far, for at
///    most `exact_nodes` expansions in what is left of the time budget: on small instances
///    it finds the optimum (or proves the plan is one, `Plan::proven_optimal`), on large
///    ones the budget ends it and the best plan stands.
/// Complete plans are compared as the optimal strategy compares them: least makespan, then
/// least travel. Budgets: `max_rollouts` completions (deterministic: the same plan on every
/// machine) and `max_seconds` of wall time (a bound that holds whatever the instance; when it
/// is what ends the search, a faster machine may find a better plan). `Plan::lower_bound` is
/// the optimal strategy's admissible bound at the start (when the budget leaves time to
/// compute it, else the start time), `Plan::expanded` the completions made.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tandem/plan/detail/engine.hpp>
#include <tandem/plan/detail/split_mix.hpp>
#include <tandem/plan/greedy.hpp>
#include <tandem/plan/optimal.hpp>
#include <tandem/plan/plan.hpp>

namespace tandem::plan {

struct Anytime {
  /// Wall-clock budget from the start (greedy's first plan is always completed, even past it).
  double max_seconds = 0.04;
  std::size_t max_rollouts = 2000;  ///< greedy completions, at most
  std::size_t width = 6;            ///< next steps tried at each rollout decision
  std::size_t patience = 64;        ///< search tries in a row without improvement before stopping
  std::uint64_t seed = 1;           ///< of the neighbourhood search
  std::size_t max_candidates = 64;  ///< as Greedy::max_candidates
  /// The exact phase: A* expansions at most (0: no exact phase), within what is left of
  /// `max_seconds`.
  std::size_t exact_nodes = 5000;
};

namespace detail {

template <class W, class C, class V>
Plan<typename W::Place> run(const Engine<W>& e, typename Engine<W>::Node root, const C& cost,
                            const Anytime& options, V& vis, Plan<typename W::Place> plan) {
  using Node = typename Engine<W>::Node;
  using Step = typename Engine<W>::Step;
  using Place = typename W::Place;
  using Clock = std::chrono::steady_clock;
  constexpr double eps = 1e-9;
  const auto started = Clock::now();
  const auto deadline =
      started + std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(std::max(0.0, options.max_seconds)));
  Greedy greedy;
  greedy.max_candidates = options.max_candidates;

  struct Best {
    bool found = false;
    std::vector<Step> steps;
    std::vector<PlanStep<Place>> plan_steps;
    double makespan = infinity, travel = infinity;
  } best;
  auto better = [&](double makespan, double travel) {
    if (!best.found) return true;
    if (makespan < best.makespan - eps) return true;
    return makespan < best.makespan + eps && travel < best.travel - eps;
  };
  std::size_t rollouts = 0;
  std::string ended;
  auto out_of_budget = [&]() {
    if (!ended.empty()) return true;
    if (rollouts >= options.max_rollouts)
      ended = "its rollout budget (" + std::to_string(options.max_rollouts) + " plans)";
    else if (Clock::now() > deadline)
      ended = "its time budget (" + std::to_string(options.max_seconds) + " s)";
    return !ended.empty();
  };
  auto report = [&]() {
    if constexpr (requires { vis.on_search(SearchProgress{}); })
      vis.on_search(SearchProgress{rollouts, 0, 0, 0,
                                   std::chrono::duration<double>(Clock::now() - started).count(),
                                   best.found ? best.makespan : infinity, 0.0});
  };
  // Completes `prefix` (the steps to `node`) by greedy and keeps it when it is the best.
  auto complete = [&](const std::vector<Step>& prefix, const std::vector<PlanStep<Place>>& ps,
                      const Node& node, const Visited& visited) -> std::optional<double> {
    ++rollouts;
    Completion<W> c;
    if (e.accepting(node.q)) {
      c.found = true;
      c.makespan = node.time;
      c.travel = node.travel;
    } else {
      c = greedy_from(e, node, cost, greedy, visited, deadline);
    }
    if (!c.found) return std::nullopt;
    if (better(c.makespan, c.travel)) {
      best.found = true;
      best.makespan = c.makespan;
      best.travel = c.travel;
      best.steps = prefix;
      best.steps.insert(best.steps.end(), c.steps.begin(), c.steps.end());
      best.plan_steps = ps;
      best.plan_steps.insert(best.plan_steps.end(), c.plan_steps.begin(), c.plan_steps.end());
      report();
    }
    return c.makespan + 1e-6 * c.travel;
  };

  // 1. Greedy's plan (with no deadline: the anytime plan is never worse than it).
  std::string greedy_failure;
  {
    Completion<W> g = greedy_from(e, root, cost, greedy, Visited{root.q});
    if (g.found) {
      best.found = true;
      best.makespan = g.makespan;
      best.travel = g.travel;
      best.steps = std::move(g.steps);
      best.plan_steps = std::move(g.plan_steps);
    } else {
      greedy_failure = g.failure;
    }
  }
  // 2. Rollouts along one path from the start.
  {
    Node node = root;
    Visited visited{root.q};
    std::vector<Step> prefix;
    std::vector<PlanStep<Place>> prefix_ps;
    while (!e.accepting(node.q) && !out_of_budget()) {
      auto cands = ranked_candidates(e, node, cost, visited, options.max_candidates);
      if (cands.size() > options.width) cands.resize(std::max<std::size_t>(options.width, 1));
      if (cands.empty()) break;
      std::optional<std::size_t> pick;
      double pick_score = infinity;
      for (std::size_t k = 0; k < cands.size() && !out_of_budget(); ++k) {
        Node child = e.apply(node, cands[k].step);
        Visited v = visited;
        v.insert(child.q);
        auto p = prefix;
        p.push_back(cands[k].step);
        auto pp = prefix_ps;
        pp.push_back(cands[k].ps);
        if (auto s = complete(p, pp, child, v); s && *s < pick_score - eps) {
          pick_score = *s;
          pick = k;
        }
      }
      if (!pick) break;
      node = e.apply(node, cands[*pick].step);
      visited.insert(node.q);
      prefix.push_back(cands[*pick].step);
      prefix_ps.push_back(cands[*pick].ps);
    }
  }
  // 3. Large-neighbourhood search around the best plan.
  SplitMix rng{options.seed * 0x9E3779B97F4A7C15ULL + 7};
  for (std::size_t idle = 0;
       best.found && !best.steps.empty() && idle < options.patience && !out_of_budget();) {
    const std::size_t cut = rng.below(best.steps.size());
    Node node = root;
    Visited visited{root.q};
    for (std::size_t k = 0; k < cut; ++k) {
      node = e.apply(node, best.steps[k]);
      visited.insert(node.q);
    }
    auto cands = ranked_candidates(e, node, cost, visited, options.max_candidates);
    const std::size_t pool = std::min(cands.size(), 2 * std::max<std::size_t>(options.width, 1));
    if (pool < 2) {
      ++idle;
      ++rollouts;  // a try that found nothing to change still counts against the budget
      continue;
    }
    const auto& used = best.plan_steps[cut];
    std::size_t k = rng.below(pool);
    auto same = [&](const PlanStep<Place>& a) {
      if (a.time != used.time || a.assignments.size() != used.assignments.size()) return false;
      for (std::size_t i = 0; i < a.assignments.size(); ++i)
        if (a.assignments[i].agent != used.assignments[i].agent ||
            a.assignments[i].proposition != used.assignments[i].proposition ||
            !(a.assignments[i].place == used.assignments[i].place))
          return false;
      return true;
    };
    if (same(cands[k].ps)) k = (k + 1 + rng.below(pool - 1)) % pool;
    const double before = best.makespan, before_travel = best.travel;
    std::vector<Step> prefix(best.steps.begin(),
                             best.steps.begin() + static_cast<std::ptrdiff_t>(cut));
    std::vector<PlanStep<Place>> prefix_ps(
        best.plan_steps.begin(), best.plan_steps.begin() + static_cast<std::ptrdiff_t>(cut));
    Node child = e.apply(node, cands[k].step);
    visited.insert(child.q);
    prefix.push_back(cands[k].step);
    prefix_ps.push_back(cands[k].ps);
    complete(prefix, prefix_ps, child, visited);
    const bool improved = best.makespan < before - eps ||
                          (best.makespan < before + eps && best.travel < before_travel - eps);
    idle = improved ? 0 : idle + 1;
  }

  // 4. The exact phase: the optimal strategy's A*, with the best plan as the one to beat,
  //    in what is left of the time budget. On small instances it proves the plan optimal
  //    or finds a better one (rollouts and the neighbourhood search can miss an
  //    assignment that starts from a different robot); on large ones the budget ends it.
  bool proven = false;
  double bound = 0.0;
  if (best.found && options.exact_nodes > 0 && Clock::now() < deadline) {
    Plan<Place> seed = plan;
    seed.steps = best.plan_steps;
    finish_plan(seed);
    Optimal exact;
    exact.max_nodes = options.exact_nodes;
    exact.max_generated = 40 * options.exact_nodes;
    exact.max_bytes = std::size_t{64} << 20;
    exact.max_seconds = std::chrono::duration<double>(deadline - Clock::now()).count();
    NullVisitor quiet;
    Plan<Place> r =
        search_optimal(e, root, exact, quiet, plan, std::optional<Plan<Place>>(seed), Clock::now());
    if (r.found && better(r.makespan, r.travel)) {
      best.makespan = r.makespan;
      best.travel = r.travel;
      best.plan_steps = std::move(r.steps);
      report();
    }
    proven = r.found && r.proven_optimal;
    bound = r.found ? r.lower_bound : 0.0;
    if (!proven && ended.empty() && Clock::now() >= deadline)
      ended = "its time budget (" + std::to_string(options.max_seconds) + " s)";
  }

  if (!best.found) {
    plan.failure = greedy_failure.empty()
                       ? "anytime: no plan found within " + (ended.empty() ? "its search" : ended)
                       : "anytime: no plan found: " + greedy_failure;
    plan.expanded = rollouts;
    return plan;
  }
  for (const auto& ps : best.plan_steps) visit_step(vis, ps);
  plan.steps = std::move(best.plan_steps);
  finish_plan(plan);
  plan.expanded = rollouts;
  plan.budget_ended = ended;
  // The optimal strategy's admissible bound, when the budget leaves time for it (on large
  // instances it costs more than a rollout).
  plan.lower_bound = Clock::now() < deadline
                         ? std::min(plan.makespan, root.time + lower_bound_to_go(e, root))
                         : root.time;
  plan.lower_bound = std::min(plan.makespan, std::max(plan.lower_bound, bound));
  if (proven) {
    plan.proven_optimal = true;
    plan.lower_bound = plan.makespan;
    plan.budget_ended.clear();
  }
  visit_plan(vis, plan);
  return plan;
}

}  // namespace detail
}  // namespace tandem::plan
