// SPDX-License-Identifier: MIT
#pragma once
/// \file The checks a chart parse of a command passes before it becomes a reading
/// (`nl/grammar/reader.hpp`): a skipped word must drop nothing the sentence says (a word of
/// order, a number, a task, place or object), the person's own part is said as one phrase,
/// a place said alone stands beside nothing unread; and `mark_again`, which reads "again"
/// after the parse.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/grammar/parse_walk.hpp>
#include <tandem/nl/grammar/reader_lex.hpp>
#include <tandem/nl/grammar/rules.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::reader_detail {

/// Words after which a skipped unknown word must be a name: "go to the garage".
inline bool opens_slot(const Lexed& lx, std::size_t word) {
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    if (lx.edges[e].to != word &&
        !(lx.edges[e].to + 1 == word && word >= 1 && lx.words[word - 1].text == "the"))
      continue;
    const auto t = static_cast<Term>(lx.edges[e].term);
    if (t == Term::to || t == Term::go || t == Term::go_back || t == Term::carry ||
        t == Term::drop || t == Term::enter || t == Term::avoid || t == Term::task_verb ||
        t == Term::pick || t == Term::avoiding || t == Term::general_verb || t == Term::and_ ||
        t == Term::do_)
      return true;
  }
  return false;
}

/// The person's own part is said as one phrase: "I will" right before what they do ("I will
/// need you to mop it" is no own part: the words between are the robots' task).
inline void check_own_part(const ParseTree& t) {
  if (t.rule >= 0) {
    const std::string_view name = command_rules()[static_cast<std::size_t>(t.rule)].name;
    if (name.substr(0, 3) == "own" && name != "own-comma" && name != "own-sentence" &&
        name != "own-and" && name != "own-but" && name.substr(0, 9) != "own-first" &&
        t.kids.size() >= 2 && t.kids[1].from != t.kids[0].to)
      throw Refusal{"the words between \"I\" and what is done are not read", t.kids[0].to};
  }
  for (const auto& k : t.kids) check_own_part(k);
}

/// A sentence end (". ; ? !") skipped between two parts of one construction ("then take the
/// rubbish out? And keep out of room 4" read as one group; "never go into the hall; ... Would
/// you water the plants" read as a prohibition of the watering): only clauses join across
/// one (and a quantifier and its number said again).
inline void check_sentence_ends(const ParseTree& t, const Lexed& lx) {
  if (t.rule < 0) return;
  const Nt lhs = command_rules()[static_cast<std::size_t>(t.rule)].lhs;
  // A quantifier's number may be said again after one ("every room, would you? All three").
  if (lhs != Nt::text && lhs != Nt::clauses && lhs != Nt::groups && lhs != Nt::quant)
    for (std::size_t i = 0; i + 1 < t.kids.size(); ++i)
      for (std::size_t w = t.kids[i].to; w < t.kids[i + 1].from; ++w) {
        const std::string& x = lx.words[w].text;
        if (x == "." || x == ";" || x == "?" || x == "!")
          throw Refusal{"a sentence ends inside one construction", w};
      }
  for (const auto& k : t.kids) check_sentence_ends(k, lx);
}

/// A place said alone ("then room 2", "then to the hall") beside a word the parse skipped
/// that is no filler ("it's been sitting on the patio", "the bedroom's a tip"): the place is
/// part of something the grammar does not read, not a visit.
inline void check_bare_places(const ParseTree& t, const Lexed& lx,
                              const std::vector<bool>& skipped) {
  if (t.rule >= 0) {
    const std::string_view name = command_rules()[static_cast<std::size_t>(t.rule)].name;
    if (name == "bare-place" || name == "to-place") {
      auto content = [&](std::size_t k) { return skipped[k] && lx.skip[k] > skip_filler; };
      auto filler = [&](std::size_t k) { return skipped[k] && lx.skip[k] <= skip_filler; };
      std::size_t before = t.from;
      while (before > 0 && filler(before - 1)) --before;
      std::size_t after = t.to;
      while (after < lx.words.size() && filler(after)) ++after;
      if (before > 0 && content(before - 1))
        throw Refusal{"an unread word before a place said alone", before - 1};
      if (after < lx.words.size() && content(after))
        throw Refusal{"an unread word after a place said alone", after};
    }
  }
  for (const auto& k : t.kids) check_bare_places(k, lx, skipped);
}

/// Whether a word of order ("after", "then", "once", "when", "before", "if") starts at `word`.
inline bool precedes_order(const Lexed& lx, std::size_t word) {
  for (const LexEdge& x : lx.edges) {
    if (x.from != word) continue;
    const auto t = static_cast<Term>(x.term);
    if (t == Term::after || t == Term::then || t == Term::once || t == Term::before ||
        t == Term::if_ || t == Term::whenever)
      return true;
  }
  return false;
}

/// A phrase that says how the tasks go together ("on the way", "until it is done", "before",
/// "in that order") whose words a parse skipped, every one: the phrase, unless a word is
/// also part of a phrase that carries nothing ("if you can"). A reading that drops such a
/// phrase means something else than the sentence, so it is refused instead.
inline std::optional<std::string> unread_marker(const Lexed& lx, std::size_t word,
                                                const std::vector<bool>& skipped) {
  std::optional<std::string> marker;
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    const LexEdge& x = lx.edges[e];
    if (x.from > word || word >= x.to) continue;
    bool all_skipped = true;
    for (std::size_t k = x.from; k < x.to; ++k) all_skipped = all_skipped && skipped[k];
    switch (static_cast<Term>(x.term)) {
      case Term::fine:
      case Term::ever:  // emphasis of a prohibition: "not at any point", "at any time"
        // A release or an emphasis said whole and skipped drops nothing; one read in part
        // ("you can go out there again" read as a visit, "before, during or after" read as
        // "afterwards") is neither.
        if (all_skipped) return std::nullopt;
        break;
      case Term::filler:
      case Term::but:  // a connective ("..., but on the way do not enter room 1")
        return std::nullopt;
      case Term::on_the_way:
      case Term::go_back:
      case Term::until_done:
      case Term::until:
      case Term::before:
      case Term::after:
      case Term::last:
      case Term::except:
      case Term::exception:
      case Term::whenever:
      case Term::if_:
      case Term::never:
      case Term::not_:
      case Term::avoid:
      case Term::avoiding:
      case Term::in_order:
      case Term::then:
      case Term::may:
      case Term::first:
      case Term::once:
      case Term::times:
      case Term::count_word:
      case Term::at_least:
      case Term::repeat:
      case Term::same:  // "likewise for room 4" with nothing before it to repeat
        if (!marker && all_skipped) marker = words_between(lx.words, x.from, x.to);
        break;
      case Term::at_most:
        // A bound no rule reads, dropped whole or in part ("just the once" read as "once").
        if (!marker) marker = words_between(lx.words, x.from, x.to);
        break;
      case Term::only:
        // "only" matters before a word of order ("only after", "only then", "only once").
        if (!marker && all_skipped && precedes_order(lx, x.to))
          marker = words_between(lx.words, x.from, x.to);
        break;
      default:
        break;
    }
  }
  return marker;
}

/// Whether the number word `word` is in a longer phrase of a pronoun skipped whole ("that
/// one": no count).
inline bool in_skipped_phrase(const Lexed& lx, std::size_t word, const std::vector<bool>& skipped) {
  for (const LexEdge& x : lx.edges) {
    if (x.term != static_cast<int>(Term::pronoun) || x.to - x.from < 2 || x.from > word ||
        word >= x.to)
      continue;
    bool all = true;
    for (std::size_t k = x.from; k < x.to; ++k) all = all && skipped[k];
    if (all) return true;
  }
  return false;
}

/// Whether `word` is in a phrase that carries nothing (`Term::filler`, of `least` words or
/// more) skipped whole.
inline bool in_skipped_filler(const Lexed& lx, std::size_t word, const std::vector<bool>& skipped,
                              std::size_t least = 1) {
  for (const LexEdge& x : lx.edges) {
    if (x.term != static_cast<int>(Term::filler) || x.from > word || word >= x.to ||
        x.to - x.from < least)
      continue;
    bool all = true;
    for (std::size_t k = x.from; k < x.to; ++k) all = all && skipped[k];
    if (all) return true;
  }
  return false;
}

/// Whether a place of the vocabulary where tasks are done is said at `word` ("the porch",
/// "room 2").
inline bool starts_place_of_tasks(const Lexed& lx, std::size_t word, const Vocabulary& v) {
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    const LexEdge& x = lx.edges[e];
    if (x.term != static_cast<int>(Term::place) ||
        !(x.from == word ||
          (x.from == word + 1 && word < lx.words.size() && lx.words[word].text == "the")))
      continue;
    for (const auto& entry : v.entries())
      if (entry.kind == EntryKind::task && entry.place == lx.values[e].text) return true;
  }
  return false;
}

/// "then do the dishes again", "vacuum it once more": the goal said last before "again" is
/// one said before, done once more (`Goal::returns`; the discourse pass `order_returns`
/// orders what is between, as for a return to a place). Read after the parse, not by a rule:
/// the word is common and a rule of it would widen every chart.
/// Returns whether it marked one. ("once more": "once" may be read as a count of one.)
inline bool mark_again(Meaning& m, const Lexed& lx, const std::vector<bool>& skipped) {
  bool marked = false;
  for (const LexEdge& x : lx.edges) {
    if (x.term != static_cast<int>(Term::again) || !skipped[x.to - 1]) continue;
    Goal* last = nullptr;
    for_each_goal(m, [&](Goal& g) {
      if (g.word < x.from && (last == nullptr || g.word > last->word)) last = &g;
    });
    if (last != nullptr) last->returns = last->again = marked = true;
  }
  return marked;
}

}  // namespace tandem::nl::grammar::reader_detail
