// SPDX-License-Identifier: MIT
/// \file bench_simulate: whole runs (greedy planner and motion layer) in the grid world.
///
/// Maps: seeded 100x100 random grids (10 % obstacles) and MovingAI
/// `warehouse-10-20-10-2-1` (161x63). For 10, 30 and 50 robots: 8 target regions (3x3,
/// seeded) and the task `F(a0 & F a1) & F(a2 & F a3) & F a4 & F a5 & F a6 & F a7` (two
/// ordered pairs, four visits). Prints the success rate (satisfied runs, every trace
/// validated: 4-moves, no shared cell, no swap, no obstacle), mean makespan, mean sum of
/// costs (cells moved by all robots), and wall time (planner, motion, total).
///
/// The memory row (first, so that the process's peak is its own): an open N x N map
/// (`--memory-side N`, default 2000; issue 14's figure is `--memory-side 10000`), two
/// places 3x3 at far corners, two robots at the other corners, the task `F a0 & F a1`:
/// plan and simulate, then the peak resident memory (getrusage) after planning and after the
/// run, and the grid's bytes.
/// `--memory-only` stops after it; `--memory-closed` adds a 3x3 region `c` at the centre and
/// `& G !c` to the task (every robot's motion then has forbidden cells).
///
/// usage: bench_simulate [--seeds N] [--memory-side N] [--memory-closed] [--memory-only]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <sys/resource.h>
#include <vector>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/plan/planner.hpp>

#include "support/grid_regions.hpp"
#include "support/timing.hpp"
#include "tandem_grid/grid.hpp"
#include "tandem_grid/scenario.hpp"
#include "tandem_grid/simulate.hpp"
#include "tandem_grid/world.hpp"

using namespace tandem;
using namespace tandem::grid;

namespace {

/// A scenario on `g`: 8 regions and `robots` robots at seeded random free cells of the
/// largest component.
Scenario make_scenario(const Grid& g, std::size_t robots, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::vector<std::uint8_t> comp = largest_free_component(g);
  Scenario s;
  s.source = "bench";
  s.map = "generated";
  s.grid = g;
  std::vector<std::uint8_t> taken(g.size(), 0);
  for (int k = 0; k < 8; ++k) {
    const std::optional<Rect> r = testing::random_region(g, comp, taken, rng);
    if (!r) {
      std::fprintf(stderr, "bench_simulate: no room for region a%d\n", k);
      std::exit(2);
    }
    s.regions.push_back({"a" + std::to_string(k), {*r}});
  }
  while (s.robots.size() < robots) {
    const Cell c = g.cell(static_cast<std::size_t>(rng() % g.size()));
    if (comp[g.index(c)] == 0 || taken[g.index(c)] != 0) continue;
    taken[g.index(c)] = 1;
    s.robots.push_back({"r" + std::to_string(s.robots.size() + 1), c, 1.0});
  }
  s.task = "F(a0 & F a1) & F(a2 & F a3) & F a4 & F a5 & F a6 & F a7";
  s.task_formula = ltl::parse(*s.task);
  return s;
}

/// Independent validity of a run: 4-moves, no shared cell, no swap, no obstacle.
bool valid(const Grid& g, const SimulationResult& r) {
  for (std::size_t t = 0; t < r.steps.size(); ++t) {
    const auto& p = r.steps[t].positions;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!g.free(p[i])) return false;
      for (std::size_t j = i + 1; j < p.size(); ++j)
        if (p[i] == p[j]) return false;
      if (t == 0) continue;
      const auto& q = r.steps[t - 1].positions;
      if (!adjacent_or_same(q[i], p[i])) return false;
      for (std::size_t j = 0; j < p.size(); ++j)
        if (j != i && p[i] != q[i] && q[j] == p[i] && p[j] == q[i]) return false;
    }
  }
  return true;
}

/// Peak resident memory of this process so far, in MiB.
double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

/// Issue 14's memory row: an open `side` x `side` map, a visit of two far places with two
/// robots, planned and simulated.
void memory_row(int side, bool closed) {
  const auto t0 = bench::Clock::now();
  Scenario s;
  s.source = "bench";
  s.map = "generated";
  s.grid = Grid(side, side);
  const int far = side - 1;
  s.regions.push_back({"a0", {Rect{0, 0, 2, 2}}});
  s.regions.push_back({"a1", {Rect{far - 2, far - 2, far, far}}});
  s.robots.push_back({"r1", Cell{far, 0}, 1.0});
  s.robots.push_back({"r2", Cell{0, far}, 1.0});
  s.task = "F a0 & F a1";
  if (closed) {
    // A region the task keeps every robot out of: each robot's motion has forbidden cells.
    const int mid = side / 2;
    s.regions.push_back({"c", {Rect{mid - 1, mid - 1, mid + 1, mid + 1}}});
    s.task = "F a0 & F a1 & G !c";
  }
  s.task_formula = ltl::parse(*s.task);
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  plan::Planner planner(world);
  const plan::Plan<Cell> p = planner.plan(dfa, plan::Greedy{});
  const double pm = bench::ms_since(t0);
  const double plan_peak = peak_mib();
  SimulationResult r;
  if (p) r = simulate(world, dfa, p);
  const bool ok = p && r.satisfied && valid(s.grid, r);
  std::printf("%-24s %6s %8s %10s %10s %10s %10s %10s\n", "memory row", "robots", "success",
              "makespan", "plan_ms", "total_ms", "plan_MiB", "peak_MiB");
  std::printf("%-24s %6d %8s %10zu %10.1f %10.1f %10.1f %10.1f   (obstacle bits: %.1f MiB)\n",
              (std::to_string(side) + "x" + std::to_string(side) + (closed ? " closed c" : " open"))
                  .c_str(),
              2, ok ? "1/1" : "0/1", ok ? r.makespan : std::size_t{0}, pm, bench::ms_since(t0),
              plan_peak, peak_mib(), static_cast<double>(s.grid.memory_bytes()) / 1048576.0);
  if (!ok) std::printf("  failed: %s\n", p ? r.failure.c_str() : p.failure.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5;
  int memory_side = 2000;
  bool memory_only = false;
  bool memory_closed = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--memory-only") {
      memory_only = true;
    } else if (a == "--memory-closed") {
      memory_closed = true;
    } else if ((a == "--seeds" || a == "--memory-side") && i + 1 < argc) {
      (a == "--seeds" ? seeds : memory_side) = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "bench_simulate: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (memory_side < 8 || memory_side > 100000) {
    std::fprintf(stderr, "bench_simulate: --memory-side must be from 8 to 100000\n");
    return 2;
  }
  memory_row(memory_side, memory_closed);  // first: the peak so far is the row's own
  if (memory_only) return 0;
  struct MapKind {
    std::string name;
    std::vector<Grid> grids;
  };
  std::vector<MapKind> kinds;
  kinds.push_back({"100x100 10% random", {}});
  for (int s = 1; s <= seeds; ++s)
    kinds.back().grids.push_back(random_grid(100, 100, 0.10, static_cast<std::uint64_t>(s)));
  const auto warehouse =
      std::filesystem::path(TANDEM_SHARED_DATA) / "maps" / "warehouse-10-20-10-2-1.map";
  if (std::filesystem::exists(warehouse)) {
    kinds.push_back({"warehouse-10-20-10-2-1", {}});
    for (int s = 1; s <= seeds; ++s) kinds.back().grids.push_back(load_movingai_map(warehouse));
  } else {
    std::printf("(no %s: warehouse rows skipped)\n", warehouse.string().c_str());
  }
  std::printf("%-24s %6s %8s %10s %10s %10s %10s %10s %10s\n", "map", "robots", "success",
              "makespan", "soc", "plan_ms", "motion_ms", "total_ms", "max_ms");
  for (const MapKind& kind : kinds)
    for (std::size_t robots : {std::size_t{10}, std::size_t{30}, std::size_t{50}}) {
      std::size_t ok = 0;
      double makespan = 0, soc = 0, plan_ms = 0, motion_ms = 0, total_ms = 0, max_ms = 0;
      for (std::size_t k = 0; k < kind.grids.size(); ++k) {
        const auto t0 = bench::Clock::now();
        const Scenario s = make_scenario(kind.grids[k], robots, 1000 * (k + 1) + robots);
        const GridWorld world(s);
        const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
        plan::Planner planner(world);
        const auto t1 = bench::Clock::now();
        const plan::Plan<Cell> p = planner.plan(dfa, plan::Greedy{});
        const double pm = bench::ms_since(t1);
        SimulationResult r;
        double mm = 0;
        if (p) {
          const auto t2 = bench::Clock::now();
          r = simulate(world, dfa, p);
          mm = bench::ms_since(t2);
        }
        const double all = bench::ms_since(t0);
        if (p && r.satisfied && valid(s.grid, r)) {
          ++ok;
          makespan += static_cast<double>(r.makespan);
          soc += static_cast<double>(r.distance);
        } else {
          std::printf("  failed: %s\n", p ? r.failure.c_str() : p.failure.c_str());
        }
        plan_ms += pm;
        motion_ms += mm;
        total_ms += all;
        max_ms = std::max(max_ms, all);
      }
      const double n = static_cast<double>(kind.grids.size());
      const double good = ok == 0 ? 1.0 : static_cast<double>(ok);
      std::printf("%-24s %6zu %4zu/%-3zu %10.1f %10.1f %10.1f %10.1f %10.1f %10.1f\n",
                  kind.name.c_str(), robots, ok, kind.grids.size(), makespan / good, soc / good,
                  plan_ms / n, motion_ms / n, total_ms / n, max_ms);
      std::fflush(stdout);
    }
  std::printf(
      "\n8 target regions per run; makespan and soc (cells moved by all robots) are means over "
      "the satisfied runs; times are means per run.\nGoals: 100 %% success; 30 robots with 8 "
      "targets under 2 s; 50 robots under 5 s.\n");
  return 0;
}
