// SPDX-License-Identifier: MIT
#pragma once
/// \file The walk from a command to its formula: words, lexical edges (the vocabulary's
/// phrases and the lexicon's words), the chart parse, the rules' meanings, the discourse
/// passes, the formula.
///
/// `read_command(text, vocabulary)` returns the cheapest reading and, when the next
/// cheapest parse means something else, that one too; each reading carries its
/// derivation (which rule read which words) for explanations.
///
/// The steps, in the order read: `lex_command` (`reader_lex.hpp`) makes the words and their
/// edges; `parse_chart` (`chart.hpp`) parses them with the rule table (`rules.hpp`); each
/// parse passes the checks of `reader_checks.hpp`; its meaning is built by the rules'
/// actions (`actions.hpp`, `actions_order.hpp`), resolved by the discourse passes
/// (`discourse.hpp`) and made a formula (`meaning.hpp`).

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/discourse.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/grammar/parse_walk.hpp>
#include <tandem/nl/grammar/reader_checks.hpp>
#include <tandem/nl/grammar/reader_lex.hpp>
#include <tandem/nl/grammar/reader_remarks.hpp>
#include <tandem/nl/grammar/rules.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

/// One step of a derivation: a rule and the words it read (1-based columns of the text).
struct RuleUse {
  std::string_view rule;
  std::size_t first_word = 0, last_word = 0;  ///< word indices, inclusive
  std::size_t column = 0;                     ///< column of the first word
  std::string words;                          ///< the words it spans
};

/// One reading of a command.
struct Reading {
  ltl::Formula formula;
  Meaning meaning;                   ///< after the discourse passes
  std::vector<RuleUse> derivation;   ///< the rules, outermost first
  std::vector<std::string> skipped;  ///< words read as filler
  /// The skipped words that are no filler, neither as a word ("please") nor as part of a
  /// phrase that carries nothing ("I'd be grateful if you could").
  std::vector<std::string> unread;
  bool said_again = false;  ///< a goal said "again" (`mark_again`)
  double cost = 0;
  bool names_task_or_object = false;  ///< a goal is a task or an object of the vocabulary
  /// The person's own part, set aside ("I will clean them myself": the tasks of the places
  /// "them" names); the formula does not say who does what (a preference does).
  std::vector<std::string> persons_part;
};

/// The cheapest reading, and the next one when it means something else.
struct CommandReadings {
  Reading best;
  std::optional<Reading> other;
};

/// A refusal about the sentence itself ("and" and "or" mixed, a wrong number of rooms): no
/// other reader should guess at it.
class FirmRefusal : public TranslationError {
  using TranslationError::TranslationError;
};

/// Reads `text` as a command over `vocabulary`; throws `TranslationError` (naming the word
/// and its column; a `FirmRefusal` when the sentence itself is at fault) when no reading is
/// found.
CommandReadings read_command(std::string_view text, const Vocabulary& vocabulary);

/// The same, from the words and edges `lex_command(text, vocabulary)` made (a caller that
/// keeps them lexes once).
CommandReadings read_command(const Lexed& lx, std::string_view text, const Vocabulary& vocabulary);

// Implementation

namespace reader_detail {

/// The meaning a parse tree builds (the rules' actions, bottom up).
inline Value evaluate(const ParseTree& t, const Lexed& lx, const ActionContext& cx) {
  if (t.rule < 0) return lx.values[static_cast<std::size_t>(t.edge)];
  std::vector<Value> kids;
  kids.reserve(t.kids.size());
  for (const auto& k : t.kids) kids.push_back(evaluate(k, lx, cx));
  return command_rules()[static_cast<std::size_t>(t.rule)].action(kids, cx);
}

inline void derivation(const ParseTree& t, const Lexed& lx, std::vector<RuleUse>& out) {
  // The rule table lives as long as the program: the names are views into it.
  const auto name_of = [](std::size_t k) -> std::string_view { return command_rules()[k].name; };
  derivation_walk(t, lx.words, name_of, out);
}

/// "or" said beside another part of the command ("vacuum room 1 or room 2 and mop room 3",
/// "take the cup to the kitchen or the hall", "do the dishes and the laundry or the trash"):
/// which parts go together is not said. A choice stands alone, of goals, or as what is kept
/// out of or what sets off a reaction ("never enter room 1 or room 2").
inline void check_choice(const Meaning& m, const Lexed& lx, bool alone, bool firm) {
  const Compound* c = m.compound();
  if (c == nullptr) return;
  // What is kept out of, and until when: "or" there forbids each ("never go to b before a or
  // to c before b").
  if (c->shape == Shape::avoid || c->shape == Shape::avoid_until) return;
  if (c->shape == Shape::any) {
    bool goals = true, prohibitions = true;
    for (const auto& p : c->parts) {
      goals = goals && p.goal() != nullptr;
      prohibitions = prohibitions && (p.is(Shape::avoid) || p.is(Shape::avoid_until));
    }
    if (prohibitions) return;
    if (!alone || !goals) {
      std::size_t word = 0;
      for_each_goal(m, [&word](const Goal& g) { word = word == 0 ? g.word : word; });
      while (word < lx.words.size() && lx.words[word].text != "or") ++word;
      throw Refusal{"\"or\" beside another part of the command: say which go together", word, firm};
    }
    return;
  }
  for (std::size_t i = 0; i < c->parts.size(); ++i) {
    const bool chosen = i == 0 && (c->shape == Shape::reaction || c->shape == Shape::own);
    if (chosen && c->parts[i].is(Shape::any)) continue;
    check_choice(c->parts[i], lx, false, firm);
  }
}

/// "Don't vacuum room 1 and mop room 2": the "not" may cover both tasks or the first alone.
/// A task kept from being done, joined by "and" to a task to do, is refused (a place kept out
/// of beside a task, "never enter the hall and mop room 2", is read as said).
inline void check_negation_scope(const Meaning& m, const Lexed& lx, const Vocabulary& v) {
  const Compound* c = m.compound();
  if (c == nullptr) return;
  if (c->shape == Shape::all)
    for (std::size_t i = 0; i + 1 < c->parts.size(); ++i) {
      const Meaning& a = c->parts[i];
      const Goal* kept = a.is(Shape::avoid) ? a.compound()->parts[0].goal() : nullptr;
      const Goal* next = c->parts[i + 1].goal();
      const VocabularyEntry* ek = kept != nullptr ? v.find(kept->name) : nullptr;
      const VocabularyEntry* en = next != nullptr ? v.find(next->name) : nullptr;
      if (ek == nullptr || en == nullptr || ek->kind != EntryKind::task ||
          en->kind != EntryKind::task || next->word <= kept->word)
        continue;
      std::size_t word = kept->word;
      while (word < next->word && lx.words[word].text != "and") ++word;
      if (word < next->word)
        throw Refusal{
            "the \"not\" before it may cover the task after \"and\" too: say \"don't "
            "do A, but do B\"",
            word, true};
    }
  for (const auto& p : c->parts) check_negation_scope(p, lx, v);
}

/// A pronoun said before anything it could name ("Water them after mopping room 2", "take it
/// to the kitchen" alone): a reference with nothing before it.
inline void check_references_back(const Meaning& m) {
  std::size_t first_named = static_cast<std::size_t>(-1);
  for_each_goal(m, [&first_named](const Goal& g) {
    if (g.ref != Reference::pronoun || !g.at.empty()) first_named = std::min(first_named, g.word);
  });
  for_each_goal(m, [first_named](const Goal& g) {
    if (g.ref == Reference::pronoun && g.at.empty() && !g.binder && g.word < first_named)
      throw Refusal{"\"" + g.name + "\" names nothing said before it", g.word, true};
  });
}

inline std::string where(const Lexed& lx, std::size_t word) {
  if (word >= lx.words.size()) return "at the end";
  return "\"" + lx.words[word].text + "\" (column " + std::to_string(lx.words[word].column) + ")";
}

}  // namespace reader_detail

inline CommandReadings read_command(std::string_view text, const Vocabulary& vocabulary) {
  return read_command(lex_command(text, vocabulary), text, vocabulary);
}

inline CommandReadings read_command(const Lexed& lx, std::string_view text,
                                    const Vocabulary& vocabulary) {
  using namespace reader_detail;
  const std::string whole(text);
  if (lx.words.size() > 150)
    throw TranslationError(whole, "the command is too long for the grammar (" +
                                      std::to_string(lx.words.size()) + " words; at most 150)");
  if (auto r = unsaid_bound(lx)) throw FirmRefusal(whole, where(lx, r->word) + ": " + r->message);
  if (auto r = follows_nothing(lx))
    throw FirmRefusal(whole, where(lx, r->word) + ": " + r->message);
  const std::vector<RemarkSpan> remarks = remark_spans(lx);
  std::vector<ParseTree> trees;
  try {
    trees = parse_chart(command_chart_rules(), static_cast<int>(Term::count_),
                        static_cast<int>(Nt::text), lx.edges, lx.skip, 6);
  } catch (const ChartBudgetExceeded& e) {
    throw TranslationError(whole, e.what());
  }
  const ActionContext cx{vocabulary};
  std::vector<Reading> readings;
  std::optional<Refusal> first_refusal;
  for (const auto& t : trees) {
    std::vector<std::size_t> skips;
    skipped_walk(t, skips);
    std::optional<std::size_t> dropped_thing;
    try {
      check_own_part(t);
      check_sentence_ends(t, lx);
      std::vector<bool> is_skipped(lx.words.size(), false);
      for (std::size_t s : skips) is_skipped[s] = true;
      for (std::size_t s : skips) {
        // "likewise for room 4", "do the same for room 2" read as a visit: the repetition
        // dropped (a refusal about the sentence: no other reader guesses at it either).
        for (const LexEdge& x : lx.edges)
          if (x.term == static_cast<int>(Term::same) && x.from <= s && s < x.to &&
              std::all_of(is_skipped.begin() + static_cast<std::ptrdiff_t>(x.from),
                          is_skipped.begin() + static_cast<std::ptrdiff_t>(x.to),
                          [](bool b) { return b; }))
            throw Refusal{
                "\"" + words_between(lx.words, x.from, x.to) + "\" repeats nothing said before it",
                x.from, true};
        if (const auto marker = unread_marker(lx, s, is_skipped))
          throw Refusal{"\"" + *marker + "\" is read by no construction here", s};
        if (lx.unknown[s] && opens_slot(lx, s))
          throw Refusal{"it is no place, task or object of the vocabulary", s};
        // A misspelt word right before a place of tasks ("swep the porch") may be the verb of
        // a task there: reading the place as a visit would guess, and so would another reader.
        if (lx.unknown[s] && !is_real_word(lx.words[s].text) &&
            starts_place_of_tasks(lx, s + 1, vocabulary))
          throw Refusal{"an unknown word before a place of tasks (a misspelt verb?)", s, true};
        // A word of a phrase that carries nothing, skipped whole ("make sure", "if that
        // makes sense"), drops nothing.
        if (in_skipped_filler(lx, s, is_skipped)) continue;
        // "bring it back to desk A": the thing carried, dropped (checked below).
        if (s > 0 && (lx.words[s].text == "it" || lx.words[s].text == "them"))
          for (const LexEdge& x : lx.edges) {
            const auto term = static_cast<Term>(x.term);
            if (x.to == s && (term == Term::carry || term == Term::pick || term == Term::drop))
              dropped_thing = s;
          }
        for (std::size_t e = 0; e < lx.edges.size(); ++e) {
          const auto term = static_cast<Term>(lx.edges[e].term);
          if (lx.edges[e].from == s && term == Term::number &&
              !in_skipped_phrase(lx, s, is_skipped))
            throw Refusal{"the number is not read by any construction", s};
          // A task, place, object or task verb left unread: the reading would drop it.
          if (lx.edges[e].from <= s && s < lx.edges[e].to &&
              (term == Term::task || term == Term::place || term == Term::object ||
               term == Term::task_verb || term == Term::general_verb || term == Term::myself))
            throw Refusal{"no construction reads it here", s};
        }
      }
      check_bare_places(t, lx, is_skipped);
      Value v = evaluate(t, lx, cx);
      if (!v.has_meaning) continue;
      if (dropped_thing) {
        bool object = false;
        for_each_goal(v.meaning,
                      [&object](const Goal& g) { object = object || g.kind == EntryKind::object; });
        if (!object)
          throw Refusal{"\"" + lx.words[*dropped_thing].text + "\" is read by no construction here",
                        *dropped_thing};
      }
      // Firm in a household vocabulary (tasks or objects): no other reader guesses at it.
      check_choice(
          v.meaning, lx, true,
          std::any_of(vocabulary.entries().begin(), vocabulary.entries().end(),
                      [](const VocabularyEntry& e) { return e.kind != EntryKind::place; }));
      check_references_back(v.meaning);
      check_negation_scope(v.meaning, lx, vocabulary);
      for (const auto& span : remarks)
        for_each_goal(v.meaning, [&span](const Goal& g) {
          if (span.from <= g.word && g.word < span.to) throw Refusal{span.message, span.from, true};
        });
      const bool again = mark_again(v.meaning, lx, is_skipped);
      Reading r;
      r.said_again = again;
      r.persons_part = resolve_discourse(v.meaning, vocabulary);
      r.formula = to_formula(v.meaning);
      r.meaning = std::move(v.meaning);
      derivation(t, lx, r.derivation);
      for (std::size_t s : skips) {
        r.skipped.push_back(lx.words[s].text);
        if (!is_filler(lx.words[s].text) && !in_skipped_filler(lx, s, is_skipped, 3))
          r.unread.push_back(lx.words[s].text);
      }
      r.cost = t.cost;
      for (const auto& name : r.persons_part) {
        const VocabularyEntry* e = vocabulary.find(name);
        r.names_task_or_object =
            r.names_task_or_object || (e != nullptr && e->kind != EntryKind::place);
      }
      for_each_goal(r.meaning, [&](const Goal& g) {
        const VocabularyEntry* e = vocabulary.find(g.name);
        r.names_task_or_object =
            r.names_task_or_object || (e != nullptr && e->kind != EntryKind::place);
      });
      bool seen = false;
      for (const auto& o : readings) seen = seen || o.formula == r.formula;
      if (!seen) readings.push_back(std::move(r));
      if (readings.size() == 2) break;
    } catch (const Refusal& r) {
      // A refusal about the sentence itself wins over one about a parse of it.
      if (!first_refusal || (r.firm && !first_refusal->firm)) first_refusal = r;
    }
  }
  if (readings.empty()) {
    // A misspelling of two words or more: the refusal names them.
    for (const auto& [word, near] : lx.ambiguous) {
      std::string words;
      for (std::size_t i = 0; i < near.size(); ++i)
        words += std::string(i == 0                 ? ""
                             : i + 1 == near.size() ? " or "
                                                    : ", ") +
                 "\"" + near[i] + "\"";
      const std::string message =
          where(lx, word) + " is one edit from " + words + ": which one is meant?";
      // A refusal about the sentence itself stays one (no other reader guesses at it).
      if (first_refusal && first_refusal->firm) throw FirmRefusal(whole, message);
      throw TranslationError(whole, message);
    }
    if (first_refusal && first_refusal->firm)
      throw FirmRefusal(whole, where(lx, first_refusal->word) + ": " + first_refusal->message);
    if (first_refusal)
      throw TranslationError(whole, where(lx, first_refusal->word) + ": " + first_refusal->message);
    // A place noun and a number that name no place: "room 7".
    for (const auto& e : lx.edges)
      if (e.term == static_cast<int>(Term::place_noun) && e.to < lx.words.size())
        for (const auto& x : lx.edges)
          if (x.from == e.to && x.term == static_cast<int>(Term::number))
            throw TranslationError(whole, where(lx, x.from) + ": \"" + lx.words[e.from].text + " " +
                                              lx.words[x.from].text +
                                              "\" is no place of the vocabulary");
    for (std::size_t i = 0; i < lx.words.size(); ++i)
      if (lx.unknown[i])
        throw TranslationError(whole, where(lx, i) +
                                          " is no word of the grammar nor a place, task or "
                                          "object of the vocabulary");
    throw TranslationError(whole, "no command could be read from these words");
  }
  CommandReadings out;
  out.best = std::move(readings.front());
  if (readings.size() > 1) out.other = std::move(readings[1]);
  return out;
}

}  // namespace tandem::nl::grammar
