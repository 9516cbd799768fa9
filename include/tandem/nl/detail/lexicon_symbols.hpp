// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline translator's lexical categories (`Sym`) and its phrase table.

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/config.hpp>

namespace tandem::nl::detail {

/// The lexical categories the command and preference grammars read.
enum class Sym : std::uint8_t {
  word,         ///< a word the lexicon does not know (skipped, or an error in a slot)
  filler,       ///< a known word without meaning for the grammar ("please", "the")
  prop,         ///< a grounded proposition
  stop,         ///< end of a sentence: . ; ! ? :
  comma,        ///< ,
  and_,         ///< and, as well as, plus
  or_,          ///< or, either
  but_,         ///< but, while, whereas, also, additionally: starts a new conjunct
  visit,        ///< visit, go to, reach, head to, stop by, ...
  stay,         ///< stay at, remain in, wait at
  leave,        ///< leave, exit (with a negation: stay)
  avoid,        ///< avoid, stay away from, steer clear of
  neg,          ///< not, no, nor, without
  never,        ///< never, at no time, under no circumstances
  always,       ///< always, at all times
  repeat,       ///< keep, repeatedly, forever, patrol, infinitely often
  until,        ///< until, till, unless
  before,       ///< before, prior to
  after,        ///< after, following, subsequent to
  preceded,     ///< "preceded by", "comes after", "follows": the place after it comes first
  revisit,      ///< revisit, return to, go back to: a visit again (negated: only once)
  pronoun,      ///< them, it, one, ones, the latter: the places already named (no slot)
  then,         ///< then, and then, afterwards, followed by, finally
  first,        ///< first, initially, start with
  in_order,     ///< in order, in this order, sequentially, one after another
  once_conj,    ///< "once" as a conjunction ("once you reach a, ...")
  whenever,     ///< whenever, every time, each time, as soon as
  if_,          ///< if, when, in case, upon
  iff,          ///< if and only if, exactly when
  immediately,  ///< immediately, right away, at once, in the next step
  at_least,     ///< at least, no fewer than, a minimum of
  at_most,      ///< at most, no more than, a maximum of, up to
  exactly,      ///< exactly, precisely
  more_than,    ///< more than
  fewer_than,   ///< fewer than, less than
  or_more,      ///< "or more"
  or_fewer,     ///< "or fewer", "or less"
  number,       ///< a count: one, 2, twice, thrice, "once" as a count
  times,        ///< times, visits
  only,         ///< only, just, solely
  each,         ///< each, every, all, both
  modal,        ///< must, should, have to, need to, make sure
  you,          ///< you, robot, robots, team
  me,           ///< i, me, my, myself, mine, we, us
  article,      ///< a, an, the (a placeholder "a" is a prop unless an article noun follows)
  prep,         ///< to, at, by, from, in, into, through: before a place
  place_noun,   ///< location, place, spot, room, area: a head noun before a name
  // Preference words.
  do_,         ///< do, handle, take care of, deal with, work on, clean
  help,        ///< help, assist, support, a hand
  dislike,     ///< hate, dislike, frustrated, tired of, struggling with
  like,        ///< love, enjoy, like, prefer, want
  leave_to,    ///< leave ... to me, let me, allow me
  except,      ///< except, but not, other than, apart from
  rest,        ///< the rest, the other tasks, everything else
  everything,  ///< everything, all tasks
  done,        ///< done, taken care of, handled, finished, covered
  unable,      ///< can not, unable, too busy, no time, not good at
  touch,       ///< touch, bother with, worry about, interfere with
  request,     ///< could you, can you, would you, please, i need you to
  // Command words the constructions cannot read: the command is refused, naming them.
  unsure,      ///< "scratch that", "or rather", "not both", "it must never happen that"
  thereafter,  ///< "from then on": read after a trigger ("if you go to c"), else refused
};

/// Calls `f` with each phrase of a '|'-separated list ("go to|head to|reach"), in order:
/// the word lists are written as such tables, many phrases a line.
template <class F>
void for_each_phrase(std::string_view list, F&& f) {
  std::size_t from = 0;
  while (from <= list.size()) {
    std::size_t to = list.find('|', from);
    if (to == std::string_view::npos) to = list.size();
    TANDEM_ASSERT(to > from);  // no empty phrase ("a||b", or a '|' at an end)
    f(list.substr(from, to - from));
    from = to + 1;
  }
}

/// One lexicon entry's meaning: a sequence of symbols (usually one) and a number.
struct LexMeaning {
  std::vector<Sym> syms;
  int value = 0;
};

/// The phrase table: first word -> (phrase words, meaning), longest phrases first.
struct Lexicon {
  struct Entry {
    std::vector<std::string> words;
    LexMeaning meaning;
  };
  std::unordered_map<std::string, std::vector<Entry>> by_first_word;
  /// Nouns that follow an article ("a visit", "a trip"): then "a" is not a proposition.
  std::unordered_map<std::string, bool> article_nouns;
  /// Every word of every phrase (and the article nouns): words that are never misspelt.
  std::set<std::string> known_words;
  /// The words a misspelt word may be read as: first words of phrases, of 4+ letters.
  std::vector<std::string> correctable;
  /// Features of phrases that keep their symbol but are read apart by a pass: the phrases
  /// of a route ("on the way", "en route to": a release of a prohibition), the words that
  /// name the place said before in a subordinate clause ("once you have been there"), and
  /// the forms of "do" that stand for the verb said before ("if you do").
  std::set<std::string> route_phrases;
  std::set<std::string> back_references;
  std::set<std::string> do_forms;
  /// The phrases that say a statement again of other places ("the same goes for c").
  std::set<std::string> same_as_before;

  /// Adds `phrase` (words separated by single spaces) standing for `syms` (and `value`).
  void add(std::string_view phrase, std::initializer_list<Sym> syms, int value = 0) {
    Entry e;
    std::size_t i = 0;
    while (i < phrase.size()) {
      std::size_t j = phrase.find(' ', i);
      if (j == std::string_view::npos) j = phrase.size();
      e.words.emplace_back(phrase.substr(i, j - i));
      i = j + 1;
    }
    e.meaning.syms.assign(syms.begin(), syms.end());
    e.meaning.value = value;
    by_first_word[e.words.front()].push_back(std::move(e));
  }
  /// Adds each phrase of `phrases` ('|'-separated: "go to|head to|reach"), standing for
  /// `syms` (and `value`), in order.
  void many(std::string_view phrases, std::initializer_list<Sym> syms, int value = 0) {
    for_each_phrase(phrases, [&](std::string_view p) { add(p, syms, value); });
  }
  /// Adds each phrase of `phrases` ('|'-separated), standing for `s`.
  void many(std::string_view phrases, Sym s) {
    for_each_phrase(phrases, [&](std::string_view p) { add(p, {s}); });
  }
};

/// The number a count word stands for, or -1 ("three" -> 3, "12" -> 12).
inline int number_word_value(std::string_view w) {
  static const std::unordered_map<std::string_view, int> words = {
      {"zero", 0},    {"one", 1},      {"two", 2},    {"three", 3},   {"four", 4},   {"five", 5},
      {"six", 6},     {"seven", 7},    {"eight", 8},  {"nine", 9},    {"ten", 10},   {"eleven", 11},
      {"twelve", 12}, {"twice", 2},    {"thrice", 3}, {"single", 1},  {"double", 2}, {"triple", 3},
      {"couple", 2},  {"a_couple", 2}, {"first", -1}, {"second", -1}, {"third", -1}};
  if (!w.empty() && w.size() <= 4 && w.find_first_not_of("0123456789") == std::string_view::npos)
    return std::stoi(std::string(w));
  auto it = words.find(w);
  return it == words.end() ? -1 : it->second;
}

}  // namespace tandem::nl::detail
