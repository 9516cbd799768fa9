// SPDX-License-Identifier: MIT
#pragma once
/// \file Boolean operations on DFAs: product (intersection, union, difference, symmetric
/// difference), complement, and minimisation of any Dfa.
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

#include <tandem/automata/detail/bdd.hpp>
#include <tandem/automata/detail/minimise.hpp>
#include <tandem/automata/dfa.hpp>
#include <tandem/config.hpp>

namespace tandem::automata {

/// How the acceptance of a product state follows from its two components.
enum class Combine { conjunction, disjunction, exclusive_or, difference };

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
/// The minimal DFA of the language of any Dfa (unreachable and dead states dropped,
/// equivalent states merged). State formulas of a to_dfa automaton are kept.
Dfa minimize(const Dfa& a);

/// The propositions of both, `a`'s first, then `b`'s that are new.
std::vector<std::string> merge_propositions(const std::vector<std::string>& a,
                                            const std::vector<std::string>& b);

// Implementation

namespace detail {

/// A Dfa's complete transition function as diagrams in a shared Mtbdd: states 0..n-1 and
/// the sink n, leaves are state indices.
struct Operand {
  std::vector<NodeId> roots;
  std::vector<char> accepting;
  std::uint32_t sink = 0;
  std::uint32_t initial = 0;
};

/// The BDD (in `bdd`) of a guard whose proposition i is variable var_of[i].
inline NodeId guard_bdd(const Guard& g, const std::vector<std::uint32_t>& var_of, Bdd& bdd) {
  NodeId r = bdd_false;
  std::vector<std::pair<std::uint32_t, bool>> lits;
  for (const Cube& c : g.cubes()) {
    lits.clear();
    for (std::uint64_t rest = c.care; rest != 0; rest &= rest - 1) {
      const auto i = static_cast<std::size_t>(std::countr_zero(rest));
      lits.emplace_back(var_of[i], ((c.value >> i) & 1U) != 0);
    }
    std::sort(lits.begin(), lits.end());
    NodeId cube = bdd_true;
    for (std::size_t k = lits.size(); k-- > 0;)
      cube = lits[k].second ? bdd.mk(lits[k].first, bdd_false, cube)
                            : bdd.mk(lits[k].first, cube, bdd_false);
    r = bdd.bor(r, cube);
  }
  return r;
}

/// if g (a BDD) then leaf a else m (both in dd).
inline NodeId mt_ite(const Bdd& bdd, NodeId g, NodeId a, NodeId m, Mtbdd& dd,
                     std::unordered_map<std::uint64_t, NodeId>& memo) {
  if (g == bdd_true) return a;
  if (g == bdd_false) return m;
  const std::uint64_t key = (std::uint64_t{g} << 32U) | m;
  if (auto it = memo.find(key); it != memo.end()) return it->second;
  const std::uint32_t v = std::min(bdd.var(g), dd.var(m));
  const NodeId g0 = bdd.var(g) == v ? bdd.lo(g) : g;
  const NodeId g1 = bdd.var(g) == v ? bdd.hi(g) : g;
  const NodeId m0 = dd.var(m) == v ? dd.lo(m) : m;
  const NodeId m1 = dd.var(m) == v ? dd.hi(m) : m;
  const NodeId lo = mt_ite(bdd, g0, a, m0, dd, memo);
  const NodeId hi = mt_ite(bdd, g1, a, m1, dd, memo);
  const NodeId r = dd.mk(v, lo, hi);
  memo.emplace(key, r);
  return r;
}

/// Load `d` into `dd`, proposition i of d being variable var_of[i].
inline Operand load(const Dfa& d, const std::vector<std::uint32_t>& var_of, Mtbdd& dd) {
  Operand op;
  const auto n = static_cast<std::uint32_t>(d.num_states());
  op.sink = n;
  op.initial = static_cast<std::uint32_t>(d.initial());
  op.accepting.resize(n + 1, 0);
  for (std::uint32_t s = 0; s < n; ++s) op.accepting[s] = d.accepting(s) ? 1 : 0;
  op.roots.resize(n + 1);
  op.roots[n] = dd.leaf(n);
  bool monotone = true;
  for (std::size_t i = 1; i < var_of.size(); ++i) monotone = monotone && var_of[i - 1] < var_of[i];
  if (const SymbolicTransitions* t = d.symbolic(); t != nullptr && monotone) {
    // Copy the diagrams, renaming variables (the order is kept).
    std::vector<NodeId> copied(t->nodes.size(), 0);
    for (std::size_t k = 0; k < t->nodes.size(); ++k) {  // children precede parents
      const auto& node = t->nodes[k];
      if (node.var == SymbolicTransitions::leaf_var) {
        copied[k] = dd.leaf(node.lo == SymbolicTransitions::no_state ? n : node.lo);
      } else {
        copied[k] = dd.mk(var_of[node.var], copied[node.lo], copied[node.hi]);
      }
    }
    for (std::uint32_t s = 0; s < n; ++s) op.roots[s] = copied[t->roots[s]];
    return op;
  }
  const DfaGraph& g = d.graph();
  Bdd bdd(64);
  std::unordered_map<std::uint64_t, NodeId> memo;
  for (std::uint32_t s = 0; s < n; ++s) {
    NodeId m = dd.leaf(n);
    for (auto e : boost::make_iterator_range(boost::out_edges(s, g))) {
      const NodeId gb = guard_bdd(g[e].guard, var_of, bdd);
      memo.clear();
      m = mt_ite(bdd, gb, dd.leaf(static_cast<std::uint32_t>(boost::target(e, g))), m, dd, memo);
    }
    op.roots[s] = m;
  }
  return op;
}

inline std::vector<std::uint32_t> variables_in(const std::vector<std::string>& own,
                                               const std::vector<std::string>& merged) {
  std::vector<std::uint32_t> v;
  for (const auto& name : own)
    for (std::size_t i = 0; i < merged.size(); ++i)
      if (merged[i] == name) v.push_back(static_cast<std::uint32_t>(i));
  return v;
}

/// Explores the reachable pairs of two loaded operands; pair states are numbered in
/// discovery order, their diagrams built in `out`.
class PairExplorer {
 public:
  PairExplorer(const Mtbdd& in, const Operand& a, const Operand& b, Mtbdd& out)
      : in_(in), a_(a), b_(b), out_(out) {}

  std::uint32_t pair(std::uint32_t p, std::uint32_t q) {
    const std::uint64_t key = (std::uint64_t{p} << 32U) | q;
    auto [it, inserted] = ids_.emplace(key, static_cast<std::uint32_t>(pairs_.size()));
    if (inserted) pairs_.emplace_back(p, q);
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
};

inline bool combine(Combine how, bool x, bool y) {
  switch (how) {
    case Combine::conjunction:
      return x && y;
    case Combine::disjunction:
      return x || y;
    case Combine::exclusive_or:
      return x != y;
    default:
      return x && !y;
  }
}

}  // namespace detail

inline std::vector<std::string> merge_propositions(const std::vector<std::string>& a,
                                                   const std::vector<std::string>& b) {
  std::vector<std::string> merged = a;
  for (const auto& name : b) {
    bool found = false;
    for (const auto& m : merged) found = found || m == name;
    if (!found) merged.push_back(name);
  }
  if (merged.size() > max_propositions)
    throw Error(std::string("the two automata have ") + std::to_string(merged.size()) +
                " propositions together; at most 64 are supported");
  return merged;
}

inline Dfa product(const Dfa& a, const Dfa& b, Combine how) {
  std::vector<std::string> aps = merge_propositions(a.aps(), b.aps());
  detail::Mtbdd in(64);
  const detail::Operand oa = detail::load(a, detail::variables_in(a.aps(), aps), in);
  const detail::Operand ob = detail::load(b, detail::variables_in(b.aps(), aps), in);
  detail::TransitionSystem ts;
  detail::PairExplorer ex(in, oa, ob, ts.dd);
  ts.initial = ex.pair(oa.initial, ob.initial);
  for (std::uint32_t i = 0; i < ex.size(); ++i) {
    const detail::NodeId root = ex.transitions(i);
    const auto [p, q] = ex.components(i);
    ts.add_state(detail::combine(how, oa.accepting[p] != 0, ob.accepting[q] != 0));
    ts.roots[i] = root;
  }
  ts.dead = ts.add_state(false);
  ts.roots[ts.dead] = ts.dd.leaf(ts.dead);
  return detail::minimise(std::move(aps), ts,
                          [](std::uint32_t) { return std::optional<ltl::Formula>{}; });
}

namespace detail {

/// `a`'s states and diagrams, over its own propositions, loaded into `ts` (acceptance
/// flipped when `flip`); the shared first half of complement and minimize.
inline Operand load_states(const Dfa& a, TransitionSystem& ts, bool flip) {
  std::vector<std::uint32_t> vars(a.aps().size());
  for (std::size_t i = 0; i < vars.size(); ++i) vars[i] = static_cast<std::uint32_t>(i);
  Operand op = load(a, vars, ts.dd);
  for (std::size_t s = 0; s < op.roots.size(); ++s) {
    ts.add_state((op.accepting[s] != 0) != flip);
    ts.roots[s] = op.roots[s];
  }
  ts.initial = op.initial;
  return op;
}

}  // namespace detail

inline Dfa complement(const Dfa& a) {
  std::vector<std::string> aps = a.aps();
  detail::TransitionSystem ts;
  detail::load_states(a, ts, /*flip=*/true);  // the sink becomes accepting
  ts.dead = ts.add_state(false);
  ts.roots[ts.dead] = ts.dd.leaf(ts.dead);
  return detail::minimise(std::move(aps), ts,
                          [](std::uint32_t) { return std::optional<ltl::Formula>{}; });
}

inline Dfa minimize(const Dfa& a) {
  std::vector<std::string> aps = a.aps();
  detail::TransitionSystem ts;
  const detail::Operand op = detail::load_states(a, ts, /*flip=*/false);
  ts.dead = op.sink;
  return detail::minimise(std::move(aps), ts, [&](std::uint32_t s) -> std::optional<ltl::Formula> {
    if (s < a.num_states()) return a.formula(s);
    return std::nullopt;
  });
}

}  // namespace tandem::automata
