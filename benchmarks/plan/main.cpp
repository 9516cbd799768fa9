// SPDX-License-Identifier: MIT
/// \file The planner's claims on seeded 100x100 grids (4-connected, 10-20 % obstacles):
///  1. mean makespan of random, greedy and optimal on Lang2LTL-style patterns with 2-8 robots,
///     greedy's saving over random (the paper: 30 %; goal >= 40 %) and its gap to optimal
///     (goal <= 10 % on average);
///  2. greedy's planning time as robots grow to 50 and tasks to 20 (goal: < 50 ms at 50
///     robots and 20 tasks).
/// Usage: bench_plan [--quick]   (--quick: fewer seeds, for a smoke run)

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/plan.hpp>

using namespace tandem;

namespace {

constexpr std::size_t side = 100;

struct Grid {
  plan::GraphWorld world;
  std::vector<std::size_t> free_cells;  // the largest connected component
};

// A seeded grid with `obstacle_pct` % blocked cells; places are drawn from its largest component.
Grid make_grid(std::uint64_t seed, unsigned obstacle_pct) {
  std::mt19937_64 rng(seed);
  std::vector<char> blocked(side * side, 0);
  for (auto& b : blocked) b = (rng() % 100) < obstacle_pct ? 1 : 0;
  Grid g{plan::GraphWorld::grid(
             side, side, [&](std::size_t x, std::size_t y) { return blocked[y * side + x] != 0; }),
         {}};
  std::vector<int> comp(side * side, -1);
  std::vector<std::size_t> best;
  int id = 0;
  for (std::size_t s = 0; s < side * side; ++s) {
    if (blocked[s] || comp[s] >= 0) continue;
    std::vector<std::size_t> cells;
    std::deque<std::size_t> q{s};
    comp[s] = id;
    while (!q.empty()) {
      const std::size_t v = q.front();
      q.pop_front();
      cells.push_back(v);
      const std::size_t x = v % side, y = v / side;
      const std::size_t nb[4] = {x > 0 ? v - 1 : v, x + 1 < side ? v + 1 : v, y > 0 ? v - side : v,
                                 y + 1 < side ? v + side : v};
      for (std::size_t u : nb)
        if (u != v && !blocked[u] && comp[u] < 0) {
          comp[u] = id;
          q.push_back(u);
        }
    }
    if (cells.size() > best.size()) best = std::move(cells);
    ++id;
  }
  g.free_cells = std::move(best);
  return g;
}

ltl::Formula ap(const std::string& n) { return ltl::Formula::ap(n); }
ltl::Formula F(ltl::Formula f) { return ltl::finally(f); }
ltl::Formula G(ltl::Formula f) { return ltl::globally(f); }

// A sequence F(p0 & F(p1 & ...)).
ltl::Formula sequence(const std::vector<std::string>& ps) {
  ltl::Formula f = ap(ps.back());
  for (std::size_t i = ps.size() - 1; i-- > 0;) f = ap(ps[i]) & F(f);
  return F(f);
}

struct Pattern {
  const char* name;
  ltl::Formula formula;
  std::vector<std::string> tasks;  // propositions with targets
  bool avoid_region = false;       // region "hazard" must be avoided
};

std::vector<Pattern> patterns() {
  std::vector<Pattern> out;
  out.push_back({"visit", F(ap("a")) & F(ap("b")) & F(ap("c")) & F(ap("d")), {"a", "b", "c", "d"}});
  out.push_back({"sequenced", sequence({"a", "b", "c", "d"}), {"a", "b", "c", "d"}});
  out.push_back(
      {"ordered",
       ltl::until(!ap("b"), ap("a")) & ltl::until(!ap("c"), ap("b")) & F(ap("c")) & F(ap("d")),
       {"a", "b", "c", "d"}});
  out.push_back({"avoidance",
                 F(ap("a")) & F(ap("b")) & F(ap("c")) & G(!ap("hazard")),
                 {"a", "b", "c"},
                 true});
  out.push_back({"figure1",
                 F(ap("book") & F(ap("desk_a"))) & F(ap("juice") & F(ap("desk_a"))),
                 {"book", "juice", "desk_a"}});
  return out;
}

// Robots at random cells; each task at one random cell with a random duration (0-10 steps);
// a 12x12 hazard block for the avoidance pattern.
void populate(Grid& g, std::uint64_t seed, std::size_t robots, const Pattern& p) {
  std::mt19937_64 rng(seed * 7919 + robots);
  auto cell = [&] { return g.free_cells[rng() % g.free_cells.size()]; };
  if (p.avoid_region) {
    const std::size_t x0 = 30 + rng() % 40, y0 = 30 + rng() % 40;
    std::vector<std::size_t> block;
    for (std::size_t y = y0; y < y0 + 12; ++y)
      for (std::size_t x = x0; x < x0 + 12; ++x) block.push_back(y * side + x);
    g.world.add_region("hazard", block);
  }
  auto outside = [&](std::size_t c) { return g.world.regions_at(c).empty(); };
  for (std::size_t r = 0; r < robots; ++r) {
    std::size_t c = cell();
    while (!outside(c)) c = cell();
    g.world.add_agent("r" + std::to_string(r), c);
  }
  for (const auto& t : p.tasks) {
    std::size_t c = cell();
    while (!outside(c)) c = cell();
    g.world.add_target(t, c, static_cast<double>(rng() % 11));
  }
}

// A task name "t<sequence>_<position>" (built with snprintf: g++ 12 -O3 misreports
// -Wrestrict on chained string concatenation).
std::string task_name(std::size_t sequence, std::size_t position) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t%zu_%zu", sequence, position);
  return buf;
}

double cpu_ms_since(std::clock_t c0) {
  return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::size_t seeds = quick ? 3 : 10;
  const std::size_t random_runs = 5;

  std::printf(
      "Claim 1: makespan on seeded 100x100 grids (10-20%% obstacles), %zu instances per row\n",
      seeds);
  std::printf(
      "random: mean of %zu seeded runs per instance; optimal: A* (budget 20000 nodes / 2 s, seeded "
      "with greedy)\n\n",
      random_runs);
  std::printf("%-10s %6s %10s %10s %10s %10s %9s %9s %8s\n", "pattern", "robots", "random",
              "greedy", "optimal", "bound", "saving%", "gap%", "proven");
  double sum_saving = 0, sum_gap = 0;
  std::size_t rows = 0;
  for (const auto& pat : patterns()) {
    const auto dfa = automata::to_dfa(pat.formula);
    for (std::size_t robots : {std::size_t{2}, std::size_t{4}, std::size_t{8}}) {
      double mr = 0, mg = 0, mo = 0, mb = 0;
      std::size_t proven = 0, n = 0;
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        Grid g = make_grid(seed, static_cast<unsigned>(10 + seed % 11));
        populate(g, seed, robots, pat);
        plan::Planner planner(g.world);
        const auto gp = planner.plan(dfa, plan::Greedy{});
        const auto op = planner.plan(dfa, plan::Optimal{20'000, 2.0, true});
        double rsum = 0;
        std::size_t rn = 0;
        for (std::uint64_t r = 0; r < random_runs; ++r) {
          const auto rp = planner.plan(dfa, plan::Random{seed * 100 + r});
          if (rp) {
            rsum += rp.makespan;
            ++rn;
          }
        }
        if (!gp || !op || rn == 0) {
          std::printf("  (seed %llu: no plan: %s)\n", static_cast<unsigned long long>(seed),
                      gp.failure.c_str());
          continue;
        }
        mr += rsum / static_cast<double>(rn);
        mg += gp.makespan;
        mo += op.makespan;
        mb += op.lower_bound;
        proven += op.proven_optimal ? 1 : 0;
        ++n;
      }
      if (n == 0) continue;
      const double dn = static_cast<double>(n);
      mr /= dn;
      mg /= dn;
      mo /= dn;
      mb /= dn;
      const double saving = 100.0 * (mr - mg) / mr;
      const double gap = 100.0 * (mg - mo) / mo;
      sum_saving += saving;
      sum_gap += gap;
      ++rows;
      std::printf("%-10s %6zu %10.1f %10.1f %10.1f %10.1f %9.1f %9.1f %5zu/%zu\n", pat.name, robots,
                  mr, mg, mo, mb, saving, gap, proven, n);
      std::fflush(stdout);
    }
  }
  if (rows > 0)
    std::printf(
        "\nmean saving of greedy over random: %.1f %% (paper: 30 %%, goal >= 40 %%)\n"
        "mean gap of greedy to optimal:     %.1f %% (goal <= 10 %%)\n\n",
        sum_saving / static_cast<double>(rows), sum_gap / static_cast<double>(rows));

  std::printf(
      "Claim 2: greedy planning time (ms, mean of %zu grids; cold: the grid's Dijkstra tables are\n"
      "computed in the run, warm: a second run on the same world; to_dfa: the DFA, built once;\n"
      "cpu: this process's CPU time, robust to a loaded machine)\n",
      quick ? std::size_t{1} : std::size_t{3});
  std::printf("tasks: k parallel sequences of 5 (F(t1 & F(t2 & ...)) & ...), k = tasks / 5\n\n");
  std::printf("%6s %6s %8s %10s %10s %10s %10s %10s %9s\n", "robots", "tasks", "states",
              "to_dfa ms", "cold wall", "cold cpu", "warm wall", "warm cpu", "makespan");
  for (std::size_t tasks : {std::size_t{5}, std::size_t{10}, std::size_t{20}}) {
    std::vector<std::string> names;
    ltl::Formula f = ltl::Formula::tt();
    for (std::size_t s = 0; s < tasks / 5; ++s) {
      std::vector<std::string> seq;
      for (std::size_t k = 0; k < 5; ++k) seq.push_back(task_name(s, k));
      names.insert(names.end(), seq.begin(), seq.end());
      f = f & sequence(seq);
    }
    auto t_dfa = std::chrono::steady_clock::now();
    const auto dfa = automata::to_dfa(f);
    dfa.graph();  // the DFA's own construction (its edge graph), not planning
    const double dfa_ms = ms_since(t_dfa);
    Pattern pat{"scale", f, names};
    for (std::size_t robots :
         {std::size_t{2}, std::size_t{5}, std::size_t{10}, std::size_t{20}, std::size_t{50}}) {
      const std::size_t reps = quick ? 1 : 3;
      double cold = 0, warm = 0, cold_cpu = 0, warm_cpu = 0, makespan = 0;
      for (std::uint64_t seed = 1; seed <= reps; ++seed) {
        Grid g = make_grid(seed + 100, 15);
        populate(g, seed, robots, pat);
        plan::Planner planner(g.world);
        auto t0 = std::chrono::steady_clock::now();
        auto c0 = std::clock();
        const auto p = planner.plan(dfa, plan::Greedy{});
        cold += ms_since(t0);
        cold_cpu += cpu_ms_since(c0);
        t0 = std::chrono::steady_clock::now();
        c0 = std::clock();
        const auto p2 = planner.plan(dfa, plan::Greedy{});
        warm += ms_since(t0);
        warm_cpu += cpu_ms_since(c0);
        if (!p || !p2) std::printf("  (no plan: %s)\n", p.failure.c_str());
        makespan += p.makespan;
      }
      const double dr = static_cast<double>(reps);
      std::printf("%6zu %6zu %8zu %10.1f %10.2f %10.2f %10.2f %10.2f %9.1f\n", robots, tasks,
                  dfa.num_states(), dfa_ms, cold / dr, cold_cpu / dr, warm / dr, warm_cpu / dr,
                  makespan / dr);
      std::fflush(stdout);
    }
  }
  return 0;
}
