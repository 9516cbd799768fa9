// SPDX-License-Identifier: MIT
#pragma once
/// \file Discourse: named passes over a command's meaning that resolve what a sentence
/// leaves to its context, in this order:
///
/// 1. `resolve_mentions`: a place said alone after a task ("vacuum room 1, then room 2")
///    takes the verb before it; a pronoun names the nearest fitting mention before it ("mop
///    it": the task of the verb mop at the place named last; "drop it": the object named
///    last; "go there": the place); "them" after a list names each of it.
/// 2. `expand_quantifiers`: "all four rooms" is every place of the noun (the number must
///    agree), less the exceptions; a pronoun bound by a quantifier ("vacuum each room, then
///    mop it") distributes the clause that holds both over the places.
///    `drop_binders` then takes out the quantifier of "for each room, mop it", which only
///    binds the pronouns.
/// 3. `order_returns`: a return to a place ("..., and then come back to the kitchen") or a
///    goal said again ("..., then do the dishes again") says the place was left, or the goal
///    done, before what comes between: in a sequence, an earlier set of steps that names it
///    ("visit the kitchen, go to the hall") does it first. `twice_in_a_row` then reads a
///    goal said again right after itself as done twice.
/// 4. `repeat_likewise`: "likewise for room 4" repeats the clause before it with room 4 in
///    place of its place.
/// 5. `set_aside_own_part`: the person's own part ("I will clean them myself") leaves the
///    meaning, once its references are resolved; the reading lists its goals.
/// 6. `order_last`: "do A last" puts A after every other goal of the command.
/// 7. `order_first`: "do A first" said beside other clauses puts A before each of them (as
///    "A before B": `!b U a`); in a sequence it is where it is said.
///
/// Each pass throws `Refusal` (with the word it is about) when the text gives it nothing to
/// resolve with.

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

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
  auto named = [&](const Goal& g) {
    const VocabularyEntry* e = v.find(g.name);
    const EntryKind kind = e != nullptr ? e->kind : g.kind;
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
      const std::string t = last_verb.empty() ? std::string() : task_at(v, last_verb, g->name);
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
      // after it); none said there: every task of the place ("do room 1").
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
    for (const auto& p : last_places) {
      Goal r = *g;
      r.ref = Reference::name;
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

namespace discourse_detail {

/// The place a clause is about: its first goal's place (a task's place, or a place).
inline std::string clause_place(const Meaning& m, const Vocabulary& v) {
  std::string place;
  for_each_goal(m, [&](const Goal& g) {
    if (!place.empty()) return;
    const VocabularyEntry* e = v.find(g.name);
    if (e == nullptr) return;
    place = e->kind == EntryKind::task ? e->place : e->kind == EntryKind::place ? e->name : "";
  });
  return place;
}

/// `m` with place `from` replaced by `to` (and each task at `from` by its verb at `to`).
inline Meaning moved(Meaning m, const std::string& from, const std::string& to, const Vocabulary& v,
                     std::size_t word) {
  for_each_goal(m, [&](Goal& g) {
    const VocabularyEntry* e = v.find(g.name);
    if (e == nullptr) return;
    if (e->kind == EntryKind::place && e->name == from) g.name = to;
    if (e->kind == EntryKind::task && e->place == from) {
      const std::string t = task_at(v, e->verb, to);
      if (t.empty())
        throw Refusal{"no task \"" + e->verb + "\" at " + to + " in the vocabulary", word};
      g.name = t;
    }
    g.word = word;
  });
  return m;
}

}  // namespace discourse_detail

namespace discourse_detail {

/// Whether `m` is a goal at `place` said before a return to it (the place, or a task there).
inline bool at_place_before(const Meaning& m, const std::string& place, const Vocabulary& v) {
  const Goal* g = m.goal();
  if (g == nullptr || g->returns) return false;
  if (g->name == place) return true;
  const VocabularyEntry* e = v.find(g->name);
  return e != nullptr && e->kind == EntryKind::task && e->place == place;
}

}  // namespace discourse_detail

/// Pass 3 (see the file comment).
inline void order_returns(Meaning& m, const Vocabulary& v) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  for (auto& p : c->parts) order_returns(p, v);
  if (c->shape != Shape::sequence) return;
  for (std::size_t i = 1; i < c->parts.size(); ++i) {
    const Goal* r = c->parts[i].goal();
    if (r == nullptr || !r->returns) continue;
    const std::string place = r->name;
    for (std::size_t j = i; j-- > 0;) {
      if (discourse_detail::at_place_before(c->parts[j], place, v)) break;  // already first
      Compound* set = c->parts[j].compound();
      if (set == nullptr || set->shape != Shape::all) continue;
      auto at = std::find_if(set->parts.begin(), set->parts.end(), [&](const Meaning& x) {
        return discourse_detail::at_place_before(x, place, v);
      });
      if (at == set->parts.end()) continue;
      Meaning first = std::move(*at);
      set->parts.erase(at);
      Meaning rest =
          set->parts.size() == 1 ? std::move(set->parts.front()) : std::move(c->parts[j]);
      c->parts[j] = std::move(first);
      c->parts.insert(c->parts.begin() + static_cast<std::ptrdiff_t>(j) + 1, std::move(rest));
      ++i;
      break;
    }
  }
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

/// Pass 3b: a goal said again right after itself ("vacuum room 1, then vacuum it again"): done twice,
/// two separate times (as a count says it), not once read twice.
inline void twice_in_a_row(Meaning& m) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  for (auto& p : c->parts) twice_in_a_row(p);
  if (c->shape != Shape::sequence) return;
  for (std::size_t i = 1; i < c->parts.size(); ++i) {
    const Goal* r = c->parts[i].goal();
    const Goal* before = c->parts[i - 1].goal();
    if (r == nullptr || before == nullptr || !r->again || r->name != before->name) continue;
    Meaning twice(Shape::count, {std::move(c->parts[i - 1])});
    twice.compound()->count = 2;
    c->parts[i - 1] = std::move(twice);
    c->parts.erase(c->parts.begin() + static_cast<std::ptrdiff_t>(i));
    --i;
  }
  if (c->parts.size() == 1) {
    Meaning only = std::move(c->parts.front());
    m = std::move(only);
  }
}

/// Pass 4 (see the file comment).
inline void repeat_likewise(Meaning& m, const Vocabulary& v) {
  using namespace discourse_detail;
  Compound* c = m.compound();
  if (c == nullptr) return;
  for (std::size_t i = 0; i < c->parts.size(); ++i) {
    Meaning& part = c->parts[i];
    if (!part.is(Shape::likewise)) {
      repeat_likewise(part, v);
      continue;
    }
    std::size_t word = 0;
    for_each_goal(part, [&word](const Goal& g) { word = g.word; });
    if (i == 0) throw Refusal{"\"the same\" repeats nothing said before it", word};
    const std::string from = clause_place(c->parts[i - 1], v);
    if (from.empty()) throw Refusal{"the clause before \"the same\" names no place", word};
    // The clauses before it about the same place, all of them ("room 1 needs vacuuming and
    // mopping; do not mop it until it has been vacuumed. Likewise for room 3").
    std::size_t first = i - 1;
    while (first > 0 && !c->parts[first - 1].is(Shape::likewise) &&
           clause_place(c->parts[first - 1], v) == from)
      --first;
    std::vector<Meaning> run(c->parts.begin() + static_cast<std::ptrdiff_t>(first),
                             c->parts.begin() + static_cast<std::ptrdiff_t>(i));
    const Meaning before = run.size() == 1 ? run.front() : Meaning(Shape::all, std::move(run));
    std::vector<Meaning> copies;
    for_each_goal(part,
                  [&](const Goal& g) { copies.push_back(moved(before, from, g.name, v, g.word)); });
    part = copies.size() == 1 ? std::move(copies.front()) : Meaning(Shape::all, std::move(copies));
  }
  if (c->shape == Shape::likewise) {
    std::size_t word = 0;
    for_each_goal(m, [&word](const Goal& g) { word = g.word; });
    throw Refusal{"\"the same\" repeats nothing said before it", word};
  }
}

/// Pass 6 (see the file comment). One "last" said as a clause of the command is done after
/// the rest of it, as the rest is ordered ("mop room 3 first, then water the plants, and
/// vacuum room 4 last": in that order); otherwise after each other goal.
inline void order_last(Meaning& m) {
  // "A last, after both of those": A after the goals said just before it (the step before it
  // in a sequence; in a list the parts before it, or the last step of the one sequence).
  if (Compound* c = m.compound();
      c != nullptr && (c->shape == Shape::all || c->shape == Shape::sequence)) {
    for (std::size_t i = 1; i < c->parts.size(); ++i) {
      Compound* l = c->parts[i].compound();
      if (l == nullptr || l->shape != Shape::last || !l->after_those) continue;
      Meaning those;
      if (c->shape == Shape::sequence)
        those = c->parts[i - 1];
      else if (i == 1 && c->parts[0].is(Shape::sequence))
        those = c->parts[0].compound()->parts.back();
      else
        those = Meaning(Shape::all,
                        std::vector<Meaning>(c->parts.begin(),
                                             c->parts.begin() + static_cast<std::ptrdiff_t>(i)));
      Meaning a = std::move(l->parts[0]);
      c->parts.erase(c->parts.begin() + static_cast<std::ptrdiff_t>(i));
      Meaning rest = c->parts.size() == 1 ? std::move(c->parts.front()) : std::move(m);
      m = Meaning(Shape::all,
                  {std::move(rest), Meaning(Shape::sequence, {std::move(those), std::move(a)})});
      order_last(m);
      return;
    }
  }
  if (Compound* c = m.compound();
      c != nullptr && (c->shape == Shape::all || c->shape == Shape::sequence)) {
    std::size_t lasts = 0, at = 0;
    for (std::size_t i = 0; i < c->parts.size(); ++i)
      if (c->parts[i].is(Shape::last)) {
        ++lasts;
        at = i;
      }
    bool nested = false;
    for (const auto& p : c->parts) {
      if (p.is(Shape::last)) continue;
      auto find = [&nested](auto&& self, const Meaning& x) -> void {
        if (x.is(Shape::last)) nested = true;
        if (const Compound* cc = x.compound())
          for (const auto& q : cc->parts) self(self, q);
      };
      find(find, p);
    }
    if (lasts == 1 && !nested && c->parts.size() > 1 &&
        (c->shape == Shape::all || at + 1 == c->parts.size())) {
      Meaning last = std::move(c->parts[at].compound()->parts[0]);
      c->parts.erase(c->parts.begin() + static_cast<std::ptrdiff_t>(at));
      Meaning rest = c->parts.size() == 1 ? std::move(c->parts.front()) : std::move(m);
      m = Meaning(Shape::sequence, {std::move(rest), std::move(last)});
      return;
    }
  }
  std::vector<Meaning*> lasts;
  auto find = [&lasts](auto&& self, Meaning& x) -> void {
    if (x.is(Shape::last)) lasts.push_back(&x);
    if (Compound* c = x.compound())
      for (auto& p : c->parts) self(self, p);
  };
  find(find, m);
  for (Meaning* l : lasts) {
    std::vector<std::string> mine;
    for_each_goal(*l, [&mine](const Goal& g) { mine.push_back(g.name); });
    std::vector<Meaning> others;
    for_each_goal(m, [&](const Goal& g) {
      if (std::find(mine.begin(), mine.end(), g.name) == mine.end()) others.emplace_back(g);
    });
    l->compound()->parts.resize(1);
    l->compound()->parts.emplace_back(Shape::all, std::move(others));
  }
}

/// Pass 5 (see the file comment): the goals of the person's own part, in the order said.
/// Throws `Refusal` when nothing is left for the robots.
inline std::vector<std::string> set_aside_own_part(Meaning& m) {
  std::vector<std::string> own;
  std::size_t word = 0;
  auto drop = [&](auto&& self, Meaning& x) -> bool {  // true: remove x from its parent
    if (x.is(Shape::own)) {
      for_each_goal(x, [&](const Goal& g) {
        own.push_back(g.name);
        word = g.word;
      });
      return true;
    }
    Compound* c = x.compound();
    if (c == nullptr) return false;
    std::vector<Meaning> kept;
    for (auto& p : c->parts)
      if (!self(self, p)) kept.push_back(std::move(p));
    if (kept.empty()) return true;
    if (kept.size() == c->parts.size()) {
      c->parts = std::move(kept);
      return false;
    }
    // A part left out of a list or a sequence: the rest keeps its shape (one part: itself).
    if (kept.size() == 1 && (c->shape == Shape::all || c->shape == Shape::sequence)) {
      Meaning only = std::move(kept.front());
      x = std::move(only);
    } else {
      c->parts = std::move(kept);
    }
    return false;
  };
  if (drop(drop, m))
    throw Refusal{
        "the command says only what you will do yourself: nothing is left for the "
        "robots (say who does what as a preference)",
        word, true};
  return own;
}

/// Pass 7 (see the file comment). A first task of a place goes before the clauses about that
/// place ("vacuum room 3 and mop it, the vacuuming first; the same for room 4"), one without
/// a place before every other clause.
inline void order_first(Meaning& m, const Vocabulary& v) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  if (c->shape == Shape::first) {
    Meaning inner = std::move(c->parts[0]);
    m = std::move(inner);
    order_first(m, v);
    return;
  }
  if (c->shape == Shape::all && c->parts.size() > 1) {
    std::size_t firsts = 0, at = 0;
    for (std::size_t i = 0; i < c->parts.size(); ++i)
      if (c->parts[i].is(Shape::first)) {
        ++firsts;
        at = i;
      }
    if (firsts == 1) {
      Meaning a = std::move(c->parts[at].compound()->parts[0]);
      c->parts.erase(c->parts.begin() + static_cast<std::ptrdiff_t>(at));
      order_first(a, v);
      for (auto& p : c->parts) order_first(p, v);
      const std::string place = discourse_detail::clause_place(a, v);
      std::vector<Meaning> later;
      for (const auto& p : c->parts)
        if (place.empty() || discourse_detail::clause_place(p, v) == place) later.push_back(p);
      // Every goal of the later clauses after A; the clauses keep their own shape beside.
      if (!later.empty()) {
        Meaning after_a =
            later.size() == 1 ? std::move(later.front()) : Meaning(Shape::all, std::move(later));
        c->parts.emplace_back(Shape::order, std::vector<Meaning>{std::move(a), std::move(after_a)});
      } else {
        c->parts.push_back(std::move(a));
      }
      return;
    }
  }
  for (auto& p : c->parts) order_first(p, v);
}

/// Every pass, in order; returns the goals of the person's own part (`set_aside_own_part`).
inline std::vector<std::string> resolve_discourse(Meaning& m, const Vocabulary& v) {
  resolve_mentions(m, v);
  expand_quantifiers(m, v);
  drop_binders(m);
  order_returns(m, v);
  twice_in_a_row(m);
  repeat_likewise(m, v);
  std::vector<std::string> own = set_aside_own_part(m);
  order_last(m);
  order_first(m, v);
  return own;
}

}  // namespace tandem::nl::grammar
