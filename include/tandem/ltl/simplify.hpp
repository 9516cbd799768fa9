// SPDX-License-Identifier: MIT
#pragma once
/// \file Simplification by rewriting rules that hold on finite traces (LTLf).
///
/// LTLf as Spot reads it: traces are finite and non-empty, `X` is weak next (true at the
/// last position), `X[!]` strong next (false there). Every rule below is an equivalence on
/// such traces; the tests check each one by brute force on every trace up to length 4
/// over 3 propositions, on the rule's own instances and on random formulas.
///
/// | name                      | rule                                                      |
/// |---------------------------|-----------------------------------------------------------|
/// | or-of-eventually          | `F f \| F g = F(f \| g)`                                   |
/// | and-of-always             | `G f & G g = G(f & g)`                                    |
/// | and-of-next               | `X f & X g = X(f & g)`; with one `X[!]`: `X[!](f & g)`    |
/// | or-of-next                | `X[!] f \| X[!] g = X[!](f \| g)`; with one `X`: `X(f \| g)`|
/// | until-nested-left         | `f U (f U g) = f U g`                                     |
/// | until-nested-right        | `(f U g) U g = f U g`                                     |
/// | release-nested-left       | `f R (f R g) = f R g`                                     |
/// | release-nested-right      | `(f R g) R g = f R g`                                     |
/// | weak-until-nested-left    | `f W (f W g) = f W g`                                     |
/// | strong-release-nested-left| `f M (f M g) = f M g`                                     |
/// | eventually-until          | `F(f U g) = F g`                                          |
/// | eventually-strong-release | `F(f M g) = F(f & g)`                                     |
/// | always-release            | `G(f R g) = G g`                                          |
/// | always-weak-until         | `G(f W g) = G(f \| g)`                                     |
/// | eventually-or-eventually  | `F(F f \| g) = F(f \| g)`                                   |
/// | always-and-always         | `G(G f & g) = G(f & g)`                                   |
/// | eventually-always-eventually | `F G F f = G F f`                                      |
/// | always-eventually-always  | `G F G f = F G f`                                         |
/// | eventually-true-at-end    | `F f = 1` when `f` holds at the last position of every trace, e.g. `F X f = 1`, `F(g \| X f) = 1` (LTLf only) |
/// | always-false-at-end       | `G f = 0` when `f` fails at the last position of every trace, e.g. `G X[!] f = 0` (LTLf only) |
/// | strong-next-until         | `X[!] f U X[!] g = X[!](f U g)`                           |
/// | next-release              | `X f R X g = X(f R g)`                                    |
/// | until-common-right        | `(f U h) & (g U h) = (f & g) U h`                         |
/// | until-common-left         | `(f U g) \| (f U h) = f U (g \| h)`                         |
/// | release-common-left       | `(f R g) & (f R h) = f R (g & h)`                         |
/// | release-common-right      | `(f R h) \| (g R h) = (f \| g) R h`                         |
/// | absorption-and            | `f & g = f` when `f` implies `g` syntactically: `f & (f \| g) = f`, `f & F f = f`, `G f & f = G f` |
/// | absorption-or             | `f \| g = g` when `f` implies `g` syntactically: `f \| (f & g) = f`, `f \| F f = F f` |
///
/// Syntactic implication (for the absorption rules) knows: `f => f`, `0 => f`, `f => 1`,
/// `f => F g` if `f => g` (or `f = F h`, `h => g`), `G f => g` if `f => g`, `f => g U h`
/// and `f => g W h` if `f => h`, `X f => X g` (also `X[!] f => X g`, `X[!] f => X[!] g`)
/// if `f => g`, and the boolean cases of `&` and `|`. It gives up (answers "not known")
/// after a bounded number of steps.
///
/// Left out because they are FALSE on finite traces (the tests show a counterexample for
/// each): `X F f = F X f` (`F X f` is always true in LTLf), `X f U X g = X(f U g)` with
/// weak next (it fails one step before the end), `X[!] f R X[!] g = X[!](f R g)`, and
/// `!X f = X !f` (only `!X f = X[!] !f` holds). Also left out: rules that are true but
/// do not make the formula smaller (`G F f = F G f`, which holds on finite traces since
/// both say "f at the last position", `F X[!] f = X[!] F f`, `G X f = X G f`).
///
/// `simplify` applies the rules bottom-up over the DAG (each distinct node once, no
/// recursion on the formula's depth) until none applies anywhere. No rule makes a formula
/// larger, so the result is never larger than the input.

#include <cstddef>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/substitute.hpp>

namespace tandem::ltl {

/// One rewriting rule.
struct SimplificationRule {
  std::string_view name;       ///< e.g. "or-of-eventually"
  std::string_view statement;  ///< e.g. "F f | F g = F(f | g)"
  Op op;                       ///< the operator at the root of the rule's left-hand side
  /// The rewritten formula, or `f` itself when the rule does not apply. `f.op() == op`.
  Formula (*apply)(Formula f);
  /// An instance of the left-hand side over three subformulas (for tests and docs).
  Formula (*example)(Formula a, Formula b, Formula c);
};

/// Every rule `simplify` uses, in the order it tries them.
std::span<const SimplificationRule> simplification_rules();

/// An equivalent formula (on finite traces), rewritten by the rules until none applies.
Formula simplify(Formula f);

/// Does `f` imply `g` on every finite trace, by the syntactic rules above? (False means
/// "not known".)
bool implies_syntactically(Formula f, Formula g);

// Implementation

namespace detail {

/// The syntactic checks below give up ("not known") after this many steps per question, so
/// their cost is bounded whatever the formula (they would otherwise be exponential in the
/// nesting of `&`/`|`), and so is their recursion.
inline constexpr int syntactic_check_budget = 256;

inline bool true_at_end(Formula f, int& budget);

/// Does `f` fail at the last position of every trace? (Syntactic; false = not known.)
inline bool false_at_end(Formula f, int& budget) {
  if (--budget < 0) return false;
  switch (f.op()) {
    case Op::ff:
    case Op::strong_next:
      return true;
    case Op::negation:
      return true_at_end(f[0], budget);
    case Op::finally:
    case Op::globally:
      return false_at_end(f[0], budget);
    case Op::until:
    case Op::release:
      return false_at_end(f[1], budget);
    case Op::weak_until:
      return false_at_end(f[0], budget) && false_at_end(f[1], budget);
    case Op::strong_release:
      return false_at_end(f[0], budget) || false_at_end(f[1], budget);
    case Op::implication:
      return true_at_end(f[0], budget) && false_at_end(f[1], budget);
    case Op::conjunction:
      for (Formula k : f.children())
        if (false_at_end(k, budget)) return true;
      return false;
    case Op::disjunction:
      for (Formula k : f.children())
        if (!false_at_end(k, budget)) return false;
      return true;
    default:
      return false;
  }
}

/// Does `f` hold at the last position of every trace? (Syntactic; false = not known.)
inline bool true_at_end(Formula f, int& budget) {
  if (--budget < 0) return false;
  switch (f.op()) {
    case Op::tt:
    case Op::next:
      return true;
    case Op::negation:
      return false_at_end(f[0], budget);
    case Op::finally:
    case Op::globally:
      return true_at_end(f[0], budget);
    case Op::until:
    case Op::release:
      return true_at_end(f[1], budget);
    case Op::weak_until:
      return true_at_end(f[0], budget) || true_at_end(f[1], budget);
    case Op::strong_release:
      return true_at_end(f[0], budget) && true_at_end(f[1], budget);
    case Op::implication:
      return false_at_end(f[0], budget) || true_at_end(f[1], budget);
    case Op::conjunction:
      for (Formula k : f.children())
        if (!true_at_end(k, budget)) return false;
      return true;
    case Op::disjunction:
      for (Formula k : f.children())
        if (true_at_end(k, budget)) return true;
      return false;
    default:
      return false;
  }
}

inline bool implies(Formula f, Formula g, int& budget) {
  if (f == g || f.is_ff() || g.is_tt()) return true;
  if (--budget < 0) return false;
  // Boolean structure first: f = f1 | f2 needs both; g = g1 & g2 needs both.
  if (f.op() == Op::disjunction) {
    for (Formula k : f.children())
      if (!implies(k, g, budget)) return false;
    return true;
  }
  if (g.op() == Op::conjunction) {
    for (Formula k : g.children())
      if (!implies(f, k, budget)) return false;
    return true;
  }
  if (g.op() == Op::disjunction) {
    for (Formula k : g.children())
      if (implies(f, k, budget)) return true;
  }
  if (f.op() == Op::conjunction) {
    for (Formula k : f.children())
      if (implies(k, g, budget)) return true;
  }
  switch (g.op()) {
    case Op::finally:
      if (implies(f, g[0], budget)) return true;
      if (f.op() == Op::finally && implies(f[0], g[0], budget)) return true;
      break;
    case Op::until:
    case Op::weak_until:
      if (implies(f, g[1], budget)) return true;
      break;
    case Op::next:
      if ((f.op() == Op::next || f.op() == Op::strong_next) && implies(f[0], g[0], budget))
        return true;
      break;
    case Op::strong_next:
      if (f.op() == Op::strong_next && implies(f[0], g[0], budget)) return true;
      break;
    default:
      break;
  }
  return f.op() == Op::globally && implies(f[0], g, budget);
}

/// In an n-ary node, merges the operands whose operator is `op1` or `op2` into one unary
/// node over the same n-ary operator of their operands: `F f | F g | h = F(f | g) | h`.
/// The merged operator is `dominant` if one of them has it, else their common operator.
inline Formula merge_unary_operands(Formula f, Op op1, Op op2, Op dominant) {
  std::size_t candidates = 0;
  for (Formula k : f.children()) candidates += k.op() == op1 || k.op() == op2 ? 1U : 0U;
  if (candidates < 2) return f;
  std::vector<Formula> rest;
  std::vector<Formula> merged;
  Op op = op1;
  for (Formula k : f.children()) {
    if (k.op() == op1 || k.op() == op2) {
      merged.push_back(k[0]);
      if (merged.size() == 1 || k.op() == dominant) op = k.op();
    } else {
      rest.push_back(k);
    }
  }
  if (merged.size() < 2) return f;
  rest.push_back(Formula::unop(op, Formula::multop(f.op(), merged)));
  return Formula::multop(f.op(), rest);
}

/// In an n-ary node, merges operands `k` with `k.op() == bin` that share the child at
/// `shared` (0 or 1): the other children are combined with `inner`.
inline Formula merge_binary_operands(Formula f, Op bin, std::size_t shared, Op inner) {
  std::size_t candidates = 0;
  for (Formula k : f.children()) candidates += k.op() == bin ? 1U : 0U;
  if (candidates < 2) return f;
  std::vector<Formula> kids(f.children().begin(), f.children().end());
  bool changed = false;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    if (kids[i].op() != bin) continue;
    std::vector<Formula> others{kids[i][1 - shared]};
    for (std::size_t j = i + 1; j < kids.size();) {
      if (kids[j].op() == bin && kids[j][shared] == kids[i][shared]) {
        others.push_back(kids[j][1 - shared]);
        kids.erase(kids.begin() + static_cast<std::ptrdiff_t>(j));
      } else {
        ++j;
      }
    }
    if (others.size() < 2) continue;
    const Formula combined = Formula::multop(inner, others);
    kids[i] = shared == 0 ? Formula::binop(bin, kids[i][0], combined)
                          : Formula::binop(bin, combined, kids[i][1]);
    changed = true;
  }
  return changed ? Formula::multop(f.op(), kids) : f;
}

/// Drops operands of an n-ary node that another remaining operand makes redundant.
inline Formula absorb(Formula f) {
  const bool is_and = f.op() == Op::conjunction;
  std::vector<Formula> kids(f.children().begin(), f.children().end());
  bool changed = false;
  for (std::size_t i = 0; i < kids.size();) {
    bool redundant = false;
    for (std::size_t j = 0; j < kids.size() && !redundant; ++j) {
      if (j == i) continue;
      // In &: drop kids[i] if another operand implies it. In |: if it implies another.
      int budget = syntactic_check_budget;
      redundant = is_and ? implies(kids[j], kids[i], budget) : implies(kids[i], kids[j], budget);
    }
    if (redundant) {
      kids.erase(kids.begin() + static_cast<std::ptrdiff_t>(i));
      changed = true;
    } else {
      ++i;
    }
  }
  return changed ? Formula::multop(f.op(), kids) : f;
}

inline Formula rule_or_of_eventually(Formula f) {
  return merge_unary_operands(f, Op::finally, Op::finally, Op::finally);
}
inline Formula rule_and_of_always(Formula f) {
  return merge_unary_operands(f, Op::globally, Op::globally, Op::globally);
}
/// Strong wins in a conjunction: `X[!] f & X g = X[!](f & g)`.
inline Formula rule_and_of_next(Formula f) {
  return merge_unary_operands(f, Op::next, Op::strong_next, Op::strong_next);
}
/// Weak wins in a disjunction: `X[!] f | X g = X(f | g)`.
inline Formula rule_or_of_next(Formula f) {
  return merge_unary_operands(f, Op::next, Op::strong_next, Op::next);
}

/// `f OP (f OP g) = f OP g`.
inline Formula rule_nested_left(Formula f) {
  if (f[1].op() == f.op() && f[1][0] == f[0]) return f[1];
  return f;
}

/// `(f OP g) OP g = f OP g`.
inline Formula rule_nested_right(Formula f) {
  if (f[0].op() == f.op() && f[0][1] == f[1]) return f[0];
  return f;
}

inline Formula rule_eventually_until(Formula f) {
  if (f[0].op() == Op::until) return finally(f[0][1]);
  return f;
}

inline Formula rule_eventually_strong_release(Formula f) {
  if (f[0].op() == Op::strong_release) return finally(f[0][0] & f[0][1]);
  return f;
}

inline Formula rule_always_release(Formula f) {
  if (f[0].op() == Op::release) return globally(f[0][1]);
  return f;
}

inline Formula rule_always_weak_until(Formula f) {
  if (f[0].op() == Op::weak_until) return globally(f[0][0] | f[0][1]);
  return f;
}

/// `F(F f | g) = F(f | g)` and `G(G f & g) = G(f & g)`.
inline Formula rule_unwrap_inside(Formula f) {
  const Op nary = f.op() == Op::finally ? Op::disjunction : Op::conjunction;
  const Formula k = f[0];
  if (k.op() != nary) return f;
  std::vector<Formula> kids;
  bool changed = false;
  for (Formula x : k.children()) {
    changed = changed || x.op() == f.op();
    kids.push_back(x.op() == f.op() ? x[0] : x);
  }
  return changed ? Formula::unop(f.op(), Formula::multop(nary, kids)) : f;
}

/// `F G F f = G F f` and `G F G f = F G f`.
inline Formula rule_alternation(Formula f) {
  const Op other = f.op() == Op::finally ? Op::globally : Op::finally;
  if (f[0].op() == other && f[0][0].op() == f.op()) return f[0];
  return f;
}

inline Formula rule_eventually_true_at_end(Formula f) {
  int budget = syntactic_check_budget;
  return true_at_end(f[0], budget) ? Formula::tt() : f;
}

inline Formula rule_always_false_at_end(Formula f) {
  int budget = syntactic_check_budget;
  return false_at_end(f[0], budget) ? Formula::ff() : f;
}

inline Formula rule_strong_next_until(Formula f) {
  if (f[0].op() == Op::strong_next && f[1].op() == Op::strong_next)
    return strong_next(until(f[0][0], f[1][0]));
  return f;
}

inline Formula rule_next_release(Formula f) {
  if (f[0].op() == Op::next && f[1].op() == Op::next) return next(release(f[0][0], f[1][0]));
  return f;
}

inline Formula rule_until_common_right(Formula f) {
  return merge_binary_operands(f, Op::until, 1, Op::conjunction);
}
inline Formula rule_until_common_left(Formula f) {
  return merge_binary_operands(f, Op::until, 0, Op::disjunction);
}
inline Formula rule_release_common_left(Formula f) {
  return merge_binary_operands(f, Op::release, 0, Op::conjunction);
}
inline Formula rule_release_common_right(Formula f) {
  return merge_binary_operands(f, Op::release, 1, Op::disjunction);
}

inline const std::vector<SimplificationRule>& rule_table() {
  static const std::vector<SimplificationRule> rules = {
      {"or-of-eventually", "F f | F g = F(f | g)", Op::disjunction, rule_or_of_eventually,
       [](Formula a, Formula b, Formula) { return finally(a) | finally(b); }},
      {"and-of-always", "G f & G g = G(f & g)", Op::conjunction, rule_and_of_always,
       [](Formula a, Formula b, Formula) { return globally(a) & globally(b); }},
      {"and-of-next", "X f & X g = X(f & g); X[!] f & X g = X[!](f & g)", Op::conjunction,
       rule_and_of_next,
       [](Formula a, Formula b, Formula c) { return next(a) & next(b) & strong_next(c); }},
      {"or-of-next", "X[!] f | X[!] g = X[!](f | g); X[!] f | X g = X(f | g)", Op::disjunction,
       rule_or_of_next,
       [](Formula a, Formula b, Formula c) { return strong_next(a) | strong_next(b) | next(c); }},
      {"until-nested-left", "f U (f U g) = f U g", Op::until, rule_nested_left,
       [](Formula a, Formula b, Formula) { return until(a, until(a, b)); }},
      {"until-nested-right", "(f U g) U g = f U g", Op::until, rule_nested_right,
       [](Formula a, Formula b, Formula) { return until(until(a, b), b); }},
      {"release-nested-left", "f R (f R g) = f R g", Op::release, rule_nested_left,
       [](Formula a, Formula b, Formula) { return release(a, release(a, b)); }},
      {"release-nested-right", "(f R g) R g = f R g", Op::release, rule_nested_right,
       [](Formula a, Formula b, Formula) { return release(release(a, b), b); }},
      {"weak-until-nested-left", "f W (f W g) = f W g", Op::weak_until, rule_nested_left,
       [](Formula a, Formula b, Formula) { return weak_until(a, weak_until(a, b)); }},
      {"strong-release-nested-left", "f M (f M g) = f M g", Op::strong_release, rule_nested_left,
       [](Formula a, Formula b, Formula) { return strong_release(a, strong_release(a, b)); }},
      {"eventually-until", "F(f U g) = F g", Op::finally, rule_eventually_until,
       [](Formula a, Formula b, Formula) { return finally(until(a, b)); }},
      {"eventually-strong-release", "F(f M g) = F(f & g)", Op::finally,
       rule_eventually_strong_release,
       [](Formula a, Formula b, Formula) { return finally(strong_release(a, b)); }},
      {"always-release", "G(f R g) = G g", Op::globally, rule_always_release,
       [](Formula a, Formula b, Formula) { return globally(release(a, b)); }},
      {"always-weak-until", "G(f W g) = G(f | g)", Op::globally, rule_always_weak_until,
       [](Formula a, Formula b, Formula) { return globally(weak_until(a, b)); }},
      {"eventually-or-eventually", "F(F f | g) = F(f | g)", Op::finally, rule_unwrap_inside,
       [](Formula a, Formula b, Formula) { return finally(finally(a) | b); }},
      {"always-and-always", "G(G f & g) = G(f & g)", Op::globally, rule_unwrap_inside,
       [](Formula a, Formula b, Formula) { return globally(globally(a) & b); }},
      {"eventually-always-eventually", "F G F f = G F f", Op::finally, rule_alternation,
       [](Formula a, Formula, Formula) { return finally(globally(finally(a))); }},
      {"always-eventually-always", "G F G f = F G f", Op::globally, rule_alternation,
       [](Formula a, Formula, Formula) { return globally(finally(globally(a))); }},
      {"eventually-true-at-end", "F f = 1 when f holds at the last position (F X f = 1)",
       Op::finally, rule_eventually_true_at_end,
       [](Formula a, Formula b, Formula) { return finally(b | next(a)); }},
      {"always-false-at-end", "G f = 0 when f fails at the last position (G X[!] f = 0)",
       Op::globally, rule_always_false_at_end,
       [](Formula a, Formula b, Formula) { return globally(b & strong_next(a)); }},
      {"strong-next-until", "X[!] f U X[!] g = X[!](f U g)", Op::until, rule_strong_next_until,
       [](Formula a, Formula b, Formula) { return until(strong_next(a), strong_next(b)); }},
      {"next-release", "X f R X g = X(f R g)", Op::release, rule_next_release,
       [](Formula a, Formula b, Formula) { return release(next(a), next(b)); }},
      {"until-common-right", "(f U h) & (g U h) = (f & g) U h", Op::conjunction,
       rule_until_common_right,
       [](Formula a, Formula b, Formula c) { return until(a, c) & until(b, c); }},
      {"until-common-left", "(f U g) | (f U h) = f U (g | h)", Op::disjunction,
       rule_until_common_left,
       [](Formula a, Formula b, Formula c) { return until(a, b) | until(a, c); }},
      {"release-common-left", "(f R g) & (f R h) = f R (g & h)", Op::conjunction,
       rule_release_common_left,
       [](Formula a, Formula b, Formula c) { return release(a, b) & release(a, c); }},
      {"release-common-right", "(f R h) | (g R h) = (f | g) R h", Op::disjunction,
       rule_release_common_right,
       [](Formula a, Formula b, Formula c) { return release(a, c) | release(b, c); }},
      {"absorption-and", "f & g = f when f implies g (f & (f | g) = f, f & F f = f)",
       Op::conjunction, absorb,
       [](Formula a, Formula b, Formula) { return a & (a | b) & finally(a); }},
      {"absorption-or", "f | g = g when f implies g (f | (f & g) = f, f | F f = F f)",
       Op::disjunction, absorb,
       [](Formula a, Formula b, Formula) { return a | (a & b) | globally(a); }},
  };
  return rules;
}

/// Simplification with one memo for the whole formula: node -> its simplified form, and
/// every simplified form -> itself.
class Simplifier {
 public:
  Formula run(Formula f) {
    return rewrite_bottom_up(
        f, [this](Formula, Formula rebuilt) { return settle(rebuilt); }, memo_);
  }

 private:
  /// Applies the rules at `f`, whose children are simplified, until none applies. A rule's
  /// result can have new children (`F f | F g` gives `F(f | g)` with a new `f | g`): they
  /// are simplified first. Their own children are simplified already, so this recursion
  /// is as deep as the rules' right-hand sides, not as the formula.
  Formula settle(Formula f) {
    constexpr int max_steps = 64;  // every rule shrinks or reshapes; this only bounds it
    for (int step = 0; step < max_steps; ++step) {
      Formula g = f;
      for (const SimplificationRule& r : rule_table()) {
        if (r.op != f.op()) continue;
        g = r.apply(f);
        if (g != f) break;
      }
      if (g == f) break;
      std::vector<Formula> kids;
      bool changed = false;
      for (Formula k : g.children()) {
        kids.push_back(run(k));
        changed = changed || kids.back() != k;
      }
      f = changed ? with_children(g, kids) : g;
    }
    memo_.emplace(f, f);
    return f;
  }

  /// Keyed by formula, not by node: the rules' intermediate results die as the rewriting
  /// goes on, and a key must not be freed (its memory could become another formula).
  std::unordered_map<Formula, Formula> memo_;
};

}  // namespace detail

inline std::span<const SimplificationRule> simplification_rules() { return detail::rule_table(); }

inline bool implies_syntactically(Formula f, Formula g) {
  int budget = detail::syntactic_check_budget;
  return detail::implies(f, g, budget);
}

inline Formula simplify(Formula f) { return detail::Simplifier().run(f); }

}  // namespace tandem::ltl
