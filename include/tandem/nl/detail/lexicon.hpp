// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline translator's lexicon: English words and phrases mapped to symbols.
///
/// Written by hand from ordinary English usage (no corpus was mined). Each entry is a
/// phrase of lower-case words (after contractions are expanded: "don't" is "do not") and
/// the symbols it stands for. Phrases match longest first, so "stay away from" is an
/// avoidance and "stay" alone is waiting.

#include <algorithm>
#include <string>
#include <string_view>

#include <tandem/nl/detail/lexicon_command_words.hpp>
#include <tandem/nl/detail/lexicon_order_words.hpp>
#include <tandem/nl/detail/lexicon_preference_words.hpp>
#include <tandem/nl/detail/lexicon_symbols.hpp>

namespace tandem::nl::detail {

/// Builds the command lexicon (`preference == false`) or the preference lexicon.
inline Lexicon make_lexicon(bool preference) {
  Lexicon l;
  using S = Sym;
  // Shared by both grammars.
  l.many(
      "u|ya|one of you|a robot|you lot|robts|one of u|you|your|yourself|yourselves|robot|"
      "robots|the robot|the robots|team|the team|bot|the bot|the agent|agent|guys|you guys|"
      "you all|you two",
      S::you);
  l.many("the|an|this|that|those|these", S::article);
  l.add("a", {S::article});
  l.many("and|as well as|along with|together with|plus|&|and also|in addition to", S::and_);
  l.many("or|either|or else", S::or_);
  if (!preference) {
    add_motion_words(l);
    add_order_words(l);
    add_filler_words(l);
  } else {
    add_preference_words(l);
  }
  for_each_phrase(
      "trip|time|round|quick|single|couple|few|total|maximum|minimum|lap|way|point|moment|"
      "number|second|little|bit|detour|location|place|visitor|lot|fan|pain|struggle|"
      "nightmare|chance|favor|favour|task|job|room|spot|area|region|landmark|destination|"
      "site|zone|target|waypoint|goal|station|checkpoint|building|robot|wide|long|short|"
      "good|great|bad|new|single|subsequent|brief",
      [&](std::string_view n) { l.article_nouns[std::string(n)] = true; });
  for (auto& [first, entries] : l.by_first_word) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.words.size() > b.words.size(); });
    for (const auto& e : entries) l.known_words.insert(e.words.begin(), e.words.end());
    if (first.size() >= 4) l.correctable.push_back(first);
  }
  for (const auto& [n, yes] : l.article_nouns) l.known_words.insert(n);
  std::sort(l.correctable.begin(), l.correctable.end());
  return l;
}

/// The lexicon of commands, built once.
inline const Lexicon& command_lexicon() {
  static const Lexicon lex = make_lexicon(false);
  return lex;
}

/// The lexicon of preferences, built once.
inline const Lexicon& preference_lexicon() {
  static const Lexicon lex = make_lexicon(true);
  return lex;
}

}  // namespace tandem::nl::detail
