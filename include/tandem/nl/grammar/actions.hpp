// SPDX-License-Identifier: MIT
#pragma once
/// \file The command grammar's symbols and semantic values, and the actions of its rules:
/// what each rule of the table (`nl/grammar/rules.hpp`) builds from its children's meanings
/// (`nl/grammar/meaning.hpp`). Here: the joins every rule uses and the actions that build a
/// command's parts (tasks, visits, deliveries, places and their lists, references,
/// quantifiers, the person's own part); the actions of order, keeping out and counts are in
/// `nl/grammar/actions_order.hpp`.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

/// The nonterminals (numbered after the terminals).
enum class Nt : int {
  text = static_cast<int>(Term::count_),
  clauses,
  clause,
  action,
  places,
  many,
  group,
  keep_out,
  objects,
  numbers,
  quant,
  own,
  response,
  count,
  verbs,
  groups,
  prior,       ///< what a step comes after: "after the laundry and the dishes"
  last_tail,   ///< "last", and what it comes after: "last of all, after the laundry"
  not_before,  ///< what an action must wait for: "only after you have vacuumed it"
  verb_seq,    ///< task verbs in order: "dusting and then vacuuming"
};

/// A symbol of a rule: a terminal or a nonterminal.
struct Sym {
  int id;
  constexpr Sym(Term t) : id(static_cast<int>(t)) {}  // NOLINT(google-explicit-constructor)
  constexpr Sym(Nt n) : id(static_cast<int>(n)) {}    // NOLINT(google-explicit-constructor)
};

/// A refusal found while building a meaning: the message and the word it is about. A firm
/// refusal is about the sentence itself (no other reader should guess at it: "and" and "or"
/// mixed in one list, a quantifier whose number is wrong).
struct Refusal {
  std::string message;
  std::size_t word = 0;
  bool firm = false;
};

/// The semantic value of a constituent.
struct Value {
  Meaning meaning;       ///< goals and compounds (a list is an `all` of goals)
  std::string text;      ///< a lemma (task verb, place noun) or the words of a terminal
  int number = -1;       ///< a number
  std::size_t word = 0;  ///< the first word
  bool has_meaning = false;
  std::vector<std::pair<int, std::size_t>> numbers;  ///< numbers and their words, in order
  std::vector<std::string> verbs;  ///< task verbs said together ("dust and vacuum"), lemmas
};

/// What a rule's action may look at.
struct ActionContext {
  const Vocabulary& vocabulary;
};

using Action = Value (*)(std::vector<Value>& kids, const ActionContext& cx);

/// One rule of the table.
struct Rule {
  std::string_view name;  ///< for --explain and the coverage test
  Nt lhs;
  std::vector<Sym> rhs;
  double weight;
  Action action;
};

/// The tasks `verb` names at `place`: the vocabulary's task of the verb there, else, for a
/// general verb ("clean", "do"; `detail::household::general_verbs`), the place's tasks of
/// the verbs it covers; empty when there are none.
inline std::vector<std::string> tasks_of(const Vocabulary& v, const std::string& verb,
                                         const std::string& place) {
  for (const auto& e : v.entries())
    if (e.kind == EntryKind::task && e.verb == verb && e.place == place) return {e.name};
  std::vector<std::string> out;
  for (const auto& g : detail::household::general_verbs) {
    if (g.lemma != verb) continue;
    for (const auto& e : v.entries()) {
      if (e.kind != EntryKind::task || e.place != place || e.place.empty()) continue;
      bool covered = g.covers == "*";
      for (auto c : detail::vocabulary::alternatives(g.covers)) covered = covered || c == e.verb;
      if (covered) out.push_back(e.name);
    }
  }
  return out;
}

namespace actions {

inline Value of(Meaning m, std::size_t word) {
  Value v;
  v.meaning = std::move(m);
  v.word = word;
  v.has_meaning = true;
  return v;
}

/// Marks the places of a list as said together (one group for a later "them").
inline Value listed(Value v) {
  for_each_goal(v.meaning, [&v](Goal& g) { g.list = v.word; });
  return v;
}

/// The first child's value (unit rules and rules whose other children are words).
inline Value pass(std::vector<Value>& k, const ActionContext&) {
  for (auto& v : k)
    if (v.has_meaning) return std::move(v);
  return std::move(k.front());
}

/// The children with a meaning, in order.
inline std::vector<Meaning> meanings(std::vector<Value>& k) {
  std::vector<Meaning> out;
  for (auto& v : k)
    if (v.has_meaning) out.push_back(std::move(v.meaning));
  return out;
}

/// Joins the meaningful children in `shape`, flattening a left child of the same shape.
template <Shape S>
Value join(std::vector<Value>& k, const ActionContext&) {
  std::vector<Meaning> parts;
  for (auto& m : meanings(k)) {
    if (m.is(S) && parts.empty()) {
      parts = std::move(m.compound()->parts);
      continue;
    }
    parts.push_back(std::move(m));
  }
  return of(Meaning(S, std::move(parts)), k.front().word);
}

/// Joins the meaningful children in `shape` in reverse order ("B after A": A, then B).
template <Shape S>
Value join_reversed(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> r;
  for (std::size_t i = k.size(); i-- > 0;)
    if (k[i].has_meaning) r.push_back(std::move(k[i]));
  Value v = join<S>(r, cx);
  v.word = k.front().word;
  return v;
}

/// Wraps the meaningful children in one compound of `shape`, unflattened.
template <Shape S>
Value wrap(std::vector<Value>& k, const ActionContext&) {
  return of(Meaning(S, meanings(k)), k.front().word);
}

/// The task of `verb` done at `place` (the tasks of a general verb: "clean room 1"); a
/// refusal when the vocabulary has none.
inline Meaning task_at(const std::string& verb, const Goal& place, const ActionContext& cx) {
  std::vector<Meaning> out;
  for (const auto& name : tasks_of(cx.vocabulary, verb, place.name)) {
    Goal g;
    g.kind = EntryKind::task;
    g.name = name;
    g.verb = verb;
    g.word = place.word;
    g.list = place.list;
    out.emplace_back(std::move(g));
  }
  if (out.empty())
    throw Refusal{"no task \"" + verb + "\" at " + place.name + " in the vocabulary", place.word};
  if (out.size() == 1) return std::move(out.front());
  return Meaning(Shape::all, std::move(out));
}

/// verb + places: the task of the verb at each place ("vacuum rooms 1 and 2").
inline Value verb_places(std::vector<Value>& k, const ActionContext& cx) {
  const std::string& verb = k[0].text;
  Meaning places = std::move(k[1].meaning);
  std::vector<Meaning> tasks;
  Shape shape = Shape::all;
  if (Goal* g = places.goal()) {
    tasks.push_back(task_at(verb, *g, cx));
  } else {
    shape = places.compound()->shape;
    for (auto& p : places.compound()->parts) tasks.push_back(task_at(verb, *p.goal(), cx));
  }
  if (tasks.size() == 1) return of(std::move(tasks.front()), k[0].word);
  return of(Meaning(shape, std::move(tasks)), k[0].word);
}

/// verb + pronoun or quantifier: the verb rides on the reference ("mop it").
inline Value verb_reference(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k[1]);
  v.meaning.goal()->verb = k[0].text;
  v.meaning.goal()->kind = EntryKind::task;
  return v;
}

/// place + "is" + participle: the task of the verb at the place ("room 1 is vacuumed").
inline Value passive(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k[2]), std::move(k[0])};
  return verb_places(kids, cx);
}

/// pronoun + "is" + participle ("once it is mopped").
inline Value passive_reference(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k[2]), std::move(k[0])};
  return verb_reference(kids, cx);
}

/// carry objects to a place: each object picked up, then the place (`F(o & F p)` each).
inline Value deliver(std::vector<Value>& k, const ActionContext&) {
  std::vector<Meaning> ms = meanings(k);
  Meaning place = std::move(ms.back());
  ms.pop_back();
  std::vector<Meaning> objects;
  if (ms.front().goal() != nullptr)
    objects.push_back(std::move(ms.front()));
  else
    for (auto& o : ms.front().compound()->parts) objects.push_back(std::move(o));
  std::vector<Meaning> each;
  for (auto& o : objects) {
    if (Goal* g = o.goal(); g != nullptr && g->ref == Reference::pronoun)
      g->kind = EntryKind::object;
    each.emplace_back(Shape::sequence, std::vector<Meaning>{std::move(o), place});
    each.back().compound()->delivery = true;
  }
  if (each.size() == 1) return of(std::move(each.front()), k.front().word);
  return of(Meaning(Shape::all, std::move(each)), k.front().word);
}

/// "pick up it": the pronoun names an object.
inline Value pick_reference(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k[1]);
  v.meaning.goal()->kind = EntryKind::object;
  return v;
}

/// "come back to room 1", "go back there": a visit that returns to a place said before (the
/// discourse pass `order_returns` orders the visits before it).
inline Value go_back(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k[1]);
  for_each_goal(v.meaning, [](Goal& g) {
    g.returns = true;
    g.kind = EntryKind::place;
  });
  return v;
}

/// "go there": the pronoun names a place.
inline Value go_reference(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k[1]);
  v.meaning.goal()->kind = EntryKind::place;
  return v;
}

/// place noun + numbers: the places of that noun and number ("rooms 1 and 2").
inline Value numbered(std::vector<Value>& k, const ActionContext& cx) {
  const std::string& noun = k[0].text;
  std::vector<Meaning> places;
  for (const auto& [number, word] : k[1].numbers) {
    const std::string name = noun + std::to_string(number);
    const VocabularyEntry* e = cx.vocabulary.find(name);
    if (e == nullptr || e->kind == EntryKind::task)
      throw Refusal{"\"" + noun + " " + std::to_string(number) + "\" is no place of the vocabulary",
                    word};
    Goal g;
    g.name = name;
    g.word = word;
    places.emplace_back(std::move(g));
  }
  if (places.size() == 1) return of(std::move(places.front()), k[0].word);
  return listed(of(Meaning(Shape::all, std::move(places)), k[0].word));
}

/// The place of `noun` and `number` ("room" 3: room3), when the vocabulary has it.
inline const VocabularyEntry* numbered_place(const ActionContext& cx, const std::string& noun,
                                             int number) {
  const VocabularyEntry* e = cx.vocabulary.find(noun + std::to_string(number));
  return e != nullptr && e->kind == EntryKind::place ? e : nullptr;
}

/// The noun of a numbered place's name ("room3": "room"), or empty.
inline std::string place_noun_of(const std::string& name) {
  const std::size_t end = name.find_last_not_of("0123456789");
  if (end == std::string::npos || end + 1 == name.size()) return {};
  return name.substr(0, end + 1);
}

/// "room 3 and 4": the number after a list of numbered places is a place of the same noun.
inline Value place_and_number(std::vector<Value>& k, const ActionContext& cx) {
  if (k[2].word != k[1].word + 1)
    throw Refusal{"the number is not said right after \"and\"", k[2].word};
  std::string noun;
  for_each_goal(k[0].meaning, [&noun](const Goal& g) {
    if (g.ref == Reference::name) noun = place_noun_of(g.name);
  });
  if (noun.empty())
    throw Refusal{"\"" + k[2].text + "\" names no place after the ones before it", k[2].word};
  if (numbered_place(cx, noun, k[2].number) == nullptr)
    throw Refusal{
        "\"" + noun + " " + std::to_string(k[2].number) + "\" is no place of the vocabulary",
        k[2].word};
  Goal g;
  g.name = noun + std::to_string(k[2].number);
  g.word = k[2].word;
  std::vector<Meaning> parts;
  if (k[0].meaning.is(Shape::all))
    parts = std::move(k[0].meaning.compound()->parts);
  else
    parts.push_back(std::move(k[0].meaning));
  parts.emplace_back(std::move(g));
  return listed(of(Meaning(Shape::all, std::move(parts)), k[0].word));
}

/// A task verb and bare numbers ("mop 3 and 4"): the verb's task at the place of each number,
/// when exactly one numbered place with a task of the verb has it; refused otherwise.
inline Value verb_numbers(std::vector<Value>& k, const ActionContext& cx) {
  // The numbers right after the verb ("hoover it one more time" names no room one).
  if (k[1].word != k[0].word + 1)
    throw Refusal{"the number is not said right after the verb", k[1].word};
  const std::string& verb = k[0].text;
  std::vector<Meaning> tasks;
  for (const auto& [number, word] : k[1].numbers) {
    std::vector<std::string> found;
    for (const auto& e : cx.vocabulary.entries()) {
      if (e.kind != EntryKind::place) continue;
      const std::string noun = place_noun_of(e.name);
      if (noun.empty() || e.name != noun + std::to_string(number) ||
          tasks_of(cx.vocabulary, verb, e.name).empty())
        continue;
      found.push_back(e.name);
    }
    if (found.size() != 1)
      throw Refusal{
          found.empty()
              ? "no place numbered " + std::to_string(number) + " has a task \"" + verb + "\""
              : "the number " + std::to_string(number) + " names more than one place (" + found[0] +
                    ", " + found[1] + ")",
          word};
    Goal place;
    place.name = found.front();
    place.word = word;
    place.list = k[1].word;
    tasks.push_back(task_at(verb, place, cx));
  }
  if (tasks.size() == 1) return of(std::move(tasks.front()), k[0].word);
  return of(Meaning(Shape::all, std::move(tasks)), k[0].word);
}

/// "for each room, vacuum it and then mop it": the clause for every place of the quantifier,
/// its pronouns bound by it (the quantifier itself names no goal: `Goal::binder`).
inline Value for_each(std::vector<Value>& k, const ActionContext&) {
  std::vector<Meaning> ms = meanings(k);
  ms.front().goal()->binder = true;
  return of(Meaning(Shape::all, std::move(ms)), k.front().word);
}

/// A number, or numbers joined: the list of them.
inline Value numbers(std::vector<Value>& k, const ActionContext&) {
  Value v;
  v.word = k.front().word;
  for (auto& x : k) {
    if (!x.numbers.empty())
      v.numbers.insert(v.numbers.end(), x.numbers.begin(), x.numbers.end());
    else if (x.number >= 0)
      v.numbers.emplace_back(x.number, x.word);
  }
  return v;
}

/// Numbers said one after the other ("rooms 1 2 and 3"): the list, when nothing is between.
inline Value bare_numbers(std::vector<Value>& k, const ActionContext& cx) {
  const std::size_t before =
      k.front().numbers.empty() ? k.front().word : k.front().numbers.back().second;
  if (k.back().word != before + 1)
    throw Refusal{"the number is not said right after the one before", k.back().word};
  return numbers(k, cx);
}

/// The largest range of numbers a command reads ("rooms 1 through 20").
inline constexpr int max_range = 20;

/// "1 through 3", "2 to 4", "2-4": every number from the first to the last.
inline Value number_range(std::vector<Value>& k, const ActionContext&) {
  const Value& first = k.front();
  const Value& last = k.back();
  if (last.number <= first.number || last.number - first.number > max_range)
    throw Refusal{"\"" + first.text + " to " + last.text + "\" is no range of numbers", last.word};
  Value v;
  v.word = first.word;
  for (int n = first.number; n <= last.number; ++n)
    v.numbers.emplace_back(n, n == last.number ? last.word : first.word);
  return v;
}

/// quantifier + "except" + numbers ("every room but 4"): the places of the quantifier's noun
/// and those numbers left out.
inline Value except_numbers(std::vector<Value>& k, const ActionContext& cx) {
  Value v = std::move(k.front());
  Goal* g = v.meaning.goal();
  for (const auto& [number, word] : k.back().numbers) {
    const std::string name = g->noun + std::to_string(number);
    const VocabularyEntry* e = cx.vocabulary.find(name);
    if (e == nullptr || e->kind != EntryKind::place)
      throw Refusal{
          "\"" + g->noun + " " + std::to_string(number) + "\" is no place of the vocabulary", word};
    g->except.push_back(name);
  }
  return v;
}

/// quantifier + noun ("every room"), with a number ("all four rooms").
inline Value quantify(std::vector<Value>& k, const ActionContext&) {
  Goal g;
  g.ref = Reference::quantifier;
  g.noun = k.back().text;
  g.word = k.front().word;
  g.each = k.front().text == "each" || k.front().text == "every";
  if (k.size() == 3) g.count = k[1].number;
  return of(std::move(g), k.front().word);
}

/// quantifier + "except" + places.
inline Value except(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k.front());
  Goal* g = v.meaning.goal();
  for_each_goal(k.back().meaning, [g](const Goal& p) { g->except.push_back(p.name); });
  return v;
}

/// A place said alone after a clause ("then room 2"): a visit for now; the discourse pass
/// `ellipsis` reads it as the verb before when there is one.
inline Value bare_place(std::vector<Value>& k, const ActionContext& cx) {
  Value v = pass(k, cx);
  for_each_goal(v.meaning, [](Goal& g) { g.verb = "="; });
  return v;
}

/// "places, place": both of them.
inline Value place_list(std::vector<Value>& k, const ActionContext& cx) {
  return listed(join<Shape::all>(k, cx));
}

/// "places and place": every one of them (marked, so that an "or" after it is refused).
inline Value every_place(std::vector<Value>& k, const ActionContext& cx) {
  Value v = listed(join<Shape::all>(k, cx));
  v.text = "and";
  return v;
}

/// "I will clean them myself": the person's own part (set aside by the discourse passes).
inline Value own(std::vector<Value>& k, const ActionContext&) {
  return of(Meaning(Shape::own, meanings(k)), k.front().word);
}

/// "I will do rooms 1 and 2 myself": every task of the places.
inline Value own_places(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids(2);
  kids[0].text = "do";
  kids[0].word = k[1].word;
  kids[1] = std::move(k[2]);
  std::vector<Value> wrapped{std::move(k[0]), verb_places(kids, cx)};
  return own(wrapped, cx);
}

/// "I will do them myself": every task of the places the pronoun names.
inline Value own_reference(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids(2);
  kids[0].text = "do";
  kids[1] = std::move(k[2]);
  std::vector<Value> wrapped{std::move(k[0]), verb_reference(kids, cx)};
  return own(wrapped, cx);
}

/// "rooms 1 through 4 with the exception of room 2": the list less those places.
inline Value list_except(std::vector<Value>& k, const ActionContext& cx) {
  Value v = pass(k, cx);
  std::vector<std::string> out;
  for_each_goal(k.back().meaning, [&out](const Goal& g) { out.push_back(g.name); });
  Compound* c = v.meaning.compound();
  if (c == nullptr || c->shape != Shape::all)
    throw Refusal{"the exception is said of no list of places", k.back().word};
  for (const auto& name : out) {
    auto it = std::find_if(c->parts.begin(), c->parts.end(), [&name](const Meaning& p) {
      return p.goal() != nullptr && p.goal()->name == name;
    });
    if (it == c->parts.end())
      throw Refusal{"the exception " + name + " is not one of them", k.back().word};
    c->parts.erase(it);
  }
  if (c->parts.empty()) throw Refusal{"the exceptions leave no place", k.back().word};
  if (c->parts.size() == 1) {
    Meaning only = std::move(c->parts.front());
    v.meaning = std::move(only);
  }
  return v;
}

/// place + "then" + "be" + verb in a response ("if room 1 is vacuumed, room 2 must
/// subsequently be vacuumed"): the verb's task there (what follows a trigger comes after it).
inline Value passive_then(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k[3]), std::move(k[0])};
  return verb_places(kids, cx);
}

/// "places or place": one of them ("h, d or a"); mixing "and" and "or" is refused.
inline Value either(std::vector<Value>& k, const ActionContext& cx) {
  if (k.front().text == "and")
    throw Refusal{"\"and\" and \"or\" are mixed: say which places go together", k[1].word, true};
  if (k.front().meaning.is(Shape::all)) k.front().meaning.compound()->shape = Shape::any;
  return listed(join<Shape::any>(k, cx));
}

/// Task verbs said together ("dust and vacuum", "sweep, mop and dust"): their lemmas.
inline Value verb_list(std::vector<Value>& k, const ActionContext&) {
  Value v;
  v.word = k.front().word;
  v.verbs = k.front().verbs.empty() ? std::vector<std::string>{k.front().text} : k.front().verbs;
  v.verbs.push_back(k.back().text);
  return v;
}

/// Each verb of a list done to what follows ("dust and vacuum the bedroom", "... all three
/// rooms", "... it"): `single` reads one verb and its object.
template <Value (*single)(std::vector<Value>&, const ActionContext&)>
Value verbs_each(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Meaning> parts;
  for (const auto& verb : k[0].verbs) {
    std::vector<Value> kids(2);
    kids[0].text = verb;
    kids[0].word = k[0].word;
    kids[1] = k[1];
    parts.push_back(single(kids, cx).meaning);
  }
  return of(Meaning(Shape::all, std::move(parts)), k[0].word);
}

/// place + verbs, said of the place ("room 1 needs vacuuming and mopping", "I would like
/// room 4 vacuumed and mopped"): each verb's task there.
inline Value passive_verbs(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k.back()), std::move(k.front())};
  return verbs_each<verb_places>(kids, cx);
}

/// pronoun + verbs ("it needs dusting and vacuuming").
inline Value passive_reference_verbs(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k.back()), std::move(k.front())};
  return verbs_each<verb_reference>(kids, cx);
}

/// place + participle ("I would like room 4 mopped").
inline Value participle(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k.back()), std::move(k.front())};
  return verb_places(kids, cx);
}

/// "give" + place or pronoun + verb as a noun ("give room 4 a hoover", "give it a hoover"):
/// the verb done there (`single` reads the verb and the place or pronoun).
template <Value (*single)(std::vector<Value>&, const ActionContext&)>
Value given(std::vector<Value>& k, const ActionContext& cx) {
  std::vector<Value> kids{std::move(k.back()), std::move(k[1])};
  return single(kids, cx);
}

/// A task said of its thing, then done ("the car is washed", "the shirts get ironed"): the
/// task, when the verb is its own (a task named by its thing alone takes any verb).
inline Value passive_task(std::vector<Value>& k, const ActionContext& cx) {
  Value v = std::move(k.front());
  const std::string& verb = k.back().text;
  const VocabularyEntry* e = cx.vocabulary.find(v.meaning.goal()->name);
  if (e != nullptr && !e->verb.empty() && e->verb != verb)
    throw Refusal{"\"" + verb + "\" is not how " + e->name + " is done", k.back().word};
  return v;
}

/// A task verb alone: a reference to the place said last ("mop before you vacuum").
inline Value verb_bare(std::vector<Value>& k, const ActionContext&) {
  Goal g;
  g.ref = Reference::pronoun;
  g.kind = EntryKind::task;
  g.verb = k[0].text;
  g.name = "it";
  g.word = k[0].word;
  return of(std::move(g), k[0].word);
}

/// verb + place + thing: the task of the thing (its edge names it), when the verb is its own.
inline Value verb_thing(std::vector<Value>& k, const ActionContext& cx) {
  const VocabularyEntry* e = cx.vocabulary.find(k[2].text);
  if (e == nullptr || e->verb != k[0].text)
    throw Refusal{"no task \"" + k[0].text + "\" of " + k[2].text + " in the vocabulary",
                  k[2].word};
  Goal g;
  g.kind = EntryKind::task;
  g.name = e->name;
  g.word = k[0].word;
  return of(std::move(g), k[0].word);
}

/// task + at + place: the task, when it is not one of another place.
inline Value task_at_place(std::vector<Value>& k, const ActionContext& cx) {
  const VocabularyEntry* e = cx.vocabulary.find(k[0].meaning.goal()->name);
  const std::string& place = k[2].meaning.goal()->name;
  if (e != nullptr && !e->place.empty() && e->place != place)
    throw Refusal{e->name + " is not done at " + place, k[2].word};
  return std::move(k[0]);
}

/// quantifier + "all" + number ("every room, all four"): the number of the quantifier.
inline Value quantifier_count(std::vector<Value>& k, const ActionContext&) {
  Value v = std::move(k[0]);
  v.meaning.goal()->count = k[2].number;
  return v;
}

/// carry + objects + a pronoun of a place ("take the ladder there as well").
inline Value deliver_there(std::vector<Value>& k, const ActionContext& cx) {
  k.back().meaning.goal()->kind = EntryKind::place;
  return deliver(k, cx);
}

/// "do the driveway": the task said elsewhere in the command at that place, or every task
/// of the place when none is (the discourse pass `resolve_mentions` resolves it).
inline Value task_by_place(std::vector<Value>& k, const ActionContext&) {
  Goal g;
  g.ref = Reference::pronoun;
  g.kind = EntryKind::task;
  g.at = k[1].meaning.goal()->name;
  g.name = "it";
  g.word = k[1].word;
  return of(std::move(g), k[0].word);
}

}  // namespace actions

}  // namespace tandem::nl::grammar
