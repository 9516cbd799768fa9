// SPDX-License-Identifier: MIT
#pragma once
/// \file The one validator of multi-agent paths, shared by every solver, test and benchmark.
///
/// A solution has one path per agent, all of one length, each beginning at its start and
/// ending at its goal; every step moves an agent to a free 4-neighbour or keeps it in place,
/// never into a cell forbidden to it and never faster than its speed; no two agents share a
/// cell at a step and no two swap cells between two steps.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "../grid.hpp"
#include "instance.hpp"
#include "problem.hpp"

namespace tandem::grid {

/// Why `paths` is not a solution of `problem`, or nullopt when it is one.
std::optional<std::string> validate_solution(const Grid& grid, const MapfProblem& problem,
                                             const std::vector<Path>& paths);

// Implementation

inline std::optional<std::string> validate_solution(const Grid& grid, const MapfProblem& p,
                                                    const std::vector<Path>& paths) {
  if (paths.size() != p.starts.size() || paths.size() != p.goals.size())
    return "wrong number of paths";
  const auto mask_ok = [&](std::size_t i) {
    const auto& m = p.forbidden_of(i);
    return m.empty() || m.size() == grid.size();
  };
  std::size_t len = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Path& path = paths[i];
    const std::string who = detail::agent_name(i);
    if (path.empty()) return who + ": empty path";
    if (i == 0) len = path.size();
    if (path.size() != len) return who + ": paths of different lengths";
    if (path.front() != p.starts[i]) return who + ": does not begin at its start";
    if (path.back() != p.goals[i]) return who + ": does not end at its goal";
    if (!mask_ok(i)) return who + ": its forbidden mask has the wrong size";
    for (std::size_t t = 0; t < path.size(); ++t) {
      if (!grid.free(path[t])) return who + ": on an obstacle at step " + std::to_string(t);
      if (t > 0 && !adjacent_or_same(path[t - 1], path[t]))
        return who + ": jumps at step " + std::to_string(t);
      if (t > 0 && path[t] != path[t - 1] && !p.forbidden_of(i).empty() &&
          p.forbidden_of(i)[grid.index(path[t])] != 0)
        return who + ": enters a forbidden cell at step " + std::to_string(t);
      if (t > 0 && path[t] != path[t - 1] && !p.may_move(i, t - 1))
        return who + ": moves faster than its speed at step " + std::to_string(t);
    }
  }
  // Who stands where, at step t and at step t - 1: by cell index, only the agents' cells
  // (a vector of the whole map took eight bytes a cell).
  std::unordered_map<std::size_t, std::uint32_t> now, before;
  now.reserve(2 * paths.size());
  before.reserve(2 * paths.size());
  for (std::size_t t = 0; t < len; ++t) {
    now.clear();
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const auto [it, fresh] = now.emplace(grid.index(paths[i][t]), static_cast<std::uint32_t>(i));
      if (!fresh)
        return detail::agent_name(i) + " and " + detail::agent_name(it->second) + " share " +
               to_string(paths[i][t]) + " at step " + std::to_string(t);
    }
    if (t > 0) {
      for (std::size_t i = 0; i < paths.size(); ++i) {
        if (paths[i][t] == paths[i][t - 1]) continue;
        // Who stood at step t - 1 where agent i stands at step t? Did it go where i was?
        const auto it = before.find(grid.index(paths[i][t]));
        if (it == before.end()) continue;
        const std::uint32_t j = it->second;
        if (j != i && paths[j][t] == paths[i][t - 1])
          return detail::agent_name(i) + " and " + detail::agent_name(j) +
                 " swap cells between steps " + std::to_string(t - 1) + " and " + std::to_string(t);
      }
    }
    now.swap(before);
  }
  return std::nullopt;
}

}  // namespace tandem::grid
