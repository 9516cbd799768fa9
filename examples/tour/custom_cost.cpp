// SPDX-License-Identifier: MIT
/// \file Plan on a road map with a cost function of your own: the weighted terms that come
/// with the library, plus a lambda that keeps the old robot for when it is really needed.
#include <iostream>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/plan.hpp>

int main() {
  using namespace tandem;
  plan::GraphWorld world;
  const auto dock = world.add_place("dock");
  const auto a = world.add_place("shelf_a");
  const auto b = world.add_place("shelf_b");
  const auto desk = world.add_place("desk");
  world.add_road(dock, a, 4);
  world.add_road(dock, b, 6);
  world.add_road(a, desk, 3);
  world.add_road(b, desk, 2);
  world.add_agent("new_robot", dock);
  world.add_agent("old_robot", dock);
  world.add_target("pick_a", a, 1);
  world.add_target("pick_b", b, 1);
  world.add_target("deliver", desk, 1);

  // A user's term: every task given to the old robot costs 5 more.
  auto spare_the_old_robot = plan::term([](const plan::StepView<plan::GraphWorld>& step) {
    double extra = 0;
    for (const auto& job : step.assignments)
      if (step.world.agent_name(job.agent) == "old_robot") extra += 5;
    return extra;
  });
  auto cost = 1.0 * plan::makespan() + 0.3 * plan::travel() + 1.0 * spare_the_old_robot;

  const auto dfa = automata::to_dfa(ltl::parse("F(pick_a & F deliver) & F(pick_b & F deliver)"));
  plan::Planner planner(world, cost);
  const auto plan = planner.plan(dfa, plan::Greedy{});
  if (!plan) {
    std::cerr << "no plan: " << plan.failure << "\n";
    return 1;
  }
  for (const auto& step : plan.steps)
    for (const auto& job : step.assignments)
      std::cout << "t=" << step.time << " " << world.agent_name(job.agent) << " " << job.proposition
                << "\n";
  std::cout << "custom_cost: makespan " << plan.makespan << ", travel " << plan.travel
            << ", accepted by the DFA: " << (plan::check_plan(dfa, plan) ? "yes" : "no") << "\n";
  return plan::check_plan(dfa, plan) ? 0 : 1;
}
