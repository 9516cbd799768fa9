// SPDX-License-Identifier: MIT
#pragma once
/// \file For the tests of the motion layer: `independent_check`, a solver's paths read by the
/// independent path checker (tests/grid_world/path_checker.hpp), and `MapCase`, a seeded map
/// to solve with its number of agents.

#include <cstddef>
#include <string>
#include <vector>

#include "grid_world/path_checker.hpp"
#include "tandem_grid/grid.hpp"
#include "tandem_grid/mapf.hpp"

namespace tandem::testing {

/// A seeded map of one kind ("rooms", "corridors", ...) and the number of agents it is run
/// with.
struct MapCase {
  const char* name;
  grid::Grid grid;
  std::size_t agents;
};

/// The independent checker's verdict on `r`'s paths for `p` on `g` ("" when the paths obey
/// the rules, else the first broken rule).
inline std::string independent_check(const grid::Grid& g, const grid::MapfProblem& p,
                                     const grid::MapfResult& r) {
  using grid::Cell;
  std::vector<std::vector<XY>> paths;
  for (const auto& path : r.paths) {
    paths.emplace_back();
    for (Cell c : path) paths.back().push_back({c.x, c.y});
  }
  std::vector<XY> s, e;
  for (Cell c : p.starts) s.push_back({c.x, c.y});
  for (Cell c : p.goals) e.push_back({c.x, c.y});
  return check_paths(
      g.width(), g.height(),
      [&](int x, int y) {
        return !g.free(Cell{x, y});
      },
      [&](int x, int y) {
        return !p.forbidden.empty() && p.forbidden[g.index(Cell{x, y})] != 0;
      },
      paths, s, e);
}

}  // namespace tandem::testing
