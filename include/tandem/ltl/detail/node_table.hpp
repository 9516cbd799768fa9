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
  NodeTable() { slots_.assign(std::size_t{1} << 14U, Slot{}); }
  NodeTable(const NodeTable&) = delete;
  NodeTable& operator=(const NodeTable&) = delete;

  /// The unique node with these fields (children already canonical), created if new.
  const Node* intern(Op op, const Node* const* kids, std::uint32_t arity, std::string_view name,
                     std::uint8_t props) {
    const std::uint64_t h = structural_hash(op, kids, arity, name);
    // A slot is 8 bytes: 32 bits of the hash (which also place the slot) and the node's id,
    // so probing and growing touch no node and the table stays small in the cache.
    const auto tag = static_cast<std::uint32_t>(h >> 32U);
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = tag & mask;
    for (; slots_[i].id_plus_one != 0; i = (i + 1) & mask) {
      if (slots_[i].tag != tag) continue;
      const Node* n = nodes_[slots_[i].id_plus_one - 1];
      if (n->hash == h && n->op == op && n->arity == arity && n->name == name &&
          std::equal(kids, kids + arity, n->kids))
        return n;
    }
    if (nodes_.size() >= 0xffffffffULL) throw Error("the formula table is full (2^32 nodes)");
    Node* n = make_node(op, kids, arity, name, props, h);
    nodes_.push_back(n);
    slots_[i] = Slot{tag, static_cast<std::uint32_t>(nodes_.size())};
    if (nodes_.size() * 2 > slots_.size()) grow();
    return n;
  }

  /// Number of distinct nodes built so far.
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return nodes_.size();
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
                          static_cast<std::uint32_t>(nodes_.size()),
                          static_cast<std::uint32_t>(std::min(size, max32)),
                          depth + 1,
                          h,
                          k,
                          stored};
  }

  void* allocate(std::size_t bytes, std::size_t align) {
    std::size_t offset = (used_ + align - 1) & ~(align - 1);
    if (chunks_.empty() || offset + bytes > chunk_capacity_) {
      // Chunks double up to 4 MiB and are not zero-filled: every byte is written before use.
      if (!chunks_.empty() && chunk_capacity_ < max_chunk_size_) chunk_capacity_ *= 2;
      chunk_capacity_ = std::max(chunk_capacity_, bytes);
      chunks_.push_back(std::make_unique_for_overwrite<std::byte[]>(chunk_capacity_));
      offset = 0;
    }
    used_ = offset + bytes;
    return chunks_.back().get() + offset;
  }

  void grow() {
    std::vector<Slot> old(slots_.size() * 2, Slot{});
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (const Slot& slot : old) {
      if (slot.id_plus_one == 0) continue;
      std::size_t i = slot.tag & mask;
      while (slots_[i].id_plus_one != 0) i = (i + 1) & mask;
      slots_[i] = slot;
    }
  }

  struct Slot {
    std::uint32_t tag = 0;          ///< the high 32 bits of the node's hash
    std::uint32_t id_plus_one = 0;  ///< 0: empty
  };

  static constexpr std::size_t max_chunk_size_ = std::size_t{1} << 22U;
  std::size_t chunk_capacity_ = std::size_t{1} << 16U;
  mutable std::mutex mutex_;
  std::vector<Slot> slots_;
  std::vector<const Node*> nodes_;  ///< by id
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
