// SPDX-License-Identifier: MIT
// Must NOT compile: a World without targets(proposition). The test checks that the error
// names the concept and the missing member, in one readable line.
#include <tandem/plan/planner.hpp>

#include "support/archetypes.hpp"

int main() {
  const tandem::testing::WorldWithoutTargets world{};
  tandem::plan::Planner<tandem::testing::WorldWithoutTargets> planner{world};
  return static_cast<int>(planner.world().agent_count());
}
