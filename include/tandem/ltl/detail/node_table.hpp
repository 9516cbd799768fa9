// SPDX-License-Identifier: MIT
#pragma once
/// \file The interned formula nodes and the one table that owns them (internal).
///
/// Every node carries a reference count: the `Formula` handles and the parent nodes that
/// refer to it. When the last one goes, the node leaves the table, releases its children
/// (a worklist, no recursion) and its memory is reused by the next node built. The two
/// constants are static and never counted.
///
/// Thread safety, in short: copying a handle is one atomic increment; dropping one that is
/// not the last is one atomic decrement, both without the lock. A count goes from 1 to 0
/// only under the table's lock, and a lookup that finds a node takes its reference under
/// the same lock, so a node is never found and freed at once (no resurrection race).

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <string_view>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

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
/// True for the Boolean connectives (!, &, |, xor, ->, <->).
constexpr bool is_boolean_connective(Op op) noexcept {
  return op == Op::negation || is_nary(op) || (op >= Op::exclusive_or && op <= Op::equivalence);
}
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

/// Bits of `Node::refs` besides the count.
inline constexpr std::uint32_t immortal_refs = 1U << 31U;  ///< never freed, never counted
/// A count this high makes the node immortal (a leak instead of an overflow; Spot saturates).
inline constexpr std::uint32_t saturated_refs = 1U << 30U;

/// An immutable formula node, made only by the table below (or one of the two static
/// constants). A `const Node*` is a formula's identity while the node is alive: it is
/// freed when no `Formula` and no parent node refers to it any more, and its memory (and
/// id) may then be given to a new node. Everything but `refs` is fixed from creation to
/// release. A node is one cache line, its children included when it has at most two.
struct alignas(64) Node {
  Op op;
  std::uint8_t props;
  std::uint32_t arity;                      ///< number of children
  std::uint32_t id;                         ///< unique among the nodes alive at the same time
  mutable std::atomic<std::uint32_t> refs;  ///< handles and parents; `immortal_refs` bit
  std::uint32_t tree_size;                  ///< nodes in the formula's tree (saturates at 2^32-1)
  std::uint32_t depth;                      ///< 1 for leaves
  std::uint64_t hash;       ///< structural hash: the same for the same formula in every run
  const Node* const* kids;  ///< `arity` children (`inline_kids` when there are at most 2)
  union {
    std::string_view name;       ///< Op::ap: the proposition's name (only then)
    const Node* inline_kids[2];  ///< arity 1 or 2: the children
  };
};
static_assert(sizeof(Node) == 64, "a formula node is one cache line");

/// The bytes of one child pointer in a node's out-of-line child array.
inline constexpr std::size_t child_pointer_bytes =
    sizeof(const Node*);  // NOLINT(bugprone-sizeof-expression): a pointer's size, on purpose

inline constexpr std::uint64_t mix64(std::uint64_t x) noexcept {
  x ^= x >> 30U;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27U;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31U;
  return x;
}

inline constexpr std::uint64_t structural_hash(Op op, const Node* const* kids, std::uint32_t arity,
                                               std::string_view name) noexcept {
  std::uint64_t h = mix64(static_cast<std::uint64_t>(op) + 0x9e3779b97f4a7c15ULL);
  for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  for (std::uint32_t i = 0; i < arity; ++i) h = mix64(h ^ (kids[i]->hash + i));
  return h;
}

/// The cached properties of a leaf (a constant or a proposition).
inline constexpr std::uint8_t leaf_props = prop_boolean | prop_cosafe | prop_safety | prop_nnf;

/// `false` and `true`: static, immortal, ids 0 and 1 (the table never gives those out).
inline constinit Node ff_storage{
    Op::ff,  leaf_props, 0, 0, {immortal_refs}, 1, 1, structural_hash(Op::ff, nullptr, 0, {}),
    nullptr, {}};
inline constinit Node tt_storage{
    Op::tt,  leaf_props, 0, 1, {immortal_refs}, 1, 1, structural_hash(Op::tt, nullptr, 0, {}),
    nullptr, {}};
inline constexpr const Node* ff_node() noexcept { return &ff_storage; }
inline constexpr const Node* tt_node() noexcept { return &tt_storage; }

/// One more reference to the live node `n` (a copied handle, a new parent).
inline void retain(const Node* n) noexcept {
  if ((n->refs.load(std::memory_order_relaxed) & immortal_refs) != 0) return;
  const std::uint32_t before = n->refs.fetch_add(1, std::memory_order_relaxed);
  if (before + 1 >= saturated_refs) n->refs.fetch_or(immortal_refs, std::memory_order_relaxed);
}

/// One reference fewer; the last one frees the node (see the file comment).
inline void release(const Node* n) noexcept;

/// Zero-filled, page-aligned memory for the table's big arrays, from the system. On Linux
/// a region of 2 MiB or more is aligned to 2 MiB and asks for transparent huge pages, so
/// that filling it costs one page fault per 2 MiB instead of one per 4 KiB (page faults
/// were a fifth of the time spent building a large set of formulas). Throws std::bad_alloc.
inline void* allocate_pages(std::size_t bytes) {
#if defined(__linux__)
  constexpr std::size_t huge = std::size_t{1} << 21U;
  const std::size_t length = bytes >= huge ? bytes + huge : bytes;
  void* raw = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  if (bytes < huge) return raw;
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + huge - 1) & ~(std::uintptr_t{huge} - 1);
  if (aligned != start) ::munmap(raw, aligned - start);
  const std::size_t tail = (start + length) - (aligned + bytes);
  // NOLINTNEXTLINE(performance-no-int-to-ptr): aligning an mmap'd range is arithmetic
  if (tail != 0) ::munmap(reinterpret_cast<void*>(aligned + bytes), tail);
  void* p = reinterpret_cast<void*>(aligned);  // NOLINT(performance-no-int-to-ptr): as above
  ::madvise(p, bytes, MADV_HUGEPAGE);          // a hint: without it, ordinary pages
  return p;
#else
  void* p = ::operator new (bytes, std::align_val_t{4096});
  std::memset(p, 0, bytes);
  return p;
#endif
}

/// Returns memory from allocate_pages.
inline void free_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__)
  ::munmap(p, bytes);
#else
  (void)bytes;
  ::operator delete (p, std::align_val_t{4096});
#endif
}

/// The table's lock: inline, one atomic operation to take it and one to release it when
/// uncontended (std::mutex adds two calls per lookup); a waiter spins briefly, then sleeps
/// (C++20 atomic wait, a futex on Linux).
class TableLock {
 public:
  void lock() noexcept {
    std::uint32_t expected = 0;
    if (state_.compare_exchange_strong(expected, 1, std::memory_order_acquire)) return;
    lock_slow();
  }
  void unlock() noexcept {
    if (state_.exchange(0, std::memory_order_release) == 2) state_.notify_one();
  }

 private:
  void lock_slow() noexcept {
    for (int i = 0; i < 64; ++i) {
      std::uint32_t expected = 0;
      if (state_.load(std::memory_order_relaxed) == 0 &&
          state_.compare_exchange_weak(expected, 1, std::memory_order_acquire))
        return;
    }
    // 2: locked, and someone may be waiting (the unlocker then wakes one).
    while (state_.exchange(2, std::memory_order_acquire) != 0) state_.wait(2);
  }
  std::atomic<std::uint32_t> state_{0};
};

/// What the table holds now (see `formula_table_stats`).
struct NodeTableStats {
  std::size_t live = 0;        ///< nodes alive (the two constants not counted)
  std::size_t high_water = 0;  ///< the most nodes alive at once so far (node memory in use)
  std::size_t bytes = 0;       ///< memory the table holds from the system
};

/// The program-wide table of interned nodes. Thread-safe: every lookup-or-insert and every
/// release of a last reference holds one lock, so formulas may be built, copied and
/// dropped from several threads at once.
class NodeTable {
 public:
  NodeTable() {
    capacity_ = initial_capacity;
    slots_ = static_cast<Slot*>(allocate_pages(capacity_ * sizeof(Slot)));
  }
  NodeTable(const NodeTable&) = delete;
  NodeTable& operator=(const NodeTable&) = delete;
  ~NodeTable() {
    for (std::size_t i = 0; i < capacity_; ++i) {
      if (slots_[i].id_plus_one != 0) free_storage(node_at(slots_[i].id_plus_one - 1));
    }
    free_pages(slots_, capacity_ * sizeof(Slot));
    for (std::size_t b = 0; b < block_count; ++b) {
      if (blocks_[b] != nullptr) free_pages(blocks_[b], block_size(b) * sizeof(Node));
    }
  }

  /// The unique node with these fields (children already canonical and alive), created if
  /// new, with one reference taken for the caller. `props()` gives a new node's cached
  /// properties (it is not called for a node found).
  template <class Props>
  const Node* intern(Op op, const Node* const* kids, std::uint32_t arity, std::string_view name,
                     Props&& props) {
    const std::uint64_t h = structural_hash(op, kids, arity, name);
    // A slot is 8 bytes: 32 bits of the hash (which also place the slot) and the node's id
    // (whose address follows from it), so probing and growing touch no node and the table
    // stays small in the cache (at most 3/4 full). A node found costs two cache lines: its
    // slot and itself.
    const auto tag = static_cast<std::uint32_t>(h >> 32U);
    std::lock_guard<TableLock> lock(lock_);
    std::size_t i = tag & (capacity_ - 1);
    for (; slots_[i].id_plus_one != 0; i = (i + 1) & (capacity_ - 1)) {
      if (slots_[i].tag != tag) continue;
      const Node* n = node_at(slots_[i].id_plus_one - 1);
      if (n->hash == h && n->op == op && n->arity == arity && same_kids(kids, n->kids, arity) &&
          (op != Op::ap || n->name == name)) {
        retain(n);  // alive: a count reaches 0 only under this lock, and then leaves the table
        return n;
      }
    }
    if ((live_ + 1) * 4 > capacity_ * 3) {  // at most 3/4 full
      grow();
      i = tag & (capacity_ - 1);
      while (slots_[i].id_plus_one != 0) i = (i + 1) & (capacity_ - 1);
    }
    Node* n = make_node(op, kids, arity, name, props(), h);
    slots_[i] = Slot{tag, n->id + 1};
    return n;
  }

  /// Drops the reference of a handle that saw the count at 1: the node and every child
  /// that this leaves unreferenced are freed, under the lock.
  void release_last(const Node* node) noexcept {
    std::lock_guard<TableLock> lock(lock_);
    if (node->refs.fetch_sub(1, std::memory_order_acq_rel) != 1) return;  // copied meanwhile
    // The dead nodes still to take apart, linked through their `hash` (no longer needed once
    // they have left the slots): no recursion, however deep the formula.
    Node* dead = node_at(node->id);
    unlink(dead);
    dead->hash = no_link;
    while (dead != nullptr) {
      Node* d = dead;
      dead = d->hash == no_link ? nullptr : node_at(d->hash);
      for (std::uint32_t k = 0; k < d->arity; ++k) {
        const Node* kid = d->kids[k];
        if ((kid->refs.load(std::memory_order_relaxed) & immortal_refs) != 0) continue;
        if (kid->refs.fetch_sub(1, std::memory_order_acq_rel) != 1) continue;
        Node* kd = node_at(kid->id);
        unlink(kd);
        kd->hash = dead == nullptr ? no_link : dead->id;
        dead = kd;
      }
      free_storage(d);
      d->hash = free_head_;
      free_head_ = d->id;
      --live_;
    }
  }

  /// Number of nodes alive in the table (the constants not counted).
  std::size_t size() const {
    std::lock_guard<TableLock> lock(lock_);
    return live_;
  }

  NodeTableStats stats() const {
    std::lock_guard<TableLock> lock(lock_);
    NodeTableStats s;
    s.live = live_;
    s.high_water = next_id_ - first_id;
    s.bytes = capacity_ * sizeof(Slot) + heap_bytes_;
    for (std::size_t b = 0; b < block_count; ++b)
      if (blocks_[b] != nullptr) s.bytes += block_size(b) * sizeof(Node);
    return s;
  }

 private:
  // Nodes are stored by id in blocks that double in size (block b holds 1024 << b nodes),
  // so a node's address follows from its id and no index of pointers is needed. Ids of
  // freed nodes are reused (last freed, first reused: that memory is warm in the cache).
  static constexpr std::size_t first_block_bits = 10;
  static constexpr std::size_t block_count = 33 - first_block_bits;
  static constexpr std::size_t initial_capacity = std::size_t{1} << 14U;
  static constexpr std::uint64_t first_id = 2;  // 0 and 1 are the static constants
  static constexpr std::uint64_t no_link = ~std::uint64_t{0};
  static constexpr std::size_t block_size(std::size_t b) noexcept {
    return std::size_t{1} << (first_block_bits + b);
  }

  Node* node_at(std::uint64_t id) const noexcept {
    const std::uint64_t x = id + block_size(0);
    const auto b = static_cast<std::size_t>(std::bit_width(x)) - 1 - first_block_bits;
    return blocks_[b] + (x - block_size(b));
  }

  static bool same_kids(const Node* const* a, const Node* const* b, std::uint32_t arity) noexcept {
    for (std::uint32_t i = 0; i < arity; ++i) {
      if (a[i] != b[i]) return false;
    }
    return true;
  }

  Node* make_node(Op op, const Node* const* kids, std::uint32_t arity, std::string_view name,
                  std::uint8_t props, std::uint64_t h) {
    // What can fail (memory) comes first, before anything is taken or counted.
    void* extra = nullptr;
    if (arity > 2) {
      extra = ::operator new(child_pointer_bytes* arity);
    } else if (op == Op::ap) {
      extra = ::operator new(name.size());
    }
    std::uint64_t id = free_head_;
    if (id == no_link) {
      id = next_id_;
      try {
        if (id >= 0xffffffffULL) throw Error("the formula table is full (2^32 live nodes)");
        const std::uint64_t x = id + block_size(0);
        const auto b = static_cast<std::size_t>(std::bit_width(x)) - 1 - first_block_bits;
        if (blocks_[b] == nullptr) {
          blocks_[b] = static_cast<Node*>(allocate_pages(block_size(b) * sizeof(Node)));
        }
      } catch (...) {
        ::operator delete(extra);
        throw;
      }
      ++next_id_;
    } else {
      free_head_ = node_at(id)->hash;
    }
    ++live_;
    if (extra != nullptr) heap_bytes_ += arity > 2 ? child_pointer_bytes * arity : name.size();
    Node* n = new (node_at(id))
        Node{op, props, arity, static_cast<std::uint32_t>(id), {1}, 1, 1, h, nullptr, {}};
    if (arity != 0) {
      const Node** k = nullptr;
      if (arity <= 2) {
        n->inline_kids[0] = kids[0];  // (assigning the member makes it the union's active one)
        n->inline_kids[1] = arity == 2 ? kids[1] : nullptr;
        k = n->inline_kids;
      } else {
        k = static_cast<const Node**>(extra);
        std::copy(kids, kids + arity, k);
      }
      std::uint64_t size = 1;
      std::uint32_t depth = 0;
      for (std::uint32_t i = 0; i < arity; ++i) {
        retain(kids[i]);
        size += kids[i]->tree_size;
        depth = std::max(depth, kids[i]->depth);
      }
      n->kids = k;
      n->tree_size = static_cast<std::uint32_t>(std::min<std::uint64_t>(size, 0xffffffffULL));
      n->depth = depth + 1;
    } else if (op == Op::ap) {
      auto* chars = static_cast<char*>(extra);
      std::memcpy(chars, name.data(), name.size());
      n->name = std::string_view(chars, name.size());
    }
    return n;
  }

  /// Returns a dead node's children array or name to the heap.
  void free_storage(Node* n) noexcept {
    if (n->arity > 2) {
      ::operator delete(const_cast<const Node**>(n->kids));
      heap_bytes_ -= child_pointer_bytes * n->arity;
    } else if (n->op == Op::ap) {
      ::operator delete(const_cast<char*>(n->name.data()));
      heap_bytes_ -= n->name.size();
    }
  }

  /// Removes the node's slot, shifting back the slots after it that probed past it (linear
  /// probing without tombstones: a lookup still ends at the first empty slot).
  void unlink(const Node* n) noexcept {
    const std::size_t mask = capacity_ - 1;
    const auto tag = static_cast<std::uint32_t>(n->hash >> 32U);
    std::size_t hole = tag & mask;
    while (slots_[hole].id_plus_one != n->id + 1) hole = (hole + 1) & mask;
    for (std::size_t j = (hole + 1) & mask; slots_[j].id_plus_one != 0; j = (j + 1) & mask) {
      const std::size_t home = slots_[j].tag & mask;
      // The slot at j may move to the hole unless its home lies cyclically in (hole, j].
      const bool stays = hole <= j ? (home > hole && home <= j) : (home > hole || home <= j);
      if (stays) continue;
      slots_[hole] = slots_[j];
      hole = j;
    }
    slots_[hole] = Slot{0, 0};
  }

  void grow() {
    const std::size_t old_capacity = capacity_;
    Slot* old = slots_;
    slots_ = static_cast<Slot*>(allocate_pages(old_capacity * 2 * sizeof(Slot)));
    capacity_ = old_capacity * 2;
    const std::size_t mask = capacity_ - 1;
    for (std::size_t j = 0; j < old_capacity; ++j) {
      const Slot slot = old[j];
      if (slot.id_plus_one == 0) continue;
      std::size_t i = slot.tag & mask;
      while (slots_[i].id_plus_one != 0) i = (i + 1) & mask;
      slots_[i] = slot;
    }
    free_pages(old, old_capacity * sizeof(Slot));
  }

  struct Slot {
    std::uint32_t tag;          ///< the high 32 bits of the node's hash
    std::uint32_t id_plus_one;  ///< 0: empty (the memory starts zero-filled)
  };

  mutable TableLock lock_;
  Slot* slots_ = nullptr;
  std::size_t capacity_ = 0;
  std::uint64_t live_ = 0;
  std::uint64_t next_id_ = first_id;   ///< ids below this have been used
  std::uint64_t free_head_ = no_link;  ///< the last freed id (the free list runs through `hash`)
  std::size_t heap_bytes_ = 0;         ///< long children arrays and names
  Node* blocks_[block_count] = {};
};

/// The one table of the program (an inline function's local static is unique per program).
/// It is never destroyed: formulas stay valid in other objects' destructors at exit, and
/// the exit does not spend time returning memory that the system takes back anyway.
inline NodeTable& node_table() {
  static NodeTable* const table = new NodeTable;
  return *table;
}

inline void release(const Node* n) noexcept {
  std::uint32_t c = n->refs.load(std::memory_order_relaxed);
  for (;;) {
    if ((c & immortal_refs) != 0) return;
    TANDEM_ASSERT(c != 0);
    if (c == 1) {
      node_table().release_last(n);
      return;
    }
    if (n->refs.compare_exchange_weak(c, c - 1, std::memory_order_release,
                                      std::memory_order_relaxed))
      return;
  }
}

}  // namespace detail
}  // namespace tandem::ltl
