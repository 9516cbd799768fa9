// SPDX-License-Identifier: MIT
#pragma once
/// \file The discourse passes that resolve what a command's words refer to (passes 1, 2 and
/// 2b of `nl/grammar/discourse.hpp`, which runs them all in order): `resolve_mentions` (a
/// place said alone takes the verb before it; a pronoun names the nearest fitting mention
/// before it), `expand_quantifiers` ("all four rooms": every place of the noun, less the
/// exceptions; a pronoun bound by the quantifier distributes its clause) and `drop_binders`
/// (the quantifier of "for each room, mop it", which only binds the pronouns).

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/grammar/rules.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

/// Marks a pronoun bound by a quantifier (set by `resolve_mentions`).
inline constexpr const char* bound_marker = "#bound";

/// The places a quantifier ranges over: every place of the vocabulary whose name starts with
/// the noun ("room" -> room1..room4), with a task of the verb when one is given.
inline std::vector<std::string> quantified_places(const Goal& q, const Vocabulary& v) {
  std::vector<std::string> out;
  // A noun no place starts with ("room" in a flat of a bedroom and a study): every place
  // where the verb has a task.
  bool named = false;
  for (const auto& e : v.entries()) {
    const auto w = detail::vocabulary::name_words(e.name);
    named = named || (e.kind == EntryKind::place && !w.empty() && w.front() == q.noun);
  }
  for (const auto& e : v.entries()) {
    if (e.kind != EntryKind::place) continue;
    const auto w = detail::vocabulary::name_words(e.name);
    if (named && (w.empty() || w.front() != q.noun)) continue;
    if (!named && q.verb.empty()) continue;
    if (!q.verb.empty() && tasks_of(v, q.verb, e.name).empty()) continue;
    out.push_back(e.name);
  }
  return out;
}

namespace discourse_detail {

inline std::string task_at(const Vocabulary& v, const std::string& verb, const std::string& place) {
  for (const auto& e : v.entries())
    if (e.kind == EntryKind::task && e.verb == verb && e.place == place) return e.name;
  return {};
}

/// The task whose thing a place's name names as well ("bins": the place, and the rubbish of
/// `trash`; household `task_things`), or empty.
inline std::string task_of_thing_noun(const Vocabulary& v, const std::string& place) {
  std::string said;
  for (const auto& w : detail::vocabulary::name_words(place)) said += (said.empty() ? "" : " ") + w;
  for (const auto& e : v.entries()) {
    if (e.kind != EntryKind::task || e.thing.empty()) continue;
    for (const auto& t : detail::household::task_things)
      if (t.lemma == e.thing)
        for (auto n : detail::vocabulary::alternatives(t.nouns))
          if (n == said) return e.name;
  }
  return {};
}

/// Replaces each goal with `names` of its own in `resolved` by one goal per name (an `all`).
inline void replace_goals(Meaning& m, const std::map<const Goal*, std::vector<Goal>>& resolved) {
  if (Goal* g = m.goal()) {
    auto it = resolved.find(g);
    if (it == resolved.end()) return;
    if (it->second.size() == 1) {
      m = Meaning(it->second.front());
    } else {
      std::vector<Meaning> parts(it->second.begin(), it->second.end());
      m = Meaning(Shape::all, std::move(parts));
    }
    return;
  }
  for (auto& p : m.compound()->parts) replace_goals(p, resolved);
}

}  // namespace discourse_detail

/// Pass 1 (see the file comment).
inline void resolve_mentions(Meaning& m, const Vocabulary& v) {
  using discourse_detail::task_at;
  std::vector<Goal*> goals;
  for_each_goal(m, [&goals](Goal& g) { goals.push_back(&g); });
  std::stable_sort(goals.begin(), goals.end(),
                   [](const Goal* a, const Goal* b) { return a->word < b->word; });
  std::map<const Goal*, std::vector<Goal>> resolved;
  // The tasks said by name, with their places: what "do the driveway" names.
  std::vector<std::pair<std::size_t, const VocabularyEntry*>> said_tasks;
  for (const Goal* g : goals)
    if (const VocabularyEntry* e = v.find(g->name);
        g->ref == Reference::name && e != nullptr && e->kind == EntryKind::task)
      said_tasks.emplace_back(g->word, e);
  std::vector<std::string> last_places;  // the places of the last mention (a list: several)
  std::string last_object, last_verb;
  std::vector<std::string> last_objects;  // the objects of the last mention (a list: several)
  std::size_t last_object_word = static_cast<std::size_t>(-1);
  const Goal* last_quantifier = nullptr;
  std::size_t last_group_word = static_cast<std::size_t>(-1);
  std::size_t last_list = Goal::no_list;
  bool last_was_task = false;  // the last mention named a task
  auto named = [&](const Goal& g) {
    const VocabularyEntry* e = v.find(g.name);
    const EntryKind kind = e != nullptr ? e->kind : g.kind;
    last_was_task = kind == EntryKind::task;
    if (kind == EntryKind::object) {
      last_object = g.name;
      // Objects said together ("the book and the juice") form one group for "them".
      if (g.word <= last_object_word + 3 && last_object_word != static_cast<std::size_t>(-1) &&
          std::find(last_objects.begin(), last_objects.end(), g.name) == last_objects.end())
        last_objects.push_back(g.name);
      else
        last_objects = {g.name};
      last_object_word = g.word;
      return;
    }
    std::string place = g.name;
    if (kind == EntryKind::task) {
      last_verb = e != nullptr ? e->verb : g.verb;
      place = e != nullptr ? e->place : std::string();
    }
    if (place.empty()) return;
    // Mentions said together (a list, "rooms 1 and 2") form one group for "them".
    if ((g.list != Goal::no_list && g.list == last_list) || g.word == last_group_word + 1 ||
        g.word == last_group_word + 2) {
      if (std::find(last_places.begin(), last_places.end(), place) == last_places.end())
        last_places.push_back(place);
    } else {
      last_places = {place};
    }
    last_group_word = g.word;
    last_list = g.list;
    last_quantifier = nullptr;
  };
  for (Goal* g : goals) {
    if (g->ref == Reference::name && g->verb == "=") {
      // A place alone: the verb of the task before it, when it has one here.
      g->verb.clear();
      std::string t = last_verb.empty() ? std::string() : task_at(v, last_verb, g->name);
      // In a list of tasks, a place whose name is also a task's thing ("do the washing, the
      // washing-up and the bins": the bins of `trash`) is that task.
      if (t.empty() && last_was_task) t = discourse_detail::task_of_thing_noun(v, g->name);
      if (!t.empty()) {
        g->name = t;
        g->kind = EntryKind::task;
      }
      named(*g);
      continue;
    }
    if (g->ref == Reference::name) {
      named(*g);
      continue;
    }
    if (g->ref == Reference::quantifier) {
      last_quantifier = g;
      if (!g->verb.empty()) last_verb = g->verb;
      continue;
    }
    // A pronoun.
    if (!g->at.empty()) {
      // A task named by its place: the nearest task said at the place (before it, else
      // after it); none said there: the place's one task, and a refusal when it has several
      // ("do room 1": vacuum it or mop it?).
      const VocabularyEntry* found = nullptr;
      for (const auto& [word, e] : said_tasks)
        if (e->place == g->at && (found == nullptr || word < g->word)) found = e;
      Goal r = *g;
      r.ref = Reference::name;
      r.at.clear();
      std::vector<Goal> out;
      for (const auto& name :
           found != nullptr ? std::vector<std::string>{found->name} : tasks_of(v, "do", g->at)) {
        r.name = name;
        out.push_back(r);
      }
      if (out.empty()) throw Refusal{"no task at " + g->at + " in the vocabulary", g->word};
      if (out.size() > 1)
        throw Refusal{"which task at " + g->at + "? " + std::to_string(out.size()) +
                          " are done there; name the one meant",
                      g->word, true};
      resolved[g] = std::move(out);
      continue;
    }
    if (g->kind == EntryKind::object) {
      if (last_object.empty()) throw Refusal{"\"it\" names no object said before it", g->word};
      Goal r = *g;
      r.ref = Reference::name;
      // "them", "them both": every object of the last group; "it": the last object.
      const bool plural = g->name != "it" && g->name != "that" && g->name != "that one";
      std::vector<Goal> out;
      for (const auto& o : plural ? last_objects : std::vector<std::string>{last_object}) {
        r.name = o;
        out.push_back(r);
      }
      resolved[g] = std::move(out);
      continue;
    }
    if (last_quantifier != nullptr) {
      g->noun = bound_marker;
      continue;
    }
    if (g->kind == EntryKind::task && !g->verb.empty()) {
      // A verb of one task alone in the vocabulary ("rake" of `rake_leaves`): that task, when
      // no place said before has one of the verb.
      bool at_last = false;
      for (const auto& p : last_places) at_last = at_last || !tasks_of(v, g->verb, p).empty();
      std::vector<std::string> only;
      for (const auto& e : v.entries())
        if (e.kind == EntryKind::task && e.verb == g->verb) only.push_back(e.name);
      if (!at_last && only.size() == 1) {
        Goal r = *g;
        r.ref = Reference::name;
        r.name = only.front();
        resolved[g] = {r};
        continue;
      }
    }
    if (last_places.empty())
      throw Refusal{"the pronoun names no place or task said before it", g->word};
    std::vector<Goal> out;
    bool distributive = false;
    for (auto d : detail::vocabulary::alternatives(distributive_pronouns))
      distributive = distributive || g->name == d;
    for (const auto& p : last_places) {
      Goal r = *g;
      r.ref = Reference::name;
      r.distributive = distributive && last_places.size() > 1;
      if (g->kind == EntryKind::task && !g->verb.empty()) {
        // "clean them": each task the verb names there.
        const std::vector<std::string> tasks = tasks_of(v, g->verb, p);
        if (tasks.empty())
          throw Refusal{"no task \"" + g->verb + "\" at " + p + " in the vocabulary", g->word};
        for (const auto& t : tasks) {
          r.name = t;
          out.push_back(r);
        }
        continue;
      }
      r.name = p;
      r.kind = EntryKind::place;
      out.push_back(std::move(r));
    }
    resolved[g] = std::move(out);
  }
  discourse_detail::replace_goals(m, resolved);
}

/// Pass 1b: "vacuum rooms 2 to 4, then mop each of them": a distributive pronoun pairs each
/// place of the list before it with its own step (`F(vacuum_room2 & F mop_room2)`, ...), where
/// "them" puts every mopping after every vacuuming.
inline void distribute_each(Meaning& m, const Vocabulary& v) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  for (auto& p : c->parts) distribute_each(p, v);
  if (c->shape != Shape::sequence) return;
  auto place_of = [&v](const Goal& g) {
    const VocabularyEntry* e = v.find(g.name);
    if (e == nullptr) return std::string();
    return e->kind == EntryKind::task ? e->place : e->name;
  };
  for (std::size_t i = 0; i + 1 < c->parts.size(); ++i) {
    Compound* a = c->parts[i].compound();
    Compound* b = c->parts[i + 1].compound();
    if (a == nullptr || b == nullptr || a->shape != Shape::all || b->shape != Shape::all ||
        a->parts.size() != b->parts.size())
      continue;
    bool paired = true;
    for (std::size_t k = 0; k < a->parts.size() && paired; ++k) {
      const Goal* x = a->parts[k].goal();
      const Goal* y = b->parts[k].goal();
      paired = x != nullptr && y != nullptr && y->distributive && !place_of(*x).empty() &&
               place_of(*x) == place_of(*y);
    }
    if (!paired) continue;
    std::vector<Meaning> pairs;
    for (std::size_t k = 0; k < a->parts.size(); ++k)
      pairs.emplace_back(Shape::sequence,
                         std::vector<Meaning>{std::move(a->parts[k]), std::move(b->parts[k])});
    c->parts[i] = Meaning(Shape::all, std::move(pairs));
    c->parts.erase(c->parts.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  }
  unwrap_single(m);
}

namespace discourse_detail {

inline bool has_quantifier(const Meaning& m) {
  bool q = false;
  for_each_goal(m, [&q](const Goal& g) { q = q || g.ref == Reference::quantifier; });
  return q;
}

inline bool has_bound(const Meaning& m) {
  bool b = false;
  for_each_goal(m, [&b](const Goal& g) { b = b || g.noun == bound_marker; });
  return b;
}

/// The goals for place `p` of a quantifier or a bound pronoun (a general verb: several).
inline std::vector<Goal> at_place(const Goal& g, const std::string& p, const Vocabulary& v) {
  Goal r = g;
  r.ref = Reference::name;
  r.noun.clear();
  r.except.clear();
  if (g.verb.empty()) {
    r.name = p;
    r.kind = EntryKind::place;
    return {r};
  }
  const std::vector<std::string> tasks = tasks_of(v, g.verb, p);
  if (tasks.empty())
    throw Refusal{"no task \"" + g.verb + "\" at " + p + " in the vocabulary", g.word};
  std::vector<Goal> out;
  r.kind = EntryKind::task;
  for (const auto& t : tasks) {
    r.name = t;
    out.push_back(r);
  }
  return out;
}

/// The places of the quantifier in `m` (the first one), checked against its number.
inline std::vector<std::string> places_of(const Goal& q, const Vocabulary& v) {
  std::vector<std::string> all = quantified_places(q, v);
  if (all.empty())
    throw Refusal{"the vocabulary has no place \"" + q.noun + "\"" +
                      (q.verb.empty() ? std::string() : " with a task \"" + q.verb + "\""),
                  q.word};
  if (q.count >= 0 && static_cast<std::size_t>(q.count) != all.size())
    throw Refusal{"the vocabulary has " + std::to_string(all.size()) + " of \"" + q.noun +
                      "\", not " + std::to_string(q.count),
                  q.word, true};
  for (const auto& x : q.except) {
    auto it = std::find(all.begin(), all.end(), x);
    if (it == all.end()) throw Refusal{"the exception " + x + " is not one of them", q.word};
    all.erase(it);
  }
  return all;
}

/// `m` with every quantifier and bound pronoun read at place `p`.
inline Meaning instantiate(Meaning m, const std::string& p, const Vocabulary& v) {
  std::map<const Goal*, std::vector<Goal>> at;
  for_each_goal(m, [&](const Goal& g) {
    if (g.ref == Reference::quantifier || g.noun == bound_marker) at[&g] = at_place(g, p, v);
  });
  replace_goals(m, at);
  return m;
}

inline const Goal* first_quantifier(const Meaning& m) {
  const Goal* q = nullptr;
  for_each_goal(m, [&q](const Goal& g) {
    if (q == nullptr && g.ref == Reference::quantifier) q = &g;
  });
  return q;
}

}  // namespace discourse_detail

/// Pass 2 (see the file comment).
inline void expand_quantifiers(Meaning& m, const Vocabulary& v) {
  using namespace discourse_detail;
  if (!has_quantifier(m)) {
    if (has_bound(m))
      for_each_goal(m, [](const Goal& g) {
        if (g.noun == bound_marker)
          throw Refusal{"the pronoun names nothing said before it", g.word};
      });
    return;
  }
  if (Compound* c = m.compound()) {
    // Distribute here when no one part holds both the quantifier and its bound pronoun.
    bool inside = false;
    for (const auto& p : c->parts) inside = inside || (has_quantifier(p) && has_bound(p));
    if (!inside && has_bound(m)) {
      const std::vector<std::string> places = places_of(*first_quantifier(m), v);
      std::vector<Meaning> each;
      for (const auto& p : places) each.push_back(instantiate(m, p, v));
      m = Meaning(Shape::all, std::move(each));
      return;
    }
    for (auto& p : c->parts) expand_quantifiers(p, v);
    return;
  }
  // A quantifier alone: every place of it.
  const Goal q = *m.goal();
  std::vector<Meaning> each;
  for (const auto& p : places_of(q, v))
    for (auto& g : at_place(q, p, v)) each.emplace_back(std::move(g));
  m = each.size() == 1 ? std::move(each.front()) : Meaning(Shape::all, std::move(each));
}

/// Pass 2b: the quantifier of "for each room, ..." names no goal once expanded: its goals are
/// taken out; a clause of it that is left with nothing (it bound no pronoun: "for each room,
/// do the dishes") is refused.
inline void drop_binders(Meaning& m) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  std::size_t word = 0;
  bool dropped = false;
  std::vector<Meaning> kept;
  for (auto& p : c->parts) {
    if (const Goal* g = p.goal(); g != nullptr && g->binder) {
      word = g->word;
      dropped = true;
      continue;
    }
    drop_binders(p);
    kept.push_back(std::move(p));
  }
  if (dropped && kept.empty())
    throw Refusal{"the quantifier binds no pronoun of the clause after it", word};
  c->parts = std::move(kept);
}

}  // namespace tandem::nl::grammar
