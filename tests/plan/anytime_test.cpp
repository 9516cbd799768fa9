// SPDX-License-Identifier: MIT
/// \file The anytime strategy (the tool's default), waiting as a move, and budgets that
/// bound: anytime is never worse than greedy and close to optimal on seeded instances, gets
/// around greedy's dead ends; tasks that need time to pass get plans from every strategy; a
/// strategy that finds no plan says which to try; the optimal search keeps to its clock and
/// its memory bound and says which budget ended it.

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/plan.hpp>

#include "plan/fixtures.hpp"

namespace anytime_test {

using namespace tandem;
using testing::ap;
using testing::F;

namespace {

plan::Anytime deterministic(std::uint64_t seed = 1) {
  plan::Anytime a;
  a.max_seconds = 10.0;  // the rollout budget and patience end it, not the clock
  a.max_rollouts = 400;
  a.seed = seed;
  return a;
}

/// Three robots and three far-apart visits: greedy sends one robot on to a second goal.
plan::GraphWorld spread_world() {
  plan::GraphWorld w;
  for (std::size_t i = 0; i < 31; ++i) w.add_place("p" + std::to_string(i));
  for (std::size_t i = 0; i + 1 < 31; ++i) w.add_road(i, i + 1, 1.0);
  w.add_target("a", 2);
  w.add_target("b", 4);
  w.add_target("c", 30);
  w.add_agent("r0", 3);
  w.add_agent("r1", 15);
  w.add_agent("r2", 27);
  return w;
}

}  // namespace

TEST_CASE("Anytime: never worse than greedy, and within a few per cent of optimal",
          "[plan][anytime]") {
  const auto patterns = testing::task_patterns();
  double sum_any = 0, sum_opt = 0, sum_greedy = 0;
  std::size_t compared = 0, proven = 0;
  for (std::uint64_t seed = 40; seed < 52; ++seed) {
    auto in = testing::random_instance(seed, 10, 3, seed % 2 == 0);
    plan::Planner planner(in.world);
    for (const auto& task : patterns) {
      const auto dfa = automata::to_dfa(task);
      const auto g = planner.plan(dfa, plan::Greedy{});
      const auto a = planner.plan(dfa, deterministic(seed));
      const auto o = planner.plan(dfa, plan::Optimal{50'000, 5.0, true});
      INFO("seed " << seed << " task " << ltl::to_string(task));
      CHECK(bool(a) == bool(o));
      if (!a || !o) continue;
      CHECK(plan::check_plan(dfa, a));
      CHECK(testing::plan_problems(in.world, task, a) == "");
      if (g) CHECK(a.makespan <= g.makespan + 1e-9);
      CHECK(a.lower_bound <= a.makespan + 1e-9);
      if (!o.proven_optimal) continue;
      ++proven;
      CHECK(a.makespan >= o.makespan - 1e-9);
      sum_any += a.makespan;
      sum_opt += o.makespan;
      sum_greedy += g ? g.makespan : o.makespan;
      ++compared;
    }
  }
  REQUIRE(compared >= 60);
  // Measured on these instances: anytime 0.0-1 % above optimal in total, greedy more.
  CHECK(sum_any <= 1.03 * sum_opt);
  CHECK(sum_any <= sum_greedy);
  // The same budget gives the same plan.
  auto in = testing::random_instance(44, 10, 3);
  plan::Planner planner(in.world);
  const auto dfa = automata::to_dfa(F(ap("a")) & F(ap("b")) & F(ap("c")));
  const auto p1 = planner.plan(dfa, deterministic(3)), p2 = planner.plan(dfa, deterministic(3));
  REQUIRE(p1);
  CHECK(plan::event_word(p1) == plan::event_word(p2));
  CHECK(p1.expanded > 0);
}

TEST_CASE("Anytime: starts every robot at once where greedy sends one on to a far goal",
          "[plan][anytime]") {
  const auto w = spread_world();
  plan::Planner planner(w);
  const auto dfa = automata::to_dfa(F(ap("a")) & F(ap("b")) & F(ap("c")));
  const auto g = planner.plan(dfa, plan::Greedy{});
  const auto a = planner.plan(dfa, deterministic());
  const auto o = planner.plan(dfa, plan::Optimal{});
  REQUIRE(g);
  REQUIRE(a);
  REQUIRE(o);
  REQUIRE(o.proven_optimal);
  CHECK(a.makespan == o.makespan);
  CHECK(a.makespan <= g.makespan);
  CHECK(a.makespan == 3.0);  // r0 does a and b (1 + 2), r2 does c (3)
}

TEST_CASE("Waiting is a move: tasks that need time to pass get plans from every strategy",
          "[plan][waiting]") {
  plan::GraphWorld w = testing::line_world({{"c", 3}, {"d", 0}}, 4, {2, 1});
  plan::Planner planner(w);
  struct Case {
    const char* task;
    double makespan;
  };
  for (const Case& c : {Case{"X[!] X[!] X[!] X[!] X[!] X[!] X[!] X[!] X[!] X[!] c", 10.0},
                        Case{"G[0..5] !c & F c", 6.0}, Case{"F(c & X[!] X[!] d)", 3.0}}) {
    INFO(c.task);
    const auto dfa = automata::to_dfa(ltl::parse(c.task));
    for (int k = 0; k < 4; ++k) {
      plan::Plan<std::size_t> p;
      if (k == 0) p = planner.plan(dfa, plan::Greedy{});
      if (k == 1) p = planner.plan(dfa, plan::Random{7});
      if (k == 2) p = planner.plan(dfa, plan::Optimal{});
      if (k == 3) p = planner.plan(dfa, deterministic());
      INFO("strategy " << k << ": " << p.failure);
      REQUIRE(p);
      CHECK(plan::check_plan(dfa, p));
      if (k != 1) CHECK(p.makespan == c.makespan);
    }
  }
}

TEST_CASE("A strategy that finds no plan says which to try; anytime gets around dead ends",
          "[plan][anytime][errors]") {
  // c must stay true once true. r0 is next to c, r1 far from d: greedy makes c true first
  // (the earliest event), and then c cannot be kept true while r1 walks to d.
  plan::GraphWorld w = testing::line_world({{"c", 2}, {"d", 5}}, 12, {1, 11});
  plan::Planner planner(w);
  const auto stay = automata::to_dfa(ltl::parse("F c & F d & G(c -> G c)"));
  const auto g = planner.plan(stay, plan::Greedy{});
  REQUIRE_FALSE(g);
  CHECK_THAT(g.failure, Catch::Contains("dead end") && Catch::Contains("anytime") &&
                            Catch::Contains("optimal"));
  const auto a = planner.plan(stay, deterministic());
  const auto o = planner.plan(stay, plan::Optimal{});
  REQUIRE(a);
  REQUIRE(o);
  CHECK(plan::check_plan(stay, a));
  CHECK(a.makespan == o.makespan);
  CHECK(a.makespan == 6.0);  // c and d at once, when r1 reaches d

  // Where no plan exists in the model, the search that can prove it says so.
  const auto next = automata::to_dfa(ltl::parse("F c & F d & G(c -> X[!] d)"));
  CHECK_FALSE(planner.plan(next, plan::Greedy{}));
  const auto none = planner.plan(next, plan::Optimal{});
  REQUIRE_FALSE(none);
  CHECK_THAT(none.failure, Catch::Contains("no plan exists"));
}

TEST_CASE("Optimal: every budget bounds the search, inside an expansion too",
          "[plan][optimal][budget]") {
  // Four robots, nine tasks: far too many joint steps to search in the budget.
  auto in = testing::random_instance(5, 40, 4, false, 3);
  for (const char* p : {"d", "e", "f", "g", "h", "i"}) {
    in.world.add_target(p, (in.world.targets("a").front().place + 1) % 40);
    in.world.add_target(p, in.world.targets("b").front().place);
  }
  plan::Planner planner(in.world);
  const auto dfa =
      automata::to_dfa(ltl::parse("F a & F b & F c & F d & F e & F f & F g & F h & F i"));
  {
    plan::Optimal o;
    o.max_seconds = 0.3;
    const auto t0 = std::chrono::steady_clock::now();
    const auto p = planner.plan(dfa, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(p);
    CHECK(!p.proven_optimal);
    CHECK_THAT(p.budget_ended, Catch::Contains("time budget"));
    CHECK(s < 0.3 + 1.0);  // the greedy seed and one bounded expansion past the clock
  }
  {
    plan::Optimal o;
    o.max_bytes = 1 << 20;  // 1 MiB of search nodes
    o.max_seconds = 600;    // the memory budget ends it, not the clock (slow under ASan and load)
    const auto p = planner.plan(dfa, o);
    REQUIRE(p);
    CHECK(!p.proven_optimal);
    CHECK_THAT(p.budget_ended, Catch::Contains("memory budget"));
    CHECK(p.lower_bound <= p.makespan);
  }
  {
    plan::Optimal o;
    o.max_nodes = 1;  // the root's expansion, then the budget ends it before any goal
    o.seed_with_greedy = false;
    const auto p = planner.plan(dfa, o);
    REQUIRE_FALSE(p);
    CHECK_THAT(p.failure, Catch::Contains("node budget") && Catch::Contains("before any plan"));
  }
  struct Progress {
    std::size_t calls = 0;
    void on_search(const plan::SearchProgress& s) {
      ++calls;
      CHECK(s.bound <= s.incumbent + 1e-9);
    }
  } seen;
  plan::Optimal o;
  o.max_nodes = 2000;
  o.max_seconds = 0.5;
  planner.plan(dfa, o, seen);
  CHECK(seen.calls > 0);
}

}  // namespace anytime_test
