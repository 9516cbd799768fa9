// SPDX-License-Identifier: MIT
/// \file Operations (product, complement, equivalence), output formats, and MONA.

#include <algorithm>
#include <cstdint>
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
#include "support/skip.hpp"

namespace operations_test {

namespace {

using tandem::automata::Dfa;
using tandem::automata::Letter;
using tandem::automata::Semantics;
using tandem::automata::State;
using tandem::ltl::Formula;

Formula ap(const char* name) { return Formula::ap(name); }

/// Every word up to `max_len` over the propositions of `aps`, as letters of `dfa`.
template <class Fn>
void for_each_word(const Dfa& dfa, std::size_t max_len, Fn&& fn) {
  tandem::testing::for_each_trace(
      static_cast<unsigned>(dfa.aps().size()), max_len,
      [&](const tandem::testing::Trace& t) { fn(std::vector<Letter>(t.begin(), t.end())); });
}

/// A word of `w` (over w.aps) as letters of `dfa`.
std::vector<Letter> letters_for(const Dfa& dfa, const tandem::automata::Word& w) {
  std::vector<Letter> r;
  for (const auto& l : w.letters) {
    std::vector<std::string> on;
    for (std::size_t i = 0; i < w.aps.size(); ++i)
      if (l.test(i)) on.push_back(w.aps[i]);
    r.push_back(dfa.letter(on));
  }
  return r;
}

}  // namespace

TEST_CASE("Operations: product, union, complement match the formulas' automata",
          "[automata][product]") {
  tandem::testing::RandomFormulas gen(99, 3);
  for (int i = 0; i < 150; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 7));
    const Formula g = gen(1 + static_cast<unsigned>((i * 3) % 7));
    const Dfa df = tandem::automata::to_dfa(f);
    const Dfa dg = tandem::automata::to_dfa(g);
    INFO("f = " << tandem::ltl::to_string(f) << ", g = " << tandem::ltl::to_string(g));
    const Dfa both = tandem::automata::intersection(df, dg);
    const Dfa either = tandem::automata::unite(df, dg);
    const Dfa notf = tandem::automata::complement(df);
    const Dfa minus = tandem::automata::difference(df, dg);
    // Minimal results: the same number of states as the direct construction.
    const Dfa d_and = tandem::automata::to_dfa(f & g);
    const Dfa d_or = tandem::automata::to_dfa(f | g);
    const Dfa d_not = tandem::automata::to_dfa(!f);
    CHECK(both.num_states() == d_and.num_states());
    CHECK(either.num_states() == d_or.num_states());
    CHECK(notf.num_states() == d_not.num_states());
    CHECK(tandem::automata::equivalent(both, d_and));
    CHECK(tandem::automata::equivalent(either, d_or));
    CHECK(tandem::automata::equivalent(notf, d_not));
    CHECK(tandem::automata::equivalent(minus, tandem::automata::to_dfa(f & !g)));
    CHECK(tandem::automata::equivalent(tandem::automata::minimize(df), df));
    CHECK(tandem::automata::minimize(df).num_states() == df.num_states());
    // Words over the merged propositions.
    tandem::testing::LtlfEvaluator eval(tandem::testing::numbered_names("p", 3));
    for_each_word(both, 3, [&](const std::vector<Letter>& w) {
      std::vector<Letter> t;
      for (Letter l : w) {
        Letter x = 0;
        for (std::size_t k = 0; k < both.aps().size(); ++k)
          if (((l >> k) & 1U) != 0) x |= Letter{1} << std::stoul(both.aps()[k].substr(1));
        t.push_back(x);
      }
      REQUIRE(both.accepts(w) == (eval.holds(f, t) && eval.holds(g, t)));
    });
  }
}

TEST_CASE("Equivalence: a shortest distinguishing word", "[automata][equivalence]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  // F a and a are told apart by a two-letter word.
  const auto w = tandem::automata::distinguishing_word(tandem::automata::to_dfa(finally(a)),
                                                       tandem::automata::to_dfa(a));
  REQUIRE(w);
  CHECK(tandem::automata::to_string(*w) == "{};{a}");
  // Equal languages from different formulas, over different proposition lists.
  CHECK(tandem::automata::equivalent(tandem::automata::to_dfa(!globally(a)),
                                     tandem::automata::to_dfa(finally(!a))));
  CHECK(tandem::automata::equivalent(tandem::automata::to_dfa(until(a, b)),
                                     tandem::automata::to_dfa(until(a, b) | (b & a))));
  CHECK_FALSE(
      tandem::automata::equivalent(tandem::automata::to_dfa(a), tandem::automata::to_dfa(b)));
  // Weak and strong next differ on the one-letter word.
  const auto wx = tandem::automata::distinguishing_word(tandem::automata::to_dfa(next(a)),
                                                        tandem::automata::to_dfa(strong_next(a)));
  REQUIRE(wx);
  CHECK(tandem::automata::to_string(*wx) == "{}");
  // Inclusion.
  CHECK(tandem::automata::is_subset(tandem::automata::to_dfa(a & b), tandem::automata::to_dfa(a)));
  const auto c = tandem::automata::inclusion_counterexample(tandem::automata::to_dfa(a),
                                                            tandem::automata::to_dfa(a & b));
  REQUIRE(c);
  CHECK(tandem::automata::to_string(*c) == "{a}");
  // Random pairs: the word is accepted by exactly one, and no shorter word is.
  tandem::testing::RandomFormulas gen(5, 2);
  for (int i = 0; i < 150; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 8));
    const Formula g = gen(1 + static_cast<unsigned>((i * 5) % 8));
    const Dfa df = tandem::automata::to_dfa(f);
    const Dfa dg = tandem::automata::to_dfa(g);
    const auto d = tandem::automata::distinguishing_word(df, dg);
    if (!d) {
      CHECK(tandem::automata::is_empty(tandem::automata::symmetric_difference(df, dg)));
      tandem::testing::LtlfEvaluator eval(tandem::testing::numbered_names("p", 2));
      tandem::testing::for_each_trace(2, 4, [&](const tandem::testing::Trace& t) {
        REQUIRE(eval.holds(f, t) == eval.holds(g, t));
      });
      continue;
    }
    const auto wf = letters_for(df, *d);
    const auto wg = letters_for(dg, *d);
    REQUIRE(df.accepts(wf) != dg.accepts(wg));
    const Dfa x = tandem::automata::symmetric_difference(df, dg);
    for_each_word(x, d->letters.size() - 1,
                  [&](const std::vector<Letter>& word) { REQUIRE_FALSE(x.accepts(word)); });
  }
}

TEST_CASE("Output: HOA, DOT, JSON of the Figure 1 automaton", "[automata][output]") {
  const Formula f =
      finally(ap("book") & finally(ap("desk_a"))) & finally(ap("juice") & finally(ap("desk_a")));
  const Dfa dfa = tandem::automata::to_dfa(f);
  std::ostringstream hoa;
  tandem::automata::write_hoa(hoa, dfa, tandem::ltl::to_string(f));
  const std::string h = hoa.str();
  CHECK(h.rfind("HOA: v1\n", 0) == 0);
  CHECK(h.find("States: 5\n") != std::string::npos);
  CHECK(h.find("Start: 0\n") != std::string::npos);
  std::string ap_line = "AP: 3";
  for (const auto& name : dfa.aps()) ap_line += " \"" + name + "\"";
  CHECK(h.find(ap_line + "\n") != std::string::npos);
  auto sorted = dfa.aps();
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == std::vector<std::string>{"book", "desk_a", "juice"});
  CHECK(h.find("Acceptance: 1 Inf(0)\n") != std::string::npos);
  CHECK(h.find("properties: trans-labels explicit-labels trans-acc deterministic\n") !=
        std::string::npos);
  CHECK(h.find("[t] 4 {0}\n") != std::string::npos);
  CHECK(h.find("--END--") != std::string::npos);
  std::ostringstream dot;
  tandem::automata::write_dot(dot, dfa);
  CHECK(dot.str().find("4 [label=\"4\", shape=doublecircle]") != std::string::npos);
  CHECK(dot.str().find("start -> 0") != std::string::npos);
  // Readable guards over names: from the initial state, "book" without "juice" leads on.
  const Letter book = dfa.letter({"book"});
  const State after_book = *dfa.successor(0, book);
  std::string label;
  for (auto e : boost::make_iterator_range(boost::out_edges(0, dfa.graph())))
    if (boost::target(e, dfa.graph()) == after_book)
      label = tandem::automata::to_string(dfa.graph()[e].guard, dfa.aps());
  CHECK((label == "book & !juice" || label == "!juice & book"));
  CHECK(dot.str().find("label=\"" + label + "\"") != std::string::npos);
  std::ostringstream json;
  tandem::automata::write_json(json, dfa);
  CHECK(json.str().find("\"accepting\": [4]") != std::string::npos);
  CHECK(json.str().find("\"cubes\": [{\"true\": [], \"false\": []}]") != std::string::npos);
}

TEST_CASE("MONA: random formulas give the same language and state count", "[automata][mona]") {
  if (!tandem::testing::mona_available())
    TANDEM_SKIP("mona is not installed (/usr/bin/mona): the MONA oracle did not run");
  // Batches of formulas in one MONA run each (MONA's start-up dominates single calls).
  // TANDEM_MONA_FORMULAS=N runs N formulas per proposition count (a longer run).
  int per_count = 200;
  if (const char* env = std::getenv("TANDEM_MONA_FORMULAS"))
    per_count = std::max(1, std::atoi(env));
  std::size_t compared = 0;
  for (unsigned props = 2; props <= 4; ++props) {
    tandem::testing::RandomFormulas gen(4242U + props, props);
    std::vector<Formula> fs;
    std::vector<Dfa> ours;
    std::vector<std::vector<std::string>> aps;
    for (int i = 0; i < per_count; ++i) {
      fs.push_back(gen(2 + static_cast<unsigned>(i % (props == 4 ? 6 : 8))));
      ours.push_back(tandem::automata::to_dfa(fs.back()));
      aps.push_back(ours.back().aps());
    }
    std::vector<std::optional<tandem::testing::MonaResult>> mona;
    for (std::size_t start = 0; start < fs.size(); start += 250) {  // batches of 250
      const std::size_t end = std::min(fs.size(), start + 250);
      auto part = tandem::testing::run_mona_batch(
          std::vector<Formula>(fs.begin() + static_cast<std::ptrdiff_t>(start),
                               fs.begin() + static_cast<std::ptrdiff_t>(end)),
          std::vector<std::vector<std::string>>(aps.begin() + static_cast<std::ptrdiff_t>(start),
                                                aps.begin() + static_cast<std::ptrdiff_t>(end)),
          120);
      for (auto& r : part) mona.push_back(std::move(r));
    }
    for (std::size_t k = 0; k < fs.size(); ++k) {
      INFO("formula: " << tandem::ltl::to_string(fs[k]));
      REQUIRE(mona[k]);
      INFO("mona:\n" << mona[k]->output);
      const auto w = tandem::automata::distinguishing_word(ours[k], mona[k]->dfa);
      INFO("distinguishing word: " << (w ? tandem::automata::to_string(*w) : "none"));
      REQUIRE_FALSE(w);
      // MONA's exported automaton keeps "don't care" states: count the minimal automaton
      // of its language with the independent explicit minimizer.
      const bool empty = tandem::automata::is_empty(ours[k]);
      REQUIRE(tandem::testing::explicit_minimal_size(mona[k]->dfa) ==
              (empty ? 0 : ours[k].num_states()));
      ++compared;
    }
  }
  // MONA's own minimal count (-u -w, one process per formula) on a sample.
  tandem::testing::RandomFormulas gen(77, 3);
  for (int i = 0; i < 40; ++i) {
    const Formula f = gen(2 + static_cast<unsigned>(i % 8));
    const Dfa d = tandem::automata::to_dfa(f);
    const auto m = tandem::testing::run_mona(f, d.aps(), 30);
    INFO("formula: " << tandem::ltl::to_string(f));
    REQUIRE(m);
    CHECK(tandem::automata::equivalent(d, m->dfa));
    CHECK(m->minimal_states == (tandem::automata::is_empty(d) ? 0 : d.num_states()));
  }
  CHECK(compared >= 500);
}

TEST_CASE("MONA: the regression formulas", "[automata][mona]") {
  if (!tandem::testing::mona_available())
    TANDEM_SKIP("mona is not installed (/usr/bin/mona): the MONA oracle did not run");
  const Formula p0 = ap("p0");
  const Formula p3 = ap("p3");
  const Formula p4 = ap("p4");
  const Formula f =
      globally(p3) & weak_until(exclusive_or(globally(p3), equiv(p0, globally(p4))), next(p0));
  const Dfa ours = tandem::automata::to_dfa(f);
  const auto mona = tandem::testing::run_mona(f, ours.aps());
  REQUIRE(mona);
  CHECK(mona->minimal_states == 9);
  CHECK(ours.num_states() == 9);
  CHECK(tandem::automata::equivalent(ours, mona->dfa));
  const Formula fig =
      finally(ap("book") & finally(ap("desk_a"))) & finally(ap("juice") & finally(ap("desk_a")));
  const Dfa d1 = tandem::automata::to_dfa(fig);
  const auto m1 = tandem::testing::run_mona(fig, d1.aps());
  REQUIRE(m1);
  CHECK(m1->minimal_states == 5);
  CHECK(tandem::automata::equivalent(d1, m1->dfa));
}

}  // namespace operations_test
