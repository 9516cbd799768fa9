// SPDX-License-Identifier: MIT
#pragma once
/// \file Keeping an automaton construction within its budgets (the `max_*` members of
/// options.hpp's `DfaOptions`), and reporting the progress of a long one.
///
/// A construction (to_dfa, and the products and minimizations it runs) is bounded by the
/// states it explores, the decision-diagram nodes it holds, the memory of its tables and
/// its wall time; every budget is checked inside the work of a single state too, not only
/// between states, so that one huge derivative cannot run past it. When one runs out, a
/// `BudgetError` (errors.hpp) says which (`resource()`), its limit, and the option that
/// raises it.
/// The same checks call a progress callback once the construction runs past a second.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/automata/errors.hpp>
#include <tandem/automata/options.hpp>
#include <tandem/config.hpp>

namespace tandem::automata::detail {

/// Thrown by the tracker when the work of one derivative passes its soft limit (the
/// construction then switches to a slower way that counts states as it finds them).
struct SoftLimitReached {};

/// Checks the budgets of a DfaOptions during a construction. Node stores call `on_nodes()` every
/// `check_period` nodes they create; explorers set `states`/`frontier` and call `check()`.
class BudgetTracker {
 public:
  static constexpr std::uint32_t check_period = 4096;
  using Clock = std::chrono::steady_clock;

  explicit BudgetTracker(const DfaOptions& b)
      : budget_(b), start_(Clock::now()), next_progress_(b.progress_after) {}

  const DfaOptions& budget() const { return budget_; }
  std::size_t states = 0;
  std::size_t frontier = 0;
  std::string_view phase = "exploring";
  std::size_t formula_size = 0;  ///< of the formula being built, for the messages

  /// A source of nodes and bytes (a node store, a table): fn(nodes, bytes) adds its own.
  std::size_t add_meter(std::function<void(std::size_t&, std::size_t&)> fn) {
    meters_.push_back(std::move(fn));
    return meters_.size() - 1;
  }
  void remove_meter(std::size_t k) { meters_[k] = nullptr; }

  /// Nodes and bytes of every meter.
  std::pair<std::size_t, std::size_t> usage() const {
    std::size_t nodes = 0;
    std::size_t bytes = 0;
    for (const auto& m : meters_)
      if (m) m(nodes, bytes);
    return {nodes, bytes};
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  /// Every budget against the usage now; the progress callback when it is due.
  void check() {
    const auto [nodes, bytes] = usage();
    last_bytes_ = bytes;
    if (nodes > budget_.max_nodes) throw automata_errors::nodes(budget_.max_nodes, states);
    if (bytes > budget_.max_memory)
      throw automata_errors::memory(budget_.max_memory, bytes, states);
    if (soft_limit_ != 0 && nodes > soft_limit_) throw SoftLimitReached{};
    const double t = seconds();
    if (budget_.max_seconds > 0 && t > budget_.max_seconds)
      throw automata_errors::time(budget_.max_seconds, states);
    if (budget_.progress && t >= next_progress_) {
      next_progress_ = t + budget_.progress_every;
      budget_.progress(DfaProgress{states, frontier, nodes, bytes, t, phase});
    }
  }
  /// A cheaper check for loops that create no nodes: the full one every 256th call.
  void tick() {
    if ((++ticks_ & 255U) == 0) check();
  }
  /// Past `limit` nodes held, check() throws SoftLimitReached (0: no soft limit).
  void set_soft_limit(std::size_t limit) { soft_limit_ = limit; }

  /// The error for an allocation that failed (with the usage of the last check: the tables
  /// may be gone by now).
  BudgetError allocation_failed() const {
    return automata_errors::allocation_failed(budget_.max_memory, last_bytes_, states);
  }

 private:
  const DfaOptions& budget_;
  Clock::time_point start_;
  double next_progress_;
  std::size_t soft_limit_ = 0;
  std::size_t last_bytes_ = 0;
  std::uint32_t ticks_ = 0;
  std::vector<std::function<void(std::size_t&, std::size_t&)>> meters_;
};

/// Registers a meter for as long as it lives (declare it after what it measures).
class ScopedMeter {
 public:
  ScopedMeter() = default;
  ScopedMeter(BudgetTracker* t, std::function<void(std::size_t&, std::size_t&)> fn)
      : tracker_(t), index_(t != nullptr ? t->add_meter(std::move(fn)) : 0) {}
  ScopedMeter(const ScopedMeter&) = delete;
  ScopedMeter& operator=(const ScopedMeter&) = delete;
  ~ScopedMeter() {
    if (tracker_ != nullptr) tracker_->remove_meter(index_);
  }

 private:
  BudgetTracker* tracker_ = nullptr;
  std::size_t index_ = 0;
};

/// Runs fn(); a failed allocation becomes the tracker's memory BudgetError.
template <class Fn>
auto with_memory_guard(const BudgetTracker& t, Fn&& fn) -> decltype(fn()) {
  try {
    return fn();
  } catch (const std::bad_alloc&) {
    throw t.allocation_failed();
  }
}

}  // namespace tandem::automata::detail
