// SPDX-License-Identifier: MIT
#pragma once
/// \file The executor's motion plan in force (simulate.hpp), executed by its dependencies as
/// an action dependency graph (Hönig et al. 2019): an agent moves into a cell only after
/// every agent planned to pass it earlier has left it, so an agent held up (a delay, the
/// shield) holds up exactly those behind it and nobody collides, whatever the timing.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "grid.hpp"
#include "mapf.hpp"

namespace tandem::grid::detail {

/// The motion plan in force, executed by its dependencies.
class MotionSchedule {
 public:
  void reset(std::vector<Path> paths, const Grid& g) {
    paths_ = std::move(paths);
    index_.assign(paths_.size(), 0);
    visits_.clear();
    for (std::size_t i = 0; i < paths_.size(); ++i) {
      const Path& p = paths_[i];
      for (std::size_t k = 0; k < p.size();) {
        std::size_t e = k;
        while (e + 1 < p.size() && p[e + 1] == p[k]) ++e;
        visits_[g.index(p[k])].push_back({i, k, e});
        k = e + 1;
      }
    }
  }
  bool empty() const { return paths_.empty(); }
  void clear() { paths_.clear(); }
  /// Has agent i a further planned step (a move or a planned wait)?
  bool more(std::size_t i) const { return index_[i] + 1 < paths_[i].size(); }
  Cell next(std::size_t i) const {
    return paths_[i][std::min(index_[i] + 1, paths_[i].size() - 1)];
  }
  /// The agents that must leave cell `c` (by the plan) before agent i may enter it at its
  /// next step: nullopt when it may, given who leaves this tick (`leaving[j]`: j's move out
  /// of its cell happens this tick).
  std::optional<std::size_t> waits_for(std::size_t i, const Grid& g,
                                       const std::vector<char>& leaving) const {
    const Cell c = next(i);
    auto it = visits_.find(g.index(c));
    if (it == visits_.end()) return std::nullopt;
    const std::size_t when = index_[i] + 1;
    for (const Visit& v : it->second) {
      if (v.agent == i || v.first >= when) continue;  // later visits wait for i
      const std::size_t at = index_[v.agent];
      if (at > v.last) continue;                            // gone
      if (at == v.last && leaving[v.agent] != 0) continue;  // leaving now
      return v.agent;
    }
    return std::nullopt;
  }
  void advance(std::size_t i) {
    if (more(i)) ++index_[i];
  }
  /// Did every agent reach the end of its path?
  bool finished() const {
    for (std::size_t i = 0; i < paths_.size(); ++i)
      if (more(i)) return false;
    return true;
  }

 private:
  struct Visit {
    std::size_t agent, first, last;  // path indices of one stay in the cell
  };
  std::vector<Path> paths_;
  std::vector<std::size_t> index_;
  std::unordered_map<std::size_t, std::vector<Visit>> visits_;
};

}  // namespace tandem::grid::detail
