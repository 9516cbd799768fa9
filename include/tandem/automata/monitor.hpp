// SPDX-License-Identifier: MIT
#pragma once
/// \file `Monitor`: follows an execution letter by letter and says whether the trace so far
/// is accepted, can still be accepted, or can never be.

#include <cstddef>
#include <optional>
#include <vector>

#include <tandem/automata/dfa.hpp>
#include <tandem/automata/distance.hpp>

namespace tandem::automata {

enum class Verdict {
  accepted,  ///< the trace read so far satisfies the formula
  possible,  ///< it does not, but some continuation does
  violated,  ///< no continuation does
};

/// Keeps a reference to the Dfa, which must outlive the monitor.
class Monitor {
 public:
  explicit Monitor(const Dfa& dfa) : dfa_(&dfa), distance_(distance_to_acceptance(dfa)) { reset(); }
  /// Read one letter; the verdict after it.
  Verdict step(Letter l) {
    if (state_) state_ = dfa_->successor(*state_, l);
    ++steps_;
    return verdict();
  }
  /// The verdict for the letters read so far (before any: possible or violated, since the
  /// empty trace is never accepted).
  Verdict verdict() const {
    if (!state_ || distance_[*state_] == unreachable) return Verdict::violated;
    if (steps_ > 0 && dfa_->accepting(*state_)) return Verdict::accepted;
    return Verdict::possible;
  }
  /// The current state; nullopt once in the rejecting sink.
  std::optional<State> state() const { return state_; }
  /// Fewest further letters to acceptance (`unreachable` if violated).
  std::size_t distance() const {
    if (!state_) return unreachable;
    if (steps_ == 0 && distance_[*state_] == 0) return 1;
    return distance_[*state_];
  }
  std::size_t steps() const { return steps_; }
  void reset() {
    state_ = dfa_->initial();
    steps_ = 0;
  }

 private:
  const Dfa* dfa_;
  std::vector<std::size_t> distance_;
  std::optional<State> state_;
  std::size_t steps_ = 0;
};

}  // namespace tandem::automata
