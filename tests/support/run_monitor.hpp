// SPDX-License-Identifier: MIT
#pragma once
/// \file `violates`: a run's letters read by the task's DFA, for the whole-run tests and
/// bench_plan (a violation: the monitor's rejecting sink, the task can no longer be met).

#include <tandem/automata/dfa.hpp>
#include <tandem/automata/monitor.hpp>

namespace tandem::testing {

/// Did the letters of `run.steps[t].props` ever leave the task no way to be satisfied
/// (automata::Monitor)? `Run` is a run with `steps`, each with its true propositions
/// (`tandem::grid::SimulationResult`).
template <class Run>
bool violates(const automata::Dfa& dfa, const Run& run) {
  automata::Monitor m(dfa);
  for (const auto& st : run.steps)
    if (m.step(dfa.letter(st.props)) == automata::Verdict::violated) return true;
  return false;
}

}  // namespace tandem::testing
