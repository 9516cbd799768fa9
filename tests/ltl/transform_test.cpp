// SPDX-License-Identifier: MIT
/// \file Formula utilities: propositions, substitution and lifting, negation normal form,
/// syntactic classes.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/classes.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/nnf.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/ltl/substitute.hpp>

#include "support/bounded_equivalence.hpp"
#include "support/random_formula.hpp"

namespace transform_test {

namespace {

using tandem::ltl::Formula;
using tandem::ltl::Op;
namespace L = tandem::ltl;
namespace T = tandem::testing;

Formula ap(const char* name) { return Formula::ap(name); }

// The textbook definition of the syntactic classes, recursive over the formula with the
// polarity of each occurrence: co-safe allows X X[!] F U M & | in positive position (G R W
// under a negation), safety the dual; `->` flips its left operand, `xor`/`<->` need their
// operands in both polarities.
bool in_class(Formula f, bool cosafe, bool positive) {
  if (f.is_boolean()) return true;
  const bool guarantee = cosafe == positive;  // F U M allowed here, else G R W
  auto kids = [&](bool pol) {
    for (Formula k : f.children())
      if (!in_class(k, cosafe, pol)) return false;
    return true;
  };
  switch (f.op()) {
    case Op::negation:
      return kids(!positive);
    case Op::next:
    case Op::strong_next:
    case Op::conjunction:
    case Op::disjunction:
      return kids(positive);
    case Op::finally:
    case Op::until:
    case Op::strong_release:
      return guarantee && kids(positive);
    case Op::globally:
    case Op::release:
    case Op::weak_until:
      return !guarantee && kids(positive);
    case Op::implication:
      return in_class(f[0], cosafe, !positive) && in_class(f[1], cosafe, positive);
    default:  // xor, <->
      return kids(true) && kids(false);
  }
}

bool has_op(Formula f, Op op) {
  bool found = false;
  f.traverse([&](Formula g) {
    found = found || g.op() == op;
    return found;
  });
  return found;
}

}  // namespace

TEST_CASE("Aps: first appearance order, no duplicates", "[ltl][aps]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  const Formula c = ap("c");
  const Formula f = L::until(b, L::finally(a & b)) | L::globally(!c);
  // The stored operand order decides the reading order; check it against the printout.
  const std::vector<std::string> names = L::atomic_propositions(f);
  REQUIRE(names.size() == 3);
  std::vector<std::size_t> positions;
  const std::string text = L::to_string(f);
  for (const auto& n : names) positions.push_back(text.find(n));
  CHECK(positions[0] < positions[1]);
  CHECK(positions[1] < positions[2]);
  CHECK(L::atomic_propositions(L::until(b, a)) == std::vector<std::string>{"b", "a"});
  CHECK(L::atomic_propositions(L::implies(c, L::next(L::until(b, c)))) ==
        std::vector<std::string>{"c", "b"});
  CHECK(L::atomic_propositions(Formula::tt()).empty());
  const auto formulas = L::atomic_proposition_formulas(L::until(b, a));
  CHECK(formulas == std::vector<Formula>{b, a});
}

TEST_CASE("Aps: deep and shared formulas are linear", "[ltl][aps]") {
  Formula f = ap("a");
  for (int i = 0; i < 100000; ++i) f = L::next(L::until(ap("b"), f));
  CHECK(L::atomic_propositions(f) == std::vector<std::string>{"b", "a"});
  // 60 levels of sharing: a tree of 2^60 nodes, a DAG of 60.
  Formula g = ap("x");
  for (int i = 0; i < 60; ++i) g = L::until(g, L::next(g));
  CHECK(L::atomic_propositions(g) == std::vector<std::string>{"x"});
}

TEST_CASE("Substitute: simultaneous replacement, memoised over the DAG", "[ltl][substitute]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  const Formula f = L::until(a, L::finally(b & !a));
  CHECK(L::substitute(f, {{"a", b}, {"b", a}}) == L::until(b, L::finally(a & !b)));
  CHECK(L::substitute(f, {{"a", Formula::tt()}}) == L::finally(L::finally(b & Formula::ff())));
  CHECK(L::substitute(f, {{"a", Formula::ff()}}) == L::finally(b));
  CHECK(L::substitute(f, {}) == f);
  CHECK(L::substitute(f, {{"zzz", a}}) == f);
  CHECK(L::rename(f, {{"a", "desk a"}}) == L::until(ap("desk a"), L::finally(b & !ap("desk a"))));
  Formula g = ap("x");
  for (int i = 0; i < 60; ++i) g = L::until(g, L::next(g));
  Formula h = ap("y");
  for (int i = 0; i < 60; ++i) h = L::until(h, L::next(h));
  CHECK(L::rename(g, {{"x", "y"}}) == h);
  Formula deep = a;
  for (int i = 0; i < 100000; ++i) deep = L::strong_next(deep);
  Formula deep_b = b;
  for (int i = 0; i < 100000; ++i) deep_b = L::strong_next(deep_b);
  CHECK(L::substitute(deep, {{"a", b}}) == deep_b);
}

TEST_CASE("Substitute: lifting to placeholders and back", "[ltl][substitute]") {
  const Formula f = L::finally(ap("vacuum") & L::finally(ap("mop"))) & L::globally(!ap("room 1"));
  const L::Lifted lifted = L::lift(f);
  const auto names = L::atomic_propositions(lifted.formula);
  const auto original = L::atomic_propositions(f);
  REQUIRE(names.size() == 3);
  for (std::size_t i = 0; i < names.size(); ++i) {
    CHECK(names[i] == L::placeholder_name(i));
    CHECK(lifted.originals.at(names[i]) == Formula::ap(original[i]));
  }
  CHECK(L::unlift(lifted) == f);
  // A model's answer over the placeholders comes back over the original names.
  const Formula answer = L::until(!ap("b"), ap("a"));
  CHECK(L::unlift(answer, lifted) == L::until(!Formula::ap(original[1]), Formula::ap(original[0])));
  CHECK(L::placeholder_name(0) == "a");
  CHECK(L::placeholder_name(4) == "h");
  CHECK(L::placeholder_name(21) == "a1");
  const L::Lifted p = L::lift(f, "p");
  CHECK(L::atomic_propositions(p.formula) == std::vector<std::string>{"p0", "p1", "p2"});
  CHECK(L::unlift(p) == f);
  const L::Lifted named = L::lift(f, std::vector<std::string>{"x", "y", "z"});
  CHECK(L::atomic_propositions(named.formula) == std::vector<std::string>{"x", "y", "z"});
  CHECK(L::unlift(named) == f);
  // Placeholders that are also original names still swap correctly.
  const Formula ba = L::until(ap("b"), ap("a"));
  const L::Lifted swapped = L::lift(ba);
  CHECK(swapped.formula == L::until(ap("a"), ap("b")));
  CHECK(L::unlift(swapped) == ba);
  CHECK_THROWS_AS(L::lift(f, std::vector<std::string>{"x", "y"}), tandem::Error);
  CHECK_THROWS_AS(L::lift(f, std::vector<std::string>{"x", "y", "x"}), tandem::Error);
  // Random formulas: lift then unlift is the identity.
  T::RandomFormulas gen(7, std::vector<std::string>{"desk_a", "Fridge", "room 1", "b"});
  for (int i = 0; i < 500; ++i) {
    const Formula r = gen(12);
    CHECK(L::unlift(L::lift(r)) == r);
  }
}

TEST_CASE("NNF: the LTLf dualities", "[ltl][nnf]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  CHECK(L::negation_normal_form(!L::next(a)) == L::strong_next(!a));
  CHECK(L::negation_normal_form(!L::strong_next(a)) == L::next(!a));
  CHECK(L::negation_normal_form(!L::finally(a)) == L::globally(!a));
  CHECK(L::negation_normal_form(!L::globally(a)) == L::finally(!a));
  CHECK(L::negation_normal_form(!L::until(a, b)) == L::release(!a, !b));
  CHECK(L::negation_normal_form(!L::release(a, b)) == L::until(!a, !b));
  CHECK(L::negation_normal_form(!L::weak_until(a, b)) == L::strong_release(!a, !b));
  CHECK(L::negation_normal_form(!L::strong_release(a, b)) == L::weak_until(!a, !b));
  CHECK(L::negation_normal_form(!(a & L::next(b))) == (!a | L::strong_next(!b)));
  CHECK(L::negation_normal_form(L::implies(a, b)) == (!a | b));
  CHECK(L::negation_normal_form(!L::implies(a, b)) == (a & !b));
  CHECK(L::negation_normal_form(L::equiv(a, b)) == ((a & b) | (!a & !b)));
  CHECK(L::negation_normal_form(L::exclusive_or(a, b)) == ((a & !b) | (!a & b)));
  CHECK(L::negation_normal_form(!L::equiv(a, b)) == ((a & !b) | (!a & b)));
  const Formula already = L::until(a, L::globally(!b));
  CHECK(L::negation_normal_form(already) == already);
}

TEST_CASE("NNF: equivalent to the input on every short trace (random formulas)",
          "[ltl][nnf][property]") {
  T::TraceTable table(3, 4);
  T::RandomFormulas gen(2026, 3);
  for (int i = 0; i < 2000; ++i) {
    const Formula f = gen(2 + static_cast<unsigned>(i % 12));
    const Formula n = L::negation_normal_form(f);
    INFO(L::to_string(f) << "  ->  " << L::to_string(n));
    CHECK(n.is_nnf());
    CHECK_FALSE(has_op(n, Op::implication));
    CHECK_FALSE(has_op(n, Op::equivalence));
    CHECK_FALSE(has_op(n, Op::exclusive_or));
    CHECK(T::show_trace(table.difference(f, n)) == "none");
    table.clear();
    CHECK(L::negation_normal_form(n) == n);
  }
}

TEST_CASE("NNF: deep formulas do not recurse", "[ltl][nnf]") {
  Formula f = ap("a");
  for (int i = 0; i < 100000; ++i) f = L::next(!f);
  // !X !X ... !a with 100,001 negations: X[!] X X[!] X ... !a, depth 100,000 + 2.
  const Formula n = L::negation_normal_form(!f);
  CHECK(n.is_nnf());
  CHECK(n.depth() == 100002U);
  CHECK(n.op() == Op::strong_next);
  CHECK(n[0].op() == Op::next);
}

TEST_CASE("Classes: cached bits agree with an independent definition", "[ltl][classes]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  CHECK(L::is_propositional(L::implies(a, b)));
  CHECK_FALSE(L::is_propositional(L::next(a)));
  CHECK(L::is_syntactic_cosafe(L::finally(a & L::until(a, b))));
  CHECK_FALSE(L::is_syntactic_cosafe(L::globally(a)));
  CHECK(L::is_syntactic_safety(L::globally(a) & L::weak_until(a, b)));
  CHECK_FALSE(L::is_syntactic_safety(L::finally(a)));
  CHECK(L::is_syntactic_cosafe(!L::globally(a)));
  CHECK(L::is_syntactic_safety(L::implies(L::finally(a), L::globally(b))));
  CHECK(L::describe_class(a & b) == "propositional");
  CHECK(L::describe_class(L::next(a)) == "co-safe and safety");
  CHECK(L::describe_class(L::finally(a)) == "co-safe");
  CHECK(L::describe_class(L::globally(a)) == "safety");
  CHECK(L::describe_class(L::globally(L::finally(a))) ==
        "neither co-safe nor safety (syntactically)");
  T::RandomFormulas gen(99, 3);
  int cosafe = 0;
  int safety = 0;
  for (int i = 0; i < 3000; ++i) {
    const Formula f = gen(2 + static_cast<unsigned>(i % 10));
    INFO(L::to_string(f));
    CHECK(L::is_propositional(f) == !(has_op(f, Op::next) || has_op(f, Op::strong_next) ||
                                      has_op(f, Op::finally) || has_op(f, Op::globally) ||
                                      has_op(f, Op::until) || has_op(f, Op::release) ||
                                      has_op(f, Op::weak_until) || has_op(f, Op::strong_release)));
    // The cached bits are sound for the textbook definition; without xor/<-> (whose
    // operands the cache requires to be propositional, a stricter rule) they coincide.
    if (L::is_syntactic_cosafe(f)) CHECK(in_class(f, true, true));
    if (L::is_syntactic_safety(f)) CHECK(in_class(f, false, true));
    if (!has_op(f, Op::equivalence) && !has_op(f, Op::exclusive_or)) {
      CHECK(L::is_syntactic_cosafe(f) == in_class(f, true, true));
      CHECK(L::is_syntactic_safety(f) == in_class(f, false, true));
    }
    cosafe += L::is_syntactic_cosafe(f) && !f.is_boolean() ? 1 : 0;
    safety += L::is_syntactic_safety(f) && !f.is_boolean() ? 1 : 0;
  }
  CHECK(cosafe > 100);
  CHECK(safety > 100);
}

}  // namespace transform_test
