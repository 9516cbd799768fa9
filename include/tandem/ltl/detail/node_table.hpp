// SPDX-License-Identifier: MIT
#pragma once
/// \file The interned formula nodes and the one table that owns them (internal).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

#include <tandem/config.hpp>

namespace tandem::ltl {

/// The operator of a formula node.
enum class Op : std::uint8_t {
  ff,              ///< false
  tt,              ///< true
  ap,              ///< atomic proposition
  negation,        ///< !f
  next,            ///< X f: weak next (true at the last position of a finite trace)
  strong_next,     ///< X[!] f: strong next (false at the last position); the paper's N
  finally,         ///< F f
  globally,        ///< G f
  exclusive_or,    ///< f xor g
  implication,     ///< f -> g
  equivalence,     ///< f <-> g
  until,           ///< f U g
  release,         ///< f R g
  weak_until,      ///< f W g
  strong_release,  ///< f M g
  conjunction,     ///< f & g & ... (n-ary, flattened, sorted, no duplicates)
  disjunction,     ///< f | g | ... (n-ary, flattened, sorted, no duplicates)
};

/// Number of operators (for tables indexed by Op).
inline constexpr std::size_t op_count = 17;

/// True for the unary operators.
constexpr bool is_unary(Op op) noexcept { return op >= Op::negation && op <= Op::globally; }
/// True for the binary operators.
constexpr bool is_binary(Op op) noexcept {
  return op >= Op::exclusive_or && op <= Op::strong_release;
}
/// True for the n-ary operators (& and |).
constexpr bool is_nary(Op op) noexcept { return op == Op::conjunction || op == Op::disjunction; }
/// True for the temporal operators (X, X[!], F, G, U, R, W, M).
constexpr bool is_temporal(Op op) noexcept {
  return (op >= Op::next && op <= Op::globally) || (op >= Op::until && op <= Op::strong_release);
}

namespace detail {

/// Cached syntactic properties of a node, computed once when it is interned.
enum PropertyBit : std::uint8_t {
  prop_boolean = 1U << 0,   ///< no temporal operator below
  prop_cosafe = 1U << 1,    ///< syntactic guarantee (co-safety) formula
  prop_safety = 1U << 2,    ///< syntactic safety formula
  prop_nnf = 1U << 3,       ///< negation normal form: ! only on atoms; no xor, ->, <->
  prop_has_next = 1U << 4,  ///< contains X or X[!]
};

/// An immutable formula node. Nodes are created only by the table below, never freed
/// while the program runs, and never change: a `const Node*` is a formula's identity.
struct Node {
  Op op;
  std::uint8_t props;
  std::uint32_t arity;      ///< number of children
  std::uint32_t id;         ///< creation index, unique per program
  std::uint32_t tree_size;  ///< nodes in the formula's tree (saturates at 2^32-1)
  std::uint32_t depth;      ///< 1 for leaves
  std::uint64_t hash;       ///< structural hash: the same for the same formula in every run
  const Node* const* kids;  ///< `arity` children
  std::string_view name;    ///< the proposition's name, for Op::ap
};

inline constexpr std::uint64_t mix64(std::uint64_t x) noexcept {
  x ^= x >> 30U;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27U;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31U;
  return x;
}

inline std::uint64_t structural_hash(Op op, const Node* const* kids, std::uint32_t arity,
                                     std::string_view name) noexcept {
  std::uint64_t h = mix64(static_cast<std::uint64_t>(op) + 0x9e3779b97f4a7c15ULL);
  for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  for (std::uint32_t i = 0; i < arity; ++i) h = mix64(h ^ (kids[i]->hash + i));
  return h;
}

/// The program-wide table of interned nodes. Thread-safe: every lookup-or-insert holds
/// one mutex, so formulas may be built from several threads at once.
class NodeTable {
 public:
  NodeTable() { slots_.assign(1U << 12U, nullptr); }
  NodeTable(const NodeTable&) = delete;
  NodeTable& operator=(const NodeTable&) = delete;

  /// The unique node with these fields (children already canonical), created if new.
  const Node* intern(Op op, const Node* const* kids, std::uint32_t arity, std::string_view name,
                     std::uint8_t props) {
    const std::uint64_t h = structural_hash(op, kids, arity, name);
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t mask = slots_.size() - 1;
    std::size_t i = static_cast<std::size_t>(h) & mask;
    while (const Node* n = slots_[i]) {
      if (n->hash == h && n->op == op && n->arity == arity && n->name == name &&
          std::equal(kids, kids + arity, n->kids))
        return n;
      i = (i + 1) & mask;
    }
    Node* n = make_node(op, kids, arity, name, props, h);
    slots_[i] = n;
    if (++count_ * 2 > slots_.size()) grow();
    return n;
  }

  /// Number of distinct nodes built so far.
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  Node* make_node(Op op, const Node* const* kids, std::uint32_t arity, std::string_view name,
                  std::uint8_t props, std::uint64_t h) {
    auto* mem = static_cast<Node*>(allocate(sizeof(Node), alignof(Node)));
    const Node** k = nullptr;
    if (arity != 0) {
      k = static_cast<const Node**>(allocate(sizeof(const Node*) * arity, alignof(const Node*)));
      std::copy(kids, kids + arity, k);
    }
    std::string_view stored;
    if (!name.empty()) {
      auto* chars = static_cast<char*>(allocate(name.size(), 1));
      std::memcpy(chars, name.data(), name.size());
      stored = std::string_view(chars, name.size());
    }
    std::uint64_t size = 1;
    std::uint32_t depth = 0;
    for (std::uint32_t i = 0; i < arity; ++i) {
      size += kids[i]->tree_size;
      depth = std::max(depth, kids[i]->depth);
    }
    constexpr std::uint64_t max32 = 0xffffffffULL;
    return new (mem) Node{op,
                          props,
                          arity,
                          static_cast<std::uint32_t>(count_),
                          static_cast<std::uint32_t>(std::min(size, max32)),
                          depth + 1,
                          h,
                          k,
                          stored};
  }

  void* allocate(std::size_t bytes, std::size_t align) {
    std::size_t offset = (used_ + align - 1) & ~(align - 1);
    if (chunks_.empty() || offset + bytes > chunk_size_) {
      const std::size_t size = std::max(chunk_size_, bytes);
      chunks_.push_back(std::make_unique<std::byte[]>(size));
      offset = 0;
    }
    used_ = offset + bytes;
    return chunks_.back().get() + offset;
  }

  void grow() {
    std::vector<const Node*> old(slots_.size() * 2, nullptr);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const Node* n : old) {
      if (n == nullptr) continue;
      std::size_t i = static_cast<std::size_t>(n->hash) & mask;
      while (slots_[i] != nullptr) i = (i + 1) & mask;
      slots_[i] = n;
    }
  }

  static constexpr std::size_t chunk_size_ = 1U << 16U;
  mutable std::mutex mutex_;
  std::vector<const Node*> slots_;
  std::size_t count_ = 0;
  std::vector<std::unique_ptr<std::byte[]>> chunks_;
  std::size_t used_ = 0;
};

/// The one table of the program (an inline function's local static is unique per program).
inline NodeTable& node_table() {
  static NodeTable table;
  return table;
}

}  // namespace detail
}  // namespace tandem::ltl
