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
/// The reachable states are then minimised by partition refinement on hash-consed
/// transition signatures (multi-terminal diagrams over the propositions whose leaves are
/// the classes of the targets), and the class of the rejecting sink is dropped. The
/// result is the minimal DFA, unique up to isomorphism, with states numbered in
/// breadth-first order from the initial state 0. Letters are never enumerated.
///
/// Co-safe semantics reads X and X[!] as plain next on infinite words; a state is
/// accepting when every infinite continuation satisfies its obligation, i.e. when no
/// infinite path from it avoids the obligation `true` (exact for the syntactically
/// co-safe formulas, whose satisfying words all reach `true`).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/automata/detail/bdd.hpp>
#include <tandem/automata/detail/minimise.hpp>
#include <tandem/automata/dfa.hpp>
#include <tandem/config.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>

namespace tandem::automata {

enum class Semantics {
  finite,  ///< LTLf on non-empty finite traces (X weak, X[!] strong)
  cosafe,  ///< the good prefixes of a co-safe LTL formula (infinite words)
};

/// What a long construction reports to `DfaOptions::progress`.
struct DfaProgress {
  std::size_t states = 0;     ///< states explored so far (before minimisation)
  std::size_t bdd_nodes = 0;  ///< decision-diagram nodes in use
};

struct DfaOptions {
  /// Stop with StateBudgetExceeded when exploration finds more states than this.
  std::size_t max_states = 1'000'000;
  /// Give each state of the result its formula (DfaState::formula).
  bool state_formulas = true;
  /// Called every `progress_interval` explored states (e.g. to print on stderr).
  std::function<void(const DfaProgress&)> progress{};
  std::size_t progress_interval = 16384;
};

/// The construction explored more states than `DfaOptions::max_states`.
class StateBudgetExceeded : public Error {
 public:
  StateBudgetExceeded(std::size_t budget, std::size_t formula_size)
      : Error(std::string("the automaton needs more than ") + std::to_string(budget) +
              " states (the state budget) for a formula of size " + std::to_string(formula_size) +
              "; raise max_states or simplify the formula"),
        budget_(budget),
        formula_size_(formula_size) {}
  std::size_t budget() const { return budget_; }
  std::size_t formula_size() const { return formula_size_; }

 private:
  std::size_t budget_;
  std::size_t formula_size_;
};

/// A formula given with Semantics::cosafe is not syntactically co-safe.
class NotCosafe : public Error {
 public:
  NotCosafe(const std::string& op, ltl::Formula where)
      : Error("the formula is not syntactically co-safe: the operator " + op + " in '" +
              ltl::to_string(where) +
              "' is outside the class (co-safe formulas use F, U, M, X and boolean "
              "operators, with G, R, W only under an odd number of negations)"),
        op_(op),
        where_(where) {}
  const std::string& op() const { return op_; }
  ltl::Formula where() const { return where_; }

 private:
  std::string op_;
  ltl::Formula where_;
};

/// The formula has more propositions than a Letter has bits.
class TooManyPropositions : public Error {
 public:
  explicit TooManyPropositions(std::size_t count)
      : Error(std::string("the formula has ") + std::to_string(count) +
              " atomic propositions; automata support at most 64") {}
};

/// The minimal DFA (no rejecting sink) of `f`. Every state can reach acceptance, except
/// the single non-accepting initial state of an empty language.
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

/// A small open-addressing map from 32-bit keys to 32-bit values.
class U32Map {
 public:
  static constexpr std::uint32_t none = 0xffffffffU;
  explicit U32Map(std::size_t expected = 16) {
    std::size_t cap = 16;
    while (cap < expected * 2) cap <<= 1U;
    keys_.assign(cap, none);
    values_.assign(cap, none);
  }
  std::uint32_t find(std::uint32_t key) const {
    std::size_t mask = keys_.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == none) return none;
    }
  }
  void insert(std::uint32_t key, std::uint32_t value) {
    std::size_t mask = keys_.size() - 1;
    std::size_t i = mix(key) & mask;
    while (keys_[i] != none && keys_[i] != key) i = (i + 1) & mask;
    if (keys_[i] == none) ++count_;
    keys_[i] = key;
    values_[i] = value;
    if (count_ * 2 > keys_.size()) grow();
  }

 private:
  static std::size_t mix(std::uint32_t k) {
    return static_cast<std::size_t>((std::uint64_t{k} * 0x9e3779b97f4a7c15ULL) >> 20U);
  }
  void grow() {
    std::vector<std::uint32_t> k(keys_.size() * 2, none);
    std::vector<std::uint32_t> v(keys_.size() * 2, none);
    k.swap(keys_);
    v.swap(values_);
    count_ = 0;
    for (std::size_t i = 0; i < k.size(); ++i)
      if (k[i] != none) insert(k[i], v[i]);
  }
  std::vector<std::uint32_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t count_ = 0;
};

class DfaBuilder {
 public:
  DfaBuilder(ltl::Formula f, Semantics semantics, const DfaOptions& options)
      : root_(f), finite_(semantics == Semantics::finite), options_(options), bdd_(256) {
    collect_aps();
    last_var_ = static_cast<std::uint32_t>(aps_.size());
  }

  Dfa build() {
    explore();
    if (!finite_) cosafe_acceptance();
    TransitionSystem ts = system();
    if (options_.state_formulas)
      ts.recipe = [this](const std::vector<std::uint32_t>& reps) { return recipe(reps); };
    return minimise(std::move(aps_), ts,
                    [](std::uint32_t) { return std::optional<ltl::Formula>{}; });
  }

 private:
  using Formula = ltl::Formula;
  using Op = ltl::Op;
  static constexpr std::uint32_t none = 0xffffffffU;

  struct StateRec {
    NodeId obligation;  // BDD over temporal atoms
    bool accepting;
    NodeId delta = bdd_false;  // derivative of `obligation`
  };

  void collect_aps() {
    U32Map seen(32);
    root_.traverse([&](Formula g) {
      if (seen.find(g.id()) != U32Map::none) return true;
      seen.insert(g.id(), 0);
      if (g.is_ap()) {
        ap_var_.insert(g.id(), static_cast<std::uint32_t>(aps_.size()));
        aps_.emplace_back(g.ap_name());
      }
      return false;
    });
    if (aps_.size() > max_propositions) throw TooManyPropositions(aps_.size());
  }

  // The BDD variable of a temporal atom (allocated on first use, after L).
  NodeId atom(Formula f) {
    std::uint32_t v = atom_var_.find(f.id());
    if (v == U32Map::none) {
      v = last_var_ + 1 + static_cast<std::uint32_t>(atoms_.size());
      atoms_.push_back(f);
      atom_var_.insert(f.id(), v);
    }
    return bdd_.ithvar(v);
  }

  // The boolean structure of f over its temporal atoms.
  NodeId encode(Formula f) {
    switch (f.op()) {
      case Op::tt:
        return bdd_true;
      case Op::ff:
        return bdd_false;
      case Op::negation:
      case Op::conjunction:
      case Op::disjunction:
      case Op::exclusive_or:
      case Op::implication:
      case Op::equivalence:
        break;
      default:
        return atom(f);
    }
    if (NodeId m = encode_memo_.find(f.id()); m != U32Map::none) return m;
    NodeId r = bdd_false;
    switch (f.op()) {
      case Op::negation:
        r = bdd_.bnot(encode(f[0]));
        break;
      case Op::conjunction:
        r = bdd_true;
        for (Formula k : f.children()) r = bdd_.band(r, encode(k));
        break;
      case Op::disjunction:
        for (Formula k : f.children()) r = bdd_.bor(r, encode(k));
        break;
      case Op::exclusive_or:
        r = bdd_.bxor(encode(f[0]), encode(f[1]));
        break;
      case Op::implication:
        r = bdd_.bimp(encode(f[0]), encode(f[1]));
        break;
      default:
        r = bdd_.biff(encode(f[0]), encode(f[1]));
        break;
    }
    encode_memo_.insert(f.id(), r);
    return r;
  }

  // X g (weak) and X[!] g (strong) as derivative terminals.
  NodeId weak_next(NodeId continuation) {
    return finite_ ? bdd_.bor(bdd_.ithvar(last_var_), continuation) : continuation;
  }
  NodeId strong_next(NodeId continuation) {
    return finite_ ? bdd_.band(bdd_.nithvar(last_var_), continuation) : continuation;
  }

  // The derivative of a formula.
  NodeId delta(Formula f) {
    if (f.is_tt()) return bdd_true;
    if (f.is_ff()) return bdd_false;
    if (NodeId m = delta_memo_.find(f.id()); m != U32Map::none) return m;
    NodeId r = bdd_false;
    switch (f.op()) {
      case Op::ap:
        r = bdd_.ithvar(ap_var_.find(f.id()));
        break;
      case Op::negation:
        r = bdd_.bnot(delta(f[0]));
        break;
      case Op::conjunction:
        r = bdd_true;
        for (Formula k : f.children()) r = bdd_.band(r, delta(k));
        break;
      case Op::disjunction:
        for (Formula k : f.children()) r = bdd_.bor(r, delta(k));
        break;
      case Op::exclusive_or:
        r = bdd_.bxor(delta(f[0]), delta(f[1]));
        break;
      case Op::implication:
        r = bdd_.bimp(delta(f[0]), delta(f[1]));
        break;
      case Op::equivalence:
        r = bdd_.biff(delta(f[0]), delta(f[1]));
        break;
      case Op::next:
        r = weak_next(encode(f[0]));
        break;
      case Op::strong_next:
        r = strong_next(encode(f[0]));
        break;
      case Op::finally:
        r = bdd_.bor(delta(f[0]), strong_next(atom(f)));
        break;
      case Op::globally:
        r = bdd_.band(delta(f[0]), weak_next(atom(f)));
        break;
      case Op::until:
        r = bdd_.bor(delta(f[1]), bdd_.band(delta(f[0]), strong_next(atom(f))));
        break;
      case Op::release:
        r = bdd_.band(delta(f[1]), bdd_.bor(delta(f[0]), weak_next(atom(f))));
        break;
      case Op::weak_until:
        r = bdd_.bor(delta(f[1]), bdd_.band(delta(f[0]), weak_next(atom(f))));
        break;
      case Op::strong_release:
        r = bdd_.band(delta(f[1]), bdd_.bor(delta(f[0]), strong_next(atom(f))));
        break;
      default:
        TANDEM_ASSERT(false);
        break;
    }
    delta_memo_.insert(f.id(), r);
    return r;
  }

  // The derivative of an obligation (a BDD over temporal atoms): substitute each atom by
  // its derivative.
  NodeId compose(NodeId s) {
    if (bdd_.is_terminal(s)) return s;
    if (s < compose_memo_.size() && compose_memo_[s] != none) return compose_memo_[s];
    const BddNode n = bdd_.node(s);
    const Formula a = atoms_[n.var - last_var_ - 1];
    const NodeId d = delta(a);
    const NodeId hi = compose(n.hi);
    const NodeId lo = compose(n.lo);
    const NodeId r = bdd_.ite(d, hi, lo);
    if (compose_memo_.size() <= s)
      compose_memo_.resize(std::max<std::size_t>(s + 1, bdd_.size()), none);
    compose_memo_[s] = r;
    return r;
  }

  // The state a derivative leaf stands for.
  std::uint32_t leaf_state(NodeId leaf) {
    NodeId obligation = leaf;
    bool acc = false;
    if (finite_) {
      if (leaf == bdd_true) {
        acc = true;
      } else if (leaf != bdd_false) {
        const BddNode n = bdd_.node(leaf);
        TANDEM_ASSERT(n.var == last_var_ && bdd_.is_terminal(n.hi));
        obligation = n.lo;
        acc = n.hi == bdd_true;
      }
    }
    return state_of(obligation, acc);
  }

  std::uint32_t state_of(NodeId obligation, bool acc) {
    const std::uint32_t key = obligation * 2U + (acc ? 1U : 0U);
    std::uint32_t s = state_index_.find(key);
    if (s != U32Map::none) return s;
    s = static_cast<std::uint32_t>(states_.size());
    if (states_.size() > options_.max_states)
      throw StateBudgetExceeded(options_.max_states, root_.tree_size());
    states_.push_back(StateRec{obligation, acc});
    state_index_.insert(key, s);
    return s;
  }

  bool is_leaf(NodeId n) const { return bdd_.var(n) >= last_var_; }

  void explore() {
    state_of(bdd_false, false);  // the sink, state 0
    initial_ = state_of(encode(root_), false);
    std::vector<NodeId> stack;
    for (std::uint32_t i = 0; i < states_.size(); ++i) {
      const NodeId d = compose(states_[i].obligation);
      states_[i].delta = d;
      // Visit the proposition part of the derivative once over all states: new leaves are
      // new successor states.
      stack.push_back(d);
      while (!stack.empty()) {
        const NodeId n = stack.back();
        stack.pop_back();
        if (n < visited_.size() && visited_[n] != 0) continue;
        if (visited_.size() <= n) visited_.resize(std::max<std::size_t>(n + 1, bdd_.size() * 2), 0);
        visited_[n] = 1;
        if (is_leaf(n)) {
          leaf_state_.insert(n, leaf_state(n));
          continue;
        }
        stack.push_back(bdd_.hi(n));
        stack.push_back(bdd_.lo(n));
      }
      if (options_.progress && (i + 1) % options_.progress_interval == 0)
        options_.progress(DfaProgress{i + 1, bdd_.size()});
    }
  }

  // Co-safe: accepting = no infinite path avoids the obligation `true` (greatest fixpoint
  // of the states that can stay away from it).
  void cosafe_acceptance() {
    const std::size_t n = states_.size();
    std::vector<char> bad(n, 1);
    for (std::size_t s = 0; s < n; ++s)
      if (states_[s].obligation == bdd_true) bad[s] = 0;
    std::uint32_t epoch = 0;
    std::vector<std::uint32_t> stamp;
    std::vector<char> value;
    bool changed = true;
    while (changed) {
      changed = false;
      ++epoch;
      stamp.resize(bdd_.size(), 0);
      value.resize(bdd_.size(), 0);
      // reaches_bad(node): some letter path leads to a bad state.
      std::function<bool(NodeId)> reach = [&](NodeId x) -> bool {
        if (stamp[x] == epoch) return value[x] != 0;
        bool r = false;
        if (is_leaf(x)) {
          r = bad[leaf_state_.find(x)] != 0;
        } else {
          r = reach(bdd_.lo(x)) || reach(bdd_.hi(x));
        }
        stamp[x] = epoch;
        value[x] = r ? 1 : 0;
        return r;
      };
      for (std::size_t s = 0; s < n; ++s) {
        if (bad[s] && !reach(states_[s].delta)) {
          bad[s] = 0;
          changed = true;
        }
      }
    }
    for (std::size_t s = 0; s < n; ++s) states_[s].accepting = bad[s] == 0;
  }

  // The exploration as a transition system over propositions, leaves = state indices.
  TransitionSystem system() {
    TransitionSystem ts(bdd_.size());
    for (const StateRec& r : states_) ts.add_state(r.accepting);
    ts.initial = initial_;
    ts.dead = 0;
    std::vector<NodeId> memo(bdd_.size(), none);
    auto convert = [&](auto&& self, NodeId x) -> NodeId {
      if (memo[x] != none) return memo[x];
      NodeId r = 0;
      if (is_leaf(x)) {
        r = ts.dd.leaf(leaf_state_.find(x));
      } else {
        const BddNode nd = bdd_.node(x);
        const NodeId lo = self(self, nd.lo);
        const NodeId hi = self(self, nd.hi);
        r = ts.dd.mk(nd.var, lo, hi);
      }
      memo[x] = r;
      return r;
    };
    for (std::size_t s = 0; s < states_.size(); ++s)
      ts.roots[s] = convert(convert, states_[s].delta);
    return ts;
  }

  // The obligations of the representative states, copied into a small BDD for the Dfa to
  // turn into formulas on demand.
  std::shared_ptr<const FormulaRecipe> recipe(const std::vector<std::uint32_t>& reps) {
    auto r = std::make_shared<FormulaRecipe>();
    r->atoms = atoms_;
    r->nodes.push_back(BddNode{terminal_var, 0, 0});
    r->nodes.push_back(BddNode{terminal_var, 1, 1});
    std::vector<std::uint32_t> copied(bdd_.size(), none);
    copied[bdd_false] = 0;
    copied[bdd_true] = 1;
    auto copy = [&](auto&& self, NodeId x) -> std::uint32_t {
      if (copied[x] != none) return copied[x];
      const BddNode n = bdd_.node(x);
      const std::uint32_t lo = self(self, n.lo);
      const std::uint32_t hi = self(self, n.hi);
      copied[x] = static_cast<std::uint32_t>(r->nodes.size());
      r->nodes.push_back(BddNode{n.var - last_var_ - 1, lo, hi});
      return copied[x];
    };
    for (std::uint32_t s : reps) {
      // An index past the explored states is the minimiser's non-accepting copy of the
      // initial state.
      const StateRec& rec = s < states_.size() ? states_[s] : states_[initial_];
      r->roots.push_back(copy(copy, rec.obligation));
    }
    return r;
  }

  Formula root_;
  bool finite_;
  const DfaOptions& options_;
  Bdd bdd_;
  std::vector<std::string> aps_;
  U32Map ap_var_{16};
  std::uint32_t last_var_ = 0;
  std::vector<Formula> atoms_;
  U32Map atom_var_{16};
  U32Map encode_memo_{16};
  U32Map delta_memo_{16};
  std::vector<NodeId> compose_memo_;
  std::vector<StateRec> states_;
  U32Map state_index_{16};
  U32Map leaf_state_{16};
  std::vector<char> visited_;
  std::uint32_t initial_ = 0;
};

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
    throw NotCosafe(op, where);
  }
  return detail::DfaBuilder(f, semantics, options).build();
}

}  // namespace tandem::automata
