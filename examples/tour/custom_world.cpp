// SPDX-License-Identifier: MIT
/// \file Plug in a World of your own: a corridor of cells with two robots. A class models
/// tandem::plan::World when it has these members (see tandem/plan/concepts.hpp); leave one
/// out and the compiler says which.
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/plan.hpp>

struct Corridor {
  using Place = int;  // a cell index along the corridor

  std::size_t agent_count() const { return 2; }
  std::string agent_name(std::size_t i) const { return i == 0 ? "west" : "east"; }
  bool is_human(std::size_t) const { return false; }
  Place start(std::size_t i) const { return i == 0 ? 0 : 29; }
  std::vector<std::string> propositions() const { return {"charger", "shelf", "hot"}; }
  std::vector<tandem::plan::Target<Place>> targets(std::string_view p) const {
    if (p == "charger") return {{3, 2.0}};
    if (p == "shelf") return {{24, 1.0}};
    return {};
  }
  bool can_do(std::size_t, std::string_view) const { return true; }
  double travel_cost(std::size_t, Place x, Place y) const { return std::abs(x - y); }
  // Cells 26 and 27 are a hot zone: "hot" is true while a robot stands there.
  std::vector<std::string> regions_at(Place x) const {
    if (x == 26 || x == 27) return {"hot"};
    return {};
  }
  // Optional: travel that keeps out of the named regions (here a corridor cannot go around).
  double travel_cost(std::size_t i, Place x, Place y, const std::vector<std::string>& avoid) const {
    const bool avoid_hot = std::find(avoid.begin(), avoid.end(), "hot") != avoid.end();
    const bool crosses = std::min(x, y) <= 27 && std::max(x, y) >= 26;
    if (avoid_hot && crosses) return std::numeric_limits<double>::infinity();
    return travel_cost(i, x, y);
  }
};
static_assert(tandem::plan::World<Corridor>);

int main() {
  using namespace tandem;
  const Corridor corridor;
  const auto dfa = automata::to_dfa(ltl::parse("F(shelf & F charger) & G !hot"));
  plan::Planner planner(corridor);
  const auto plan = planner.plan(dfa, plan::Greedy{});
  if (!plan) {
    std::cerr << "no plan: " << plan.failure << "\n";
    return 1;
  }
  for (const auto& step : plan.steps) {
    for (const auto& job : step.assignments)
      std::cout << "t=" << step.time << " " << corridor.agent_name(job.agent) << " makes "
                << job.proposition << " true at cell " << job.place << "\n";
    for (const auto& f : step.forbidden) std::cout << "   (must not become true: " << f << ")\n";
  }
  std::cout << "custom_world: makespan " << plan.makespan << "\n";
  // The east robot is fenced in by the hot zone: the west robot does everything.
  for (const auto& step : plan.steps)
    for (const auto& job : step.assignments)
      if (job.agent != 0) return 1;
  return 0;
}
