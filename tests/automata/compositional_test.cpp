// SPDX-License-Identifier: MIT
/// \file The compositional and the direct constructions give the same minimal DFA, right
/// on every formula: against each other, the brute-force evaluator and MONA, on the random
/// sets and on seeded conjunctions of patterns (the shape of SYNTCOMP's random LTLf set).

#include <cstdlib>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata.hpp>

#include "automata/explicit_minimal.hpp"
#include "support/ltlf_eval.hpp"
#include "support/mona.hpp"
#include "support/random_formula.hpp"
#include "support/sanitizer.hpp"
#include "support/skip.hpp"

namespace compositional_test {

namespace {

using tandem::automata::Construction;
using tandem::automata::Dfa;
using tandem::automata::DfaOptions;
using tandem::automata::Letter;
using tandem::automata::Semantics;
using tandem::ltl::Formula;

Dfa build(Formula f, Construction c) {
  DfaOptions o;
  o.construction = c;
  return tandem::automata::to_dfa(f, Semantics::finite, o);
}

std::string hoa(const Dfa& d) {
  std::ostringstream s;
  tandem::automata::write_hoa(s, d);
  return s.str();
}

/// Both constructions give the very same automaton, and it agrees with the evaluator on
/// every trace up to `max_len` over p0..p(n-1).
void check_both(Formula f, unsigned n, std::size_t max_len) {
  INFO("formula: " << tandem::ltl::to_string(f));
  const Dfa direct = build(f, Construction::direct);
  const Dfa split = build(f, Construction::compositional);
  REQUIRE(split.aps() == direct.aps());
  REQUIRE(split.num_states() == direct.num_states());
  REQUIRE(hoa(split) == hoa(direct));
  std::vector<std::string> names;
  for (unsigned i = 0; i < n; ++i) names.push_back("p" + std::to_string(i));
  tandem::testing::LtlfEvaluator eval(names);
  std::vector<int> bit;
  for (unsigned i = 0; i < n; ++i) {
    const auto k = split.ap_index(names[i]);
    bit.push_back(k ? static_cast<int>(*k) : -1);
  }
  tandem::testing::for_each_trace(n, max_len, [&](const tandem::testing::Trace& t) {
    std::vector<Letter> w;
    for (Letter l : t) {
      Letter x = 0;
      for (unsigned i = 0; i < n; ++i)
        if (bit[i] >= 0 && ((l >> i) & 1U) != 0) x |= Letter{1} << bit[i];
      w.push_back(x);
    }
    REQUIRE(split.accepts(w) == eval.holds(f, t));
  });
  const bool empty = tandem::automata::is_empty(split);
  if (split.aps().size() <= 6)
    REQUIRE(tandem::testing::explicit_minimal_size(split) == (empty ? 0 : split.num_states()));
}

/// Conjunctions of implications between temporal patterns (as in SYNTCOMP's Random/Lydia
/// set): G F a -> G F b & G F c, G !(a & b), G(a -> X[!] b), a U b, ..., over
/// propositions shared between conjuncts now and then.
Formula pattern_conjunction(std::mt19937_64& rng, unsigned props, unsigned conjuncts) {
  std::uniform_int_distribution<unsigned> pick(0, props - 1);
  std::uniform_int_distribution<int> kind(0, 7);
  auto p = [&] { return Formula::ap("p" + std::to_string(pick(rng))); };
  auto pattern = [&]() -> Formula {
    const Formula a = p();
    const Formula b = p();
    switch (kind(rng)) {
      case 0:
        return globally(finally(a));
      case 1:
        return globally(!(a & b));
      case 2:
        return globally(implies(a, strong_next(b)));
      case 3:
        return until(a, b);
      case 4:
        return finally(globally(a));
      case 5:
        return globally(implies(a, finally(b)));
      case 6:
        return weak_until(!a, b);
      default:
        return strong_next(finally(a));
    }
  };
  std::vector<Formula> parts;
  for (unsigned k = 0; k < conjuncts; ++k) {
    switch (kind(rng) % 4) {
      case 0:
        parts.push_back(implies(pattern(), pattern() & pattern()));
        break;
      case 1:
        parts.push_back(implies(pattern(), implies(pattern(), pattern() & pattern())));
        break;
      case 2:
        parts.push_back(equiv(pattern(), pattern()));
        break;
      default:
        parts.push_back(pattern() | exclusive_or(pattern(), pattern()));
        break;
    }
  }
  return tandem::ltl::conjunction(parts);
}

}  // namespace

TEST_CASE("Compositional: random formulas give the direct construction's automaton",
          "[automata][compositional][random]") {
  // Sized for the sanitizer build; TANDEM_AUTOMATA_LONG=1 runs more and longer traces.
  struct Run {
    unsigned aps;
    unsigned formulas;
    std::size_t max_len;
  };
  std::vector<Run> runs{Run{2, 800, 3}, Run{3, 300, 3}, Run{4, 60, 2}};
  if (std::getenv("TANDEM_AUTOMATA_LONG") != nullptr)
    runs = {Run{2, 3000, 5}, Run{3, 1000, 4}, Run{4, 200, 3}, Run{5, 50, 3}};
  for (const Run run : runs) {
    tandem::testing::RandomFormulas gen(7000U + run.aps, run.aps);
    for (unsigned i = 0; i < run.formulas; ++i)
      check_both(gen(2 + static_cast<unsigned>(i % 14)), run.aps, run.max_len);
  }
}

TEST_CASE("Compositional: the regressions where Spot's compositional translation erred",
          "[automata][compositional]") {
  const Formula a = Formula::ap("p0");
  const Formula b = Formula::ap("p1");
  const Formula p3 = Formula::ap("p3");
  const Formula p4 = Formula::ap("p4");
  check_both(!implies(a, globally(b) | until(a, b)), 2, 4);
  const Formula f2 =
      globally(p3) & weak_until(exclusive_or(globally(p3), equiv(a, globally(p4))), next(a));
  check_both(f2, 5, 3);
  CHECK(build(f2, Construction::compositional).num_states() == 9);
  // xor and <-> of temporal operands, where the empty word matters to a complement.
  check_both(equiv(globally(a), finally(b)), 2, 4);
  check_both(exclusive_or(next(Formula::ff()), globally(a)), 2, 4);
  check_both(!(globally(a) | finally(b)), 2, 4);
}

TEST_CASE("Compositional: seeded conjunctions of patterns agree with MONA on both paths",
          "[automata][compositional][mona]") {
  std::mt19937_64 rng(1717);
  std::vector<Formula> fs;
  std::vector<Dfa> direct;
  std::vector<Dfa> split;
  std::vector<std::vector<std::string>> aps;
  // Under the sanitizers, every 8th of the 60 (the generator still draws all of them, so
  // the ones checked are the same formulas as in the Release run).
  for (int i = 0; i < 60; ++i) {
    const unsigned props = 4 + static_cast<unsigned>(i % 5);
    const Formula f = pattern_conjunction(rng, props, 2 + static_cast<unsigned>(i % 3));
    if (static_cast<std::size_t>(i) % tandem::testing::sample_stride != 0) continue;
    INFO("formula: " << tandem::ltl::to_string(f));
    direct.push_back(build(f, Construction::direct));
    split.push_back(build(f, Construction::compositional));
    REQUIRE(hoa(split.back()) == hoa(direct.back()));
    if (i < 20) check_both(f, props, 2);
    fs.push_back(f);
    aps.push_back(direct.back().aps());
  }
  if (!tandem::testing::mona_available())
    TANDEM_SKIP("mona is not installed (/usr/bin/mona): the MONA oracle did not run");
  const auto mona = tandem::testing::run_mona_batch(fs, aps, 120);
  for (std::size_t k = 0; k < fs.size(); ++k) {
    INFO("formula: " << tandem::ltl::to_string(fs[k]));
    REQUIRE(mona[k]);
    REQUIRE_FALSE(tandem::automata::distinguishing_word(split[k], mona[k]->dfa));
    REQUIRE_FALSE(tandem::automata::distinguishing_word(direct[k], mona[k]->dfa));
  }
}

TEST_CASE("Compositional: random formulas agree with MONA on the compositional path",
          "[automata][compositional][mona]") {
  if (!tandem::testing::mona_available())
    TANDEM_SKIP("mona is not installed (/usr/bin/mona): the MONA oracle did not run");
  tandem::testing::RandomFormulas gen(9090, 3);
  std::vector<Formula> fs;
  std::vector<Dfa> ours;
  std::vector<std::vector<std::string>> aps;
  for (int i = 0; i < 200; ++i) {
    fs.push_back(gen(3 + static_cast<unsigned>(i % 12)));
    ours.push_back(build(fs.back(), Construction::compositional));
    aps.push_back(ours.back().aps());
  }
  const auto mona = tandem::testing::run_mona_batch(fs, aps, 120);
  for (std::size_t k = 0; k < fs.size(); ++k) {
    INFO("formula: " << tandem::ltl::to_string(fs[k]));
    REQUIRE(mona[k]);
    REQUIRE_FALSE(tandem::automata::distinguishing_word(ours[k], mona[k]->dfa));
    const bool empty = tandem::automata::is_empty(ours[k]);
    REQUIRE(tandem::testing::explicit_minimal_size(mona[k]->dfa) ==
            (empty ? 0 : ours[k].num_states()));
  }
}

TEST_CASE("Compositional: each state's formula describes the language from that state",
          "[automata][compositional][formulas]") {
  std::mt19937_64 rng(31);
  for (int i = 0; i < 25; ++i) {
    const Formula f = pattern_conjunction(rng, 3, 2);
    const Dfa dfa = build(f, Construction::compositional);
    INFO("formula: " << tandem::ltl::to_string(f));
    for (tandem::automata::State s = 0; s < dfa.num_states(); ++s) {
      REQUIRE(dfa.formula(s).has_value());
      const Dfa from_s(dfa.aps(), dfa.graph(), s);
      INFO("state " << s << ": " << tandem::ltl::to_string(*dfa.formula(s)));
      REQUIRE(tandem::automata::equivalent(from_s, build(*dfa.formula(s), Construction::direct)));
    }
  }
}

}  // namespace compositional_test
