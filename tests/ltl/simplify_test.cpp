// SPDX-License-Identifier: MIT
/// \file Simplification: every rule checked by brute force on all traces up to length 4
/// over 3 propositions, on its own instances and on random formulas.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/ltl/simplify.hpp>

#include "support/bounded_equivalence.hpp"
#include "support/ltlf_eval.hpp"
#include "support/random_formula.hpp"

namespace simplify_test {

namespace {

using tandem::ltl::Formula;
using tandem::ltl::Op;
namespace L = tandem::ltl;
namespace T = tandem::testing;

const Formula p0 = Formula::ap("p0");
const Formula p1 = Formula::ap("p1");
const Formula p2 = Formula::ap("p2");

/// Equivalence with the reference evaluator itself, trace by trace (slow; for few checks).
bool equivalent_by_oracle(Formula f, Formula g) {
  T::LtlfEvaluator eval({"p0", "p1", "p2"});
  bool same = true;
  T::for_each_trace(
      3, 4, [&](const T::Trace& t) { same = same && eval.holds(f, t) == eval.holds(g, t); });
  return same;
}

}  // namespace

TEST_CASE("Simplify: the trace table agrees with the reference LTLf evaluator",
          "[ltl][simplify][oracle]") {
  T::TraceTable table(3, 4);
  REQUIRE(table.size() == 8U + 64U + 512U + 4096U);
  T::LtlfEvaluator eval({"p0", "p1", "p2"});
  T::RandomFormulas gen(11, 3);
  for (int i = 0; i < 12; ++i) {
    const Formula f = gen(4 + static_cast<unsigned>(i));
    const auto& v = table.values(f);
    std::size_t disagreements = 0;
    for (std::size_t t = 0; t < table.size(); ++t)
      disagreements += (v[t] != 0) != eval.holds(f, table.trace(t)) ? 1U : 0U;
    INFO(L::to_string(f));
    CHECK(disagreements == 0);
  }
  CHECK(T::show_trace(table.trace(0)) == "{}");
  CHECK(T::show_trace(table.trace(8 + 5)) == "{p0,p2}{}");
}

TEST_CASE("Simplify: every rule is an equivalence on finite traces", "[ltl][simplify][rules]") {
  T::TraceTable table(3, 4);
  T::RandomFormulas gen(5, 3);
  std::set<std::string_view> names;
  for (const L::SimplificationRule& rule : L::simplification_rules()) {
    INFO("rule " << rule.name << ": " << rule.statement);
    CHECK(names.insert(rule.name).second);
    // The plain instance over propositions: the rule applies, and the reference evaluator
    // itself confirms the result.
    const Formula plain = rule.example(p0, p1, p2);
    REQUIRE(plain.op() == rule.op);
    const Formula plain_out = rule.apply(plain);
    INFO(L::to_string(plain) << "  =>  " << L::to_string(plain_out));
    CHECK(plain_out != plain);
    CHECK(plain_out.tree_size() <= plain.tree_size());
    CHECK(equivalent_by_oracle(plain, plain_out));
    // Instances over random subformulas.
    int applied = 0;
    for (int i = 0; i < 60; ++i) {
      const Formula a = gen(1 + static_cast<unsigned>(i % 4));
      const Formula b = gen(1 + static_cast<unsigned>(i % 3));
      const Formula c = gen(1 + static_cast<unsigned>(i % 5));
      const Formula lhs = rule.example(a, b, c);
      if (lhs.op() != rule.op) continue;
      const Formula rhs = rule.apply(lhs);
      if (rhs == lhs) continue;
      ++applied;
      INFO(L::to_string(lhs) << "  =>  " << L::to_string(rhs));
      CHECK(T::show_trace(table.difference(lhs, rhs)) == "none");
      CHECK(rhs.tree_size() <= lhs.tree_size());
      table.clear();
    }
    CHECK(applied >= 20);
  }
  CHECK(names.size() >= 25);
}

TEST_CASE("Simplify: rules applied to random formulas keep their meaning",
          "[ltl][simplify][rules][property]") {
  T::TraceTable table(3, 4);
  T::RandomFormulas gen(77, 3);
  std::vector<int> fired(L::simplification_rules().size(), 0);
  for (int i = 0; i < 4000; ++i) {
    const Formula f = gen(3 + static_cast<unsigned>(i % 10));
    std::size_t r = 0;
    for (const L::SimplificationRule& rule : L::simplification_rules()) {
      const std::size_t index = r++;
      if (rule.op != f.op()) continue;
      const Formula g = rule.apply(f);
      if (g == f) continue;
      ++fired[index];
      INFO("rule " << rule.name << ": " << L::to_string(f) << "  =>  " << L::to_string(g));
      CHECK(T::show_trace(table.difference(f, g)) == "none");
    }
    table.clear();
  }
  int rules_fired = 0;
  for (int n : fired) rules_fired += n > 0 ? 1 : 0;
  CHECK(rules_fired >= 10);
}

TEST_CASE("Simplify: random formulas stay equivalent and never grow", "[ltl][simplify][property]") {
  T::TraceTable table(3, 4);
  T::RandomFormulas gen(2027, 3);
  int shrunk = 0;
  for (int i = 0; i < 2500; ++i) {
    const Formula f = gen(2 + static_cast<unsigned>(i % 16));
    const Formula s = L::simplify(f);
    INFO(L::to_string(f) << "  =>  " << L::to_string(s));
    CHECK(T::show_trace(table.difference(f, s)) == "none");
    CHECK(s.tree_size() <= f.tree_size());
    CHECK(L::simplify(s) == s);
    shrunk += s != f ? 1 : 0;
    table.clear();
  }
  CHECK(shrunk > 100);
}

TEST_CASE("Simplify: examples", "[ltl][simplify]") {
  const Formula a = p0;
  const Formula b = p1;
  const Formula c = p2;
  CHECK(L::simplify(L::finally(a) | L::finally(b)) == L::finally(a | b));
  CHECK(L::simplify(L::globally(a) & L::globally(b)) == L::globally(a & b));
  CHECK(L::simplify(L::next(a) & L::next(b)) == L::next(a & b));
  CHECK(L::simplify(L::strong_next(a) | L::strong_next(b)) == L::strong_next(a | b));
  CHECK(L::simplify(L::until(a, L::until(a, b))) == L::until(a, b));
  CHECK(L::simplify(L::finally(L::until(a, b))) == L::finally(b));
  CHECK(L::simplify(L::globally(L::release(a, b))) == L::globally(b));
  CHECK(L::simplify(a & (a | b)) == a);
  CHECK(L::simplify(a | (a & b)) == a);
  CHECK(L::simplify(a & L::finally(a)) == a);
  CHECK(L::simplify(a | L::finally(a)) == L::finally(a));
  CHECK(L::simplify(L::globally(a) & a) == L::globally(a));
  CHECK(L::simplify(L::finally(L::next(a))) == Formula::tt());
  CHECK(L::simplify(L::globally(L::strong_next(a))) == Formula::ff());
  CHECK(L::simplify(L::finally(L::globally(L::finally(a)))) == L::globally(L::finally(a)));
  // Rules combine: F a | F(b U c) | F X[!] ... = F(a | c) | ...
  CHECK(L::simplify(L::finally(a) | L::finally(L::until(b, c))) == L::finally(a | c));
  // Nothing to do.
  const Formula plain = L::until(a, L::globally(b | L::next(c)));
  CHECK(L::simplify(plain) == plain);
}

TEST_CASE("Simplify: rules left out are false on finite traces", "[ltl][simplify]") {
  T::TraceTable table(3, 4);
  const Formula a = p0;
  const Formula b = p1;
  // X F a = F X a holds on infinite words only: F X a is always true in LTLf.
  CHECK(table.difference(L::next(L::finally(a)), L::finally(L::next(a))).has_value());
  CHECK(table.difference(L::finally(L::next(a)), Formula::tt()) == std::nullopt);
  // X a U X b = X(a U b) fails with weak next, holds with strong next.
  CHECK(table.difference(L::until(L::next(a), L::next(b)), L::next(L::until(a, b))));
  CHECK(!table.difference(L::until(L::strong_next(a), L::strong_next(b)),
                          L::strong_next(L::until(a, b))));
  CHECK(table.difference(L::release(L::strong_next(a), L::strong_next(b)),
                         L::strong_next(L::release(a, b))));
  // !X a = X !a is false; !X a = X[!] !a is the LTLf duality.
  CHECK(table.difference(!L::next(a), L::next(!a)));
  CHECK(!table.difference(!L::next(a), L::strong_next(!a)));
  // True but not smaller, hence not rules: G F a = F G a on finite traces.
  CHECK(!table.difference(L::globally(L::finally(a)), L::finally(L::globally(a))));
}

TEST_CASE("Simplify: syntactic implication is sound", "[ltl][simplify][property]") {
  T::TraceTable table(3, 4);
  T::RandomFormulas gen(31, 3);
  int proved = 0;
  for (int i = 0; i < 3000; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 6));
    const Formula g = (i % 3 == 0) ? L::finally(f) | gen(3) : gen(1 + static_cast<unsigned>(i % 5));
    if (!L::implies_syntactically(f, g)) continue;
    ++proved;
    INFO(L::to_string(f) << "  =>  " << L::to_string(g));
    CHECK(T::show_trace(table.difference(L::implies(f, g), Formula::tt())) == "none");
    table.clear();
  }
  CHECK(proved > 500);
}

TEST_CASE("Simplify: deep formulas do not recurse", "[ltl][simplify]") {
  Formula f = p0;
  Formula g = p0;
  for (int i = 0; i < 100000; ++i) {
    f = L::next(f) & L::next(p1);
    g = L::next(g & p1);
  }
  CHECK(L::simplify(f) == g);
}

TEST_CASE("Simplify: wide alternations of & and | stay cheap", "[ltl][simplify]") {
  // 4096 propositions under 12 alternating levels of & and |, each under F or X: the
  // syntactic checks are bounded, so this takes milliseconds, not the age of the universe.
  std::vector<Formula> level;
  for (int i = 0; i < 4096; ++i) level.push_back(Formula::ap("q" + std::to_string(i)));
  for (int depth = 0; level.size() > 1; ++depth) {
    std::vector<Formula> next_level;
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
      const Formula pair = depth % 2 == 0 ? (level[i] & level[i + 1]) : (level[i] | level[i + 1]);
      next_level.push_back(depth % 3 == 0 ? L::finally(pair) : L::next(pair));
    }
    level = std::move(next_level);
  }
  const Formula f = level[0];
  const Formula s = L::simplify(f);
  CHECK(s.tree_size() <= f.tree_size());
  CHECK(L::simplify(s) == s);
}

}  // namespace simplify_test
