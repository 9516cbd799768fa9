// SPDX-License-Identifier: MIT
#pragma once
/// \file The direct construction of to_dfa (internal): symbolic derivatives of the whole
/// formula, then minimization. See to_dfa.hpp for the algorithm.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/automata/budget.hpp>
#include <tandem/automata/detail/bdd.hpp>
#include <tandem/automata/detail/minimize.hpp>
#include <tandem/automata/dfa.hpp>
#include <tandem/config.hpp>
#include <tandem/ltl/formula.hpp>

namespace tandem::automata::detail {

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
  std::size_t bytes() const {
    return (keys_.capacity() + values_.capacity()) * sizeof(std::uint32_t);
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

/// The direct construction: derivatives of the whole formula, then minimization.
class DfaBuilder {
 public:
  /// `order`, when given, lists the propositions of f (and maybe more) in the order the
  /// result's aps() take (by default: their first appearance in f).
  DfaBuilder(ltl::Formula f, bool finite, bool state_formulas, BudgetTracker& tracker,
             const std::vector<std::string>* order = nullptr)
      : root_(std::move(f)),
        finite_(finite),
        state_formulas_(state_formulas),
        tracker_(tracker),
        budget_(tracker.budget()),
        bdd_(256),
        meter_(&tracker, [this](std::size_t& nodes, std::size_t& bytes) {
          nodes += bdd_.size();
          bytes += this->bytes();
        }) {
    collect_aps();
    if (order != nullptr) reorder_aps(*order);
    last_var_ = static_cast<std::uint32_t>(aps_.size());
    bdd_.attach(&tracker_);
  }

  Dfa build() {
    tracker_.phase = "exploring";
    explore();
    if (!finite_) cosafe_acceptance();
    TransitionSystem ts = system();
    if (state_formulas_)
      ts.recipe = [this](const std::vector<std::uint32_t>& reps) { return recipe(reps); };
    tracker_.phase = "minimizing";
    return minimize_system(
        std::move(aps_), ts, [](std::uint32_t) { return std::optional<ltl::Formula>{}; },
        &tracker_);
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
        ap_formulas_.push_back(g);
      }
      return false;
    });
    if (aps_.size() > budget_.max_propositions)
      throw automata_errors::propositions(aps_.size(), budget_.max_propositions);
  }

  // The propositions in the order of `order` (each is in it).
  void reorder_aps(const std::vector<std::string>& order) {
    std::vector<std::pair<std::size_t, std::uint32_t>> rank;  // (rank, old index)
    for (std::uint32_t i = 0; i < aps_.size(); ++i) {
      const auto it = std::find(order.begin(), order.end(), aps_[i]);
      TANDEM_ASSERT(it != order.end());
      rank.emplace_back(static_cast<std::size_t>(it - order.begin()), i);
    }
    std::sort(rank.begin(), rank.end());
    std::vector<std::string> names;
    std::vector<std::uint32_t> new_index(aps_.size());
    for (std::uint32_t k = 0; k < rank.size(); ++k) {
      new_index[rank[k].second] = k;
      names.push_back(aps_[rank[k].second]);
    }
    ap_var_ = U32Map(aps_.size() + 16);
    for (std::uint32_t i = 0; i < aps_.size(); ++i)
      ap_var_.insert(ap_formulas_[i].id(), new_index[i]);
    aps_ = std::move(names);
  }

  // Bytes of the construction's tables (for the memory budget).
  std::size_t bytes() const {
    return bdd_.bytes() + compose_memo_.capacity() * sizeof(NodeId) + visited_.capacity() +
           states_.capacity() * sizeof(StateRec) + state_index_.bytes() + leaf_state_.bytes() +
           encode_memo_.bytes() + delta_memo_.bytes() + atom_var_.bytes() + counting_bytes_;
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
    if (f.op() == Op::tt) return bdd_true;
    if (f.op() == Op::ff) return bdd_false;
    if (!ltl::is_boolean_connective(f.op())) return atom(f);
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
    if (states_.size() > budget_.max_states)  // state 0 is the sink
      throw automata_errors::states(budget_.max_states, root_.tree_size());
    states_.push_back(StateRec{obligation, acc});
    state_index_.insert(key, s);
    tracker_.states = states_.size() - 1;
    return s;
  }

  // The derivative of obligation s, built from the top: the propositions are split first,
  // so that the successor states are found one by one and the state budget is checked as
  // each one appears. Slower than compose() on large derivatives; used when compose() alone
  // passes the soft limit (a derivative much larger than the states left in the budget).
  NodeId derive_counting(NodeId s) {
    // The atoms of s (BDD variables, increasing) and their derivatives.
    std::vector<std::uint32_t> vars;
    {
      std::vector<NodeId> stack{s};
      std::unordered_map<NodeId, char> seen;
      while (!stack.empty()) {
        const NodeId x = stack.back();
        stack.pop_back();
        if (bdd_.is_terminal(x) || !seen.emplace(x, 0).second) continue;
        vars.push_back(bdd_.var(x));
        stack.push_back(bdd_.lo(x));
        stack.push_back(bdd_.hi(x));
      }
      std::sort(vars.begin(), vars.end());
      vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    }
    std::vector<NodeId> sub(vars.size());
    for (std::size_t k = 0; k < vars.size(); ++k) sub[k] = delta(atoms_[vars[k] - last_var_ - 1]);
    struct Hash {
      std::size_t operator()(const std::vector<NodeId>& v) const noexcept {
        std::uint64_t h = v.size();
        for (NodeId x : v) h = hash_triple(h, x, 0x51);
        return static_cast<std::size_t>(h);
      }
    };
    std::unordered_map<std::vector<NodeId>, NodeId, Hash> memo;
    std::unordered_map<NodeId, NodeId> leaf_memo;
    // s with atom vars[k] replaced by sub[k] (all below the propositions).
    auto substitute = [&](auto&& self, NodeId x, const std::vector<NodeId>& with) -> NodeId {
      if (bdd_.is_terminal(x)) return x;
      if (auto it = leaf_memo.find(x); it != leaf_memo.end()) return it->second;
      const auto k = static_cast<std::size_t>(
          std::lower_bound(vars.begin(), vars.end(), bdd_.var(x)) - vars.begin());
      const NodeId r =
          bdd_.ite(with[k], self(self, bdd_.hi(x), with), self(self, bdd_.lo(x), with));
      leaf_memo.emplace(x, r);
      return r;
    };
    auto down = [&](auto&& self, const std::vector<NodeId>& cur) -> NodeId {
      tracker_.tick();
      if (auto it = memo.find(cur); it != memo.end()) return it->second;
      std::uint32_t v = terminal_var;
      for (NodeId x : cur) v = std::min(v, bdd_.var(x));
      NodeId r = bdd_false;
      if (v >= last_var_) {
        leaf_memo.clear();
        r = substitute(substitute, s, cur);
        leaf_state_.insert(r, leaf_state(r));  // the state budget, at once
      } else {
        std::vector<NodeId> lo(cur.size());
        std::vector<NodeId> hi(cur.size());
        for (std::size_t k = 0; k < cur.size(); ++k) {
          const bool split = bdd_.var(cur[k]) == v;
          lo[k] = split ? bdd_.lo(cur[k]) : cur[k];
          hi[k] = split ? bdd_.hi(cur[k]) : cur[k];
        }
        const NodeId l = self(self, lo);
        const NodeId h = self(self, hi);
        r = bdd_.mk(v, l, h);
      }
      counting_bytes_ += cur.size() * sizeof(NodeId) + 48;
      memo.emplace(cur, r);
      return r;
    };
    const NodeId d = down(down, sub);
    counting_bytes_ = 0;
    return d;
  }

  // The derivative of state i's obligation: by compose(), or, when that passes a soft limit
  // on the nodes it creates, by derive_counting().
  NodeId derivative(std::uint32_t i) {
    const std::size_t left = budget_.max_states - std::min(budget_.max_states, states_.size());
    if (left > (std::size_t{1} << 40U)) return compose(states_[i].obligation);
    tracker_.set_soft_limit(tracker_.usage().first + 4 * left + 65536);
    try {
      const NodeId d = compose(states_[i].obligation);
      tracker_.set_soft_limit(0);
      return d;
    } catch (const SoftLimitReached&) {
      tracker_.set_soft_limit(0);
    }
    return derive_counting(states_[i].obligation);
  }

  bool is_leaf(NodeId n) const { return bdd_.var(n) >= last_var_; }

  void explore() {
    state_of(bdd_false, false);  // the sink, state 0
    initial_ = state_of(encode(root_), false);
    std::vector<NodeId> stack;
    for (std::uint32_t i = 0; i < states_.size(); ++i) {
      tracker_.frontier = states_.size() - i;
      const NodeId d = derivative(i);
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
      if ((i & 63U) == 63U) tracker_.check();
    }
    tracker_.frontier = 0;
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
    ts.dd.attach(&tracker_);
    const ScopedMeter meter(&tracker_, [&ts](std::size_t& nodes, std::size_t& bytes) {
      nodes += ts.dd.size();
      bytes += ts.dd.bytes() + ts.roots.capacity() * sizeof(NodeId);
    });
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
    ts.dd.attach(nullptr);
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
      // An index past the explored states is the minimizer's non-accepting copy of the
      // initial state.
      const StateRec& rec = s < states_.size() ? states_[s] : states_[initial_];
      r->roots.push_back(copy(copy, rec.obligation));
    }
    return r;
  }

  Formula root_;
  bool finite_;
  bool state_formulas_;
  BudgetTracker& tracker_;
  const DfaOptions& budget_;
  Bdd bdd_;
  std::vector<std::string> aps_;
  U32Map ap_var_{16};  // keyed by id: every key is a subformula of root_, which holds it
  std::vector<Formula> ap_formulas_;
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
  std::size_t counting_bytes_ = 0;
  ScopedMeter meter_;  // last: removed before the tables it measures go
};

}  // namespace tandem::automata::detail
