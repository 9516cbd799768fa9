// SPDX-License-Identifier: MIT
#pragma once
/// \file Boolean operations on DFAs: product (intersection, union, difference, symmetric
/// difference, implication, equivalence) and complement (minimize.hpp, included, minimizes
/// any Dfa).
///
/// Every result is the minimal DFA of its language (no rejecting sink). Automata over
/// different proposition lists are unified by name: the result's propositions are the
/// first operand's, then the second's that are new. Transitions are combined as decision
/// diagrams over the propositions, so letters are never enumerated.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include <tandem/automata/budget.hpp>
#include <tandem/automata/detail/bdd.hpp>
#include <tandem/automata/detail/load.hpp>
#include <tandem/automata/detail/minimize.hpp>
#include <tandem/automata/dfa.hpp>
#include <tandem/automata/minimize.hpp>
#include <tandem/config.hpp>
#include <tandem/ltl/formula.hpp>

namespace tandem::automata {

/// How the acceptance of a product state follows from its two components.
enum class Combine { conjunction, disjunction, exclusive_or, difference, implication, equivalence };

/// The minimal DFA of the words accepted by `a` and/or `b` as `how` says.
Dfa product(const Dfa& a, const Dfa& b, Combine how);
inline Dfa intersection(const Dfa& a, const Dfa& b) { return product(a, b, Combine::conjunction); }
/// The union of the languages (named `unite` because `union` is a keyword).
inline Dfa unite(const Dfa& a, const Dfa& b) { return product(a, b, Combine::disjunction); }
inline Dfa difference(const Dfa& a, const Dfa& b) { return product(a, b, Combine::difference); }
inline Dfa symmetric_difference(const Dfa& a, const Dfa& b) {
  return product(a, b, Combine::exclusive_or);
}
/// The non-empty words `a` rejects (the empty word is never accepted).
Dfa complement(const Dfa& a);

/// The propositions of both, `a`'s first, then `b`'s that are new.
std::vector<std::string> merge_propositions(const std::vector<std::string>& a,
                                            const std::vector<std::string>& b);

// Implementation

namespace detail {

/// Explores the reachable pairs of two loaded operands; pair states are numbered in
/// discovery order, their diagrams built in `out`. With a tracker, the pairs count against
/// the state budget.
class PairExplorer {
 public:
  PairExplorer(const Mtbdd& in, const Operand& a, const Operand& b, Mtbdd& out,
               BudgetTracker* tracker = nullptr)
      : in_(in),
        a_(a),
        b_(b),
        out_(out),
        tracker_(tracker),
        meter_(tracker, [this](std::size_t&, std::size_t& bytes) {
          bytes += (ids_.size() + memo_.size()) * 32 + pairs_.capacity() * 8;
        }) {}

  std::uint32_t pair(std::uint32_t p, std::uint32_t q) {
    const std::uint64_t key = (std::uint64_t{p} << 32U) | q;
    auto [it, inserted] = ids_.emplace(key, static_cast<std::uint32_t>(pairs_.size()));
    if (inserted) {
      pairs_.emplace_back(p, q);
      if (tracker_ != nullptr) {
        if (pairs_.size() > tracker_->budget().max_states)
          throw automata_errors::states(tracker_->budget().max_states, tracker_->formula_size);
        tracker_->states = pairs_.size();
      }
    }
    return it->second;
  }
  /// The diagram of pair i's transitions (leaves: pair indices).
  NodeId transitions(std::uint32_t i) {
    const auto [p, q] = pairs_[i];
    return apply(a_.roots[p], b_.roots[q]);
  }
  std::size_t size() const { return pairs_.size(); }
  std::pair<std::uint32_t, std::uint32_t> components(std::uint32_t i) const { return pairs_[i]; }

 private:
  NodeId apply(NodeId x, NodeId y) {
    const std::uint64_t key = (std::uint64_t{x} << 32U) | y;
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    NodeId r = 0;
    const std::uint32_t vx = in_.var(x);
    const std::uint32_t vy = in_.var(y);
    if (vx == terminal_var && vy == terminal_var) {
      r = out_.leaf(pair(in_.value(x), in_.value(y)));
    } else {
      const std::uint32_t v = std::min(vx, vy);
      const NodeId lo = apply(vx == v ? in_.lo(x) : x, vy == v ? in_.lo(y) : y);
      const NodeId hi = apply(vx == v ? in_.hi(x) : x, vy == v ? in_.hi(y) : y);
      r = out_.mk(v, lo, hi);
    }
    memo_.emplace(key, r);
    return r;
  }

  const Mtbdd& in_;
  const Operand& a_;
  const Operand& b_;
  Mtbdd& out_;
  std::unordered_map<std::uint64_t, std::uint32_t> ids_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs_;
  std::unordered_map<std::uint64_t, NodeId> memo_;
  BudgetTracker* tracker_;
  ScopedMeter meter_;
};

inline bool combine(Combine how, bool x, bool y) {
  switch (how) {
    case Combine::conjunction:
      return x && y;
    case Combine::disjunction:
      return x || y;
    case Combine::exclusive_or:
      return x != y;
    case Combine::implication:
      return !x || y;
    case Combine::equivalence:
      return x == y;
    default:
      return x && !y;
  }
}

/// The formula of a product state from those of its components.
inline std::optional<ltl::Formula> combine(Combine how, const std::optional<ltl::Formula>& x,
                                           const std::optional<ltl::Formula>& y) {
  if (!x || !y) return std::nullopt;
  switch (how) {
    case Combine::conjunction:
      return *x & *y;
    case Combine::disjunction:
      return *x | *y;
    case Combine::exclusive_or:
      return exclusive_or(*x, *y);
    case Combine::implication:
      return implies(*x, *y);
    case Combine::equivalence:
      return equiv(*x, *y);
    default:
      return *x & !*y;
  }
}

/// The formula of state s of an operand (the sink: false).
inline std::optional<ltl::Formula> formula_or_false(const Dfa& d, std::uint32_t s) {
  if (s >= d.num_states()) return ltl::Formula::ff();
  return d.formula(s);
}

/// The minimal product of a and b (see product()); with a tracker, within its budgets;
/// with `formulas`, the states get the combined formulas of their components.
Dfa product_of(const Dfa& a, const Dfa& b, Combine how, BudgetTracker* tracker, bool formulas);
/// The minimal complement of a (see complement()), likewise.
Dfa complement_of(const Dfa& a, BudgetTracker* tracker, bool formulas);

}  // namespace detail

inline std::vector<std::string> merge_propositions(const std::vector<std::string>& a,
                                                   const std::vector<std::string>& b) {
  std::vector<std::string> merged = a;
  for (const auto& name : b) {
    bool found = false;
    for (const auto& m : merged) found = found || m == name;
    if (!found) merged.push_back(name);
  }
  return merged;
}

namespace detail {

inline Dfa product_of(const Dfa& a, const Dfa& b, Combine how, BudgetTracker* tracker,
                      bool formulas) {
  std::vector<std::string> aps = merge_propositions(a.aps(), b.aps());
  Mtbdd in(64);
  in.attach(tracker);
  const Operand oa = load(a, variables_in(a.aps(), aps), in);
  const Operand ob = load(b, variables_in(b.aps(), aps), in);
  TransitionSystem ts;
  ts.dd.attach(tracker);
  const ScopedMeter meter(tracker, [&](std::size_t& nodes, std::size_t& bytes) {
    nodes += in.size() + ts.dd.size();
    bytes += in.bytes() + ts.dd.bytes() + ts.roots.capacity() * 5;
  });
  PairExplorer ex(in, oa, ob, ts.dd, tracker);
  ts.initial = ex.pair(oa.initial, ob.initial);
  for (std::uint32_t i = 0; i < ex.size(); ++i) {
    const NodeId root = ex.transitions(i);
    const auto [p, q] = ex.components(i);
    ts.add_state(combine(how, oa.accepting[p] != 0, ob.accepting[q] != 0));
    ts.roots[i] = root;
    if (tracker != nullptr) tracker->frontier = ex.size() - i;
  }
  ts.dead = ts.add_state(false);
  ts.roots[ts.dead] = ts.dd.leaf(ts.dead);
  const std::uint32_t pairs = ts.dead;
  return minimize_system(
      std::move(aps), ts,
      [&](std::uint32_t r) -> std::optional<ltl::Formula> {
        if (!formulas || r >= pairs) return std::nullopt;
        const auto [p, q] = ex.components(r);
        return combine(how, formula_or_false(a, p), formula_or_false(b, q));
      },
      tracker);
}

}  // namespace detail

inline Dfa product(const Dfa& a, const Dfa& b, Combine how) {
  return detail::product_of(a, b, how, nullptr, false);
}

namespace detail {

inline Dfa complement_of(const Dfa& a, BudgetTracker* tracker, bool formulas) {
  std::vector<std::string> aps = a.aps();
  TransitionSystem ts;
  ts.dd.attach(tracker);
  const Operand op = load_states(a, ts, /*flip=*/true);  // the sink becomes accepting
  ts.dead = ts.add_state(false);
  ts.roots[ts.dead] = ts.dd.leaf(ts.dead);
  return minimize_system(
      std::move(aps), ts,
      [&](std::uint32_t s) -> std::optional<ltl::Formula> {
        if (!formulas || s > op.sink) return std::nullopt;
        if (s == op.sink) return ltl::Formula::tt();
        const auto& f = a.formula(s);
        if (!f) return std::nullopt;
        return !*f;
      },
      tracker);
}

}  // namespace detail

inline Dfa complement(const Dfa& a) { return detail::complement_of(a, nullptr, false); }

}  // namespace tandem::automata
