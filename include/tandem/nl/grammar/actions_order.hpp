// SPDX-License-Identifier: MIT
#pragma once
/// \file The actions of the rules that say how a command's parts go together
/// (`nl/grammar/rules.hpp`): an order ("in that order", "in any order", "last", verbs said
/// in order), keeping out of places on the way or while something is done and the end of
/// it ("room 4 is fine again"), and counts ("twice", "at least 3 times"). The actions that
/// build the parts themselves (tasks, places, objects, references) are in
/// `nl/grammar/actions.hpp`.

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::actions {

/// A clause, done while avoiding places on the way to its last goal: `!k U last`.
inline Value on_the_way(std::vector<Value>& k, const ActionContext&) {
  std::vector<Meaning> ms = meanings(k);
  const Goal* last = nullptr;
  for_each_goal(ms[0], [&last](const Goal& g) {
    if (last == nullptr || g.word >= last->word) last = &g;
  });
  Meaning until(Shape::avoid_until, {ms[1], Meaning(*last)});
  return of(Meaning(Shape::all, {std::move(ms[0]), std::move(until)}), k.front().word);
}

/// "after that, room 4 is fine again": says that a keep-out said before ends, as `!k U a`
/// does; the clauses before must have one (of that place, when one is named).
inline Value release(std::vector<Value>& k, const ActionContext& cx) {
  Value v = std::move(k.front());
  std::vector<std::string> kept_out;
  auto find = [&kept_out](auto&& self, const Meaning& m) -> void {
    if (m.is(Shape::avoid_until))
      for_each_goal(m.compound()->parts[0],
                    [&kept_out](const Goal& g) { kept_out.push_back(g.name); });
    if (const Compound* c = m.compound())
      for (const auto& p : c->parts) self(self, p);
  };
  find(find, v.meaning);
  std::size_t word = k.back().word;
  if (kept_out.empty())
    throw Refusal{"nothing was kept out before: \"" + k.back().text + "\" releases nothing", word};
  for (std::size_t i = 1; i + 1 < k.size(); ++i)
    if (k[i].has_meaning)
      for_each_goal(k[i].meaning, [&](const Goal& g) {
        if (g.ref == Reference::name &&
            std::find(kept_out.begin(), kept_out.end(), g.name) == kept_out.end())
          throw Refusal{g.name + " was not kept out before", g.word};
      });
  (void)cx;
  return v;
}

/// "A, B and C in that order": the top-level list becomes a sequence.
inline Value in_order(std::vector<Value>& k, const ActionContext& cx) {
  Value v = pass(k, cx);
  if (v.meaning.is(Shape::all)) v.meaning.compound()->shape = Shape::sequence;
  // "In this order: A, B, and then C": the list before "then" is in that order too.
  if (v.meaning.is(Shape::sequence)) {
    std::vector<Meaning> parts;
    for (auto& p : v.meaning.compound()->parts) {
      if (p.is(Shape::all)) {
        for (auto& q : p.compound()->parts) parts.push_back(std::move(q));
      } else {
        parts.push_back(std::move(p));
      }
    }
    v.meaning.compound()->parts = std::move(parts);
  }
  return v;
}

/// "A, then B and C, in any order": the order is free among the clauses after the last
/// "then" (B and C), not between A and them.
inline Value any_order(std::vector<Value>& k, const ActionContext& cx) {
  Value v = pass(k, cx);
  Compound* c = v.meaning.compound();
  // A delivery first ("move the cup to room 3 and the juice to room 4, in either order") is
  // no "then": every part is free.
  if (c == nullptr || c->shape != Shape::all || c->parts.size() < 2 ||
      !c->parts.front().is(Shape::sequence) || c->parts.front().compound()->delivery)
    return v;
  std::vector<Meaning> seq = std::move(c->parts.front().compound()->parts);
  std::vector<Meaning> group{std::move(seq.back())};
  for (std::size_t i = 1; i < c->parts.size(); ++i) group.push_back(std::move(c->parts[i]));
  seq.back() = Meaning(Shape::all, std::move(group));
  v.meaning = Meaning(Shape::sequence, std::move(seq));
  return v;
}

/// "on the way to Y, keep out of K": `!k U y`.
inline Value on_the_way_to(std::vector<Value>& k, const ActionContext&) {
  std::vector<Meaning> ms = meanings(k);
  return of(Meaning(Shape::avoid_until, {std::move(ms[1]), std::move(ms[0])}), k.front().word);
}

/// "once you are at desk A, room 2 does not matter": a keep-out said before ends there, as
/// `!k U a` says already; the clause adds nothing.
inline Value released(std::vector<Value>& k, const ActionContext&) {
  Value v;
  v.word = k.front().word;
  return v;
}

/// A clause, done while keeping out of places: `G !k`. Said of the route ("get to the bins
/// without passing through the hall": a "without" phrase after a clause whose last goal is
/// a place), the places are kept out of on the way there: `!k U last`, as `on_the_way`.
inline Value avoiding(std::vector<Value>& k, const ActionContext& cx) {
  const bool route =
      k.size() == 3 && (k[1].text.rfind("without", 0) == 0 || k[1].text.rfind("but not", 0) == 0 ||
                        k[1].text.rfind("not ", 0) == 0);
  if (route && k[0].has_meaning) {
    const Goal* last = nullptr;
    for_each_goal(k[0].meaning, [&last](const Goal& g) {
      if (last == nullptr || g.word >= last->word) last = &g;
    });
    const VocabularyEntry* e = last == nullptr ? nullptr : cx.vocabulary.find(last->name);
    if (e != nullptr && e->kind == EntryKind::place) return on_the_way(k, cx);
  }
  std::vector<Meaning> ms = meanings(k);
  Meaning avoid(Shape::avoid, {std::move(ms[1])});
  return of(Meaning(Shape::all, {std::move(ms[0]), std::move(avoid)}), k.front().word);
}

/// The clauses, and each task of theirs wanted as well (not the places kept out of, nor what
/// a reaction does only when its trigger happens).
inline Value all_wanted(std::vector<Value>& k, const ActionContext& cx) {
  Value v = std::move(k.front());
  std::vector<Meaning> wanted{v.meaning};
  auto walk = [&](auto&& self, const Meaning& m) -> void {
    if (const Goal* g = m.goal()) {
      const VocabularyEntry* e = cx.vocabulary.find(g->name);
      if ((e != nullptr && e->kind == EntryKind::task) || g->kind == EntryKind::task)
        wanted.emplace_back(*g);
      return;
    }
    const Compound& c = *m.compound();
    if (c.shape == Shape::reaction || c.shape == Shape::condition) return;  // only if it happens
    for (const auto& p : c.parts) self(self, p);
  };
  walk(walk, v.meaning);
  v.meaning = Meaning(Shape::all, std::move(wanted));
  return v;
}

/// "don't do the dishes until the rubbish is out, and do them eventually", "..., then get it
/// done": the task kept back by the clause before (`!a U b`) is wanted as well (`F a`).
inline Value kept_back_wanted(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k.front());
  const Meaning* last = &v.meaning;
  if (const Compound* c = last->compound(); c != nullptr && c->shape == Shape::all)
    last = &c->parts.back();
  std::vector<Meaning> wanted;
  if (last->is(Shape::avoid_until))
    for_each_goal(last->compound()->parts[0], [&wanted](const Goal& g) {
      if (g.kind == EntryKind::task) wanted.emplace_back(g);
    });
  // "keep out of the kitchen until the trash is out, and do take it out": what ends the
  // keep-out (wanted already: `!k U a` says `a` happens).
  if (wanted.empty() && last->is(Shape::avoid_until))
    for_each_goal(last->compound()->parts[1], [&wanted](const Goal& g) {
      if (g.kind == EntryKind::task) wanted.emplace_back(g);
    });
  if (wanted.empty())
    throw Refusal{"\"" + k.back().text + "\" names no task kept back just before it",
                  k.back().word};
  wanted.insert(wanted.begin(), std::move(v.meaning));
  v.meaning = Meaning(Shape::all, std::move(wanted));
  return v;
}

/// "...; do them in any order": a restatement of the tasks said before, or of the one kept
/// back by the clause before ("don't do the dishes until the trash is out. Do them then.").
inline Value restated(std::vector<Value>& k, const ActionContext& cx) {
  const Meaning* last = &k.front().meaning;
  if (const Compound* c = last->compound(); c != nullptr && c->shape == Shape::all)
    last = &c->parts.back();
  if (last->is(Shape::avoid_until)) return kept_back_wanted(k, cx);
  return std::move(k.front());
}

/// The largest count a command reads ("vacuum room 3 at least 100 times").
inline constexpr int max_count = 100;

/// A count: its number ("twice", "3 times", "at least 3 times"), checked.
inline Value count_value(std::vector<Value>& k, const ActionContext&) {
  Value v;
  v.word = k.front().word;
  for (const auto& x : k)
    if (x.number >= 0) {
      v.number = x.number;
      v.word = x.word;
    }
  if (v.number < 1)
    throw Refusal{"a count of " + std::to_string(v.number) + " times asks for nothing", v.word};
  if (v.number > max_count)
    throw Refusal{"the count " + std::to_string(v.number) + " is too large (at most " +
                      std::to_string(max_count) + ")",
                  v.word};
  return v;
}

/// An action done a number of times: each of its goals at least that often. A count of a
/// sequence or a condition ("vacuum room 1 then mop it twice") is refused, not guessed.
inline Value count(std::vector<Value>& k, const ActionContext&) {
  Meaning& m = k[0].meaning;
  bool goals = m.goal() != nullptr || m.is(Shape::all);
  if (const Compound* c = m.compound())
    for (const auto& p : c->parts) goals = goals && p.goal() != nullptr;
  if (!goals) throw Refusal{"a count of more than one task at a time is not read", k[1].word};
  // Once is the goal itself ("vacuum it once more": a goal said again, `mark_again`).
  if (k[1].number == 1) return std::move(k[0]);
  Meaning out(Shape::count, {std::move(m)});
  out.compound()->count = k[1].number;
  return of(std::move(out), k[0].word);
}

/// "last, after both of those", "last, once all of those are finished": a tail that names
/// what the last action comes after by a reference (`last_of`).
inline Value those(std::vector<Value>& k, const ActionContext&) {
  Value v;
  v.word = k.front().word;
  v.text = "those";
  return v;
}

/// An action and its "last" tail: done last (`order_last`); "last, after both of those": after
/// the goals "those" names, not after every goal of the command; "last of all, after B and
/// C": after B and C, and after every other goal.
inline Value last_of(std::vector<Value>& k, const ActionContext&) {
  Meaning last(Shape::last, {std::move(k[0].meaning)});
  if (k[1].has_meaning)
    return of(Meaning(Shape::all, {std::move(k[1].meaning), std::move(last)}), k[0].word);
  last.compound()->after_those = k[1].text == "those";
  return of(std::move(last), k[0].word);
}

/// "last" + action + prior ("finish in the hall, after mopping room 3 and doing the
/// laundry"): the action after those, and after every other goal (as `last_of`).
inline Value last_first_prior(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k[1]), std::move(k[3])};
  return last_of(kids, cx);
}

/// Two task verbs in order ("dusting and then vacuuming"; the second verb is child `I`).
template <std::size_t I>
Value verb_pair(std::vector<Value>& k, const ActionContext&) {
  Value v;
  v.word = k.front().word;
  v.verbs = {k.front().text, k[I].text};
  v.number = static_cast<int>(k[I].word);  // where the second verb is said
  return v;
}

/// place + verbs in order ("the bedroom needs dusting first and vacuuming afterwards"): the
/// first verb's task there, then the second's.
inline Value passive_verb_seq(std::vector<Value>& k, const ActionContext& cx) {
  const Goal& place = *k[0].meaning.goal();
  std::vector<Meaning> steps;
  for (const auto& verb : k[2].verbs) steps.push_back(task_at(verb, place, cx));
  return of(Meaning(Shape::sequence, std::move(steps)), k[0].word);
}

/// quantifier + verbs in order ("every room needs vacuuming and then mopping"): at each
/// place, the first verb's task, then the second's (the second rides on a pronoun bound by
/// the quantifier, as "vacuum each room, then mop it").
inline Value quantifier_verb_seq(std::vector<Value>& k, const ActionContext&) {
  Goal first = *k[0].meaning.goal();
  first.verb = k[2].verbs[0];
  first.kind = EntryKind::task;
  Goal second;
  second.ref = Reference::pronoun;
  second.kind = EntryKind::task;
  second.verb = k[2].verbs[1];
  second.name = "it";
  second.word = static_cast<std::size_t>(k[2].number);
  return of(Meaning(Shape::sequence, {Meaning(std::move(first)), Meaning(std::move(second))}),
            k[0].word);
}

}  // namespace tandem::nl::grammar::actions
