// SPDX-License-Identifier: MIT
/// \file Automata over more than 64 propositions: guards, letters, to_dfa, operations and
/// output, against the brute-force evaluator and MONA.

#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata.hpp>

#include "support/ltlf_eval.hpp"
#include "support/mona.hpp"
#include "support/random_formula.hpp"
#include "support/sanitizer.hpp"
#include "support/skip.hpp"

namespace wide_test {

namespace {

using tandem::automata::Dfa;
using tandem::automata::Guard;
using tandem::automata::Letter;
using tandem::automata::WideCube;
using tandem::automata::WideLetter;
using tandem::ltl::Formula;

Formula q(std::size_t i) { return Formula::ap("q" + std::to_string(i)); }

/// A random letter over n propositions, each true with probability `p`.
WideLetter random_letter(std::size_t n, double p, std::mt19937_64& rng) {
  std::bernoulli_distribution on(p);
  WideLetter l;
  for (std::size_t i = 0; i < n; ++i)
    if (on(rng)) l.set(i);
  return l;
}

/// A letter over the evaluator's q0..qn-1 as a letter of `dfa`.
WideLetter to_dfa_letter(const Dfa& dfa, const WideLetter& l, std::size_t n) {
  WideLetter r;
  for (std::size_t i = 0; i < n; ++i)
    if (l.test(i))
      if (auto k = dfa.ap_index("q" + std::to_string(i))) r.set(*k);
  return r;
}

/// A seeded conjunction of patterns over q0..q(n-1): responses, orders, avoidances and
/// visits over propositions picked anywhere in the range, and one visit of any of all of
/// them (so that the automaton has every proposition).
Formula patterns(std::size_t n, unsigned conjuncts, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::uniform_int_distribution<int> kind(0, 5);
  std::vector<Formula> parts;
  std::vector<Formula> all;
  for (std::size_t i = 0; i < n; ++i) all.push_back(q(i));
  parts.push_back(finally(tandem::ltl::disjunction(all)));
  for (unsigned k = 0; k < conjuncts; ++k) {
    const Formula a = q(pick(rng));
    const Formula b = q(pick(rng));
    switch (kind(rng)) {
      case 0:
        parts.push_back(globally(implies(a, finally(b))));
        break;
      case 1:
        parts.push_back(until(!b, a));
        break;
      case 2:
        parts.push_back(globally(implies(a, next(b))));
        break;
      case 3:
        parts.push_back(finally(a & next(finally(b))));
        break;
      case 4:
        parts.push_back(globally(!a) | finally(b));
        break;
      default:
        parts.push_back(weak_until(a, b));
        break;
    }
  }
  return tandem::ltl::conjunction(parts);
}

}  // namespace

TEST_CASE("Wide: letters and guards past the 64th proposition", "[automata][wide]") {
  WideLetter l;
  CHECK(l.none());
  l.set(3);
  l.set(130);
  CHECK(l.test(130));
  CHECK_FALSE(l.test(129));
  CHECK(l.count() == 2);
  CHECK_FALSE(l.fits_letter());
  CHECK(l.extent() == 131);
  l.set(130, false);
  CHECK(l.fits_letter());
  CHECK(l == WideLetter(Letter{8}));
  // Guards over propositions 0..199: every operation against evaluation on letters.
  std::mt19937_64 rng(65);
  std::uniform_int_distribution<std::size_t> prop(0, 199);
  auto random_guard = [&] {
    Guard g;
    // (Small covers: a complement of a cover of disjoint cubes can have a product of their
    // sizes many cubes.)
    for (int c = 0; c < 2; ++c) {
      Guard cube = Guard::top();
      for (int k = 0; k < 3; ++k) cube = cube & Guard::literal(prop(rng), (rng() & 1U) != 0);
      g = g | cube;
    }
    return g;
  };
  for (int i = 0; i < 60; ++i) {
    const Guard a = random_guard();
    const Guard b = random_guard();
    const Guard both = a & b;
    const Guard either = a | b;
    const Guard not_a = !a;
    REQUIRE((a | !a).is_true());
    REQUIRE((a & !a).is_false());
    REQUIRE(equivalent(!(a & b), !a | !b));
    for (int k = 0; k < 200; ++k) {
      // Letters that satisfy a cube of a (or not) are the interesting ones.
      WideLetter x = random_letter(200, 0.5, rng);
      if (k % 2 == 0) {
        const auto cubes = a.wide_cubes();
        const WideCube& c = cubes[static_cast<std::size_t>(k) % cubes.size()];
        x = without(x, c.care) | c.value;
      }
      REQUIRE(both(x) == (a(x) && b(x)));
      REQUIRE(either(x) == (a(x) || b(x)));
      REQUIRE(not_a(x) == !a(x));
    }
  }
  // A guard past the 64th proposition has no narrow cubes, and says so.
  const Guard wide = Guard::literal(70) & Guard::literal(1, false);
  CHECK_FALSE(wide.fits_letter());
  CHECK_THROWS_WITH(wide.cubes(),
                    Catch::Contains("past the 64th") && Catch::Contains("wide_cubes"));
  CHECK(wide.wide_cubes().size() == 1);
  CHECK(wide.wide_support().test(70));
  CHECK(tandem::automata::to_hoa_label(wide) == "!1&70");
  // Narrow guards stay narrow (the planner reads their cubes), and wide cubes within the
  // first 64 propositions are kept narrow.
  const Guard narrow = (Guard::literal(3) | Guard::literal(2, false)) & !Guard::literal(63);
  CHECK(narrow.fits_letter());
  CHECK(narrow.cubes().size() == 2);
  const Guard back(std::vector<WideCube>{WideCube(tandem::automata::Cube{6, 2})});
  CHECK(back.fits_letter());
  CHECK(back.cubes().front() == tandem::automata::Cube{6, 2});
  CHECK((wide & Guard::literal(70, false)).fits_letter());  // false
}

TEST_CASE("Wide: 65 to 200 propositions agree with the brute-force evaluator and MONA",
          "[automata][wide][mona]") {
  std::mt19937_64 rng(200);
  std::vector<Formula> fs;
  std::vector<Dfa> ours;
  std::vector<std::vector<std::string>> aps;
  // Under the sanitizers (-O0, 100x slower here): the narrowest and the widest, one formula
  // of each shape.
  const std::vector<std::size_t> widths = tandem::testing::sanitized
                                              ? std::vector<std::size_t>{65, 200}
                                              : std::vector<std::size_t>{65, 80, 130, 200};
  const int per_width = tandem::testing::sanitized ? 3 : 6;
  for (const std::size_t n : widths) {
    for (int i = 0; i < per_width; ++i) {
      const Formula f = patterns(n, 2 + static_cast<unsigned>(i % 3), rng);
      INFO("formula: " << tandem::ltl::to_string(f));
      const Dfa d = tandem::automata::to_dfa(f);
      REQUIRE(d.aps().size() == n);
      // The direct and compositional constructions give the same automaton.
      tandem::automata::DfaOptions direct;
      direct.construction = tandem::automata::Construction::direct;
      tandem::automata::DfaOptions split;
      split.construction = tandem::automata::Construction::compositional;
      const Dfa dd = tandem::automata::to_dfa(f, tandem::automata::Semantics::finite, direct);
      const Dfa dc = tandem::automata::to_dfa(f, tandem::automata::Semantics::finite, split);
      REQUIRE(dd.num_states() == d.num_states());
      REQUIRE(dc.num_states() == d.num_states());
      REQUIRE(dc.aps() == dd.aps());
      std::ostringstream hd;
      std::ostringstream hc;
      tandem::automata::write_hoa(hd, dd);
      tandem::automata::write_hoa(hc, dc);
      REQUIRE(hd.str() == hc.str());
      // Random traces, with few and with many propositions true.
      tandem::testing::LtlfEvaluator eval(tandem::testing::numbered_names("q", n));
      for (int k = 0; k < 300; k += static_cast<int>(tandem::testing::sample_stride)) {
        std::vector<WideLetter> t(1 + static_cast<std::size_t>(k % 7));
        for (auto& l : t) l = random_letter(n, k % 3 == 0 ? 0.5 : 0.02, rng);
        std::vector<WideLetter> w;
        for (const auto& l : t) w.push_back(to_dfa_letter(d, l, n));
        REQUIRE(d.accepts(w) == eval.holds_on(f, t));
        REQUIRE(dc.accepts(w) == d.accepts(w));
      }
      fs.push_back(f);
      aps.push_back(d.aps());
      ours.push_back(d);
    }
  }
  if (!tandem::testing::mona_available())
    TANDEM_SKIP("mona is not installed (/usr/bin/mona): the MONA oracle did not run");
  const auto mona = tandem::testing::run_mona_batch(fs, aps, 120);
  for (std::size_t k = 0; k < fs.size(); ++k) {
    INFO("formula: " << tandem::ltl::to_string(fs[k]));
    REQUIRE(mona[k]);
    const auto w = tandem::automata::distinguishing_word(ours[k], mona[k]->dfa);
    INFO("distinguishing word: " << (w ? tandem::automata::to_string(*w) : "none"));
    REQUIRE_FALSE(w);
  }
}

TEST_CASE("Wide: a Dfa over 70 propositions, its letters, products and output",
          "[automata][wide]") {
  std::vector<Formula> visits;
  for (std::size_t i = 0; i < 70; ++i) visits.push_back(finally(q(i)));
  // Any one of 70 visits: two states; the last proposition is number 70.
  const Dfa any = tandem::automata::to_dfa(tandem::ltl::disjunction(visits));
  REQUIRE(any.aps().size() == 70);
  REQUIRE(any.num_states() == 2);
  const std::string last = any.aps().back();
  CHECK_THROWS_WITH(any.letter({last}),
                    Catch::Contains("number 70") && Catch::Contains("wide_letter"));
  CHECK(any.accepts(std::vector<WideLetter>{any.wide_letter({}), any.wide_letter({last})}));
  CHECK_FALSE(any.accepts(std::vector<WideLetter>{any.wide_letter({}), any.wide_letter({})}));
  // A Letter reads the first 64 propositions, the others false.
  CHECK(any.accepts(std::vector<Letter>{any.letter({any.aps().front()})}));
  // The graph's guards mention proposition 69: wide cubes.
  bool wide_guard = false;
  const auto& g = any.graph();
  for (auto e : boost::make_iterator_range(boost::edges(g)))
    wide_guard = wide_guard || !g[e].guard.fits_letter();
  CHECK(wide_guard);
  std::ostringstream hoa;
  tandem::automata::write_hoa(hoa, any);
  CHECK(hoa.str().find("AP: 70 ") != std::string::npos);
  CHECK(hoa.str().find("69") != std::string::npos);
  std::ostringstream json;
  tandem::automata::write_json(json, any);
  CHECK(json.str().find('"' + last + '"') != std::string::npos);
  // Operations over more than 64 propositions together.
  const Dfa g69 = tandem::automata::to_dfa(globally(!q(69)));
  const Dfa rest = tandem::automata::intersection(any, g69);
  CHECK(tandem::automata::equivalent(
      rest, tandem::automata::to_dfa(tandem::ltl::disjunction(visits) & globally(!q(69)))));
  const auto word = tandem::automata::distinguishing_word(any, rest);
  REQUIRE(word);
  CHECK(tandem::automata::to_string(*word) == "{q69}");
  CHECK(tandem::automata::equivalent(
      tandem::automata::complement(tandem::automata::complement(any)), any));
  // An explicit graph over 70 propositions.
  tandem::automata::DfaGraph eg(2);
  eg[1].accepting = true;
  boost::add_edge(0, 1, tandem::automata::DfaEdge{Guard::literal(*any.ap_index("q69"))}, eg);
  const Dfa explicit_dfa(any.aps(), std::move(eg), 0);
  CHECK(tandem::automata::equivalent(explicit_dfa,
                                     tandem::automata::to_dfa(q(69) & next(Formula::ff()))));
}

}  // namespace wide_test
