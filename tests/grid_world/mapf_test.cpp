// SPDX-License-Identifier: MIT
/// \file Grid maps, distance fields and the motion layer (prioritized planning, CBS).

#include "tandem_grid/mapf.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "grid_world/path_checker.hpp"
#include "support/skip.hpp"
#include "tandem_grid/distance.hpp"
#include "tandem_grid/grid.hpp"
#include "tandem_grid/scen.hpp"

namespace mapf_test {

using namespace tandem::grid;
namespace tt = tandem::testing;

namespace {

/// Independent BFS distance (a plain deque over (x, y)), for cross-checking.
int bfs_distance(const Grid& g, Cell from, Cell to, const std::vector<std::uint8_t>& forbidden) {
  std::vector<int> d(g.size(), -1);
  std::deque<Cell> q{from};
  d[g.index(from)] = 0;
  while (!q.empty()) {
    Cell c = q.front();
    q.pop_front();
    if (c == to) return d[g.index(c)];
    const Cell next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (Cell n : next) {
      if (!g.free(n) || d[g.index(n)] >= 0) continue;
      if (!forbidden.empty() && forbidden[g.index(n)] != 0) continue;
      d[g.index(n)] = d[g.index(c)] + 1;
      q.push_back(n);
    }
  }
  return -1;
}

/// k distinct random free starts and goals, each goal reachable from its start.
MapfProblem random_problem(const Grid& g, std::size_t k, std::uint64_t seed,
                           std::vector<std::uint8_t> forbidden = {}) {
  std::mt19937_64 rng(seed);
  MapfProblem p;
  p.forbidden = std::move(forbidden);
  std::vector<std::uint8_t> used_s(g.size(), 0);
  std::vector<std::uint8_t> used_g(g.size(), 0);
  auto ok = [&](std::size_t i) {
    return g.free(i) && (p.forbidden.empty() || p.forbidden[i] == 0);
  };
  for (int tries = 0; p.starts.size() < k && tries < 100000; ++tries) {
    const std::size_t s = rng() % g.size();
    const std::size_t t = rng() % g.size();
    if (!ok(s) || !ok(t) || used_s[s] != 0 || used_g[t] != 0) continue;
    if (bfs_distance(g, g.cell(s), g.cell(t), p.forbidden) < 0) continue;
    used_s[s] = used_g[t] = 1;
    p.starts.push_back(g.cell(s));
    p.goals.push_back(g.cell(t));
  }
  return p;
}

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

}  // namespace

TEST_CASE("Grid: rows, MovingAI text and their errors", "[grid_world][grid]") {
  const Grid g = grid_from_rows({"..@.", "G.T.", "...."});
  CHECK(g.width() == 4);
  CHECK(g.height() == 3);
  CHECK(g.free(Cell{0, 1}));  // G is free
  CHECK_FALSE(g.free(Cell{2, 0}));
  CHECK_FALSE(g.free(Cell{2, 1}));
  CHECK_FALSE(g.free(Cell{4, 0}));
  CHECK(g.free_count() == 10);
  const Grid m = parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n.@.\nWS.\n");
  CHECK(m.width() == 3);
  CHECK(m.height() == 2);
  CHECK(m.free_count() == 4);  // S (swamp) is passable, W (water) is not
  CHECK(m.free(Cell{1, 1}));
  CHECK_FALSE(m.free(Cell{0, 1}));
  CHECK_THROWS_WITH(parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n...\n", "x.map"),
                    Catch::Contains("x.map") && Catch::Contains("expected 2 rows"));
  CHECK_THROWS_WITH(parse_movingai_map("type octile\nheight 1\nwidth 3\nmap\n..\n", "x.map"),
                    Catch::Contains("x.map:5") && Catch::Contains("expected 3"));
  CHECK_THROWS_WITH(parse_movingai_map("height 1\nwidth 1\nmap\n.\n"),
                    Catch::Contains("type octile"));
  CHECK_THROWS_WITH(parse_movingai_map("type octile\nwidth 1\nmap\n.\n"),
                    Catch::Contains("height"));
  CHECK_THROWS_WITH(grid_from_rows({"...", ".."}), Catch::Contains("row 1"));
  CHECK_THROWS_AS(load_movingai_map("/nonexistent/x.map"), MapError);
}

TEST_CASE("Grid: MovingAI characters by the format's definition; others are errors",
          "[grid_world][grid][errors]") {
  // . G S passable; @ O T W obstacles.
  const Grid g = grid_from_rows({".GS", "@OT", "W.."});
  CHECK(g.free_count() == 5);
  for (const Cell c : {Cell{0, 0}, Cell{1, 0}, Cell{2, 0}, Cell{1, 2}, Cell{2, 2}})
    CHECK(g.free(c));
  for (const Cell c : {Cell{0, 1}, Cell{1, 1}, Cell{2, 1}, Cell{0, 2}}) CHECK_FALSE(g.free(c));
  // An unknown character names the line and the column of the file (1-based), and is shown
  // safely: an ESC byte is never printed raw.
  CHECK_THROWS_WITH(parse_movingai_map("type octile\nheight 2\nwidth 3\nmap\n...\n.#.\n", "x.map"),
                    Catch::Contains("x.map: line 6, column 2: unknown map character '#'") &&
                        Catch::Contains("passable: . G S"));
  try {
    parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n.\x1b\n", "e.map");
    FAIL("accepted");
  } catch (const MapError& e) {
    const std::string w = e.what();
    CHECK_THAT(w, Catch::Contains("line 5, column 2: unknown map character byte 0x1b"));
    CHECK(w.find('\x1b') == std::string::npos);
  }
  // Inline rows: row and column from 0.
  CHECK_THROWS_WITH(grid_from_rows({"...", "..x"}, "s.json: map"),
                    Catch::Contains("s.json: map: row 1, column 2: unknown map character 'x'"));
  // The header's limit is said, and the value given.
  CHECK_THROWS_WITH(parse_movingai_map("type octile\nheight 2\nwidth 200000\nmap\n", "x.map"),
                    Catch::Contains("x.map:3: 'width' must be a whole number from 1 to 100000") &&
                        Catch::Contains("not '200000'"));
  CHECK_THROWS_WITH(parse_movingai_map("type octile\nheight \x1b[2J\nwidth 2\nmap\n"),
                    Catch::Contains("not '\\x1b[2J'"));
  // A byte-order mark before the header is skipped.
  CHECK(parse_movingai_map("\xEF\xBB\xBFtype octile\nheight 1\nwidth 2\nmap\n.S\n").free_count() ==
        2);
}

TEST_CASE("Grid: a map file is read up to its limit; a directory says so",
          "[grid_world][grid][errors]") {
  CHECK(max_map_bytes == std::size_t{256} << 20);
  std::string text;
  CHECK_FALSE(read_bounded("/dev/zero", 1000, text));  // an endless stream stops at the limit
  CHECK(text.size() == 1001);
  CHECK_THAT(too_large_message("/dev/zero", std::size_t{256} << 20, "a map file"),
             Catch::Contains("is larger than 256 MiB, the limit for a map file") &&
                 Catch::Contains("does not end"));
  const auto file = std::filesystem::temp_directory_path() / "tandem_mapf_test_limit.map";
  std::ofstream(file) << "type octile\nheight 1\nwidth 1\nmap\n.\n";
  CHECK(read_bounded(file, 1000, text));
  CHECK(text.size() == 35);
  CHECK_FALSE(read_bounded(file, 10, text));
  CHECK_THAT(too_large_message(file, std::size_t{10}, "a map file"),
             Catch::Contains("larger than 10 bytes") && Catch::Contains("it holds 35 bytes"));
  CHECK(load_movingai_map(file).free_count() == 1);
  std::filesystem::remove(file);
  CHECK_THROWS_WITH(load_movingai_map(std::filesystem::temp_directory_path()),
                    Catch::Contains("is a directory, not a map file"));
}

TEST_CASE("Scen: errors quote the file escaped", "[grid_world][scen][errors]") {
  for (const char* text : {"\x1b]0;x\x07 1\n", "version 1\n0 m.map 4 4 0 0 1 1 2.0 \x1b[2J\n"}) {
    try {
      parse_movingai_scen(text, "x.scen");
      FAIL("accepted");
    } catch (const ScenError& e) {
      const std::string w = e.what();
      CHECK(w.find('\x1b') == std::string::npos);
      CHECK(w.find('\x07') == std::string::npos);
      CHECK_THAT(w, Catch::Contains("\\x1b"));
    }
  }
}

TEST_CASE("Grid: obstacles take a bit a cell", "[grid_world][grid]") {
  Grid g(1000, 1000);
  CHECK(g.memory_bytes() == 125000);  // 10^6 bits (a byte a cell took 10^6 bytes)
  CHECK(g.free_count() == 1000000);
  g.set_blocked({999, 999});
  g.set_blocked({63, 0});
  g.set_blocked({64, 0});
  CHECK(g.free_count() == 999997);
  CHECK_FALSE(g.free(Cell{64, 0}));
  CHECK(g.free(Cell{65, 0}));
  g.set_blocked({64, 0}, false);
  CHECK(g.free(Cell{64, 0}));
  const auto mask = g.blocked_mask();
  CHECK(mask.size() == g.size());
  CHECK(mask[g.index(Cell{63, 0})] == 1);
  CHECK(mask[g.index(Cell{64, 0})] == 0);
  CHECK(g.obstacles() == std::vector<Cell>{Cell{63, 0}, Cell{999, 999}});
  std::array<std::size_t, 4> nb{};
  CHECK(g.neighbors(g.index(Cell{998, 999}), nb) == 2);  // left and up; right is blocked
}

TEST_CASE("Distance: two bytes a cell, widened past 65,534 moves", "[grid_world][distance]") {
  // A serpentine corridor of 100 lanes of 700 cells: the far end is about 70,000 moves away.
  const int w = 700;
  const int lanes = 100;
  Grid g(w, 2 * lanes - 1);
  for (int k = 0; k + 1 < lanes; ++k)
    for (int x = 0; x < w; ++x)
      if (x != (k % 2 == 0 ? w - 1 : 0)) g.set_blocked({x, 2 * k + 1});
  const DistanceField f(g, Cell{0, 0});
  const Cell end{(lanes - 1) % 2 == 0 ? w - 1 : 0, 2 * lanes - 2};
  const int expected = lanes * (w - 1) + 2 * (lanes - 1);
  CHECK(f.at(end) == expected);
  CHECK(expected > 65535);
  CHECK(f.memory_bytes() == g.size() * 4);  // widened
  CHECK_FALSE(f.reachable(Cell{0, 1}));     // a wall
  const std::vector<std::uint8_t> none;
  for (const Cell c : {Cell{350, 90}, Cell{699, 150}, Cell{10, 196}})
    CHECK(f.at(c) == bfs_distance(g, c, Cell{0, 0}, none));
  // An open map stays at two bytes a cell.
  const Grid plain(300, 200);
  const DistanceField small(plain, Cell{5, 5});
  CHECK(small.memory_bytes() == plain.size() * 2);
  CHECK(small.at(Cell{299, 199}) == 294 + 194);
  CHECK(small.values()(199, 299) == 294 + 194);
}

TEST_CASE("Grid: the shared MovingAI maps load", "[grid_world][grid][data]") {
  const std::filesystem::path dir = std::filesystem::path(TANDEM_SHARED_DATA) / "maps";
  if (!std::filesystem::exists(dir)) TANDEM_SKIP("no shared maps at " + dir.string());
  std::size_t loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".map") continue;
    const Grid g = load_movingai_map(e.path());
    CHECK(g.width() > 0);
    CHECK(g.free_count() > 0);
    if (e.path().filename() == "random-32-32-10.map") {
      CHECK(g.width() == 32);
      CHECK(g.height() == 32);
    }
    if (e.path().filename() == "warehouse-10-20-10-2-1.map") {
      CHECK(g.width() == 161);
      CHECK(g.height() == 63);
    }
    ++loaded;
  }
  CHECK(loaded >= 5);
}

TEST_CASE("Distance: the Eigen field equals an independent BFS", "[grid_world][distance]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Grid g = random_grid(30, 20, 0.25, seed);
    std::vector<std::uint8_t> forbidden(g.size(), 0);
    for (int x = 10; x < 14; ++x)
      for (int y = 0; y < 10; ++y) forbidden[g.index(Cell{x, y})] = 1;
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 5; ++k) {
      const Cell target = g.cell(rng() % g.size());
      if (!g.free(target) || forbidden[g.index(target)] != 0) continue;
      DistanceField f(g, target, &forbidden);
      CHECK(f.values().rows() == 20);
      CHECK(f.values().cols() == 30);
      for (std::size_t i = 0; i < g.size(); i += 7) {
        const Cell c = g.cell(i);
        if (!g.free(c) || forbidden[i] != 0) continue;
        const int d = bfs_distance(g, c, target, forbidden);
        CHECK((d < 0 ? !f.reachable(c) : f.at(c) == d));
        // Gradient following reaches the target in exactly d steps.
        if (d > 0) {
          Cell at = c;
          int steps = 0;
          while (auto next = f.downhill(g, at)) {
            at = *next;
            ++steps;
          }
          CHECK(at == target);
          CHECK(steps == d);
        }
      }
    }
  }
  const Grid open = random_grid(10, 10, 0.0, 1);
  DistanceCache cache(open);
  CHECK(cache.distance(Cell{0, 0}, Cell{9, 9}) == 18);
  CHECK(cache.distance(Cell{9, 9}, Cell{9, 9}) == 0);
  CHECK(cache.size() == 1);
}

TEST_CASE("MAPF: solutions on seeded random maps are collision-free and reach every goal",
          "[grid_world][mapf]") {
  struct Kind {
    const char* name;
    Grid grid;
    std::size_t agents;
  };
  std::vector<Kind> kinds;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    kinds.push_back({"random", random_grid(40, 40, 0.15, seed), 40});
    kinds.push_back({"blocks", obstacle_blocks(40, 40, 0.2, 5, seed), 30});
    kinds.push_back({"corridors", narrow_corridors(30, 30, seed), 12});
    kinds.push_back({"rooms", rooms_with_doors(33, 33, 7, seed), 25});
  }
  std::size_t solved = 0;
  std::uint64_t seed = 100;
  for (const auto& k : kinds) {
    const MapfProblem p = random_problem(k.grid, k.agents, ++seed);
    INFO(k.name << " seed " << seed);
    REQUIRE_FALSE(check_problem(k.grid, p).has_value());
    MapfOptions o;
    o.time_budget = std::chrono::milliseconds(5000);
    const MapfResult r = solve_prioritized(k.grid, p, o);
    INFO(r.message);
    CHECK(r.status == MapfStatus::solved);
    if (!r) continue;
    ++solved;
    CHECK(independent_check(k.grid, p, r) == "");
    CHECK_FALSE(validate_solution(k.grid, p, r.paths).has_value());
    CHECK(r.sum_of_costs >= r.lower_bound);
    CHECK(r.sum_of_costs == sum_of_costs(r.paths));
  }
  CHECK(solved == kinds.size());  // 100 %: every goal was reachable
}

TEST_CASE("MAPF: forbidden cells are never entered", "[grid_world][mapf]") {
  const Grid g = random_grid(30, 30, 0.1, 7);
  std::vector<std::uint8_t> forbidden(g.size(), 0);
  for (int x = 5; x < 25; ++x)
    for (int y = 12; y < 16; ++y)
      if (x != 15) forbidden[g.index(Cell{x, y})] = 1;
  const MapfProblem p = random_problem(g, 20, 9, forbidden);
  const MapfResult r = solve_prioritized(g, p);
  INFO(r.message);
  REQUIRE(r);
  CHECK(independent_check(g, p, r) == "");
  MapfOptions slow;
  slow.time_budget = std::chrono::milliseconds(30000);  // sanitizer builds are slow
  const MapfResult c = solve_cbs(g, random_problem(g, 6, 11, forbidden), slow);
  REQUIRE(c);
  CHECK(independent_check(g, random_problem(g, 6, 11, forbidden), c) == "");
}

TEST_CASE("MAPF: a corridor swap needs an agent at its goal to step aside", "[grid_world][mapf]") {
  // A dead-end corridor with one side pocket: b sits at its goal in the corridor, a must
  // pass it; b steps into the pocket and back.
  const Grid g = grid_from_rows({
      "@@@.@@",
      "......",
  });
  MapfProblem p;
  p.starts = {Cell{0, 1}, Cell{2, 1}};
  p.goals = {Cell{5, 1}, Cell{2, 1}};
  for (auto solve : {&solve_prioritized, &solve_cbs}) {
    const MapfResult r = solve(g, p, {});
    INFO(r.message);
    REQUIRE(r);
    CHECK(independent_check(g, p, r) == "");
    CHECK(r.paths[1][r.makespan] == Cell{2, 1});
  }
  // Two agents swapping ends of a corridor with a pocket in the middle.
  p.starts = {Cell{0, 1}, Cell{5, 1}};
  p.goals = {Cell{5, 1}, Cell{0, 1}};
  for (auto solve : {&solve_prioritized, &solve_cbs}) {
    const MapfResult r = solve(g, p, {});
    INFO(r.message);
    REQUIRE(r);
    CHECK(independent_check(g, p, r) == "");
  }
}

TEST_CASE("MAPF: CBS is optimal and never worse than prioritized planning",
          "[grid_world][mapf][cbs]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Grid g = random_grid(12, 12, 0.2, seed);
    const MapfProblem p = random_problem(g, 6, seed * 31);
    MapfOptions o;
    o.time_budget = std::chrono::milliseconds(30000);  // sanitizer builds are slow
    const MapfResult c = solve_cbs(g, p, o);
    const MapfResult pp = solve_prioritized(g, p, o);
    INFO("seed " << seed << ": " << c.message << " / " << pp.message);
    REQUIRE(c);
    REQUIRE(pp);
    CHECK(independent_check(g, p, c) == "");
    CHECK(c.sum_of_costs <= pp.sum_of_costs);
    CHECK(c.sum_of_costs >= c.lower_bound);
  }
}

TEST_CASE("MAPF: bad and unreachable instances are reported before moving", "[grid_world][mapf]") {
  const Grid g = grid_from_rows({"..@..", "..@..", "..@.."});
  auto status = [&](MapfProblem p) {
    const MapfResult a = solve_prioritized(g, p);
    const MapfResult b = solve_cbs(g, p);
    CHECK(a.status == b.status);
    CHECK(a.paths.empty());
    return std::pair{a.status, a.message};
  };
  MapfProblem p;
  p.starts = {Cell{0, 0}};
  p.goals = {Cell{4, 0}};
  auto [s1, m1] = status(p);
  CHECK(s1 == MapfStatus::unreachable);
  CHECK_THAT(m1, Catch::Contains("agent 0") && Catch::Contains("[4, 0]"));
  p.goals = {Cell{2, 0}};
  CHECK(status(p).first == MapfStatus::invalid);
  p.goals = {Cell{9, 0}};
  CHECK_THAT(status(p).second, Catch::Contains("off the"));
  p.starts = {Cell{0, 0}, Cell{0, 0}};
  p.goals = {Cell{1, 0}, Cell{1, 1}};
  CHECK_THAT(status(p).second, Catch::Contains("both start"));
  p.starts = {Cell{0, 0}, Cell{0, 1}};
  p.goals = {Cell{1, 0}, Cell{1, 0}};
  CHECK_THAT(status(p).second, Catch::Contains("same goal"));
  // A goal cut off by a forbidden wall.
  p.starts = {Cell{0, 0}};
  p.goals = {Cell{1, 2}};
  p.forbidden.assign(g.size(), 0);
  for (int x = 0; x < 2; ++x) p.forbidden[g.index(Cell{x, 1})] = 1;
  CHECK(status(p).first == MapfStatus::unreachable);
}

TEST_CASE("MAPF: a hopeless budget ends with a clear message, never a hang", "[grid_world][mapf]") {
  const Grid g = random_grid(64, 64, 0.1, 3);
  const MapfProblem p = random_problem(g, 60, 5);
  MapfOptions o;
  o.time_budget = std::chrono::milliseconds(30);
  o.max_cbs_nodes = 1000000;
  const auto t0 = std::chrono::steady_clock::now();
  const MapfResult c = solve_cbs(g, p, o);
  const auto ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0);
  CHECK(ms.count() < 3000);
  if (!c) {
    CHECK(c.status == MapfStatus::budget_exhausted);
    CHECK_THAT(c.message, Catch::Contains("no solution found"));
  }
  o.time_budget = std::chrono::milliseconds(0);
  const MapfResult r = solve_prioritized(g, p, o);
  CHECK(r.status == MapfStatus::budget_exhausted);
}

TEST_CASE("Distance: the cache keeps fields within its budget and its distances stay exact",
          "[grid_world][distance][memory]") {
  const Grid g = random_grid(60, 40, 0.2, 7);
  const std::vector<std::uint8_t> comp = largest_free_component(g);
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < g.size() && cells.size() < 12; i += 97)
    if (comp[i] != 0) cells.push_back(g.cell(i));
  REQUIRE(cells.size() >= 8);
  const std::size_t one = DistanceField(g, cells.front()).memory_bytes();
  // A budget of three fields: never more kept, whatever is asked.
  DistanceCache cache(g, {}, 3 * one);
  for (const Cell a : cells)
    for (const Cell b : cells) {
      CHECK(cache.distance(a, b) == bfs_distance(g, a, b, {}));
      CHECK(cache.size() <= 3);
      CHECK(cache.memory_bytes() <= 3 * one);
    }
  // Symmetric: the field of either end answers, and a pair asked before needs none.
  const std::size_t made = cache.fields_made();
  for (const Cell a : cells)
    for (const Cell b : cells) CHECK(cache.distance(b, a) == cache.distance(a, b));
  CHECK(cache.fields_made() == made);
  // A budget smaller than one field still keeps the last two (a reference from field()
  // outlives one more request).
  DistanceCache tiny(g, {}, 1);
  const DistanceField& f0 = tiny.field(cells[0]);
  const DistanceField& f1 = tiny.field(cells[1]);
  CHECK(f0.target() == cells[0]);
  CHECK(f1.target() == cells[1]);
  CHECK(tiny.size() == DistanceCache::min_fields);
  tiny.field(cells[2]);
  CHECK(tiny.size() == DistanceCache::min_fields);
  // With a forbidden mask: exact too (the mask's cells are never entered).
  std::vector<std::uint8_t> mask(g.size(), 0);
  for (int y = 10; y < 30; ++y) mask[g.index(Cell{30, y})] = 1;
  DistanceCache masked(g, mask, 2 * one);
  for (const Cell a : cells)
    for (const Cell b : cells) {
      const int want =
          mask[g.index(a)] != 0 || mask[g.index(b)] != 0 ? -1 : bfs_distance(g, a, b, mask);
      const std::int32_t got = masked.distance(a, b);
      CHECK((want < 0 ? got >= DistanceField::unreachable : got == want));
    }
}

TEST_CASE("Distance: one field per grid and target is shared while someone keeps it",
          "[grid_world][distance][memory]") {
  Grid g = random_grid(30, 30, 0.1, 3);
  const std::vector<std::uint8_t> comp = largest_free_component(g);
  std::size_t first = 0;
  while (comp[first] == 0) ++first;
  const Cell target = g.cell(first);
  const auto a = shared_field(g, target);
  const auto b = shared_field(g, target);
  CHECK(a.get() == b.get());
  // The world's cache and a motion instance of the same grid share it too.
  DistanceCache cache(g);
  CHECK(&cache.field(target) == a.get());
  // A copy is another grid: its own field, equal in value.
  const Grid copy = g;
  CHECK(copy.identity() != g.identity());
  const auto c = shared_field(copy, target);
  CHECK(c.get() != a.get());
  CHECK(c->at(g.cell(g.size() - 1)) == a->at(g.cell(g.size() - 1)));
  // A changed grid never gets the field of what it was.
  const std::uint64_t before = g.identity();
  std::size_t wall = first + 1;
  while (wall < g.size() && comp[wall] == 0) ++wall;
  REQUIRE(wall < g.size());
  g.set_blocked(g.cell(wall));
  CHECK(g.identity() != before);
  const auto d = shared_field(g, target);
  CHECK(d.get() != a.get());
  CHECK(d->at(g.cell(wall)) >= DistanceField::unreachable);
}

TEST_CASE("MAPF: the reservation table takes memory only where paths go",
          "[grid_world][mapf][memory]") {
  // A 10,000 x 10,000 map: 1e8 cells; a table of two short paths holds a few pages.
  const std::size_t cells = 100'000'000;
  detail::ReservationTable table(cells);
  const std::vector<std::uint32_t> p0{0, 1, 2, 3, 3};
  const std::vector<std::uint32_t> p1{99'999'999, 99'999'998, 99'989'998};
  table.reserve(0, p0);
  table.reserve(1, p1);
  CHECK(table.pages() <= 4);
  CHECK(table.occupant(2, 2) == 0);
  CHECK(table.occupant(3, 100) == 0);  // parked at its goal
  CHECK(table.occupant(99'999'998, 1) == 1);
  CHECK(table.occupant(5'000'000, 1) == detail::none);
  CHECK(table.blocked(4, 3, 2));              // into agent 0's cell at step 3
  CHECK(table.blocked(3, 2, 2));              // swap with agent 0 (2 -> 3 while 3 -> 2)
  CHECK_FALSE(table.blocked(50, 51, 7));      // nobody there
  CHECK(table.free_from(3) == detail::none);  // parked
  CHECK(table.free_from(1) == 2);
  CHECK(table.parked_from(99'989'998) == 2);
  CHECK(table.passes(5'000'000).empty());
  std::vector<std::uint32_t> who;
  table.visitors(99'999'998, who);
  CHECK(who == std::vector<std::uint32_t>{1});
  table.release(0, p0);
  CHECK(table.occupant(2, 2) == detail::none);
  CHECK(table.occupant(3, 100) == detail::none);
  table.clear();
  CHECK(table.pages() == 0);
  CHECK(table.occupant(99'999'998, 1) == detail::none);
  table.reserve(1, p1);  // pages are reused after clear()
  CHECK(table.occupant(99'999'998, 1) == 1);
}

TEST_CASE("MAPF: validation needs no memory by the map's size and still finds conflicts",
          "[grid_world][mapf][memory]") {
  const Grid g(2000, 2000);
  MapfProblem p;
  p.starts = {Cell{0, 0}, Cell{1, 0}};
  p.goals = {Cell{1, 0}, Cell{0, 0}};
  // A swap.
  CHECK(
      validate_solution(g, p, {{Cell{0, 0}, Cell{1, 0}}, {Cell{1, 0}, Cell{0, 0}}}).value_or("") ==
      "agent 0 and agent 1 swap cells between steps 0 and 1");
  // A shared cell.
  p.starts = {Cell{0, 0}, Cell{2, 0}};
  p.goals = {Cell{1, 1}, Cell{2, 0}};
  const auto shared = validate_solution(
      g, p, {{Cell{0, 0}, Cell{1, 0}, Cell{1, 1}}, {Cell{2, 0}, Cell{1, 0}, Cell{2, 0}}});
  CHECK(shared.value_or("") == "agent 1 and agent 0 share [1, 0] at step 1");
  // Following is allowed.
  p.starts = {Cell{1, 0}, Cell{0, 0}};
  p.goals = {Cell{2, 0}, Cell{1, 0}};
  CHECK_FALSE(
      validate_solution(g, p, {{Cell{1, 0}, Cell{2, 0}}, {Cell{0, 0}, Cell{1, 0}}}).has_value());
}

TEST_CASE("MAPF: heuristic fields the caller keeps are used as given, and checked",
          "[grid_world][mapf]") {
  // The executor keeps each agent's masked field between motion plans (on a 10,000 x
  // 10,000 map one BFS is longer than the motion budget): the same paths as without.
  const Grid g = random_grid(30, 30, 0.1, 7);
  std::vector<std::uint8_t> forbidden(g.size(), 0);
  for (int x = 5; x < 25; ++x)
    for (int y = 12; y < 16; ++y)
      if (x != 15) forbidden[g.index(Cell{x, y})] = 1;
  MapfProblem p = random_problem(g, 8, 9, forbidden);
  p.agent_forbidden.assign(p.starts.size(), forbidden);
  const MapfResult plain = solve_mapf(g, p);
  REQUIRE(plain);
  for (std::size_t i = 0; i < p.starts.size(); ++i)
    p.agent_fields.push_back(std::make_shared<const DistanceField>(g, p.goals[i], &forbidden));
  const MapfResult kept = solve_mapf(g, p);
  REQUIRE(kept);
  CHECK(independent_check(g, p, kept) == "");
  CHECK(kept.paths == plain.paths);
  // A field of another goal, or of another map, is refused, naming the agent.
  p.agent_fields[3] = std::make_shared<const DistanceField>(g, p.goals[4], &forbidden);
  MapfResult wrong = solve_mapf(g, p);
  CHECK(wrong.status == MapfStatus::invalid);
  CHECK_THAT(wrong.message, Catch::Contains("agent 3") && Catch::Contains("not of its goal"));
  const Grid small = random_grid(10, 10, 0.0, 1);
  p.agent_fields[3] = std::make_shared<const DistanceField>(small, Cell{0, 0});
  wrong = solve_mapf(g, p);
  CHECK(wrong.status == MapfStatus::invalid);
  p.agent_fields.resize(2);
  CHECK(solve_mapf(g, p).status == MapfStatus::invalid);
}

}  // namespace mapf_test
