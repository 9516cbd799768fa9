// SPDX-License-Identifier: MIT
/// \file to_dfa against the brute-force LTLf evaluator, minimality, regressions, bad input.

#include <cstdint>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/distance.hpp>
#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/monitor.hpp>
#include <tandem/automata/to_dfa.hpp>

#include "automata/explicit_minimal.hpp"
#include "support/ltlf_eval.hpp"
#include "support/random_formula.hpp"
#include "support/sanitizer.hpp"

namespace to_dfa_test {

namespace {

using tandem::automata::Dfa;
using tandem::automata::Letter;
using tandem::automata::Semantics;
using tandem::automata::State;
using tandem::ltl::Formula;

Formula ap(const char* name) { return Formula::ap(name); }

/// Letter over the evaluator's p0..pn-1 to a letter over the Dfa's own proposition list.
struct LetterMap {
  LetterMap(const Dfa& dfa, unsigned n) {
    for (unsigned i = 0; i < n; ++i) {
      auto k = dfa.ap_index("p" + std::to_string(i));
      bit.push_back(k ? static_cast<int>(*k) : -1);
    }
  }
  Letter operator()(Letter l) const {
    Letter r = 0;
    for (std::size_t i = 0; i < bit.size(); ++i)
      if (bit[i] >= 0 && ((l >> i) & 1U) != 0) r |= Letter{1} << static_cast<unsigned>(bit[i]);
    return r;
  }
  std::vector<int> bit;
};

void check_against_evaluator(Formula f, unsigned num_aps, std::size_t max_len,
                             std::mt19937_64& rng) {
  const Dfa dfa = tandem::automata::to_dfa(f);
  tandem::testing::LtlfEvaluator eval(tandem::testing::numbered_names("p", num_aps));
  const LetterMap map(dfa, num_aps);
  std::size_t mismatches = 0;
  tandem::testing::for_each_trace(num_aps, max_len, [&](const tandem::testing::Trace& t) {
    std::vector<Letter> w;
    for (Letter l : t) w.push_back(map(l));
    if (dfa.accepts(w) != eval.holds(f, t)) ++mismatches;
  });
  // Random longer traces.
  std::uniform_int_distribution<Letter> letter(0, (Letter{1} << num_aps) - 1);
  for (int k = 0; k < 8; ++k) {
    tandem::testing::Trace t(6 + static_cast<std::size_t>(k) * 2);
    for (auto& l : t) l = letter(rng);
    std::vector<Letter> w;
    for (Letter l : t) w.push_back(map(l));
    if (dfa.accepts(w) != eval.holds(f, t)) ++mismatches;
  }
  INFO("formula: " << tandem::ltl::to_string(f));
  REQUIRE(mismatches == 0);
  // Minimal and trim: an independent minimization finds no smaller automaton, and every
  // state can reach acceptance.
  const bool empty = tandem::automata::is_empty(dfa);
  REQUIRE(tandem::testing::explicit_minimal_size(dfa) == (empty ? 0 : dfa.num_states()));
  if (empty) REQUIRE(dfa.num_states() == 1);
  const auto dist = tandem::automata::distance_to_acceptance(dfa);
  if (dfa.num_states() > 1 || dfa.accepting(0) || dfa.num_edges() > 0)
    for (std::size_t d : dist) REQUIRE(d != tandem::automata::unreachable);
}

}  // namespace

TEST_CASE("to_dfa: the paper's Figure 1 formula has 5 states", "[automata][to_dfa]") {
  const Formula f =
      finally(ap("book") & finally(ap("desk_a"))) & finally(ap("juice") & finally(ap("desk_a")));
  const Dfa dfa = tandem::automata::to_dfa(f);
  REQUIRE(dfa.num_states() == 5);
  REQUIRE(dfa.initial() == 0);
  REQUIRE_FALSE(dfa.accepting(0));
  const Letter book = dfa.letter({"book"});
  const Letter juice = dfa.letter({"juice"});
  const Letter desk = dfa.letter({"desk_a"});
  const std::vector<Letter> good{book, juice, desk};
  const std::vector<Letter> bad{desk, book, juice};
  CHECK(dfa.accepts(good));
  CHECK_FALSE(dfa.accepts(bad));
  CHECK(dfa.accepts(std::vector<Letter>{book | juice | desk}));
  CHECK_FALSE(dfa.accepts(std::vector<Letter>{}));
  // One edge per (source, target) pair; the guards of a state are disjoint.
  const auto& g = dfa.graph();
  REQUIRE(boost::num_edges(g) == dfa.num_edges());
  for (State s = 0; s < dfa.num_states(); ++s) {
    std::vector<State> targets;
    for (auto e : boost::make_iterator_range(boost::out_edges(s, g))) {
      for (State t : targets) REQUIRE(t != boost::target(e, g));
      targets.push_back(boost::target(e, g));
    }
    REQUIRE(dfa.sink_guard(s).is_false());  // the formula is never violated for good
  }
  const auto dist = tandem::automata::distance_to_acceptance(dfa);
  CHECK(dist[0] == 1);
}

TEST_CASE("to_dfa: regressions where Spot's compositional translation erred",
          "[automata][to_dfa]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  // !(a -> (G b | a U b)) accepts {a};{}.
  const Dfa d1 = tandem::automata::to_dfa(!implies(a, globally(b) | until(a, b)));
  CHECK(d1.accepts(std::vector<Letter>{d1.letter({"a"}), d1.letter({})}));
  // G p3 & ((G p3 xor (p0 <-> G p4)) W X p0): minimal is 9 states (Spot gave 12).
  const Formula p0 = ap("p0");
  const Formula p3 = ap("p3");
  const Formula p4 = ap("p4");
  const Formula f2 =
      globally(p3) & weak_until(exclusive_or(globally(p3), equiv(p0, globally(p4))), next(p0));
  const Dfa d2 = tandem::automata::to_dfa(f2);
  CHECK(d2.num_states() == 9);
  CHECK(tandem::testing::explicit_minimal_size(d2) == 9);
  std::mt19937_64 rng(7);
  check_against_evaluator(f2, 5, 3, rng);
}

TEST_CASE("to_dfa: constants and simple formulas", "[automata][to_dfa]") {
  const Dfa t = tandem::automata::to_dfa(Formula::tt());
  REQUIRE(t.num_states() == 2);  // initial (nothing read) and accepting
  CHECK_FALSE(t.accepts(std::vector<Letter>{}));
  CHECK(t.accepts(std::vector<Letter>{0}));
  const Dfa f = tandem::automata::to_dfa(Formula::ff());
  REQUIRE(f.num_states() == 1);
  CHECK_FALSE(f.accepting(0));
  CHECK(f.num_edges() == 0);
  CHECK(tandem::automata::is_empty(f));
  // X false (weak) holds exactly on traces of length 1.
  const Dfa last = tandem::automata::to_dfa(next(Formula::ff()));
  CHECK(last.accepts(std::vector<Letter>{0}));
  CHECK_FALSE(last.accepts(std::vector<Letter>{0, 0}));
  // X[!] true: length at least 2.
  const Dfa two = tandem::automata::to_dfa(strong_next(Formula::tt()));
  CHECK_FALSE(two.accepts(std::vector<Letter>{0}));
  CHECK(two.accepts(std::vector<Letter>{0, 0, 0}));
}

TEST_CASE("to_dfa: random formulas agree with the brute-force evaluator and are minimal",
          "[automata][to_dfa][random]") {
  std::mt19937_64 rng(20240601);
  struct Run {
    unsigned aps;
    unsigned formulas;
    std::size_t max_len;
  };
  // 2,490 formulas, every trace up to length 5 for 150 of them (1 in 8 of them under the
  // sanitizers). TANDEM_AUTOMATA_LONG=1 runs 4,300 formulas on longer traces (every trace up to
  // length 5 over 2 and 3 propositions, 4 over 3, 3 over 4 and 5).
  std::vector<Run> runs{Run{2, 2000, 3}, Run{2, 150, 5}, Run{3, 300, 3}, Run{4, 30, 2},
                        Run{5, 10, 2}};
  if (std::getenv("TANDEM_AUTOMATA_LONG") != nullptr)
    runs = {Run{2, 3000, 5}, Run{3, 1000, 4}, Run{3, 50, 5}, Run{4, 200, 3}, Run{5, 50, 3}};
  for (const Run run : runs) {
    tandem::testing::RandomFormulas gen(1000U + run.aps, run.aps);
    for (unsigned i = 0; i < run.formulas; ++i) {
      const Formula f = gen(1 + static_cast<unsigned>(i % 10));
      if (i % tandem::testing::sample_stride != 0) continue;  // under the sanitizers: 1 in 8
      check_against_evaluator(f, run.aps, run.max_len, rng);
    }
  }
}

TEST_CASE("to_dfa: co-safe semantics gives the good prefixes", "[automata][to_dfa][cosafe]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  // F a: good prefixes are those containing a.
  const Dfa fa = tandem::automata::to_dfa(finally(a), Semantics::cosafe);
  CHECK(fa.num_states() == 2);
  CHECK(fa.accepts(std::vector<Letter>{0, 1}));
  CHECK_FALSE(fa.accepts(std::vector<Letter>{0, 0}));
  // X a with infinite-word next: a at the second position; X[!] is the same.
  const Dfa xa = tandem::automata::to_dfa(next(a), Semantics::cosafe);
  const Dfa sxa = tandem::automata::to_dfa(strong_next(a), Semantics::cosafe);
  CHECK(xa.num_states() == sxa.num_states());
  CHECK_FALSE(xa.accepts(std::vector<Letter>{1}));
  CHECK(xa.accepts(std::vector<Letter>{0, 1}));
  // A good prefix that is not informative: after one letter, F b | F !b is valid.
  const Dfa patho = tandem::automata::to_dfa(a & next(finally(b) | finally(!b)), Semantics::cosafe);
  CHECK(patho.accepts(std::vector<Letter>{patho.letter({"a"})}));
  CHECK_FALSE(patho.accepts(std::vector<Letter>{patho.letter({})}));
  // !G !a is co-safe (the negation of a safety formula) and means F a.
  const Dfa nga = tandem::automata::to_dfa(!globally(!a), Semantics::cosafe);
  CHECK(nga.num_states() == 2);
  CHECK(nga.accepts(std::vector<Letter>{0, 1}));
  // a U b
  const Dfa ub = tandem::automata::to_dfa(until(a, b), Semantics::cosafe);
  CHECK(ub.accepts(std::vector<Letter>{ub.letter({"a"}), ub.letter({"b"})}));
  CHECK_FALSE(ub.accepts(std::vector<Letter>{ub.letter({"a"}), ub.letter({})}));
}

TEST_CASE("to_dfa: bad input is refused clearly", "[automata][to_dfa][errors]") {
  // More propositions than the budget (any number fits a letter: the limit is a budget).
  std::vector<Formula> many;
  for (int i = 0; i < 65; ++i) many.push_back(finally(Formula::ap("q" + std::to_string(i))));
  tandem::automata::DfaOptions few;
  few.max_propositions = 64;
  const Formula big = tandem::ltl::disjunction(many);
  CHECK_THROWS_AS(tandem::automata::to_dfa(big, Semantics::finite, few),
                  tandem::automata::PropositionBudgetError);
  CHECK_THROWS_WITH(tandem::automata::to_dfa(big, Semantics::finite, few),
                    Catch::Contains("65 atomic propositions") && Catch::Contains("64"));
  CHECK(tandem::automata::to_dfa(big).num_states() == 2);
  // The conjunction of 65 visits has 2^65 states: the state budget says so.
  tandem::automata::DfaOptions small;
  small.max_states = 5000;
  CHECK_THROWS_AS(
      tandem::automata::to_dfa(tandem::ltl::conjunction(many), Semantics::finite, small),
      tandem::automata::StateBudgetError);
  // The state budget.
  std::vector<Formula> visits;
  for (int i = 0; i < 10; ++i) visits.push_back(finally(Formula::ap("v" + std::to_string(i))));
  tandem::automata::DfaOptions budget;
  budget.max_states = 100;
  CHECK_THROWS_AS(
      tandem::automata::to_dfa(tandem::ltl::conjunction(visits), Semantics::finite, budget),
      tandem::automata::StateBudgetError);
  CHECK_THROWS_WITH(
      tandem::automata::to_dfa(tandem::ltl::conjunction(visits), Semantics::finite, budget),
      Catch::Contains("100 states") && Catch::Contains("size"));
  // Not co-safe.
  CHECK_THROWS_AS(tandem::automata::to_dfa(globally(ap("a")), Semantics::cosafe),
                  tandem::automata::NotCosafeError);
  CHECK_THROWS_WITH(
      tandem::automata::to_dfa(finally(ap("b")) & globally(ap("a")), Semantics::cosafe),
      Catch::Contains("operator G") && Catch::Contains("'G a'"));
  CHECK_THROWS_WITH(tandem::automata::to_dfa(!finally(ap("a")), Semantics::cosafe),
                    Catch::Contains("operator F"));
}

TEST_CASE("Monitor: accepted, possible, violated", "[automata][monitor]") {
  using tandem::automata::Verdict;
  const Formula f = finally(ap("a")) & globally(!ap("b"));
  const Dfa dfa = tandem::automata::to_dfa(f);
  tandem::automata::Monitor m(dfa);
  CHECK(m.verdict() == Verdict::possible);
  CHECK(m.step(0) == Verdict::possible);
  CHECK(m.step(dfa.letter({"a"})) == Verdict::accepted);
  CHECK(m.step(0) == Verdict::accepted);
  CHECK(m.step(dfa.letter({"b"})) == Verdict::violated);
  CHECK_FALSE(m.state().has_value());
  CHECK(m.step(dfa.letter({"a"})) == Verdict::violated);
  m.reset();
  CHECK(m.verdict() == Verdict::possible);
  CHECK(m.distance() == 1);
}

TEST_CASE("to_dfa: each state's formula describes the language from that state",
          "[automata][to_dfa][formulas]") {
  tandem::testing::RandomFormulas gen(314, 3);
  for (int i = 0; i < 120; ++i) {
    const Formula f = gen(2 + static_cast<unsigned>(i % 9));
    const Dfa dfa = tandem::automata::to_dfa(f);
    INFO("formula: " << tandem::ltl::to_string(f));
    for (State s = 0; s < dfa.num_states(); ++s) {
      REQUIRE(dfa.formula(s).has_value());
      const Dfa from_s(dfa.aps(), dfa.graph(), s);
      const Dfa of_formula = tandem::automata::to_dfa(*dfa.formula(s));
      INFO("state " << s << ": " << tandem::ltl::to_string(*dfa.formula(s)));
      REQUIRE(tandem::automata::equivalent(from_s, of_formula));
    }
  }
}

TEST_CASE("to_dfa: co-safe good prefixes contain the informative ones and are closed",
          "[automata][to_dfa][cosafe]") {
  // Syntactically co-safe formulas in negation normal form. A word whose prefix satisfies
  // the formula on finite traces with strong next is a good prefix; good prefixes stay
  // good when extended.
  tandem::testing::RandomFormulas gen(2718, 3);
  gen.set_operators({tandem::ltl::Op::next, tandem::ltl::Op::strong_next, tandem::ltl::Op::finally},
                    {tandem::ltl::Op::conjunction, tandem::ltl::Op::disjunction,
                     tandem::ltl::Op::until, tandem::ltl::Op::strong_release});
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<Letter> letter(0, 7);
  for (int i = 0; i < 150; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 9));
    REQUIRE(f.is_syntactic_cosafe());
    // X as strong next: finite-trace satisfaction is then "informative".
    auto strong = [](auto&& self, Formula g) -> Formula {
      if (g.op() == tandem::ltl::Op::next) return strong_next(self(self, g[0]));
      return g.map([&](Formula k) { return self(self, k); });
    };
    const Formula fs = strong(strong, f);
    const Dfa good = tandem::automata::to_dfa(f, Semantics::cosafe);
    const Dfa informative = tandem::automata::to_dfa(fs);
    INFO("formula: " << tandem::ltl::to_string(f));
    REQUIRE(tandem::automata::is_subset(informative, good));
    const Dfa x_weak = tandem::automata::to_dfa(f, Semantics::cosafe);
    REQUIRE(tandem::automata::equivalent(x_weak, tandem::automata::to_dfa(fs, Semantics::cosafe)));
    tandem::testing::for_each_trace(3, 3, [&](const tandem::testing::Trace& t) {
      std::vector<Letter> w(t.begin(), t.end());
      const std::vector<Letter> wg = [&] {
        std::vector<Letter> r;
        for (Letter l : w) {
          std::vector<std::string> on;
          for (unsigned k = 0; k < 3; ++k)
            if (((l >> k) & 1U) != 0) on.push_back("p" + std::to_string(k));
          r.push_back(good.letter(on));
        }
        return r;
      }();
      if (!good.accepts(wg)) return;
      std::vector<Letter> longer = wg;
      for (int k = 0; k < 4; ++k) {
        longer.push_back(letter(rng) & ((Letter{1} << good.aps().size()) - 1));
        REQUIRE(good.accepts(longer));
      }
    });
  }
}

}  // namespace to_dfa_test
