// SPDX-License-Identifier: MIT
/// \file The planner's conformance suite: every strategy under every cost term finds plans the
/// DFA and the LTLf evaluator accept, honours preferences and forbidden propositions;
/// optimal is never worse than greedy and equals a brute-force enumeration on tiny instances;
/// impossible specifications end with a reason or a clear error.

#include <chrono>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/plan.hpp>

#include "plan/fixtures.hpp"
#include "support/random_formula.hpp"

namespace planner_test {

using namespace tandem;
using testing::ap;
using testing::F;
using testing::G;
using testing::U;

namespace {

struct UserCost {  // a user's own callable: latest event, then the farthest single trip
  template <class W>
  double operator()(const plan::StepView<W>& s) const {
    double longest = 0.0;
    for (const auto& a : s.assignments) longest = std::max(longest, a.travel);
    return s.time + 0.01 * longest;
  }
};
using PaperCost = decltype(plan::paper_cost(std::size_t{0}));
using Weighted = decltype(1.0 * plan::makespan() + 0.3 * plan::travel() +
                          0.1 * plan::remoteness(std::size_t{0}));

template <class S, class C>
struct Combo {
  using Strategy = S;
  using Cost = C;
};

template <class S>
S make_strategy(std::uint64_t seed) {
  if constexpr (std::is_same_v<S, plan::Random>)
    return plan::Random{seed};
  else if constexpr (std::is_same_v<S, plan::Optimal>)
    return plan::Optimal{20'000, 5.0, false};
  else if constexpr (std::is_same_v<S, plan::Anytime>) {
    plan::Anytime a;
    a.max_seconds = 5.0;  // the rollout budget ends it: the same plan on every machine
    a.max_rollouts = 200;
    a.seed = seed;
    return a;
  } else
    return S{};
}

template <class C>
C make_cost() {
  if constexpr (std::is_same_v<C, PaperCost>)
    return plan::paper_cost(std::size_t{0});
  else if constexpr (std::is_same_v<C, Weighted>)
    return 1.0 * plan::makespan() + 0.3 * plan::travel() + 0.1 * plan::remoteness(std::size_t{0});
  else
    return C{};
}

}  // namespace

TEMPLATE_TEST_CASE("Planner: every plan of every strategy and cost is accepted by the DFA",
                   "[plan][planner]", (Combo<plan::Greedy, plan::DefaultCost>),
                   (Combo<plan::Greedy, plan::Makespan>), (Combo<plan::Greedy, PaperCost>),
                   (Combo<plan::Greedy, Weighted>), (Combo<plan::Greedy, UserCost>),
                   (Combo<plan::Greedy, plan::MeanTravel>),
                   (Combo<plan::Random, plan::DefaultCost>),
                   (Combo<plan::Optimal, plan::DefaultCost>), (Combo<plan::Optimal, PaperCost>),
                   (Combo<plan::Anytime, plan::DefaultCost>), (Combo<plan::Anytime, PaperCost>)) {
  using S = typename TestType::Strategy;
  using C = typename TestType::Cost;
  const auto patterns = testing::task_patterns();
  std::size_t found = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    auto in = testing::random_instance(seed, 8, 2 + seed % 2, seed % 3 == 0);
    plan::Planner planner(in.world, make_cost<C>());
    for (const auto& task : patterns) {
      const auto dfa = automata::to_dfa(task);
      const auto p = planner.plan(dfa, make_strategy<S>(seed));
      ++total;
      if (!p) {
        INFO("seed " << seed << ": " << p.failure);
        CHECK(!p.failure.empty());
        continue;
      }
      ++found;
      INFO("seed " << seed);
      CHECK(plan::check_plan(dfa, p));
      CHECK(testing::plan_problems(in.world, task, p) == "");
      CHECK(testing::forbidden_problems(dfa, p) == "");
    }
  }
  // The instances are connected and every proposition has a target: every task has a plan
  // except the avoidance ones whose targets sit inside the avoided region.
  CHECK(found >= total * 3 / 4);
}

TEST_CASE("Planner: a user's lambda is a Cost", "[plan][planner][cost]") {
  auto in = testing::random_instance(5, 8, 3);
  auto lambda = [](const plan::StepView<plan::GraphWorld>& s) { return s.time; };
  static_assert(plan::Cost<decltype(lambda), plan::GraphWorld>);
  plan::Planner planner(in.world, lambda);
  const auto task = F(ap("a") & F(ap("b")));
  const auto dfa = automata::to_dfa(task);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  CHECK(plan::check_plan(dfa, p));
  // Composing a lambda by weights goes through term().
  auto composed = 2.0 * plan::term(lambda) + 0.5 * plan::travel();
  plan::Planner planner2(in.world, composed);
  CHECK(planner2.plan(dfa, plan::Greedy{}));
}

TEST_CASE("Planner: preferences are never violated", "[plan][planner][preferences]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto in = testing::random_instance(seed, 8, 2, /*human=*/true);
    plan::Planner planner(in.world);
    const auto task = F(ap("a") & F(ap("b"))) & F(ap("c"));
    const auto dfa = automata::to_dfa(task);
    for (auto pref : {ap("a"), !ap("a"), !ap("b") & ap("c"), !ap("a") & !ap("c")}) {
      const auto prefs = plan::Preferences::from_formula(pref);
      for (int k = 0; k < 3; ++k) {
        plan::Plan<std::size_t> p;
        if (k == 0) p = planner.plan(dfa, prefs, plan::Greedy{});
        if (k == 1) p = planner.plan(dfa, prefs, plan::Random{seed});
        if (k == 2) p = planner.plan(dfa, prefs, plan::Optimal{20'000, 5.0, false});
        REQUIRE(p);
        CHECK(plan::check_plan(dfa, p));
        CHECK(testing::plan_problems(in.world, task, p, prefs) == "");
        // `!a`: the human does a, so a robot never does it.
        if (pref == !ap("a"))
          for (const auto& s : p.steps)
            for (const auto& a : s.assignments)
              if (a.proposition == "a") CHECK(in.world.is_human(a.agent));
      }
    }
  }
}

TEST_CASE("Planner: forbidden regions are motion constraints and never become true",
          "[plan][planner][avoidance]") {
  // A corridor v0 - v1 - v2 with a detour v0 - v3 - v2; v1 is the region c, which is forbidden.
  plan::GraphWorld w;
  for (int i = 0; i < 4; ++i) w.add_place("v" + std::to_string(i));
  w.add_road(0, 1, 1);
  w.add_road(1, 2, 1);
  w.add_road(0, 3, 5);
  w.add_road(3, 2, 5);
  w.add_region("c", {1});
  w.add_target("c", 1);
  w.add_target("a", 2);
  w.add_agent("r", 0);
  plan::Planner planner(w);
  const auto task = F(ap("a")) & G(!ap("c"));
  const auto dfa = automata::to_dfa(task);
  for (int k = 0; k < 3; ++k) {
    plan::Plan<std::size_t> p;
    if (k == 0) p = planner.plan(dfa, plan::Greedy{});
    if (k == 1) p = planner.plan(dfa, plan::Random{3});
    if (k == 2) p = planner.plan(dfa, plan::Optimal{});
    REQUIRE(p);
    CHECK(plan::check_plan(dfa, p));
    REQUIRE(p.steps.size() == 1);
    const auto& s = p.steps[0];
    CHECK(s.forbidden == std::vector<std::string>{"c"});
    CHECK(s.assignments[0].travel == 10.0);  // the detour: the corridor goes through c
    CHECK(p.makespan == 10.0);
  }
  // Without the constraint the corridor is taken.
  const auto free_dfa = automata::to_dfa(F(ap("a")));
  CHECK(planner.plan(free_dfa, plan::Greedy{}).makespan == 2.0);
  // A target inside the forbidden region cannot be used: c is required and forbidden.
  const auto bad = automata::to_dfa(F(ap("a")) & G(!ap("c")) & F(ap("a") & ap("c")));
  const auto none = planner.plan(bad, plan::Greedy{});
  CHECK(!none);
  CHECK(!none.failure.empty());
}

TEST_CASE("Planner: the human works inside a region the robots must avoid",
          "[plan][planner][avoidance][preferences]") {
  // CLI.md: a region is true where a robot stands, not the human. The paper's example:
  // "I'll clean room 1 myself; the robots must not go there".
  plan::GraphWorld w;
  const auto hall = w.add_place("hall");
  const auto room = w.add_place("room1");
  w.add_road(hall, room, 3);
  w.add_region("room1", {room});
  w.add_target("vacuum", room, 2);
  w.add_agent("r", hall);
  w.add_agent("human", hall, /*human=*/true);
  plan::Planner planner(w);
  const auto dfa = automata::to_dfa(F(ap("vacuum")) & G(!ap("room1")));
  const auto prefs = plan::Preferences::from_formula(!ap("vacuum"));
  for (int k = 0; k < 3; ++k) {
    plan::Plan<std::size_t> p;
    if (k == 0) p = planner.plan(dfa, prefs, plan::Greedy{});
    if (k == 1) p = planner.plan(dfa, prefs, plan::Random{5});
    if (k == 2) p = planner.plan(dfa, prefs, plan::Optimal{});
    REQUIRE(p);
    CHECK(plan::check_plan(dfa, p));
    REQUIRE(p.steps.size() == 1);
    CHECK(p.steps[0].props == std::vector<std::string>{"vacuum"});
    CHECK(w.is_human(p.steps[0].assignments.at(0).agent));
    CHECK(p.makespan == 5.0);
  }
  // Without the preference a robot would have to enter room1: no plan, with a reason.
  const auto robots_only =
      planner.plan(dfa, plan::Preferences::from_formula(ap("vacuum")), plan::Greedy{});
  CHECK(!robots_only);
  CHECK(!robots_only.failure.empty());
}

namespace {

// An exhaustive planner written independently of the engine, over the same model: each step
// makes the positive literals of a guard cube true by distinct agents at chosen targets;
// it starts when they are free and happens at the latest finish, at least one unit later.
struct BruteForce {
  const plan::GraphWorld& w;
  const automata::Dfa& dfa;
  double best_makespan = std::numeric_limits<double>::infinity();
  double best_travel = std::numeric_limits<double>::infinity();
  std::size_t max_depth;

  void search(automata::State q, double t, std::vector<std::size_t> pos, std::vector<double> ready,
              double travel, std::size_t depth) {
    if (dfa.accepting(q)) {
      if (t < best_makespan - 1e-9 || (t < best_makespan + 1e-9 && travel < best_travel - 1e-9)) {
        best_makespan = t;
        best_travel = travel;
      }
      return;
    }
    if (depth == max_depth) return;
    std::vector<automata::State> chain{q};
    for (int k = 0; k < 8; ++k) {
      auto s = dfa.successor(chain.back(), 0);
      if (!s || std::find(chain.begin(), chain.end(), *s) != chain.end()) break;
      chain.push_back(*s);
    }
    std::set<automata::Letter> sets;
    for (auto s : chain)
      for (auto [e, end] = boost::out_edges(s, dfa.graph()); e != end; ++e)
        for (const auto& cube : dfa.graph()[*e].guard.cubes())
          if (cube.value != 0) sets.insert(cube.value);
    for (automata::Letter set : sets) {
      std::vector<std::size_t> props;
      bool ok = true;
      for (std::size_t i = 0; i < dfa.aps().size(); ++i)
        if ((set >> i) & 1U) {
          props.push_back(i);
          if (w.targets(dfa.aps()[i]).empty()) ok = false;
        }
      if (!ok || props.size() > w.agent_count()) continue;
      std::vector<std::size_t> agent(props.size()), target(props.size());
      auto rec = [&](auto&& self, std::size_t r) -> void {
        if (r == props.size()) {
          double T = t + 1.0, step_travel = 0.0;
          for (std::size_t k = 0; k < r; ++k) {
            const auto& tg = w.targets(dfa.aps()[props[k]])[target[k]];
            const double d = w.travel_cost(agent[k], pos[agent[k]], tg.place);
            if (!std::isfinite(d)) return;
            step_travel += d;
            T = std::max(T, ready[agent[k]] + d + tg.duration);
          }
          std::optional<automata::State> s = q;
          const auto idle = static_cast<std::size_t>(std::ceil(T - t - 1e-9));
          for (std::size_t k = 0; k + 1 < idle && s; ++k) s = dfa.successor(*s, 0);
          if (!s) return;
          const automata::State pre = *s;
          s = dfa.successor(pre, set);
          if (!s || *s == pre) return;
          if (T > best_makespan + 1e-9) return;
          auto p2 = pos;
          auto r2 = ready;
          for (std::size_t k = 0; k < r; ++k) {
            p2[agent[k]] = w.targets(dfa.aps()[props[k]])[target[k]].place;
            r2[agent[k]] = T;
          }
          search(*s, T, p2, r2, travel + step_travel, depth + 1);
          return;
        }
        for (std::size_t i = 0; i < w.agent_count(); ++i) {
          if (std::find(agent.begin(), agent.begin() + static_cast<std::ptrdiff_t>(r), i) !=
              agent.begin() + static_cast<std::ptrdiff_t>(r))
            continue;
          agent[r] = i;
          for (std::size_t k = 0; k < w.targets(dfa.aps()[props[r]]).size(); ++k) {
            target[r] = k;
            self(self, r + 1);
          }
        }
      };
      rec(rec, 0);
    }
  }
};

}  // namespace

TEST_CASE("Planner: optimal equals an exhaustive enumeration on tiny instances",
          "[plan][planner][optimal]") {
  const auto patterns = testing::task_patterns();
  std::size_t compared = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    // No regions: travel is the same with or without motion constraints.
    plan::GraphWorld w;
    std::mt19937_64 rng(seed);
    const std::size_t n = 5;
    for (std::size_t i = 0; i < n; ++i) w.add_place();
    for (std::size_t i = 0; i + 1 < n; ++i)
      w.add_road(i, i + 1, static_cast<double>(1 + rng() % 4));
    w.add_road(0, n - 1, static_cast<double>(2 + rng() % 5));
    w.add_agent("r0", rng() % n);
    w.add_agent("r1", rng() % n);
    for (const char* p : {"a", "b", "c"}) {
      w.add_target(p, rng() % n, static_cast<double>(rng() % 2));
      if (rng() % 2) w.add_target(p, rng() % n);
    }
    plan::Planner planner(w);
    for (const auto& task : patterns) {
      const auto dfa = automata::to_dfa(task);
      const auto opt = planner.plan(dfa, plan::Optimal{100'000, 10.0, false});
      BruteForce bf{w, dfa, std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(), 2 * dfa.num_states() + 2};
      std::vector<std::size_t> pos{w.start(0), w.start(1)};
      auto q0 = dfa.successor(dfa.initial(), 0);  // no regions: the start letter is empty
      REQUIRE(q0);
      bf.search(*q0, 0.0, pos, {0.0, 0.0}, 0.0, 0);
      INFO("seed " << seed);
      if (!std::isfinite(bf.best_makespan)) {
        CHECK(!opt);
        continue;
      }
      REQUIRE(opt);
      CHECK(opt.proven_optimal);
      CHECK(opt.makespan == Approx(bf.best_makespan));
      CHECK(opt.travel == Approx(bf.best_travel));
      CHECK(plan::check_plan(dfa, opt));
      ++compared;
    }
  }
  CHECK(compared >= 40);
}

TEST_CASE("Planner: optimal is never worse than greedy, greedy never worse than its bound",
          "[plan][planner][optimal]") {
  const auto patterns = testing::task_patterns();
  for (std::uint64_t seed = 20; seed < 32; ++seed) {
    auto in = testing::random_instance(seed, 10, 3, seed % 2 == 0);
    plan::Planner planner(in.world);
    for (const auto& task : patterns) {
      const auto dfa = automata::to_dfa(task);
      const auto g = planner.plan(dfa, plan::Greedy{});
      const auto o = planner.plan(dfa, plan::Optimal{50'000, 5.0, false});
      const auto seeded = planner.plan(dfa, plan::Optimal{});
      INFO("seed " << seed);
      CHECK(bool(g) == bool(o));
      if (!g || !o) continue;
      CHECK(o.makespan <= g.makespan + 1e-9);
      CHECK(seeded.makespan <= g.makespan + 1e-9);
      CHECK(o.lower_bound <= o.makespan + 1e-9);
      if (o.proven_optimal && seeded.proven_optimal) CHECK(seeded.makespan == Approx(o.makespan));
    }
  }
}

TEST_CASE("Planner: the anytime search reports its best plan and a bound", "[plan][optimal]") {
  auto in = testing::random_instance(7, 12, 4, false, 3);
  plan::Planner planner(in.world);
  const auto dfa = automata::to_dfa(F(ap("a") & F(ap("b") & F(ap("c")))) & F(ap("b")));
  const auto p = planner.plan(dfa, plan::Optimal{3, 5.0, true});  // 3 expansions only
  REQUIRE(p);
  CHECK(!p.proven_optimal);
  CHECK(p.lower_bound <= p.makespan);
  CHECK(p.lower_bound > 0.0);
  CHECK(plan::check_plan(dfa, p));
  struct Counter {
    std::size_t expanded = 0, steps = 0, plans = 0;
    void on_expand(std::size_t) { ++expanded; }
    void on_step(const plan::PlanStep<std::size_t>&) { ++steps; }
    void on_plan(const plan::Plan<std::size_t>&) { ++plans; }
  } counter;
  const auto full = planner.plan(dfa, plan::Optimal{}, counter);
  REQUIRE(full);
  CHECK(full.proven_optimal);
  CHECK(counter.expanded == full.expanded);
  CHECK(counter.plans == 1);
  Counter g;
  planner.plan(dfa, plan::Greedy{}, g);
  CHECK(g.steps > 0);
}

TEST_CASE("Planner: random is seeded", "[plan][random]") {
  auto in = testing::random_instance(3, 10, 4);
  plan::Planner planner(in.world);
  const auto dfa = automata::to_dfa(F(ap("a")) & F(ap("b")) & F(ap("c")));
  const auto p1 = planner.plan(dfa, plan::Random{42});
  const auto p2 = planner.plan(dfa, plan::Random{42});
  REQUIRE(p1);
  REQUIRE(p2);
  CHECK(p1.makespan == p2.makespan);
  CHECK(plan::event_word(p1) == plan::event_word(p2));
}

TEST_CASE("Planner: impossible specifications end with a reason, never a hang",
          "[plan][planner][errors]") {
  plan::GraphWorld w;
  const auto a = w.add_place("a"), b = w.add_place("b"), island = w.add_place("island");
  w.add_road(a, b, 2);
  w.add_agent("r1", a);
  w.add_agent("r2", b);
  w.add_target("x", b);
  w.add_target("y", a);
  w.add_target("far", island);
  w.add_target("special", b);
  w.set_abilities(0, {"x", "y", "far"});
  w.set_abilities(1, {"x", "y", "far"});
  plan::Planner planner(w);
  const auto start = std::chrono::steady_clock::now();
  auto expect_reason = [&](ltl::Formula task, const std::string& words) {
    const auto dfa = automata::to_dfa(task);
    for (int k = 0; k < 3; ++k) {
      plan::Plan<std::size_t> p;
      if (k == 0) p = planner.plan(dfa, plan::Greedy{});
      if (k == 1) p = planner.plan(dfa, plan::Random{1});
      if (k == 2) p = planner.plan(dfa, plan::Optimal{});
      CHECK(!p);
      CHECK_THAT(p.failure, Catch::Contains(words));
    }
  };
  expect_reason(F(ap("x")) & G(!ap("x")), "unsatisfiable");
  expect_reason(F(ap("x") & F(ap("far"))), "no capable agent can reach");
  expect_reason(F(ap("special")), "no agent is able");
  expect_reason(F(ap("nowhere")), "no place where 'nowhere'");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));

  // Malformed preferences and contradicting ones are errors.
  const auto dfa = automata::to_dfa(F(ap("x")) & F(ap("y")));
  CHECK_THROWS_AS(plan::Preferences::from_formula(F(ap("x"))), plan::PreferenceError);
  CHECK_THROWS_AS(plan::Preferences::from_formula(ap("x") | ap("y")), plan::PreferenceError);
  CHECK_THROWS_WITH(plan::Preferences::from_formula(ap("x") & !ap("x")),
                    Catch::Contains("unsatisfiable"));
  // `!x`: the human does x, but there is no human.
  CHECK_THROWS_WITH(planner.plan(dfa, plan::Preferences::from_formula(!ap("x")), plan::Greedy{}),
                    Catch::Contains("no capable agent"));
  // A preference about a task the formula forbids contradicts it.
  const auto never = automata::to_dfa(F(ap("x")) & G(!ap("y")));
  CHECK_THROWS_WITH(planner.plan(never, plan::Preferences::from_formula(ap("y")), plan::Greedy{}),
                    Catch::Contains("contradicts the task"));
  CHECK_THROWS_WITH(
      planner.plan(dfa, plan::Preferences::from_formula(ap("unknown")), plan::Greedy{}),
      Catch::Contains("neither a task"));
  // A world without agents is malformed.
  plan::GraphWorld empty;
  empty.add_place();
  plan::Planner nobody(empty);
  CHECK_THROWS_AS(nobody.plan(dfa, plan::Greedy{}), plan::PlanError);
  // Bad world input.
  CHECK_THROWS_AS(w.add_road(a, 99, 1.0), plan::PlanError);
  CHECK_THROWS_AS(w.add_road(a, b, -1.0), plan::PlanError);
  CHECK_THROWS_AS(w.add_target("z", a, -2.0), plan::PlanError);
}

TEST_CASE("Planner: start places that violate the task are reported", "[plan][errors]") {
  plan::GraphWorld w;
  const auto a = w.add_place("a"), b = w.add_place("b");
  w.add_road(a, b, 1);
  w.add_region("room1", {a});
  w.add_target("x", b);
  w.add_agent("r", a);
  plan::Planner planner(w);
  const auto p = planner.plan(automata::to_dfa(F(ap("x")) & G(!ap("room1"))), plan::Greedy{});
  CHECK(!p);
  CHECK_THAT(p.failure, Catch::Contains("start places violate"));
  // Already accomplished at time 0: the empty plan is accepted.
  w.add_region("x", {a});
  plan::Planner planner2(w);
  const auto dfa = automata::to_dfa(F(ap("x")));
  const auto done = planner2.plan(dfa, plan::Greedy{});
  REQUIRE(done);
  CHECK(done.steps.empty());
  CHECK(plan::check_plan(dfa, done));
}

TEST_CASE("Planner: random formulas either get an accepted plan or a reason",
          "[plan][planner][random-formulas]") {
  testing::RandomFormulas gen(2024, std::vector<std::string>{"a", "b", "c"});
  auto in = testing::random_instance(11, 8, 3, true);
  plan::Planner planner(in.world);
  std::size_t found = 0;
  for (int k = 0; k < 60; ++k) {
    const auto task = gen(static_cast<unsigned>(4 + k % 8));
    automata::Dfa dfa;
    try {
      dfa = automata::to_dfa(task);
    } catch (const Error&) {
      continue;
    }
    for (int s = 0; s < 3; ++s) {
      plan::Plan<std::size_t> p;
      if (s == 0) p = planner.plan(dfa, plan::Greedy{});
      if (s == 1) p = planner.plan(dfa, plan::Random{static_cast<std::uint64_t>(k)});
      if (s == 2) p = planner.plan(dfa, plan::Optimal{5'000, 2.0, true});
      if (!p) {
        CHECK(!p.failure.empty());
        continue;
      }
      ++found;
      CHECK(plan::check_plan(dfa, p));
      CHECK(testing::plan_problems(in.world, task, p) == "");
    }
  }
  CHECK(found > 30);
}

TEST_CASE("Planner: the paper's scenarios (Figure 1 with a preference, the cleanup)",
          "[plan][planner][paper]") {
  // Figure 1: F(book & F desk_a) & F(juice & F desk_a); "I'll get the juice myself."
  plan::GraphWorld w;
  const auto hall = w.add_place("hall"), shelf = w.add_place("shelf"),
             fridge = w.add_place("fridge"), desk = w.add_place("desk");
  w.add_road(hall, shelf, 4);
  w.add_road(hall, fridge, 3);
  w.add_road(hall, desk, 5);
  w.add_road(shelf, desk, 6);
  w.add_target("book", shelf, 1);
  w.add_target("juice", fridge, 1);
  w.add_target("desk_a", desk);
  w.add_agent("r1", hall);
  w.add_agent("r2", fridge);
  w.add_agent("human", desk, /*human=*/true);
  const auto task = F(ap("book") & F(ap("desk_a"))) & F(ap("juice") & F(ap("desk_a")));
  const auto dfa = automata::to_dfa(task);
  const auto prefs = plan::Preferences::from_formula(!ap("juice"));
  plan::Planner planner(w, plan::paper_cost(hall));
  for (int k = 0; k < 3; ++k) {
    plan::Plan<std::size_t> p;
    if (k == 0) p = planner.plan(dfa, prefs, plan::Greedy{});
    if (k == 1) p = planner.plan(dfa, prefs, plan::Random{9});
    if (k == 2) p = planner.plan(dfa, prefs, plan::Optimal{});
    REQUIRE(p);
    CHECK(plan::check_plan(dfa, p));
    CHECK(testing::plan_problems(w, task, p, prefs) == "");
    double juice = -1, book = -1, desk_a = -1;
    for (const auto& s : p.steps)
      for (const auto& a : s.assignments) {
        if (a.proposition == "juice") {
          CHECK(w.agent_name(a.agent) == "human");
          juice = s.time;
        }
        if (a.proposition == "book") {
          CHECK(!w.is_human(a.agent));
          book = s.time;
        }
        if (a.proposition == "desk_a") desk_a = std::max(desk_a, s.time);
      }
    CHECK(juice >= 0);
    CHECK(book >= 0);
    CHECK(desk_a >= std::max(juice, book));
  }

  // The cleanup: vacuum before mop, keep out of rooms 1 and 2 (the human cleans them).
  plan::GraphWorld office;
  for (int i = 0; i < 6; ++i) office.add_place("p" + std::to_string(i));
  office.add_road(0, 1, 1);  // 0 - 1 (room1) - 2: the short way
  office.add_road(1, 2, 1);
  office.add_road(0, 3, 3);  // 0 - 3 - 4 - 2: around
  office.add_road(3, 4, 3);
  office.add_road(4, 2, 3);
  office.add_road(2, 5, 2);  // 5 is room2
  office.add_region("room1", {1});
  office.add_region("room2", {5});
  office.add_target("vacuum", 2, 4);
  office.add_target("mop", 2, 3);
  office.add_agent("r1", 0);
  const auto cleanup = F(ap("vacuum") & F(ap("mop"))) & G(!ap("room1")) & G(!ap("room2"));
  const auto cdfa = automata::to_dfa(cleanup);
  plan::Planner cp(office);
  const auto p = cp.plan(cdfa, plan::Optimal{});
  REQUIRE(p);
  CHECK(plan::check_plan(cdfa, p));
  REQUIRE(p.steps.size() == 2);
  CHECK(p.steps[0].props == std::vector<std::string>{"vacuum"});
  CHECK(p.steps[0].forbidden == std::vector<std::string>{"room1", "room2"});
  CHECK(p.steps[0].assignments[0].travel == 9.0);  // around room1
  CHECK(p.makespan == 9.0 + 4.0 + 3.0);
}

}  // namespace planner_test
