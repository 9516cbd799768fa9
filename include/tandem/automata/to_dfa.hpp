// SPDX-License-Identifier: MIT
#pragma once
/// \file `to_dfa`: the minimal DFA of an LTLf formula, or of the good prefixes of a
/// co-safe LTL formula.
///
/// The construction is by derivatives, done symbolically. A state of the automaton under
/// construction is a boolean function over the "temporal atoms" of the formula (its
/// propositions and its X, X[!], F, G, U, R, W, M subformulas), kept as a BDD, so that
/// propositionally equivalent obligations are one state and exploration always ends. The
/// derivative of a state is one BDD over the propositions (read first), a variable `L`
/// ("this letter is the last one"), and the temporal atoms of the continuation: for a
/// letter, the part with L true says whether the word accepts if it ends here, the part
/// with L false is the obligation on the rest of the word. Derivatives compose (negation,
/// conjunction, ... are BDD operations), and the temporal operators unroll:
/// `F f = f | X[!] F f`, `G f = f & X G f`, `f U g = g | (f & X[!](f U g))`,
/// `f R g = g & (f | X(f R g))`, `f W g = g | (f & X(f W g))`,
/// `f M g = g & (f | X[!](f M g))`. A DFA state is (obligation, accepted so far); the
/// initial state is (the formula, false), as the empty word is never accepted.
///
/// The reachable states are then minimized by partition refinement on hash-consed
/// transition signatures (multi-terminal diagrams over the propositions whose leaves are
/// the classes of the targets), and the class of the rejecting sink is dropped. The
/// result is the minimal DFA, unique up to isomorphism, with states numbered in
/// breadth-first order from the initial state 0. Letters are never enumerated.
///
/// On finite traces a formula whose top is boolean (and, or, not, xor, ->, <->) over
/// temporal subformulas can also be built compositionally: each part's minimal DFA, then
/// products of them, minimized as they go and ordered smallest first. Products are exact on
/// languages of non-empty words, so both ways give the same minimal DFA; `Construction`
/// chooses, and `automatic` decides from the formula's shape (see detail/compositional.hpp).
///
/// Every budget of `DfaOptions` (states, decision-diagram nodes, memory, wall time) is
/// checked while a derivative is built, not only between states; a derivative that grows
/// far past the states left in the budget is rebuilt from its propositions down, which
/// finds its successor states one by one, so that the state budget stops it at once.
///
/// Co-safe semantics reads X and X[!] as plain next on infinite words; a state is
/// accepting when every infinite continuation satisfies its obligation, i.e. when no
/// infinite path from it avoids the obligation `true` (exact for the syntactically
/// co-safe formulas, whose satisfying words all reach `true`).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <tandem/automata/budget.hpp>
#include <tandem/automata/detail/compositional.hpp>
#include <tandem/automata/detail/derivatives.hpp>
#include <tandem/automata/dfa.hpp>
#include <tandem/automata/errors.hpp>
#include <tandem/automata/options.hpp>
#include <tandem/config.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>

namespace tandem::automata {

enum class Semantics {
  finite,  ///< LTLf on non-empty finite traces (X weak, X[!] strong)
  cosafe,  ///< the good prefixes of a co-safe LTL formula (infinite words)
};

/// The minimal DFA (no rejecting sink) of `f`. Every state can reach acceptance, except
/// the single non-accepting initial state of an empty language. Throws NotCosafeError, and
/// a BudgetError (StateBudgetError, PropositionBudgetError, ...) naming the budget that ran
/// out.
Dfa to_dfa(ltl::Formula f, Semantics semantics = Semantics::finite, const DfaOptions& = {});

/// The propositions of `f` in order of first appearance (the order of a Dfa's aps()).
std::vector<std::string> proposition_order(ltl::Formula f);

// Implementation

namespace detail {

inline std::string op_name(ltl::Op op) {
  using ltl::Op;
  switch (op) {
    case Op::globally:
      return "G";
    case Op::finally:
      return "F";
    case Op::until:
      return "U";
    case Op::release:
      return "R";
    case Op::weak_until:
      return "W";
    case Op::strong_release:
      return "M";
    case Op::exclusive_or:
      return "xor";
    case Op::equivalence:
      return "<->";
    case Op::implication:
      return "->";
    case Op::next:
      return "X";
    case Op::strong_next:
      return "X[!]";
    case Op::negation:
      return "!";
    default:
      return "&/|";
  }
}

/// The innermost operator that takes `f` (read with the given polarity) out of the
/// co-safe class, and the subformula it heads.
inline std::pair<std::string, ltl::Formula> cosafe_culprit(ltl::Formula f, bool positive) {
  using ltl::Op;
  for (;;) {
    if (positive ? f.is_syntactic_cosafe() : f.is_syntactic_safety()) return {"", f};
    switch (f.op()) {
      case Op::negation:
        f = f[0];
        positive = !positive;
        continue;
      case Op::next:
      case Op::strong_next:
        f = f[0];
        continue;
      case Op::globally:
      case Op::release:
      case Op::weak_until:
        if (positive) return {op_name(f.op()), f};
        break;
      case Op::finally:
      case Op::until:
      case Op::strong_release:
        if (!positive) return {op_name(f.op()), f};
        break;
      case Op::exclusive_or:
      case Op::equivalence:
        return {op_name(f.op()), f};
      case Op::implication: {
        auto left = cosafe_culprit(f[0], !positive);
        if (!left.first.empty()) return left;
        f = f[1];
        continue;
      }
      default:
        break;
    }
    for (ltl::Formula k : f.children()) {
      auto c = cosafe_culprit(k, positive);
      if (!c.first.empty()) return c;
    }
    return {op_name(f.op()), f};
  }
}

}  // namespace detail

inline std::vector<std::string> proposition_order(ltl::Formula f) {
  std::vector<std::string> names;
  detail::U32Map seen(32);
  f.traverse([&](ltl::Formula g) {
    if (seen.find(g.id()) != detail::U32Map::none) return true;
    seen.insert(g.id(), 0);
    if (g.is_ap()) names.emplace_back(g.ap_name());
    return false;
  });
  return names;
}

inline Dfa to_dfa(ltl::Formula f, Semantics semantics, const DfaOptions& options) {
  if (semantics == Semantics::cosafe && !f.is_syntactic_cosafe()) {
    auto [op, where] = detail::cosafe_culprit(f, true);
    throw detail::automata_errors::not_cosafe(op, where);
  }
  detail::BudgetTracker tracker(options);
  tracker.formula_size = f.tree_size();
  return detail::with_memory_guard(tracker, [&] {
    const bool finite = semantics == Semantics::finite;
    if (finite && options.construction != Construction::direct) {
      const bool split_all = options.construction == Construction::compositional;
      return detail::Compositional(tracker, options.state_formulas, split_all).build(f);
    }
    return detail::DfaBuilder(f, finite, options.state_formulas, tracker).build();
  });
}

}  // namespace tandem::automata
