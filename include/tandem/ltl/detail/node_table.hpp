// SPDX-License-Identifier: MIT
#pragma once
/// \file The interned formula nodes and the one table that owns them (internal).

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
/// A node is one cache line, its children included when it has at most two.
struct alignas(64) Node {
  Op op;
  std::uint8_t props;
  std::uint32_t arity;      ///< number of children
  std::uint32_t id;         ///< creation index, unique per program
  std::uint32_t tree_size;  ///< nodes in the formula's tree (saturates at 2^32-1)
  std::uint32_t depth;      ///< 1 for leaves
  std::uint64_t hash;       ///< structural hash: the same for the same formula in every run
  const Node* const* kids;  ///< `arity` children (`inline_kids` when there are at most 2)
  union {
    std::string_view name;       ///< Op::ap: the proposition's name (only then)
    const Node* inline_kids[2];  ///< arity 1 or 2: the children
  };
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
  if (tail != 0) ::munmap(reinterpret_cast<void*>(aligned + bytes), tail);
  void* p = reinterpret_cast<void*>(aligned);
  ::madvise(p, bytes, MADV_HUGEPAGE);  // a hint: without it, ordinary pages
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

/// The program-wide table of interned nodes. Thread-safe: every lookup-or-insert holds
/// one lock, so formulas may be built from several threads at once.
class NodeTable {
 public:
  NodeTable() {
    capacity_ = std::size_t{1} << 14U;
    slots_ = static_cast<Slot*>(allocate_pages(capacity_ * sizeof(Slot)));
  }
  NodeTable(const NodeTable&) = delete;
  NodeTable& operator=(const NodeTable&) = delete;
  ~NodeTable() {
    free_pages(slots_, capacity_ * sizeof(Slot));
    for (std::size_t b = 0; b < block_count; ++b) {
      if (blocks_[b] != nullptr) free_pages(blocks_[b], block_size(b) * sizeof(Node));
    }
    for (const Chunk& c : chunks_) free_pages(c.data, c.size);
  }

  /// The unique node with these fields (children already canonical), created if new;
  /// `props()` gives a new node's cached properties (it is not called for a node found).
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
    const std::size_t mask = capacity_ - 1;
    std::size_t i = tag & mask;
    for (; slots_[i].id_plus_one != 0; i = (i + 1) & mask) {
      if (slots_[i].tag != tag) continue;
      const Node* n = node_at(slots_[i].id_plus_one - 1);
      if (n->hash == h && n->op == op && n->arity == arity && same_kids(kids, n->kids, arity) &&
          (op != Op::ap || n->name == name))
        return n;
    }
    if (count_ >= 0xffffffffULL) throw Error("the formula table is full (2^32 nodes)");
    const Node* n = make_node(op, kids, arity, name, props(), h);
    ++count_;
    slots_[i] = Slot{tag, static_cast<std::uint32_t>(count_)};
    if (count_ * 4 > capacity_ * 3) grow();  // at most 3/4 full
    return n;
  }

  /// Number of distinct nodes built so far.
  std::size_t size() const {
    std::lock_guard<TableLock> lock(lock_);
    return count_;
  }

 private:
  // Nodes are stored by id in blocks that double in size (block b holds 1024 << b nodes),
  // so a node's address follows from its id and no index of pointers is needed.
  static constexpr std::size_t first_block_bits = 10;
  static constexpr std::size_t block_count = 33 - first_block_bits;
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
    const std::uint64_t id = count_;
    const std::uint64_t x = id + block_size(0);
    const auto b = static_cast<std::size_t>(std::bit_width(x)) - 1 - first_block_bits;
    if (blocks_[b] == nullptr) {
      blocks_[b] = static_cast<Node*>(allocate_pages(block_size(b) * sizeof(Node)));
    }
    Node* n = new (blocks_[b] + (x - block_size(b)))
        Node{op, props, arity, static_cast<std::uint32_t>(id), 1, 1, h, nullptr, {}};
    if (arity != 0) {
      const Node** k = nullptr;
      if (arity <= 2) {
        n->inline_kids[0] = kids[0];  // (assigning the member makes it the union's active one)
        n->inline_kids[1] = arity == 2 ? kids[1] : nullptr;
        k = n->inline_kids;
      } else {
        k = static_cast<const Node**>(allocate(sizeof(const Node*) * arity, alignof(const Node*)));
        std::copy(kids, kids + arity, k);
      }
      std::uint64_t size = 1;
      std::uint32_t depth = 0;
      for (std::uint32_t i = 0; i < arity; ++i) {
        size += kids[i]->tree_size;
        depth = std::max(depth, kids[i]->depth);
      }
      n->kids = k;
      n->tree_size = static_cast<std::uint32_t>(std::min<std::uint64_t>(size, 0xffffffffULL));
      n->depth = depth + 1;
    } else if (op == Op::ap) {
      auto* chars = static_cast<char*>(allocate(name.size(), 1));
      std::memcpy(chars, name.data(), name.size());
      n->name = std::string_view(chars, name.size());
    }
    return n;
  }

  /// Bump allocation of long children arrays and names, in chunks that double up to 4 MiB.
  void* allocate(std::size_t bytes, std::size_t align) {
    std::size_t offset = (used_ + align - 1) & ~(align - 1);
    if (chunks_.empty() || offset + bytes > chunks_.back().size) {
      std::size_t size = chunks_.empty() ? std::size_t{1} << 16U : chunks_.back().size;
      if (!chunks_.empty() && size < max_chunk_size_) size *= 2;
      size = std::max(size, bytes);
      chunks_.reserve(chunks_.size() + 1);
      chunks_.push_back(Chunk{static_cast<std::byte*>(allocate_pages(size)), size});
      offset = 0;
    }
    used_ = offset + bytes;
    return chunks_.back().data + offset;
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
  struct Chunk {
    std::byte* data;
    std::size_t size;
  };

  static constexpr std::size_t max_chunk_size_ = std::size_t{1} << 22U;
  mutable TableLock lock_;
  Slot* slots_ = nullptr;
  std::size_t capacity_ = 0;
  std::uint64_t count_ = 0;
  Node* blocks_[block_count] = {};
  std::vector<Chunk> chunks_;
  std::size_t used_ = 0;
};

/// The one table of the program (an inline function's local static is unique per program).
/// It is never destroyed: formulas stay valid in other objects' destructors at exit, and
/// the exit does not spend time returning memory that the system takes back anyway.
inline NodeTable& node_table() {
  static NodeTable* const table = new NodeTable;
  return *table;
}

}  // namespace detail
}  // namespace tandem::ltl
