// SPDX-License-Identifier: MIT
/// \file The smallest DFA with acceptance on edges: counts against an independent explicit
/// minimizer, languages against the state-based DFA, the output formats.

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata.hpp>
#include <tandem/ltl/parse.hpp>

#include "automata/explicit_minimal.hpp"
#include "automata/hoa_reader.hpp"
#include "support/ltlf_eval.hpp"
#include "support/random_formula.hpp"
#include "support/sanitizer.hpp"

namespace transition_based_test {

namespace {

using tandem::automata::Dfa;
using tandem::automata::Letter;
using tandem::automata::TransitionBasedDfa;
using tandem::ltl::Formula;

std::size_t tb_states(const char* text) {
  return tandem::automata::minimal_transition_based(
             tandem::automata::to_dfa(tandem::ltl::parse(text)))
      .num_states();
}

}  // namespace

TEST_CASE("Transition-based: small languages", "[automata][transition]") {
  CHECK(tb_states("G p1") == 1);  // state-based: 2
  CHECK(tandem::automata::to_dfa(tandem::ltl::parse("G p1")).num_states() == 2);
  CHECK(tb_states("F p1") == 2);
  CHECK(tb_states("p1") == 2);
  // Traces of length one: the marked edge ends in a state with no edges.
  CHECK(tb_states("X false") == 2);
  CHECK(tb_states("false") == 1);
  CHECK(tb_states("true") == 1);
  const TransitionBasedDfa t = tandem::automata::minimal_transition_based(
      tandem::automata::to_dfa(tandem::ltl::parse("G a")));
  CHECK(t.accepts(std::vector<Letter>{1, 1, 1}));
  CHECK_FALSE(t.accepts(std::vector<Letter>{1, 0}));
  CHECK_FALSE(t.accepts(std::vector<Letter>{}));
  std::ostringstream hoa;
  tandem::automata::write_hoa(hoa, t, "G a");
  CHECK(hoa.str() ==
        "HOA: v1\nname: \"G a\"\nStates: 1\nStart: 0\nAP: 1 \"a\"\nacc-name: Buchi\n"
        "Acceptance: 1 Inf(0)\nproperties: trans-labels explicit-labels trans-acc "
        "deterministic\n--BODY--\nState: 0\n[0] 0 {0}\n--END--\n");
  std::ostringstream json;
  tandem::automata::write_json(json, t);
  CHECK(json.str().find("\"accepting\": true") != std::string::npos);
  std::ostringstream dot;
  tandem::automata::write_dot(dot, t);
  CHECK(dot.str().find("style=bold") != std::string::npos);
}

TEST_CASE("Transition-based: random formulas, counts of an independent minimizer",
          "[automata][transition][random]") {
  for (unsigned props = 2; props <= 4; ++props) {
    tandem::testing::RandomFormulas gen(555U + props, props);
    for (int i = 0; i < (props == 4 ? 120 : 400); ++i) {
      const Formula f = gen(1 + static_cast<unsigned>(i % 12));
      if (static_cast<std::size_t>(i) % tandem::testing::sample_stride != 0) continue;
      INFO("formula: " << tandem::ltl::to_string(f));
      const Dfa d = tandem::automata::to_dfa(f);
      const TransitionBasedDfa t = tandem::automata::minimal_transition_based(d);
      REQUIRE(t.num_states() == tandem::testing::explicit_minimal_transition_size(d));
      REQUIRE(t.num_states() <= d.num_states() + 1);
      // The same language: back to the state-based minimum, and word by word.
      const Dfa back = tandem::automata::to_state_based(t);
      REQUIRE(tandem::automata::equivalent(back, d));
      REQUIRE(back.num_states() == d.num_states());
      // Written as HOA and read back (the reader the benchmark uses on Spot's output).
      std::ostringstream hoa;
      tandem::automata::write_hoa(hoa, t);
      std::istringstream in(hoa.str());
      const TransitionBasedDfa read = tandem::testing::read_hoa(in);
      REQUIRE(read.num_states() == t.num_states());
      REQUIRE(tandem::automata::equivalent(tandem::automata::to_state_based(read), d));
      // The state-based HOA (edges into accepting states marked) reads as the same language.
      std::ostringstream sb;
      tandem::automata::write_hoa(sb, d);
      std::istringstream sin(sb.str());
      REQUIRE(tandem::automata::equivalent(
          tandem::automata::to_state_based(tandem::testing::read_hoa(sin)), d));
      tandem::testing::for_each_trace(static_cast<unsigned>(d.aps().size()), 3,
                                      [&](const tandem::testing::Trace& w) {
                                        const std::vector<Letter> word(w.begin(), w.end());
                                        REQUIRE(t.accepts(word) == d.accepts(word));
                                      });
    }
  }
}

}  // namespace transition_based_test
