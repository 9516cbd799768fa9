// SPDX-License-Identifier: MIT
#pragma once
/// \file Where an execution stands: the task DFAs with their current states (a `Mission`),
/// the agents' places and free times (`TeamState`) and the preferences (`Situation`).
///
/// A mission is a conjunction of DFAs read in lockstep (their product, never built): a
/// letter is taken when every component has an edge for it, and the mission is accomplished
/// when every component is accepting. Replanning adds, or replaces, a component:
///  - `conjoin(dfa)`: the new command must hold on the trace from now on (the new DFA starts
///    at its initial state and reads the next letter);
///  - `conjoin(dfa, executed)`: the new formula must hold on the whole trace, the executed
///    part included (the new DFA is progressed along `executed`);
///  - `replace(dfa)`: the new command replaces every earlier one, from now on.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <tandem/automata/dfa.hpp>
#include <tandem/plan/plan.hpp>
#include <tandem/plan/preferences.hpp>

namespace tandem::plan {

class Mission {
 public:
  struct Component {
    std::shared_ptr<const automata::Dfa> dfa;
    automata::State state = 0;
  };

  Mission() = default;
  explicit Mission(automata::Dfa dfa) { conjoin(std::move(dfa)); }

  /// Adds `dfa` from its initial state: it reads the letters from the next one on.
  void conjoin(automata::Dfa dfa) {
    auto p = std::make_shared<const automata::Dfa>(std::move(dfa));
    const automata::State s = p->initial();
    components_.push_back({std::move(p), s});
  }
  /// Adds `dfa` progressed along the executed trace (sets of true propositions, one per
  /// position). Returns false, and adds nothing, when the executed trace already violates it.
  bool conjoin(automata::Dfa dfa, std::span<const std::vector<std::string>> executed) {
    auto p = std::make_shared<const automata::Dfa>(std::move(dfa));
    std::optional<automata::State> s = p->initial();
    for (const auto& letter : executed) {
      s = p->successor(*s, p->letter(letter));
      if (!s) return false;
    }
    components_.push_back({std::move(p), *s});
    return true;
  }
  /// Drops every component and goes on with `dfa` alone, from its initial state.
  void replace(automata::Dfa dfa) {
    components_.clear();
    conjoin(std::move(dfa));
  }

  const std::vector<Component>& components() const { return components_; }
  std::vector<Component>& components() { return components_; }
  std::vector<std::size_t> states() const {
    std::vector<std::size_t> s;
    for (const auto& c : components_) s.push_back(c.state);
    return s;
  }
  bool accomplished() const {
    for (const auto& c : components_)
      if (!c.dfa->accepting(c.state)) return false;
    return !components_.empty();
  }

 private:
  std::vector<Component> components_;
};

/// The agents' places and the times they become free.
template <class Place>
struct TeamState {
  double time = 0.0;          ///< time of the last event (0 at the start)
  bool at_start = true;       ///< nothing read yet: the start letter is still to come
  std::vector<Place> place;   ///< where each agent is (or is heading, when busy)
  std::vector<double> ready;  ///< when each agent becomes free there
};

/// Everything the planner needs to go on from the middle of an execution.
template <class Place>
struct Situation {
  Mission mission;
  Preferences preferences;
  TeamState<Place> team;
};

}  // namespace tandem::plan
