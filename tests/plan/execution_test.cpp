// SPDX-License-Identifier: MIT
/// \file Executing plans whatever the timing (`plan::Execution`, `plan::dependencies`), and
/// the disturbances model (`plan::Disturbances`): the order the DFA needs and only that,
/// steps that count only when the DFA counts them, closed propositions from the monitored
/// state, violations never read; seeded, reproducible delays and clear errors on bad specs.

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/plan.hpp>

#include "plan/fixtures.hpp"

namespace execution_test {

using namespace tandem;
using testing::line_world;

namespace {

std::set<std::pair<std::size_t, std::size_t>> order_edges(const plan::DependencyGraph& g) {
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (auto [e, end] = boost::edges(g); e != end; ++e)
    if (g[*e] == plan::DependencyKind::order)
      out.insert({boost::source(*e, g), boost::target(*e, g)});
  return out;
}

std::size_t step_of(const plan::Plan<std::size_t>& p, const std::string& prop) {
  for (std::size_t k = 0; k < p.steps.size(); ++k)
    for (const auto& a : p.steps[k].assignments)
      if (a.proposition == prop) return k;
  FAIL("no step makes " << prop << " true");
  return 0;
}

}  // namespace

TEST_CASE("Execution: a strict order is a chain of dependencies, closed until its turn",
          "[plan][execution]") {
  // Three robots, one per place: the plan runs them in parallel, the order holds them back.
  const auto w = line_world({{"a", 2}, {"b", 6}, {"c", 10}}, 12, {1, 5, 9});
  const auto task = ltl::parse("F c & (!b U a) & (!c U b)");
  const auto dfa = automata::to_dfa(task);
  plan::Planner planner(w);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  const std::size_t sa = step_of(p, "a"), sb = step_of(p, "b"), sc = step_of(p, "c");
  const auto deps = plan::dependencies(plan::Mission(dfa), p);
  const auto edges = order_edges(deps);
  CHECK(edges.count({sa, sb}) == 1);
  CHECK(edges.count({sb, sc}) == 1);
  CHECK(edges.count({sa, sc}) == 0);  // implied through b: transitively reduced

  plan::Execution ex(plan::Mission(dfa), p);
  const auto a = ex.bit("a"), b = ex.bit("b"), c = ex.bit("c");
  REQUIRE(ex.read(0).on_plan);  // the start letter: nobody in a region
  CHECK(ex.closed(0, a | b | c) == (b | c));
  // b early is a violation: never read, the execution stays as it was.
  const auto before = ex.mission().states();
  const auto v = ex.read(b);
  CHECK(v.violation);
  CHECK(ex.mission().states() == before);
  // a completes its step and opens b.
  const auto ra = ex.read(a);
  CHECK(ra.on_plan);
  CHECK(ra.completes == std::vector<std::size_t>{sa});
  CHECK(ex.done(sa));
  CHECK(ex.closed(a, b | c) == c);
  CHECK(ex.read(a | b).completes == std::vector<std::size_t>{sb});
  CHECK(!ex.accomplished());
  CHECK(ex.read(c).completes == std::vector<std::size_t>{sc});
  CHECK(ex.accomplished());
}

TEST_CASE("Execution: independent steps have no order and complete in any order",
          "[plan][execution]") {
  const auto w = line_world({{"a", 0}, {"b", 6}, {"c", 11}}, 12, {2, 5, 9});
  const auto dfa = automata::to_dfa(ltl::parse("F a & F b & F c"));
  plan::Planner planner(w);
  for (const auto& p : {planner.plan(dfa, plan::Greedy{}), planner.plan(dfa, plan::Random{4}),
                        planner.plan(dfa, plan::Anytime{})}) {
    REQUIRE(p);
    CHECK(order_edges(plan::dependencies(plan::Mission(dfa), p)).empty());
    // Whatever the plan's order, the reverse order is on the plan too.
    plan::Execution ex(plan::Mission(dfa), p);
    REQUIRE(ex.read(0).on_plan);
    const auto all = ex.bit("a") | ex.bit("b") | ex.bit("c");
    CHECK(ex.closed(0, all) == 0);
    // The steps in reverse (a joint step's propositions are made true together).
    for (std::size_t k = ex.step_count(); k-- > 0;) {
      const auto r = ex.read(ex.assigned(k));
      CHECK(r.on_plan);
      CHECK(r.completes == std::vector<std::size_t>{k});
    }
    CHECK(ex.accomplished());
    CHECK(ex.done_count() == ex.step_count());
  }
}

TEST_CASE("Execution: a visit counts only when the DFA counts it (waiting is a move)",
          "[plan][execution][waiting]") {
  // c must be true at position 4 exactly; the robot is one move from c.
  const auto w = line_world({{"c", 3}}, 5, {2});
  const auto dfa = automata::to_dfa(ltl::parse("X[!] X[!] X[!] X[!] c"));
  plan::Planner planner(w);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  CHECK(p.makespan == 4.0);
  CHECK(plan::check_plan(dfa, p));
  plan::Execution ex(plan::Mission(dfa), p);
  const auto c = ex.bit("c");
  // Standing in c early is harmless but completes nothing; at position 4 it does.
  for (int t = 0; t < 4; ++t) {
    const auto r = ex.read(t == 0 ? 0 : c);
    CHECK(r.on_plan);
    CHECK(!ex.accomplished());
  }
  const auto last = ex.read(c);
  CHECK(last.on_plan);
  CHECK(ex.accomplished());
  CHECK(ex.done_count() == ex.step_count());

  // G[0..2] !c & F c: c is closed for the first positions, then open.
  const auto later = automata::to_dfa(ltl::parse("G[0..2] !c & F c"));
  const auto q = planner.plan(later, plan::Greedy{});
  REQUIRE(q);
  CHECK(q.makespan == 3.0);
  plan::Execution e2(plan::Mission(later), q);
  for (int t = 0; t < 3; ++t) {
    CHECK(e2.closed(0, e2.bit("c")) == e2.bit("c"));
    REQUIRE(e2.read(0).on_plan);
  }
  CHECK(e2.closed(0, e2.bit("c")) == 0);
  e2.read(e2.bit("c"));
  CHECK(e2.accomplished());
}

TEST_CASE("Execution: a letter that leaves the plan is told apart from a violation",
          "[plan][execution]") {
  // (F a & G !b) | F c: the plan visits a (near); b makes that impossible but leaves c: the
  // run must replan, it has not failed.
  const auto w = line_world({{"a", 1}, {"b", 3}, {"c", 12}}, 13, {2});
  const auto dfa = automata::to_dfa(ltl::parse("(F a & G !b) | F c"));
  plan::Planner planner(w);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  REQUIRE(p.steps.size() == 1);
  REQUIRE(p.steps[0].assignments.at(0).proposition == "a");
  plan::Execution ex(plan::Mission(dfa), p);
  REQUIRE(ex.read(0).on_plan);
  const auto b = ex.preview(ex.bit("b"));
  CHECK(!b.violation);
  CHECK(!b.on_plan);
  CHECK(ex.closed(0, ex.bit("b")) == ex.bit("b"));  // so a robot waits outside b
  const auto r = ex.read(ex.bit("b"));
  CHECK(!ex.on_plan());
  CHECK(!r.violation);
  CHECK(ex.letter({"a", "nowhere"}) == ex.bit("a"));
  CHECK(ex.names_of(ex.bit("a") | ex.bit("c")) == std::vector<std::string>{"a", "c"});
  // The mission where the run stands is what a replanner plans from.
  plan::Situation<std::size_t> s;
  s.mission = ex.mission();
  s.team.at_start = false;
  s.team.time = 1;
  s.team.place = {3};
  s.team.ready = {1};
  const auto rest = planner.plan(s, plan::Greedy{});
  REQUIRE(rest);
  CHECK(rest.steps.back().assignments.at(0).proposition == "c");
}

TEST_CASE("Disturbances: P:K is read with clear errors, drawn reproducibly",
          "[plan][disturbance]") {
  const auto d = plan::Disturbances::parse_delays("0.05:5", 9);
  CHECK(d.stops.probability == 0.05);
  CHECK(d.stops.ticks == 5);
  CHECK(d.seed == 9);
  CHECK(d.any());
  CHECK(d.describe() == "each moving agent stops with probability 0.05 per tick for 5 ticks");
  for (const char* bad : {"", "0.05", "x:5", "1.5:3", "-0.1:3", "0.1:0", "0.1:", ":4", "0.1:4x",
                          "0.1:1000000", "nan:3"}) {
    INFO(bad);
    CHECK_THROWS_WITH(plan::Disturbances::parse_delays(bad),
                      Catch::Contains("expected P:K") && Catch::Contains(std::string(bad)));
  }
  CHECK_FALSE(plan::Disturbances{}.any());

  auto draw = [](const plan::Disturbances& dd) {
    plan::DisturbanceRun run(dd, 3, std::size_t{2});
    std::vector<std::vector<char>> out;
    const std::vector<char> moving(3, 1);
    for (std::size_t t = 0; t < 200; ++t) out.push_back(run.held(t, moving));
    return std::make_pair(out, run.stops());
  };
  const auto [a, stops] = draw(d);
  CHECK(a == draw(d).first);  // seeded
  CHECK(stops > 10);
  CHECK(stops < 40);
  auto other = d;
  other.seed = 10;
  CHECK(draw(other).first != a);
  // A stop lasts K ticks.
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t t = 1; t < 200; ++t)
      if (a[t][i] != 0 && a[t - 1][i] == 0)
        for (std::size_t k = t; k < std::min<std::size_t>(t + 5, 200); ++k) CHECK(a[k][i] != 0);

  // A human at half pace moves every other tick; a slowdown holds only in its window; an
  // overrun adds work to its task.
  plan::Disturbances slow;
  slow.human_pace = 0.5;
  slow.slowdowns.push_back({0, 10, 20, 0.25});
  slow.overruns.push_back({"mop", 6});
  slow.overruns.push_back({"mop", 1});
  plan::DisturbanceRun run(slow, 3, std::size_t{2});
  std::size_t human_held = 0, slowed = 0, outside = 0;
  for (std::size_t t = 0; t < 40; ++t) {
    const auto& h = run.held(t, std::vector<char>(3, 1));
    human_held += h[2] != 0 ? 1U : 0U;
    if (t >= 10 && t < 20) slowed += h[0] != 0 ? 1U : 0U;
    if (t < 10 || t >= 20) outside += h[0] != 0 ? 1U : 0U;
    CHECK(h[1] == 0);
  }
  CHECK(human_held == 20);
  CHECK(slowed == 7);  // moves at ticks 11, 15, 19 of the ten
  CHECK(outside == 0);
  CHECK(run.extra_work("mop") == 7);
  CHECK(run.extra_work("vacuum") == 0);
  plan::Disturbances bad;
  bad.slowdowns.push_back({5, 0, 1, 0.5});  // there is no agent 5
  CHECK_THROWS_AS(plan::DisturbanceRun(bad, 3, std::nullopt), plan::PlanError);
  bad.slowdowns.clear();
  bad.human_pace = 0.0;
  CHECK_THROWS_AS(plan::DisturbanceRun(bad, 3, std::nullopt), plan::PlanError);
}

}  // namespace execution_test
