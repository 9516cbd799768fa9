// SPDX-License-Identifier: MIT
#pragma once
/// \file `Letter`, `Cube` and `Guard`: boolean functions over at most 64 propositions.
///
/// A letter is the set of propositions true at one step, as a bit mask (bit i: the i-th
/// proposition of the automaton). A cube fixes some propositions (`care`) to values
/// (`value`). A guard is a boolean function, kept as a cover by pairwise-disjoint cubes,
/// so that counting, intersecting and printing never enumerate letters.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace tandem::automata {

/// Bit i set: proposition `aps()[i]` is true. At most 64 propositions.
using Letter = std::uint64_t;

/// The most propositions an automaton may have (the bits of a Letter).
inline constexpr std::size_t max_propositions = 64;

/// A conjunction of literals: the propositions in `care` have the values in `value`.
struct Cube {
  std::uint64_t care = 0;
  std::uint64_t value = 0;  ///< value ⊆ care

  bool contains(Letter l) const { return (l & care) == value; }
  bool intersects(const Cube& o) const { return ((value ^ o.value) & care & o.care) == 0; }
  /// The common part (only meaningful when `intersects(o)`).
  Cube intersection(const Cube& o) const { return Cube{care | o.care, value | o.value}; }
  friend bool operator==(const Cube&, const Cube&) = default;
};

/// A boolean function over the propositions of an automaton.
class Guard {
 public:
  /// The false guard.
  Guard() = default;
  /// From cubes that are pairwise disjoint (not checked; use `from_cover` otherwise).
  explicit Guard(std::vector<Cube> disjoint_cubes) : cubes_(std::move(disjoint_cubes)) {}
  /// From any cubes: the union, made disjoint.
  static Guard from_cover(std::span<const Cube> cubes);
  static Guard top() { return Guard(std::vector<Cube>{Cube{}}); }
  static Guard bottom() { return Guard(); }
  /// The literal `p` (or `!p`) for proposition `index`.
  static Guard literal(std::size_t index, bool positive = true) {
    const std::uint64_t bit = std::uint64_t{1} << index;
    return Guard(std::vector<Cube>{Cube{bit, positive ? bit : 0}});
  }

  bool operator()(Letter l) const {
    for (const Cube& c : cubes_)
      if (c.contains(l)) return true;
    return false;
  }
  /// True for every letter (decided by counting letters, not by the shape of the cover).
  bool is_true() const;
  bool is_false() const { return cubes_.empty(); }
  /// A cover by pairwise-disjoint cubes.
  const std::vector<Cube>& cubes() const { return cubes_; }
  /// A letter of the guard with as few true propositions as the cover shows, if any.
  std::optional<Letter> example() const {
    if (cubes_.empty()) return std::nullopt;
    Letter best = cubes_.front().value;
    for (const Cube& c : cubes_)
      if (std::popcount(c.value) < std::popcount(best)) best = c.value;
    return best;
  }
  /// The propositions the cover mentions.
  std::uint64_t support() const {
    std::uint64_t s = 0;
    for (const Cube& c : cubes_) s |= c.care;
    return s;
  }

  friend Guard operator&(const Guard& a, const Guard& b);
  friend Guard operator|(const Guard& a, const Guard& b);
  friend Guard operator!(const Guard& a);
  /// Same function (not the same cover).
  friend bool equivalent(const Guard& a, const Guard& b) {
    return (a & !b).is_false() && (b & !a).is_false();
  }

 private:
  std::vector<Cube> cubes_;
};

/// Merge cubes that differ in one literal only, as long as any do (for readable guards;
/// the union is unchanged and the cubes stay disjoint). Quadratic: meant for short covers.
std::vector<Cube> merge_cubes(std::vector<Cube> cubes);

/// Readable text, e.g. `book & !desk_a | juice` (`true`, `false` for the constants).
/// `names[i]` is proposition i.
std::string to_string(const Guard& g, std::span<const std::string> names);
/// A HOA label body over proposition indices: `0&!1 | 2`, `t`, or `f`.
std::string to_hoa_label(const Guard& g);
/// One cube as text over names (`book & !desk_a`, `true` for the empty cube).
std::string to_string(const Cube& c, std::span<const std::string> names);

// Implementation

inline bool Guard::is_true() const {
  // Disjoint cubes: the guard is true iff the letters they cover sum to 2^64.
  // A cube fixing k propositions covers 2^(64-k) letters; count in two 64-bit words.
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;
  for (const Cube& c : cubes_) {
    const int k = std::popcount(c.care);
    if (k == 0) {
      ++hi;
      continue;
    }
    const std::uint64_t add = std::uint64_t{1} << (64 - k);
    const std::uint64_t before = lo;
    lo += add;
    if (lo < before) ++hi;
  }
  return hi == 1 && lo == 0;
}

inline Guard operator&(const Guard& a, const Guard& b) {
  std::vector<Cube> r;
  for (const Cube& x : a.cubes_)
    for (const Cube& y : b.cubes_)
      if (x.intersects(y)) r.push_back(x.intersection(y));
  return Guard(std::move(r));
}

inline Guard operator!(const Guard& a) {
  std::vector<Cube> result{Cube{}};
  std::vector<Cube> next;
  for (const Cube& c : a.cubes_) {
    // !c as disjoint cubes: the first fixed literal differs, or it agrees and the second
    // differs, and so on.
    next.clear();
    for (const Cube& r : result) {
      std::uint64_t prefix_care = 0;
      std::uint64_t rest = c.care;
      while (rest != 0) {
        const std::uint64_t bit = rest & (~rest + 1);
        rest &= rest - 1;
        const Cube piece{prefix_care | bit, (c.value & prefix_care) | (~c.value & bit)};
        if (r.intersects(piece)) next.push_back(r.intersection(piece));
        prefix_care |= bit;
      }
    }
    result.swap(next);
    if (result.empty()) break;
  }
  return Guard(std::move(result));
}

inline Guard operator|(const Guard& a, const Guard& b) {
  if (a.is_false()) return b;
  if (b.is_false()) return a;
  std::vector<Cube> r = a.cubes_;
  const Guard extra = b & !a;
  r.insert(r.end(), extra.cubes_.begin(), extra.cubes_.end());
  return Guard(std::move(r));
}

inline Guard Guard::from_cover(std::span<const Cube> cubes) {
  Guard g;
  for (const Cube& c : cubes) g = g | Guard(std::vector<Cube>{c});
  return g;
}

inline std::vector<Cube> merge_cubes(std::vector<Cube> cubes) {
  bool merged = true;
  while (merged && cubes.size() > 1) {
    merged = false;
    for (std::size_t i = 0; i < cubes.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < cubes.size(); ++j) {
        const Cube& a = cubes[i];
        const Cube& b = cubes[j];
        const std::uint64_t diff = a.value ^ b.value;
        if (a.care != b.care || std::popcount(diff) != 1) continue;
        cubes[i] = Cube{a.care & ~diff, a.value & ~diff};
        cubes[j] = cubes.back();
        cubes.pop_back();
        merged = true;
        break;
      }
    }
  }
  return cubes;
}

inline std::string to_string(const Cube& c, std::span<const std::string> names) {
  if (c.care == 0) return "true";
  std::string s;
  for (std::uint64_t rest = c.care; rest != 0; rest &= rest - 1) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    if (!s.empty()) s += " & ";
    if (((c.value >> i) & 1U) == 0) s += '!';
    if (i < names.size()) {
      s += names[i];
    } else {
      s += 'p';
      s += std::to_string(i);
    }
  }
  return s;
}

inline std::string to_string(const Guard& g, std::span<const std::string> names) {
  if (g.is_false()) return "false";
  std::string s;
  for (const Cube& c : g.cubes()) {
    if (c.care == 0) return "true";
    if (!s.empty()) s += " | ";
    s += to_string(c, names);
  }
  return s;
}

inline std::string to_hoa_label(const Guard& g) {
  if (g.is_false()) return "f";
  std::string s;
  for (const Cube& c : g.cubes()) {
    if (c.care == 0) return "t";
    if (!s.empty()) s += " | ";
    bool first = true;
    for (std::uint64_t rest = c.care; rest != 0; rest &= rest - 1) {
      const auto i = static_cast<unsigned>(std::countr_zero(rest));
      if (!first) s += '&';
      first = false;
      if (((c.value >> i) & 1U) == 0) s += '!';
      s += std::to_string(i);
    }
  }
  return s;
}

}  // namespace tandem::automata
