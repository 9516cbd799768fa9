// SPDX-License-Identifier: MIT
#pragma once
/// \file The actions of the rules that read numbered places and numbers
/// (`nl/grammar/rules.hpp`): "rooms 1 and 2", "room 3 and 4", "mop 3 and 4", ranges ("rooms 1
/// through 3", "2-4"), and the exceptions from a list or a quantifier ("rooms 1 to 4 except
/// room 2", "every room but 4"). The other actions are in `nl/grammar/actions.hpp` and
/// `nl/grammar/actions_order.hpp`.

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::actions {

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
  unwrap_single(v.meaning);
  return v;
}

}  // namespace tandem::nl::grammar::actions
