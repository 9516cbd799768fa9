// SPDX-License-Identifier: MIT
/// \file bench_plan: issue 13's claims, on plans as they run in the grid world (the executor
/// of examples/grid_world, collision-free motion, the task's order from the monitored DFA).
///
///  1. Executed makespan of random, greedy, the default (anytime) and optimal on seeded
///     100x100 grids (10-20 % obstacles) with 2-8 robots, five Lang2LTL-style patterns: the
///     default's gap to optimal (goal: <= 3 % on average, <= 10 % on any instance) and its
///     saving over random (the paper: 30 %).
///  2. The default's planning time with 50 robots and a 20-task formula (goal: < 50 ms).
///  3. Violations under delays (goal: 0): the same instances, every planner, run under the
///     delay model `P:K` of `tandem simulate --delays`.
///  4. A soak: many small seeded scenarios under disturbances of every kind (random stops,
///     a slower robot, a task that overruns, a slower human), every planner.
/// Every run is read by the task's DFA (a violation: its rejecting sink) and its trace by
/// the independent trace checker (tests/grid_world/trace_checker.hpp).
///
/// usage: bench_plan [--quick] [--instances N] [--soak N] [--optimal-seconds S]
///   --instances N: instances per pattern and robot count (default 3: 60 instances)
///   --soak N: soak runs (default 400; e.g. 5000 for a long soak); --optimal-seconds S: the
///   optimal search's wall budget per instance (default 2); --quick: 1 instance per row
///   (20), 30 soak runs. The default run takes well under a minute on a loaded 2-core
///   machine.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <tandem/automata/monitor.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/plan.hpp>

#include "grid_world/trace_checker.hpp"
#include "support/grid_regions.hpp"
#include "support/run_monitor.hpp"
#include "support/timing.hpp"
#include "tandem_grid/grid.hpp"
#include "tandem_grid/render.hpp"
#include "tandem_grid/scenario.hpp"
#include "tandem_grid/simulate.hpp"
#include "tandem_grid/world.hpp"

using namespace tandem;
using namespace tandem::grid;

namespace {

struct Pattern {
  const char* name;
  const char* task;
  std::vector<std::string> regions;                         // 1x1 or 2x2, seeded
  std::map<std::string, std::pair<std::string, int>> jobs;  // task -> (region, duration)
  bool hazard = false;                                      // a 5x5 region "h" to avoid
};

std::vector<Pattern> patterns() {
  return {
      {"visit", "F a & F b & F c & F d", {"a", "b", "c", "d"}, {}},
      {"sequence", "F(a & F(b & F(c & F d)))", {"a", "b", "c", "d"}, {}},
      {"order", "F d & (!b U a) & (!c U b) & (!d U c)", {"a", "b", "c", "d"}, {}},
      {"avoid", "F a & F b & F c & G !h", {"a", "b", "c"}, {}, true},
      {"figure1",
       "F(book & F desk_a) & F(juice & F desk_a)",
       {"desk_a", "shelf", "kitchen"},
       {{"book", {"shelf", 2}}, {"juice", {"kitchen", 3}}}},
  };
}

/// A scenario on `g`: the pattern's regions and `robots` robots at seeded free cells of the
/// largest component, apart from each other.
std::unique_ptr<Scenario> make_scenario(const Grid& g, const Pattern& pat, std::size_t robots,
                                        bool human, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto comp = largest_free_component(g);
  auto s = std::make_unique<Scenario>();
  s->source = "bench";
  s->map = "generated";
  s->grid = g;
  std::vector<std::uint8_t> taken(g.size(), 0);
  auto place = [&](const std::string& name, int side) {
    for (int tries = 0; tries < 100000; ++tries) {
      const Cell c = g.cell(static_cast<std::size_t>(rng() % g.size()));
      const Rect r = testing::square_from(g, c, side);
      if (comp[g.index(c)] == 0 || !testing::clear_around(g, r, taken)) continue;
      testing::mark_around(g, r, taken);
      s->regions.push_back({name, {r}});
      return;
    }
    std::fprintf(stderr, "bench_plan: no room for region %s\n", name.c_str());
    std::exit(2);
  };
  if (pat.hazard) place("h", std::min(5, g.width() / 4));
  for (const auto& name : pat.regions) place(name, 1 + static_cast<int>(rng() % 2));
  for (const auto& [name, job] : pat.jobs) s->tasks.push_back({name, job.first, job.second});
  const std::size_t agents = robots + (human ? 1 : 0);
  std::vector<Cell> at;
  while (at.size() < agents) {
    const Cell c = g.cell(static_cast<std::size_t>(rng() % g.size()));
    if (comp[g.index(c)] == 0 || taken[g.index(c)] != 0) continue;
    taken[g.index(c)] = 1;
    at.push_back(c);
  }
  for (std::size_t i = 0; i < robots; ++i)
    s->robots.push_back({"r" + std::to_string(i + 1), at[i], 1.0});
  if (human) s->human = AgentSpec{"human", at.back(), 0.5};
  if (*pat.task != '\0') {
    s->task = pat.task;
    s->task_formula = ltl::parse(pat.task);
  }
  return s;
}

enum class Strategy { random, greedy, anytime, optimal };
const char* strategy_name(Strategy s) {
  switch (s) {
    case Strategy::random:
      return "random";
    case Strategy::greedy:
      return "greedy";
    case Strategy::anytime:
      return "default";
    case Strategy::optimal:
      return "optimal";
  }
  return "?";
}

struct Budgets {
  double optimal_seconds = 2.0;
};

template <class From>
plan::Plan<Cell> plan_with(const plan::Planner<GridWorld>& planner, const From& from, Strategy s,
                           std::uint64_t seed, const Budgets& b) {
  switch (s) {
    case Strategy::random:
      return planner.plan(from, plan::Random{seed});
    case Strategy::greedy:
      return planner.plan(from, plan::Greedy{});
    case Strategy::anytime:
      return planner.plan(from, plan::Anytime{});  // the tool's default, its default budget
    case Strategy::optimal: {
      plan::Optimal o;
      o.max_seconds = b.optimal_seconds;
      return planner.plan(from, o);
    }
  }
  return {};
}

struct Run {
  bool planned = false, satisfied = false, violated = false, checked = true;
  double planned_makespan = 0, executed = 0, plan_ms = 0;
  bool proven = false;
  std::size_t replans = 0;
  std::string failure;
};

/// Plans `s` with `strategy`, runs the plan (replanning as `tandem simulate` does: the same
/// planner, anytime for optimal), reads the run with the DFA and the trace checker.
Run run_one(const Scenario& s, Strategy strategy, std::uint64_t seed, const Budgets& b,
            const plan::Disturbances& d = {}) {
  const GridWorld world(s);
  const automata::Dfa dfa = automata::to_dfa(*s.task_formula);
  const plan::Planner planner(world);
  Run out;
  const auto t0 = bench::Clock::now();
  const plan::Plan<Cell> p = plan_with(planner, dfa, strategy, seed, b);
  out.plan_ms = bench::ms_since(t0);
  out.planned = p.found;
  if (!p) {
    out.failure = p.failure;
    return out;
  }
  out.planned_makespan = p.makespan;
  out.proven = p.proven_optimal;
  SimulationOptions o;
  o.seed = seed;
  o.disturbances = d;
  const Strategy again = strategy == Strategy::optimal ? Strategy::anytime : strategy;
  o.replan = [&](const plan::Situation<Cell>& si) {
    return plan_with(planner, si, again, seed + 1, b);
  };
  const SimulationResult r = simulate(world, dfa, p, o);
  out.satisfied = r.satisfied;
  out.violated = testing::violates(dfa, r);
  out.executed = static_cast<double>(r.makespan);
  out.replans = r.replans;
  out.failure = r.failure;
  if (r.satisfied) {
    std::map<std::string, testing::TaskInfo> tasks;
    for (const TaskSpec& t : s.tasks) tasks[t.name] = {t.region, t.duration};
    const std::string why = testing::check_trace(trace_json(s, r, ltl::to_string(*s.task_formula)),
                                                 s.human ? s.human->name : "", tasks);
    out.checked = why.empty();
    if (!why.empty()) out.failure = "trace checker: " + why;
  }
  return out;
}

struct Tally {
  std::size_t runs = 0, unplanned = 0, satisfied = 0, stopped = 0, violations = 0, bad_traces = 0,
              replans = 0;
  double executed = 0;
  void add(const Run& r) {
    if (!r.planned) {
      ++unplanned;
      return;
    }
    ++runs;
    satisfied += r.satisfied ? 1 : 0;
    stopped += r.satisfied ? 0 : 1;
    violations += r.violated ? 1 : 0;
    bad_traces += r.checked ? 0 : 1;
    replans += r.replans;
    if (r.satisfied) executed += r.executed;
  }
};

std::uint64_t arg_u64(int argc, char** argv, const char* name, std::uint64_t fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == name) return std::strtoull(argv[i + 1], nullptr, 10);
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  for (int i = 1; i < argc; ++i) quick = quick || std::string(argv[i]) == "--quick";
  const std::size_t per_row = arg_u64(argc, argv, "--instances", quick ? 1 : 3);
  const std::size_t soak_runs = arg_u64(argc, argv, "--soak", quick ? 30 : 400);
  Budgets budgets;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--optimal-seconds")
      budgets.optimal_seconds = std::atof(argv[i + 1]);
  constexpr std::size_t random_seeds = 3;
  const auto began = bench::Clock::now();

  // Claim 1.
  std::printf(
      "Claim 1: executed makespan (ticks, the grid world's executor, no delays) on seeded 100x100 "
      "grids\n(10-20 %% obstacles), %zu instance(s) per row; random: mean of %zu seeds; default: "
      "plan::Anytime{} (%.0f ms / %zu plans);\noptimal: plan::Optimal, %.1f s / %zu nodes, seeded "
      "with greedy (proven: the search finished within it)\n\n",
      per_row, random_seeds, 1000.0 * plan::Anytime{}.max_seconds, plan::Anytime{}.max_rollouts,
      budgets.optimal_seconds, plan::Optimal{}.max_nodes);
  std::printf(
      "gap%%: the default's executed makespan over optimal's, mean of the row (worst%%: its worst "
      "instance;\npgap%%: the same on the planned makespans); save%%: the default's saving over "
      "random; def_ms,\nopt_ms: planning wall time\n\n");
  std::printf("%-9s %6s %8s %8s %8s %8s %7s %7s %7s %7s %7s %7s %7s\n", "pattern", "robots",
              "random", "greedy", "default", "optimal", "gap%", "worst%", "pgap%", "save%",
              "proven", "def_ms", "opt_ms");
  std::vector<Pattern> pats = patterns();
  struct Instance {
    std::string name;
    std::unique_ptr<Scenario> scenario;
  };
  std::vector<Instance> instances;
  double all_r = 0, all_g = 0, all_d = 0, all_o = 0, worst_gap = 0, sum_gap = 0, sum_pgap = 0,
         worst_pgap = 0, sum_ggap = 0, sum_drift = 0, sum_d_planned = 0;
  std::string worst_name;
  std::size_t counted = 0, proven_all = 0, optimal_all = 0;
  for (std::size_t pi = 0; pi < pats.size(); ++pi)
    for (std::size_t robots : {std::size_t{2}, std::size_t{4}, std::size_t{6}, std::size_t{8}}) {
      const Pattern& pat = pats[pi];
      double mr = 0, mg = 0, md = 0, mo = 0, gap = 0, worst = -1e9, pgap = 0, dms = 0, oms = 0;
      std::size_t n = 0, proven = 0, tried = 0;
      std::string notes;
      for (std::size_t k = 0; k < per_row; ++k) {
        const std::uint64_t seed = 1 + 10 * robots + 1000 * k + 100000 * pi;
        const Grid g = random_grid(100, 100, 0.10 + 0.01 * static_cast<double>(seed % 11), seed);
        auto s = make_scenario(g, pat, robots, false, seed * 31 + 7);
        char name[64];
        std::snprintf(name, sizeof name, "%s/%zu/#%zu", pat.name, robots, k + 1);
        ++tried;
        double rsum = 0;
        std::size_t rn = 0;
        std::string failed;
        for (std::uint64_t r = 0; r < random_seeds; ++r) {
          const Run x = run_one(*s, Strategy::random, seed * 100 + r, budgets);
          if (x.satisfied && x.checked) {
            rsum += x.executed;
            ++rn;
          } else if (failed.empty()) {
            failed = std::string("random: ") + (x.failure.empty() ? "?" : x.failure);
          }
        }
        const Run gr = run_one(*s, Strategy::greedy, seed, budgets);
        const Run de = run_one(*s, Strategy::anytime, seed, budgets);
        const Run op = run_one(*s, Strategy::optimal, seed, budgets);
        for (const Run* x : {&gr, &de, &op})
          if (failed.empty() && !(x->satisfied && x->checked))
            failed = std::string(x == &gr   ? "greedy"
                                 : x == &de ? "default"
                                            : "optimal") +
                     ": " + x->failure;
        if (!failed.empty() || rn == 0) {
          notes += std::string("  ") + name + " not counted: " + failed + "\n";
          instances.push_back({name, std::move(s)});
          continue;
        }
        const double ig = 100.0 * (de.executed - op.executed) / std::max(1.0, op.executed);
        const double ipg = 100.0 * (de.planned_makespan - op.planned_makespan) /
                           std::max(1.0, op.planned_makespan);
        mr += rsum / static_cast<double>(rn);
        mg += gr.executed;
        md += de.executed;
        mo += op.executed;
        gap += ig;
        pgap += ipg;
        dms += de.plan_ms;
        oms += op.plan_ms;
        worst = std::max(worst, ig);
        if (counted == 0 || ig > worst_gap) {
          worst_gap = ig;
          worst_name = name;
        }
        worst_pgap = std::max(worst_pgap, ipg);
        sum_gap += ig;
        sum_pgap += ipg;
        sum_ggap += 100.0 * (gr.executed - op.executed) / std::max(1.0, op.executed);
        sum_drift += de.executed - de.planned_makespan;
        sum_d_planned += de.planned_makespan;
        all_r += rsum / static_cast<double>(rn);
        all_g += gr.executed;
        all_d += de.executed;
        all_o += op.executed;
        proven += op.proven ? 1 : 0;
        ++n;
        ++counted;
        instances.push_back({name, std::move(s)});
      }
      proven_all += proven;
      optimal_all += n;
      if (n == 0) {
        std::printf("%-9s %6zu   no instance counted (of %zu)\n", pat.name, robots, tried);
      } else {
        const double dn = static_cast<double>(n);
        std::printf(
            "%-9s %6zu %8.1f %8.1f %8.1f %8.1f %7.1f %7.1f %7.1f %7.1f %4zu/%-2zu %7.1f %7.1f\n",
            pat.name, robots, mr / dn, mg / dn, md / dn, mo / dn, gap / dn, worst, pgap / dn,
            100.0 * (mr - md) / mr, proven, n, dms / dn, oms / dn);
      }
      if (!notes.empty()) std::printf("%s", notes.c_str());
      std::fflush(stdout);
    }
  if (counted > 0) {
    const double c = static_cast<double>(counted);
    std::printf(
        "\n%zu of %zu instances counted; means: random %.1f, greedy %.1f, default %.1f, optimal "
        "%.1f\n"
        "default's gap to optimal (executed): %.2f %% on average, %.1f %% at worst (%s); goal <= 3 "
        "%% and <= 10 %%\n"
        "default's gap to optimal (planned):  %.2f %% on average, %.1f %% at worst\n"
        "greedy's gap to optimal (executed):  %.2f %% on average\n"
        "default's saving over random: %.1f %% (paper: 30 %%)\n"
        "optimal proven within its budget on %zu of %zu instances (the others: best plan at the "
        "budget)\n"
        "default, executed - planned makespan: %+.2f ticks per instance (planned mean %.1f)\n\n",
        counted, instances.size(), all_r / c, all_g / c, all_d / c, all_o / c, sum_gap / c,
        worst_gap, worst_name.c_str(), sum_pgap / c, worst_pgap, sum_ggap / c,
        100.0 * (all_r - all_d) / all_r, proven_all, optimal_all, sum_drift / c, sum_d_planned / c);
  }
  std::printf("(claim 1: %.0f s)\n\n", bench::ms_since(began) / 1000.0);
  std::fflush(stdout);

  // Claim 2.
  const auto began2 = bench::Clock::now();
  std::printf(
      "Claim 2: planning time of the default (plan::Anytime{}: budget %.0f ms wall, %zu plans; "
      "greedy's\nfirst plan is always completed) and of greedy, on 100x100 grids (15 %% "
      "obstacles); "
      "tasks: k\nsequences of 5 visits F(t1 & F(t2 & ...)) & ..., k = tasks / 5; ms per plan, mean "
      "of %d;\ncold: the world's first plan (distance fields computed in it), warm: a second one; "
      "cpu: process time\n\n",
      1000.0 * plan::Anytime{}.max_seconds, plan::Anytime{}.max_rollouts, quick ? 1 : 3);
  std::printf("%6s %6s %7s %9s %9s %9s %9s %9s %9s %9s\n", "robots", "tasks", "states", "greedy",
              "def cold", "def cpu", "def warm", "def cpu", "greedy_ms", "default_ms");
  std::printf("%6s %6s %7s %9s %9s %9s %9s %9s %9s %9s\n", "", "", "", "makespan", "wall", "",
              "wall", "", "(warm)", "makespan");
  for (const auto& [robots, tasks] : std::vector<std::pair<std::size_t, std::size_t>>{
           {10, 10}, {50, 10}, {10, 20}, {20, 20}, {50, 20}}) {
    std::string task;
    std::vector<std::string> names;
    for (std::size_t q = 0; q < tasks / 5; ++q) {
      std::string seq;
      for (std::size_t k = 5; k-- > 0;) {
        char nm[32];
        std::snprintf(nm, sizeof nm, "t%zu_%zu", q, k);
        names.push_back(nm);
        seq = seq.empty() ? std::string(nm) : std::string(nm) + " & F(" + seq + ")";
      }
      task += (task.empty() ? "" : " & ") + std::string("F(") + seq + ")";
    }
    Pattern pat{"scale", "", names, {}};
    const int reps = quick ? 1 : 3;
    double gm = 0, cold = 0, cold_cpu = 0, warm = 0, warm_cpu = 0, gwarm = 0, dm = 0;
    std::size_t states = 0;
    for (int rep = 0; rep < reps; ++rep) {
      const std::uint64_t seed = 500 + static_cast<std::uint64_t>(rep);
      const Grid g = random_grid(100, 100, 0.15, seed);
      auto s = make_scenario(g, pat, robots, false, seed);
      s->task = task;
      s->task_formula = ltl::parse(task);
      const automata::Dfa dfa = automata::to_dfa(*s->task_formula);
      dfa.graph();  // the DFA's own construction (its edge graph), not planning
      states = dfa.num_states();
      const GridWorld world(*s);
      const plan::Planner planner(world);
      auto t0 = bench::Clock::now();
      auto c0 = std::clock();
      const auto p = planner.plan(dfa, plan::Anytime{});
      cold += bench::ms_since(t0);
      cold_cpu += bench::cpu_ms_since(c0);
      t0 = bench::Clock::now();
      c0 = std::clock();
      const auto p2 = planner.plan(dfa, plan::Anytime{});
      warm += bench::ms_since(t0);
      warm_cpu += bench::cpu_ms_since(c0);
      t0 = bench::Clock::now();
      const auto pg = planner.plan(dfa, plan::Greedy{});
      gwarm += bench::ms_since(t0);
      if (!p || !p2 || !pg) std::printf("  (no plan: %s)\n", p.failure.c_str());
      gm += pg.makespan;
      dm += p2.makespan;
    }
    const double dr = static_cast<double>(reps);
    std::printf("%6zu %6zu %7zu %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f\n", robots, tasks, states,
                gm / dr, cold / dr, cold_cpu / dr, warm / dr, warm_cpu / dr, gwarm / dr, dm / dr);
    std::fflush(stdout);
  }
  std::printf("(claim 2: %.0f s; goal: the default under 50 ms at 50 robots and 20 tasks)\n\n",
              bench::ms_since(began2) / 1000.0);

  // Claim 3.
  const auto began3 = bench::Clock::now();
  const plan::Disturbances model = plan::Disturbances::parse_delays("0.05:5");
  std::printf(
      "Claim 3: violations under delays: the %zu instances of claim 1, every planner, delays "
      "0.05:5\n(%s; seeded per run), replanning as `tandem simulate` does\n\n",
      instances.size(), model.describe().c_str());
  std::printf("%-8s %6s %9s %8s %10s %10s %8s %9s\n", "planner", "runs", "satisfied", "stopped",
              "violations", "bad traces", "replans", "makespan");
  Tally total;
  std::vector<std::string> stops;
  for (Strategy st : {Strategy::random, Strategy::greedy, Strategy::anytime, Strategy::optimal}) {
    Tally t;
    for (std::size_t k = 0; k < instances.size(); ++k) {
      plan::Disturbances d = model;
      d.seed = 7000 + k;
      const Run r = run_one(*instances[k].scenario, st, 40 + k, budgets, d);
      t.add(r);
      total.add(r);
      if (r.planned && !r.satisfied)
        stops.push_back(std::string(strategy_name(st)) + " " + instances[k].name + ": " +
                        r.failure);
    }
    std::printf("%-8s %6zu %9zu %8zu %10zu %10zu %8zu %9.1f\n", strategy_name(st), t.runs,
                t.satisfied, t.stopped, t.violations, t.bad_traces, t.replans,
                t.satisfied == 0 ? 0.0 : t.executed / static_cast<double>(t.satisfied));
    std::fflush(stdout);
  }
  for (const auto& s : stops) std::printf("  stopped: %s\n", s.c_str());
  std::printf("violations: %zu of %zu runs (goal 0); %.0f s\n\n", total.violations, total.runs,
              bench::ms_since(began3) / 1000.0);

  // Claim 4.
  const auto began4 = bench::Clock::now();
  std::printf(
      "Claim 4: soak, %zu seeded scenarios (20-40 cells square, 6-14 %% obstacles, 1-5 robots, a "
      "human in a third),\neight task shapes, every planner in turn; disturbances drawn per run: "
      "random stops P in 0-0.18\nfor 1-8 ticks, a robot at half speed (1 in 3), a task 1-5 ticks "
      "longer (1 in 3), the human at half pace\n\n",
      soak_runs);
  const std::vector<Pattern> shapes = {
      {"s1", "F a & F b & F c", {"a", "b", "c", "ws1", "ws2"}, {}},
      {"s2", "F(a & F(b & F c))", {"a", "b", "c", "ws1", "ws2"}, {}},
      {"s3", "F c & (!b U a) & (!c U b)", {"a", "b", "c", "ws1", "ws2"}, {}},
      {"s4", "F a & F b & G !c", {"a", "b", "c", "ws1", "ws2"}, {}},
      {"s5", "(F a | F b) & F c", {"a", "b", "c", "ws1", "ws2"}, {}},
      {"s6", "F(a & F b) & F(c & F b)", {"a", "b", "c", "ws1", "ws2"}, {}},
      {"s7",
       "F(w1 & F w2) & (!w2 U w1) & G !c",
       {"a", "b", "c", "ws1", "ws2"},
       {{"w1", {"ws1", 2}}, {"w2", {"ws2", 1}}}},
      {"s8", "F b & G(a -> F b) & F a & F w1", {"a", "b", "c", "ws1", "ws2"}, {{"w1", {"ws1", 3}}}},
  };
  Tally soak;
  std::vector<std::string> soak_stops;
  Budgets small = budgets;
  small.optimal_seconds = 0.5;
  for (std::size_t k = 0; k < soak_runs; ++k) {
    std::mt19937_64 rng(k * 1000003 + 11);
    const int side = 20 + static_cast<int>(rng() % 21);
    const Grid g = random_grid(side, side, 0.06 + 0.01 * static_cast<double>(rng() % 9), k + 1);
    const Pattern& pat = shapes[rng() % shapes.size()];
    const std::size_t robots = 1 + rng() % 5;
    const bool human = rng() % 3 == 0;
    auto s = make_scenario(g, pat, robots, human, rng());
    plan::Disturbances d;
    d.seed = k + 1;
    d.stops = {0.02 * static_cast<double>(rng() % 10), 1 + rng() % 8};
    if (rng() % 3 == 0) d.slowdowns.push_back({0, rng() % 10, 10 + rng() % 40, 0.5});
    if (!pat.jobs.empty() && rng() % 3 == 0)
      d.overruns.push_back({pat.jobs.begin()->first, 1 + rng() % 5});
    if (human && rng() % 2 == 0) d.human_pace = 0.5;
    const Strategy st = static_cast<Strategy>(k % 4);
    const Run r = run_one(*s, st, k + 1, small, d);
    soak.add(r);
    if (r.planned && (!r.satisfied || r.violated || !r.checked))
      soak_stops.push_back("run " + std::to_string(k) + " (" + pat.task + ", " + strategy_name(st) +
                           ", " + d.describe() + "): " + r.failure);
  }
  std::printf("%6s %9s %9s %8s %10s %10s %8s\n", "runs", "no plan", "satisfied", "stopped",
              "violations", "bad traces", "replans");
  std::printf("%6zu %9zu %9zu %8zu %10zu %10zu %8zu\n", soak.runs, soak.unplanned, soak.satisfied,
              soak.stopped, soak.violations, soak.bad_traces, soak.replans);
  for (const auto& s : soak_stops) std::printf("  %s\n", s.c_str());
  std::printf("(claim 4: %.0f s; all: %.0f s)\n", bench::ms_since(began4) / 1000.0,
              bench::ms_since(began) / 1000.0);
  return total.violations + soak.violations == 0 ? 0 : 1;
}
