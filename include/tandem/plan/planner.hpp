// SPDX-License-Identifier: MIT
#pragma once
/// \file `Planner<World, Cost>`: which agent makes which proposition true, and when, so that
/// the team accomplishes the task DFA fast, under the human's preferences; greedy (the
/// paper's Algorithm 1), random (its baseline), anytime (greedy improved by rollouts and
/// neighbourhood search within a budget: the tool's default) and optimal strategies;
/// replanning from the middle of an execution.
///
/// \code
/// plan::GraphWorld world = ...;
/// plan::Planner planner(world, 1.0 * plan::makespan() + 0.1 * plan::travel());
/// auto dfa = automata::to_dfa(ltl::parse("F(book & F desk_a) & F(juice & F desk_a)"));
/// auto prefs = plan::Preferences::from_formula(ltl::parse("!juice"));
/// plan::Plan p = planner.plan(dfa, prefs, plan::Greedy{});
/// if (!p) std::cerr << p.failure;          // no plan: the reason, never an exception
/// // mid-execution: a new command, conjoined from now on
/// auto s = planner.advance(planner.start(dfa, prefs), p, 1);
/// s.mission.conjoin(automata::to_dfa(ltl::parse("F mop")));
/// plan::Plan rest = planner.plan(s, plan::Greedy{});
/// \endcode
///
/// Malformed input (a preference that is not a conjunction of literals or contradicts the
/// task, a world with no agents, more than 64 propositions) throws a `PlanError`; a task
/// that cannot be accomplished gives an empty plan with its reason.

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <tandem/automata/dfa.hpp>
#include <tandem/plan/anytime.hpp>
#include <tandem/plan/concepts.hpp>
#include <tandem/plan/cost_terms.hpp>
#include <tandem/plan/detail/engine.hpp>
#include <tandem/plan/greedy.hpp>
#include <tandem/plan/mission.hpp>
#include <tandem/plan/optimal.hpp>
#include <tandem/plan/plan.hpp>
#include <tandem/plan/preferences.hpp>
#include <tandem/plan/random.hpp>

namespace tandem::plan {

template <class W, class C = DefaultCost>
class Planner {
  TANDEM_PLAN_CHECK_WORLD("tandem::plan::Planner", W);
  static_assert(detail::ScoresStep<C, W>,
                "tandem::plan::Planner: Cost must be callable as cost(const StepView<World>&) "
                "returning a double; see tandem/plan/concepts.hpp");

 public:
  using Place = typename W::Place;

  /// The planner keeps a reference to `world`, which must outlive it.
  explicit Planner(const W& world, C cost = C{}) : world_(world), cost_(std::move(cost)) {}
  explicit Planner(const W&& world, C cost = C{}) = delete;  // would dangle

  const W& world() const { return world_; }
  const C& cost() const { return cost_; }

  /// The situation before anything happened: every agent at its start, free at time 0.
  Situation<Place> start(const automata::Dfa& task, const Preferences& preferences = {}) const {
    Situation<Place> s;
    s.mission = Mission(task);
    s.preferences = std::move(preferences);
    for (std::size_t i = 0; i < static_cast<std::size_t>(world_.agent_count()); ++i) {
      s.team.place.push_back(static_cast<Place>(world_.start(i)));
      s.team.ready.push_back(0.0);
    }
    return s;
  }

  /// Plans the task from time 0.
  template <class Strategy, class V = NullVisitor>
  Plan<Place> plan(const automata::Dfa& task, const Preferences& preferences,
                   const Strategy& strategy, V&& visitor = {}) const {
    return plan(start(task, preferences), strategy, std::forward<V>(visitor));
  }
  template <class Strategy, class V = NullVisitor>
  requires(!std::is_same_v<Strategy, Preferences>) Plan<Place> plan(const automata::Dfa& task,
                                                                    const Strategy& strategy,
                                                                    V&& visitor = {})
  const { return plan(start(task), strategy, std::forward<V>(visitor)); }

  /// Plans from the middle of an execution (or from its start).
  template <class Strategy, class V = NullVisitor>
  Plan<Place> plan(const Situation<Place>& from, const Strategy& strategy, V&& visitor = {}) const {
    detail::Engine<W> engine(world_, from.mission, from.preferences);
    Plan<Place> result;
    result.start_time = from.team.time;
    if (!engine.satisfiable(from.mission.states())) {
      result.failure = "no plan: the task is unsatisfiable: its DFA accepts no word";
      return result;
    }
    std::optional<detail::Mask> start_letter;
    std::string failure;
    auto root = engine.root(from, start_letter, failure);
    if (start_letter) result.initial_props = engine.names_of(*start_letter);
    if (!failure.empty()) {
      result.failure = std::move(failure);
      return result;
    }
    if (engine.accepting(root.q)) {
      detail::finish_plan(result);
      result.proven_optimal = true;
      return result;
    }
    if (auto why = engine.impossibility(root); !why.empty()) {
      result.failure = "no plan: " + why;
      return result;
    }
    return detail::run(engine, std::move(root), cost_, strategy, visitor, std::move(result));
  }

  /// The situation after the first `steps` steps of `plan` (made from `from`) were executed:
  /// the mission's states, the agents' places and free times, the fulfilled preferences.
  Situation<Place> advance(Situation<Place> from, const Plan<Place>& plan,
                           std::size_t steps) const {
    if (steps > plan.steps.size()) throw PlanError("planner: advance past the end of the plan");
    auto& comps = from.mission.components();
    auto word = event_word(plan);
    // Replay the letters up to the end of the executed steps.
    std::size_t positions = 0;
    if (plan.initial_props) positions = 1;
    double t = plan.start_time;
    for (std::size_t k = 0; k < steps; ++k) {
      positions += ticks_between(t, plan.steps[k].time);
      t = plan.steps[k].time;
    }
    for (std::size_t p = 0; p < positions; ++p)
      for (auto& c : comps) {
        auto next = c.dfa->successor(c.state, c.dfa->letter(word[p]));
        if (!next) throw PlanError("planner: advance: the plan violates the mission");
        c.state = *next;
      }
    if (positions > 0) from.team.at_start = false;
    from.team.time = t;
    for (std::size_t k = 0; k < steps; ++k)
      for (const auto& a : plan.steps[k].assignments) {
        from.team.place[a.agent] = a.place;
        from.team.ready[a.agent] = a.finish;
        from.preferences.fulfil(a.proposition, world_.is_human(a.agent));
      }
    return from;
  }

 private:
  const W& world_;
  C cost_;
};

template <class W, class C>
Planner(const W&, C) -> Planner<W, C>;
template <class W>
Planner(const W&) -> Planner<W, DefaultCost>;

}  // namespace tandem::plan
