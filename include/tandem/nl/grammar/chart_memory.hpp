// SPDX-License-Identifier: MIT
#pragma once
/// \file The memory of the chart parser (chart.hpp): its derivations, the items' slots and
/// their index by key, the agenda's heap, the steps of a recorded round, and the workspace
/// each thread keeps from one parse to the next.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <tandem/nl/grammar/chart_rules.hpp>

namespace tandem::nl::grammar::chart_detail {

/// `Deriv::edge` of a derivation whose last step skipped a word.
inline constexpr std::int32_t skip_step = -2;

/// A derivation (40 bytes: the chart keeps many, and new memory is dear to touch).
struct Deriv {
  double cost = 0;
  std::int32_t rule = 0;
  std::int32_t dot = 0;
  std::uint32_t origin = 0, pos = 0;
  std::int32_t prev = -1;   ///< the derivation before the last step
  std::int32_t child = -1;  ///< the completed child of the last step
  std::int32_t edge = -1;   ///< the edge of the last step, or `skip_step`
  std::uint32_t slot = 0;   ///< its item at its position (set when it is kept)
};

/// One item (rule, dot, origin) at one position: how many of its derivations were finalised
/// and kept (the costs of the kept ones are `max_parses` places from slot * `max_parses` in
/// `Chart::best_`). Both count derivations, whose ids are 32 bits.
struct Slot {
  std::uint32_t finalised = 0;
  std::uint32_t kept = 0;
};

/// An item at a position as one key: rule, dot, origin, position in 24, 8, 16 and 16 bits.
inline std::uint64_t key(std::int32_t rule, std::int32_t dot, std::uint32_t origin,
                         std::uint32_t pos) {
  return (static_cast<std::uint64_t>(rule) << 40) | (static_cast<std::uint64_t>(dot) << 32) |
         (static_cast<std::uint64_t>(origin) << 16) | static_cast<std::uint64_t>(pos);
}

/// The slots by key: open addressing, linear probing, a power of two places, at most half
/// full. `clear` is a new generation (the places stay), or a small table again after a large
/// one.
class SlotIndex {
 public:
  SlotIndex() : places_(1024) {}
  /// The slot of `k`, or `fresh` (then recorded as `k`'s) when `k` has none.
  std::uint32_t find_or_add(std::uint64_t k, std::uint32_t fresh, bool& added) {
    if (2 * (size_ + 1) > places_.size()) grow();
    std::size_t i = place(k);
    while (places_[i].generation == generation_ && places_[i].key != k)
      i = (i + 1) & (places_.size() - 1);
    added = places_[i].generation != generation_;
    if (added) {
      places_[i] = {k, fresh, generation_};
      ++size_;
    }
    return places_[i].value;
  }
  /// The slot of `k`, or `none` when it has none.
  std::uint32_t find(std::uint64_t k) const {
    std::size_t i = place(k);
    while (places_[i].generation == generation_) {
      if (places_[i].key == k) return places_[i].value;
      i = (i + 1) & (places_.size() - 1);
    }
    return none;
  }
  static constexpr std::uint32_t none = 0xffffffffU;
  void clear() {
    size_ = 0;
    if (places_.size() > (std::size_t{1} << 16) || ++generation_ == 0) {
      places_.assign(1024, {});
      generation_ = 1;
    }
  }

 private:
  struct Place {
    std::uint64_t key = 0;
    std::uint32_t value = 0;
    std::uint32_t generation = 0;  ///< the place is used in this generation only
  };
  std::size_t place(std::uint64_t k) const {
    k ^= k >> 29;
    k *= 0xbf58476d1ce4e5b9ULL;
    k ^= k >> 32;
    return static_cast<std::size_t>(k) & (places_.size() - 1);
  }
  void grow() {
    std::vector<Place> old(places_.size() * 2);
    old.swap(places_);
    for (const Place& x : old)
      if (x.generation == generation_) {
        std::size_t i = place(x.key);
        while (places_[i].generation == generation_) i = (i + 1) & (places_.size() - 1);
        places_[i] = x;
      }
  }
  std::vector<Place> places_;
  std::uint32_t generation_ = 1;
  std::size_t size_ = 0;
};

/// An agenda entry: a derivation and its cost, ordered by cost, then by the order made.
struct Entry {
  double cost = 0;
  std::int32_t id = 0;
};

inline bool before(const Entry& a, const Entry& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.id < b.id);
}

/// A 4-ary min-heap on a vector (the order is total: ids differ).
inline void heap_push(std::vector<Entry>& h, Entry x) {
  std::size_t i = h.size();
  h.push_back(x);
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(x, h[parent])) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = x;
}

inline Entry heap_pop(std::vector<Entry>& h) {
  const Entry top = h.front();
  const Entry x = h.back();
  h.pop_back();
  const std::size_t n = h.size();
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t m = first;
    const std::size_t last = std::min(first + 4, n);
    for (std::size_t c = first + 1; c < last; ++c)
      if (before(h[c], h[m])) m = c;
    if (!before(h[m], x)) break;
    h[i] = h[m];
    i = m;
  }
  h[i] = x;
  return top;
}

/// The agenda of one position: its entries in buckets by cost (`width` wide; the last holds
/// every dearer one), a 4-ary heap in each. Entries come out cheapest first, ties by id, as
/// from one heap, but each pop sifts through a bucket's heap only (a long sentence's position
/// holds thousands of entries, a bucket a few dozen).
class Agenda {
 public:
  static constexpr double width = 0.125;
  static constexpr std::size_t buckets = 512;
  bool empty() const { return count_ == 0; }
  void push(Entry x) {
    const std::size_t b = bucket(x.cost);
    if (b >= heaps_.size()) heaps_.resize(b + 1);
    heap_push(heaps_[b], x);
    first_ = std::min(first_, b);
    used_ = std::max(used_, b + 1);
    ++count_;
  }
  /// The cheapest entry; the agenda must not be empty.
  Entry pop() {
    while (heaps_[first_].empty()) ++first_;
    --count_;
    return heap_pop(heaps_[first_]);
  }
  void clear() {
    for (std::size_t b = std::min(first_, used_); b < used_; ++b) heaps_[b].clear();
    first_ = buckets;
    used_ = 0;
    count_ = 0;
  }

 private:
  static std::size_t bucket(double cost) {
    const double at = cost / width;
    return at < static_cast<double>(buckets - 1) ? static_cast<std::size_t>(at) : buckets - 1;
  }
  std::vector<std::vector<Entry>> heaps_;
  std::size_t first_ = buckets, used_ = 0, count_ = 0;
};

/// A step of a parse with one derivation an item: the item it makes (`head`), from the item
/// before it and its completed child (or none: an edge or a skip), at a cost. The steps give
/// each item the least cost of completing it to a parse (its outside cost).
struct Step {
  std::uint32_t head = 0, prev = 0, child = SlotIndex::none;
  double cost = 0, prev_cost = 0, child_cost = 0;
};

/// A derivation waiting for a nonterminal, with what the limit's check of its next step needs
/// (the step is checked without reading the derivation itself).
struct Waiter {
  double before = 0;  ///< the least cost outside its item before it (`Chart::left`)
  double cost = 0;    ///< its cost
  double rest = 0;    ///< the least rule weight of its rule's symbols after the one it waits for
  std::int32_t next = -1;  ///< the symbol after the one it waits for, or -1
  std::int32_t id = 0;
};

/// An item waiting at the position it begins at (a left corner), while the position's left
/// costs are relaxed: the nonterminal it waits for, and its own.
struct Corner {
  Waiter* waiter = nullptr;
  std::size_t wanted = 0, lhs = 0;
};

/// The memory of a parse, kept by each thread for its next parse (up to a size).
struct Workspace {
  Tables tables;
  std::vector<Deriv> ds;
  std::vector<Slot> slots;
  std::vector<double> best;  // max_parses costs per slot
  SlotIndex slot_of;
  std::vector<Agenda> agenda;
  // Per position and nonterminal: its list of waiting items in `waiters` (or -1); the
  // lists, `waiters_used` of them in use (the rest keep their memory); per position: scanners.
  std::vector<std::int32_t> waiting;
  std::vector<std::vector<Waiter>> waiters;
  std::size_t waiters_used = 0;
  std::vector<std::vector<std::int32_t>> scanning;
  std::vector<double> before, after;  // per position: the least cost of the words before, after
  std::vector<double> gap;  // per symbol and position: the least cost of the words from there
                            // on when the next child is that symbol
  std::vector<std::uint32_t> mark;  // per rule: the position + 1 it was last a candidate at
  std::vector<std::int32_t> candidates;
  std::vector<Step> steps;    // of a round that records them
  SlotIndex guide_of;         // the items of that round
  std::vector<double> guide;  // per item of it: its outside cost
  // Per position and nonterminal: the least cost outside an item of it from there, before it
  // (`Chart::left`); and the left corners of the position being closed.
  std::vector<double> left;
  std::vector<Corner> corners;

  /// Empty for `positions` positions; memory past about 16 MiB goes back.
  void reset(std::size_t positions) {
    constexpr std::size_t keep = std::size_t{1} << 18;  // derivations
    if (ds.capacity() > keep) {
      std::vector<Deriv>().swap(ds);
      std::vector<Slot>().swap(slots);
      std::vector<double>().swap(best);
      agenda.clear();
    }
    ds.clear();
    slots.clear();
    best.clear();
    slot_of.clear();
    if (agenda.size() < positions) agenda.resize(positions);
    if (scanning.size() < positions) scanning.resize(positions);
    for (std::size_t k = 0; k < positions; ++k) {
      agenda[k].clear();
      scanning[k].clear();
    }
    waiting.assign(positions * nonterminals(), -1);
    for (std::size_t i = 0; i < waiters_used; ++i) waiters[i].clear();
    waiters_used = 0;
    mark.assign(tables.rules.size(), 0);
    steps.clear();
  }

  std::size_t nonterminals() const {
    return tables.symbols - static_cast<std::size_t>(tables.terminals);
  }

  /// The list of items waiting for nonterminal `x` at position `k`, made empty if it has none.
  std::vector<Waiter>& waiters_for(std::size_t k, std::size_t x) {
    std::int32_t& list = waiting[k * nonterminals() + x];
    if (list < 0) {
      if (waiters_used == waiters.size()) waiters.emplace_back();
      list = static_cast<std::int32_t>(waiters_used++);
    }
    return waiters[static_cast<std::size_t>(list)];
  }

  /// The items waiting for nonterminal `x` at position `k`, or null.
  const std::vector<Waiter>* waiters_at(std::size_t k, std::size_t x) const {
    const std::int32_t list = waiting[k * nonterminals() + x];
    return list < 0 ? nullptr : &waiters[static_cast<std::size_t>(list)];
  }
};

}  // namespace tandem::nl::grammar::chart_detail
