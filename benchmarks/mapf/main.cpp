// SPDX-License-Identifier: MIT
/// \file bench_mapf: the motion layer alone on one-shot MAPF instances.
///
/// Instances: MovingAI `random-32-32-10` with its official scenario (the first k lines for
/// k robots) and seeded 100x100 random grids (10 % and 20 % obstacles) with seeded random
/// starts and goals, 10 to 100 robots. For prioritized planning (ours) and the CBS
/// baseline: solved instances, median and worst time, and sum of costs against the lower
/// bound (the sum of single-robot shortest paths). Every solution is validated.
///
/// usage: bench_mapf [--seeds N] [--cbs-budget MS] [--budget MS]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tandem_grid/distance.hpp"
#include "tandem_grid/grid.hpp"
#include "tandem_grid/mapf.hpp"

using namespace tandem::grid;

namespace {

struct Instance {
  std::string family;
  std::size_t robots;
  const Grid* grid;
  MapfProblem problem;
};

struct Row {
  std::size_t total = 0;
  std::size_t solved = 0;
  std::vector<double> ms;
  std::vector<double> cpu_ms;
  std::size_t cost = 0;
  std::size_t bound = 0;
};

MapfProblem random_problem(const Grid& g, std::size_t k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  MapfProblem p;
  std::vector<std::uint8_t> used_s(g.size(), 0);
  std::vector<std::uint8_t> used_g(g.size(), 0);
  // Keep starts and goals in the largest component so every goal is reachable.
  std::vector<std::uint8_t> best;
  std::size_t best_size = 0;
  std::vector<std::uint8_t> seen(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!g.free(i) || seen[i] != 0) continue;
    auto comp = reachable_mask(g, g.cell(i));
    std::size_t sz = 0;
    for (std::size_t j = 0; j < comp.size(); ++j)
      if (comp[j] != 0) {
        seen[j] = 1;
        ++sz;
      }
    if (sz > best_size) {
      best_size = sz;
      best = std::move(comp);
    }
  }
  while (p.starts.size() < k) {
    const std::size_t s = static_cast<std::size_t>(rng() % g.size());
    const std::size_t t = static_cast<std::size_t>(rng() % g.size());
    if (best[s] == 0 || best[t] == 0 || used_s[s] != 0 || used_g[t] != 0) continue;
    used_s[s] = used_g[t] = 1;
    p.starts.push_back(g.cell(s));
    p.goals.push_back(g.cell(t));
  }
  return p;
}

std::vector<std::pair<Cell, Cell>> read_scen(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // version 1
  std::vector<std::pair<Cell, Cell>> out;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string bucket, map;
    int w = 0, h = 0, sx = 0, sy = 0, gx = 0, gy = 0;
    double opt = 0;
    if (words >> bucket >> map >> w >> h >> sx >> sy >> gx >> gy >> opt)
      out.push_back({Cell{sx, sy}, Cell{gx, gy}});
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  long cbs_budget = 1000;
  long budget = 10000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::atoi(argv[i + 1]);
    if (a == "--cbs-budget") cbs_budget = std::atol(argv[i + 1]);
    if (a == "--budget") budget = std::atol(argv[i + 1]);
  }
  std::vector<Grid> grids;
  grids.reserve(64);
  std::vector<Instance> instances;
  const std::filesystem::path maps = std::filesystem::path(TANDEM_SHARED_DATA) / "maps";
  if (std::filesystem::exists(maps / "random-32-32-10.map")) {
    grids.push_back(load_movingai_map(maps / "random-32-32-10.map"));
    const auto scen = read_scen(maps / "random-32-32-10-random-1.scen");
    for (std::size_t k :
         {std::size_t{10}, std::size_t{20}, std::size_t{50}, std::size_t{80}, std::size_t{100}}) {
      if (scen.size() < k) break;
      Instance inst{"random-32-32-10 (scen)", k, &grids.back(), {}};
      for (std::size_t i = 0; i < k; ++i) {
        inst.problem.starts.push_back(scen[i].first);
        inst.problem.goals.push_back(scen[i].second);
      }
      instances.push_back(std::move(inst));
    }
  } else {
    std::printf("(no shared maps at %s: MovingAI rows skipped)\n", maps.string().c_str());
  }
  for (double density : {0.10, 0.20})
    for (int s = 1; s <= seeds; ++s) {
      grids.push_back(random_grid(100, 100, density, static_cast<std::uint64_t>(s)));
      for (std::size_t k : {std::size_t{10}, std::size_t{30}, std::size_t{50}, std::size_t{100}}) {
        const std::string fam = density < 0.15 ? "100x100 10% random" : "100x100 20% random";
        instances.push_back(
            {fam, k, &grids.back(),
             random_problem(grids.back(), k, static_cast<std::uint64_t>(s) * 1000 + k)});
      }
    }

  // Rows group the seeds of one family and robot count.
  std::stable_sort(instances.begin(), instances.end(), [](const Instance& a, const Instance& b) {
    return a.family != b.family ? a.family > b.family : a.robots < b.robots;
  });
  struct Method {
    const char* name;
    MapfResult (*solve)(const Grid&, const MapfProblem&, const MapfOptions&);
    long budget;
  };
  const Method methods[] = {{"prioritized", &solve_prioritized, budget},
                            {"cbs", &solve_cbs, cbs_budget}};
  std::printf("%-24s %6s %-12s %8s %10s %10s %10s %10s %8s\n", "instances", "robots", "method",
              "solved", "median_ms", "max_ms", "cpu_med_ms", "soc/lb", "gap_%");
  std::size_t invalid = 0;
  std::size_t i = 0;
  while (i < instances.size()) {
    std::size_t j = i;
    while (j < instances.size() && instances[j].family == instances[i].family &&
           instances[j].robots == instances[i].robots)
      ++j;
    for (const Method& m : methods) {
      Row row;
      for (std::size_t k = i; k < j; ++k) {
        MapfOptions o;
        o.time_budget = std::chrono::milliseconds(m.budget);
        const std::clock_t c0 = std::clock();
        const MapfResult r = m.solve(*instances[k].grid, instances[k].problem, o);
        row.cpu_ms.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
        ++row.total;
        row.ms.push_back(r.milliseconds);
        if (!r) continue;
        if (validate_solution(*instances[k].grid, instances[k].problem, r.paths)) {
          ++invalid;
          continue;
        }
        ++row.solved;
        row.cost += r.sum_of_costs;
        row.bound += r.lower_bound;
      }
      const double ratio =
          row.bound == 0 ? 0.0 : static_cast<double>(row.cost) / static_cast<double>(row.bound);
      std::printf("%-24s %6zu %-12s %4zu/%-3zu %10.2f %10.2f %10.2f %10.4f %8.2f\n",
                  instances[i].family.c_str(), instances[i].robots, m.name, row.solved, row.total,
                  median(row.ms), *std::max_element(row.ms.begin(), row.ms.end()),
                  median(row.cpu_ms), ratio, row.bound == 0 ? 0.0 : (ratio - 1.0) * 100.0);
      std::fflush(stdout);
    }
    i = j;
  }
  std::printf(
      "\nsoc/lb: sum of costs of the solved instances over the sum of single-robot shortest "
      "paths (a lower bound).\nmedian_ms/max_ms: wall clock; cpu_med_ms: process CPU time "
      "(robust when the machine is shared).\nBudgets: prioritized %ld ms, cbs %ld ms per instance; "
      "an "
      "unsolved instance counts its whole time.\nAnchors (same machine kind): EECBS ~20 ms for "
      "50 robots on 100x100 (optimal); LaCAM3 first solutions within 60 ms, +0-1.4 %% cost; "
      "libMultiRobotPlanning ECBS (w=1.3) 80-215 ms; its plain CBS hangs on some 10-robot "
      "instances.\n",
      budget, cbs_budget);
  if (invalid != 0) std::printf("INVALID SOLUTIONS: %zu\n", invalid);
  return invalid == 0 ? 0 : 1;
}
