// SPDX-License-Identifier: MIT
#pragma once
/// \file The optimal strategy: best-first (A*) search over DFA state x team state for the
/// plan of least makespan, ties broken by least travel, within the planning model of
/// tandem/plan/detail/engine.hpp.
///
/// The heuristic is admissible: the next event cannot come before the earliest time any
/// candidate transition's propositions can all be finished, and every further event the DFA
/// needs (its relaxed distance to acceptance, in events) comes at least one time unit later.
/// The greedy plan seeds the incumbent, so the result is never worse than greedy's. With a
/// node or time budget the search is anytime: when the budget ends it returns its best plan
/// with `proven_optimal == false` and `lower_bound`, the least makespan any plan could have.
/// Every budget is checked inside an expansion too (a node with thousands of joint
/// assignments never runs past the clock or the memory bound), and the visitor's
/// `on_search(const SearchProgress&)` hears the search's progress every 256 expansions or
/// quarter of a second, and once when it ends.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstring>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include <tandem/plan/detail/engine.hpp>
#include <tandem/plan/greedy.hpp>
#include <tandem/plan/plan.hpp>

namespace tandem::plan {

struct Optimal {
  std::size_t max_nodes = 200'000;        ///< expansions before the search stops (anytime)
  double max_seconds = 10.0;              ///< wall-clock budget (anytime), greedy's seed included
  bool seed_with_greedy = true;           ///< start from the greedy plan as the incumbent
  std::size_t max_generated = 4'000'000;  ///< stored search nodes (anytime)
  /// Memory for stored search nodes, in bytes, as the search estimates it (anytime).
  std::size_t max_bytes = std::size_t{256} << 20;
};

namespace detail {

template <class W>
double lower_bound_to_go(const Engine<W>& e, const typename Engine<W>::Node& n) {
  if (e.accepting(n.q)) return 0.0;
  const std::size_t d = e.distance(n.q);
  if (d == unreachable) return infinity;
  const Mask avoid = e.waiting_forbidden(n.q);
  double next = infinity;
  for (Mask set : e.candidates(n.q)) {
    double latest = n.time + 1.0;
    for (Mask m = set; m != 0 && latest < next; m &= m - 1) {
      const auto p = static_cast<std::size_t>(std::countr_zero(m));
      double earliest = infinity;
      for (std::size_t i = 0; i < e.agent_count(); ++i)
        if (e.allowed(n, p, i)) earliest = std::min(earliest, e.best_target(n, p, i, avoid).finish);
      latest = std::max(latest, earliest);
    }
    next = std::min(next, latest);
  }
  if (!std::isfinite(next)) return infinity;
  return (next - n.time) + static_cast<double>(d > 1 ? d - 1 : 0);
}

template <class W>
std::string node_key(const typename Engine<W>::Node& n) {
  std::string k;
  auto put = [&k](const void* p, std::size_t size) { k.append(static_cast<const char*>(p), size); };
  for (std::size_t s : n.q) put(&s, sizeof s);
  put(&n.time, sizeof n.time);
  for (std::size_t s : n.site) put(&s, sizeof s);
  for (double r : n.ready) put(&r, sizeof r);
  for (Mask m : n.since) put(&m, sizeof m);
  put(&n.robot_only, sizeof n.robot_only);
  put(&n.human_only, sizeof n.human_only);
  return k;
}

/// The A* search from `root`, with `incumbent` (if any) as the plan to beat: the result is
/// never worse than it (`options.seed_with_greedy` is not read here); `options.max_seconds`
/// counts from `started`. The search scores plans by makespan, then travel (the Cost policy
/// only ranks greedy's steps).
template <class W, class V>
Plan<typename W::Place> search_optimal(const Engine<W>& e, typename Engine<W>::Node root,
                                       const Optimal& options, V& vis, Plan<typename W::Place> plan,
                                       std::optional<Plan<typename W::Place>> incumbent,
                                       std::chrono::steady_clock::time_point started) {
  using Node = typename Engine<W>::Node;
  using Step = typename Engine<W>::Step;
  using Choice = typename Engine<W>::Choice;
  using Place = typename W::Place;
  constexpr double eps = 1e-9;
  auto better_than_incumbent = [&](double makespan, double travel) {
    if (!incumbent) return true;
    if (makespan < incumbent->makespan - eps) return true;
    return makespan < incumbent->makespan + eps && travel < incumbent->travel - eps;
  };

  struct Entry {
    Node node;
    std::size_t parent;
    std::optional<PlanStep<Place>> step;
  };
  std::vector<Entry> nodes;
  struct Open {
    double f, travel;
    std::size_t id;
    bool operator>(const Open& o) const {
      if (f != o.f) return f > o.f;
      if (travel != o.travel) return travel > o.travel;
      return id > o.id;
    }
  };
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  std::unordered_map<std::string, double> best_travel;

  const double h0 = lower_bound_to_go(e, root);
  if (std::isfinite(h0)) {
    nodes.push_back({root, 0, std::nullopt});
    open.push({root.time + h0, root.travel, 0});
    best_travel.emplace(node_key<W>(root), root.travel);
  }
  auto build = [&](std::size_t id) {
    Plan<Place> p = plan;
    std::vector<PlanStep<Place>> steps;
    for (std::size_t k = id; nodes[k].step; k = nodes[k].parent) steps.push_back(*nodes[k].step);
    std::reverse(steps.begin(), steps.end());
    p.steps = std::move(steps);
    finish_plan(p);
    return p;
  };

  std::size_t expanded = 0, generated = 0;
  std::size_t bytes = 0;     // the stored nodes, as estimated
  double last_report = 0.0;  // when the visitor last heard of the search
  bool exhausted_budget = false;
  std::string budget_ended;  // which budget ended the search
  double bound = incumbent ? incumbent->makespan : infinity;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  auto over_budget = [&]() -> bool {
    if (!budget_ended.empty()) return true;
    if (expanded >= options.max_nodes)
      budget_ended = "its node budget (" + std::to_string(options.max_nodes) + " expansions)";
    else if (nodes.size() >= options.max_generated)
      budget_ended = "its node store (" + std::to_string(options.max_generated) + " nodes)";
    else if (bytes >= options.max_bytes)
      budget_ended = "its memory budget (" + std::to_string(options.max_bytes >> 20) + " MiB)";
    else if (elapsed() > options.max_seconds)
      budget_ended = "its time budget (" + std::to_string(options.max_seconds) + " s)";
    return !budget_ended.empty();
  };
  auto size_of = [](const Node& n, const PlanStep<Place>& ps, const std::string& key) {
    std::size_t b = sizeof(Entry) + sizeof(Open) + 96 + key.size() +
                    8 * (n.q.size() + n.site.size() + n.ready.size() + n.since.size()) +
                    8 * (ps.from.size() + ps.to.size()) +
                    ps.assignments.size() * sizeof(Assignment<Place>);
    for (const auto& x : ps.props) b += 32 + x.size();
    for (const auto& x : ps.forbidden) b += 32 + x.size();
    for (const auto& a : ps.assignments) b += a.proposition.size();
    return b;
  };
  while (!open.empty()) {
    const Open top = open.top();
    if (incumbent && !better_than_incumbent(top.f, top.travel)) break;  // nothing better left
    if (over_budget()) {
      exhausted_budget = true;
      bound = std::min(bound, top.f);
      break;
    }
    open.pop();
    const Node node = nodes[top.id].node;  // copy: `nodes` grows below
    {
      auto it = best_travel.find(node_key<W>(node));
      if (it != best_travel.end() && it->second < node.travel - eps) continue;  // stale
    }
    if (e.accepting(node.q)) {
      incumbent = build(top.id);
      bound = incumbent->makespan;
      break;  // the first goal popped is optimal
    }
    ++expanded;
    visit_expand(vis, expanded);
    if constexpr (requires { vis.on_search(SearchProgress{}); })
      if ((expanded & 255) == 0 || elapsed() > last_report + 0.25) {
        last_report = elapsed();
        vis.on_search(SearchProgress{expanded, open.size(), nodes.size(), bytes, last_report,
                                     incumbent ? incumbent->makespan : infinity, top.f});
      }
    auto add_child = [&](const std::optional<Step>& step) {
      if (!step || step->post == step->pre) return;
      Node child = e.apply(node, *step);
      const double h = lower_bound_to_go(e, child);
      if (!std::isfinite(h)) return;
      const double f = child.time + h;
      if (!better_than_incumbent(f, child.travel)) return;
      std::string key = node_key<W>(child);
      auto it = best_travel.find(key);
      if (it != best_travel.end() && it->second <= child.travel + eps) return;
      auto ps = e.to_plan_step(node, *step);
      bytes += size_of(child, ps, key);
      best_travel[std::move(key)] = child.travel;
      nodes.push_back({std::move(child), top.id, std::move(ps)});
      open.push({f, nodes.back().node.travel, nodes.size() - 1});
    };
    // Every injective assignment of able agents (and each of their targets) to each
    // candidate set, at each timing worth trying; and waiting, while idling moves the DFA.
    for (Mask set : e.candidates(node.q)) {
      if (!budget_ended.empty()) break;
      std::vector<std::size_t> props;
      for (Mask m = set; m != 0; m &= m - 1)
        props.push_back(static_cast<std::size_t>(std::countr_zero(m)));
      std::vector<Choice> choice;
      std::vector<char> used(e.agent_count(), 0);
      auto recurse = [&](auto&& self, std::size_t r) -> void {
        if (!budget_ended.empty()) return;
        if (r == props.size()) {
          // Every evaluation counts, feasible or not: one expansion can have thousands.
          for (double t : e.timings(node, e.natural_time(node, choice))) {
            if ((++generated & 63) == 0 && over_budget()) return;
            add_child(e.evaluate(node, set, choice, t));
          }
          return;
        }
        const std::size_t p = props[r];
        for (std::size_t i = 0; i < e.agent_count(); ++i) {
          if (used[i] || !e.allowed(node, p, i)) continue;
          used[i] = 1;
          for (std::size_t t = 0; t < e.targets(p).size(); ++t) {
            choice.push_back({p, i, t});
            self(self, r + 1);
            choice.pop_back();
          }
          used[i] = 0;
        }
      };
      recurse(recurse, 0);
    }
    const std::size_t span = e.idle_span(node.q);
    for (std::size_t j = 1; j <= span && budget_ended.empty(); ++j)
      add_child(e.evaluate(node, 0, {}, node.time + static_cast<double>(j)));
    if (!budget_ended.empty() || over_budget()) {
      exhausted_budget = true;
      bound = std::min(bound, top.f);
      break;
    }
  }
  if (!exhausted_budget && !incumbent && open.empty()) bound = infinity;
  if constexpr (requires { vis.on_search(SearchProgress{}); })  // the search's last word
    vis.on_search(SearchProgress{expanded, open.size(), nodes.size(), bytes, elapsed(),
                                 incumbent ? incumbent->makespan : infinity,
                                 incumbent ? incumbent->makespan : bound});
  if (!incumbent) {
    plan.expanded = expanded;
    plan.lower_bound = bound;
    plan.failure = exhausted_budget ? "optimal: the search ended at " + budget_ended +
                                          " before any plan was found"
                                    : "optimal: no plan exists in the planning model";
    return plan;
  }
  Plan<Place> result = std::move(*incumbent);
  result.expanded = expanded;
  result.budget_ended = budget_ended;
  result.proven_optimal = !exhausted_budget;
  result.lower_bound = result.proven_optimal ? result.makespan : std::min(bound, result.makespan);
  visit_plan(vis, result);
  return result;
}

template <class W, class C, class V>
Plan<typename W::Place> run(const Engine<W>& e, typename Engine<W>::Node root, const C& cost,
                            const Optimal& options, V& vis, Plan<typename W::Place> plan) {
  const auto started = std::chrono::steady_clock::now();  // greedy's seed is in the budget
  std::optional<Plan<typename W::Place>> incumbent;
  if (options.seed_with_greedy) {
    NullVisitor quiet;
    auto g = run(e, root, cost, Greedy{}, quiet, plan);
    if (g.found) incumbent = std::move(g);
  }
  return search_optimal(e, std::move(root), options, vis, std::move(plan), std::move(incumbent),
                        started);
}

}  // namespace detail
}  // namespace tandem::plan
