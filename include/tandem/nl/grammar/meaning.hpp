// SPDX-License-Identifier: MIT
#pragma once
/// \file The typed meaning of a command (the grammar's intermediate form) and the one
/// function from it to a formula.
///
/// | node        | English                                   | formula                         |
/// |-------------|-------------------------------------------|---------------------------------|
/// | Goal        | "vacuum room 1", "go to the hall"         | `F p`                           |
/// | Sequence    | "A, then B", "after A, B", "take X to Y"  | `F(a & F b)` (a set: each one)  |
/// | All         | "A and B", two sentences                  | `F a & F b`                     |
/// | Any         | "A or B"                                  | `F a \| F b`                    |
/// | Order       | "A before B", "B only after A"            | `(!b U a) & F b`                |
/// | Avoid       | "never enter K", "stay out of K"          | `G !k`                          |
/// | AvoidUntil  | "keep out of K until A", "on the way"     | `!k U a`                        |
/// | Reaction    | "whenever A, B", "if A, B"                | `G(a -> F b)`                   |
/// | Condition   | "if A, B" (the second reading)            | `F a -> F(a & F b)`             |
/// | Last        | "do A last"                               | `F(b & F a)` for each other b   |
/// | Own         | "I will clean them myself"                | none: the person's own part     |
/// | Count       | "vacuum room 3 twice", "at least 3 times" | `F(a & (a U (!a & F a)))` ...   |
/// | Repeat      | "mop room 1 again and again, forever"     | `G F a`                         |
/// | First       | "do A first" beside other clauses         | A before each (`order_first`)   |
///
/// Before the discourse passes (`nl/grammar/discourse.hpp`) a goal may still be a
/// reference ("mop it": a task of the verb mop at a place named before), a quantifier ("all
/// four rooms") or a clause repeated for other places ("likewise for room 4"); after them
/// every goal names one proposition.
///
/// The person's own part ("Do not enter room 1 or room 2, I will clean them myself") says
/// who does some work; a command is the team's task and does not say who does what (that
/// is the preference's job), so the pass `set_aside_own_part` takes it out of the meaning
/// after its references are resolved, and the reading lists it (`Reading::persons_part`).

#include <cstddef>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

/// What a goal refers to before the discourse passes resolve it.
enum class Reference {
  name,        ///< a proposition of the vocabulary (`name`)
  pronoun,     ///< "it", "them", "there": the nearest fitting mention before
  quantifier,  ///< "all four rooms", "each room": every place of a kind (`noun`), less `except`
};

/// One proposition to make true (a task done, a place visited, an object picked up).
struct Goal {
  Reference ref = Reference::name;
  EntryKind kind = EntryKind::place;
  std::string name;                 ///< the proposition (Reference::name)
  std::string verb;                 ///< a task's verb when given ("mop it", "vacuum all rooms")
  std::string noun;                 ///< quantifier: the place noun ("room")
  int count = -1;                   ///< quantifier: the number said ("all four"), or -1
  bool each = false;                ///< quantifier: "each"/"every" (binds a later pronoun)
  std::vector<std::string> except;  ///< quantifier: the places left out
  std::size_t word = 0;             ///< where it was said (word index), for references
  bool returns = false;             ///< a return to a place said before ("come back to room 1")
  /// "for each room, vacuum it": the quantifier binds the pronouns of its clause and names no
  /// goal itself (taken out by the discourse pass `drop_binders` once expanded).
  bool binder = false;
  bool again = false;  ///< said "again" ("vacuum it again"): also `returns`
  /// Resolved from a distributive pronoun ("each of them"): one per place of the list it names
  /// (paired with that place's step before it by the discourse pass `distribute_each`).
  bool distributive = false;
  /// A task named by its place alone ("do the driveway"): the task said elsewhere in the
  /// command at this place (a reference, resolved by `resolve_mentions`).
  std::string at;
  /// The first word of the list it was said in ("room 1 or room 2"), or `no_list`: the
  /// mentions of one list are one group for "them".
  std::size_t list = no_list;
  static constexpr std::size_t no_list = static_cast<std::size_t>(-1);
};

struct Meaning;

/// Kinds of composite meaning (see the file comment).
enum class Shape {
  sequence,
  all,
  any,
  order,
  avoid,
  avoid_until,
  reaction,
  condition,
  last,
  likewise,
  own,
  count,
  repeat,
  first
};

/// A composite meaning: `parts` in the order the shape reads them (order: first, then
/// second; avoid_until: the place avoided, then what ends it; reaction: trigger, response;
/// likewise: the places the clause before is repeated for; own: what the person does;
/// count: the goals each done at least `count` times; repeat: the goals done again and again).
struct Compound {
  Shape shape = Shape::all;
  std::vector<Meaning> parts;
  int count = 0;  ///< Shape::count: how many separate times, at least
  /// Shape::last: after the goals said just before it only ("last, after both of those"),
  /// not after every goal of the command.
  bool after_those = false;
  /// Shape::sequence: a delivery (the object, then the place), not steps said in order.
  bool delivery = false;
};

/// A meaning: a goal or a compound.
struct Meaning {
  std::variant<Goal, Compound> node;

  Meaning() = default;
  Meaning(Goal g) : node(std::move(g)) {}      // NOLINT(google-explicit-constructor)
  Meaning(Compound c) : node(std::move(c)) {}  // NOLINT(google-explicit-constructor)
  Meaning(Shape s, std::vector<Meaning> parts) : node(Compound{s, std::move(parts)}) {}

  const Goal* goal() const { return std::get_if<Goal>(&node); }
  Goal* goal() { return std::get_if<Goal>(&node); }
  const Compound* compound() const { return std::get_if<Compound>(&node); }
  Compound* compound() { return std::get_if<Compound>(&node); }
  bool is(Shape s) const { return compound() != nullptr && compound()->shape == s; }
};

/// A list or a sequence of one part is that part: `m` becomes it (a pass that takes parts out
/// of a list or a sequence leaves none of one part).
inline void unwrap_single(Meaning& m) {
  Compound* c = m.compound();
  if (c == nullptr || c->parts.size() != 1 ||
      (c->shape != Shape::all && c->shape != Shape::sequence))
    return;
  Meaning only = std::move(c->parts.front());
  m = std::move(only);
}

/// Calls `f(goal)` on every goal of `m`, in the order said.
template <class F>
void for_each_goal(Meaning& m, F&& f) {
  if (Goal* g = m.goal()) return f(*g);
  for (auto& p : m.compound()->parts) for_each_goal(p, f);
}
template <class F>
void for_each_goal(const Meaning& m, F&& f) {
  if (const Goal* g = m.goal()) return f(*g);
  for (const auto& p : m.compound()->parts) for_each_goal(p, f);
}

/// A short readable form ("seq(vacuum_room1, mop_room1)"), for tests and messages.
inline std::string to_string(const Meaning& m) {
  if (const Goal* g = m.goal()) {
    if (g->ref == Reference::name) return g->name;
    if (g->ref == Reference::pronoun) return "ref(" + g->verb + ")";
    return "all(" + g->verb + " " + g->noun + ")";
  }
  static const char* names[] = {"seq",   "and",      "or",        "order", "avoid",
                                "until", "reaction", "condition", "last",  "likewise",
                                "own",   "count",    "repeat"};
  std::string s = names[static_cast<int>(m.compound()->shape)];
  if (m.is(Shape::count)) s += std::to_string(m.compound()->count);
  s += "(";
  for (std::size_t i = 0; i < m.compound()->parts.size(); ++i)
    s += (i ? ", " : "") + to_string(m.compound()->parts[i]);
  return s + ")";
}

// Implementation

namespace meaning_detail {

using ltl::Formula;

inline Formula to_formula_impl(const Meaning& m);

inline Formula ap(const Goal& g) { return Formula::ap(g.name); }

/// `a` made true at least `n` separate times (a stretch of `a`, then `!a`, then `a` again),
/// and `rest` after the last: `F(a & (a U (!a & F a)))` for twice, as the explanations and
/// Lang2LTL write it.
inline Formula at_least(const Formula& a, int n, const Formula& rest = Formula::tt()) {
  if (n <= 1) return ltl::finally(a & rest);
  return ltl::finally(a & ltl::until(a, (!a) & at_least(a, n - 1, rest)));
}

/// The goals of `m` done "at once" as one step of a sequence (the props it makes true).
inline void step_props(const Meaning& m, std::vector<Formula>& out) {
  for_each_goal(m, [&out](const Goal& g) { out.push_back(ap(g)); });
}

/// The props that start `m`: a sequence's first step's, each part's of a set.
inline void first_props(const Meaning& m, std::vector<Formula>& out) {
  if (m.is(Shape::sequence)) return first_props(m.compound()->parts.front(), out);
  if (m.is(Shape::all) || m.is(Shape::any)) {
    for (const auto& p : m.compound()->parts) first_props(p, out);
    return;
  }
  step_props(m, out);
}

/// `m`, and then `rest` (a formula that must hold after `m` is done).
inline Formula then(const Meaning& m, Formula rest) {
  if (const Goal* g = m.goal()) return ltl::finally(ap(*g) & rest);
  const Compound& c = *m.compound();
  switch (c.shape) {
    case Shape::sequence: {
      for (std::size_t i = c.parts.size(); i-- > 0;) rest = then(c.parts[i], rest);
      return rest;
    }
    case Shape::all: {
      std::vector<Formula> fs;
      for (const auto& p : c.parts) fs.push_back(then(p, rest));
      return ltl::conjunction(fs);
    }
    case Shape::any: {
      std::vector<Formula> fs;
      for (const auto& p : c.parts) fs.push_back(then(p, rest));
      return ltl::disjunction(fs);
    }
    case Shape::count: {
      std::vector<Formula> fs;
      for_each_goal(c.parts[0],
                    [&](const Goal& g) { fs.push_back(at_least(ap(g), c.count, rest)); });
      return ltl::conjunction(fs);
    }
    default:
      break;
  }
  return to_formula_impl(m) & rest;
}

}  // namespace meaning_detail

/// The formula of a resolved meaning (every goal names a proposition).
inline ltl::Formula to_formula(const Meaning& m) { return meaning_detail::to_formula_impl(m); }

namespace meaning_detail {

inline Formula to_formula_impl(const Meaning& m) {
  if (m.goal() != nullptr) return then(m, Formula::tt());
  const Compound& c = *m.compound();
  auto props = [](const Meaning& part) {
    std::vector<Formula> ps;
    step_props(part, ps);
    return ps;
  };
  switch (c.shape) {
    case Shape::sequence:
    case Shape::all:
    case Shape::any:
      return then(m, Formula::tt());
    case Shape::order: {
      // "A before B": B does not start until A, and both are done: (!b U a) for each a of A
      // and each first step b of B ("take the towel there": picking it up), and B as said.
      std::vector<Formula> fs;
      const auto firsts = props(c.parts[0]);
      std::vector<Formula> starts;
      first_props(c.parts[1], starts);
      for (const auto& b : starts)
        for (const auto& a : firsts) fs.push_back(ltl::until(!b, a));
      fs.push_back(to_formula_impl(c.parts[1]));
      fs.push_back(to_formula_impl(c.parts[0]));
      return ltl::conjunction(fs);
    }
    case Shape::avoid: {
      // "never visit b, c or a": none of them.
      std::vector<Formula> fs;
      for (const auto& p : props(c.parts[0])) fs.push_back(ltl::globally(!p));
      return ltl::conjunction(fs);
    }
    case Shape::avoid_until: {
      // "keep out of K until A": !k U a (every a; the goals of A are done).
      std::vector<Formula> fs;
      const auto ends = props(c.parts[1]);
      for (const auto& k : props(c.parts[0]))
        for (const auto& a : ends) fs.push_back(ltl::until(!k, a));
      return ltl::conjunction(fs);
    }
    case Shape::reaction: {
      // "whenever A, B": each time a trigger holds, the response follows.
      std::vector<Formula> fs;
      const Formula response = to_formula_impl(c.parts[1]);
      for (const auto& a : props(c.parts[0]))
        fs.push_back(ltl::globally(ltl::implies(a, response)));
      return ltl::conjunction(fs);
    }
    case Shape::condition:
      // "if A, B" read once: if A is ever done, B after it.
      return ltl::implies(to_formula_impl(c.parts[0]),
                          then(c.parts[0], to_formula_impl(c.parts[1])));
    case Shape::last: {
      // parts[0] done last: after each goal of parts[1].
      std::vector<Formula> fs;
      for (const auto& b : props(c.parts[1]))
        fs.push_back(ltl::finally(b & then(c.parts[0], Formula::tt())));
      if (fs.empty()) fs.push_back(to_formula_impl(c.parts[0]));
      return ltl::conjunction(fs);
    }
    case Shape::count:
      return then(m, Formula::tt());
    case Shape::repeat: {
      std::vector<Formula> fs;
      for (const auto& p : props(c.parts[0])) fs.push_back(ltl::globally(ltl::finally(p)));
      return ltl::conjunction(fs);
    }
    case Shape::first:  // placed by the discourse passes; alone, just its part
      return to_formula_impl(c.parts[0]);
    case Shape::likewise:
    case Shape::own:  // set aside by the discourse passes before a formula is made
      break;
  }
  return Formula::tt();
}

}  // namespace meaning_detail

}  // namespace tandem::nl::grammar
