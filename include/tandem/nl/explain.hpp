// SPDX-License-Identifier: MIT
#pragma once
/// \file `nl::explain`: a formula read back in plain English over the vocabulary's own
/// words, so a person can confirm what the robots will do before they start
/// ("vacuum room 1 before you mop room 1; never enter the kitchen").
///
/// The reading is a restatement in the person's own voice: a command is said as the person
/// would give it, a preference as the person would state it ("I'll do the dishes myself").
/// So it can be checked twice over: a person reads it, and a translator reads it back to
/// the same meaning (the round-trip tests do this on every formula of the development sets).
///
/// A command formula is taken apart at its top-level `&`, and each part is read by the
/// first construction of the household conventions (`shared/notes/household-semantics.md`)
/// and of the navigation patterns that it fits:
///
/// | parts                                         | read as                                   |
/// |-----------------------------------------------|-------------------------------------------|
/// | `F A`                                         | do A (a place: go to it; an object: pick it up) |
/// | `F(A & F(B & F C))`                           | A, then B, then C                         |
/// | `F(X & F Y)`, X an object, Y a place          | take X to Y (several objects to one place together) |
/// | `F A & F B`                                   | A and B, in any order                     |
/// | `(!B U A) & F B`, chains of them              | A before B (and B before C ...)           |
/// | `!B U (B U (!B U A))` beside such a chain     | ... without doing any of them twice       |
/// | `!K U A`                                      | keep out of K until A (a task: do not K until A) |
/// | `G !K`                                        | never enter K                             |
/// | `G(A -> F B)`, `G(A -> X B)`                  | whenever A, B afterwards / at the next step |
/// | `G(A -> X G !B)`                              | once A is done, never B again             |
/// | `G(A <-> X B)`                                | B right after A, and only right after A   |
/// | `G F A`                                       | A again and again, forever                |
/// | `A U B`                                       | stay at A until B                         |
/// | counting visits (`F(a & (a U (!a & F a)))`, its negation) | A at least / at most / exactly N times |
///
/// A part no construction fits is read literally, operator by operator ("at some point
/// (...)", "at every step (...)", "(...) until (...)"), and counted in
/// `Explanation::literal_clauses`: such a reading is exact but may not read back.
/// A preference (a conjunction of task literals) is read task by task: `t` "you do t",
/// `!t` "I'll do t myself".
///
/// Words come from the vocabulary: a place's first phrase, with "the" unless it ends in a
/// number or a letter ("the kitchen", "room 1", "desk A"); a task's verb and place ("mop the
/// kitchen"), else its first phrase that does something to "the" thing ("do the dishes",
/// "take out the trash"); an object's noun ("the book"). A name the vocabulary does not
/// have is read as a place named by its words.

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/detail/explain_shapes.hpp>
#include <tandem/nl/detail/explain_words.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl {

/// A formula in plain English.
struct Explanation {
  std::string text;                  ///< the clauses joined by "; "
  std::vector<std::string> clauses;  ///< one per requirement, in reading order
  /// Clauses read literally, operator by operator (no construction fits them).
  std::size_t literal_clauses = 0;
};

/// `f` in plain English over `vocabulary`'s words, as a `kind` text (see the file comment).
Explanation explain(ltl::Formula f, const Vocabulary& vocabulary,
                    TextKind kind = TextKind::command);

// Implementation

namespace detail::explain {

using ltl::Formula;
using ltl::Op;

/// The clauses of one formula, built by named passes over its top-level parts.
class Reader {
 public:
  Reader(const Words& words, Formula f) : w_(words) {
    parts_ = f.op() == Op::conjunction ? ordered(f) : std::vector<Formula>{f};
    used_.assign(parts_.size(), false);
  }

  Explanation read_command() {
    if (parts_.size() == 1 && parts_[0].is_tt()) return finish({{0, "nothing is asked"}});
    counts();
    orders();
    sequences();
    visits();
    globals();
    waits();
    choices();
    rest();
    return finish(std::move(clauses_));
  }

  Explanation read_preference() {
    if (parts_.size() == 1 && parts_[0].is_tt())
      return finish({{0, "no preference: the robots may do every task"}});
    std::vector<std::string> mine, yours;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (auto t = atom(parts_[i])) {
        yours.push_back(w_.task(*t));
        used_[i] = true;
      } else if (auto n = negated_atom(parts_[i])) {
        mine.push_back(w_.task(*n));
        used_[i] = true;
      }
    }
    if (!mine.empty()) clauses_.push_back({0, "I'll " + list(mine) + " myself"});
    if (!yours.empty()) clauses_.push_back({0, "you " + list(yours)});
    rest();
    return finish(std::move(clauses_));
  }

 private:
  /// The operands of `f` in reading order: the vocabulary's order of their first
  /// proposition, then their text; never the order in which formulas happened to be made.
  std::vector<Formula> ordered(Formula f) const {
    std::vector<std::pair<std::pair<std::size_t, std::string>, Formula>> keyed;
    for (Formula k : f.children()) {
      std::size_t first = w_.position("");
      for (const auto& ap : ltl::atomic_propositions(k)) first = std::min(first, w_.position(ap));
      keyed.push_back({{first, ltl::to_string(k)}, k});
    }
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Formula> out;
    for (const auto& kf : keyed) out.push_back(kf.second);
    return out;
  }

  struct Clause {
    int rank;  // the order of reading: goals, orders, counts, reactions, avoidance, literal
    std::string text;
    bool literal = false;
  };

  Explanation finish(std::vector<Clause> clauses) const {
    std::stable_sort(clauses.begin(), clauses.end(),
                     [](const Clause& a, const Clause& b) { return a.rank < b.rank; });
    Explanation e;
    for (const Clause& c : clauses) {
      if (!e.text.empty()) e.text += "; ";
      e.text += c.text;
      e.clauses.push_back(c.text);
      if (c.literal) ++e.literal_clauses;
    }
    return e;
  }

  /// The index of the unused part `F name`, or npos.
  std::size_t visit_part(std::string_view name) const {
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!used_[i] && parts_[i].op() == Op::finally && parts_[i][0].is_ap() &&
          parts_[i][0].ap_name() == name)
        return i;
    return std::string::npos;
  }

  // Pass: bounds on how often a place is visited (the Lang2LTL restricted avoidances).
  void counts() {
    std::map<std::string, int> lower, upper;  // visits >= lower, visits <= upper
    std::map<std::string, std::vector<std::size_t>> seen;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      const Formula p = parts_[i];
      if (auto v = at_least(p); v && v->second >= 2) {
        lower[v->first] = std::max(lower[v->first], v->second);
        seen[v->first].push_back(i);
      } else if (p.op() == Op::negation) {
        if (auto u = at_least(p[0]); u && u->second >= 2) {
          auto [it, fresh] = upper.emplace(u->first, u->second - 1);
          if (!fresh) it->second = std::min(it->second, u->second - 1);
          seen[u->first].push_back(i);
        }
      }
    }
    for (auto& [name, indices] : seen) {
      const bool bounded = upper.count(name) != 0;
      int lo = lower.count(name) != 0 ? lower[name] : 0;
      if (bounded && lo == 0) {
        if (const std::size_t v = visit_part(name); v != std::string::npos) {
          lo = 1;
          indices.push_back(v);
        }
      }
      for (std::size_t i : indices) used_[i] = true;
      const std::string g = w_.goal(name);
      if (!bounded) {
        clauses_.push_back({2, g + " at least " + times(lo)});
      } else if (lo == upper[name]) {
        clauses_.push_back({2, g + " exactly " + times(lo)});
      } else if (lo == 0) {
        clauses_.push_back({2, g + " at most " + times(upper[name])});
      } else {
        clauses_.push_back(
            {2, g + " at least " + times(lo) + " and at most " + times(upper[name])});
      }
    }
  }

  // Pass: orders ("A before B") and the gates of avoidance ("keep out of K until A").
  void orders() {
    std::map<std::string, std::vector<std::pair<std::string, std::size_t>>> after;  // p -> q
    std::map<std::string, int> incoming;
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!used_[i])
        if (auto g = gate(parts_[i])) {
          after[g->first].push_back({g->second, i});
          ++incoming[g->second];
        }
    // A gate implied by two others (c not before a, given b not before a and c not before
    // b) says nothing more: it is read as part of the chain.
    for (auto& [p, nexts] : after) {
      for (std::size_t k = 0; k < nexts.size();) {
        const std::string& r = nexts[k].first;
        if (nexts.size() > 1 && reaches(after, p, r, r)) {
          used_[nexts[k].second] = true;
          --incoming[r];
          nexts.erase(nexts.begin() + static_cast<std::ptrdiff_t>(k));
        } else {
          ++k;
        }
      }
    }
    std::map<std::pair<std::string, std::string>, std::size_t> strict_parts;
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!used_[i])
        if (auto s = strict(parts_[i])) strict_parts.emplace(*s, i);
    // Each chain p1 -> p2 -> ... starts where nothing leads in and follows single steps.
    std::set<std::string> done;
    for (const auto& [start, nexts] : after) {
      if (incoming.count(start) != 0 || done.count(start) != 0) continue;
      std::vector<std::string> chain{start};
      std::vector<std::size_t> gates;
      std::string at = start;
      while (after.count(at) != 0 && after[at].size() == 1 && incoming[after[at][0].first] == 1 &&
             std::find(chain.begin(), chain.end(), after[at][0].first) == chain.end()) {
        gates.push_back(after[at][0].second);
        at = after[at][0].first;
        chain.push_back(at);
      }
      done.insert(chain.begin(), chain.end());
      if (chain.size() >= 2) order_clause(chain, gates, strict_parts);
    }
    // What is left: branching orders, one gate at a time.
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!used_[i])
        if (auto g = gate(parts_[i])) order_clause({g->first, g->second}, {i}, strict_parts);
  }

  /// Is `to` reachable from `from` over the gates in `after` by a path of two steps or
  /// more (not the direct gate from -> skip)?
  static bool reaches(
      const std::map<std::string, std::vector<std::pair<std::string, std::size_t>>>& after,
      const std::string& from, const std::string& to, const std::string& skip) {
    std::vector<std::string> todo;
    std::set<std::string> seen;
    if (auto it = after.find(from); it != after.end())
      for (const auto& [q, i] : it->second)
        if (q != skip) todo.push_back(q);
    while (!todo.empty()) {
      const std::string x = todo.back();
      todo.pop_back();
      if (x == to) return true;
      if (!seen.insert(x).second) continue;
      if (auto it = after.find(x); it != after.end())
        for (const auto& [q, i] : it->second) todo.push_back(q);
    }
    return false;
  }

  void order_clause(const std::vector<std::string>& chain, const std::vector<std::size_t>& gates,
                    const std::map<std::pair<std::string, std::string>, std::size_t>& strict) {
    for (std::size_t i : gates) used_[i] = true;
    const std::size_t last = visit_part(chain.back());
    if (last == std::string::npos) {
      // Gates alone: the later place is avoided (a task or an object left undone) until
      // the earlier is reached ("do not mop room 2 until you vacuum room 2").
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        const std::string& held = chain[k + 1];
        const std::string not_yet = w_.kind(held) == EntryKind::place
                                        ? "keep out of " + w_.noun(held)
                                        : "do not " + w_.goal(held);
        clauses_.push_back({1, not_yet + " until you " + w_.goal(chain[k])});
      }
      return;
    }
    used_[last] = true;
    // Every visit but the last is implied by its gate.
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
      if (const std::size_t v = visit_part(chain[k]); v != std::string::npos) used_[v] = true;
    bool all_strict = chain.size() >= 2;
    std::vector<std::size_t> strict_used;
    for (std::size_t k = 0; k + 1 < chain.size() && all_strict; ++k) {
      auto it = strict.find({chain[k], chain[k + 1]});
      all_strict = it != strict.end() && !used_[it->second];
      if (all_strict) strict_used.push_back(it->second);
    }
    std::vector<std::string> steps;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
      steps.push_back(w_.goal(chain[k]) + " before you " + w_.goal(chain[k + 1]));
    std::string text = list(steps);
    if (all_strict) {
      for (std::size_t i : strict_used) used_[i] = true;
      text += ", and do not go back to a place before you reach the next";
    }
    clauses_.push_back({1, std::move(text)});
  }

  // Pass: sequences ("A, then B") and deliveries ("take X to Y").
  void sequences() {
    std::map<std::string, std::vector<std::string>> delivered;  // place -> objects
    std::vector<std::string> place_order;
    std::size_t first_delivery = clauses_.size();
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (used_[i]) continue;
      auto s = sequence(parts_[i]);
      if (!s) continue;
      used_[i] = true;
      if (s->size() == 2 && w_.kind((*s)[0]) == EntryKind::object &&
          w_.kind((*s)[1]) == EntryKind::place) {
        if (delivered.count((*s)[1]) == 0) place_order.push_back((*s)[1]);
        delivered[(*s)[1]].push_back(w_.noun((*s)[0]));
        continue;
      }
      std::vector<std::string> steps;
      for (std::size_t k = 0; k < s->size(); ++k) {
        const std::string& x = (*s)[k];
        if (k + 1 < s->size() && w_.kind(x) == EntryKind::object &&
            w_.kind((*s)[k + 1]) == EntryKind::place) {
          steps.push_back("take " + w_.noun(x) + " to " + w_.noun((*s)[k + 1]));
          ++k;
        } else {
          steps.push_back(w_.goal(x));
          // `!p U (p U (!p U x))` beside the sequence: p is not visited again on the way.
          if (k > 0 && w_.kind((*s)[k - 1]) == EntryKind::place)
            for (std::size_t j = 0; j < parts_.size(); ++j)
              if (!used_[j] && strict(parts_[j]) == std::pair{(*s)[k - 1], x}) {
                steps.back() += " while avoiding " + w_.noun((*s)[k - 1]);
                used_[j] = true;
                break;
              }
        }
      }
      std::string text = steps.front();
      for (std::size_t k = 1; k < steps.size(); ++k) text += ", then " + steps[k];
      clauses_.push_back({0, std::move(text)});
    }
    std::vector<Clause> deliveries;
    for (const std::string& place : place_order)
      deliveries.push_back({0, "take " + list(delivered[place]) + " to " + w_.noun(place)});
    clauses_.insert(clauses_.begin() + static_cast<std::ptrdiff_t>(first_delivery),
                    deliveries.begin(), deliveries.end());
  }

  // Pass: plain goals ("vacuum room 1 and do the dishes, in any order").
  void visits() {
    std::vector<std::string> goals;
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!used_[i] && parts_[i].op() == Op::finally && parts_[i][0].is_ap()) {
        goals.push_back(w_.goal(parts_[i][0].ap_name()));
        used_[i] = true;
      }
    if (goals.empty()) return;
    clauses_.push_back({0, goals.size() == 1 ? goals[0] : list(goals) + ", in any order"});
  }

  // Pass: what holds at every step (avoidance, reactions, repetition).
  void globals() {
    std::vector<std::string> never_places, never;  // "enter the kitchen or the hall"; the rest
    auto forbid = [&](const std::string& name) {
      if (w_.kind(name) == EntryKind::place) {
        never_places.push_back(w_.noun(name));
      } else {
        never.push_back(w_.entering(name));
      }
    };
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (used_[i] || parts_[i].op() != Op::globally) continue;
      const Formula g = parts_[i][0];
      if (auto k = negated_atom(g)) {
        forbid(*k);
        used_[i] = true;
      } else if (g.op() == Op::conjunction &&
                 std::all_of(g.children().begin(), g.children().end(),
                             [](Formula c) { return negated_atom(c).has_value(); })) {
        for (Formula c : g.children()) forbid(*negated_atom(c));
        used_[i] = true;
      } else if (auto a = atom(g.op() == Op::finally ? g[0] : Formula::ff())) {
        clauses_.push_back({3, w_.goal(*a) + " again and again, forever"});
        used_[i] = true;
      } else if (auto r = reaction(g)) {
        clauses_.push_back({3, std::move(*r)});
        used_[i] = true;
      }
    }
    if (!never_places.empty()) never.insert(never.begin(), "enter " + list(never_places, "or"));
    if (never.empty()) return;
    std::string text = "never " + never.front();
    for (std::size_t k = 1; k < never.size(); ++k) text += ", and never " + never[k];
    clauses_.push_back({4, std::move(text)});
  }

  std::optional<std::string> reaction(Formula g) const {
    if (g.op() == Op::implication) {
      auto a = atom(g[0]);
      const Formula then = g[1];
      if (!a) return std::nullopt;
      if (then.op() == Op::finally && then[0].is_ap())
        return "whenever " + w_.condition(*a) + ", " + w_.goal(then[0].ap_name()) + " afterwards";
      if (then.op() == Op::next && then[0].is_ap())
        return "whenever " + w_.condition(*a) + ", " + w_.goal(then[0].ap_name()) +
               " at the very next step";
      if (then.op() == Op::next && then[0].op() == Op::globally)
        if (auto b = negated_atom(then[0][0]))
          return "once " + w_.condition(*a) + ", never " + w_.entering(*b) + " again";
      return std::nullopt;
    }
    if (g.op() == Op::equivalence) {
      for (int side = 0; side < 2; ++side) {
        auto a = atom(g[static_cast<std::size_t>(side)]);
        const Formula x = g[static_cast<std::size_t>(1 - side)];
        if (a && x.op() == Op::next && x[0].is_ap())
          return w_.goal(x[0].ap_name()) + " right after you " + w_.goal(*a) +
                 ", and only right after you " + w_.goal(*a);
      }
    }
    return std::nullopt;
  }

  // Pass: waiting ("stay at a until b").
  void waits() {
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (used_[i] || parts_[i].op() != Op::until) continue;
      auto a = atom(parts_[i][0]);
      auto b = atom(parts_[i][1]);
      if (!a || !b || w_.kind(*a) != EntryKind::place) continue;
      clauses_.push_back({3, "stay in " + w_.noun(*a) + " until you " + w_.goal(*b)});
      used_[i] = true;
    }
  }

  // Pass: a choice between requirements that are each one clause ("go to a or go to b").
  void choices() {
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (used_[i] || parts_[i].op() != Op::disjunction) continue;
      std::vector<std::string> options;
      for (Formula k : ordered(parts_[i])) {
        const Explanation x = Reader(w_, k).read_command();
        if (x.literal_clauses != 0 || x.clauses.size() != 1) {
          options.clear();
          break;
        }
        options.push_back(x.text);
      }
      if (options.empty()) continue;
      clauses_.push_back({0, list(options, "or")});
      used_[i] = true;
    }
  }

  // Pass: whatever is left, read operator by operator.
  void rest() {
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (!used_[i]) clauses_.push_back({5, literal(parts_[i]), true});
  }

  std::string literal(Formula f) const {
    auto sub = [&](Formula k) {
      const bool simple = k.is_ap() || k.is_constant() || negated_atom(k).has_value();
      return simple ? literal(k) : "(" + literal(k) + ")";
    };
    switch (f.op()) {
      case Op::tt:
        return "always true";
      case Op::ff:
        return "impossible";
      case Op::ap:
        return w_.condition(f.ap_name());
      case Op::negation:
        if (f[0].is_ap()) return w_.condition(f[0].ap_name(), true);
        return "not " + sub(f[0]);
      case Op::finally:
        return "at some point, " + sub(f[0]);
      case Op::globally:
        return "at every step, " + sub(f[0]);
      case Op::next:
        return "at the next step, if there is one, " + sub(f[0]);
      case Op::strong_next:
        return "there is a next step, and at it " + sub(f[0]);
      case Op::until:
        return sub(f[0]) + " until " + sub(f[1]) + ", which must happen";
      case Op::weak_until:
        return sub(f[0]) + " until " + sub(f[1]) + ", or to the end";
      case Op::release:
        return sub(f[1]) + " until and including when " + sub(f[0]) + ", or to the end";
      case Op::strong_release:
        return sub(f[1]) + " until and including when " + sub(f[0]) + ", which must happen";
      case Op::implication:
        return "if " + sub(f[0]) + ", then " + sub(f[1]);
      case Op::equivalence:
        return sub(f[0]) + " exactly when " + sub(f[1]);
      case Op::exclusive_or:
        return "either " + sub(f[0]) + " or " + sub(f[1]) + ", but not both";
      case Op::conjunction:
      case Op::disjunction: {
        std::vector<std::string> items;
        for (Formula k : ordered(f)) items.push_back(sub(k));
        return f.op() == Op::conjunction ? list(items) : "either " + list(items, "or");
      }
    }
    return "?";
  }

  const Words& w_;
  std::vector<Formula> parts_;
  std::vector<bool> used_;
  std::vector<Clause> clauses_;
};

}  // namespace detail::explain

inline Explanation explain(ltl::Formula f, const Vocabulary& vocabulary, TextKind kind) {
  const detail::explain::Words words(vocabulary);
  detail::explain::Reader reader(words, f);
  return kind == TextKind::preference ? reader.read_preference() : reader.read_command();
}

}  // namespace tandem::nl
