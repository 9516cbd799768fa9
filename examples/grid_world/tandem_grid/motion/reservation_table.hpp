// SPDX-License-Identifier: MIT
#pragma once
/// \file The paths planned so far, by cell: who is where at which step (prioritized planning
/// and large-neighbourhood search plan each agent against it).
///
/// An agent that has reached the end of its path is parked there for ever after. A move
/// of another agent is blocked when its target cell is taken at the next step or when it
/// would swap cells with someone.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "instance.hpp"

namespace tandem::grid::detail {

class ReservationTable {
 public:
  explicit ReservationTable(std::size_t cells)
      : page_of_((cells + page_cells - 1) / page_cells, none) {}

  /// Who is at `cell` at step `t` (none: nobody).
  std::uint32_t occupant(std::uint32_t cell, std::uint32_t t) const {
    const Slot* s = slot(cell);
    if (s == nullptr) return none;
    if (s->parked_agent != none && t >= s->parked_since) return s->parked_agent;
    const auto& v = s->at;
    auto it = std::lower_bound(v.begin(), v.end(), Entry{t, 0}, earlier);
    return it != v.end() && it->first == t ? it->second : none;
  }
  /// May an agent not move from u at step t to v at step t + 1 (u == v: wait)?
  bool blocked(std::uint32_t u, std::uint32_t v, std::uint32_t t) const {
    if (occupant(v, t + 1) != none) return true;
    if (u != v) {
      const std::uint32_t other = occupant(v, t);
      if (other != none && occupant(u, t + 1) == other) return true;
    }
    return false;
  }
  /// The first step from which nobody passes through `cell` any more (none if parked).
  std::uint32_t free_from(std::uint32_t cell) const {
    const Slot* s = slot(cell);
    if (s == nullptr) return 0;
    if (s->parked_agent != none) return none;
    return s->at.empty() ? 0 : s->at.back().first + 1;
  }
  /// (step, agent) of everyone passing through `cell`, by step.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& passes(std::uint32_t cell) const {
    static const std::vector<Entry> nobody;
    const Slot* s = slot(cell);
    return s == nullptr ? nobody : s->at;
  }
  /// The step from which someone rests in `cell` for ever (none: nobody).
  std::uint32_t parked_from(std::uint32_t cell) const {
    const Slot* s = slot(cell);
    return s != nullptr && s->parked_agent != none ? s->parked_since : none;
  }
  /// The agents that pass through or rest in `cell`, at any step, each once.
  void visitors(std::uint32_t cell, std::vector<std::uint32_t>& out) const {
    out.clear();
    const Slot* s = slot(cell);
    if (s == nullptr) return;
    for (const auto& entry : s->at)
      if (std::find(out.begin(), out.end(), entry.second) == out.end()) out.push_back(entry.second);
    if (s->parked_agent != none && std::find(out.begin(), out.end(), s->parked_agent) == out.end())
      out.push_back(s->parked_agent);
  }
  /// One more than the last step of any reserved path.
  std::uint32_t horizon() const noexcept { return horizon_; }
  /// Pages of cells in use (each `page_cells` cells), for the memory figures.
  std::size_t pages() const noexcept { return pages_.size() - free_pages_.size(); }

  void reserve(std::uint32_t agent, const std::vector<std::uint32_t>& path) {
    // Trailing waits at the goal are the parking, not entries.
    std::size_t end = path.size() - 1;
    while (end > 0 && path[end - 1] == path.back()) --end;
    for (std::size_t t = 0; t < end; ++t) {
      auto& v = touch(path[t]).at;
      const Entry e{static_cast<std::uint32_t>(t), agent};
      if (v.empty() || v.back().first < e.first) {
        v.push_back(e);
      } else {
        v.insert(std::upper_bound(v.begin(), v.end(), e, earlier), e);
      }
    }
    Slot& last = touch(path.back());
    last.parked_agent = agent;
    last.parked_since = static_cast<std::uint32_t>(end);
    horizon_ = std::max(horizon_, static_cast<std::uint32_t>(end + 1));
  }
  /// Takes back what `reserve(agent, path)` entered (the horizon stays).
  void release(std::uint32_t agent, const std::vector<std::uint32_t>& path) {
    for (std::uint32_t c : path) {
      Slot* s = slot(c);
      if (s == nullptr) continue;
      auto& v = s->at;
      v.erase(std::remove_if(v.begin(), v.end(), [&](const auto& e) { return e.second == agent; }),
              v.end());
    }
    if (Slot* s = slot(path.back()); s != nullptr && s->parked_agent == agent) {
      s->parked_agent = none;
      s->parked_since = none;
    }
  }
  void clear() {
    for (const std::uint32_t p : used_) {
      for (Slot& s : pages_[page_of_[p]]) {
        s.at.clear();  // keeps its capacity for the next attempt
        s.parked_agent = none;
        s.parked_since = none;
      }
      free_pages_.push_back(page_of_[p]);
      page_of_[p] = none;
    }
    used_.clear();
    horizon_ = 0;
  }

 private:
  using Entry = std::pair<std::uint32_t, std::uint32_t>;  // step, agent
  /// What one cell holds.
  struct Slot {
    std::vector<Entry> at;  ///< sorted by step
    std::uint32_t parked_agent = none;
    std::uint32_t parked_since = none;
  };
  /// Cells are kept in pages of this many consecutive cells, made when a path first enters
  /// one: four bytes a page of the map, and a page's slots only where paths go (a vector
  /// per cell of the whole map took 24 bytes a cell, 2.4 GB on a 10,000 x 10,000 map).
  static constexpr std::size_t page_cells = 16;
  using Page = std::array<Slot, page_cells>;

  static bool earlier(const Entry& a, const Entry& b) { return a.first < b.first; }
  const Slot* slot(std::uint32_t cell) const {
    const std::uint32_t p = page_of_[cell / page_cells];
    return p == none ? nullptr : &pages_[p][cell % page_cells];
  }
  Slot* slot(std::uint32_t cell) {
    const std::uint32_t p = page_of_[cell / page_cells];
    return p == none ? nullptr : &pages_[p][cell % page_cells];
  }
  Slot& touch(std::uint32_t cell) {
    std::uint32_t& p = page_of_[cell / page_cells];
    if (p == none) {
      used_.push_back(static_cast<std::uint32_t>(cell / page_cells));
      if (!free_pages_.empty()) {
        p = free_pages_.back();
        free_pages_.pop_back();
      } else {
        p = static_cast<std::uint32_t>(pages_.size());
        pages_.emplace_back();
      }
    }
    return pages_[p][cell % page_cells];
  }

  std::vector<std::uint32_t> page_of_;  ///< by cell / page_cells: index in pages_, or none
  std::deque<Page> pages_;              ///< a deque: slots do not move when pages are added
  std::vector<std::uint32_t> free_pages_;
  std::vector<std::uint32_t> used_;  ///< the entries of page_of_ set, for clear()
  std::uint32_t horizon_ = 0;
};

}  // namespace tandem::grid::detail
