// SPDX-License-Identifier: MIT
#pragma once
/// \file The greedy strategy: the paper's Algorithm 1. At each DFA step take the joint
/// transition of lowest cost (under the Cost policy) among the feasible ones that reach a state
/// not visited yet (or, failing that, one closer to acceptance), until the mission accepts.
///
/// The joint assignments of a candidate transition come from the Hungarian algorithm
/// (tandem/plan/assignment.hpp): least latest finish (then least travel), least total finish,
/// least total travel; the Cost picks among them.

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <tandem/plan/detail/engine.hpp>
#include <tandem/plan/plan.hpp>

namespace tandem::plan {

/// The paper's Algorithm 1.
struct Greedy {
  std::size_t max_steps = 0;  ///< 0: a bound from the DFA sizes
  /// Past this many candidate transitions in a state, only the inclusion-minimal ones
  /// (0: all); large products of sequences have thousands.
  std::size_t max_candidates = 64;
};

namespace detail {

/// Scores a step under the Cost policy.
template <class W, class C>
double score(const Engine<W>& e, const C& cost, const typename Engine<W>::Node& n,
             const PlanStep<typename W::Place>& ps) {
  StepView<W> view{e.world(), n.time, ps.time, ps.assignments};
  return static_cast<double>(cost(view));
}

/// Fills the plan's totals from its steps.
template <class Place>
void finish_plan(Plan<Place>& plan) {
  plan.found = true;
  plan.failure.clear();
  plan.makespan = plan.steps.empty() ? plan.start_time : plan.steps.back().time;
  plan.travel = 0.0;
  for (const auto& s : plan.steps)
    for (const auto& a : s.assignments) plan.travel += a.travel;
}

template <class W, class C, class V>
Plan<typename W::Place> run(const Engine<W>& e, typename Engine<W>::Node node, const C& cost,
                            const Greedy& options, V& vis, Plan<typename W::Place> plan) {
  using Node = typename Engine<W>::Node;
  using Place = typename W::Place;
  std::set<std::vector<std::size_t>> visited{node.q};
  const std::size_t limit = e.step_limit(options.max_steps);
  std::size_t iterations = 0;
  while (!e.accepting(node.q)) {
    if (++iterations > limit) {
      plan.failure = "greedy: no accepting state after " + std::to_string(limit) + " steps";
      return plan;
    }
    const std::size_t here = e.distance(node.q);
    struct Best {
      int rank = 2;
      double cost = 0.0;
      std::optional<typename Engine<W>::Step> step;
      PlanStep<Place> ps;
    } best;
    for (Mask set : e.candidates(node.q, options.max_candidates)) {
      for (const auto& choice : e.joint_assignments(node, set)) {
        auto step = e.evaluate(node, set, choice);
        if (!step || step->post == step->pre) continue;
        const std::size_t d = e.distance(step->post);
        if (d == unreachable) continue;
        int rank = 2;
        if (e.accepting(step->post) || visited.count(step->post) == 0)
          rank = 0;
        else if (d < here)
          rank = 1;
        if (rank == 2) continue;
        auto ps = e.to_plan_step(node, *step);
        const double c = score(e, cost, node, ps);
        if (!best.step || rank < best.rank || (rank == best.rank && c < best.cost)) {
          best.rank = rank;
          best.cost = c;
          best.step = std::move(step);
          best.ps = std::move(ps);
        }
      }
    }
    if (!best.step) {
      plan.failure = "greedy: no feasible joint step from the current DFA state";
      return plan;
    }
    visit_step(vis, best.ps);
    plan.steps.push_back(std::move(best.ps));
    Node next = e.apply(node, *best.step);
    node = std::move(next);
    visited.insert(node.q);
  }
  finish_plan(plan);
  return plan;
}

}  // namespace detail
}  // namespace tandem::plan
