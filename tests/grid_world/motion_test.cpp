// SPDX-License-Identifier: MIT
/// \file The complete motion layer: LaCAM* and the default solver on small hard instances
/// (corridors with pockets, swaps in dead ends, rotations), proofs that no solution exists,
/// a brute-force cross-check of solvability and optimal cost on tiny instances, slow agents,
/// forbidden cells, seeded random maps, and MovingAI scenario files. Every solution goes
/// through the independent path checker.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "grid_world/path_checker.hpp"
#include "support/skip.hpp"
#include "tandem_grid/grid.hpp"
#include "tandem_grid/mapf.hpp"
#include "tandem_grid/scen.hpp"

namespace motion_test {

using namespace tandem::grid;
namespace tt = tandem::testing;

namespace {

/// The independent checker's verdict ("" when the paths obey the rules).
std::string independent_check(const Grid& g, const MapfProblem& p, const MapfResult& r) {
  std::vector<std::vector<tt::XY>> paths;
  for (const auto& path : r.paths) {
    paths.emplace_back();
    for (Cell c : path) paths.back().push_back({c.x, c.y});
  }
  std::vector<tt::XY> s, e;
  for (Cell c : p.starts) s.push_back({c.x, c.y});
  for (Cell c : p.goals) e.push_back({c.x, c.y});
  return tt::check_paths(
      g.width(), g.height(),
      [&](int x, int y) {
        return !g.free(Cell{x, y});
      },
      [&](int x, int y) {
        return !p.forbidden.empty() && p.forbidden[g.index(Cell{x, y})] != 0;
      },
      paths, s, e);
}

MapfProblem problem(std::vector<Cell> starts, std::vector<Cell> goals) {
  MapfProblem p;
  p.starts = std::move(starts);
  p.goals = std::move(goals);
  return p;
}

MapfOptions budget(int ms) {
  MapfOptions o;
  o.time_budget = std::chrono::milliseconds(ms);
  return o;
}

/// `k` agents with seeded random distinct starts and distinct goals in g's largest free
/// component (the same seed: the first k of the same pairs).
MapfProblem random_pairs(const Grid& g, std::size_t k, std::uint64_t seed) {
  const std::vector<std::uint8_t> comp = largest_free_component(g);
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < comp.size(); ++i)
    if (comp[i] != 0) cells.push_back(i);
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> a = cells, b = cells;
  std::shuffle(a.begin(), a.end(), rng);
  std::shuffle(b.begin(), b.end(), rng);
  MapfProblem p;
  for (std::size_t i = 0; i < k && i < cells.size(); ++i) {
    p.starts.push_back(g.cell(a[i]));
    p.goals.push_back(g.cell(b[i]));
  }
  return p;
}

/// Exhaustive search over joint states, written from the rules alone: the optimal sum of
/// costs, or -1 when no solution exists. A state is every agent's cell and whether it has
/// stopped at its goal for good (free, at any time); a step costs one per agent not
/// stopped. Dijkstra over those states; tiny instances only.
int brute_force_soc(const Grid& g, const MapfProblem& p) {
  const std::size_t n = p.starts.size();
  using State = std::vector<int>;  // cells, then stopped flags
  auto moves_of = [&](int c) {
    std::vector<int> out{c};
    const Cell a = g.cell(static_cast<std::size_t>(c));
    for (Cell b : {Cell{a.x + 1, a.y}, Cell{a.x - 1, a.y}, Cell{a.x, a.y + 1}, Cell{a.x, a.y - 1}})
      if (g.free(b)) out.push_back(static_cast<int>(g.index(b)));
    return out;
  };
  State start;
  for (Cell c : p.starts) start.push_back(static_cast<int>(g.index(c)));
  for (std::size_t i = 0; i < n; ++i) start.push_back(0);
  std::map<State, int> best{{start, 0}};
  using Item = std::pair<int, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.push({0, start});
  while (!open.empty()) {
    auto [d, s] = open.top();
    open.pop();
    if (best[s] != d) continue;
    bool done = true;
    for (std::size_t i = 0; i < n; ++i) done = done && s[n + i] == 1;
    if (done) return d;
    auto relax = [&](const State& u, int du) {
      auto it = best.find(u);
      if (it == best.end() || du < it->second) {
        best[u] = du;
        open.push({du, u});
      }
    };
    // Stopping at the goal is free (the cost is paid by the steps before it) ...
    for (std::size_t i = 0; i < n; ++i)
      if (s[n + i] == 0 && s[i] == static_cast<int>(g.index(p.goals[i]))) {
        State u = s;
        u[n + i] = 1;
        relax(u, d);
      }
    // ... and every step costs one per agent not stopped; stopped agents stay.
    int cost = 0;
    for (std::size_t i = 0; i < n; ++i) cost += s[n + i] == 1 ? 0 : 1;
    std::vector<std::vector<int>> options(n);
    for (std::size_t i = 0; i < n; ++i)
      options[i] = s[n + i] == 1 ? std::vector<int>{s[i]} : moves_of(s[i]);
    std::vector<std::size_t> pick(n, 0);
    while (true) {
      State t = s;
      bool ok = true;
      for (std::size_t i = 0; i < n && ok; ++i) {
        t[i] = options[i][pick[i]];
        for (std::size_t j = 0; j < i && ok; ++j)
          ok = t[i] != t[j] && !(t[i] == s[j] && t[j] == s[i]);
      }
      if (ok) relax(t, d + cost);
      std::size_t k = 0;
      while (k < n && ++pick[k] == options[k].size()) pick[k++] = 0;
      if (k == n) break;
    }
  }
  return -1;
}

}  // namespace

TEST_CASE("Motion: a corridor with a pocket in the middle, where PP fails in every order",
          "[grid_world][motion][lacam]") {
  // Two agents swap the ends of a corridor; one must wait in the pocket while the other
  // passes. Whichever goes first in PP takes the straight path and leaves the other no way.
  const Grid g = grid_from_rows({"@@@.@@@", "......."});
  const MapfProblem p = problem({Cell{0, 1}, Cell{6, 1}}, {Cell{6, 1}, Cell{0, 1}});
  const MapfResult pp = solve_prioritized(g, p, budget(200));
  CHECK(pp.status == MapfStatus::budget_exhausted);
  const int optimum = brute_force_soc(g, p);
  REQUIRE(optimum > 0);
  for (auto solve : {&solve_lacam, &solve_mapf}) {
    const MapfResult r = solve(g, p, budget(10000));
    INFO(r.message);
    REQUIRE(r);
    CHECK(independent_check(g, p, r) == "");
    CHECK_FALSE(validate_solution(g, p, r.paths).has_value());
    CHECK(r.sum_of_costs >= static_cast<std::size_t>(optimum));
    CHECK(r.solver == "lacam");
  }
  // Anytime, the tiny space is exhausted and the optimum of the sum of losses is reached; on
  // this instance it is the optimal sum of costs.
  MapfOptions o = budget(10000);
  o.anytime = true;
  const MapfResult best = solve_lacam(g, p, o);
  REQUIRE(best);
  CHECK(best.sum_of_costs == static_cast<std::size_t>(optimum));
  CHECK(best.first_sum_of_costs >= best.sum_of_costs);
}

TEST_CASE("Motion: swaps in a dead end, rotations, and agents at their goals in the way",
          "[grid_world][motion][lacam]") {
  struct Case {
    const char* name;
    std::vector<std::string> rows;
    std::vector<Cell> starts, goals;
  };
  const std::vector<Case> cases = {
      // Two agents swap inside a dead end with one side cell at its mouth.
      {"dead-end swap", {"@.@@@", "....."}, {Cell{3, 1}, Cell{4, 1}}, {Cell{4, 1}, Cell{3, 1}}},
      // Four agents in a 2x2 block turn one cell clockwise: only a rotation does it in one step.
      {"rotation",
       {"..", ".."},
       {Cell{0, 0}, Cell{1, 0}, Cell{1, 1}, Cell{0, 1}},
       {Cell{1, 0}, Cell{1, 1}, Cell{0, 1}, Cell{0, 0}}},
      // Three agents on a ring of 8 cells with a tail: each goes to the next agent's place.
      {"ring",
       {"...", ".@.", "...", "@.@"},
       {Cell{0, 0}, Cell{2, 0}, Cell{2, 2}},
       {Cell{2, 0}, Cell{2, 2}, Cell{0, 0}}},
      // b rests at its goal in a corridor with a pocket; a must get past it.
      {"resting agent", {"@@@.@@", "......"}, {Cell{0, 1}, Cell{2, 1}}, {Cell{5, 1}, Cell{2, 1}}},
      // A crowded room: nine agents on a 3x4 grid reverse their order.
      {"crowd",
       {"....", "....", "...."},
       {Cell{0, 0}, Cell{1, 0}, Cell{2, 0}, Cell{3, 0}, Cell{0, 1}, Cell{1, 1}, Cell{2, 1},
        Cell{3, 1}, Cell{0, 2}},
       {Cell{3, 2}, Cell{2, 2}, Cell{1, 2}, Cell{0, 2}, Cell{3, 1}, Cell{2, 1}, Cell{1, 1},
        Cell{0, 1}, Cell{3, 0}}},
  };
  for (const Case& c : cases) {
    const Grid g = grid_from_rows(c.rows);
    const MapfProblem p = problem(c.starts, c.goals);
    for (auto solve : {&solve_lacam, &solve_mapf}) {
      const MapfResult r = solve(g, p, budget(20000));
      INFO(c.name << ": " << r.message);
      REQUIRE(r);
      CHECK(independent_check(g, p, r) == "");
      CHECK(r.sum_of_costs >= r.lower_bound);
    }
  }
  // The rotation takes one step for everyone.
  const Grid square = grid_from_rows({"..", ".."});
  const MapfProblem turn = problem({Cell{0, 0}, Cell{1, 0}, Cell{1, 1}, Cell{0, 1}},
                                   {Cell{1, 0}, Cell{1, 1}, Cell{0, 1}, Cell{0, 0}});
  const MapfResult r = solve_lacam(square, turn, budget(10000));
  REQUIRE(r);
  CHECK(r.makespan == 1);
  CHECK(r.sum_of_costs == 4);
}

TEST_CASE("Motion: instances with no solution are proved so, with a clear message",
          "[grid_world][motion][lacam][unsolvable]") {
  struct Case {
    const char* name;
    std::vector<std::string> rows;
    std::vector<Cell> starts, goals;
  };
  const std::vector<Case> cases = {
      {"swap on two cells", {".."}, {Cell{0, 0}, Cell{1, 0}}, {Cell{1, 0}, Cell{0, 0}}},
      {"swap in a corridor", {"......"}, {Cell{0, 0}, Cell{5, 0}}, {Cell{5, 0}, Cell{0, 0}}},
      // A person rests at its goal in the middle of a corridor; the robot must pass.
      {"resting in a corridor",
       {"@@@@@@", "......"},
       {Cell{0, 1}, Cell{3, 1}},
       {Cell{5, 1}, Cell{3, 1}}},
      // Three agents on the leaves of a star must trade places: with one free cell, no move
      // ever changes their order.
      {"star",
       {"@.@", "...", "@@@"},
       {Cell{1, 0}, Cell{0, 1}, Cell{2, 1}},
       {Cell{0, 1}, Cell{2, 1}, Cell{1, 0}}},
  };
  for (const Case& c : cases) {
    const Grid g = grid_from_rows(c.rows);
    const MapfProblem p = problem(c.starts, c.goals);
    REQUIRE_FALSE(check_problem(g, p).has_value());  // every goal is reachable alone
    CHECK(brute_force_soc(g, p) == -1);
    // EECBS and CBS too: by the pair search, and the star by LaCAM's exhaustive search
    // over its 64 configurations, before their own search (which has no end here).
    for (auto solve : {&solve_lacam, &solve_mapf, &solve_eecbs, &solve_cbs}) {
      const MapfResult r = solve(g, p, budget(30000));
      INFO(c.name << ": " << r.solver << ": " << r.message);
      CHECK(r.status == MapfStatus::unsolvable);
      CHECK(r.paths.empty());
      CHECK_THAT(r.message, Catch::Contains("no solution exists"));
      // The default solver names the pair when two agents alone show it (not the star,
      // where every pair alone can pass).
      if (solve == &solve_mapf && std::string(c.name) != "star") CHECK(r.blocked.size() >= 1);
    }
  }
}

TEST_CASE("Motion: a person resting in a corridor the robot may not leave: who blocks whom",
          "[grid_world][motion][unsolvable][blocking]") {
  // Row 0 is a corridor; a room hangs below its right end. The robot (agent 0) may not enter
  // the room; the person (agent 1, half speed) rests at [3, 0], between the robot and its
  // goal [6, 0]; eight more agents cross the room. No order of moves gets the robot past.
  std::vector<std::string> rows = {"..........", "@@@@@@@@@."};
  for (int y = 0; y < 8; ++y) rows.push_back("@@@@......");
  const Grid g = grid_from_rows(rows);
  MapfProblem p = problem({Cell{0, 0}, Cell{3, 0}}, {Cell{6, 0}, Cell{3, 0}});
  std::mt19937_64 rng(7);
  std::vector<std::size_t> room;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.free(i) && g.cell(i).y >= 2) room.push_back(i);
  std::vector<std::size_t> a = room, b = room;
  std::shuffle(a.begin(), a.end(), rng);
  std::shuffle(b.begin(), b.end(), rng);
  for (std::size_t k = 0; k < 8; ++k) {
    p.starts.push_back(g.cell(a[k]));
    p.goals.push_back(g.cell(b[k]));
  }
  p.agent_forbidden.assign(p.starts.size(), {});
  p.agent_forbidden[0].assign(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.cell(i).y >= 1) p.agent_forbidden[0][i] = 1;
  p.speeds.assign(p.starts.size(), 1.0);
  p.speeds[1] = 0.5;
  REQUIRE_FALSE(check_problem(g, p).has_value());
  const MapfResult r = solve_mapf(g, p, budget(10000));
  INFO(r.message);
  CHECK(r.status == MapfStatus::unsolvable);
  REQUIRE(r.blocked.size() == 1);
  const Blocking& who = r.blocked.front();
  CHECK(((who.agent == 0 && who.blocker == 1) || (who.agent == 1 && who.blocker == 0)));
  CHECK_THAT(r.message, Catch::Contains("agent 0") && Catch::Contains("agent 1"));
  CHECK(r.solver == "pair search");  // ten agents: LaCAM alone would not exhaust the space
  // Without the person in the way (it rests in the room instead), it solves.
  MapfProblem q = p;
  q.starts[1] = Cell{5, 9};
  q.goals[1] = Cell{5, 9};
  for (std::size_t k = 2; k < q.starts.size(); ++k)
    if (q.starts[k] == q.starts[1] || q.goals[k] == q.goals[1])
      q.starts[k] = q.goals[k] = Cell{9, 1};
  if (!check_problem(g, q)) {
    const MapfResult s = solve_mapf(g, q, budget(10000));
    INFO(s.message);
    CHECK(s.status == MapfStatus::solved);
  }
}

TEST_CASE("Motion: LaCAM agrees with a brute-force search on seeded tiny instances",
          "[grid_world][motion][lacam][brute]") {
  std::size_t solvable = 0;
  std::size_t unsolvable = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    const int w = 2 + static_cast<int>(rng() % 3);
    const int h = 1 + static_cast<int>(rng() % 3);
    const Grid g = random_grid(w, h, 0.25, seed);
    std::vector<std::size_t> free_cells;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g.free(i)) free_cells.push_back(i);
    if (free_cells.size() < 2) continue;
    const std::size_t k = std::min<std::size_t>(1 + rng() % 3, free_cells.size() - 1);
    std::vector<std::size_t> a = free_cells, b = free_cells;
    std::shuffle(a.begin(), a.end(), rng);
    std::shuffle(b.begin(), b.end(), rng);
    MapfProblem p;
    for (std::size_t i = 0; i < k; ++i) {
      p.starts.push_back(g.cell(a[i]));
      p.goals.push_back(g.cell(b[i]));
    }
    if (check_problem(g, p)) continue;  // a goal unreachable alone
    const int optimum = brute_force_soc(g, p);
    MapfOptions o = budget(20000);
    o.anytime = true;
    const MapfResult r = solve_lacam(g, p, o);
    INFO("seed " << seed << ": " << r.message);
    if (optimum < 0) {
      ++unsolvable;
      CHECK(r.status == MapfStatus::unsolvable);
    } else {
      ++solvable;
      REQUIRE(r);
      CHECK(independent_check(g, p, r) == "");
      CHECK(r.sum_of_costs >= static_cast<std::size_t>(optimum));
      const MapfResult c = solve_cbs(g, p, budget(20000));
      REQUIRE(c);
      CHECK(c.sum_of_costs == static_cast<std::size_t>(optimum));
    }
  }
  CHECK(solvable >= 20);
  CHECK(unsolvable >= 3);
}

TEST_CASE("Motion: slow agents and forbidden cells hold under LaCAM", "[grid_world][motion]") {
  // A slow agent (half speed) and a fast one swap the ends of a corridor with a pocket.
  const Grid g = grid_from_rows({"@@@.@@@", "......."});
  MapfProblem p = problem({Cell{0, 1}, Cell{6, 1}}, {Cell{6, 1}, Cell{0, 1}});
  p.speeds = {0.5, 1.0};
  for (std::size_t offset : {std::size_t{0}, std::size_t{1}}) {
    p.time_offset = offset;
    const MapfResult r = solve_lacam(g, p, budget(10000));
    INFO(r.message);
    REQUIRE(r);
    CHECK_FALSE(validate_solution(g, p, r.paths).has_value());
  }
  // Slow or not, a swap on a line has no solution.
  const Grid line = grid_from_rows({"...."});
  MapfProblem q = problem({Cell{0, 0}, Cell{3, 0}}, {Cell{3, 0}, Cell{0, 0}});
  q.speeds = {0.5, 1.0 / 3.0};
  CHECK(solve_lacam(line, q, budget(10000)).status == MapfStatus::unsolvable);
  // Forbidden cells are never entered; the pocket closed makes the corridor unsolvable.
  MapfProblem f = problem({Cell{0, 1}, Cell{6, 1}}, {Cell{6, 1}, Cell{0, 1}});
  f.forbidden.assign(g.size(), 0);
  f.forbidden[g.index(Cell{3, 0})] = 1;
  CHECK(solve_lacam(g, f, budget(10000)).status == MapfStatus::unsolvable);
  // Per agent: only the first may use the pocket; it solves.
  f.forbidden.clear();
  f.agent_forbidden = {{}, std::vector<std::uint8_t>(g.size(), 0)};
  f.agent_forbidden[1][g.index(Cell{3, 0})] = 1;
  const MapfResult r = solve_mapf(g, f, budget(10000));
  REQUIRE(r);
  CHECK_FALSE(validate_solution(g, f, r.paths).has_value());
  for (const Path& path : r.paths)
    if (path.front() == Cell{6, 1})
      CHECK(std::find(path.begin(), path.end(), Cell{3, 0}) == path.end());
}

TEST_CASE("Motion: the default solver on seeded random maps and crowds",
          "[grid_world][motion][default]") {
  struct Kind {
    const char* name;
    Grid grid;
    std::size_t agents;
  };
  std::vector<Kind> kinds;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    kinds.push_back({"random crowd", random_grid(20, 20, 0.1, seed), 150});
    kinds.push_back({"rooms", rooms_with_doors(33, 33, 7, seed), 120});
    kinds.push_back({"corridors", narrow_corridors(30, 30, seed), 60});
  }
  std::uint64_t seed = 500;
  for (const Kind& k : kinds) {
    std::mt19937_64 rng(++seed);
    const std::vector<std::uint8_t> comp = largest_free_component(k.grid);
    std::vector<std::size_t> cells;
    for (std::size_t i = 0; i < comp.size(); ++i)
      if (comp[i] != 0) cells.push_back(i);
    REQUIRE(cells.size() > k.agents);
    std::vector<std::size_t> a = cells, b = cells;
    std::shuffle(a.begin(), a.end(), rng);
    std::shuffle(b.begin(), b.end(), rng);
    MapfProblem p;
    for (std::size_t i = 0; i < k.agents; ++i) {
      p.starts.push_back(k.grid.cell(a[i]));
      p.goals.push_back(k.grid.cell(b[i]));
    }
    for (auto solve : {&solve_mapf, &solve_lacam}) {
      const MapfResult r = solve(k.grid, p, budget(30000));
      INFO(k.name << " seed " << seed << ": " << r.message);
      REQUIRE(r);
      CHECK(independent_check(k.grid, p, r) == "");
      CHECK(r.sum_of_costs >= r.lower_bound);
      CHECK(r.sum_of_costs == sum_of_costs(r.paths));
    }
  }
}

TEST_CASE("Motion: solvers by name", "[grid_world][motion]") {
  for (std::string_view name : solver_names()) CHECK(find_solver(name).has_value());
  CHECK(solver_names().front() == "default");
  CHECK_FALSE(find_solver("astar").has_value());
  // Bad instances are reported alike by every solver, before any search.
  const Grid g = grid_from_rows({"..@..", "..@.."});
  const MapfProblem p = problem({Cell{0, 0}}, {Cell{4, 0}});
  for (std::string_view name : solver_names()) {
    const MapfResult r = (*find_solver(name))(g, p, budget(1000));
    INFO(name);
    CHECK(r.status == MapfStatus::unreachable);
    CHECK_THAT(r.message, Catch::Contains("agent 0"));
  }
}

TEST_CASE("Grid: the largest free component", "[grid_world][grid]") {
  const Grid g = grid_from_rows({"..@.@.", "..@.@.", "@@@@@@", "......"});
  const auto m = largest_free_component(g);
  CHECK(m[g.index(Cell{0, 3})] == 1);  // the bottom row: 6 cells
  CHECK(m[g.index(Cell{3, 0})] == 0);
  CHECK(std::count(m.begin(), m.end(), 1) == 6);
  const Grid walls = grid_from_rows({"@@", "@@"});
  const auto none = largest_free_component(walls);
  CHECK(std::count(none.begin(), none.end(), 1) == 0);
}

TEST_CASE("Scen: MovingAI scenario files and their errors", "[grid_world][scen]") {
  const std::string text =
      "version 1\n0\tm.map\t4\t2\t0\t0\t3\t1\t4.0\n1\tm.map\t4\t2\t3\t0\t0\t1\t4\n\n";
  const auto e = parse_movingai_scen(text, "t.scen");
  REQUIRE(e.size() == 2);
  CHECK(e[0].start == Cell{0, 0});
  CHECK(e[0].goal == Cell{3, 1});
  CHECK(e[1].bucket == 1);
  const Grid g = grid_from_rows({"....", "...."});
  const MapfProblem p = scen_problem(g, e, 2, "t.scen");
  CHECK(p.starts.size() == 2);
  CHECK_THROWS_WITH(scen_problem(g, e, 3, "t.scen"), Catch::Contains("3 agents asked"));
  CHECK_THROWS_WITH(parse_movingai_scen("0 m 4 2 0 0 3 1 4\n", "t.scen"),
                    Catch::Contains("t.scen:1") && Catch::Contains("version 1"));
  CHECK_THROWS_WITH(parse_movingai_scen("version 2\n", "t.scen"), Catch::Contains("version '2'"));
  CHECK_THROWS_WITH(parse_movingai_scen("version 1\n0 m 4 2 0 x 3 1 4\n", "t.scen"),
                    Catch::Contains("t.scen:2") && Catch::Contains("start y"));
  CHECK_THROWS_WITH(parse_movingai_scen("version 1\n0 m 4 2 0 0 3 1\n", "t.scen"),
                    Catch::Contains("optimal length"));
  CHECK_THROWS_WITH(parse_movingai_scen("version 1\n0 m 4 2 0 0 3 1 4 9\n", "t.scen"),
                    Catch::Contains("unexpected '9'"));
  CHECK_THROWS_WITH(parse_movingai_scen("", "t.scen"), Catch::Contains("empty scenario"));
  const auto wrong = parse_movingai_scen("version 1\n0 m 5 2 0 0 3 1 4\n", "t.scen");
  CHECK_THROWS_WITH(scen_problem(g, wrong, 1, "t.scen"), Catch::Contains("5x2 map"));
  const auto off = parse_movingai_scen("version 1\n0 m 4 2 0 0 4 1 4\n", "t.scen");
  CHECK_THROWS_WITH(scen_problem(g, off, 1, "t.scen"), Catch::Contains("off the map"));
  const Grid walled = grid_from_rows({"..@.", "...."});
  const auto wall = parse_movingai_scen("version 1\n0 m 4 2 0 0 2 0 4\n", "t.scen");
  CHECK_THROWS_WITH(scen_problem(walled, wall, 1, "t.scen"),
                    Catch::Contains("pair 1: goal [2, 0] is an obstacle"));
  const auto negative = parse_movingai_scen("version 1\n0 m 4 2 -1 0 3 1 4\n", "t.scen");
  CHECK_THROWS_WITH(scen_problem(g, negative, 1, "t.scen"),
                    Catch::Contains("start [-1, 0] is off the map"));
  CHECK_THROWS_WITH(parse_movingai_scen("version 1\n0 m 4 2 99999999999 0 3 1 4\n", "t.scen"),
                    Catch::Contains("t.scen:2") && Catch::Contains("start x"));
  CHECK_THROWS_WITH(parse_movingai_scen("version 1\n0 m 0 2 0 0 3 1 4\n", "t.scen"),
                    Catch::Contains("map size must be positive"));
  // Windows line ends and blank lines read like Unix ones.
  const auto crlf =
      parse_movingai_scen("version 1\r\n\r\n0\tm.map\t4\t2\t1\t0\t3\t1\t4\r\n", "t.scen");
  REQUIRE(crlf.size() == 1);
  CHECK(crlf[0].start == Cell{1, 0});
  CHECK(crlf[0].optimal == 4.0);
  CHECK_THROWS_AS(load_movingai_scen("/nonexistent/x.scen"), ScenError);
  CHECK_THROWS_WITH(load_movingai_scen("/"), Catch::Contains("directory"));
}

TEST_CASE("Scen: the shared scenario files read, and their pairs lie on their maps",
          "[grid_world][scen][data]") {
  const std::filesystem::path dir = std::filesystem::path(TANDEM_SHARED_DATA) / "maps";
  if (!std::filesystem::exists(dir)) TANDEM_SKIP("no shared maps at " + dir.string());
  for (const char* name :
       {"random-32-32-10", "room-64-64-8", "warehouse-10-20-10-2-1", "den312d"}) {
    const Grid m = load_movingai_map(dir / (std::string(name) + ".map"));
    const auto pairs = load_movingai_scen(dir / (std::string(name) + "-random-1.scen"));
    INFO(name);
    CHECK(pairs.size() >= 300);
    const MapfProblem all = scen_problem(m, pairs, 300);
    CHECK_FALSE(check_problem(m, all).has_value());
  }
}

TEST_CASE("Motion: PP's first try is bounded by expanded states, not by the clock",
          "[grid_world][mapf]") {
  // A far deadline: the budget of states alone ends the try, the same way every time.
  const Grid g = grid_from_rows({"..........", "..........", "..........", "..........",
                                 "..........", "..........", "..........", ".........."});
  const MapfProblem p = problem({Cell{0, 0}, Cell{9, 0}, Cell{0, 7}, Cell{9, 7}},
                                {Cell{9, 7}, Cell{0, 7}, Cell{9, 0}, Cell{0, 0}});
  const detail::Instance inst(g, p);
  REQUIRE(inst.ok());
  const MapfOptions o = budget(60000);
  const auto began = detail::Clock::now();
  const auto far = began + std::chrono::seconds(60);
  // 10 states cannot route an agent 16 moves from its goal: the try ends by the budget.
  const MapfResult cut = detail::prioritized(inst, o, began, far, 3, nullptr, 10);
  CHECK(cut.status == MapfStatus::budget_exhausted);
  CHECK(cut.iterations == 1);
  CHECK(detail::elapsed_ms(began) < 30000.0);
  const MapfResult a = detail::prioritized(inst, o, began, far, 3, nullptr, detail::pp_leash(inst));
  const MapfResult b = detail::prioritized(inst, o, began, far, 3, nullptr, detail::pp_leash(inst));
  REQUIRE(a);
  CHECK(independent_check(g, p, a) == "");
  CHECK(a.paths == b.paths);
  CHECK(a.iterations == b.iterations);
  CHECK(detail::pp_leash(inst) >= 50'000);
  CHECK(detail::pp_leash(inst) <= 200'000);
}

TEST_CASE("Motion: PIBT's cell owners, as a table and as a hash over the touched cells",
          "[grid_world][mapf]") {
  for (std::size_t limit : {std::size_t{1000}, std::size_t{0}}) {
    detail::CellOwners owners(1000, 2, limit);
    CHECK(owners.dense() == (limit != 0));
    for (std::uint32_t c = 0; c < 300; ++c) CHECK(owners[c * 3] == detail::none);
    for (std::uint32_t c = 0; c < 300; ++c) owners[c * 3] = c;  // grows past 16 per agent
    for (std::uint32_t c = 0; c < 300; ++c) CHECK(owners[c * 3] == c);
    CHECK(owners[1] == detail::none);
    for (std::uint32_t c = 0; c < 300; ++c) owners[c * 3] = detail::none;
    owners.clear_sparse();
    for (std::uint32_t c = 0; c < 300; ++c) CHECK(owners[c * 3] == detail::none);
  }
}

TEST_CASE("Motion: scattered paths meet less than shortest paths, within the margin",
          "[grid_world][mapf]") {
  const Grid g = random_grid(16, 16, 0.1, 7);
  const MapfProblem q = random_pairs(g, 60, 11);
  const detail::Instance inst(g, q);
  REQUIRE(inst.ok());
  const auto far = detail::Clock::now() + std::chrono::seconds(60);
  // Meetings: two paths at one cell at one step (a path moves every step, then rests).
  auto meetings = [&](const std::vector<std::vector<std::uint32_t>>& paths) {
    std::map<std::pair<std::size_t, std::uint32_t>, std::size_t> at;
    for (const auto& p : paths)
      for (std::size_t t = 0; t < 40; ++t) ++at[{t, p[std::min(t, p.size() - 1)]}];
    std::size_t m = 0;
    for (const auto& [key, count] : at) m += count - 1;
    return m;
  };
  const auto shortest = detail::scatter_paths(inst, 2, 0, 1'000'000, far);
  const auto scattered = detail::scatter_paths(inst, 2, 4, 1'000'000, far);
  REQUIRE(scattered.size() == 60);
  for (const auto* set : {&shortest, &scattered})
    for (std::size_t i = 0; i < set->size(); ++i) {
      const auto& path = (*set)[i];
      INFO("agent " << i);
      REQUIRE(!path.empty());
      CHECK(path.front() == inst.start(i));
      CHECK(path.back() == inst.goal(i));
      const auto d = static_cast<std::size_t>(inst.dist(i, inst.start(i)));
      CHECK(path.size() - 1 <= d + (set == &shortest ? 0 : 4));
      CHECK(path.size() - 1 >= d);
      CHECK(std::set<std::uint32_t>(path.begin(), path.end()).size() == path.size());  // no loops
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const Cell from = g.cell(path[k]);
        const Cell to = g.cell(path[k + 1]);
        CHECK(std::abs(from.x - to.x) + std::abs(from.y - to.y) == 1);
        CHECK(g.free(to));
      }
    }
  CHECK(meetings(scattered) < meetings(shortest));
  CHECK(detail::scatter_paths(inst, 2, 4, 1'000'000, far) == scattered);  // deterministic
  // Guided PIBT still gives only valid solutions: 120 agents on the same map, by LaCAM.
  const MapfProblem crowd = random_pairs(g, 120, 11);
  const MapfResult r = solve_lacam(g, crowd, budget(30000));
  REQUIRE(r);
  CHECK(independent_check(g, crowd, r) == "");
}

TEST_CASE("Motion: SIPP's cost bound, and LNS under it keeps every state a solution",
          "[grid_world][mapf]") {
  const Grid g = grid_from_rows({"......", ".@@@@.", "......"});
  const MapfProblem p = problem({Cell{0, 0}}, {Cell{5, 0}});
  const detail::Instance inst(g, p);
  REQUIRE(inst.ok());
  detail::ReservationTable table(g.size());
  detail::Sipp sipp(inst);
  std::vector<std::uint32_t> out;
  const auto far = detail::Clock::now() + std::chrono::seconds(60);
  CHECK(sipp.plan(0, table, 1000, far, out, 4) == detail::SearchEnd::exhausted);
  CHECK(out.empty());
  REQUIRE(sipp.plan(0, table, 1000, far, out, 5) == detail::SearchEnd::found);
  CHECK(out.size() == 6);
  // Someone parked on the upper lane: the path round the lower one costs 9, not 5.
  table.reserve(1, std::vector<std::uint32_t>{static_cast<std::uint32_t>(g.index(Cell{2, 0}))});
  CHECK(sipp.plan(0, table, 1000, far, out, 8) == detail::SearchEnd::exhausted);
  REQUIRE(sipp.plan(0, table, 1000, far, out, 9) == detail::SearchEnd::found);
  CHECK(out.size() == 10);
  // Someone passing through the goal at step 12: no path ends before step 13, and the
  // search says so within the bound at once (f counts the wait for the goal's last
  // interval), and finds the path that waits when the bound allows it.
  {
    detail::ReservationTable late(g.size());
    // Waits in the lower right corner, steps up through the goal at step 12 and back.
    const auto corner = static_cast<std::uint32_t>(g.index(Cell{5, 2}));
    const auto beside = static_cast<std::uint32_t>(g.index(Cell{5, 1}));
    const auto goal = static_cast<std::uint32_t>(g.index(Cell{5, 0}));
    std::vector<std::uint32_t> pass(11, corner);
    for (std::uint32_t c : {beside, goal, beside, corner}) pass.push_back(c);
    late.reserve(1, pass);
    detail::Sipp fresh(inst);
    CHECK(fresh.plan(0, late, 1'000'000, far, out, 12) == detail::SearchEnd::exhausted);
    REQUIRE(fresh.plan(0, late, 1'000'000, far, out, 40) == detail::SearchEnd::found);
    CHECK(out.size() == 14);
    CHECK(out.back() == goal);
  }
  // LNS from LaCAM's first solution of a crowd: the cost never rises, the result is valid.
  const Grid crowd = random_grid(20, 20, 0.1, 3);
  const MapfProblem q = random_pairs(crowd, 150, 5);
  const MapfResult first = solve_lacam(crowd, q, budget(30000));
  REQUIRE(first);
  const detail::Instance ci(crowd, q);
  std::vector<std::vector<std::uint32_t>> paths(ci.agents());
  for (std::size_t i = 0; i < ci.agents(); ++i)
    for (Cell c : first.paths[i]) paths[i].push_back(static_cast<std::uint32_t>(crowd.index(c)));
  detail::Lns lns(ci, paths, 1);
  lns.run(detail::Clock::now() + std::chrono::milliseconds(300));
  CHECK(lns.sum_of_costs() <= first.sum_of_costs);
  CHECK(lns.iterations() > 0);
  MapfResult improved = first;
  detail::finish(crowd, lns.paths(), improved);
  CHECK(independent_check(crowd, q, improved) == "");
  CHECK(improved.sum_of_costs == lns.sum_of_costs());
}

}  // namespace motion_test
