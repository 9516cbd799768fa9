// SPDX-License-Identifier: MIT
/// \file Whole runs: the planner assigns, the executor runs the plan (collision avoidance, the
/// task's order from the monitored DFA, disturbances, replanning), the monitor checks; every
/// trace is checked by the independent trace checker, and read by the task's DFA to count
/// violations (there must be none, under any planner and any delays).

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include <tandem/automata/monitor.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/plan.hpp>

#include "grid_world/trace_checker.hpp"
#include "tandem_grid/render.hpp"
#include "tandem_grid/scenario.hpp"
#include "tandem_grid/simulate.hpp"
#include "tandem_grid/world.hpp"

namespace simulation_test {

using namespace tandem;
using namespace tandem::grid;

namespace {

/// A scenario JSON text on `g` with the given regions, tasks, robots and formulas.
std::string scenario_text(const Grid& g, const std::map<std::string, Rect>& regions,
                          const std::map<std::string, std::pair<std::string, int>>& tasks,
                          const std::vector<Cell>& robots, std::optional<Cell> human,
                          const std::string& task, const std::string& preference = "") {
  boost::json::object o;
  boost::json::array rows;
  for (int y = 0; y < g.height(); ++y) {
    std::string row;
    for (int x = 0; x < g.width(); ++x) row += g.free(Cell{x, y}) ? '.' : '@';
    rows.push_back(boost::json::string(row));
  }
  o["map"] = boost::json::object{{"width", g.width()}, {"height", g.height()}, {"rows", rows}};
  boost::json::object rs;
  for (const auto& [name, r] : regions)
    rs[name] = boost::json::array{boost::json::array{r.x0, r.y0, r.x1, r.y1}};
  o["regions"] = rs;
  boost::json::object ts;
  for (const auto& [name, t] : tasks)
    ts[name] = boost::json::object{{"region", t.first}, {"duration", t.second}};
  o["tasks"] = ts;
  boost::json::array rb;
  for (std::size_t i = 0; i < robots.size(); ++i)
    rb.push_back(boost::json::object{{"name", "r" + std::to_string(i + 1)},
                                     {"start", boost::json::array{robots[i].x, robots[i].y}}});
  o["robots"] = rb;
  if (human)
    o["human"] = boost::json::object{
        {"name", "human"}, {"start", boost::json::array{human->x, human->y}}, {"speed", 0.5}};
  o["task"] = task;
  if (!preference.empty()) o["preference"] = preference;
  return boost::json::serialize(o);
}

struct Outcome {
  bool planned = false;
  std::string plan_failure;
  SimulationResult run;
  std::string check;
};

Outcome run_scenario(const std::string& text) {
  const Scenario s = parse_scenario(text);
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Preferences prefs;
  if (s.preference_formula) prefs = plan::Preferences::from_formula(*s.preference_formula);
  plan::Planner planner(world);
  const plan::Plan<Cell> p = planner.plan(dfa, prefs, plan::Greedy{});
  Outcome out;
  out.planned = p.found;
  out.plan_failure = p.failure;
  if (!p) return out;
  out.run = simulate(world, dfa, p);
  std::map<std::string, testing::TaskInfo> tasks;
  for (const TaskSpec& t : s.tasks) tasks[t.name] = {t.region, t.duration};
  const boost::json::value trace = trace_json(s, out.run, ltl::to_string(*s.task_formula));
  out.check = testing::check_trace(trace, s.human ? s.human->name : "", tasks);
  return out;
}

enum class Strategy { greedy, random, optimal, anytime };

plan::Plan<Cell> plan_with(const plan::Planner<GridWorld>& planner, const automata::Dfa& dfa,
                           const plan::Preferences& prefs, Strategy s, std::uint64_t seed) {
  switch (s) {
    case Strategy::greedy:
      return planner.plan(dfa, prefs, plan::Greedy{});
    case Strategy::random:
      return planner.plan(dfa, prefs, plan::Random{seed});
    case Strategy::optimal:
      return planner.plan(dfa, prefs, plan::Optimal{500, 0.5, true});
    case Strategy::anytime: {
      plan::Anytime a;
      a.max_seconds = 10.0;
      a.max_rollouts = 60;  // ends by its count: the same plan on every machine
      a.seed = seed;
      return planner.plan(dfa, prefs, a);
    }
  }
  return {};
}

/// Did the trace's letters ever leave the task no way to be satisfied (automata::Monitor)?
bool violates(const automata::Dfa& dfa, const SimulationResult& r) {
  automata::Monitor m(dfa);
  for (const auto& st : r.steps)
    if (m.step(dfa.letter(st.props)) == automata::Verdict::violated) return true;
  return false;
}

/// Runs `text` with a planner, disturbances and a greedy replanner; checks the outcome.
struct Checked {
  bool planned = false;
  bool satisfied = false;
  bool violated = false;
  std::string failure, check;
  double planned_makespan = 0, makespan = 0;
  std::size_t replans = 0;
};

Checked run_checked(const std::string& text, Strategy strategy, std::uint64_t seed,
                    const plan::Disturbances& d = {}) {
  const Scenario s = parse_scenario(text);
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Preferences prefs;
  if (s.preference_formula) prefs = plan::Preferences::from_formula(*s.preference_formula);
  plan::Planner planner(world);
  const auto p = plan_with(planner, dfa, prefs, strategy, seed);
  Checked c;
  c.planned = p.found;
  c.failure = p.failure;
  if (!p) return c;
  SimulationOptions o;
  o.seed = seed;
  o.disturbances = d;
  o.preferences = prefs;
  o.replan = [&](const plan::Situation<Cell>& si) { return planner.plan(si, plan::Greedy{}); };
  const SimulationResult r = simulate(world, dfa, p, o);
  c.satisfied = r.satisfied;
  c.violated = violates(dfa, r);
  c.failure = r.failure;
  c.planned_makespan = p.makespan;
  c.makespan = static_cast<double>(r.makespan);
  c.replans = r.replans;
  if (r.satisfied) {
    std::map<std::string, testing::TaskInfo> tasks;
    for (const TaskSpec& t : s.tasks) tasks[t.name] = {t.region, t.duration};
    c.check = testing::check_trace(trace_json(s, r, ltl::to_string(*s.task_formula)),
                                   s.human ? s.human->name : "", tasks);
  }
  return c;
}

/// Every strategy plans the scenario, and its run satisfies the task, passes the trace
/// checks and finishes within 4 steps of the plan.
void check_every_strategy(const std::string& text) {
  for (Strategy s : {Strategy::greedy, Strategy::anytime, Strategy::optimal, Strategy::random}) {
    const Checked c = run_checked(text, s, 3);
    INFO("strategy " << static_cast<int>(s) << ": " << c.failure);
    REQUIRE(c.planned);
    CHECK(c.satisfied);
    CHECK_FALSE(c.violated);
    CHECK(c.check == "");
    CHECK(c.makespan <= c.planned_makespan + 4);
  }
}

/// A 3x3 (clipped) rectangle around a random free cell of the largest component, not
/// overlapping `taken`.
Rect random_region(const Grid& g, const std::vector<std::uint8_t>& component,
                   std::vector<std::uint8_t>& taken, std::mt19937_64& rng) {
  for (int tries = 0; tries < 10000; ++tries) {
    const Cell c = g.cell(rng() % g.size());
    if (component[g.index(c)] == 0) continue;
    Rect r{std::max(0, c.x - 1), std::max(0, c.y - 1), std::min(g.width() - 1, c.x + 1),
           std::min(g.height() - 1, c.y + 1)};
    bool clash = false;
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) clash = clash || taken[g.index(Cell{x, y})] != 0;
    if (clash) continue;
    for (int y = r.y0 - 1; y <= r.y1 + 1; ++y)
      for (int x = r.x0 - 1; x <= r.x1 + 1; ++x)
        if (g.in_bounds(Cell{x, y})) taken[g.index(Cell{x, y})] = 1;
    return r;
  }
  FAIL("no room for a region");
  return {};
}

}  // namespace

TEST_CASE("Simulation: the paper's cleanup scenario runs collision-free and satisfies the task",
          "[grid_world][simulate]") {
  const Grid g = rooms_with_doors(34, 34, 10, 3);
  const std::map<std::string, Rect> regions = {
      {"room1", {0, 0, 9, 9}}, {"room2", {11, 0, 21, 9}}, {"room3", {23, 23, 33, 33}}};
  const std::map<std::string, std::pair<std::string, int>> tasks = {{"vacuum", {"room3", 4}},
                                                                    {"mop", {"room3", 3}}};
  const std::string text =
      scenario_text(g, regions, tasks, {Cell{2, 20}, Cell{5, 25}, Cell{15, 15}}, Cell{30, 2},
                    "F(vacuum & F mop) & G !room1 & G !room2");
  const Outcome o = run_scenario(text);
  INFO(o.plan_failure << o.run.failure);
  REQUIRE(o.planned);
  CHECK(o.run.satisfied);
  CHECK(o.check == "");
  // With the preference, the human vacuums.
  const Outcome h = run_scenario(scenario_text(g, regions, tasks, {Cell{2, 20}, Cell{5, 25}},
                                               Cell{30, 12}, "F(vacuum & F mop)", "!vacuum"));
  INFO(h.plan_failure << h.run.failure);
  REQUIRE(h.planned);
  CHECK(h.run.satisfied);
  CHECK(h.check == "");
  bool human_vacuumed = false;
  for (const auto& st : h.run.steps)
    for (const auto& e : st.events) human_vacuumed = human_vacuumed || e == "human finished vacuum";
  CHECK(human_vacuumed);
}

TEST_CASE("Simulation: seeded random maps and task patterns give valid, satisfying traces",
          "[grid_world][simulate]") {
  const std::vector<std::string> patterns = {
      "F a & F b & F c",                           // visit
      "F(a & F(b & F c))",                         // sequenced
      "F(w1 & F w2) & G !d",                       // ordered tasks, avoidance
      "!b U a & F b & F w1",                       // ordered visit
      "F(book & F desk_a) & F(juice & F desk_a)",  // the paper's Figure 1
  };
  std::size_t runs = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    std::vector<Grid> maps = {random_grid(40, 40, 0.15, seed),
                              obstacle_blocks(40, 40, 0.15, 5, seed),
                              rooms_with_doors(41, 41, 9, seed), narrow_corridors(30, 30, seed)};
    for (std::size_t m = 0; m < maps.size(); ++m) {
      const Grid& g = maps[m];
      std::mt19937_64 rng(seed * 100 + m);
      const auto comp = largest_free_component(g);
      std::vector<std::uint8_t> taken(g.size(), 0);
      std::map<std::string, Rect> regions;
      for (const char* r : {"a", "b", "c", "d", "desk_a", "shelf", "kitchen", "ws1", "ws2"})
        regions[r] = random_region(g, comp, taken, rng);
      const std::map<std::string, std::pair<std::string, int>> tasks = {{"book", {"shelf", 2}},
                                                                        {"juice", {"kitchen", 3}},
                                                                        {"w1", {"ws1", 2}},
                                                                        {"w2", {"ws2", 1}}};
      std::vector<Cell> robots;
      std::optional<Cell> human;
      while (robots.size() < 4 || !human) {
        const Cell c = g.cell(rng() % g.size());
        if (comp[g.index(c)] == 0 || taken[g.index(c)] != 0) continue;
        bool dup = human && *human == c;
        for (Cell r : robots) dup = dup || r == c;
        if (dup) continue;
        if (robots.size() < 4) {
          robots.push_back(c);
        } else {
          human = c;
        }
      }
      const std::string& task = patterns[(seed + m) % patterns.size()];
      const Outcome o = run_scenario(scenario_text(g, regions, tasks, robots, human, task));
      INFO("seed " << seed << " map " << m << " task " << task << ": " << o.plan_failure
                   << o.run.failure);
      REQUIRE(o.planned);
      CHECK(o.run.satisfied);
      CHECK(o.check == "");
      ++runs;
    }
  }
  CHECK(runs == 12);
}

TEST_CASE("Simulation: with one robot and nothing in the way, the plan's times are the run's",
          "[grid_world][simulate][world]") {
  // Two rooms behind doors, the robot far outside: the planner's travel to a room is the
  // travel to its nearest entrance, where the run starts working (not to the room's centre).
  const Grid g = grid_from_rows({"...........",  //
                                 ".@@@.@@@@@.",  //
                                 ".@...@...@.",  //
                                 ".@...@...@.",  //
                                 ".@@@@@...@.",  //
                                 ".....@@.@@.",  //
                                 "..........."});
  const std::string text =
      scenario_text(g, {{"room_a", Rect{2, 2, 4, 3}}, {"room_b", Rect{6, 2, 8, 4}}},
                    {{"vacuum", {"room_a", 2}}, {"mop", {"room_b", 3}}}, {Cell{0, 6}}, std::nullopt,
                    "F(vacuum & F mop)");
  const Scenario s = parse_scenario(text);
  const GridWorld world(s);
  // The targets: each room's door cell on the inside, then the room's centre.
  const auto& vacuum_targets = world.targets("vacuum");
  REQUIRE_FALSE(vacuum_targets.empty());
  CHECK(vacuum_targets.front().place == Cell{4, 2});
  CHECK(world.targets("mop").front().place == Cell{7, 4});
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  const SimulationResult run = simulate(world, dfa, p);
  REQUIRE(run.satisfied);
  CHECK(static_cast<double>(run.makespan) == p.makespan);
  CHECK(run_scenario(text).check == "");
}

TEST_CASE("Simulation: an unreachable target is reported before moving", "[grid_world][simulate]") {
  // desk_a is walled in.
  const Grid g = grid_from_rows({
      "..........",
      "......@@@.",
      "......@..@",
      "......@@@@",
      "..........",
  });
  const std::string text = scenario_text(g, {{"desk_a", {7, 2, 8, 2}}, {"b", {0, 4, 1, 4}}}, {},
                                         {Cell{0, 0}}, std::nullopt, "F b & F desk_a");
  const Outcome o = run_scenario(text);
  CHECK_FALSE(o.planned);
  CHECK_THAT(o.plan_failure, Catch::Contains("desk_a"));
  CHECK(o.run.steps.empty());
}

TEST_CASE("Render: SVG and HTML are produced from a run", "[grid_world][render]") {
  const Grid g = random_grid(20, 20, 0.1, 4);
  const std::string text = scenario_text(g, {{"a", {2, 2, 3, 3}}, {"b", {15, 15, 16, 16}}}, {},
                                         {Cell{10, 10}, Cell{11, 10}}, std::nullopt, "F a & F b");
  const Scenario s = parse_scenario(text);
  const GridWorld world(s);
  const auto dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  const SimulationResult run = simulate(world, dfa, p);
  REQUIRE(run.satisfied);
  const std::string svg = render_svg(s, run);
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK_THAT(svg, Catch::Contains("<polyline") && Catch::Contains("r1"));
  const std::string html = render_html(s, run, "F a & F b");
  CHECK_THAT(html, Catch::Contains("<canvas") && Catch::Contains("id=\"slider\"") &&
                       Catch::Contains("id=\"play\"") && Catch::Contains("DFA state"));
  CHECK(html.find("</script>", html.find("application/json")) > html.find("\"steps\""));
}

namespace {

/// Seeded regions, robots and a human on `g` (regions 1x1 or 2x2, apart from each other).
struct Layout {
  std::map<std::string, Rect> regions;
  std::vector<Cell> robots;
  std::optional<Cell> human;
};

Layout random_layout(const Grid& g, const std::vector<std::string>& names, std::size_t robots,
                     bool human, std::mt19937_64& rng) {
  const auto comp = largest_free_component(g);
  std::vector<std::uint8_t> taken(g.size(), 0);
  Layout out;
  for (const auto& name : names) {
    for (int tries = 0; tries < 20000; ++tries) {
      const Cell c = g.cell(rng() % g.size());
      const int side = 1 + static_cast<int>(rng() % 2);
      Rect r{c.x, c.y, std::min(g.width() - 1, c.x + side - 1),
             std::min(g.height() - 1, c.y + side - 1)};
      bool ok = comp[g.index(c)] != 0;
      for (int y = r.y0 - 1; y <= r.y1 + 1 && ok; ++y)
        for (int x = r.x0 - 1; x <= r.x1 + 1 && ok; ++x)
          if (g.in_bounds(Cell{x, y})) ok = taken[g.index(Cell{x, y})] == 0;
      if (!ok) continue;
      for (int y = r.y0 - 1; y <= r.y1 + 1; ++y)
        for (int x = r.x0 - 1; x <= r.x1 + 1; ++x)
          if (g.in_bounds(Cell{x, y})) taken[g.index(Cell{x, y})] = 1;
      out.regions[name] = r;
      break;
    }
  }
  while (out.robots.size() < robots || (human && !out.human)) {
    const Cell c = g.cell(rng() % g.size());
    if (comp[g.index(c)] == 0 || taken[g.index(c)] != 0) continue;
    taken[g.index(c)] = 1;
    if (out.robots.size() < robots)
      out.robots.push_back(c);
    else
      out.human = c;
  }
  return out;
}

}  // namespace

TEST_CASE("Simulation: every planner and pattern, with and without delays, never violates",
          "[grid_world][simulate][execution]") {
  // The patterns of the issue: visits, sequences, strict orders, avoidance, Figure 1, the
  // demo's vacuum-before-mop with a human who does what the preference gives them.
  struct Pattern {
    std::string task, preference;
  };
  const std::vector<Pattern> patterns = {
      {"F a & F b & F c", ""},
      {"F(a & F(b & F c))", ""},
      {"F d & (!b U a) & (!c U b) & (!d U c)", ""},
      {"F a & F b & G !c", ""},
      {"F(book & F desk_a) & F(juice & F desk_a)", "!juice"},
      {"F(vacuum & F mop) & F(w1 & F w2) & G !d", "!vacuum"},
  };
  const std::vector<Strategy> strategies = {Strategy::greedy, Strategy::random, Strategy::random,
                                            Strategy::optimal, Strategy::anytime};
  std::size_t runs = 0, satisfied = 0, replans = 0;
  double planned = 0, executed = 0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Grid g = seed == 1 ? rooms_with_doors(24, 24, 7, seed) : random_grid(22, 22, 0.12, seed);
    std::mt19937_64 rng(seed * 977);
    const Layout l = random_layout(
        g, {"a", "b", "c", "d", "desk_a", "shelf", "kitchen", "ws1", "ws2", "room"}, 3, true, rng);
    const std::map<std::string, std::pair<std::string, int>> tasks = {
        {"book", {"shelf", 2}}, {"juice", {"kitchen", 3}}, {"w1", {"ws1", 2}},
        {"w2", {"ws2", 1}},     {"vacuum", {"room", 3}},   {"mop", {"room", 2}}};
    for (const auto& pat : patterns)
      for (std::size_t k = 0; k < strategies.size(); ++k)
        for (int delayed = 0; delayed < 2; ++delayed) {
          const std::string text =
              scenario_text(g, l.regions, tasks, l.robots, l.human, pat.task, pat.preference);
          plan::Disturbances d;
          if (delayed != 0) d = plan::Disturbances::parse_delays("0.1:4", seed * 10 + k);
          const Checked c = run_checked(text, strategies[k], seed + k, d);
          INFO("seed " << seed << " task " << pat.task << " strategy " << k << " delays " << delayed
                       << ": " << c.failure);
          if (!c.planned) {  // a region on the only way through: the planner says why
            CHECK(!c.failure.empty());
            continue;
          }
          ++runs;
          CHECK_FALSE(c.violated);
          CHECK(c.satisfied);
          CHECK(c.check == "");
          if (c.satisfied) ++satisfied;
          replans += c.replans;
          if (delayed == 0 && c.satisfied) {
            planned += c.planned_makespan;
            executed += c.makespan;
          }
        }
  }
  CHECK(runs >= 100);
  CHECK(satisfied == runs);
  CHECK(replans > 0);  // the delays made some plans late, or left them
  // Without delays the run keeps to the plan's clock, up to collision avoidance.
  CHECK(executed <= 1.1 * planned);
  CHECK(executed >= 0.9 * planned);
}

TEST_CASE("Simulation (property): hundreds of seeded scenarios under delays never violate",
          "[grid_world][simulate][execution][property]") {
  // Small maps, random task shapes, random disturbances of every kind; each run satisfies
  // the task or stops with a reason, its trace passes the checker, its letters never take
  // the DFA into its sink.
  const std::vector<std::string> shapes = {
      "F a & F b & F c",
      "F(a & F(b & F c))",
      "F c & (!b U a) & (!c U b)",
      "F a & F b & G !c",
      "(F a | F b) & F c",
      "F(a & F b) & F(c & F b)",
      "F(w1 & F w2) & !w2 U w1 & G !c",
      "F b & G(a -> F b) & F a",
  };
  std::size_t runs = 0, satisfied = 0, stopped = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    std::mt19937_64 rng(seed * 1000003);
    const int side = 10 + static_cast<int>(rng() % 5);
    const Grid g = random_grid(side, side, 0.08 + 0.01 * static_cast<double>(rng() % 8), seed);
    const std::size_t robots = 1 + rng() % 3;
    const bool human = rng() % 3 == 0;
    const Layout l = random_layout(g, {"a", "b", "c", "ws1", "ws2"}, robots, human, rng);
    if (l.regions.size() < 5) continue;
    const std::map<std::string, std::pair<std::string, int>> tasks = {
        {"w1", {"ws1", 1 + static_cast<int>(rng() % 3)}},
        {"w2", {"ws2", 1 + static_cast<int>(rng() % 3)}}};
    const std::string& task = shapes[rng() % shapes.size()];
    plan::Disturbances d;
    d.seed = seed;
    d.stops = {0.02 * static_cast<double>(rng() % 10), 1 + rng() % 8};
    if (rng() % 3 == 0) d.slowdowns.push_back({0, rng() % 10, 10 + rng() % 30, 0.5});
    if (rng() % 3 == 0) d.overruns.push_back({rng() % 2 == 0 ? "w1" : "w2", 1 + rng() % 5});
    if (human && rng() % 2 == 0) d.human_pace = 0.5;
    const Strategy s = std::array{Strategy::greedy, Strategy::random, Strategy::anytime}[rng() % 3];
    const Checked c =
        run_checked(scenario_text(g, l.regions, tasks, l.robots, l.human, task), s, seed, d);
    INFO("seed " << seed << " task " << task << " delays " << d.describe() << ": " << c.failure);
    if (!c.planned) {
      CHECK(!c.failure.empty());
      continue;
    }
    ++runs;
    CHECK_FALSE(c.violated);
    if (c.satisfied) {
      ++satisfied;
      CHECK(c.check == "");
    } else {
      ++stopped;
      CHECK(!c.failure.empty());
    }
  }
  CHECK(runs >= 250);
  CHECK(satisfied >= runs * 95 / 100);
}

TEST_CASE("Simulation: the issue's strict orders on 100x100 maps hold under every planner",
          "[grid_world][simulate][execution]") {
  // One-cell goal regions; robots arrive in any order and wait outside until their turn.
  std::size_t runs = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Grid g = random_grid(100, 100, 0.10, seed);
    std::mt19937_64 rng(seed);
    const auto comp = largest_free_component(g);
    std::map<std::string, Rect> regions;
    std::vector<Cell> robots;
    auto pick = [&] {
      for (;;) {
        const Cell c = g.cell(rng() % g.size());
        bool used = comp[g.index(c)] == 0;
        for (const auto& [n, r] : regions) used = used || r.contains(c);
        for (Cell x : robots) used = used || x == c;
        if (!used) return c;
      }
    };
    for (int k = 0; k < 5; ++k) {
      const Cell c = pick();
      regions["g" + std::to_string(k)] = Rect{c.x, c.y, c.x, c.y};
    }
    while (robots.size() < 2 + seed % 3) robots.push_back(pick());
    const std::string text =
        scenario_text(g, regions, {}, robots, std::nullopt,
                      "F g4 & (!g1 U g0) & (!g2 U g1) & (!g3 U g2) & (!g4 U g3)");
    for (Strategy s : {Strategy::random, Strategy::optimal, Strategy::anytime, Strategy::greedy}) {
      const Checked c = run_checked(text, s, seed);
      INFO("seed " << seed << ": " << c.failure);
      REQUIRE(c.planned);
      CHECK_FALSE(c.violated);
      CHECK(c.satisfied);
      CHECK(c.check == "");
      ++runs;
    }
  }
  CHECK(runs == 16);
}

TEST_CASE("Simulation: a run that cannot finish stops before the violation and says why",
          "[grid_world][simulate][execution]") {
  // c must be true at step 6 exactly; the robot is 5 moves away, then stopped for 10 steps.
  const Grid g = grid_from_rows({"........", "........", "........"});
  const std::string text = scenario_text(g, {{"c", Rect{6, 1, 6, 1}}}, {}, {Cell{1, 1}},
                                         std::nullopt, "X[!] X[!] X[!] X[!] X[!] X[!] c");
  const Checked free_run = run_checked(text, Strategy::greedy, 1);
  REQUIRE(free_run.planned);
  CHECK(free_run.satisfied);
  CHECK(free_run.makespan == 6);
  plan::Disturbances d;
  d.stops = {1.0, 10};
  const Checked c = run_checked(text, Strategy::greedy, 1, d);
  CHECK_FALSE(c.satisfied);
  CHECK_FALSE(c.violated);
  CHECK_THAT(c.failure, Catch::Contains("can no longer be accomplished"));
}

TEST_CASE("Simulation: a slower robot, a longer task, a slower human: satisfied all the same",
          "[grid_world][simulate][execution]") {
  const Grid g = rooms_with_doors(23, 23, 7, 5);
  std::mt19937_64 rng(5);
  const Layout l = random_layout(g, {"room", "ws1", "d"}, 2, true, rng);
  const std::map<std::string, std::pair<std::string, int>> tasks = {
      {"vacuum", {"room", 3}}, {"mop", {"room", 2}}, {"w1", {"ws1", 2}}};
  const std::string text = scenario_text(g, l.regions, tasks, l.robots, l.human,
                                         "F(vacuum & F mop) & F w1 & G !d", "!w1");
  const Checked base = run_checked(text, Strategy::greedy, 2);
  REQUIRE(base.satisfied);
  plan::Disturbances d;
  d.slowdowns.push_back({0, 0, 40, 0.5});
  d.overruns.push_back({"mop", 6});
  d.human_pace = 0.5;
  const Checked c = run_checked(text, Strategy::greedy, 2, d);
  INFO(c.failure);
  CHECK(c.satisfied);
  CHECK_FALSE(c.violated);
  CHECK(c.check == "");
  CHECK(c.makespan > base.makespan);
}

TEST_CASE("Simulation: a new command mid-run is conjoined and the team replans from there",
          "[grid_world][simulate][replan]") {
  const Grid g = random_grid(20, 20, 0.1, 3);
  std::mt19937_64 rng(3);
  const Layout l = random_layout(g, {"a", "b", "d"}, 2, false, rng);
  const Scenario s =
      parse_scenario(scenario_text(g, l.regions, {}, l.robots, std::nullopt, "F(a & F b)"));
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  SimulationOptions o;
  o.replan = [&](const plan::Situation<Cell>& si) { return planner.plan(si, plan::Anytime{}); };
  bool sent = false;
  o.command = [&](std::size_t tick, const SimulationResult&) -> std::optional<automata::Dfa> {
    if (sent || tick < 3) return std::nullopt;
    sent = true;
    return automata::to_dfa(ltl::parse("F d"));
  };
  const SimulationResult r = simulate(world, dfa, p, o);
  INFO(r.failure);
  REQUIRE(r.satisfied);
  CHECK(r.replans == 1);
  REQUIRE(r.plans.size() == 2);
  CHECK(r.plans[1].first == 3);
  bool d_seen = false;
  for (std::size_t t = 4; t < r.steps.size(); ++t)
    for (const auto& x : r.steps[t].props) d_seen = d_seen || x == "d";
  CHECK(d_seen);
  const auto whole = automata::to_dfa(ltl::parse("F(a & F b) & F d"));
  CHECK_FALSE(violates(whole, r));
}

TEST_CASE("Simulation: motion that cannot exist stops the run at once, naming who blocks whom",
          "[grid_world][simulate][motion]") {
  // A one-cell-wide corridor; the human, idle, stands between the robot and its goal. The
  // plan exists (the planner's travel ignores other agents), the motion does not: the
  // complete solver proves it, and the run stops with its reason, without retries.
  const Grid g = grid_from_rows({"........."});
  const std::string text =
      scenario_text(g, {{"c", Rect{8, 0, 8, 0}}}, {}, {Cell{0, 0}}, Cell{4, 0}, "F c");
  const Scenario s = parse_scenario(text);
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  const SimulationResult r = simulate(world, dfa, p);
  INFO(r.failure);
  CHECK_FALSE(r.satisfied);
  CHECK_FALSE(violates(dfa, r));
  CHECK_THAT(r.failure, Catch::Contains("cannot move on") &&
                            Catch::Contains("no solution exists") && Catch::Contains("r1") &&
                            Catch::Contains("human"));
  CHECK(r.motion_plans == 1);
  CHECK(r.steps.size() == 1);
}

TEST_CASE("Simulation: a run stopped by its tick limit says who is still on the way",
          "[grid_world][simulate]") {
  // Three ticks are not enough to cross the corridor: the robot is on its way when the run
  // stops, and the reason says so (it said "r1 cannot reach c", which nothing had shown).
  const Grid g = grid_from_rows({"............"});
  const std::string text =
      scenario_text(g, {{"c", Rect{11, 0, 11, 0}}}, {}, {Cell{0, 0}}, std::nullopt, "F c");
  const Scenario s = parse_scenario(text);
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  SimulationOptions o;
  o.max_ticks = 3;
  const SimulationResult r = simulate(world, dfa, p, o);
  INFO(r.failure);
  CHECK_FALSE(r.satisfied);
  CHECK_THAT(r.failure, Catch::Contains("not accomplished within 3 steps") &&
                            Catch::Contains("r1 is on its way to c"));
  CHECK_THAT(r.failure, !Catch::Contains("cannot reach"));
}

TEST_CASE("Simulation: an idle robot waits outside the task's regions and holds nobody up",
          "[grid_world][simulate][execution]") {
  // Under G(a -> F b), a robot that stayed in a after visiting it would keep a true at every
  // tick, and the robot in b could never leave for w1 (each step out of b would need b
  // again): the run would wait until max_ticks. The idle robot steps out instead.
  const Grid g = grid_from_rows(
      {"............", "............", "............", "............", "............"});
  const std::string text = scenario_text(
      g, {{"a", Rect{1, 1, 1, 1}}, {"b", Rect{10, 1, 10, 1}}, {"ws1", Rect{10, 3, 10, 3}}},
      {{"w1", {"ws1", 2}}}, {Cell{1, 3}, Cell{8, 1}}, std::nullopt,
      "F a & G(a -> F b) & F b & F w1 & (!w1 U b)");
  check_every_strategy(text);
}

TEST_CASE("Simulation: a robot leaving b for a under G(a -> !b) goes on to a, not back into b",
          "[grid_world][simulate][execution]") {
  // Standing in b, the robot saw a closed (entering a now would make a and b true together)
  // and turned to a staging cell beside b; there a was open again, and its shortest way to a
  // ran back through b: it went round in circles until max_ticks. A region closed only by
  // the robot's own stay in another one is open to it.
  const Grid g = grid_from_rows({"....@@@@....", "............", "....@@@@....", "....@@@@....",
                                 "....@@@@....", "....@@@@....", "....@@@@...."});
  const std::string text =
      scenario_text(g, {{"a", Rect{2, 1, 2, 1}}, {"b", Rect{2, 3, 2, 3}}, {"c", Rect{8, 5, 8, 5}}},
                    {}, {Cell{1, 4}}, Cell{4, 1}, "F a & F b & G(a -> !b)");
  check_every_strategy(text);
}

TEST_CASE("Simulation: the executor's areas and staging cells agree with whole-map scans",
          "[grid_world][simulate]") {
  // The executor keeps no map-sized array a step (a 10,000 x 10,000 map): its areas keep no
  // labels when there is one, its searches touch only the cells up to their answer. Here
  // they are checked against the whole-map computations they replace.
  std::mt19937_64 rng(7);
  for (int round = 0; round < 6; ++round) {
    const int w = 30 + round * 7, h = 20 + round * 5;
    std::vector<std::string> rows(static_cast<std::size_t>(h),
                                  std::string(static_cast<std::size_t>(w), '.'));
    for (auto& row : rows)
      for (char& ch : row)
        if (rng() % 100 < static_cast<unsigned>(round * 6)) ch = '@';
    const Grid g = grid_from_rows(rows);
    auto closed = std::make_shared<std::vector<std::uint8_t>>(g.size(), 0);
    // A closed wall across the map (with a gap in odd rounds): one area or two.
    for (int y = 0; y < h; ++y)
      if (round % 2 == 0 || y != h / 2) (*closed)[g.index(Cell{w / 2, y})] = 1;
    for (const auto& mask : {std::shared_ptr<const std::vector<std::uint8_t>>{},
                             std::shared_ptr<const std::vector<std::uint8_t>>(closed)}) {
      const detail::Areas areas(g, mask);
      // Reference: labels by flood fill in index order.
      std::vector<std::int32_t> ref(g.size(), -1);
      std::int32_t next = 0;
      for (std::size_t c = 0; c < g.size(); ++c) {
        if (!g.free(c) || (mask && (*mask)[c] != 0) || ref[c] >= 0) continue;
        std::vector<std::size_t> q{c};
        ref[c] = next;
        std::array<std::size_t, 4> nb{};
        for (std::size_t k = 0; k < q.size(); ++k)
          for (std::size_t e = 0, m = g.neighbors(q[k], nb); e < m; ++e)
            if ((!mask || (*mask)[nb[e]] == 0) && ref[nb[e]] < 0) {
              ref[nb[e]] = next;
              q.push_back(nb[e]);
            }
        ++next;
      }
      for (std::size_t c = 0; c < g.size(); ++c) REQUIRE(areas.at(c) == ref[c]);
      // Staging: the cell of an area nearest to a target by the distance field, lowest
      // index among ties.
      for (int k = 0; k < 10; ++k) {
        const Cell target = g.cell(rng() % g.size());
        if (!g.free(target)) continue;
        const DistanceField f(g, target);
        for (std::int32_t a = 0; a < next; ++a) {
          std::optional<Cell> best;
          std::int32_t best_d = DistanceField::unreachable;
          for (std::size_t c = 0; c < g.size(); ++c)
            if (ref[c] == a && f.at(c) < best_d) {
              best_d = f.at(c);
              best = g.cell(c);
            }
          const auto got =
              detail::nearest_lowest(g, target, [&](std::size_t c) { return areas.at(c) == a; });
          REQUIRE(got == best);
        }
      }
    }
  }
  // A search that touches most of a map moves from a hash set to a bit a cell and still
  // finds its cell (the far corner of an open 300 x 300 map).
  const Grid open(300, 300);
  const auto far =
      detail::nearest(open, Cell{0, 0}, [&](std::size_t c) { return c + 1 == open.size(); });
  REQUIRE(far);
  CHECK(*far == Cell{299, 299});
}

namespace {

/// A corridor along row 0 with a pocket below cell (5, 0) when `pocket`: r1 at the west
/// end must reach c at the east end; r2, idle (slow, so the plan gives c to r1), stands in
/// the corridor at (5, 0).
SimulationResult corridor_run(bool pocket, std::size_t* plan_makespan = nullptr) {
  const Grid g = grid_from_rows({"...........", pocket ? "@@@@@.@@@@@" : "@@@@@@@@@@@"});
  Scenario s = parse_scenario(scenario_text(g, {{"c", Rect{10, 0, 10, 0}}}, {},
                                            {Cell{0, 0}, Cell{5, 0}}, std::nullopt, "F c"));
  s.robots[1].speed = 0.25;
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const auto p = planner.plan(dfa, plan::Greedy{});
  REQUIRE(p);
  REQUIRE(p.steps.size() == 1);
  REQUIRE(p.steps[0].assignments.size() == 1);
  REQUIRE(p.steps[0].assignments[0].agent == 0);  // r1 goes; r2 is idle
  if (plan_makespan != nullptr) *plan_makespan = static_cast<std::size_t>(p.makespan);
  return simulate(world, dfa, p);
}

}  // namespace

TEST_CASE(
    "Simulation: an idle robot in a corridor steps aside; with nowhere to go the run stops at once",
    "[grid_world][simulate][motion]") {
  // Issue 14: a robot held in a corridor waited 50 motion budgets (51 s) before "robots
  // are stuck". Bounded by ticks and motion plans here, not by a clock.
  std::size_t planned = 0;
  const SimulationResult aside = corridor_run(true, &planned);
  INFO(aside.failure);
  CHECK(aside.satisfied);
  // r2 takes 4 ticks a cell: into the pocket by tick 4, then r1 passes.
  CHECK(aside.makespan <= planned + 8);
  CHECK(aside.motion_plans <= 4);
  REQUIRE_FALSE(aside.steps.empty());
  CHECK(aside.steps.back().positions[1] == Cell{5, 1});

  const SimulationResult stuck = corridor_run(false);
  INFO(stuck.failure);
  CHECK_FALSE(stuck.satisfied);
  CHECK_THAT(stuck.failure,
             Catch::Contains("cannot move on") && Catch::Contains("r1") && Catch::Contains("r2"));
  CHECK(stuck.steps.size() == 1);  // stopped at step 0
  CHECK(stuck.motion_plans <= 4);
}

}  // namespace simulation_test
