// SPDX-License-Identifier: MIT
#pragma once
/// \file The options of an automaton construction: its budgets and its choices, in one plain
/// aggregate (`to_dfa(f, Semantics::finite, {.max_states = 100})`). The budgets are checked by
/// budget.hpp's tracker inside the work of a single state too; when one runs out, a
/// `BudgetError` (errors.hpp) names the member of `DfaOptions` that raises it.

#include <cstddef>
#include <functional>
#include <string_view>

namespace tandem::automata {

/// What a long construction reports to `DfaOptions::progress`.
struct DfaProgress {
  std::size_t states = 0;     ///< states explored so far (before minimization)
  std::size_t frontier = 0;   ///< of which not yet expanded
  std::size_t bdd_nodes = 0;  ///< decision-diagram nodes in use
  std::size_t memory = 0;     ///< bytes of the construction's tables (an estimate)
  double seconds = 0;         ///< wall time since the construction started
  std::string_view phase;     ///< "exploring", "minimizing", "product", ...
};

/// How to_dfa builds the automaton (the result is the same minimal DFA either way).
enum class Construction {
  automatic,      ///< compositional where the formula's shape suggests it pays, else direct
  direct,         ///< derivatives of the whole formula
  compositional,  ///< split at every boolean top with two temporal operands (finite only)
};

/// The budgets of a construction (every one is checked inside the work of a state too) and
/// its choices.
struct DfaOptions {
  /// States explored before minimization.
  std::size_t max_states = 1'000'000;
  /// Decision-diagram nodes held at once (a node takes about 40 bytes with its tables).
  std::size_t max_nodes = 100'000'000;
  /// Bytes of the construction's tables (an estimate, from the capacities of its arrays).
  std::size_t max_memory = std::size_t{4} << 30U;
  /// Wall-clock seconds; 0: no limit.
  double max_seconds = 0;
  /// Atomic propositions of the formula (letters and guards have no fixed width).
  std::size_t max_propositions = 100'000;
  /// Called with the progress of a construction that runs past `progress_after` seconds,
  /// then every `progress_every` seconds (e.g. to print a line on a terminal).
  std::function<void(const DfaProgress&)> progress{};
  double progress_after = 1.0;
  double progress_every = 0.5;
  /// Give each state of the result its formula (DfaState::formula).
  bool state_formulas = true;
  Construction construction = Construction::automatic;
};

}  // namespace tandem::automata
