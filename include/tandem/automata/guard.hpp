// SPDX-License-Identifier: MIT
#pragma once
/// \file Letters, cubes and `Guard`: boolean functions over the propositions of an automaton.
///
/// A letter is the set of propositions true at one step. `Letter` is a 64-bit mask (bit i:
/// the i-th proposition of the automaton) and holds the letters of automata over at most 64
/// propositions, which is what the planner uses; `WideLetter` holds a letter over any number.
/// A cube fixes some propositions (`care`) to values (`value`): `Cube` within the first 64
/// propositions, `WideCube` anywhere. A guard is a boolean function, kept as a cover by
/// pairwise-disjoint cubes, so that counting, intersecting and printing never enumerate
/// letters. A guard that mentions no proposition past the 64th is kept as `Cube`s (its
/// `cubes()`), any other as `WideCube`s (`wide_cubes()` reads either kind).

#include <algorithm>
#include <bit>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/automata/errors.hpp>
#include <tandem/config.hpp>

namespace tandem::automata {

/// Bit i set: proposition `aps()[i]` is true. Holds the first 64 propositions.
using Letter = std::uint64_t;

/// The propositions a `Letter` (and a `Cube`) can hold.
inline constexpr std::size_t letter_bits = 64;

/// A letter over any number of propositions: the set of the indices of the true ones.
class WideLetter {
 public:
  /// The empty set.
  WideLetter() = default;
  /// The propositions of a Letter (the first 64).
  explicit WideLetter(Letter low) {
    if (low != 0) words_.push_back(low);
  }
  /// The set {i}.
  static WideLetter single(std::size_t i) {
    WideLetter w;
    w.set(i);
    return w;
  }

  bool test(std::size_t i) const {
    const std::size_t k = i / 64;
    return k < words_.size() && ((words_[k] >> (i % 64)) & 1U) != 0;
  }
  void set(std::size_t i, bool on = true) {
    const std::size_t k = i / 64;
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    if (on) {
      if (words_.size() <= k) words_.resize(k + 1, 0);
      words_[k] |= bit;
    } else if (k < words_.size()) {
      words_[k] &= ~bit;
      trim();
    }
  }
  bool none() const { return words_.empty(); }
  std::size_t count() const {
    std::size_t n = 0;
    for (std::uint64_t w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  /// Every true proposition is one of the first 64.
  bool fits_letter() const { return words_.size() <= 1; }
  /// The first 64 propositions as a Letter.
  Letter low() const { return words_.empty() ? 0 : words_[0]; }
  /// One past the largest index in the set (0 when empty).
  std::size_t extent() const {
    if (words_.empty()) return 0;
    return (words_.size() - 1) * 64 + 64 -
           static_cast<std::size_t>(std::countl_zero(words_.back()));
  }
  /// Calls fn(i) for every index in the set, in increasing order.
  template <class Fn>
  void for_each(Fn&& fn) const {
    for (std::size_t k = 0; k < words_.size(); ++k)
      for (std::uint64_t w = words_[k]; w != 0; w &= w - 1)
        fn(k * 64 + static_cast<std::size_t>(std::countr_zero(w)));
  }
  /// The words, lowest first, without trailing zero words.
  std::span<const std::uint64_t> words() const { return words_; }

  friend WideLetter operator&(const WideLetter& a, const WideLetter& b) {
    WideLetter r;
    const std::size_t n = std::min(a.words_.size(), b.words_.size());
    r.words_.resize(n);
    for (std::size_t k = 0; k < n; ++k) r.words_[k] = a.words_[k] & b.words_[k];
    r.trim();
    return r;
  }
  friend WideLetter operator|(const WideLetter& a, const WideLetter& b) {
    WideLetter r = a.words_.size() >= b.words_.size() ? a : b;
    const WideLetter& o = a.words_.size() >= b.words_.size() ? b : a;
    for (std::size_t k = 0; k < o.words_.size(); ++k) r.words_[k] |= o.words_[k];
    return r;
  }
  friend WideLetter operator^(const WideLetter& a, const WideLetter& b) {
    WideLetter r = a.words_.size() >= b.words_.size() ? a : b;
    const WideLetter& o = a.words_.size() >= b.words_.size() ? b : a;
    for (std::size_t k = 0; k < o.words_.size(); ++k) r.words_[k] ^= o.words_[k];
    r.trim();
    return r;
  }
  /// a without the members of b.
  friend WideLetter without(const WideLetter& a, const WideLetter& b) {
    WideLetter r = a;
    const std::size_t n = std::min(a.words_.size(), b.words_.size());
    for (std::size_t k = 0; k < n; ++k) r.words_[k] &= ~b.words_[k];
    r.trim();
    return r;
  }
  friend bool operator==(const WideLetter&, const WideLetter&) = default;
  friend std::strong_ordering operator<=>(const WideLetter& a, const WideLetter& b) {
    if (a.words_.size() != b.words_.size()) return a.words_.size() <=> b.words_.size();
    for (std::size_t k = a.words_.size(); k-- > 0;)
      if (a.words_[k] != b.words_[k]) return a.words_[k] <=> b.words_[k];
    return std::strong_ordering::equal;
  }

 private:
  void trim() {
    while (!words_.empty() && words_.back() == 0) words_.pop_back();
  }
  std::vector<std::uint64_t> words_;  // no trailing zero word, so that == is set equality
};

/// A conjunction of literals within the first 64 propositions: the propositions in `care`
/// have the values in `value`.
struct Cube {
  std::uint64_t care = 0;
  std::uint64_t value = 0;  ///< value ⊆ care

  bool contains(Letter l) const { return (l & care) == value; }
  bool contains(const WideLetter& l) const { return (l.low() & care) == value; }
  bool intersects(const Cube& o) const { return ((value ^ o.value) & care & o.care) == 0; }
  /// The common part (only meaningful when `intersects(o)`).
  Cube intersection(const Cube& o) const { return Cube{care | o.care, value | o.value}; }
  friend bool operator==(const Cube&, const Cube&) = default;
};

/// A conjunction of literals over any propositions.
struct WideCube {
  WideLetter care;
  WideLetter value;  ///< value ⊆ care

  WideCube() = default;
  WideCube(WideLetter c, WideLetter v) : care(std::move(c)), value(std::move(v)) {}
  explicit WideCube(const Cube& c) : care(c.care), value(c.value) {}

  bool contains(const WideLetter& l) const { return (l & care) == value; }
  bool contains(Letter l) const { return (WideLetter(l) & care) == value; }
  bool intersects(const WideCube& o) const { return ((value ^ o.value) & care & o.care).none(); }
  WideCube intersection(const WideCube& o) const {
    return WideCube{care | o.care, value | o.value};
  }
  /// Within the first 64 propositions.
  bool fits_letter() const { return care.fits_letter(); }
  Cube narrow() const { return Cube{care.low(), value.low()}; }
  friend bool operator==(const WideCube&, const WideCube&) = default;
};

/// A boolean function over the propositions of an automaton.
class Guard {
 public:
  /// The false guard.
  Guard() = default;
  /// From cubes that are pairwise disjoint (not checked; use `from_cover` otherwise).
  explicit Guard(std::vector<Cube> disjoint_cubes) : cubes_(std::move(disjoint_cubes)) {}
  /// From cubes over any propositions that are pairwise disjoint (not checked).
  explicit Guard(std::vector<WideCube> disjoint_cubes);
  /// From any cubes: the union, made disjoint.
  static Guard from_cover(std::span<const Cube> cubes);
  static Guard from_cover(std::span<const WideCube> cubes);
  static Guard top() { return Guard(std::vector<Cube>{Cube{}}); }
  static Guard bottom() { return Guard(); }
  /// The literal `p` (or `!p`) for proposition `index` (any index).
  static Guard literal(std::size_t index, bool positive = true) {
    if (index >= letter_bits) {
      WideLetter bit = WideLetter::single(index);
      return Guard(std::vector<WideCube>{WideCube{bit, positive ? bit : WideLetter{}}});
    }
    const std::uint64_t bit = std::uint64_t{1} << index;
    return Guard(std::vector<Cube>{Cube{bit, positive ? bit : 0}});
  }

  /// The guard on a letter (propositions past the 64th are false in a Letter).
  bool operator()(Letter l) const {
    if (wide_form_)
      return std::any_of(wide_.begin(), wide_.end(), [&](auto& c) { return c.contains(l); });
    for (const Cube& c : cubes_)
      if (c.contains(l)) return true;
    return false;
  }
  bool operator()(const WideLetter& l) const {
    if (wide_form_)
      return std::any_of(wide_.begin(), wide_.end(), [&](auto& c) { return c.contains(l); });
    for (const Cube& c : cubes_)
      if (c.contains(l)) return true;
    return false;
  }
  /// True for every letter (decided by counting letters, not by the shape of the cover).
  bool is_true() const;
  bool is_false() const { return wide_form_ ? wide_.empty() : cubes_.empty(); }
  /// No cube mentions a proposition past the 64th, so `cubes()` can be read.
  bool fits_letter() const { return !wide_form_; }
  /// A cover by pairwise-disjoint cubes. Throws LetterWidthError when the guard mentions a
  /// proposition past the 64th (see `fits_letter()`; `wide_cubes()` reads any guard).
  const std::vector<Cube>& cubes() const {
    if (wide_form_) throw_wide("cubes()");
    return cubes_;
  }
  /// A cover by pairwise-disjoint cubes, for a guard over any propositions.
  std::vector<WideCube> wide_cubes() const {
    if (wide_form_) return wide_;
    std::vector<WideCube> r;
    r.reserve(cubes_.size());
    for (const Cube& c : cubes_) r.emplace_back(c);
    return r;
  }
  std::size_t num_cubes() const { return wide_form_ ? wide_.size() : cubes_.size(); }
  /// Calls fn(cube) for each cube of the cover, a `const Cube&` or a `const WideCube&`.
  template <class Fn>
  void for_each_cube(Fn&& fn) const {
    if (wide_form_) {
      for (const WideCube& c : wide_) fn(c);
    } else {
      for (const Cube& c : cubes_) fn(c);
    }
  }
  /// A letter of the guard with as few true propositions as the cover shows, if any.
  /// Throws LetterWidthError when the guard mentions a proposition past the 64th.
  std::optional<Letter> example() const {
    if (wide_form_) throw_wide("example()");
    if (cubes_.empty()) return std::nullopt;
    Letter best = cubes_.front().value;
    for (const Cube& c : cubes_)
      if (std::popcount(c.value) < std::popcount(best)) best = c.value;
    return best;
  }
  /// The same for a guard over any propositions.
  std::optional<WideLetter> wide_example() const {
    if (!wide_form_) {
      const auto e = example();
      if (!e) return std::nullopt;
      return WideLetter(*e);
    }
    if (wide_.empty()) return std::nullopt;
    const WideCube* best = &wide_.front();
    for (const WideCube& c : wide_)
      if (c.value.count() < best->value.count()) best = &c;
    return best->value;
  }
  /// The propositions the cover mentions (throws when one is past the 64th).
  std::uint64_t support() const {
    if (wide_form_) throw_wide("support()");
    std::uint64_t s = 0;
    for (const Cube& c : cubes_) s |= c.care;
    return s;
  }
  /// The propositions the cover mentions, any of them.
  WideLetter wide_support() const {
    if (!wide_form_) return WideLetter(support());
    WideLetter s;
    for (const WideCube& c : wide_) s = s | c.care;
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
  [[noreturn]] void throw_wide(const char* what) const {
    std::size_t past = letter_bits;
    for (const WideCube& c : wide_) past = std::max(past, c.care.extent() - 1);
    throw detail::automata_errors::guard_width(what, past);
  }

  std::vector<Cube> cubes_;     // the cover, when it fits the first 64 propositions
  std::vector<WideCube> wide_;  // the cover otherwise
  bool wide_form_ = false;
};

/// Merge cubes that differ in one literal only, as long as any do (for readable guards;
/// the union is unchanged and the cubes stay disjoint). Quadratic: meant for short covers.
std::vector<Cube> merge_cubes(std::vector<Cube> cubes);
std::vector<WideCube> merge_cubes(std::vector<WideCube> cubes);

/// Calls fn(index, positive) for each literal of a cube, by increasing index.
template <class Fn>
void for_each_literal(const Cube& c, Fn&& fn) {
  for (std::uint64_t rest = c.care; rest != 0; rest &= rest - 1) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    fn(i, ((c.value >> i) & 1U) != 0);
  }
}
template <class Fn>
void for_each_literal(const WideCube& c, Fn&& fn) {
  c.care.for_each([&](std::size_t i) { fn(i, c.value.test(i)); });
}

/// Readable text, e.g. `book & !desk_a | juice` (`true`, `false` for the constants).
/// `names[i]` is proposition i.
std::string to_string(const Guard& g, std::span<const std::string> names);
/// A HOA label body over proposition indices: `0&!1 | 2`, `t`, or `f`.
std::string to_hoa_label(const Guard& g);
/// One cube as text over names (`book & !desk_a`, `true` for the empty cube).
std::string to_string(const Cube& c, std::span<const std::string> names);
std::string to_string(const WideCube& c, std::span<const std::string> names);

// Implementation

namespace detail {

// The bit operations the cover algorithms need, for a Cube's words and a WideCube's sets.
inline bool bits_none(std::uint64_t a) { return a == 0; }
inline bool bits_none(const WideLetter& a) { return a.none(); }
inline std::uint64_t bits_without(std::uint64_t a, std::uint64_t b) { return a & ~b; }
inline WideLetter bits_without(const WideLetter& a, const WideLetter& b) { return without(a, b); }
inline std::uint64_t bits_lowest(std::uint64_t a) { return a & (~a + 1); }
inline WideLetter bits_lowest(const WideLetter& a) {
  for (std::size_t k = 0; k < a.words().size(); ++k)
    if (a.words()[k] != 0)
      return WideLetter::single(k * 64 + static_cast<std::size_t>(std::countr_zero(a.words()[k])));
  return WideLetter{};
}
inline std::size_t bits_count(std::uint64_t a) {
  return static_cast<std::size_t>(std::popcount(a));
}
inline std::size_t bits_count(const WideLetter& a) { return a.count(); }

/// The complement of a cover of disjoint cubes, as disjoint cubes.
template <class C>
std::vector<C> cover_not(const std::vector<C>& a) {
  std::vector<C> result{C{}};
  std::vector<C> next;
  for (const C& c : a) {
    // !c as disjoint cubes: the first fixed literal differs, or it agrees and the second
    // differs, and so on.
    next.clear();
    for (const C& r : result) {
      decltype(c.care) prefix_care{};
      decltype(c.care) rest = c.care;
      while (!bits_none(rest)) {
        const auto bit = bits_lowest(rest);
        rest = bits_without(rest, bit);
        const C piece{prefix_care | bit, (c.value & prefix_care) | bits_without(bit, c.value)};
        if (r.intersects(piece)) next.push_back(r.intersection(piece));
        prefix_care = prefix_care | bit;
      }
    }
    result.swap(next);
    if (result.empty()) break;
  }
  return result;
}

template <class C>
std::vector<C> cover_and(const std::vector<C>& a, const std::vector<C>& b) {
  std::vector<C> r;
  for (const C& x : a)
    for (const C& y : b)
      if (x.intersects(y)) r.push_back(x.intersection(y));
  return r;
}

/// Disjoint cubes cover every letter iff the fractions 2^-k they cover (k: the literals of
/// a cube) sum to 1; summed exactly by carrying from the longest cubes up.
template <class C>
bool cover_is_true(const std::vector<C>& cubes) {
  std::vector<std::size_t> count;
  for (const C& c : cubes) {
    const std::size_t k = bits_count(c.care);
    if (count.size() <= k) count.resize(k + 1, 0);
    ++count[k];
  }
  if (count.empty()) return false;
  for (std::size_t k = count.size() - 1; k > 0; --k) {
    if (count[k] % 2 != 0) return false;
    count[k - 1] += count[k] / 2;
  }
  return count[0] == 1;
}

template <class C>
std::vector<C> merge_cover(std::vector<C> cubes) {
  bool merged = true;
  while (merged && cubes.size() > 1) {
    merged = false;
    for (std::size_t i = 0; i < cubes.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < cubes.size(); ++j) {
        const C& a = cubes[i];
        const C& b = cubes[j];
        if (!(a.care == b.care)) continue;
        const auto diff = a.value ^ b.value;
        if (bits_count(diff) != 1) continue;
        cubes[i] = C{bits_without(a.care, diff), bits_without(a.value, diff)};
        cubes[j] = cubes.back();
        cubes.pop_back();
        merged = true;
        break;
      }
    }
  }
  return cubes;
}

}  // namespace detail

inline Guard::Guard(std::vector<WideCube> disjoint_cubes) {
  if (std::all_of(disjoint_cubes.begin(), disjoint_cubes.end(),
                  [](const WideCube& c) { return c.fits_letter(); })) {
    cubes_.reserve(disjoint_cubes.size());
    for (const WideCube& c : disjoint_cubes) cubes_.push_back(c.narrow());
    return;
  }
  wide_ = std::move(disjoint_cubes);
  wide_form_ = true;
}

inline bool Guard::is_true() const {
  return wide_form_ ? detail::cover_is_true(wide_) : detail::cover_is_true(cubes_);
}

inline Guard operator&(const Guard& a, const Guard& b) {
  if (!a.wide_form_ && !b.wide_form_) return Guard(detail::cover_and(a.cubes_, b.cubes_));
  return Guard(detail::cover_and(a.wide_cubes(), b.wide_cubes()));
}

inline Guard operator!(const Guard& a) {
  if (!a.wide_form_) return Guard(detail::cover_not(a.cubes_));
  return Guard(detail::cover_not(a.wide_));
}

inline Guard operator|(const Guard& a, const Guard& b) {
  if (a.is_false()) return b;
  if (b.is_false()) return a;
  const Guard extra = b & !a;
  if (!a.wide_form_ && !extra.wide_form_) {
    std::vector<Cube> r = a.cubes_;
    r.insert(r.end(), extra.cubes_.begin(), extra.cubes_.end());
    return Guard(std::move(r));
  }
  std::vector<WideCube> r = a.wide_cubes();
  for (WideCube& c : extra.wide_cubes()) r.push_back(std::move(c));
  return Guard(std::move(r));
}

inline Guard Guard::from_cover(std::span<const Cube> cubes) {
  Guard g;
  for (const Cube& c : cubes) g = g | Guard(std::vector<Cube>{c});
  return g;
}

inline Guard Guard::from_cover(std::span<const WideCube> cubes) {
  Guard g;
  for (const WideCube& c : cubes) g = g | Guard(std::vector<WideCube>{c});
  return g;
}

inline std::vector<Cube> merge_cubes(std::vector<Cube> cubes) {
  return detail::merge_cover(std::move(cubes));
}
inline std::vector<WideCube> merge_cubes(std::vector<WideCube> cubes) {
  return detail::merge_cover(std::move(cubes));
}

namespace detail {

template <class C>
std::string cube_text(const C& c, std::span<const std::string> names) {
  std::string s;
  for_each_literal(c, [&](std::size_t i, bool positive) {
    if (!s.empty()) s += " & ";
    if (!positive) s += '!';
    if (i < names.size()) {
      s += names[i];
    } else {
      s += 'p';
      s += std::to_string(i);
    }
  });
  return s.empty() ? "true" : s;
}

}  // namespace detail

inline std::string to_string(const Cube& c, std::span<const std::string> names) {
  return detail::cube_text(c, names);
}
inline std::string to_string(const WideCube& c, std::span<const std::string> names) {
  return detail::cube_text(c, names);
}

namespace detail {
/// A guard as a disjunction of its cubes, `cube_text` writing each: `false_text` for no cube,
/// `true_text` as soon as a cube constrains nothing.
template <class CubeText>
std::string disjunction_text(const Guard& g, std::string_view false_text,
                             std::string_view true_text, const CubeText& cube_text) {
  if (g.is_false()) return std::string(false_text);
  std::string s;
  bool top = false;
  g.for_each_cube([&](const auto& c) {
    if (bits_none(c.care)) top = true;
    if (top) return;
    if (!s.empty()) s += " | ";
    cube_text(c, s);
  });
  return top ? std::string(true_text) : s;
}
}  // namespace detail

inline std::string to_string(const Guard& g, std::span<const std::string> names) {
  return detail::disjunction_text(
      g, "false", "true", [&](const auto& c, std::string& s) { s += detail::cube_text(c, names); });
}

inline std::string to_hoa_label(const Guard& g) {
  return detail::disjunction_text(g, "f", "t", [](const auto& c, std::string& s) {
    bool first = true;
    for_each_literal(c, [&](std::size_t i, bool positive) {
      if (!first) s += '&';
      first = false;
      if (!positive) s += '!';
      s += std::to_string(i);
    });
  });
}

}  // namespace tandem::automata
