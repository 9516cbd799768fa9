// SPDX-License-Identifier: MIT
// The hash-consed formula: identity, canonical n-ary operators, and every folding rule of
// the factories checked against an evaluation of the unfolded syntax tree.

#include <memory>
#include <random>
#include <thread>
#include <unordered_set>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/formula.hpp>

#include "support/bounded_equivalence.hpp"
#include "support/ltlf_eval.hpp"

namespace formula_test {

using tandem::ltl::Formula;
using tandem::ltl::Op;
using namespace tandem::ltl;

namespace {

Formula a() { return Formula::ap("a"); }
Formula b() { return Formula::ap("b"); }
Formula c() { return Formula::ap("c"); }

/// A syntax tree exactly as written, with no folding: the reference for the factories.
struct Raw {
  Op op;
  int ap = 0;
  std::vector<std::shared_ptr<Raw>> kids;
};
using RawPtr = std::shared_ptr<Raw>;

/// Textbook LTLf semantics of the raw tree on trace t: bit i of the result is the value at
/// position i (traces of at most 32 letters; no allocation, so it is fast enough to run on
/// every trace of the table).
std::uint32_t eval(const Raw& r, const tandem::testing::Trace& t) {
  const std::size_t n = t.size();
  std::uint32_t k[3] = {0, 0, 0};
  for (std::size_t j = 0; j < r.kids.size(); ++j) k[j] = eval(*r.kids[j], t);
  auto at = [](std::uint32_t m, std::size_t i) { return ((m >> i) & 1U) != 0; };
  std::uint32_t out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool v = false;
    switch (r.op) {
      case Op::ff:
        break;
      case Op::tt:
        v = true;
        break;
      case Op::ap:
        v = ((t[i] >> r.ap) & 1U) != 0;
        break;
      case Op::negation:
        v = !at(k[0], i);
        break;
      case Op::next:
        v = i + 1 >= n || at(k[0], i + 1);
        break;
      case Op::strong_next:
        v = i + 1 < n && at(k[0], i + 1);
        break;
      case Op::finally:
        for (std::size_t j = i; j < n && !v; ++j) v = at(k[0], j);
        break;
      case Op::globally:
        v = true;
        for (std::size_t j = i; j < n && v; ++j) v = at(k[0], j);
        break;
      case Op::until:
      case Op::weak_until:
        v = r.op == Op::weak_until;
        for (std::size_t j = i; j < n; ++j) {
          if (at(k[1], j)) {
            v = true;
            break;
          }
          if (!at(k[0], j)) {
            v = false;
            break;
          }
        }
        break;
      case Op::release:
      case Op::strong_release:
        v = r.op == Op::release;
        for (std::size_t j = i; j < n; ++j) {
          if (!at(k[1], j)) {
            v = false;
            break;
          }
          if (at(k[0], j)) {
            v = true;
            break;
          }
        }
        break;
      case Op::implication:
        v = !at(k[0], i) || at(k[1], i);
        break;
      case Op::equivalence:
        v = at(k[0], i) == at(k[1], i);
        break;
      case Op::exclusive_or:
        v = at(k[0], i) != at(k[1], i);
        break;
      case Op::conjunction:
        v = true;
        for (std::size_t j = 0; j < r.kids.size(); ++j) v = v && at(k[j], i);
        break;
      case Op::disjunction:
        for (std::size_t j = 0; j < r.kids.size(); ++j) v = v || at(k[j], i);
        break;
    }
    if (v) out |= 1U << i;
  }
  return out;
}

Formula build(const Raw& r) {
  switch (r.op) {
    case Op::ff:
      return Formula::ff();
    case Op::tt:
      return Formula::tt();
    case Op::ap:
      return Formula::ap("p" + std::to_string(r.ap));
    case Op::conjunction:
    case Op::disjunction: {
      std::vector<Formula> kids;
      for (const auto& k : r.kids) kids.push_back(build(*k));
      return Formula::multop(r.op, kids);
    }
    default:
      if (is_unary(r.op)) return Formula::unop(r.op, build(*r.kids[0]));
      return Formula::binop(r.op, build(*r.kids[0]), build(*r.kids[1]));
  }
}

/// Random raw trees that hit the folding rules often: many constants, repeated operands,
/// and negated copies of siblings.
class RawGenerator {
 public:
  explicit RawGenerator(std::uint64_t seed) : rng_(seed) {}
  RawPtr operator()(int size) {
    if (size <= 1) {
      auto r = std::make_shared<Raw>();
      const int k = pick(6);
      r->op = k == 0 ? Op::ff : k == 1 ? Op::tt : Op::ap;
      r->ap = pick(3);
      return r;
    }
    auto r = std::make_shared<Raw>();
    if (pick(3) == 0) {
      static constexpr Op unary[] = {Op::negation, Op::next, Op::strong_next, Op::finally,
                                     Op::globally};
      r->op = unary[pick(5)];
      r->kids.push_back((*this)(size - 1));
      return r;
    }
    static constexpr Op binary[] = {Op::conjunction, Op::disjunction,  Op::implication,
                                    Op::equivalence, Op::exclusive_or, Op::until,
                                    Op::release,     Op::weak_until,   Op::strong_release};
    r->op = binary[pick(9)];
    const int left = 1 + pick(size - 1);
    RawPtr x = (*this)(left);
    RawPtr y;
    switch (pick(4)) {
      case 0:
        y = x;  // the same operand twice
        break;
      case 1: {
        y = std::make_shared<Raw>();  // its negation
        y->op = Op::negation;
        y->kids.push_back(x);
        break;
      }
      default:
        y = (*this)(std::max(1, size - 1 - left));
    }
    r->kids = {x, y};
    if (pick(2) == 0) std::swap(r->kids[0], r->kids[1]);
    if (is_nary(r->op) && pick(3) == 0) r->kids.push_back((*this)(2));
    return r;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::mt19937_64 rng_;
};

}  // namespace

TEST_CASE("Formula: equal formulas are the same node", "[ltl][formula]") {
  const Formula f1 = finally(a() & finally(b()));
  const Formula f2 = finally(a() & finally(b()));
  CHECK(f1 == f2);
  CHECK(f1.node() == f2.node());
  CHECK(std::hash<Formula>{}(f1) == std::hash<Formula>{}(f2));
  CHECK(f1.structural_hash() == f2.structural_hash());
  CHECK_FALSE(f1 == finally(b() & finally(a())));
  CHECK(Formula() == Formula::tt());
  CHECK(f1.tree_size() == 5);
  CHECK(f1.depth() == 4);
}

TEST_CASE("Formula: n-ary operators are flattened, sorted and deduplicated", "[ltl][formula]") {
  const Formula x = (a() & b()) & c();
  CHECK(x == (c() & (b() & a())));
  CHECK(x == (a() & (b() & (c() & a()))));
  REQUIRE(x.arity() == 3);
  CHECK(x[0] == a());
  CHECK(x[1] == b());
  CHECK(x[2] == c());
  // Propositions and their negations by name, then bigger formulas.
  const Formula y = finally(a()) | !b() | c() | a();
  REQUIRE(y.arity() == 4);
  CHECK(y[0] == a());
  CHECK(y[1] == !b());
  CHECK(y[2] == c());
  CHECK(y[3] == finally(a()));
  const Formula z = (c() | (a() & b()));
  CHECK(z[0] == c());
  CHECK(z[1] == (a() & b()));
}

TEST_CASE("Formula: constants and complements fold", "[ltl][formula]") {
  CHECK((a() & Formula::ff()).is_ff());
  CHECK((a() | Formula::tt()).is_tt());
  CHECK((a() & Formula::tt()) == a());
  CHECK((finally(a()) & !finally(a()) & b()).is_ff());
  CHECK((globally(b()) | c() | !globally(b())).is_tt());
  CHECK((!!a()) == a());
  CHECK(finally(finally(a())) == finally(a()));
  CHECK(until(Formula::tt(), a()) == finally(a()));
  CHECK(next(Formula::tt()).is_tt());
  CHECK_FALSE(next(Formula::ff()).is_ff());  // weak next of false: "this is the last position"
  CHECK(strong_next(Formula::ff()).is_ff());
  CHECK_FALSE(strong_next(Formula::tt()).is_tt());  // "there is a next position"
  CHECK(equiv(b(), a()) == equiv(a(), b()));
  CHECK(exclusive_or(a(), !a()).is_tt());
}

TEST_CASE("Formula: every folding rule keeps the meaning on finite traces", "[ltl][formula]") {
  RawGenerator gen(20261213);
  tandem::testing::TraceTable table(3, 4);
  std::vector<tandem::testing::Trace> traces;
  for (std::size_t k = 0; k < table.size(); ++k) traces.push_back(table.trace(k));
  int folded = 0;
  for (int i = 0; i < 2000; ++i) {
    const RawPtr raw = gen(2 + i % 7);
    const Formula f = build(*raw);
    if (f.tree_size() < 2 * static_cast<unsigned>(2 + i % 7)) ++folded;
    const std::vector<char>& values = table.values(f);
    for (std::size_t k = 0; k < table.size(); ++k) {
      if ((values[k] != 0) != ((eval(*raw, traces[k]) & 1U) != 0)) {
        FAIL("folding changed the meaning of formula " << i << " on a trace of length "
                                                       << traces[k].size());
      }
    }
  }
  CHECK(folded > 100);
}

TEST_CASE("Formula: syntactic classes", "[ltl][formula]") {
  CHECK((a() & !b()).is_boolean());
  CHECK(finally(a() & finally(b())).is_syntactic_cosafe());
  CHECK_FALSE(finally(a()).is_syntactic_safety());
  CHECK(globally(!a()).is_syntactic_safety());
  CHECK_FALSE(globally(!a()).is_syntactic_cosafe());
  CHECK(until(!b(), a()).is_syntactic_cosafe());
  CHECK((finally(a()) & globally(!b())).is_syntactic_cosafe() == false);
  CHECK((!globally(a())).is_syntactic_cosafe());
  CHECK(implies(globally(a()), finally(b())).is_syntactic_cosafe());
  CHECK(next(a()).has_next());
  CHECK_FALSE(finally(a()).has_next());
  CHECK(until(a(), b()).is_nnf());
  CHECK_FALSE(implies(a(), b()).is_nnf());
  CHECK_FALSE((!finally(a())).is_nnf());
}

TEST_CASE("Formula: deep formulas build and walk without recursion", "[ltl][formula]") {
  Formula f = a();
  for (int i = 0; i < 100000; ++i) f = next(f);
  CHECK(f.depth() == 100001);
  std::size_t visited = 0;
  f.traverse([&](Formula) {
    ++visited;
    return false;
  });
  CHECK(visited == 100001);
  Formula g = b();
  for (int i = 0; i < 100000; ++i) g = next(g);
  CHECK(structural_less(f, g) != structural_less(g, f));
}

TEST_CASE("Formula: construction from several threads interns one node per formula",
          "[ltl][formula]") {
  // Each thread keeps its formulas (so their nodes stay alive) and they must be the very
  // same nodes in every thread.
  std::vector<std::vector<Formula>> seen(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([t, &seen] {
      for (int i = 0; i < 2000; ++i) {
        const Formula p = Formula::ap("t" + std::to_string(i % 50));
        seen[static_cast<std::size_t>(t)].push_back(
            until(p, finally(p & Formula::ap("q" + std::to_string(i % 7)))));
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 1; t < 4; ++t) CHECK(seen[static_cast<std::size_t>(t)] == seen[0]);
}

TEST_CASE("Formula: bad construction is refused", "[ltl][formula]") {
  CHECK_THROWS_AS(Formula::ap(""), tandem::Error);
  CHECK_THROWS_AS(Formula::unop(Op::until, a()), tandem::Error);
  CHECK_THROWS_AS(Formula::binop(Op::finally, a(), b()), tandem::Error);
  CHECK_THROWS_AS(Formula::multop(Op::until, {a(), b()}), tandem::Error);
}

}  // namespace formula_test
