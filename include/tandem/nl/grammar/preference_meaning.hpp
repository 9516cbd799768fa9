// SPDX-License-Identifier: MIT
#pragma once
/// \file The meanings of the preference grammar's rules (preference_reader.hpp): a parse
/// tree, bottom up, to its clauses (who does which tasks, as said), or the reason the parse
/// means nothing (a verb and a place that make no task of the vocabulary, a reference in a
/// list, a clause over the end of a sentence, ...).

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/preference_lexer.hpp>
#include <tandem/nl/grammar/preference_lexicon.hpp>
#include <tandem/nl/grammar/preference_rules.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::preference_detail {

/// The tasks of `verb` at `place` (none: empty).
inline std::string task_at(const Vocabulary& vocabulary, const std::string& verb,
                           const std::string& place) {
  for (const auto& e : vocabulary.entries())
    if (e.kind == EntryKind::task && e.verb == verb && e.place == place) return e.name;
  return {};
}

/// The tasks of the vocabulary done with `verb` ("mop": every mopping), in its order.
inline std::vector<std::string> tasks_of_verb(const Vocabulary& vocabulary,
                                              const std::string& verb) {
  std::vector<std::string> out;
  for (const auto& e : vocabulary.entries())
    if (e.kind == EntryKind::task && e.verb == verb) out.push_back(e.name);
  return out;
}

/// The places of a plural place noun and its numbers ("rooms 1 and 2": room1, room2).
inline std::vector<std::string> rooms_of(const PValue& noun, const PValue& numbers) {
  std::vector<int> ns = numbers.numbers;
  if (ns.empty()) ns.push_back(numbers.count);
  std::vector<std::string> out;
  for (int k : ns) out.push_back(noun.text + std::to_string(k));
  return out;
}

/// An item of `kind` said at `word` (the fields its rule sets are filled in after).
inline TaskItem item_of(TaskItem::Kind kind, std::size_t word) {
  TaskItem i;
  i.kind = kind;
  i.word = word;
  return i;
}

/// The places a value names: its list ("rooms 1 and 2"), or the one place it is.
inline std::vector<std::string> places_of(const PValue& v) {
  return v.places.empty() ? std::vector<std::string>{v.text} : v.places;
}

/// Whether the parse `t` reads a word as `term`.
inline bool has_term(const ParseTree& t, const PLexed& lx, PTerm term) {
  if (t.rule < 0) return lx.edges[static_cast<std::size_t>(t.edge)].term == static_cast<int>(term);
  return std::any_of(t.kids.begin(), t.kids.end(),
                     [&](const ParseTree& k) { return has_term(k, lx, term); });
}

/// Whether the word before `word`, past filler, ends a word of the person or the robots.
inline bool follows_person(const PLexed& lx, std::size_t word) {
  std::size_t end = word;
  while (end > 0 && lx.skip[end - 1] <= pskip_filler && !lx.punctuation[end - 1]) --end;
  for (const auto& e : lx.edges)
    if (e.to == end &&
        (e.term == static_cast<int>(PTerm::me) || e.term == static_cast<int>(PTerm::you) ||
         e.term == static_cast<int>(PTerm::nobody)))
      return true;
  return false;
}

inline PValue evaluate(const ParseTree& t, const PLexed& lx, const Vocabulary& vocabulary) {
  if (t.rule < 0) return lx.values[static_cast<std::size_t>(t.edge)];
  std::vector<PValue> kids;
  kids.reserve(t.kids.size());
  for (const auto& k : t.kids) {
    kids.push_back(evaluate(k, lx, vocabulary));
    if (kids.back().error) return kids.back();
  }
  const PreferenceRule& rule = preference_rules()[static_cast<std::size_t>(t.rule)];
  PValue out;
  out.word = t.from;
  auto fail = [&out](std::string why, std::size_t word) {
    out.error = std::make_pair(std::move(why), word);
    return out;
  };
  // A task is said in words side by side: none of its words is past a comma or a stop, nor
  // past a word that says something else ("mop room 3 for me except the mopping" is no one
  // task of "mop room 3" and "mopping"); so is a vocative ("<clause>, robots").
  if (rule.lhs == PNt::item || rule.action == PAction::vocative ||
      rule.action == PAction::clause_correction)
    for (std::size_t s : t.skipped) {
      if (lx.punctuation[s] && rule.action != PAction::clause_correction)
        return fail("a task said over a comma", s);
      if ((lx.skip[s] > pskip_filler && !lx.unknown[s]) || lx.retract[s])
        return fail("a task said over a word that says something else", s);
    }
  // Nor is a list of places or numbers ("rooms one to three, and you can have four" is no
  // list of four rooms).
  if (rule.lhs == PNt::places || rule.lhs == PNt::numbers)
    for (std::size_t s : t.skipped)
      if (!lx.punctuation[s] && ((lx.skip[s] > pskip_filler && !lx.unknown[s]) || lx.retract[s]))
        return fail("a list said over a word that says something else", s);
  auto of_term = [&](PTerm term) -> PValue* {
    for (std::size_t k = 0; k < kids.size(); ++k)
      if (t.kids[k].rule < 0 &&
          lx.edges[static_cast<std::size_t>(t.kids[k].edge)].term == static_cast<int>(term))
        return &kids[k];
    return nullptr;
  };
  switch (rule.action) {
    case PAction::pass:
      return kids.front();
    case PAction::text_first:
      out.clauses = kids.front().clauses;
      if (!out.clauses.empty() && out.clauses.front().elided)
        return fail("a clause without its subject", t.from);
      return out;
    case PAction::pass_last:
      return kids.back();
    case PAction::text_next:
      // "..., but leave the dishes to me": the clause after a contrast may except tasks of
      // the list before it (preference_reader.hpp's resolve).
      if (kids.size() == 3 && !kids.back().clauses.empty()) {
        kids.back().clauses.front().contrast = kids[1].contrast;
        // "I'd prefer to do it myself rather than have a robot do it"
        kids.back().clauses.front().unwanted = has_term(t.kids[1], lx, PTerm::rather);
        kids.back().clauses.front().relative = has_term(t.kids[1], lx, PTerm::which);
      }
      // "I'll leave A to you and do B myself": after "and", a clause of the person's says
      // its subject for the next; there a clause without one is the person's, not an
      // imperative, and nowhere else is a clause without its subject.
      if (!kids.back().clauses.empty() && !kids.front().clauses.empty()) {
        const Clause& next = kids.back().clauses.front();
        const bool shared = kids.size() == 3 && has_term(t.kids[1], lx, PTerm::and_) &&
                            kids.front().clauses.back().subject_me;
        if (next.elided && !shared) return fail("a clause without its subject", t.kids.back().from);
        if (next.imperative && shared)
          return fail("an imperative where the person's subject goes on", t.kids.back().from);
      }
      out.clauses = kids.front().clauses;
      out.clauses.insert(out.clauses.end(), kids.back().clauses.begin(), kids.back().clauses.end());
      return out;
    case PAction::tasks_more:
      // A reference or a quantifier is never one of a list ("hoovering the bedroom, that's
      // yours" is a task and then a clause about it).
      for (const auto* side : {&kids.front(), &kids.back()})
        for (const auto& i : side->items)
          if (i.kind != TaskItem::Kind::named) return fail("a reference in a list", i.word);
      out.items = kids.front().items;
      out.items.insert(out.items.end(), kids.back().items.begin(), kids.back().items.end());
      out.choice = kids.front().choice || kids.back().choice || has_term(t, lx, PTerm::or_);
      return out;
    case PAction::item_task:
      return kids.front();
    case PAction::item_ref:
    case PAction::item_neither:
      // "those two": a count; "neither": the clause turned round.
      out.items.push_back(item_of(TaskItem::Kind::reference, t.from));
      out.items.back().count = rule.action == PAction::item_ref ? kids.front().count : -1;
      out.items.back().first = rule.action == PAction::item_ref && kids.front().first;
      out.items.back().negated = rule.action == PAction::item_neither;
      return out;
    case PAction::item_all:
    case PAction::item_rest:
      out.items.push_back(item_of(
          rule.action == PAction::item_all ? TaskItem::Kind::all : TaskItem::Kind::rest, t.from));
      return out;
    case PAction::item_quant: {
      TaskItem i;
      i.word = t.from;
      i.quantified = true;
      const PValue& what = kids.back();
      i.names =
          what.items.empty() ? tasks_of_verb(vocabulary, what.text) : what.items.front().names;
      if (i.names.empty())
        return fail("no task of the vocabulary is " + what.text + "ing", t.kids.back().from);
      out.items.push_back(i);
      return out;
    }
    case PAction::item_verbal: {
      const PValue& verbs = kids.front();
      const PValue& places = kids.back();
      std::vector<std::string> vs =
          verbs.verbs.empty() ? std::vector<std::string>{verbs.text} : verbs.verbs;
      TaskItem i;
      i.word = t.from;
      i.verbal = verbs.verbal;
      std::vector<std::string> ps = places.places;
      std::vector<std::size_t> pw = places.place_words;
      if (ps.empty()) {
        ps.push_back(places.text);
        pw.push_back(places.word);
      }
      for (std::size_t p = 0; p < ps.size(); ++p)
        for (const auto& v : vs) {
          const std::string task = task_at(vocabulary, v, ps[p]);
          if (task.empty())
            return fail("no task of the vocabulary is to " + v + " " + ps[p], pw[p]);
          i.names.push_back(task);
        }
      out.items.push_back(i);
      out.choice = places.choice;
      return out;
    }
    case PAction::item_verb_ref: {
      TaskItem i = item_of(TaskItem::Kind::reference, t.kids.back().from);
      i.count = kids.back().count;
      i.verbs.push_back(kids.front().text);
      i.verbal = kids.front().verbal;
      out.items.push_back(std::move(i));
      return out;
    }
    case PAction::item_other_places:
      out.items.push_back(item_of(TaskItem::Kind::place, t.from));
      out.items.back().others = true;
      if (kids.size() == 2) {
        out.items.back().verbs.push_back(kids.front().text);
        out.items.back().verbal = kids.front().verbal;
      }
      return out;
    case PAction::excepted_verb: {
      // "except the mopping": every task of the verb, one phrase the list it excepts from
      // says which of (preference_reader.hpp's resolve).
      TaskItem i = item_of(TaskItem::Kind::named, t.from);
      i.names = tasks_of_verb(vocabulary, kids.front().text);
      if (i.names.empty())
        return fail("no task of the vocabulary is " + kids.front().text + "ing", t.from);
      i.ambiguous = i.names.size() > 1;
      out.items.push_back(std::move(i));
      return out;
    }
    case PAction::item_place:
      out.items.push_back(item_of(TaskItem::Kind::place, t.from));
      out.items.back().places = places_of(kids.front());
      return out;
    case PAction::places_more:
      out.choice = kids.front().choice || has_term(t, lx, PTerm::or_);
      out.places = kids.front().places;
      out.place_words = kids.front().place_words;
      if (out.places.empty()) {
        out.places.push_back(kids.front().text);
        out.place_words.push_back(kids.front().word);
      }
      out.places.push_back(kids.back().text);
      out.place_words.push_back(kids.back().word);
      return out;
    case PAction::places_rooms:
      out.places = rooms_of(kids.front(), kids.back());
      out.place_words.assign(out.places.size(), t.kids.back().from);
      return out;
    case PAction::numbers_more:
      out.numbers = kids.front().numbers;
      if (out.numbers.empty()) out.numbers.push_back(kids.front().count);
      out.numbers.push_back(kids.back().count);
      return out;
    case PAction::numbers_range: {
      const int from = kids.front().count, to = kids.back().count;
      if (from < 0 || to <= from || to - from > 20)
        return fail("a range of numbers that is none", t.kids.back().from);
      for (int k = from; k <= to; ++k) out.numbers.push_back(k);
      return out;
    }
    case PAction::vocative:
      for (std::size_t k = 0; k < kids.size(); ++k)
        if (t.kids[k].rule >= 0) return kids[k];
      return out;
    case PAction::tasks_apposition: {
      // "feeding the cat and cleaning the bathroom, both of those", "hoovering the bedroom,
      // that": the tasks said again.
      out.items = kids.front().items;
      const bool named = std::all_of(out.items.begin(), out.items.end(), [](const TaskItem& i) {
        return i.kind == TaskItem::Kind::named;
      });
      const int count = kids.back().count;
      if (!named || (count > 0 && static_cast<std::size_t>(count) != out.items.size()))
        return fail("a reference that is not the list before it", t.kids.back().from);
      return out;
    }
    case PAction::item_quant_verb: {
      TaskItem i;
      i.word = t.from;
      i.quantified = true;
      i.verbal = kids.front().verbal;  // "vacuum every room" (an imperative)
      const std::string& verb = kids.front().text;
      for (const auto& e : vocabulary.entries())
        if (e.kind == EntryKind::task && e.verb == verb && !e.place.empty())
          i.names.push_back(e.name);
      if (i.names.empty())
        return fail("no task of the vocabulary is to " + verb + " a place", t.from);
      out.items.push_back(i);
      return out;
    }
    case PAction::item_compound: {
      // The verbs, places and task phrases said side by side: the tasks of the phrases that
      // fit the verbs and places, or each verb at each place.
      std::vector<std::string> verbs, places, names;
      for (std::size_t k = 0; k < kids.size(); ++k) {
        if (t.kids[k].rule >= 0) {
          places = places_of(kids[k]);
          continue;
        }
        switch (static_cast<PTerm>(lx.edges[static_cast<std::size_t>(t.kids[k].edge)].term)) {
          case PTerm::task_verb:
            verbs.push_back(kids[k].text);
            break;
          case PTerm::place:
            places.push_back(kids[k].text);
            break;
          default:
            for (const auto& n : kids[k].items.front().names) names.push_back(n);
            break;
        }
      }
      TaskItem i;
      i.word = t.from;
      i.verbal = t.kids.front().rule < 0 &&
                 lx.edges[static_cast<std::size_t>(t.kids.front().edge)].term ==
                     static_cast<int>(PTerm::task_verb) &&
                 kids.front().verbal;
      if (!names.empty()) {
        for (const auto& n : names) {
          const auto* e = vocabulary.find(n);
          if (e == nullptr) continue;
          const bool verb_fits = verbs.empty() || e->verb == verbs.front();
          const bool place_fits = places.empty() || e->place.empty() || e->place == places.front();
          if (verb_fits && place_fits) i.names.push_back(n);
        }
        if (i.names.empty())
          return fail("the words beside this task do not fit it", t.kids.back().from);
        i.ambiguous = i.names.size() > 1;
      } else {
        for (const auto& p : places)
          for (const auto& v : verbs) {
            const std::string task = task_at(vocabulary, v, p);
            if (task.empty()) return fail("no task of the vocabulary is to " + v + " " + p, t.from);
            i.names.push_back(task);
          }
      }
      out.items.push_back(i);
      return out;
    }
    case PAction::verbs_two:
      out.verbs = {kids.front().text, kids.back().text};
      out.verbal = kids.front().verbal;
      return out;
    case PAction::clause_likewise: {
      Clause c;
      c.likewise = true;
      c.word = t.from;
      c.tasks.push_back(item_of(TaskItem::Kind::place, t.kids.back().from));
      c.tasks.back().places = places_of(kids.back());
      out.clauses.push_back(std::move(c));
      return out;
    }
    case PAction::item_gap:
    case PAction::item_places:
    case PAction::item_one_place:
      out.items.push_back(item_of(TaskItem::Kind::place, t.kids.back().from));
      out.items.back().places = rule.action != PAction::item_places
                                    ? places_of(kids.back())
                                    : rooms_of(kids.front(), kids.back());
      // A place said for a task is one where the vocabulary has a task ("the garden" of no
      // task is where the person is, not what they do).
      for (const auto& p : out.items.back().places)
        if (std::none_of(vocabulary.entries().begin(), vocabulary.entries().end(),
                         [&p](const auto& e) { return e.kind == EntryKind::task && e.place == p; }))
          return fail("no task of the vocabulary is done at " + p, t.kids.back().from);
      // "you do room 3": done as the task beside it is
      out.items.back().verbal = rule.action == PAction::item_gap;
      return out;
    case PAction::clause_split: {
      // "let's split the mopping": every task of the verb, divided by the clauses after.
      Clause c;
      c.word = t.from;
      c.tasks.push_back(item_of(TaskItem::Kind::named, t.kids.back().from));
      c.tasks.back().quantified = true;
      c.tasks.back().names = tasks_of_verb(vocabulary, kids.back().text);
      if (c.tasks.back().names.empty())
        return fail("no task of the vocabulary is " + kids.back().text + "ing", t.kids.back().from);
      out.clauses.push_back(std::move(c));
      return out;
    }
    case PAction::clause_topic: {
      Clause c;
      for (std::size_t k = 0; k < kids.size(); ++k) {
        if (t.kids[k].rule < 0) continue;
        if (kids[k].choice) return fail("a choice of tasks (\"or\"): say which", t.from);
        c.tasks = kids[k].items;
      }
      c.word = t.from;
      out.clauses.push_back(std::move(c));
      return out;
    }
    case PAction::clause_who: {
      // "Trash: me.": nothing but punctuation between the tasks and the person said without
      // a verb ("mopping room 2 is fine by me" says no more who mops it).
      if (has_term(t, lx, PTerm::me_end) || has_term(t, lx, PTerm::you_end))
        for (std::size_t s : t.skipped)
          if (!lx.punctuation[s]) return fail("a person said without a verb, apart", s);
      // An imperative has no subject: "I do all of them" is no "I" and then "do all of them".
      if (rule.imperative && follows_person(lx, t.from))
        return fail("an imperative after a subject", t.from);
      Clause c;
      c.robot = rule.robot;
      c.elliptic = rule.elliptic;
      c.subject_me = rule.subject_me;
      c.elided = rule.elided;
      c.imperative = rule.imperative;
      // "I've never trusted machines": a negation of a verb no lexicon knows is no clause of
      // who does the tasks just named.
      if (rule.elliptic && rule.rhs.back() == static_cast<int>(PTerm::neg) &&
          t.to < lx.words.size() && lx.unknown[t.to])
        return fail("a negation of a verb that is no task's", t.to);
      c.correction = rule.correction;
      c.word = t.from;
      bool choice = false;
      for (std::size_t k = 0; k < kids.size(); ++k) {
        if (t.kids[k].rule >= 0) {
          c.tasks = kids[k].items;
          choice = kids[k].choice;
        }
        // "which I will mop myself", "rooms 1 and 2 I'll vacuum": the verb said for the tasks
        else if (lx.edges[static_cast<std::size_t>(t.kids[k].edge)].term ==
                 static_cast<int>(PTerm::task_verb))
          c.verbs.emplace_back(t.kids[k].from, kids[k].text);
      }
      (void)of_term;
      // Tasks joined by "or" are each refused ("don't vacuum room 3 or mop it", "I hate
      // dusting or mopping"); said of who does them, they are a choice nobody made.
      if (choice && !has_term(t, lx, PTerm::neg) && !has_term(t, lx, PTerm::nobody) &&
          !has_term(t, lx, PTerm::keep_away) && !has_term(t, lx, PTerm::dislike))
        return fail("a choice of tasks (\"or\"): say which", t.from);
      // "the plants are mine to water": the verb said beside the tasks is theirs.
      if (!rule.elliptic && !c.verbs.empty())
        for (const auto& i : c.tasks)
          for (const auto& n : i.names)
            if (const auto* e = vocabulary.find(n);
                e != nullptr && e->verb != c.verbs.front().second)
              return fail("a verb that is not the task's", c.verbs.front().first);
      // A clause does not run over the end of a sentence, nor over a comma after who does
      // the tasks or after a negation ("never has been, so you ...": two clauses).
      for (std::size_t s : t.skipped) {
        const std::string& w = lx.words[s].text;
        if (w == "." || w == ";" || w == "!" || w == "?")
          return fail("a clause over the end of a sentence", s);
        if (w != ",") continue;
        for (std::size_t k = t.kids.size(); k-- > 0;) {
          if (t.kids[k].to > s) continue;
          if (t.kids[k].rule < 0) {
            const auto term =
                static_cast<PTerm>(lx.edges[static_cast<std::size_t>(t.kids[k].edge)].term);
            if (term == PTerm::me || term == PTerm::you || term == PTerm::nobody ||
                term == PTerm::neg)
              return fail("a clause over a comma after who does it", s);
          }
          break;
        }
      }
      out.clauses.push_back(std::move(c));
      return out;
    }
    case PAction::clause_correction: {
      // The tasks or places a correction names (no reference: "I mean it" corrects nothing).
      Clause c;
      c.corrects = true;
      c.word = t.from;
      for (std::size_t k = 0; k < kids.size(); ++k) {
        if (t.kids[k].rule < 0) continue;
        if (kids[k].choice) return fail("a choice of tasks (\"or\"): say which", t.from);
        c.tasks = kids[k].items;
      }
      // ("I mean it, ...": no correction, and nothing said of a task.)
      for (const auto& i : c.tasks)
        if (i.kind != TaskItem::Kind::named && i.kind != TaskItem::Kind::place) {
          c.corrects = false;
          c.tasks.clear();
          break;
        }
      out.clauses.push_back(std::move(c));
      return out;
    }
    case PAction::clause_except: {
      if (kids.back().choice) return fail("a choice of tasks (\"or\"): say which", t.from);
      out.clauses = kids.front().clauses;
      if (out.clauses.empty() || !out.clauses.back().except.empty())
        return fail("an exception of nothing", t.from);
      // A list that names its tasks excepts only tasks of it ("A, B and C are yours, except
      // B"); "A is mine, but B ..." is two clauses.
      const auto& main = out.clauses.back().tasks;
      const bool listed = !main.empty() && std::all_of(main.begin(), main.end(), [](const auto& i) {
        return i.kind == TaskItem::Kind::named && !i.quantified;
      });
      if (listed)
        for (const auto& x : kids.back().items) {
          if (x.kind != TaskItem::Kind::named) continue;
          // A phrase that could be several tasks ("the mopping") is one of the list's.
          std::size_t listed_names = 0;
          for (const auto& n : x.names) {
            const bool in_main = std::any_of(main.begin(), main.end(), [&n](const auto& i) {
              return std::find(i.names.begin(), i.names.end(), n) != i.names.end();
            });
            listed_names += in_main ? 1U : 0U;
            if (!in_main && !x.ambiguous)
              return fail("an exception that is not in the list", x.word);
          }
          if (listed_names == 0) return fail("an exception that is not in the list", x.word);
        }
      out.clauses.back().except = kids.back().items;
      return out;
    }
  }
  return out;
}

}  // namespace tandem::nl::grammar::preference_detail
