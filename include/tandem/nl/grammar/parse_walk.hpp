// SPDX-License-Identifier: MIT
#pragma once
/// \file The two walks over a chart parse that both readers (the command reader of
/// reader.hpp and the preference reader of preference_reader.hpp) make: the derivation (each
/// rule and the words it read, outermost first) and the words no rule read.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/chart.hpp>

namespace tandem::nl::grammar {

/// The words `[from, to)` of `words`, joined by one space.
inline std::string words_between(const std::vector<detail::Word>& words, std::size_t from,
                                 std::size_t to) {
  std::string s;
  for (std::size_t i = from; i < to && i < words.size(); ++i)
    s += (i == from ? "" : " ") + words[i].text;
  return s;
}

/// Appends to `out` one step per rule of `t`, outermost first: the rule's name
/// (`name_of(rule index)`), its first and last word, the column of its first word and the
/// words it spans. `Use` is the reader's step type (`RuleUse`: members `rule`, `first_word`,
/// `last_word`, `column`, `words`).
template <class Use, class NameOf>
void derivation_walk(const ParseTree& t, const std::vector<detail::Word>& words,
                     const NameOf& name_of, std::vector<Use>& out) {
  if (t.rule < 0) return;
  Use u;
  u.rule = name_of(static_cast<std::size_t>(t.rule));
  u.first_word = t.from;
  u.last_word = t.to == 0 ? 0 : t.to - 1;
  u.column = t.from < words.size() ? words[t.from].column : 0;
  u.words = words_between(words, t.from, t.to);
  out.push_back(std::move(u));
  for (const auto& k : t.kids) derivation_walk(k, words, name_of, out);
}

/// Appends to `out` the words of `t` no rule read (in the tree's order, not sorted).
inline void skipped_walk(const ParseTree& t, std::vector<std::size_t>& out) {
  out.insert(out.end(), t.skipped.begin(), t.skipped.end());
  for (const auto& k : t.kids) skipped_walk(k, out);
}

}  // namespace tandem::nl::grammar
