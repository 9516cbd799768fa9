// SPDX-License-Identifier: MIT
#pragma once
/// \file Language equivalence and inclusion with a shortest witness word, emptiness.
///
/// Breadth-first search over the product of the two automata (each completed by its
/// rejecting sink), transitions combined as decision diagrams: the first product state
/// where the two disagree gives a shortest word. Letters of a witness set only the
/// propositions that must be true.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tandem/automata/detail/bdd.hpp>
#include <tandem/automata/dfa.hpp>
#include <tandem/automata/product.hpp>

namespace tandem::automata {

/// A word over named propositions.
struct Word {
  std::vector<std::string> aps;  ///< bit i of a letter: aps[i]
  std::vector<Letter> letters;
};

/// `{a,b};{};{c}`: the letters as sets of the propositions true in them.
std::string to_string(const Word& w);

/// A shortest word accepted by exactly one of `a` and `b` (nullopt: they are equivalent).
std::optional<Word> distinguishing_word(const Dfa& a, const Dfa& b);
inline bool equivalent(const Dfa& a, const Dfa& b) { return !distinguishing_word(a, b); }
/// A shortest word accepted by `a` and not by `b` (nullopt: L(a) ⊆ L(b)).
std::optional<Word> inclusion_counterexample(const Dfa& a, const Dfa& b);
/// L(a) ⊆ L(b)?
inline bool is_subset(const Dfa& a, const Dfa& b) { return !inclusion_counterexample(a, b); }
/// A shortest accepted word (nullopt: the language is empty).
std::optional<Word> shortest_accepted_word(const Dfa& a);

// Implementation

namespace detail {

template <class Bad>
std::optional<Word> shortest_word(const Dfa& a, const Dfa& b, Bad&& bad) {
  Word w;
  w.aps = merge_propositions(a.aps(), b.aps());
  Mtbdd in(64);
  const Operand oa = load(a, variables_in(a.aps(), w.aps), in);
  const Operand ob = load(b, variables_in(b.aps(), w.aps), in);
  Mtbdd out(64);
  PairExplorer ex(in, oa, ob, out);
  constexpr std::uint32_t none = 0xffffffffU;
  std::vector<std::uint32_t> parent;
  std::vector<Letter> via;
  const std::uint32_t start = ex.pair(oa.initial, ob.initial);
  struct Frame {
    NodeId node;
    Letter letter;
  };
  std::vector<Frame> stack;
  auto word_to = [&](std::uint32_t i, Letter last) {
    std::vector<Letter> rev{last};
    for (std::uint32_t k = i; k != start; k = parent[k]) rev.push_back(via[k]);
    w.letters.assign(rev.rbegin(), rev.rend());
  };
  for (std::uint32_t i = 0; i < ex.size(); ++i) {
    stack.push_back(Frame{ex.transitions(i), 0});
    parent.resize(ex.size(), none);
    via.resize(ex.size(), 0);
    while (!stack.empty()) {
      const Frame f = stack.back();
      stack.pop_back();
      if (out.is_leaf(f.node)) {
        const std::uint32_t j = out.value(f.node);
        const auto [p, q] = ex.components(j);
        if (bad(oa.accepting[p] != 0, ob.accepting[q] != 0)) {
          word_to(i, f.letter);
          return w;
        }
        if (j != start && parent[j] == none) {
          parent[j] = i;
          via[j] = f.letter;
        }
        continue;
      }
      const std::uint32_t v = out.var(f.node);
      stack.push_back(Frame{out.hi(f.node), f.letter | (Letter{1} << v)});
      stack.push_back(Frame{out.lo(f.node), f.letter});
    }
  }
  return std::nullopt;
}

}  // namespace detail

inline std::string to_string(const Word& w) {
  std::string s;
  for (std::size_t k = 0; k < w.letters.size(); ++k) {
    if (k != 0) s += ';';
    s += '{';
    bool first = true;
    for (std::size_t i = 0; i < w.aps.size(); ++i) {
      if (((w.letters[k] >> i) & 1U) == 0) continue;
      if (!first) s += ',';
      first = false;
      s += w.aps[i];
    }
    s += '}';
  }
  return s;
}

inline std::optional<Word> distinguishing_word(const Dfa& a, const Dfa& b) {
  return detail::shortest_word(a, b, [](bool x, bool y) { return x != y; });
}

inline std::optional<Word> inclusion_counterexample(const Dfa& a, const Dfa& b) {
  return detail::shortest_word(a, b, [](bool x, bool y) { return x && !y; });
}

inline std::optional<Word> shortest_accepted_word(const Dfa& a) {
  return detail::shortest_word(a, Dfa(), [](bool x, bool) { return x; });
}

}  // namespace tandem::automata
