// SPDX-License-Identifier: MIT
#pragma once
/// \file `Formula`: an immutable, hash-consed LTL formula handle.
///
/// Equal formulas are the same node, so `==` and hashing are O(1). The factories
/// canonicalise as they build:
///  - n-ary `&` and `|` are flattened, their operands sorted (in a structural order that is
///    the same in every run: constants, then propositions and their negations by name, then
///    larger formulas) and deduplicated; `f & !f` is `false` and `f | !f` is `true`;
///  - constants fold and trivial identities apply (`!!f = f`, `F F f = F f`, `tt U f = F f`,
///    `f U f = f`, `X true = true`, `X[!] false = false`, `f -> f = true`, ...); every
///    rule holds for LTL over finite traces and over infinite words alike.
///
/// A `Formula` is a counted reference to its node, as in Spot: a node lives while a handle
/// or a parent node refers to it, and is then freed (its memory reused by the next node),
/// so memory follows the formulas in use, not every formula ever built. Copying a handle is
/// one atomic increment; construction and dropping a last reference take one lock; reading
/// a formula never locks. Handles may be copied and dropped from any thread.
///
/// Identity lasts as long as the node: `==`, `id()` and `std::hash` compare live formulas.
/// A map keyed by `Formula` keeps its keys alive; a raw `node()` pointer or an `id()` kept
/// after the last handle is gone may later name another formula.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <boost/container/small_vector.hpp>

#include <tandem/config.hpp>
#include <tandem/ltl/detail/node_table.hpp>

namespace tandem::ltl {

class Formula;

namespace detail {
/// A handle that takes over the reference the table counted for it (a node fresh from
/// `NodeTable::intern`).
Formula adopt_node(const Node* n) noexcept;
}  // namespace detail

class Formula {
 public:
  /// `true` (the empty conjunction).
  constexpr Formula() noexcept : node_(detail::tt_node()) {}
  Formula(const Formula& other) noexcept : node_(other.node_) { detail::retain(node_); }
  /// Leaves `other` as `true`.
  Formula(Formula&& other) noexcept : node_(other.node_) { other.node_ = detail::tt_node(); }
  // NOLINTNEXTLINE(bugprone-unhandled-self-assignment): retaining first makes `f = f` safe
  Formula& operator=(const Formula& other) noexcept {
    detail::retain(other.node_);  // first: `f = f` must not free the node
    detail::release(node_);
    node_ = other.node_;
    return *this;
  }
  /// Leaves `other` as `true`.
  Formula& operator=(Formula&& other) noexcept {
    if (this != &other) {
      detail::release(node_);
      node_ = other.node_;
      other.node_ = detail::tt_node();
    }
    return *this;
  }
  ~Formula() { detail::release(node_); }

  static Formula tt() noexcept;
  static Formula ff() noexcept;
  static Formula constant(bool value) noexcept { return value ? tt() : ff(); }
  /// The atomic proposition `name` (any non-empty text; throws tandem::Error on empty).
  static Formula ap(std::string_view name);
  /// A unary node: `op` is negation, next, strong_next, finally or globally.
  static Formula unop(Op op, const Formula& f);
  /// A binary node: `op` is exclusive_or, implication, equivalence, until, release,
  /// weak_until or strong_release.
  static Formula binop(Op op, Formula a, Formula b);
  /// An n-ary node: `op` is conjunction or disjunction.
  static Formula multop(Op op, std::span<const Formula> operands);
  static Formula multop(Op op, std::initializer_list<Formula> operands) {
    return multop(op, std::span<const Formula>(operands.begin(), operands.size()));
  }

  Op op() const noexcept { return node_->op; }
  /// Number of children (0 for constants and propositions).
  std::size_t arity() const noexcept { return node_->arity; }
  Formula operator[](std::size_t i) const noexcept {
    TANDEM_ASSERT(i < arity());
    return from_node(node_->kids[i]);
  }
  /// The children, as a range of Formula.
  class Children;
  Children children() const noexcept;

  /// The proposition's name (empty unless `is_ap()`); valid while the formula is alive.
  std::string_view ap_name() const noexcept {
    return node_->op == Op::ap ? node_->name : std::string_view();
  }
  /// Index of the node: unique among the formulas alive at the same time (a freed node's id
  /// is given to a later one), not stable across runs.
  std::uint32_t id() const noexcept { return node_->id; }
  /// Structural hash: the same for the same formula in every run.
  std::uint64_t structural_hash() const noexcept { return node_->hash; }
  /// Number of nodes of the formula's syntax tree (saturates at 2^32-1).
  std::uint32_t tree_size() const noexcept { return node_->tree_size; }
  /// Height of the syntax tree (1 for a proposition or a constant).
  std::uint32_t depth() const noexcept { return node_->depth; }

  bool is_tt() const noexcept { return op() == Op::tt; }
  bool is_ff() const noexcept { return op() == Op::ff; }
  bool is_constant() const noexcept { return op() == Op::tt || op() == Op::ff; }
  bool is_ap() const noexcept { return op() == Op::ap; }
  /// A proposition or a negated proposition.
  bool is_literal() const noexcept {
    return is_ap() || (op() == Op::negation && node_->kids[0]->op == Op::ap);
  }
  /// No temporal operator anywhere (a propositional formula).
  bool is_boolean() const noexcept { return (node_->props & detail::prop_boolean) != 0; }
  /// Syntactic guarantee (co-safety) class: every satisfying infinite word has a good prefix.
  bool is_syntactic_cosafe() const noexcept { return (node_->props & detail::prop_cosafe) != 0; }
  /// Syntactic safety class: every violating infinite word has a bad prefix.
  bool is_syntactic_safety() const noexcept { return (node_->props & detail::prop_safety) != 0; }
  /// Negation normal form: `!` only on propositions; no xor, -> or <->.
  bool is_nnf() const noexcept { return (node_->props & detail::prop_nnf) != 0; }
  /// Contains X or X[!].
  bool has_next() const noexcept { return (node_->props & detail::prop_has_next) != 0; }

  /// The same operator over `fn(child)` for every child (rebuilt through the factories).
  template <class Fn>
  Formula map(Fn&& fn) const;
  /// Pre-order walk of the tree; `fn(Formula)` returns true to skip that node's children.
  /// Shared subformulas are visited once per occurrence.
  template <class Fn>
  void traverse(Fn&& fn) const;

  /// The node (valid while this formula, or another handle to it, is alive).
  const detail::Node* node() const noexcept { return node_; }
  /// A new handle to the live node `n` (one more reference).
  static Formula from_node(const detail::Node* n) noexcept {
    detail::retain(n);
    return Formula(n, adopt);
  }

  friend bool operator==(const Formula& a, const Formula& b) noexcept { return a.node_ == b.node_; }
  /// Order by id: cheap, a strict total order among formulas alive together (use
  /// `structural_less` for an order that is the same in every run).
  friend bool operator<(const Formula& a, const Formula& b) noexcept { return a.id() < b.id(); }

 private:
  struct Adopt {};
  static constexpr Adopt adopt{};
  /// Takes over a reference already counted for it (a node fresh from the table).
  Formula(const detail::Node* n, Adopt) noexcept : node_(n) {}
  friend Formula detail::adopt_node(const detail::Node* n) noexcept;
  const detail::Node* node_;
};

inline Formula detail::adopt_node(const detail::Node* n) noexcept {
  return Formula(n, Formula::adopt);
}

/// The children of a formula, as a random-access range. It holds the formula, so iterating
/// the children of a temporary (`for (Formula k : f[0].children())`) is safe.
class Formula::Children {
 public:
  class iterator {
   public:
    using value_type = Formula;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    explicit iterator(const detail::Node* const* p) : p_(p) {}
    Formula operator*() const noexcept { return Formula::from_node(*p_); }
    iterator& operator++() noexcept {
      ++p_;
      return *this;
    }
    iterator operator++(int) noexcept {
      iterator t = *this;
      ++p_;
      return t;
    }
    friend bool operator==(iterator a, iterator b) noexcept { return a.p_ == b.p_; }

   private:
    const detail::Node* const* p_ = nullptr;
  };
  explicit Children(Formula f) noexcept : f_(std::move(f)) {}
  iterator begin() const noexcept { return iterator(f_.node()->kids); }
  iterator end() const noexcept { return iterator(f_.node()->kids + f_.arity()); }
  std::size_t size() const noexcept { return f_.arity(); }
  Formula operator[](std::size_t i) const noexcept { return f_[i]; }

 private:
  Formula f_;
};

/// A total order on formulas that is the same in every run: constants, then propositions
/// and their negations (by name, `a` before `!a`), then other formulas by size and
/// structure. This is the order of the operands of `&` and `|`.
bool structural_less(const Formula& a, const Formula& b) noexcept;

// Builders with the names of the operators.
inline Formula operator!(const Formula& f) { return Formula::unop(Op::negation, f); }
Formula operator&(const Formula& a, const Formula& b);
Formula operator|(const Formula& a, const Formula& b);
inline Formula next(const Formula& f) { return Formula::unop(Op::next, f); }
inline Formula strong_next(const Formula& f) { return Formula::unop(Op::strong_next, f); }
inline Formula finally(const Formula& f) { return Formula::unop(Op::finally, f); }
inline Formula globally(const Formula& f) { return Formula::unop(Op::globally, f); }
inline Formula implies(Formula a, Formula b) { return Formula::binop(Op::implication, a, b); }
inline Formula equiv(Formula a, Formula b) { return Formula::binop(Op::equivalence, a, b); }
inline Formula exclusive_or(Formula a, Formula b) { return Formula::binop(Op::exclusive_or, a, b); }
inline Formula until(Formula a, Formula b) { return Formula::binop(Op::until, a, b); }
inline Formula release(Formula a, Formula b) { return Formula::binop(Op::release, a, b); }
inline Formula weak_until(Formula a, Formula b) { return Formula::binop(Op::weak_until, a, b); }
inline Formula strong_release(Formula a, Formula b) {
  return Formula::binop(Op::strong_release, a, b);
}
inline Formula conjunction(std::span<const Formula> fs) {
  return Formula::multop(Op::conjunction, fs);
}
inline Formula disjunction(std::span<const Formula> fs) {
  return Formula::multop(Op::disjunction, fs);
}

/// Number of distinct formula nodes alive now (the two constants included): the nodes that
/// some formula in use still refers to.
inline std::size_t interned_node_count() { return detail::node_table().size() + 2; }

/// Memory of the formula table now.
struct FormulaTableStats {
  std::size_t live_nodes = 0;  ///< nodes alive (as `interned_node_count()`, constants aside)
  std::size_t peak_nodes = 0;  ///< the most nodes alive at once so far (their memory is kept)
  std::size_t bytes = 0;       ///< memory the table holds (nodes, index, names)
};
inline FormulaTableStats formula_table_stats() {
  const detail::NodeTableStats s = detail::node_table().stats();
  return FormulaTableStats{s.live, s.high_water, s.bytes};
}

// Implementation

namespace detail {

inline std::uint8_t compute_props(Op op, const Node* const* kids, std::uint32_t arity) {
  auto has = [](const Node* n, std::uint8_t bit) { return (n->props & bit) != 0; };
  std::uint8_t all = 0xff;
  std::uint8_t any_next = 0;
  for (std::uint32_t i = 0; i < arity; ++i) {
    all &= kids[i]->props;
    any_next |= kids[i]->props & prop_has_next;
  }
  std::uint8_t p = any_next;
  bool boolean = (all & prop_boolean) != 0 && !is_temporal(op);
  bool cosafe = false;
  bool safety = false;
  bool nnf = false;
  switch (op) {
    case Op::ff:
    case Op::tt:
    case Op::ap:
      return leaf_props;
    case Op::negation:
      cosafe = has(kids[0], prop_safety);
      safety = has(kids[0], prop_cosafe);
      nnf = kids[0]->op == Op::ap;
      break;
    case Op::next:
    case Op::strong_next:
      p |= prop_has_next;
      cosafe = has(kids[0], prop_cosafe);
      safety = has(kids[0], prop_safety);
      nnf = has(kids[0], prop_nnf);
      break;
    case Op::finally:
      cosafe = has(kids[0], prop_cosafe);
      nnf = has(kids[0], prop_nnf);
      break;
    case Op::globally:
      safety = has(kids[0], prop_safety);
      nnf = has(kids[0], prop_nnf);
      break;
    case Op::until:
    case Op::strong_release:
      cosafe = (all & prop_cosafe) != 0;
      nnf = (all & prop_nnf) != 0;
      break;
    case Op::release:
    case Op::weak_until:
      safety = (all & prop_safety) != 0;
      nnf = (all & prop_nnf) != 0;
      break;
    case Op::implication:
      cosafe = has(kids[0], prop_safety) && has(kids[1], prop_cosafe);
      safety = has(kids[0], prop_cosafe) && has(kids[1], prop_safety);
      break;
    case Op::equivalence:
    case Op::exclusive_or:
      cosafe = safety = boolean;
      break;
    case Op::conjunction:
    case Op::disjunction:
      cosafe = (all & prop_cosafe) != 0;
      safety = (all & prop_safety) != 0;
      nnf = (all & prop_nnf) != 0;
      break;
  }
  if (boolean) cosafe = safety = true;
  if (boolean) p |= prop_boolean;
  if (cosafe) p |= prop_cosafe;
  if (safety) p |= prop_safety;
  if (nnf) p |= prop_nnf;
  return p;
}

/// The interned node with these fields, as a new handle.
inline Formula make(Op op, const Node* const* kids, std::uint32_t arity,
                    std::string_view name = {}) {
  return adopt_node(
      node_table().intern(op, kids, arity, name, [&] { return compute_props(op, kids, arity); }));
}

/// Rank of a node in the structural order.
inline int order_rank(const Node* n) {
  if (n->op == Op::ff || n->op == Op::tt) return 0;
  if (n->op == Op::ap || (n->op == Op::negation && n->kids[0]->op == Op::ap)) return 1;
  if ((n->props & prop_boolean) != 0) return 2;
  return 3;
}

inline bool structural_less(const Node* a, const Node* b) {
  // Iterative on the common path: a chain of single children does not recurse.
  while (a != b) {
    const int ra = order_rank(a);
    const int rb = order_rank(b);
    if (ra != rb) return ra < rb;
    if (ra == 0) return a->op < b->op;
    if (ra == 1) {
      const Node* pa = a->op == Op::ap ? a : a->kids[0];
      const Node* pb = b->op == Op::ap ? b : b->kids[0];
      if (pa->name != pb->name) return pa->name < pb->name;
      return a->op == Op::ap && b->op != Op::ap;
    }
    if (a->tree_size != b->tree_size) return a->tree_size < b->tree_size;
    if (a->op != b->op) return a->op < b->op;
    if (a->arity != b->arity) return a->arity < b->arity;
    // Same size and operator: the first child that differs decides (lexicographic order).
    std::uint32_t i = 0;
    while (i + 1 < a->arity && a->kids[i] == b->kids[i]) ++i;
    a = a->kids[i];
    b = b->kids[i];
  }
  return false;
}

/// `op` over the `count` operands `node_of(0)`, ... (nodes of live formulas).
template <class NodeOf>
Formula build_nary(Op op, std::size_t count, NodeOf&& node_of) {
  const bool is_and = op == Op::conjunction;
  const Node* absorbing = is_and ? ff_node() : tt_node();
  const Node* neutral = is_and ? tt_node() : ff_node();
  boost::container::small_vector<const Node*, 8> kids;
  for (std::size_t i = 0; i < count; ++i) {
    const Node* n = node_of(i);
    if (n == absorbing) return Formula::from_node(absorbing);
    if (n == neutral) continue;
    if (n->op == op) {
      kids.insert(kids.end(), n->kids, n->kids + n->arity);
    } else {
      kids.push_back(n);
    }
  }
  std::sort(kids.begin(), kids.end(),
            [](const Node* a, const Node* b) { return structural_less(a, b); });
  kids.erase(std::unique(kids.begin(), kids.end()), kids.end());
  if (kids.empty()) return Formula::from_node(neutral);
  if (kids.size() == 1) return Formula::from_node(kids[0]);
  // f together with !f: absorbing. Negations are found by looking up their child.
  for (const Node* k : kids) {
    if (k->op != Op::negation) continue;
    const Node* inner = k->kids[0];
    auto it = std::lower_bound(kids.begin(), kids.end(), inner,
                               [](const Node* a, const Node* b) { return structural_less(a, b); });
    if (it != kids.end() && *it == inner) return Formula::from_node(absorbing);
  }
  return make(op, kids.data(), static_cast<std::uint32_t>(kids.size()));
}

}  // namespace detail

inline Formula Formula::tt() noexcept { return Formula(detail::tt_node(), adopt); }
inline Formula Formula::ff() noexcept { return Formula(detail::ff_node(), adopt); }

inline Formula Formula::ap(std::string_view name) {
  if (name.empty()) throw Error("an atomic proposition needs a non-empty name");
  return detail::make(Op::ap, nullptr, 0, name);
}

inline Formula Formula::unop(Op op, const Formula& f) {
  const detail::Node* n = f.node_;
  switch (op) {
    case Op::negation:
      if (f.is_tt()) return ff();
      if (f.is_ff()) return tt();
      if (f.op() == Op::negation) return f[0];
      break;
    case Op::next:
      if (f.is_tt()) return f;  // weak next of true holds everywhere
      break;
    case Op::strong_next:
      if (f.is_ff()) return f;  // strong next of false holds nowhere
      break;
    case Op::finally:
    case Op::globally:
      if (f.is_constant() || f.op() == op) return f;
      break;
    default:
      throw Error("Formula::unop: not a unary operator");
  }
  // Two slots, one used: g++ 12 cannot see that the binary cases of compute_props never run
  // for a unary node and warns (-Warray-bounds) on a one-element array.
  const detail::Node* kids[2] = {n, nullptr};
  return detail::make(op, kids, 1);
}

inline Formula Formula::binop(Op op, Formula a, Formula b) {
  switch (op) {
    case Op::implication:
      if (a.is_tt()) return b;
      if (a.is_ff() || b.is_tt() || a == b) return tt();
      if (b.is_ff()) return !a;
      break;
    case Op::equivalence:
    case Op::exclusive_or: {
      const bool eq = op == Op::equivalence;
      if (a == b) return constant(eq);
      if (a.is_constant() || b.is_constant()) {
        const Formula c = a.is_constant() ? a : b;
        const Formula g = a.is_constant() ? b : a;
        return c.is_tt() == eq ? g : !g;
      }
      // a == !b, without building !b
      if ((b.op() == Op::negation && b.node_->kids[0] == a.node_) ||
          (a.op() == Op::negation && a.node_->kids[0] == b.node_))
        return constant(!eq);
      if (structural_less(b, a)) std::swap(a, b);  // commutative: canonical order
      break;
    }
    case Op::until:
      if (b.is_constant() || a.is_ff() || a == b) return b;
      if (a.is_tt()) return finally(b);
      break;
    case Op::weak_until:
      if (b.is_tt() || a.is_tt()) return tt();
      if (a.is_ff() || a == b) return b;
      if (b.is_ff()) return globally(a);
      break;
    case Op::release:
      if (b.is_constant() || a.is_tt() || a == b) return b;
      if (a.is_ff()) return globally(b);
      break;
    case Op::strong_release:
      if (b.is_ff() || a.is_ff()) return ff();
      if (a.is_tt() || a == b) return b;
      if (b.is_tt()) return finally(a);
      break;
    default:
      throw Error("Formula::binop: not a binary operator");
  }
  const detail::Node* kids[2] = {a.node_, b.node_};
  return detail::make(op, kids, 2);
}

inline Formula Formula::multop(Op op, std::span<const Formula> operands) {
  if (!is_nary(op)) throw Error("Formula::multop: not an n-ary operator");
  return detail::build_nary(op, operands.size(), [&](std::size_t i) { return operands[i].node(); });
}

inline Formula operator&(const Formula& a, const Formula& b) {
  return detail::build_nary(Op::conjunction, 2,
                            [&](std::size_t i) { return (i == 0 ? a : b).node(); });
}

inline Formula operator|(const Formula& a, const Formula& b) {
  return detail::build_nary(Op::disjunction, 2,
                            [&](std::size_t i) { return (i == 0 ? a : b).node(); });
}

inline Formula::Children Formula::children() const noexcept { return Children(*this); }

inline bool structural_less(const Formula& a, const Formula& b) noexcept {
  return detail::structural_less(a.node(), b.node());
}

template <class Fn>
Formula Formula::map(Fn&& fn) const {
  switch (arity()) {
    case 0:
      return *this;
    case 1:
      return unop(op(), fn((*this)[0]));
    case 2:
      if (is_binary(op())) return binop(op(), fn((*this)[0]), fn((*this)[1]));
      [[fallthrough]];
    default: {
      std::vector<Formula> kids;
      kids.reserve(arity());
      for (Formula k : children()) kids.push_back(fn(k));
      return multop(op(), kids);
    }
  }
}

template <class Fn>
void Formula::traverse(Fn&& fn) const {
  std::vector<Formula> stack{*this};
  while (!stack.empty()) {
    Formula f = stack.back();
    stack.pop_back();
    if (fn(f)) continue;
    for (std::size_t i = f.arity(); i-- > 0;) stack.push_back(f[i]);
  }
}

}  // namespace tandem::ltl

template <>
struct std::hash<tandem::ltl::Formula> {
  std::size_t operator()(const tandem::ltl::Formula& f) const noexcept { return f.id(); }
};
