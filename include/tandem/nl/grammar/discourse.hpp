// SPDX-License-Identifier: MIT
#pragma once
/// \file Discourse: named passes over a command's meaning that resolve what a sentence
/// leaves to its context, in this order:
///
/// 1. `resolve_mentions`: a place said alone after a task ("vacuum room 1, then room 2")
///    takes the verb before it; a pronoun names the nearest fitting mention before it ("mop
///    it": the task of the verb mop at the place named last; "drop it": the object named
///    last; "go there": the place); "them" after a list names each of it.
///    `distribute_each` then pairs "each of them" with the place's own step before it.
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
///    place of its place (`lift_likewise` first moves one said in a sequence's last step
///    after the sequence).
/// 5. `set_aside_own_part`: the person's own part ("I will clean them myself") leaves the
///    meaning, once its references are resolved; the reading lists its goals.
/// 6. `order_last`: "do A last" puts A after every other goal of the command.
/// 7. `order_first`: "do A first" said beside other clauses puts A before each of them (as
///    "A before B": `!b U a`); in a sequence it is where it is said.
/// 8. `hoist_keep_outs`: a keep-out said inside a step of a sequence holds the whole time.
/// 9. `chain_steps`: two sequences that share a step (the end of one, the start of the other)
///    are one chain.
///
/// Each pass throws `Refusal` (with the word it is about) when the text gives it nothing to
/// resolve with. Passes 1, 2 and 2b, which resolve references and quantifiers, are in
/// `nl/grammar/discourse_references.hpp`; the passes of order and of the person's own part
/// are here.

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/grammar/discourse_references.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/grammar/rules.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

namespace discourse_detail {

/// The place a clause is about: its first goal's place (a task's place, or a place); with a
/// `noun`, its first place of that noun when it has one ("likewise for room 3" after "go to
/// room 1 avoiding the kitchen" is about room 1, not the kitchen).
inline std::string clause_place(const Meaning& m, const Vocabulary& v,
                                const std::string& noun = {}) {
  std::string place, like;
  for_each_goal(m, [&](const Goal& g) {
    const VocabularyEntry* e = v.find(g.name);
    if (e == nullptr) return;
    const std::string p = e->kind == EntryKind::task    ? e->place
                          : e->kind == EntryKind::place ? e->name
                                                        : "";
    if (place.empty()) place = p;
    if (like.empty() && !noun.empty() && !p.empty() && actions::place_noun_of(p) == noun) like = p;
  });
  return like.empty() ? place : like;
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
  unwrap_single(m);
}

/// Pass 4a: "likewise for room 2" said last in the final step of a sequence ("vacuum room 1,
/// then mop it and the same for room 2") repeats the whole sequence: it leaves the step to
/// follow the sequence.
inline void lift_likewise(Meaning& m) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  for (auto& p : c->parts) lift_likewise(p);
  if (c->shape != Shape::sequence || !c->parts.back().is(Shape::all)) return;
  Compound& step = *c->parts.back().compound();
  if (step.parts.size() < 2 || !step.parts.back().is(Shape::likewise)) return;
  Meaning likewise = std::move(step.parts.back());
  step.parts.pop_back();
  unwrap_single(c->parts.back());
  Meaning sequence = std::move(m);
  m = Meaning(Shape::all, {std::move(sequence), std::move(likewise)});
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
    if (i == 0) throw Refusal{"\"the same\" repeats nothing said before it", word, true};
    // "bring the book to desk A; do the same with the cup": the clause before with the cup in
    // place of its object.
    bool objects = true;
    for_each_goal(part, [&](const Goal& g) {
      const VocabularyEntry* e = v.find(g.name);
      objects = objects && e != nullptr && e->kind == EntryKind::object;
    });
    if (objects) {
      std::string object;
      for_each_goal(c->parts[i - 1], [&](const Goal& g) {
        const VocabularyEntry* e = v.find(g.name);
        if (object.empty() && e != nullptr && e->kind == EntryKind::object) object = g.name;
      });
      if (object.empty()) throw Refusal{"the clause before \"the same\" names no object", word};
      const Meaning before = c->parts[i - 1];
      std::vector<Meaning> copies;
      for_each_goal(part, [&](const Goal& g) {
        Meaning copy = before;
        for_each_goal(copy, [&](Goal& x) {
          if (x.name == object) x.name = g.name;
          x.word = g.word;
        });
        copies.push_back(std::move(copy));
      });
      part =
          copies.size() == 1 ? std::move(copies.front()) : Meaning(Shape::all, std::move(copies));
      continue;
    }
    std::string noun;  // the noun of the places said ("room" of "likewise for room 3")
    for_each_goal(part, [&noun](const Goal& g) { noun = actions::place_noun_of(g.name); });
    const std::string from = clause_place(c->parts[i - 1], v, noun);
    if (from.empty()) throw Refusal{"the clause before \"the same\" names no place", word};
    // The clauses before it about the same place, all of them ("room 1 needs vacuuming and
    // mopping; do not mop it until it has been vacuumed. Likewise for room 3").
    std::size_t first = i - 1;
    while (first > 0 && !c->parts[first - 1].is(Shape::likewise) &&
           clause_place(c->parts[first - 1], v, noun) == from)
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
    throw Refusal{"\"the same\" repeats nothing said before it", word, true};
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
    c->parts = std::move(kept);
    unwrap_single(x);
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

/// Pass 8: a keep-out said inside a step of a sequence ("do the dishes, then take the rubbish
/// out and keep out of room 4") holds the whole time, as "do A while keeping out of K" does
/// (`G !k` beside the sequence, not after its step); a reaction's keep-outs stay its own.
inline void hoist_keep_outs(Meaning& m) {
  std::vector<Meaning> hoisted;
  auto walk = [&hoisted](auto&& self, Meaning& x, bool in_sequence) -> bool {  // true: taken out
    Compound* c = x.compound();
    if (c == nullptr) return false;
    if (c->shape == Shape::avoid) return in_sequence;
    if (c->shape == Shape::reaction || c->shape == Shape::condition) return false;
    const bool inner = in_sequence || c->shape == Shape::sequence;
    std::vector<bool> out;
    for (auto& p : c->parts) out.push_back(self(self, p, inner));
    if (std::all_of(out.begin(), out.end(), [](bool b) { return b; }))
      return false;  // nothing but keep-outs: left as said
    std::vector<Meaning> kept;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i])
        hoisted.push_back(std::move(c->parts[i]));
      else
        kept.push_back(std::move(c->parts[i]));
    }
    c->parts = std::move(kept);
    unwrap_single(x);
    return false;
  };
  walk(walk, m, false);
  if (hoisted.empty()) return;
  if (!m.is(Shape::all)) {
    Meaning rest = std::move(m);
    m = Meaning(Shape::all, {std::move(rest)});
  }
  for (auto& h : hoisted) m.compound()->parts.push_back(std::move(h));
}

/// Pass 9: "after the laundry, do the dishes; after the dishes, the trash": a step that ends
/// one sequence and starts another is one step, so the two are one chain (`F(l & F(d & F t))`,
/// not `F(l & F d) & F(d & F t)`); a delivery's own sequence is no such step.
inline void chain_steps(Meaning& m) {
  Compound* c = m.compound();
  if (c == nullptr) return;
  for (auto& p : c->parts) chain_steps(p);
  if (c->shape != Shape::all) return;
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < c->parts.size() && !merged; ++i)
      for (std::size_t j = 0; j < c->parts.size() && !merged; ++j) {
        if (i == j || !c->parts[i].is(Shape::sequence) || !c->parts[j].is(Shape::sequence))
          continue;
        Compound& a = *c->parts[i].compound();
        Compound& b = *c->parts[j].compound();
        if (a.delivery || b.delivery) continue;
        const Goal* last = a.parts.back().goal();
        const Goal* first = b.parts.front().goal();
        if (last == nullptr || first == nullptr || last->name != first->name) continue;
        for (std::size_t k = 1; k < b.parts.size(); ++k) a.parts.push_back(std::move(b.parts[k]));
        c->parts.erase(c->parts.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
  }
  unwrap_single(m);
}

/// Every pass, in order; returns the goals of the person's own part (`set_aside_own_part`).
inline std::vector<std::string> resolve_discourse(Meaning& m, const Vocabulary& v) {
  resolve_mentions(m, v);
  distribute_each(m, v);
  expand_quantifiers(m, v);
  drop_binders(m);
  order_returns(m, v);
  twice_in_a_row(m);
  lift_likewise(m);
  repeat_likewise(m, v);
  std::vector<std::string> own = set_aside_own_part(m);
  order_last(m);
  order_first(m, v);
  hoist_keep_outs(m);
  chain_steps(m);
  return own;
}

}  // namespace tandem::nl::grammar
