// SPDX-License-Identifier: MIT
#pragma once
/// \file The preference reader's lexer (preference_reader.hpp): the command lexer's edges
/// (the vocabulary's tasks and places, task verbs, numbers, lists) and the preference
/// lexicon's words and phrases as the preference grammar's terminals, with the cost of
/// skipping each word; and the values its edges carry and the rules build (tasks as said,
/// clauses).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/preference_lexicon.hpp>
#include <tandem/nl/grammar/reader.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::preference_detail {

/// Some tasks as said: named, a reference, a quantifier, or a place (an exception).
struct TaskItem {
  enum class Kind : std::uint8_t { named, reference, all, rest, place };
  Kind kind = Kind::named;
  std::vector<std::string> names;   ///< named: the tasks (several: an ambiguous phrase)
  bool ambiguous = false;           ///< named: one phrase that could be any of `names`
  bool quantified = false;          ///< named: every one of `names` ("all the mopping")
  std::vector<std::string> places;  ///< place: the places
  int count = -1;                   ///< reference: "those two": 2
  bool others = false;              ///< place: the places of the verb not named ("the other rooms")
  bool first = false;               ///< reference: "the first two": from the first named
  bool verbal = false;              ///< said as a verb phrase ("mop room 2")
  bool negated = false;             ///< reference: "neither": the clause turned round
  std::vector<std::string> verbs;   ///< reference: its verb ("mop it": the mopping of its place)
  std::size_t word = 0;
};

/// A clause's meaning: who does which tasks (no verdict: a topic).
struct Clause {
  std::optional<bool> robot;
  bool elliptic = false;    ///< the tasks are the ones just named
  bool contrast = false;    ///< after "but": may take tasks of the list before as an exception
  bool relative = false;    ///< after "which": about the tasks just named
  bool likewise = false;    ///< the clause before again at the places of `tasks` (one place item)
  bool subject_me = false;  ///< the person is its subject, said or elided
  bool elided = false;      ///< its subject is the clause's before ("... and do B myself")
  bool imperative = false;  ///< said to the robots without a subject ("do B")
  bool unwanted = false;    ///< after "rather than": what is not wanted, turned round
  bool correction = false;  ///< only a negation of tasks ("not the dishes"): may correct the
                            ///< clause before
  bool corrects = false;    ///< "room 2, I mean": its tasks replace the clause's before
  std::vector<std::pair<std::size_t, std::string>> verbs;  ///< a verb said for the tasks, by word
  std::vector<TaskItem> tasks;
  std::vector<TaskItem> except;
  std::size_t word = 0;
};

struct PValue {
  std::vector<TaskItem> items;
  std::vector<Clause> clauses;
  std::vector<std::string> verbs;   ///< task verb lemmas
  std::vector<std::string> places;  ///< place names
  std::vector<std::size_t> place_words;
  std::vector<int> numbers;
  std::string text;  ///< a terminal's lemma or name
  int count = -1;
  bool first = false;     ///< a reference's count is of the first tasks named
  bool contrast = false;  ///< a boundary of clauses that contrasts them ("but")
  bool object = false;    ///< the object form of a person ("me")
  bool verbal = false;
  bool choice = false;  ///< tasks joined by "or"
  std::size_t word = 0;
  std::optional<std::pair<std::string, std::size_t>> error;  ///< a refusal and its word
};

struct PLexed {
  std::vector<detail::Word> words;
  std::vector<LexEdge> edges;
  std::vector<PValue> values;
  std::vector<double> skip;
  std::vector<bool> unknown;
  std::vector<bool> task_verb;    ///< per word: a verb of the vocabulary's tasks starts here
  std::vector<bool> place;        ///< per word: a place of the vocabulary starts here
  std::vector<bool> task;         ///< per word: a task of the vocabulary starts here
  std::vector<bool> in_filler;    ///< per word: in a filler phrase
  std::vector<bool> number;       ///< per word: a number
  std::vector<bool> punctuation;  ///< per word: a comma or a sentence's end
  std::vector<bool> open;         ///< per word: a phrase that leaves who does it open starts here
  std::vector<bool> retract;      ///< per word: in words that take back what was said ("no, ...")
};

inline std::string where(const PLexed& lx, std::size_t word) {
  if (word >= lx.words.size()) return "at the end";
  return "\"" + lx.words[word].text + "\" (column " + std::to_string(lx.words[word].column) + ")";
}

/// Words that begin a task said as a verb phrase ("do the dishes", "take out the trash").
inline bool verb_first(std::string_view w) {
  static constexpr std::string_view verbs[] = {
      "do",   "take", "wash", "clean", "empty", "fold", "make", "give", "bring", "feed",   "water",
      "iron", "mow",  "cut",  "rake",  "sweep", "hose", "deal", "put",  "load",  "unload", "tidy"};
  return std::find(std::begin(verbs), std::end(verbs), w) != std::end(verbs);
}

/// The task of `vocabulary` whose thing `noun` names ("bins" of taking the trash out), or
/// empty. The vocabulary gives a phrase that a place's name spells to the place ("the bins"
/// is the place `bins`); a preference says who does a task, never a place, so there the
/// phrase is the task too.
inline std::string task_of_thing_noun(std::string_view noun, const Vocabulary& vocabulary) {
  for (const auto& thing : detail::household::task_things)
    for (auto n : detail::vocabulary::alternatives(thing.nouns))
      if (n == noun)
        for (const auto& e : vocabulary.entries())
          if (e.kind == EntryKind::task && e.place.empty() && e.thing == thing.lemma) return e.name;
  return {};
}

/// Phrases given as '|'-separated alternatives, each split into its words once, found by
/// their first word.
using PhrasesByFirst = std::unordered_map<std::string, std::vector<std::vector<std::string>>>;
inline PhrasesByFirst phrases_by_first(std::string_view alternatives) {
  PhrasesByFirst by_first;
  for (auto phrase : detail::vocabulary::alternatives(alternatives)) {
    auto words = reader_detail::phrase_words(phrase);
    if (!words.empty()) by_first[words.front()].push_back(std::move(words));
  }
  return by_first;
}

inline PLexed lex(std::string_view text, const Vocabulary& vocabulary) {
  // The command lexer never corrects a word of the preference lexicon ("bots" is no "both").
  // Its words as said: the preference grammar reads self-corrections itself ("T, I mean"),
  // so the command lexer's rewriting of them (`lex_command`) must not come first.
  const grammar::Lexed cx = reader_detail::lex_command_once(text, vocabulary);
  PLexed lx;
  lx.words = cx.words;
  const std::size_t n = lx.words.size();
  lx.skip.assign(n, pskip_unknown);
  lx.unknown = cx.unknown;
  lx.task_verb.assign(n, false);
  lx.place.assign(n, false);
  lx.task.assign(n, false);
  lx.number.assign(n, false);
  auto add = [&lx](std::size_t from, std::size_t to, PTerm t, PValue v) {
    v.word = from;
    lx.edges.push_back({from, to, static_cast<int>(t), 0.0});
    lx.values.push_back(std::move(v));
  };
  // The command lexer's edges: tasks (one edge per span, all the tasks its phrase may be),
  // places, task verbs, numbers, lists, quantifiers, exceptions.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::string>> task_spans;
  for (std::size_t e = 0; e < cx.edges.size(); ++e) {
    const auto& edge = cx.edges[e];
    const auto& value = cx.values[e];
    PValue v;
    v.text = value.text;
    switch (static_cast<Term>(edge.term)) {
      case Term::task: {
        auto& names = task_spans[{edge.from, edge.to}];
        if (std::find(names.begin(), names.end(), value.text) == names.end())
          names.push_back(value.text);
        break;
      }
      case Term::place: {
        lx.place[edge.from] = true;
        add(edge.from, edge.to, PTerm::place, v);
        if (std::any_of(vocabulary.entries().begin(), vocabulary.entries().end(),
                        [&value](const auto& x) {
                          return x.kind == EntryKind::task && x.place == value.text;
                        }))
          add(edge.from, edge.to, PTerm::task_place, v);
        const std::string task = task_of_thing_noun(lx.words[edge.to - 1].text, vocabulary);
        if (task.empty()) break;
        auto& names = task_spans[{edge.from, edge.to}];
        if (std::find(names.begin(), names.end(), task) == names.end()) names.push_back(task);
        break;
      }
      case Term::task_verb:
        lx.task_verb[edge.from] = true;
        v.verbal = lx.words[edge.from].text.size() < 4 ||
                   lx.words[edge.from].text.substr(lx.words[edge.from].text.size() - 3) != "ing";
        add(edge.from, edge.to, PTerm::task_verb, v);
        break;
      case Term::place_noun:
        add(edge.from, edge.to, PTerm::place_noun, v);
        break;
      case Term::place_plural:
        add(edge.from, edge.to, PTerm::place_plural, v);
        break;
      case Term::number:
        lx.number[edge.from] = true;
        v.count = value.number;
        add(edge.from, edge.to, PTerm::number, v);
        break;
      case Term::and_:
        add(edge.from, edge.to, PTerm::and_, v);
        break;
      case Term::or_:
        add(edge.from, edge.to, PTerm::or_, v);
        break;
      case Term::comma:
        add(edge.from, edge.to, PTerm::comma, v);
        break;
      case Term::stop:
        add(edge.from, edge.to, PTerm::stop, v);
        break;
      case Term::quantifier:
        if (value.text != "both") add(edge.from, edge.to, PTerm::quantifier, v);
        break;
      default:
        break;
    }
  }
  for (const auto& [span, names] : task_spans) {
    lx.task[span.first] = true;
    PValue v;
    v.text = names.front();
    v.verbal = verb_first(lx.words[span.first].text) || lx.task_verb[span.first];
    const std::string& first = lx.words[span.first].text;
    if (first.size() > 3 && first.substr(first.size() - 3) == "ing") v.verbal = false;
    TaskItem item;
    item.names = names;
    item.ambiguous = names.size() > 1;
    item.verbal = v.verbal;
    item.word = span.first;
    v.items.push_back(std::move(item));
    add(span.first, span.second, PTerm::task, std::move(v));
  }
  // The preference lexicon's words and phrases.
  static const auto index = [] {
    std::map<std::string, std::vector<std::pair<std::vector<std::string>, const PreferenceWord*>>>
        by_first;
    for (const auto& w : preference_words) {
      auto words = reader_detail::phrase_words(w.phrase);
      by_first[words.front()].emplace_back(std::move(words), &w);
    }
    return by_first;
  }();
  auto matches = [&lx, n](const std::vector<std::string>& ws, std::size_t i) {
    if (i + ws.size() > n) return false;
    for (std::size_t k = 0; k < ws.size(); ++k)
      if (lx.words[i + k].text != ws[k]) return false;
    return true;
  };
  std::vector<double> word_cost(n, -1);
  std::vector<std::pair<std::size_t, std::size_t>> corrections;
  auto cost_of = [](PTerm t) {
    switch (t) {
      case PTerm::me:
      case PTerm::you:
      case PTerm::nobody:
      case PTerm::mine:
      case PTerm::yours:
        return pskip_person;
      case PTerm::neg:
      case PTerm::neither:
        return pskip_negation;
      case PTerm::myself:
        return 1.0;
      case PTerm::request:
      case PTerm::for_me:
      case PTerm::through:
      case PTerm::particle:
      case PTerm::of:
      case PTerm::be:
      case PTerm::do_:
        return pskip_filler;
      default:
        return pskip_known;
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    auto it = index.find(lx.words[i].text);
    if (it == index.end()) continue;
    for (const auto& [ws, w] : it->second) {
      if (!matches(ws, i)) continue;
      PValue v;
      v.text = std::string(w->phrase);
      v.count = w->count;
      v.first = w->first;
      v.contrast = w->contrast;
      v.object = w->object;
      add(i, i + ws.size(), w->term, std::move(v));
      for (std::size_t k = i; k < i + ws.size(); ++k) {
        lx.unknown[k] = false;
        if (ws.size() == 1) word_cost[k] = std::max(word_cost[k], cost_of(w->term));
      }
      // A correction said as a phrase ("I mean") is skipped as filler where it corrects
      // nothing ("I mean, could you ...").
      if (w->term == PTerm::correction && ws.size() > 1) corrections.emplace_back(i, i + ws.size());
    }
  }
  std::vector<bool> in_correction(n, false);
  for (const auto& [from, to] : corrections)
    for (std::size_t k = from; k < to; ++k) {
      word_cost[k] = pskip_filler;
      in_correction[k] = true;
    }
  // Phrases that leave who does a task open ("someone should").
  static const PhrasesByFirst open_index = phrases_by_first(preference_open_phrases);
  lx.open.assign(n, false);
  for (std::size_t i = 0; i < n; ++i)
    if (const auto it = open_index.find(lx.words[i].text); it != open_index.end())
      for (const auto& ws : it->second) lx.open[i] = lx.open[i] || matches(ws, i);
  // The person taking back what they said: a correction, or "no" said alone ("- no, I'll").
  static const PhrasesByFirst retract_index = phrases_by_first(preference_retractions);
  lx.retract.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& w = lx.words[i].text;
    const bool alone = i + 1 == n || (lx.words[i + 1].text.size() == 1 &&
                                      std::string_view(",.;:!?-").find(lx.words[i + 1].text[0]) !=
                                          std::string_view::npos);
    if ((w == "no" || w == "nope" || w == "nah") && alone) lx.retract[i] = true;
    if (const auto it = retract_index.find(w); it != retract_index.end())
      for (const auto& ws : it->second)
        if (matches(ws, i))
          for (std::size_t k = i; k < i + ws.size(); ++k) lx.retract[k] = true;
  }
  // Filler phrases ("no worries", "if you would not mind") and words: a phrase's words are
  // read as nothing else.
  std::vector<bool>& in_filler = lx.in_filler;
  in_filler.assign(n, false);
  // (The phrases split into words once, by their first word.)
  static const PhrasesByFirst filler_index = phrases_by_first(preference_filler_phrases);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = filler_index.find(lx.words[i].text);
    if (it == filler_index.end()) continue;
    for (const auto& ws : it->second)
      if (matches(ws, i))
        for (std::size_t k = i; k < i + ws.size(); ++k) {
          word_cost[k] = pskip_filler;
          lx.unknown[k] = false;
          in_filler[k] = true;
        }
  }
  // The person named as the one a favour is for ("mop room 1 for me") is no subject: the
  // "me" of a "for me" is read as part of it only; nor is the object of a verb no lexicon
  // knows ("my back is killing me").
  std::vector<bool> not_subject(n, false);
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    const LexEdge& x = lx.edges[e];
    const bool object = lx.values[e].object && x.from > 0 && lx.unknown[x.from - 1];
    if (x.term == static_cast<int>(PTerm::for_me) || object)
      for (std::size_t k = x.from; k < x.to; ++k) not_subject[k] = true;
  }
  {
    std::vector<LexEdge> edges;
    std::vector<PValue> values;
    for (std::size_t e = 0; e < lx.edges.size(); ++e) {
      bool inside = true, for_me = true, correcting = true;
      for (std::size_t k = lx.edges[e].from; k < lx.edges[e].to; ++k) {
        inside = inside && in_filler[k];
        for_me = for_me && not_subject[k];
        correcting = correcting && in_correction[k];
      }
      // (The words of "I mean" are read as nothing else.)
      if (correcting && lx.edges[e].term != static_cast<int>(PTerm::correction)) continue;
      if (inside || (for_me && lx.edges[e].term == static_cast<int>(PTerm::me))) continue;
      edges.push_back(lx.edges[e]);
      values.push_back(std::move(lx.values[e]));
    }
    lx.edges = std::move(edges);
    lx.values = std::move(values);
  }
  static const auto fillers = [] {
    std::unordered_set<std::string> out;
    for (auto f : detail::vocabulary::alternatives(preference_fillers)) out.emplace(f);
    return out;
  }();
  lx.punctuation.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& w = lx.words[i].text;
    lx.punctuation[i] =
        w.size() == 1 && std::string_view(",.;:!?-").find(w[0]) != std::string_view::npos;
    const bool filler = fillers.count(w) != 0;
    if (w.size() == 1 && std::string_view(",.;:!?-").find(w[0]) != std::string_view::npos)
      lx.skip[i] = std::string_view(".;!?").find(w[0]) != std::string_view::npos
                       ? pskip_stop
                       : pskip_punctuation;
    else if (word_cost[i] >= 0 && !(filler && word_cost[i] == pskip_known))
      lx.skip[i] = word_cost[i];
    else if (filler)
      lx.skip[i] = pskip_filler;
    else if (!lx.unknown[i])
      lx.skip[i] = pskip_known;
    if (filler) lx.unknown[i] = false;
  }
  // The punctuation that ends the text is skipped by every parse alike (no rule reads it and
  // no clause runs over it): at a sentence end's cost it would only put every parse further
  // above the least cost the chart's limits start from, and cost it a round.
  for (std::size_t i = n; i-- > 0 && lx.punctuation[i];) lx.skip[i] = pskip_punctuation;
  // A person said without a verb ends its clause ("Trash: me. Plants: you."): the word of
  // the person or the robots that only filler follows up to punctuation or the end (the
  // "I" of "the dishes, I'm out" begins a clause of its own).
  for (std::size_t e = 0, edges = lx.edges.size(); e < edges; ++e) {
    const LexEdge x = lx.edges[e];
    const bool me = x.term == static_cast<int>(PTerm::me);
    if (!me && x.term != static_cast<int>(PTerm::you)) continue;
    std::size_t k = x.to;
    while (k < n && lx.skip[k] <= pskip_filler && !lx.punctuation[k]) ++k;
    if (k < n && !lx.punctuation[k]) continue;
    PValue v = lx.values[e];
    add(x.from, x.to, me ? PTerm::me_end : PTerm::you_end, std::move(v));
  }
  return lx;
}

}  // namespace tandem::nl::grammar::preference_detail
