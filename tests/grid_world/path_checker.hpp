// SPDX-License-Identifier: MIT
#pragma once
/// \file An independent checker of multi-agent paths on a grid (test utility).
///
/// Written from the rules alone, with none of the solver's code: each step moves each agent
/// to a 4-neighbour or keeps it in place; no two agents share a cell; no two swap; nobody
/// stands on an obstacle or enters a forbidden cell; every path starts at its start and
/// ends at its goal.

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace tandem::testing {

struct XY {
  int x = 0;
  int y = 0;
  friend auto operator<=>(const XY&, const XY&) = default;
};

/// Returns "" when the paths obey the rules, else the first broken rule.
/// `blocked(x, y)` / `forbidden(x, y)`: obstacle / forbidden cell; `w` x `h` the map.
template <class Blocked, class Forbidden>
std::string check_paths(int w, int h, Blocked&& blocked, Forbidden&& forbidden,
                        const std::vector<std::vector<XY>>& paths, const std::vector<XY>& starts,
                        const std::vector<XY>& goals) {
  if (paths.size() != starts.size()) return "path count";
  std::size_t len = 0;
  for (const auto& p : paths) len = std::max(len, p.size());
  auto at = [&](std::size_t i, std::size_t t) {
    return t < paths[i].size() ? paths[i][t] : paths[i].back();
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (paths[i].empty()) return "empty path " + std::to_string(i);
    if (paths[i].front() != starts[i]) return "start of " + std::to_string(i);
    if (paths[i].back() != goals[i]) return "goal of " + std::to_string(i);
  }
  for (std::size_t t = 0; t < len; ++t) {
    std::set<XY> seen;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const XY c = at(i, t);
      const std::string where = "agent " + std::to_string(i) + " step " + std::to_string(t);
      if (c.x < 0 || c.y < 0 || c.x >= w || c.y >= h) return where + ": off the map";
      if (blocked(c.x, c.y)) return where + ": obstacle";
      if (!seen.insert(c).second) return where + ": shared cell";
      if (t > 0) {
        const XY p = at(i, t - 1);
        if (std::abs(p.x - c.x) + std::abs(p.y - c.y) > 1) return where + ": not a 4-move";
        if (p != c && forbidden(c.x, c.y)) return where + ": entered a forbidden cell";
        for (std::size_t j = 0; j < paths.size(); ++j)
          if (j != i && p != c && at(j, t - 1) == c && at(j, t) == p) return where + ": swap";
      }
    }
  }
  return "";
}

}  // namespace tandem::testing
