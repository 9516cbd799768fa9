// SPDX-License-Identifier: MIT
/// \file Replanning mid-execution: a new command conjoined from now on, conjoined over the
/// whole trace, or replacing the old one; a new preference. The planner goes on from the
/// current DFA states and team state; the traces are checked by the DFAs.

#include <cstddef>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/plan.hpp>

#include "plan/fixtures.hpp"

namespace replan_test {

using namespace tandem;
using testing::ap;
using testing::F;
using testing::G;

namespace {

using Word = std::vector<std::vector<std::string>>;

// The trace of the first `steps` steps of `p`.
Word prefix_word(const plan::Plan<std::size_t>& p, std::size_t steps) {
  Word w;
  if (p.initial_props) w.push_back(*p.initial_props);
  double t = p.start_time;
  for (std::size_t k = 0; k < steps; ++k) {
    const std::size_t n = plan::ticks_between(t, p.steps[k].time);
    for (std::size_t i = 0; i + 1 < n; ++i) w.emplace_back();
    w.push_back(p.steps[k].props);
    t = p.steps[k].time;
  }
  return w;
}

bool accepts(const automata::Dfa& dfa, const Word& w) {
  std::vector<automata::Letter> letters;
  for (const auto& s : w) letters.push_back(dfa.letter(s));
  return dfa.accepts(letters);
}

Word concat(Word a, const Word& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

template <class S>
S strategy() {
  if constexpr (std::is_same_v<S, plan::Random>)
    return plan::Random{5};
  else if constexpr (std::is_same_v<S, plan::Optimal>)
    return plan::Optimal{20'000, 5.0, false};
  else
    return S{};
}

}  // namespace

TEMPLATE_TEST_CASE("Replan: a new command conjoined mid-execution", "[plan][replan]", plan::Greedy,
                   plan::Random, plan::Optimal) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    auto in = testing::random_instance(seed, 9, 3, true);
    plan::Planner planner(in.world);
    const auto old_task = F(ap("a") & F(ap("b")));
    const auto old_dfa = automata::to_dfa(old_task);
    const auto start = planner.start(old_dfa);
    const auto first = planner.plan(start, strategy<TestType>());
    REQUIRE(first);
    REQUIRE(first.steps.size() >= 1);
    INFO("seed " << seed);
    // After the first step a new command arrives: "and then c, from now on".
    auto now = planner.advance(start, first, 1);
    CHECK(now.team.time == first.steps[0].time);
    CHECK(!now.team.at_start);
    const auto new_dfa = automata::to_dfa(F(ap("c")));
    now.mission.conjoin(new_dfa);
    const auto rest = planner.plan(now, strategy<TestType>());
    REQUIRE(rest);
    CHECK(!rest.initial_props);
    CHECK(rest.start_time == now.team.time);
    for (const auto& s : rest.steps) {
      CHECK(s.time >= now.team.time + 1.0);
      for (const auto& a : s.assignments) CHECK(a.depart >= now.team.ready[a.agent]);
    }
    // The whole trace satisfies the old task; the part after the command satisfies the new one.
    const Word executed = prefix_word(first, 1);
    const Word continuation = plan::event_word(rest);
    CHECK(accepts(old_dfa, concat(executed, continuation)));
    CHECK(accepts(new_dfa, continuation));
    CHECK(plan::check_plan(new_dfa, rest, new_dfa.initial()));
    // The old task goes on from where it stood: it was not restarted (a was done already).
    const auto old_state = now.mission.components()[0].state;
    CHECK(plan::check_plan(old_dfa, rest, old_state));
    bool redid_a = false;
    for (const auto& s : rest.steps)
      for (const auto& a : s.assignments) redid_a = redid_a || a.proposition == "a";
    if (first.steps[0].props == std::vector<std::string>{"a"}) CHECK(!redid_a);
  }
}

TEST_CASE("Replan: conjoined over the whole trace, or replacing the command", "[plan][replan]") {
  auto in = testing::random_instance(4, 9, 3);
  plan::Planner planner(in.world);
  const auto old_dfa = automata::to_dfa(F(ap("a") & F(ap("b"))));
  const auto start = planner.start(old_dfa);
  const auto first = planner.plan(start, plan::Greedy{});
  REQUIRE(first);
  auto now = planner.advance(start, first, 1);
  const Word executed = prefix_word(first, 1);
  REQUIRE(executed.back() == first.steps[0].props);

  // "F a & F c" over the whole trace: progressed along what was executed.
  const auto whole = automata::to_dfa(F(ap("a")) & F(ap("c")));
  auto s1 = now;
  REQUIRE(s1.mission.conjoin(whole, executed));
  const auto rest1 = planner.plan(s1, plan::Greedy{});
  REQUIRE(rest1);
  const Word trace1 = concat(executed, plan::event_word(rest1));
  CHECK(accepts(whole, trace1));
  CHECK(accepts(old_dfa, trace1));
  // A command the executed trace already violates is refused.
  auto s_bad = now;
  const auto never_first = automata::to_dfa(G(!ap(first.steps[0].props[0].c_str())));
  CHECK(!s_bad.mission.conjoin(never_first, executed));

  // Replace: only the new command counts from now on.
  auto s2 = now;
  const auto replacement = automata::to_dfa(F(ap("c")) & G(!ap("b")));
  s2.mission.replace(replacement);
  const auto rest2 = planner.plan(s2, plan::Greedy{});
  REQUIRE(rest2);
  CHECK(accepts(replacement, plan::event_word(rest2)));
  for (const auto& s : rest2.steps)
    for (const auto& p : s.props) CHECK(p != "b");
}

TEST_CASE("Replan: a new preference mid-execution", "[plan][replan][preferences]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto in = testing::random_instance(seed, 9, 2, /*human=*/true);
    plan::Planner planner(in.world);
    const auto dfa = automata::to_dfa(F(ap("a")) & F(ap("b") & F(ap("c"))));
    const auto start = planner.start(dfa);
    const auto first = planner.plan(start, plan::Greedy{});
    REQUIRE(first);
    auto now = planner.advance(start, first, 1);
    const bool c_done = first.steps[0].props == std::vector<std::string>{"c"};
    if (c_done) continue;
    // "I'll do c myself."
    now.preferences.add(!ap("c"));
    const auto rest = planner.plan(now, plan::Greedy{});
    REQUIRE(rest);
    CHECK(accepts(dfa, concat(prefix_word(first, 1), plan::event_word(rest))));
    for (const auto& s : rest.steps)
      for (const auto& a : s.assignments)
        if (a.proposition == "c") CHECK(in.world.is_human(a.agent));
  }
}

TEST_CASE("Replan: advancing a whole plan accomplishes the mission", "[plan][replan]") {
  auto in = testing::random_instance(2, 9, 3);
  plan::Planner planner(in.world);
  const auto dfa = automata::to_dfa(F(ap("a")) & F(ap("b")));
  const auto start = planner.start(dfa);
  const auto p = planner.plan(start, plan::Greedy{});
  REQUIRE(p);
  const auto done = planner.advance(start, p, p.steps.size());
  CHECK(done.mission.accomplished());
  const auto nothing = planner.plan(done, plan::Greedy{});
  REQUIRE(nothing);
  CHECK(nothing.steps.empty());
  CHECK_THROWS_AS(planner.advance(start, p, p.steps.size() + 1), plan::PlanError);
}

}  // namespace replan_test
