// SPDX-License-Identifier: MIT
#pragma once
/// \file Seeded target regions on a grid, a free cell apart from each other, for the
/// whole-run tests, bench_plan and bench_simulate.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "tandem_grid/grid.hpp"
#include "tandem_grid/scenario.hpp"

namespace tandem::testing {

/// The `side` x `side` square with top-left cell `corner`, clipped at the map's edge.
inline grid::Rect square_from(const grid::Grid& g, grid::Cell corner, int side) {
  return {corner.x, corner.y, std::min(g.width() - 1, corner.x + side - 1),
          std::min(g.height() - 1, corner.y + side - 1)};
}

/// Whether no cell of `r`, nor of the ring of cells around it, is marked in `taken`.
inline bool clear_around(const grid::Grid& g, const grid::Rect& r,
                         const std::vector<std::uint8_t>& taken) {
  for (int y = r.y0 - 1; y <= r.y1 + 1; ++y)
    for (int x = r.x0 - 1; x <= r.x1 + 1; ++x)
      if (g.in_bounds(grid::Cell{x, y}) && taken[g.index(grid::Cell{x, y})] != 0) return false;
  return true;
}

/// Marks `r` and the ring of cells around it in `taken`: a later region keeps a cell away.
inline void mark_around(const grid::Grid& g, const grid::Rect& r,
                        std::vector<std::uint8_t>& taken) {
  for (int y = r.y0 - 1; y <= r.y1 + 1; ++y)
    for (int x = r.x0 - 1; x <= r.x1 + 1; ++x)
      if (g.in_bounds(grid::Cell{x, y})) taken[g.index(grid::Cell{x, y})] = 1;
}

/// A 3x3 rectangle (clipped at the map's edge) around a random cell of `component` (a mask
/// by index, e.g. grid::largest_free_component) that overlaps no cell of `taken`; the
/// rectangle is then marked in `taken` with `mark_around`. Empty when `tries` random cells
/// gave no room.
inline std::optional<grid::Rect> random_region(const grid::Grid& g,
                                               const std::vector<std::uint8_t>& component,
                                               std::vector<std::uint8_t>& taken,
                                               std::mt19937_64& rng, int tries = 10000) {
  using grid::Cell;
  for (int t = 0; t < tries; ++t) {
    const Cell c = g.cell(static_cast<std::size_t>(rng() % g.size()));
    if (component[g.index(c)] == 0) continue;
    const grid::Rect r{std::max(0, c.x - 1), std::max(0, c.y - 1), std::min(g.width() - 1, c.x + 1),
                       std::min(g.height() - 1, c.y + 1)};
    bool clash = false;
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) clash = clash || taken[g.index(Cell{x, y})] != 0;
    if (clash) continue;
    mark_around(g, r, taken);
    return r;
  }
  return std::nullopt;
}

}  // namespace tandem::testing
