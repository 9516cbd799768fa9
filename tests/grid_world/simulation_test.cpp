// SPDX-License-Identifier: MIT
/// \file Whole runs: the planner assigns, the motion layer executes, the monitor checks; every
/// trace is checked by the independent trace checker.

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/plan/planner.hpp>

#include "grid_world/trace_checker.hpp"
#include "tandem_grid/render.hpp"
#include "tandem_grid/scenario.hpp"
#include "tandem_grid/simulate.hpp"
#include "tandem_grid/world.hpp"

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

std::vector<std::uint8_t> largest_component(const Grid& g) {
  std::vector<std::uint8_t> best;
  std::size_t best_n = 0;
  std::vector<std::uint8_t> seen(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!g.free(i) || seen[i] != 0) continue;
    auto m = reachable_mask(g, g.cell(i));
    std::size_t n = 0;
    for (std::size_t j = 0; j < m.size(); ++j)
      if (m[j] != 0) {
        seen[j] = 1;
        ++n;
      }
    if (n > best_n) {
      best_n = n;
      best = std::move(m);
    }
  }
  return best;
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
      const auto comp = largest_component(g);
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
                                 ".###.#####.",  //
                                 ".#...#...#.",  //
                                 ".#...#...#.",  //
                                 ".#####...#.",  //
                                 ".....##.##.",  //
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
